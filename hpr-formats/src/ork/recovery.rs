//! A `.ork` recovery device as hpr flies it: its trigger and its drag area.

use std::sync::Arc;

use hpr_api::{Recovery, Result};
use hpr_engine::airframe::Trigger;
use hpr_models::recovery::{Canopy, CanopyRecovery, DragAreaRecovery};

use super::document::{DeployEvent, Deployment, Dimensions, OrkComponent};
use super::to_rocket::OPENROCKET_PARACHUTE_CD;

/// What a deployment setting becomes.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum DeviceTrigger {
    /// Flown: the trigger and the lag (the file's deployment delay), s.
    Flies(Trigger, f64),
    /// Never opens in the flight, and why.
    Never(String),
    /// An event hpr does not read.
    Unsupported(String),
}

/// The trigger for a deployment; `charge` is the index of the motor whose ejection charge
/// fires the device's stage, if one has a delay.
pub(crate) fn device_trigger(deployment: &Deployment, charge: Option<usize>) -> DeviceTrigger {
    let delay = deployment.delay_s.max(0.0);
    match &deployment.event {
        DeployEvent::Apogee => DeviceTrigger::Flies(Trigger::Apogee, delay),
        DeployEvent::Altitude => DeviceTrigger::Flies(Trigger::Altitude { altitude_m: deployment.altitude_m }, delay),
        DeployEvent::Launch => DeviceTrigger::Flies(Trigger::Time { time_s: delay }, 0.0),
        DeployEvent::Ejection => match charge {
            Some(motor) => DeviceTrigger::Flies(Trigger::MotorDelay { motor }, delay),
            None => DeviceTrigger::Never("it opens at an ejection charge and its stage's motors have none (plugged)".into()),
        },
        DeployEvent::LowerStageSeparation => DeviceTrigger::Flies(Trigger::LowerStageSeparation, delay),
        DeployEvent::Never => DeviceTrigger::Never("its event is never".into()),
        DeployEvent::Other(event) => {
            DeviceTrigger::Unsupported(format!("expected a deployment event hpr flies (launch, ejection, apogee, altitude, lowerstageseparation, never), found `{event}`"))
        }
    }
}

/// OpenRocket's automatic streamer drag coefficient, 0.034·((ρ_s + 0.025)/0.105)·(L + 1)/L,
/// capped at 0.4, with ρ_s the surface density (kg/m²) and L the strip length (m): Niskanen's
/// thesis, Appendix C (OpenRocket reference §5). Valid for the paper and plastic strips it was fitted
/// to (L from about 0.5 to 2 m).
pub fn streamer_auto_cd(surface_density_kg_m2: f64, strip_length_m: f64) -> f64 {
    if strip_length_m <= 0.0 {
        return 0.4;
    }
    (0.034 * ((surface_density_kg_m2 + 0.025) / 0.105) * (strip_length_m + 1.0) / strip_length_m).min(0.4)
}

/// The drag model of a parachute (a flat circular canopy of the file's diameter and CD, 0.8 for
/// `auto`, as OpenRocket) or a streamer (CD times its strip area).
pub(crate) fn device_model(component: &OrkComponent) -> Result<Arc<dyn Recovery>> {
    Ok(match &component.dimensions {
        Dimensions::Parachute { diameter_m, cd, .. } => Arc::new(CanopyRecovery::new(
            Canopy::FlatCircular,
            *diameter_m,
            Some(cd.unwrap_or(OPENROCKET_PARACHUTE_CD)),
        )?),
        Dimensions::Streamer { strip_length_m, strip_width_m, cd, .. } => {
            let density = component.material.as_ref().map_or(0.0, |m| m.density);
            let cd = cd.unwrap_or_else(|| streamer_auto_cd(density, *strip_length_m));
            Arc::new(DragAreaRecovery::new(cd * strip_length_m * strip_width_m)?)
        }
        _ => return Err(hpr_api::HprError::invalid("expected a parachute or a streamer, found another part")),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streamer_cd_follows_the_thesis_fit_and_its_cap() {
        // Mylar 0.021 kg/m², 1 m: 0.034 × (0.046/0.105) × 2 = 0.02979.
        assert!((streamer_auto_cd(0.021, 1.0) - 0.034 * (0.046 / 0.105) * 2.0).abs() < 1e-12);
        assert_eq!(streamer_auto_cd(1.0, 0.1), 0.4);
    }

    #[test]
    fn events_map_to_triggers() {
        let d = |event| Deployment { event, altitude_m: 150.0, delay_s: 1.0 };
        assert_eq!(device_trigger(&d(DeployEvent::Apogee), None), DeviceTrigger::Flies(Trigger::Apogee, 1.0));
        assert_eq!(
            device_trigger(&d(DeployEvent::Altitude), None),
            DeviceTrigger::Flies(Trigger::Altitude { altitude_m: 150.0 }, 1.0)
        );
        assert_eq!(
            device_trigger(&d(DeployEvent::Launch), None),
            DeviceTrigger::Flies(Trigger::Time { time_s: 1.0 }, 0.0)
        );
        assert_eq!(
            device_trigger(&d(DeployEvent::Ejection), Some(2)),
            DeviceTrigger::Flies(Trigger::MotorDelay { motor: 2 }, 1.0)
        );
        assert!(matches!(device_trigger(&d(DeployEvent::Ejection), None), DeviceTrigger::Never(_)));
        assert!(matches!(device_trigger(&d(DeployEvent::Other("x".into())), None), DeviceTrigger::Unsupported(_)));
    }
}
