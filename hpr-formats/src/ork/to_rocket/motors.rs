//! The configuration's motors in their mounts: the motor given, the catalogue's, or one flown
//! from a stored simulation's thrust; a mount's bore widened to a motor wider than it.

use std::sync::Arc;

use hpr_api::{HprError, Result};
use hpr_engine::motor::Motor;
use hpr_engine::rocket::{ComponentKind as RKind, IgnitionEvent, MountedMotor};

use super::{where_, Builder, OrkFlightOptions};
use crate::ork::document::{OrkComponent, OrkDocument};
use crate::ork::stored_motor::{CatalogueShare, Others};

/// Puts the configuration's motors in their mounts, each with its ignition: the motor given, else each
/// from the catalogue, else (for motors the catalogue lacks) from a stored simulation's thrust.
/// Returns the names of the motors flown from a stored simulation.
pub(super) fn add_motors(
    builder: &mut Builder<'_>,
    document: &OrkDocument,
    options: &OrkFlightOptions,
    bottom_stage: u32,
    config_id: Option<&str>,
    context: &dyn Fn(String) -> String,
) -> Result<Vec<String>> {
    let mut missing = Vec::new();
    let mut unresolved = Vec::new();
    let mut unresolved_ignitions = Vec::new();
    let mut first_error = None;
    let mounts = builder.mounts.clone();
    for (index, component, stage) in &mounts {
        let Some(mount) = &component.motor_mount else { continue };
        let Some(id) = config_id else { continue };
        let Some(ork_motor) = mount.motor(id) else { continue };
        let written = mount.ignition_for(id);
        // OpenRocket's automatic ignition lights the bottom stage and boosters at launch.
        let launches = *stage == bottom_stage || builder.parallel_stages.iter().any(|(n, _, _)| n == stage);
        let ignition = crate::ork::stages::ignition(&written.event, written.delay_s, launches)
            .map_err(|error| HprError::Unsupported(context(format!("{}: {error}", where_(component)))))?;
        let Some(ignition) = ignition else {
            builder.note(format!(
                "{}: its motor {} never lights in this configuration",
                where_(component),
                ork_motor.designation
            ));
            continue;
        };
        let motor = match &options.motor_override {
            Some(motor) => motor.clone(),
            None => match crate::catalog::find_entry_for_design(
                &ork_motor.manufacturer,
                &ork_motor.designation,
                ork_motor.digest.as_deref(),
            ) {
                Ok((entry, choice)) => {
                    // A name that fits several curves of its motor says which was flown, as
                    // `hpr sim --motor` does: the file's digest named none of the catalogue's.
                    if let Some(choice) = choice {
                        builder.note(format!("{}: {choice}", where_(component)));
                    }
                    Motor::new(Arc::new(entry.motor().clone()), ork_motor.delay_s)?
                        .with_catalog_name(format!("{} {}", ork_motor.manufacturer, ork_motor.designation))
                }
                Err(error) => {
                    missing.push(format!("{} {}", ork_motor.manufacturer, ork_motor.designation));
                    first_error.get_or_insert(error.to_string());
                    unresolved.push((*index, *component, ork_motor));
                    unresolved_ignitions.push(ignition);
                    continue;
                }
            },
        };
        widen_for(builder, *index, &motor, component);
        builder.design.motors.push(MountedMotor { mount: *index, motor, nozzle_m: None, ignition });
    }
    let mut from_stored_thrust = Vec::new();
    if !missing.is_empty() {
        missing.dedup();
        let catalogue = catalogue_shares(builder);
        let others = Others {
            catalogue: &catalogue,
            missing_launch_ignition_s: unresolved_ignitions
                .first()
                .filter(|ignition| ignition.event == IgnitionEvent::Launch)
                .map(|ignition| ignition.delay_s),
            stages: builder.stage_keys.len().max(1),
            unsplittable: if builder.beside_stages > 0 {
                Some("motors beside the stack".into())
            } else if unresolved_ignitions.iter().any(|ignition| Some(ignition) != unresolved_ignitions.first()) {
                Some("the missing motor lights at different events".into())
            } else {
                None
            },
        };
        let recovered =
            crate::ork::stored_motor::for_design(&builder.design, document, config_id, &unresolved, &others).map_err(
                |error| match error {
                    HprError::NotFound(message) => HprError::NotFound(context(message)),
                    HprError::InvalidInput(message) => HprError::InvalidInput(context(message)),
                    other => other,
                },
            )?;
        let Some(recovered) = recovered else {
            return Err(HprError::NotFound(context(format!(
                "{}, found {} not there: {} ({}), and the file stores no simulation of this configuration with its thrust; fly another with --motor",
                crate::ork::stored_motor::MISSING_MOTOR,
                missing.len(),
                missing.join(", "),
                first_error.unwrap_or_default()
            ))));
        };
        for ((index, component, ork_motor), ignition) in unresolved.iter().zip(&unresolved_ignitions) {
            let motor = recovered.motor.with_delay(ork_motor.delay_s)?;
            widen_for(builder, *index, &motor, component);
            builder.design.motors.push(MountedMotor { mount: *index, motor, nozzle_m: None, ignition: *ignition });
        }
        builder.note(recovered.note);
        from_stored_thrust.push(recovered.name);
        // In the order of their mounts, nose first, as the catalogue's alone are: a staged
        // flight's stack flies its motors in the design's order.
        builder.design.motors.sort_by_key(|mounted| mounted.mount);
    }
    if let Some(given) = &options.motor_override {
        let count = builder.design.motors.len();
        if count == 0 {
            let Some((index, component, _)) = mounts.first() else {
                return Err(HprError::invalid(context(
                    "expected a motor mount for the motor given, found none in the design".into(),
                )));
            };
            builder.note(format!("the motor given, {}, is flown in {}", given.designation(), where_(component)));
            builder.design.motors.push(MountedMotor {
                mount: *index,
                motor: given.clone(),
                nozzle_m: None,
                ignition: Default::default(),
            });
        } else {
            builder.note(format!(
                "the motor given, {}, is flown in place of the file's in every mount of this configuration ({count})",
                given.designation()
            ));
        }
    }
    if builder.design.motors.is_empty() {
        return Err(HprError::invalid(context(
            "expected a motor lit at launch, found none; fly one with --motor".into(),
        )));
    }
    Ok(from_stored_thrust)
}

/// The catalogue's motors put in so far, each with its count, its ignition if at launch and its
/// stage's place in the stack.
fn catalogue_shares(builder: &Builder<'_>) -> Vec<CatalogueShare> {
    builder
        .design
        .motors
        .iter()
        .map(|mounted| {
            let count = match builder.design.components.get(mounted.mount).map(|c| &c.kind) {
                Some(RKind::InnerTube(tube)) => tube.motor_mount.as_ref().map_or(1, |m| m.cluster_count),
                _ => 1,
            };
            let stage_number = builder.mounts.iter().find(|(index, _, _)| *index == mounted.mount).map(|m| m.2);
            let stage = stage_number.and_then(|n| builder.stage_keys.iter().position(|k| *k == n)).unwrap_or(0);
            CatalogueShare {
                motor: mounted.motor.clone(),
                count,
                launch_ignition_s: (mounted.ignition.event == IgnitionEvent::Launch)
                    .then_some(mounted.ignition.delay_s),
                stage,
            }
        })
        .collect()
}

/// OpenRocket flies a motor wider than its mount's bore; hpr's mass model will not, so the
/// mount's bore is widened to the motor (and noted). A motor wider than the body tube holding the
/// mount flies in the mount as it is, the design's fit check left out (and noted).
pub(super) fn widen_for(builder: &mut Builder<'_>, index: usize, motor: &Motor, component: &OrkComponent) {
    let radius = motor.diameter_m() / 2.0;
    // The room in the body tube holding the mount: the mount is widened no further, so a motor
    // wider than the body itself is refused by the rocket for not fitting its mount.
    let room_m = builder.design.components.get(index).and_then(|c| c.parent).and_then(|p| {
        match &builder.design.components.get(p)?.kind {
            RKind::BodyTube(body) => body.outer_radius_m.map(|r| r - body.wall_m),
            _ => None,
        }
    });
    let Some(RKind::InnerTube(tube)) = builder.design.components.get_mut(index).map(|c| &mut c.kind) else { return };
    if tube.inner_radius_m + 1e-9 >= radius {
        return;
    }
    let wall = tube.outer_radius_m - tube.inner_radius_m;
    let old_bore = 2.0 * tube.inner_radius_m;
    if let Some(room_m) = room_m.filter(|room| radius + wall.max(1e-6) > *room) {
        if radius >= room_m {
            // The motor is wider than the body's bore: the mount is left as the file has it, and
            // the motor flies in it as OpenRocket flies it, unchecked (up to the rocket's width).
            let note = format!(
                "{}: the motor's diameter of {:.4} m is wider than the bore of the body tube it sits in ({:.4} m); flown as it is, as OpenRocket flies it without checking the fit",
                where_(component),
                motor.diameter_m(),
                2.0 * room_m
            );
            builder.note(note);
            builder.design.unchecked.motor_fit = true;
            return;
        }
        tube.outer_radius_m = room_m;
        tube.inner_radius_m = radius.max(room_m - wall.max(1e-6));
    } else {
        tube.inner_radius_m = radius;
        tube.outer_radius_m = tube.outer_radius_m.max(radius + wall.max(1e-6));
    }
    let note = format!(
        "{}: its bore of {old_bore:.4} m is narrower than the motor's {:.4} m; widened to fit",
        where_(component),
        motor.diameter_m()
    );
    builder.note(note);
}
