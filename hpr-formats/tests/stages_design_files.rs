//! A staged design in every design file hpr writes (rocket JSON, `.hpr`, `.hprz`) reads back to
//! the same flight, and the Stages chapter's design file is the example's two-stage rocket.

#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

use hpr_engine::flight::Flight;
use hpr_formats::design_file::{DesignSource, LoadedDesign};
use hpr_formats::example;
use hpr_formats::from_file::{rocket_from_file, write_design_file, FromFileOptions};

/// The design the Stages chapter flies with `hpr sim`, from the repository's root.
const CHAPTER_DESIGN: &str = "validation/designs/two-stage-rocket.json";

fn fly(rocket: &hpr_engine::rocket::Rocket) -> String {
    let flight =
        Flight::new(rocket, &example::environment().unwrap(), example::RAIL_LENGTH_M, example::flight_options());
    flight.unwrap().to_json().unwrap()
}

#[test]
fn a_staged_design_reads_back_from_every_design_file_to_the_same_flight() {
    hpr_models::link();
    let rocket = example::two_stage_rocket().unwrap();
    let expected = fly(&rocket);
    let folder = std::env::temp_dir().join(format!("hpr-stages-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let loaded = LoadedDesign {
        rocket: rocket.clone(),
        source: DesignSource::default(),
        launch: None,
        cd_override: None,
        drag_table: None,
    };
    for name in ["two.json", "two.hpr", "two.hprz"] {
        let path = folder.join(name);
        write_design_file(&path, &loaded).unwrap();
        let options = FromFileOptions { recovery: true, ..FromFileOptions::default() };
        let back = rocket_from_file(&path, &options).unwrap().rocket;
        assert_eq!(back.stages(), rocket.stages(), "{name}");
        assert_eq!(fly(&back), expected, "{name} flies another flight");
    }
    std::fs::remove_dir_all(&folder).ok();
}

#[test]
fn the_stages_chapters_design_is_the_examples_two_stage_rocket() {
    hpr_models::link();
    let path = format!("{}/../{CHAPTER_DESIGN}", env!("CARGO_MANIFEST_DIR"));
    let written = example::two_stage_rocket().unwrap().design_json().unwrap() + "\n";
    if hpr_testing::bless() {
        std::fs::write(&path, &written).unwrap();
    }
    let stored =
        std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error} (HPR_BLESS=1 writes it)"));
    assert_eq!(stored, written, "{CHAPTER_DESIGN} is not the example's two-stage rocket; HPR_BLESS=1 writes it again");
}
