//! A recovery device given by its drag area, `drag_area`.

use hpr_api::{require_positive, HprError, Parameter, Recovery, RecoveryContext, Result};
use serde::{Deserialize, Serialize};

/// A recovery device with a fixed drag area C_D·S, the one number RocketPy's `Parachute` takes
/// (`cd_s`, Physics reference §6.3), and what a steady descent rate measures: C_D·S = 2mg/(ρv²). Like
/// [`super::CanopyRecovery`] it is fully open from deployment, at any Mach number. Range: the
/// subsonic steady descent C_D·S is measured or quoted for; inflation and opening shock are
/// not modelled. Units: m².
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "DragAreaRecoveryConfig", into = "DragAreaRecoveryConfig")]
pub struct DragAreaRecovery {
    cd_s_m2: f64,
}

/// The serde form of a [`DragAreaRecovery`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DragAreaRecoveryConfig {
    /// The drag coefficient times its reference area, m², above zero.
    pub cd_s_m2: f64,
}

hpr_api::register_model! {
    Recovery, DragAreaRecovery,
    name: "drag_area",
    summary: "a recovery device given by its drag area C_D*S (RocketPy's cd_s)",
    source: "steady descent v = sqrt(2 m g / (rho C_D S)); RocketPy Parachute(cd_s)",
    parameters: [Parameter { name: "cd_s_m2", unit: "m2", default: None, summary: "the drag coefficient times its reference area" }],
    example: DragAreaRecovery::new(10.0).expect("10 m2 is a valid drag area"),
}

impl DragAreaRecovery {
    /// A device of drag area `cd_s_m2` (above zero).
    pub fn new(cd_s_m2: f64) -> Result<Self> {
        Self::try_from(DragAreaRecoveryConfig { cd_s_m2 })
    }

    /// C_D·S, m².
    pub fn cd_s_m2(&self) -> f64 {
        self.cd_s_m2
    }
}

impl TryFrom<DragAreaRecoveryConfig> for DragAreaRecovery {
    type Error = HprError;

    fn try_from(config: DragAreaRecoveryConfig) -> Result<Self> {
        Ok(Self { cd_s_m2: require_positive("a drag area's cd_s_m2", config.cd_s_m2, "m2")? })
    }
}

impl From<DragAreaRecovery> for DragAreaRecoveryConfig {
    fn from(model: DragAreaRecovery) -> Self {
        Self { cd_s_m2: model.cd_s_m2 }
    }
}

#[typetag::serde(name = "drag_area")]
impl Recovery for DragAreaRecovery {
    fn drag_area_m2(&self, _context: &RecoveryContext) -> Result<f64> {
        Ok(self.cd_s_m2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hpr_api::AirState;

    #[test]
    fn it_gives_the_reference_descent_rate() {
        // Physics reference §6.2: 10 kg under C_D·S = 10 m² falls at 4.0014 m/s at sea level.
        let chute = DragAreaRecovery::new(10.0).unwrap();
        let context = RecoveryContext { time_since_deployment_s: 5.0, mach: 0.01, air: AirState::sea_level_standard() };
        let area_m2 = chute.drag_area_m2(&context).unwrap();
        let rate_m_s = (2.0 * 10.0 * 9.80665 / (1.225 * area_m2)).sqrt();
        assert!((rate_m_s - 4.0014).abs() < 5e-5, "{rate_m_s}");
    }

    #[test]
    fn a_drag_area_of_zero_or_less_is_refused() {
        assert_eq!(
            DragAreaRecovery::new(0.0).unwrap_err().to_string(),
            "a drag area's cd_s_m2 must be a finite number above zero, got 0 m2"
        );
        assert!(serde_json::from_str::<Box<dyn Recovery>>(r#"{"model":"drag_area","cd_s_m2":-1}"#).is_err());
        assert!(serde_json::from_str::<Box<dyn Recovery>>(r#"{"model":"drag_area","cd_s":1}"#).is_err());
    }
}
