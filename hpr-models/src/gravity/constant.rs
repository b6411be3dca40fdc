//! One acceleration of gravity everywhere, straight down: `constant`.

use hpr_api::{require_positive, Gravity, GravityContext, HprError, Parameter, Result, Vector3};
use serde::{Deserialize, Serialize};

/// Gravity of one size `g_m_s2` at every height and latitude, along the launch frame's −z: the
/// flat-Earth textbook model, and what a RocketPy script flies with `gravity=9.81` or the
/// standard gravity 9.806 65 m/s² (CGPM, 3rd General Conference, 1901, which defined it). Next to
/// WGS 84 normal gravity it leaves out the weakening with height (0.03% per km) and the change
/// with latitude (0.5% from equator to pole), so it is for matching another program or a hand
/// calculation, not for the best prediction.
///
/// Range: any position; `g_m_s2` from 1 to 30 m/s² (a typo's order of magnitude is refused).
/// Units: m/s² (the up component of the answer is −g).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ConstantGravityConfig", into = "ConstantGravityConfig")]
pub struct ConstantGravity {
    g_m_s2: f64,
}

/// The serde form of a [`ConstantGravity`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstantGravityConfig {
    /// The acceleration of gravity, m/s² (9.806 65 when absent).
    #[serde(default = "standard_gravity_m_s2")]
    pub g_m_s2: f64,
}

/// The standard acceleration of gravity, m/s².
pub const STANDARD_GRAVITY_M_S2: f64 = 9.806_65;

fn standard_gravity_m_s2() -> f64 {
    STANDARD_GRAVITY_M_S2
}

hpr_api::register_model! {
    Gravity, ConstantGravity,
    name: "constant",
    summary: "one acceleration of gravity everywhere, straight down (9.80665 m/s² unless given)",
    source: "the standard acceleration of gravity, 3rd CGPM (1901)",
    parameters: [
        Parameter { name: "g_m_s2", unit: "m/s²", default: Some("9.80665"), summary: "the acceleration of gravity" },
    ],
    example: ConstantGravity::new(9.81).expect("the example gravity is valid"),
}

impl ConstantGravity {
    /// Gravity of `g_m_s2` (1 to 30 m/s²).
    pub fn new(g_m_s2: f64) -> Result<Self> {
        Self::try_from(ConstantGravityConfig { g_m_s2 })
    }

    /// The acceleration of gravity, m/s².
    pub fn g_m_s2(&self) -> f64 {
        self.g_m_s2
    }
}

impl TryFrom<ConstantGravityConfig> for ConstantGravity {
    type Error = HprError;

    fn try_from(config: ConstantGravityConfig) -> Result<Self> {
        let g_m_s2 = require_positive("the constant gravity's g_m_s2", config.g_m_s2, "m/s²")?;
        if !(1.0..=30.0).contains(&g_m_s2) {
            return Err(HprError::invalid(format!(
                "the constant gravity's g_m_s2 must be from 1 to 30 m/s², got {} m/s²",
                hpr_api::readable_number(g_m_s2)
            )));
        }
        Ok(Self { g_m_s2 })
    }
}

impl From<ConstantGravity> for ConstantGravityConfig {
    fn from(model: ConstantGravity) -> Self {
        Self { g_m_s2: model.g_m_s2 }
    }
}

#[typetag::serde(name = "constant")]
impl Gravity for ConstantGravity {
    fn acceleration_enu_m_s2(&self, _context: &GravityContext) -> Result<Vector3> {
        Ok(Vector3::new(0.0, 0.0, -self.g_m_s2))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hpr_api::Site;

    #[test]
    fn it_pulls_down_with_its_own_size_everywhere() {
        let gravity = ConstantGravity::new(9.81).unwrap();
        let site = Site { latitude_deg: 60.0, longitude_deg: 10.0, elevation_m: 400.0 };
        for position_enu_m in [Vector3::zeros(), Vector3::new(3_000.0, -800.0, 12_000.0)] {
            let g = gravity.acceleration_enu_m_s2(&GravityContext { site, position_enu_m }).unwrap();
            assert_eq!(g, Vector3::new(0.0, 0.0, -9.81));
        }
        let standard: Box<dyn Gravity> = serde_json::from_str(r#"{"model":"constant"}"#).unwrap();
        let g = standard.acceleration_enu_m_s2(&GravityContext { site, position_enu_m: Vector3::zeros() }).unwrap();
        assert_eq!(g.z, -9.806_65);
    }

    #[test]
    fn a_size_out_of_range_is_refused() {
        assert_eq!(
            ConstantGravity::new(981.0).unwrap_err().to_string(),
            "the constant gravity's g_m_s2 must be from 1 to 30 m/s², got 981 m/s²"
        );
        assert_eq!(
            ConstantGravity::new(-9.8).unwrap_err().to_string(),
            "the constant gravity's g_m_s2 must be a finite number above zero, got -9.8 m/s²"
        );
    }
}
