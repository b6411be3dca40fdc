//! Wind speed growing as a power of the height above ground, `power_law`.

use hpr_api::{require_positive, HprError, Parameter, Result, Vector3, Wind, WindContext};
use serde::{Deserialize, Serialize};

use super::{height_above_ground_m, require_direction, require_wind_speed, FromDirection};

/// The wind-profile power law (Hellmann): v(h) = v_ref (h/h_ref)^α with h the height above
/// ground, one direction at every height, calm at and below the ground. The exponent α is 1/7
/// (0.143) over open level ground in neutral air, the classic value; about 0.1 over open water,
/// 0.25 to 0.4 over towns and in stable (night) air (Peterson & Hennessey, "On the use of power
/// laws for estimates of wind power potential", J. Appl. Meteorol. 17, 390-394, 1978).
///
/// Range: the atmospheric surface and mixed layer, a few hundred metres over the reference
/// height; above it the law keeps growing while the real wind turns toward the geostrophic
/// wind, so for flights far above 1 km prefer [`super::LayersWind`] from a sounding. Units:
/// m/s, m (above ground), degrees clockwise from north.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "PowerLawWindConfig", into = "PowerLawWindConfig")]
pub struct PowerLawWind {
    config: PowerLawWindConfig,
    direction: FromDirection,
}

/// The serde form of a [`PowerLawWind`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PowerLawWindConfig {
    /// Wind speed at the reference height, m/s, zero or more.
    pub reference_speed_m_s: f64,
    /// The reference height above ground, m (10 m for a standard anemometer).
    #[serde(default = "ten_metres")]
    pub reference_height_m: f64,
    /// The exponent α, from 0 to 1.
    #[serde(default = "one_seventh")]
    pub exponent: f64,
    /// Where the wind blows from, degrees clockwise from north.
    pub from_deg: f64,
}

fn ten_metres() -> f64 {
    10.0
}

fn one_seventh() -> f64 {
    1.0 / 7.0
}

hpr_api::register_model! {
    Wind, PowerLawWind,
    name: "power_law",
    summary: "wind speed growing as (height above ground / reference height)^exponent, one direction",
    source: "Hellmann power law; Peterson & Hennessey, J. Appl. Meteorol. 17 (1978) 390-394",
    parameters: [
        Parameter { name: "reference_speed_m_s", unit: "m/s", default: None, summary: "wind speed at the reference height" },
        Parameter { name: "reference_height_m", unit: "m", default: Some("10.0"), summary: "the reference height above ground" },
        Parameter { name: "exponent", unit: "1", default: Some("0.14285714285714285"), summary: "the power-law exponent (1/7 over open ground)" },
        Parameter { name: "from_deg", unit: "deg", default: None, summary: "where the wind blows from, clockwise from north" },
    ],
    example: PowerLawWind::new(PowerLawWindConfig { reference_speed_m_s: 4.0, reference_height_m: 10.0, exponent: 1.0 / 7.0, from_deg: 270.0 })
        .expect("the example wind is valid"),
}

impl PowerLawWind {
    /// The profile of `config`, checked.
    pub fn new(config: PowerLawWindConfig) -> Result<Self> {
        Self::try_from(config)
    }

    /// Wind speed at `above_ground_m` metres above the ground, m/s.
    pub fn speed_m_s(&self, above_ground_m: f64) -> f64 {
        if above_ground_m <= 0.0 {
            return 0.0;
        }
        let config = &self.config;
        config.reference_speed_m_s * (above_ground_m / config.reference_height_m).powf(config.exponent)
    }
}

impl TryFrom<PowerLawWindConfig> for PowerLawWind {
    type Error = HprError;

    fn try_from(config: PowerLawWindConfig) -> Result<Self> {
        require_wind_speed("power_law", "reference_speed_m_s", config.reference_speed_m_s)?;
        require_positive("the power_law wind's reference_height_m", config.reference_height_m, "m")?;
        if !(config.exponent.is_finite() && (0.0..=1.0).contains(&config.exponent)) {
            return Err(HprError::invalid(format!(
                "the power_law wind's exponent must be from 0 to 1, got {}",
                config.exponent
            )));
        }
        require_direction("power_law", config.from_deg)?;
        Ok(Self { config, direction: FromDirection::new(config.from_deg) })
    }
}

impl From<PowerLawWind> for PowerLawWindConfig {
    fn from(model: PowerLawWind) -> Self {
        model.config
    }
}

#[typetag::serde(name = "power_law")]
impl Wind for PowerLawWind {
    fn velocity_enu_m_s(&self, context: &WindContext) -> Result<Vector3> {
        let above_m = height_above_ground_m("power_law", context)?;
        Ok(self.direction.air_velocity_enu_m_s(self.speed_m_s(above_m)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wind(exponent: f64) -> PowerLawWind {
        PowerLawWind::new(PowerLawWindConfig {
            reference_speed_m_s: 4.0,
            reference_height_m: 10.0,
            exponent,
            from_deg: 180.0,
        })
        .unwrap()
    }

    #[test]
    fn speed_follows_the_power_of_height_above_ground() {
        let wind = wind(1.0 / 7.0);
        let at = |height_m: f64| {
            wind.velocity_enu_m_s(&WindContext { time_s: 0.0, height_m, ground_elevation_m: 1_400.0 }).unwrap()
        };
        // From the south: the air moves north.
        let reference = at(1_410.0);
        assert!(reference.x.abs() < 1e-12 && (reference.y - 4.0).abs() < 1e-12);
        assert!((at(2_040.0).y - 4.0 * 64.0_f64.powf(1.0 / 7.0)).abs() < 1e-12);
        assert_eq!(at(1_400.0).norm(), 0.0);
        assert_eq!(at(1_300.0).norm(), 0.0);
    }

    #[test]
    fn exponent_zero_is_a_constant_wind() {
        assert_eq!(wind(0.0).speed_m_s(500.0), 4.0);
        assert_eq!(wind(0.0).speed_m_s(0.5), 4.0);
    }

    #[test]
    fn defaults_and_bad_parameters() {
        let model: Box<dyn Wind> =
            serde_json::from_str(r#"{"model":"power_law","reference_speed_m_s":5,"from_deg":0}"#).unwrap();
        let text = serde_json::to_string(&model).unwrap();
        assert!(
            text.contains(r#""reference_height_m":10.0"#) && text.contains(r#""exponent":0.14285714285714285"#),
            "{text}"
        );
        let bad = |exponent: f64, reference_height_m: f64| {
            PowerLawWind::new(PowerLawWindConfig {
                reference_speed_m_s: 1.0,
                reference_height_m,
                exponent,
                from_deg: 0.0,
            })
            .unwrap_err()
            .to_string()
        };
        assert_eq!(bad(1.5, 10.0), "the power_law wind's exponent must be from 0 to 1, got 1.5");
        assert_eq!(
            bad(0.2, 0.0),
            "the power_law wind's reference_height_m must be a finite number above zero, got 0 m"
        );
        let context = WindContext { time_s: 0.0, height_m: f64::NAN, ground_elevation_m: 0.0 };
        assert!(wind(0.2).velocity_enu_m_s(&context).is_err());
    }
}
