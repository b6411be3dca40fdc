//! The book's chapters on the rocket show code and numbers; these tests hold them to what the
//! code does today.

#![allow(clippy::unwrap_used)]

mod rocket_support;

use hpr_engine::aero::body::BodySection;
use hpr_engine::rocket::{NoseShape, Profile};

fn chapter(name: &str) -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/src/").to_string() + name;
    std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"))
}

/// The Shapes chapter's table: each shape's Barrowman CP, volume and wetted area at fineness 3.
pub fn shapes_table() -> String {
    let cases: [(NoseShape, Option<f64>); 10] = [
        (NoseShape::Conical, None),
        (NoseShape::Ogive, Some(1.0)),
        (NoseShape::Ogive, Some(0.5)),
        (NoseShape::Elliptical, None),
        (NoseShape::PowerSeries, Some(0.5)),
        (NoseShape::PowerSeries, Some(0.75)),
        (NoseShape::ParabolicSeries, Some(0.5)),
        (NoseShape::ParabolicSeries, Some(1.0)),
        (NoseShape::Haack, Some(0.0)),
        (NoseShape::Haack, Some(1.0 / 3.0)),
    ];
    let mut table = String::from(
        "| shape | parameter | CP aft of the tip / L | volume / (πR²L) | wetted area / (2πRL) | base slope (°) |\n|---|---|---|---|---|---|\n",
    );
    let (radius, length) = (0.05, 0.3);
    for (shape, parameter) in cases {
        let profile = Profile::new(shape, parameter).unwrap();
        let nose =
            BodySection { x_fore_m: 0.0, length_m: length, r_fore_m: 0.0, r_aft_m: radius, profile: Some(profile) };
        let integrals = nose.integrals();
        let pi = std::f64::consts::PI;
        table += &format!(
            "| `{shape}` | {} | {:.4} | {:.4} | {:.4} | {:.1} |\n",
            parameter.map_or("—".to_string(), |p| format!("{p:.3}")),
            nose.cp_m(integrals.volume_m3) / length,
            integrals.volume_m3 / (pi * radius * radius * length),
            integrals.wetted_area_m2 / (2.0 * pi * radius * length),
            nose.aft_slope_rad().to_degrees(),
        );
    }
    table
}

#[test]
fn the_shapes_chapter_shows_what_the_code_computes() {
    let table = shapes_table();
    assert!(chapter("shapes.md").contains(&table), "the Shapes table differs from the code's:\n{table}");
}

#[test]
fn your_own_rocket_includes_its_example_and_output() {
    let text = chapter("your-own-rocket.md");
    assert!(text.contains("{{#include ../../hpr-engine/examples/your_own_rocket.rs}}"));
    assert!(text.contains("{{#include ../../hpr-engine/examples/your_own_rocket.out}}"));
}

#[test]
fn the_builder_chapter_includes_the_example_and_its_output() {
    let text = chapter("the-builder.md");
    assert!(text.contains("{{#include ../../hpr-engine/examples/builder.rs}}"));
    assert!(text.contains("{{#include ../../hpr-engine/examples/builder.out}}"));
}

/// The numbers the Builder chapter quotes of the page's first rocket and the two changes.
#[test]
fn the_builder_chapter_quotes_the_margins_the_code_computes() {
    use rocket_support::{first_rocket, page_rocket, BuilderChanges};
    let text = chapter("the-builder.md");
    let first = first_rocket().static_margin_cal(0.0, 0.3).unwrap();
    assert!(text.contains(&format!("has a margin of {first:.2}\ncalibres here")), "{first:.2}");
    let packed = page_rocket(BuilderChanges { packed_bay: true, capped_shoulder: false });
    let example = page_rocket(BuilderChanges { packed_bay: true, capped_shoulder: true });
    let grams = 1000.0 * (example.structure_mass().mass_kg - packed.structure_mass().mass_kg);
    assert!(text.contains(&format!("The capped shoulder adds {grams:.0} g")), "{grams:.0} g");
}
