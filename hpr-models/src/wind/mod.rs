//! Models of the wind, implementing [`hpr_api::Wind`]: the air's velocity in the launch site's
//! east-north-up frame, the way the air moves. Directions are given the meteorological way, as
//! where the wind blows from, in degrees clockwise from north: a wind from 270° (the west)
//! moves the air east.
//!
//! - [`ConstantWind`] (`constant`): one speed and direction at every height.
//! - [`PowerLawWind`] (`power_law`): speed growing as a power of the height above ground.
//! - [`LogLawWind`] (`log_law`): the neutral surface layer's logarithmic profile.
//! - [`LayersWind`] (`layers`): a table of heights with speed and direction, interpolated.
//! - [`ProfileWind`] (`profile`): a weather profile's east and north components at levels.

mod constant;
mod layers;
mod log_law;
mod power_law;
mod profile;

pub use constant::{ConstantWind, ConstantWindConfig};
pub use layers::{HeightReference, LayersWind, LayersWindConfig, WindLayer};
pub use log_law::{LogLawWind, LogLawWindConfig};
pub use power_law::{PowerLawWind, PowerLawWindConfig};
pub use profile::{ProfileWind, ProfileWindConfig, ProfileWindLevel};

use hpr_api::{require_non_negative, HprError, Result, Vector3, WindContext};

/// The air's velocity, m/s east-north-up, for a wind of `speed_m_s` from `from_deg` (clockwise
/// from north): it moves toward `from_deg` + 180°.
pub fn air_velocity_enu_m_s(speed_m_s: f64, from_deg: f64) -> Vector3 {
    FromDirection::new(from_deg).air_velocity_enu_m_s(speed_m_s)
}

/// A from-direction with its sine and cosine worked out once, for models asked about the same
/// direction at every call (a flight asks the wind several times per integrator step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FromDirection {
    sin: f64,
    cos: f64,
}

impl FromDirection {
    /// The direction `from_deg`, clockwise from north.
    pub(crate) fn new(from_deg: f64) -> Self {
        let (sin, cos) = from_deg.to_radians().sin_cos();
        Self { sin, cos }
    }

    /// The air's velocity for a wind of `speed_m_s` from this direction, m/s ENU.
    pub(crate) fn air_velocity_enu_m_s(self, speed_m_s: f64) -> Vector3 {
        Vector3::new(-speed_m_s * self.sin, -speed_m_s * self.cos, 0.0)
    }
}

/// Checks a from-direction is finite, naming the model.
pub(crate) fn require_direction(model: &str, from_deg: f64) -> Result<f64> {
    // Past a turn either way it is no direction anyone meant (a mistyped number).
    if from_deg.is_finite() && from_deg.abs() <= 360.0 {
        Ok(from_deg)
    } else {
        Err(HprError::invalid(format!(
            "the {model} wind's from_deg must be from -360 to 360 degrees, got {} deg",
            hpr_api::readable_number(from_deg)
        )))
    }
}

/// The fastest wind a model may be given at its reference height, m/s: the strongest gust
/// measured at the ground is 113 m/s (Barrow Island, 1996, in the World Meteorological
/// Organization's archive of weather extremes), and a faster wind is a mistyped number, not
/// weather.
pub const MAX_WIND_SPEED_M_S: f64 = 150.0;

/// A wind model's speed parameter `name`, checked zero or more and at most
/// [`MAX_WIND_SPEED_M_S`].
pub(crate) fn require_wind_speed(model: &str, name: &str, speed_m_s: f64) -> Result<f64> {
    require_non_negative(&format!("the {model} wind's {name}"), speed_m_s, "m/s")?;
    if speed_m_s > MAX_WIND_SPEED_M_S {
        return Err(HprError::invalid(format!(
            "the {model} wind's {name} must be at most {MAX_WIND_SPEED_M_S} m/s, faster than any wind measured at the ground, got {} m/s",
            hpr_api::readable_number(speed_m_s)
        )));
    }
    Ok(speed_m_s)
}

/// The context's height above the ground, m, checked finite.
pub(crate) fn height_above_ground_m(model: &str, context: &WindContext) -> Result<f64> {
    let above_m = context.height_m - context.ground_elevation_m;
    if above_m.is_finite() {
        Ok(above_m)
    } else {
        Err(HprError::Model(format!(
            "the {model} wind needs finite heights, got {} m above sea level over ground at {} m",
            context.height_m, context.ground_elevation_m
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_west_wind_moves_the_air_east_and_a_north_wind_south() {
        let west = air_velocity_enu_m_s(5.0, 270.0);
        assert!((west.x - 5.0).abs() < 1e-12 && west.y.abs() < 1e-12 && west.z == 0.0);
        let north = air_velocity_enu_m_s(3.0, 0.0);
        assert!(north.x.abs() < 1e-12 && (north.y + 3.0).abs() < 1e-12);
        let north_east = air_velocity_enu_m_s(2.0_f64.sqrt(), 45.0);
        assert!((north_east.x + 1.0).abs() < 1e-12 && (north_east.y + 1.0).abs() < 1e-12);
    }
}
