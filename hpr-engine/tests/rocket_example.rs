//! The builder's example prints what `examples/builder.out` holds (the book shows that file),
//! and what it prints is what the page says of it.

#![allow(clippy::unwrap_used)]

// The builder's example comes in through Your own rocket's, which builds on it.
#[path = "../examples/your_own_rocket.rs"]
mod your_own_rocket;

use your_own_rocket::builder;

const OUTPUT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/builder.out");
const YOUR_OWN_OUTPUT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/your_own_rocket.out");

/// `HPR_BLESS=1` rewrites the file after a deliberate change.
#[test]
fn the_builders_example_prints_what_the_book_shows() {
    let printed = builder::report(&builder::builders_example().unwrap()).unwrap();
    if hpr_testing::bless() {
        std::fs::write(OUTPUT, &printed).unwrap();
    }
    assert_eq!(printed, std::fs::read_to_string(OUTPUT).unwrap());
}

/// The page: "The builder's example says 1.92".
#[test]
fn the_builders_example_is_as_stable_as_the_page_says() {
    let margin = builder::builders_example().unwrap().static_margin_cal(0.0, 0.3).unwrap();
    let tol_cal = 0.15;
    assert!((margin - 1.92).abs() < tol_cal, "{margin}");
}

#[test]
fn your_own_rocket_prints_what_the_book_shows() {
    let printed = your_own_rocket::report().unwrap();
    if hpr_testing::bless() {
        std::fs::write(YOUR_OWN_OUTPUT, &printed).unwrap();
    }
    assert_eq!(printed, std::fs::read_to_string(YOUR_OWN_OUTPUT).unwrap());
    assert!(printed.contains("read back identical: true"));
}
