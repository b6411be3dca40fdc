//! The book's flight chapters: each example prints what its `.out` file holds (the book includes
//! both), and the chapters include them. `HPR_BLESS=1` rewrites the `.out` files after a
//! deliberate change.

#![allow(clippy::unwrap_used)]

#[path = "../examples/first_flight.rs"]
mod first_flight;
#[path = "../examples/recording.rs"]
mod recording;
#[path = "../examples/recovery.rs"]
mod recovery;

const EXAMPLES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples");
const BOOK: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/src");

fn holds(name: &str, printed: &str) {
    let path = format!("{EXAMPLES}/{name}.out");
    if hpr_testing::bless() {
        std::fs::write(&path, printed).unwrap();
    }
    assert_eq!(printed, std::fs::read_to_string(&path).unwrap(), "{name} prints other than {path}");
}

fn chapter_includes(chapter: &str, example: &str) {
    let text = std::fs::read_to_string(format!("{BOOK}/{chapter}")).unwrap();
    for file in [format!("{example}.rs"), format!("{example}.out")] {
        let include = format!("{{{{#include ../../hpr-engine/examples/{file}}}}}");
        assert!(text.contains(&include), "{chapter} should include {file}");
    }
}

#[test]
fn the_first_flight_prints_what_getting_started_shows() {
    holds("first_flight", &first_flight::report().unwrap());
    chapter_includes("getting-started.md", "first_flight");
}

#[test]
fn the_recording_example_prints_what_its_chapter_shows() {
    holds("recording", &recording::report().unwrap());
    chapter_includes("recording-a-trajectory.md", "recording");
}

#[test]
fn the_recovery_example_prints_what_its_chapter_shows() {
    let printed = recovery::report().unwrap();
    holds("recovery", &printed);
    chapter_includes("recovery.md", "recovery");
    // The drogue is cut away when the main opens: the landing rate is the main's alone.
    assert!(printed.contains("deployment (main)"));
}

#[path = "../examples/flight_metrics.rs"]
mod flight_metrics;

#[test]
fn the_metrics_example_prints_what_flight_metrics_shows() {
    let printed = flight_metrics::report().unwrap();
    holds("flight_metrics", &printed);
    chapter_includes("flight-metrics.md", "flight_metrics");
    assert!(printed.contains("apogee_m"));
}
