//! The neutral surface layer's logarithmic wind profile, `log_law`.

use hpr_api::{require_positive, HprError, Parameter, Result, Vector3, Wind, WindContext};
use serde::{Deserialize, Serialize};

use super::{height_above_ground_m, require_direction, require_wind_speed, FromDirection};

/// The logarithmic wind profile of a neutrally stratified surface layer:
/// v(h) = v_ref ln(h/z₀)/ln(h_ref/z₀), h the height above ground and z₀ the roughness length,
/// one direction at every height, calm at and below z₀. It is the von Kármán-Prandtl law
/// u = (u*/κ) ln(h/z₀) with the friction velocity u* fixed by the reference reading (R. B.
/// Stull, *An Introduction to Boundary Layer Meteorology*, Kluwer 1988, §9.7). Roughness
/// lengths (Davenport's classes, WMO Guide to Instruments and Methods of Observation, WMO-No. 8,
/// annex on exposure): 0.0002 m open sea, 0.005 m mud flats and snow, 0.03 m open flat terrain
/// (the default), 0.1 m low crops, 0.25 m high crops, 0.5 m parkland and bushes.
///
/// Range: the surface layer, some tens to a hundred or two metres above ground in neutral
/// air; above it, the profile keeps growing slowly where the real wind turns with height.
/// Units: m/s, m (above ground), degrees clockwise from north.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "LogLawWindConfig", into = "LogLawWindConfig")]
pub struct LogLawWind {
    config: LogLawWindConfig,
    direction: FromDirection,
    /// ln(h_ref/z₀), the profile's denominator, taken once.
    reference_log: f64,
}

/// The serde form of a [`LogLawWind`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LogLawWindConfig {
    /// Wind speed at the reference height, m/s, zero or more.
    pub reference_speed_m_s: f64,
    /// The reference height above ground, m, above the roughness length.
    #[serde(default = "ten_metres")]
    pub reference_height_m: f64,
    /// The roughness length z₀, m, above zero.
    #[serde(default = "open_terrain_m")]
    pub roughness_length_m: f64,
    /// Where the wind blows from, degrees clockwise from north.
    pub from_deg: f64,
}

fn ten_metres() -> f64 {
    10.0
}

fn open_terrain_m() -> f64 {
    0.03
}

hpr_api::register_model! {
    Wind, LogLawWind,
    name: "log_law",
    summary: "neutral surface-layer wind: speed grows as ln(height above ground / roughness length), one direction",
    source: "von Karman-Prandtl log law; R. B. Stull, An Introduction to Boundary Layer Meteorology (1988) 9.7; WMO-No. 8 roughness classes",
    parameters: [
        Parameter { name: "reference_speed_m_s", unit: "m/s", default: None, summary: "wind speed at the reference height" },
        Parameter { name: "reference_height_m", unit: "m", default: Some("10.0"), summary: "the reference height above ground" },
        Parameter { name: "roughness_length_m", unit: "m", default: Some("0.03"), summary: "the ground's roughness length z0 (0.03 open terrain)" },
        Parameter { name: "from_deg", unit: "deg", default: None, summary: "where the wind blows from, clockwise from north" },
    ],
    example: LogLawWind::new(LogLawWindConfig { reference_speed_m_s: 4.0, reference_height_m: 10.0, roughness_length_m: 0.03, from_deg: 270.0 })
        .expect("the example wind is valid"),
}

impl LogLawWind {
    /// The profile of `config`, checked.
    pub fn new(config: LogLawWindConfig) -> Result<Self> {
        Self::try_from(config)
    }

    /// Wind speed at `above_ground_m` metres above the ground, m/s.
    pub fn speed_m_s(&self, above_ground_m: f64) -> f64 {
        let config = &self.config;
        if above_ground_m <= config.roughness_length_m {
            return 0.0;
        }
        config.reference_speed_m_s * (above_ground_m / config.roughness_length_m).ln() / self.reference_log
    }
}

impl TryFrom<LogLawWindConfig> for LogLawWind {
    type Error = HprError;

    fn try_from(config: LogLawWindConfig) -> Result<Self> {
        require_wind_speed("log_law", "reference_speed_m_s", config.reference_speed_m_s)?;
        require_positive("the log_law wind's roughness_length_m", config.roughness_length_m, "m")?;
        require_positive("the log_law wind's reference_height_m", config.reference_height_m, "m")?;
        if config.reference_height_m <= config.roughness_length_m {
            return Err(HprError::invalid(format!(
                "the log_law wind's reference_height_m must be above its roughness_length_m ({} m), got {} m",
                hpr_api::readable_number(config.roughness_length_m),
                hpr_api::readable_number(config.reference_height_m)
            )));
        }
        require_direction("log_law", config.from_deg)?;
        Ok(Self {
            config,
            direction: FromDirection::new(config.from_deg),
            reference_log: (config.reference_height_m / config.roughness_length_m).ln(),
        })
    }
}

impl From<LogLawWind> for LogLawWindConfig {
    fn from(model: LogLawWind) -> Self {
        model.config
    }
}

#[typetag::serde(name = "log_law")]
impl Wind for LogLawWind {
    fn velocity_enu_m_s(&self, context: &WindContext) -> Result<Vector3> {
        let above_m = height_above_ground_m("log_law", context)?;
        Ok(self.direction.air_velocity_enu_m_s(self.speed_m_s(above_m)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wind() -> LogLawWind {
        LogLawWind::new(LogLawWindConfig {
            reference_speed_m_s: 5.0,
            reference_height_m: 10.0,
            roughness_length_m: 0.1,
            from_deg: 90.0,
        })
        .unwrap()
    }

    #[test]
    fn speed_grows_with_the_log_of_height_over_roughness() {
        let wind = wind();
        assert!((wind.speed_m_s(10.0) - 5.0).abs() < 1e-12);
        // ln(100/0.1)/ln(10/0.1) = 3/2 exactly.
        assert!((wind.speed_m_s(100.0) - 7.5).abs() < 1e-12);
        assert_eq!(wind.speed_m_s(0.1), 0.0);
        assert_eq!(wind.speed_m_s(-3.0), 0.0);
        // From the east: the air moves west.
        let context = WindContext { time_s: 0.0, height_m: 110.0, ground_elevation_m: 10.0 };
        let velocity = wind.velocity_enu_m_s(&context).unwrap();
        assert!((velocity.x + 7.5).abs() < 1e-12 && velocity.y.abs() < 1e-12);
    }

    #[test]
    fn a_reference_height_inside_the_roughness_is_refused() {
        let error = LogLawWind::new(LogLawWindConfig {
            reference_speed_m_s: 5.0,
            reference_height_m: 0.5,
            roughness_length_m: 1.0,
            from_deg: 0.0,
        })
        .unwrap_err();
        assert_eq!(
            error.to_string(),
            "the log_law wind's reference_height_m must be above its roughness_length_m (1 m), got 0.5 m"
        );
        let json = r#"{"model":"log_law","reference_speed_m_s":5,"roughness_length_m":0,"from_deg":0}"#;
        assert!(serde_json::from_str::<Box<dyn Wind>>(json).is_err());
    }
}
