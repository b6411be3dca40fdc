//! Every `.ork` in the shared data (OpenRocket's examples, its legacy fixtures and the corpus of
//! real designs) is read: each parses or gives a clear error, and none panics.

use std::path::PathBuf;

use hpr_formats::ork::read_ork_file;

#[test]
fn every_ork_file_parses_or_errors_clearly_shared_data() {
    let Some(data) = hpr_testing::shared_data("") else { return };
    let mut files = Vec::new();
    for folder in ["openrocket/examples", "openrocket/legacy", "ork-corpus"] {
        files.extend(hpr_formats::ork::ork_files_under(&data.join(folder)));
    }
    assert!(files.len() >= 200, "expected the shared data's 230 .ork files, found {}", files.len());
    let mut parsed = 0;
    let mut configurations = 0;
    let mut failures = Vec::new();
    for file in &files {
        match std::panic::catch_unwind(|| read_ork_file(file)) {
            Ok(Ok(document)) => {
                parsed += 1;
                configurations += document.rocket.configurations.len();
                assert!(!document.rocket.stages.is_empty(), "{}: no stages read", file.display());
            }
            Ok(Err(error)) => {
                let message = error.to_string();
                assert!(
                    !message.is_empty() && !message.ends_with('.'),
                    "unclear error for {}: {message}",
                    file.display()
                );
                failures.push(format!("{}: {message}", file.display()));
            }
            Err(_) => panic!("the reader panicked on {}", file.display()),
        }
    }
    println!("parsed {parsed} of {} .ork files, {configurations} configurations", files.len());
    for failure in &failures {
        println!("error: {failure}");
    }
    // Every real file in the shared data is a design OpenRocket itself opens.
    assert!(failures.is_empty(), "{} files did not parse", failures.len());
}

/// Every configuration of OpenRocket's own examples that lights all its motors at launch is
/// turned into a rocket, or refused as something hpr cannot fly yet (pods, tube fins) with the
/// part named (or, for the two Quest motors no public curve exists of, by the motor's name);
/// then each such rocket flies its stored simulation's rail and comes down.
#[test]
fn openrocket_examples_lit_at_launch_fly_or_are_refused_by_name_shared_data() {
    use hpr_api::HprError;
    use hpr_formats::ork::{all_motors_lit_at_launch, configuration_label, rocket_from_ork, OrkFlightOptions};
    let Some(data) = hpr_testing::shared_data("") else { return };
    hpr_models::link();
    let files = hpr_formats::ork::ork_files_under(&data.join("openrocket/examples"));
    let (mut flown, mut refused, mut candidates) = (0, 0, 0);
    for file in &files {
        let document = read_ork_file(file).unwrap();
        for configuration in &document.rocket.configurations {
            if !all_motors_lit_at_launch(&document, configuration) {
                continue;
            }
            candidates += 1;
            let options = OrkFlightOptions {
                configuration: Some(configuration.id.clone()),
                recovery: true,
                motor_override: None,
            };
            let label = configuration_label(&document, configuration);
            match rocket_from_ork(&document, &options) {
                Ok(design) => {
                    let rail_m = document
                        .simulations
                        .iter()
                        .find(|s| s.conditions.configuration_id.as_deref() == Some(configuration.id.as_str()))
                        .and_then(|s| s.conditions.rod_length_m)
                        .unwrap_or(1.0);
                    let environment = hpr_engine::environment::Environment::new(45.0, 0.0, 0.0).unwrap();
                    let flight = hpr_engine::flight::Flight::new(
                        &design.rocket,
                        &environment,
                        rail_m,
                        hpr_engine::flight::FlightOptions::default(),
                    )
                    .unwrap_or_else(|error| panic!("{} {label}: {error}", file.display()));
                    assert!(flight.apogee_m() > 5.0, "{} {label}: apogee {}", file.display(), flight.apogee_m());
                    flown += 1;
                }
                Err(HprError::Unsupported(message)) => {
                    assert!(message.contains("line "), "a refusal names the part and its line: {message}");
                    refused += 1;
                }
                // Quest's C12 and D16 have no public curve (OpenRocket reference §3.2).
                Err(HprError::NotFound(message)) => {
                    assert!(message.contains("not there: Quest"), "only Quest's motors are missing: {message}");
                    refused += 1;
                }
                Err(error) => {
                    panic!("{} {label}: expected a rocket or a refusal by name, got: {error}", file.display())
                }
            }
        }
    }
    println!(
        "OpenRocket examples: {candidates} configurations lit at launch, {flown} flown, {refused} refused by name"
    );
    assert_eq!(flown + refused, candidates);
    assert!(flown > refused, "most examples fly: {flown} flown, {refused} refused");
}

fn files_configurations(files: &[PathBuf]) -> usize {
    files.iter().filter_map(|file| read_ork_file(file).ok()).map(|document| document.rocket.configurations.len()).sum()
}

/// Every configuration of every file in the shared data becomes a rocket or an error that says
/// why, with and without recovery; none panics.
#[test]
fn every_configuration_maps_or_errors_clearly_shared_data() {
    use hpr_formats::ork::{rocket_from_ork, OrkFlightOptions};
    let Some(data) = hpr_testing::shared_data("") else { return };
    hpr_models::link();
    let mut files = Vec::new();
    for folder in ["openrocket/examples", "openrocket/legacy", "ork-corpus"] {
        files.extend(hpr_formats::ork::ork_files_under(&data.join(folder)));
    }
    let (mut mapped, mut refused) = (0, 0);
    for file in &files {
        let Ok(document) = read_ork_file(file) else { continue };
        for configuration in &document.rocket.configurations {
            for recovery in [false, true] {
                let options =
                    OrkFlightOptions { configuration: Some(configuration.id.clone()), recovery, motor_override: None };
                match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| rocket_from_ork(&document, &options))) {
                    Ok(Ok(_)) => mapped += 1,
                    Ok(Err(error)) => {
                        let message = error.to_string();
                        assert!(message.contains(&document.file_name), "the error names the file: {message}");
                        refused += 1;
                    }
                    Err(_) => panic!("mapping panicked on {} configuration {}", file.display(), configuration.id),
                }
            }
        }
    }
    println!("every configuration, with and without recovery: {mapped} rockets, {refused} refusals");
    // Many configurations are upper stages, air starts or teams' own motors; the point here is
    // that each one ends in a rocket or a clear error.
    assert!(mapped > 0 && mapped + refused == 2 * files_configurations(&files), "{mapped} rockets, {refused} refusals");
}
