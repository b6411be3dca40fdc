//! `hpr solve` run as a user runs it: ballast to a target apogee on the bundled rocket and on
//! Calisto, a fin span to a target margin, and a bracket that can't reach its target.

use std::process::Command;

fn hpr(arguments: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_hpr")).args(arguments).output().expect("the hpr binary runs")
}

const CALISTO: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/designs/rocketpy-calisto-tests-motor-at-minus-1.373.json");

fn solved(arguments: &[&str]) -> serde_json::Value {
    let output = hpr(&[&["solve", "--json"], arguments].concat());
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    serde_json::from_slice(&output.stdout).expect("hpr solve --json prints JSON")
}

#[test]
fn ballast_puts_the_bundled_rocket_and_calisto_on_their_target_apogees() {
    for (design, target) in [(None, 900.0), (Some(CALISTO), 3048.0)] {
        let value = target.to_string();
        let mut arguments = vec!["--value", value.as_str(), "--elevation", "1400"];
        arguments.extend(design);
        let json = solved(&arguments);
        let achieved = json["achieved"].as_f64().unwrap();
        assert!((achieved - target).abs() <= 1e-4 * target, "{json}");
        assert_eq!(json["summary"]["apogee_m"], json["achieved"]);
        assert_eq!(json["vary"], "ballast_kg");
        let ballast_kg = json["varied"].as_f64().unwrap();
        assert!(ballast_kg > 0.0, "{json}");
        let flights = json["flights"].as_array().unwrap();
        assert!(flights.len() >= 3 && flights.len() <= 10, "{json}");
        assert_eq!(flights[0]["varied"], 0.0);
    }
}

#[test]
fn the_text_lists_every_flight_and_a_dimension_solves_for_a_margin() {
    let output =
        hpr(&["solve", "--vary", "fins/planform/span_m", "--target", "static_margin_off_rail_cal", "--value", "1.5"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = String::from_utf8(output.stdout).unwrap();
    assert!(text.starts_with("My 54 mm rocket: fins/planform/span_m = 0.04"), "{text}");
    assert!(text.contains("asked 1.5 ± 0.0001500, searched [0.0225, 0.09] in "), "{text}");
    assert!(text.contains("with 1.50 cal of margin"), "{text}");
}

#[test]
fn a_target_out_of_reach_or_a_wrong_name_is_refused_with_what_was_found() {
    let output = hpr(&["solve", "--value", "5000", "--high", "0.5"]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(message.starts_with("error: no ballast_kg in [0, 0.5] puts apogee_m at 5000: it is 1038.1"), "{message}");
    let output = hpr(&["solve", "--value", "1", "--vary", "nose/length_ft"]);
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains("the design has no number at `nose/length_ft` (/components/0/kind/length_ft)"),
        "{message}"
    );
    let output = hpr(&["solve", "--value", "1", "--vary", "fins/count", "--ballast-at", "0.1"]);
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(message.contains("--ballast-at needs --vary ballast_kg, got --vary fins/count"), "{message}");
}
