//! One wind at every height, `constant`.

use hpr_api::{HprError, Parameter, Result, Vector3, Wind, WindContext};
use serde::{Deserialize, Serialize};

use super::{air_velocity_enu_m_s, require_direction, require_wind_speed};

/// The same wind at every height and time: `speed_m_s` from `from_deg` (clockwise from north).
/// The simplest model and what a launch report's single wind reading gives; real wind usually
/// strengthens with height ([`super::PowerLawWind`], [`super::LogLawWind`]).
///
/// Source: none beyond the reading itself (a pad anemometer, a forecast's surface wind). Range:
/// any height and time, but it stands for the real wind only near the height it was measured
/// at, typically the first few hundred metres of a flight. Units: m/s, degrees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ConstantWindConfig", into = "ConstantWindConfig")]
pub struct ConstantWind {
    speed_m_s: f64,
    from_deg: f64,
    velocity_enu_m_s: Vector3,
}

/// The serde form of a [`ConstantWind`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstantWindConfig {
    /// Wind speed, m/s, zero or more.
    pub speed_m_s: f64,
    /// Where it blows from, degrees clockwise from north.
    pub from_deg: f64,
}

hpr_api::register_model! {
    Wind, ConstantWind,
    name: "constant",
    summary: "the same wind speed and direction at every height",
    source: "none: a single wind reading",
    parameters: [
        Parameter { name: "speed_m_s", unit: "m/s", default: None, summary: "wind speed" },
        Parameter { name: "from_deg", unit: "deg", default: None, summary: "where the wind blows from, clockwise from north" },
    ],
    example: ConstantWind::new(5.0, 270.0).expect("the example wind is valid"),
}

impl ConstantWind {
    /// A wind of `speed_m_s` (zero or more) from `from_deg`.
    pub fn new(speed_m_s: f64, from_deg: f64) -> Result<Self> {
        Self::try_from(ConstantWindConfig { speed_m_s, from_deg })
    }

    /// Calm air.
    pub fn calm() -> Self {
        Self { speed_m_s: 0.0, from_deg: 0.0, velocity_enu_m_s: Vector3::zeros() }
    }

    /// The wind speed, m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.speed_m_s
    }

    /// Where it blows from, degrees clockwise from north.
    pub fn from_deg(&self) -> f64 {
        self.from_deg
    }
}

impl TryFrom<ConstantWindConfig> for ConstantWind {
    type Error = HprError;

    fn try_from(config: ConstantWindConfig) -> Result<Self> {
        let speed_m_s = require_wind_speed("constant", "speed_m_s", config.speed_m_s)?;
        let from_deg = require_direction("constant", config.from_deg)?;
        Ok(Self { speed_m_s, from_deg, velocity_enu_m_s: air_velocity_enu_m_s(speed_m_s, from_deg) })
    }
}

impl From<ConstantWind> for ConstantWindConfig {
    fn from(model: ConstantWind) -> Self {
        Self { speed_m_s: model.speed_m_s, from_deg: model.from_deg }
    }
}

#[typetag::serde(name = "constant")]
impl Wind for ConstantWind {
    fn velocity_enu_m_s(&self, _context: &WindContext) -> Result<Vector3> {
        Ok(self.velocity_enu_m_s)
    }

    fn steady_velocity_enu_m_s(&self) -> Option<Vector3> {
        Some(self.velocity_enu_m_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_velocity_everywhere() {
        let wind = ConstantWind::new(5.0, 270.0).unwrap();
        for height_m in [0.0, 1_400.0, 30_000.0] {
            let context = WindContext { time_s: 3.0, height_m, ground_elevation_m: 1_400.0 };
            let velocity = wind.velocity_enu_m_s(&context).unwrap();
            assert!((velocity.x - 5.0).abs() < 1e-12 && velocity.y.abs() < 1e-12);
            assert_eq!(wind.steady_velocity_enu_m_s(), Some(velocity));
        }
        let calm =
            ConstantWind::calm().velocity_enu_m_s(&WindContext { time_s: 0.0, height_m: 0.0, ground_elevation_m: 0.0 });
        assert_eq!(calm.unwrap(), Vector3::zeros());
    }

    #[test]
    fn bad_parameters_are_refused() {
        assert_eq!(
            ConstantWind::new(-1.0, 0.0).unwrap_err().to_string(),
            "the constant wind's speed_m_s must be a finite number, zero or more, got -1 m/s"
        );
        assert_eq!(
            ConstantWind::new(1.0, f64::NAN).unwrap_err().to_string(),
            "the constant wind's from_deg must be from -360 to 360 degrees, got NaN deg"
        );
        let json = r#"{"model":"constant","speed_m_s":3,"from_deg":90,"gusts":2}"#;
        assert!(serde_json::from_str::<Box<dyn Wind>>(json).is_err());
    }
}
