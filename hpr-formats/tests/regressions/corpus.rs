//! Every file of `corpus/` read by the reader its extension picks, and the outcome held to its
//! `.expect` file word for word (`HPR_BLESS=1` rewrites them).

use std::path::{Path, PathBuf};

use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_formats::from_file::{rocket_from_file, FromFileOptions};
use hpr_formats::motor_file::read_motor_blocks;
use hpr_formats::size_limit::{read_text_file, InputKind};
use hpr_models::drag::read_drag_curve_csv;

const CORPUS: &str = "tests/regressions/corpus";

/// What reading `path` gives, as text: the error, or what was read and its notes.
fn outcome(path: &Path) -> String {
    let extension = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    let read = match extension.as_str() {
        "eng" | "rse" => read_motor_blocks(path).map(|blocks| {
            let motors: Vec<String> = blocks
                .iter()
                .map(|block| {
                    let motor = &block.motor;
                    format!(
                        "{} {:.4} s {:.4} N s",
                        motor.info().designation,
                        motor.burn_time_s(),
                        motor.total_impulse_ns()
                    )
                })
                .collect();
            let mut text = motors.join("\n");
            if let Some(block) = blocks.first() {
                text.push_str(&flown_with_motor(&block.motor));
            }
            text
        }),
        "csv" => read_text_file(path, InputKind::DragTable)
            .and_then(|text| read_drag_curve_csv(&text, &path.display().to_string()))
            .map(|rows| format!("{} rows", rows.len())),
        _ => rocket_from_file(path, &FromFileOptions { recovery: true, ..FromFileOptions::default() }).map(|design| {
            let mut text = design.rocket.name().to_string();
            for note in design.rocket.notes() {
                text.push_str(&format!("\nnote: {note}"));
            }
            text.push_str(&flown(&design.rocket));
            text
        }),
    };
    match read {
        Ok(text) => format!("reads: {text}\n"),
        Err(error) => format!("error: {error}\n"),
    }
}

/// What flying a design that reads gives: its flight's notes, or the flight's error (no numbers,
/// which other changes to the physics move).
fn flown(rocket: &hpr_engine::rocket::Rocket) -> String {
    let site = Environment::new(32.99, -106.97, 1400.0).unwrap();
    match Flight::new(rocket, &site, 2.0, FlightOptions::default()) {
        Ok(flight) => {
            flight.notes().iter().map(|note| format!("\nflight note: {note}")).collect::<String>() + "\nflies"
        }
        Err(error) => format!("\nflight error: {error}"),
    }
}

/// What flying a motor file's first motor in the repository's level-1 rocket gives.
fn flown_with_motor(motor: &hpr_models::motor::ThrustCurveMotor) -> String {
    let motor = match hpr_engine::motor::Motor::new(std::sync::Arc::new(motor.clone()), Some(6.0)) {
        Ok(motor) => motor,
        Err(error) => return format!("\nflight error: {error}"),
    };
    let options = FromFileOptions { recovery: true, motor_override: Some(motor), ..FromFileOptions::default() };
    match rocket_from_file(LEVEL_1, &options) {
        Ok(design) => flown(&design.rocket),
        Err(error) => format!("\nflight error: {error}"),
    }
}

const LEVEL_1: &str = "../validation/fixtures/ork/guides/level-1.ork";

fn cases() -> Vec<PathBuf> {
    let mut cases: Vec<PathBuf> = std::fs::read_dir(CORPUS)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| {
            let name = path.file_name().unwrap().to_string_lossy();
            !name.ends_with(".expect") && name != "README.md"
        })
        .collect();
    cases.sort();
    cases
}

#[test]
fn every_case_of_the_corpus_gets_its_outcome() {
    hpr_models::link();
    let bless = hpr_testing::bless();
    let cases = cases();
    assert!(cases.len() >= 5, "the corpus should hold its cases, found {}", cases.len());
    let mut wrong = Vec::new();
    for case in cases {
        let got = outcome(&case);
        let expect_path = PathBuf::from(format!("{}.expect", case.display()));
        if bless {
            std::fs::write(&expect_path, &got).unwrap();
        }
        let expected = std::fs::read_to_string(&expect_path)
            .unwrap_or_else(|_| panic!("{} has no .expect file: run with HPR_BLESS=1 and read it", case.display()));
        if got != expected {
            wrong.push(format!("{}:\n  expected {expected}  got      {got}", case.display()));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
