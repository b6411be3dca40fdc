//! The recovery devices met while reading the parts, flown at their deployment events.

use hpr_api::{HprError, Result};

use super::{where_, Builder, OrkFlightOptions};
use crate::ork::recovery::{device_model, device_trigger, DeviceTrigger};

/// Flies each recovery device the parts hold at its event in this configuration (with its
/// stage's ejection charge for a deployment at ejection), or notes why it never opens.
pub(super) fn add_recovery(
    builder: &mut Builder<'_>,
    options: &OrkFlightOptions,
    stage_numbers: &[u32],
    context: &dyn Fn(String) -> String,
) -> Result<()> {
    let devices = builder.devices.clone();
    if !options.recovery {
        if !devices.is_empty() {
            builder.note(format!("the file's {} recovery devices are not flown (recovery is off)", devices.len()));
        }
        return Ok(());
    }
    let config_id = builder.configuration.map(|c| c.id.clone());
    for (component, stage) in devices {
        let Some(settings) = &component.deployment else { continue };
        let deployment = match &config_id {
            Some(id) => settings.for_configuration(id),
            None => &settings.default,
        };
        // The ejection charge of a motor in the device's stage: the first of them with a delay.
        let charge = builder.mounts.iter().filter(|(_, _, s)| *s == stage).find_map(|(mount, _, _)| {
            builder.design.motors.iter().position(|m| m.mount == *mount && m.motor.delay_s().is_some())
        });
        match device_trigger(deployment, charge) {
            DeviceTrigger::Flies(trigger, lag_s) => {
                let drag = device_model(component)
                    .map_err(|error| HprError::invalid(context(format!("{}: {error}", where_(component)))))?;
                builder.design.parachutes.push(hpr_engine::airframe::Parachute {
                    name: component.name.clone(),
                    drag,
                    trigger,
                    lag_s,
                    released_by: None,
                    // A device of a rocket in stages flies with its stage's body.
                    stage: if stage_numbers.len() > 1 {
                        stage_numbers.iter().position(|n| *n == stage).unwrap_or(0)
                    } else {
                        0
                    },
                });
            }
            DeviceTrigger::Never(why) => {
                builder.note(format!("{}: never opens in this configuration ({why})", where_(component)))
            }
            DeviceTrigger::Unsupported(why) => {
                return Err(HprError::Unsupported(context(format!("{}: {why}", where_(component)))));
            }
        }
    }
    Ok(())
}
