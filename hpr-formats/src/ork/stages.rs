//! OpenRocket's stages, ignition and separation settings as hpr's (OpenRocket reference §4.3): a
//! configuration's own block where it has one, else the default; `automatic` ignition is launch
//! for the bottom stage and for boosters, the ejection charge of the stage below otherwise.

use hpr_api::{HprError, Result};
use hpr_engine::rocket::{Ignition, IgnitionEvent as Lights, Separation, SeparationEvent};

use super::document::{IgnitionEvent, OrkComponent};

/// A motor's ignition in hpr's terms, or `None` when it never lights.
pub(crate) fn ignition(event: &IgnitionEvent, delay_s: f64, launches_with_automatic: bool) -> Result<Option<Ignition>> {
    let event = match event {
        IgnitionEvent::Launch => Lights::Launch,
        IgnitionEvent::Automatic if launches_with_automatic => Lights::Launch,
        IgnitionEvent::Automatic | IgnitionEvent::EjectionCharge => Lights::EjectionBelow,
        IgnitionEvent::Burnout => Lights::BurnoutBelow,
        IgnitionEvent::Never => return Ok(None),
        IgnitionEvent::Other(other) => {
            return Err(HprError::Unsupported(format!(
                "expected an ignition event OpenRocket writes (automatic, launch, ejectioncharge, burnout, never), found `{other}`"
            )))
        }
    };
    Ok(Some(Ignition { event, delay_s: delay_s.max(0.0) }))
}

/// A stage's separation in a configuration, in hpr's terms.
pub(crate) fn separation(stage: &OrkComponent, configuration_id: Option<&str>) -> Result<Separation> {
    let Some(settings) = &stage.separation else {
        return Ok(Separation::default());
    };
    let written = match configuration_id {
        Some(id) => settings.for_configuration(id),
        None => &settings.default,
    };
    let event = match written.event.as_str() {
        "never" => SeparationEvent::Never,
        "launch" => SeparationEvent::Launch,
        "ignition" => SeparationEvent::Ignition,
        "burnout" => SeparationEvent::Burnout,
        "ejection" => SeparationEvent::Ejection,
        "upperignition" => SeparationEvent::UpperIgnition,
        other => {
            return Err(HprError::Unsupported(format!(
                "stage `{}` (line {}) separates at `{other}`; hpr flies separations at launch, ignition, burnout, ejection, upperignition or never",
                stage.name, stage.line
            )))
        }
    };
    Ok(Separation { event, delay_s: written.delay_s.max(0.0) })
}
