//! Over the real files in `../shared/data`: every configuration lit at launch whose motor is
//! not in hpr's catalogue flies from a stored simulation's thrust or is refused by name, and a
//! motor rebuilt from the stored thrust delivers the impulse its designation's class letter
//! names (an independent check: the letter is the maker's, the impulse OpenRocket's samples).

#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

use hpr_api::HprError;
use hpr_formats::ork::{all_motors_lit_at_launch, read_ork_file, rocket_from_ork, OrkFlightOptions, MISSING_MOTOR};

/// The impulse class a designation names: its first letter when a digit follows it, after an
/// optional total impulse in front (Cesaroni's `408I345`); `None` for a name like `Edna`.
fn named_class(designation: &str) -> Option<(Option<f64>, char)> {
    let digits: String = designation.chars().take_while(char::is_ascii_digit).collect();
    let rest = &designation[digits.len()..];
    let mut chars = rest.chars();
    let letter = chars.next().filter(|c| c.is_ascii_uppercase())?;
    chars.next().filter(char::is_ascii_digit)?;
    Some((digits.parse().ok(), letter))
}

#[test]
fn motors_missing_from_the_catalogue_fly_from_stored_thrust_with_their_named_class_shared_data() {
    let Some(data) = hpr_testing::shared_data("") else { return };
    hpr_models::link();
    let mut files = Vec::new();
    for folder in ["openrocket/examples", "ork-corpus"] {
        files.extend(hpr_formats::ork::ork_files_under(&data.join(folder)));
    }
    let (mut recovered, mut refused, mut classes_checked) = (0, 0, 0);
    for file in &files {
        let Ok(document) = read_ork_file(file) else { continue };
        for configuration in &document.rocket.configurations {
            if !all_motors_lit_at_launch(&document, configuration) {
                continue;
            }
            let options = OrkFlightOptions {
                configuration: Some(configuration.id.clone()),
                recovery: true,
                motor_override: None,
            };
            let design = match rocket_from_ork(&document, &options) {
                Ok(design) => design,
                Err(HprError::NotFound(message)) if message.contains(MISSING_MOTOR) => {
                    // Refused by name, and only when no stored simulation of the configuration
                    // has a thrust column (or it holds several motors' thrust summed).
                    let stored_thrust = document.simulations.iter().any(|simulation| {
                        let flies_it = simulation.conditions.configuration_id.as_deref()
                            == Some(configuration.id.as_str())
                            || (simulation.conditions.configuration_id.is_none() && configuration.is_default);
                        let branch = simulation.flight_data.as_ref().and_then(|data| data.branches.first());
                        flies_it && branch.is_some_and(|b| b.column_index("Thrust").is_some() && b.rows.len() >= 2)
                    });
                    assert!(message.contains("not there"), "{message}");
                    if stored_thrust {
                        assert!(message.contains("which hpr cannot split"), "{message}");
                    } else {
                        assert!(
                            message.contains("stores no simulation of this configuration with its thrust")
                                || message.contains("has no column hpr reads as its thrust"),
                            "{message}"
                        );
                    }
                    refused += 1;
                    continue;
                }
                Err(_) => continue,
            };
            if design.motors_from_stored_thrust.is_empty() {
                continue;
            }
            recovered += 1;
            let name = format!("{} {}", document.file_name, configuration.id);
            let notes = design.rocket.notes();
            assert!(notes.iter().any(|note| note.contains("flown from the thrust stored simulation")), "{name}");
            for mounted in design.rocket.motors() {
                let info = mounted.motor.info();
                let count = f64::from(
                    design
                        .rocket
                        .components()
                        .get(mounted.mount)
                        .and_then(|c| match &c.kind {
                            hpr_engine::rocket::ComponentKind::InnerTube(tube) => {
                                tube.motor_mount.as_ref().map(|m| m.cluster_count)
                            }
                            _ => None,
                        })
                        .unwrap_or(1),
                );
                assert!(info.total_mass_kg > info.propellant_mass_kg && info.propellant_mass_kg > 0.0, "{name}");
                let Some((stated_ns, letter)) = named_class(&info.designation) else { continue };
                let class = hpr_models::motor::impulse_class(info.total_impulse_ns);
                println!(
                    "{name}: {} {} ×{count}: {:.1} N·s ({class}), {:.3} s, {:.4} kg of {:.4} kg",
                    info.manufacturer,
                    info.designation,
                    info.total_impulse_ns,
                    info.burn_time_s,
                    info.propellant_mass_kg,
                    info.total_mass_kg
                );
                assert_eq!(class, letter.to_string(), "{name}: {} {}", info.designation, info.total_impulse_ns);
                if let Some(stated_ns) = stated_ns {
                    // The maker's rounded total impulse, within the 4 figures OpenRocket keeps
                    // and its sampling of the curve.
                    assert!(
                        (info.total_impulse_ns / stated_ns - 1.0).abs() < 0.02,
                        "{name}: {}",
                        info.total_impulse_ns
                    );
                }
                classes_checked += 1;
            }
        }
    }
    println!("{recovered} configurations flown from stored thrust ({classes_checked} classes checked), {refused} refused by name");
    assert!(recovered > 0 && classes_checked > 0, "no motor was rebuilt from a stored simulation");
}
