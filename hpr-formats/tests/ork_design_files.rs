//! Design files end to end: the level 1 `.ork` flies with its parachute, `.hpr` and `.hprz`
//! round-trip, the rocket's JSON reads, and options (configuration, recovery, motor) act.

#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_formats::design_file::{write_hpr, write_hprz};
use hpr_formats::from_file::{motor_from_name_or_file, rocket_from_bytes, rocket_from_file, FromFileOptions};

const LEVEL_1: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/fixtures/ork/guides/level-1.ork");

fn with_recovery() -> FromFileOptions {
    FromFileOptions { recovery: true, ..FromFileOptions::default() }
}

#[test]
fn the_level_1_rocket_flies_with_its_parachute() {
    hpr_models::link();
    let design = rocket_from_file(LEVEL_1, &with_recovery()).unwrap();
    let rocket = &design.rocket;
    assert_eq!(design.source.configuration.as_deref(), Some("[H128W-6]"));
    assert_eq!(rocket.parachute_devices().len(), 1);
    assert_eq!(rocket.motors().len(), 1);
    let environment = Environment::new(32.99, -106.97, 1400.0).unwrap();
    let flight = Flight::new(rocket, &environment, 1.5, FlightOptions::default()).unwrap();
    let margin = rocket.static_margin_cal(0.0, 0.3).unwrap();
    println!(
        "level-1 [H128W-6]: mass {:.3} kg, margin {margin:.2} cal, apogee {:.1} m, descent {:.2} m/s",
        rocket.mass_properties(0.0).unwrap().mass_kg,
        flight.apogee_m(),
        flight.landing().descent_rate_m_s
    );
    // An H128 lifts a rocket of about 1.3 kg a few hundred metres, stable off the rail.
    assert!(margin > 1.0 && margin < 4.0, "margin {margin}");
    assert!(flight.apogee_m() > 200.0 && flight.apogee_m() < 1000.0, "apogee {}", flight.apogee_m());
    // Under a 36 in canopy it comes down at a walking pace, not ballistic.
    assert!(flight.landing().descent_rate_m_s < 10.0, "descent {}", flight.landing().descent_rate_m_s);

    let without = rocket_from_file(LEVEL_1, &FromFileOptions::default()).unwrap();
    assert!(without.rocket.parachute_devices().is_empty());
    assert!(without.rocket.notes().iter().any(|note| note.contains("recovery devices are not flown")));
}

#[test]
fn a_configuration_is_chosen_by_name_number_or_id_and_a_wrong_one_is_listed() {
    let by_label = FromFileOptions { configuration: Some("[H238T-10]".into()), ..with_recovery() };
    assert_eq!(rocket_from_file(LEVEL_1, &by_label).unwrap().source.configuration.as_deref(), Some("[H238T-10]"));
    let by_number = FromFileOptions { configuration: Some("2".into()), ..with_recovery() };
    assert_eq!(rocket_from_file(LEVEL_1, &by_number).unwrap().rocket.motors()[0].motor.designation(), "H238T");
    let wrong = FromFileOptions { configuration: Some("K550".into()), ..with_recovery() };
    let message = rocket_from_file(LEVEL_1, &wrong).unwrap_err().to_string();
    assert!(message.starts_with("level-1.ork: expected a flight configuration named `K550`"), "{message}");
    assert!(message.contains("1 `[H128W-6]`") && message.contains("2 `[H238T-10]`"), "{message}");
}

#[test]
fn a_motor_given_replaces_the_files() {
    let motor = motor_from_name_or_file("H180W-10", None).unwrap();
    assert_eq!(motor.delay_s(), Some(10.0));
    let options = FromFileOptions { motor_override: Some(motor), ..with_recovery() };
    let design = rocket_from_file(LEVEL_1, &options).unwrap();
    assert_eq!(design.rocket.motors()[0].motor.designation(), "H180W");
    let swapped = "the motor given, H180W, is flown in place of the file's in every mount of this configuration (1)";
    assert!(design.rocket.notes().iter().any(|note| note == swapped), "{:?}", design.rocket.notes());
    assert!(motor_from_name_or_file("no such motor", None).is_err());
}

#[test]
fn hpr_and_hprz_round_trip_the_design() {
    let design = rocket_from_file(LEVEL_1, &with_recovery()).unwrap();
    let text = write_hpr(&design, &[]).unwrap();
    assert!(text.contains("\"format\": \"hpr\""));
    let back = rocket_from_bytes(text.as_bytes(), "level-1.hpr", &with_recovery()).unwrap();
    assert_eq!(back.rocket, design.rocket);
    assert_eq!(back.source, design.source);
    assert_eq!(back.launch, design.launch);

    let mut with_table = design.clone();
    with_table.drag_table = Some(("drag/power_off.csv".into(), "mach,cd\n0.0,0.5\n1.0,0.6\n".into()));
    let zipped = write_hprz(&with_table).unwrap();
    let back = rocket_from_bytes(&zipped, "level-1.hprz", &with_recovery()).unwrap();
    assert_eq!(back.rocket, design.rocket);
    assert_eq!(back.drag_table, with_table.drag_table);

    // The rocket's own JSON reads too, and a .hpr of one configuration refuses another.
    let json = design.rocket.design_json().unwrap();
    let back = rocket_from_bytes(json.as_bytes(), "rocket.json", &with_recovery()).unwrap();
    assert_eq!(back.rocket, design.rocket);
    let other = FromFileOptions { configuration: Some("[H238T-10]".into()), ..with_recovery() };
    let message = rocket_from_bytes(text.as_bytes(), "level-1.hpr", &other).unwrap_err().to_string();
    assert_eq!(
        message,
        "level-1.hpr: expected the configuration `[H238T-10]`, found a design of one configuration, `[H128W-6]`"
    );
}

#[test]
fn a_broken_hpr_file_says_what_is_wrong() {
    let cases = [
        ("{\"format\": \"hpr\", \"version\": 2, \"rocket\": {}}", "x.hpr line 1: expected \"version\": 1, found 2"),
        ("{\"format\": \"hpr\", \"version\": 1}", "x.hpr: expected an hpr design, found missing field `rocket`"),
    ];
    for (text, expected) in cases {
        let message = rocket_from_bytes(text.as_bytes(), "x.hpr", &with_recovery()).unwrap_err().to_string();
        assert!(message.starts_with(expected), "expected `{expected}`, got `{message}`");
    }
}
