//! The twelve standard deviations a Monte Carlo run scatters its inputs by.

use hpr_api::{HprError, Result};
use serde::{Deserialize, Serialize};

/// One standard deviation per uncertain input, each meaning exactly what the user's page says.
/// Zero (the default) leaves an input unscattered.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Dispersion {
    /// Each stage's mass without its motors, as a fraction of it.
    pub mass_sd_fraction: f64,
    /// Each stage's centre of mass along the axis, m.
    pub cg_sd_m: f64,
    /// The rocket's zero-lift drag coefficient, as a fraction of it.
    pub drag_sd_fraction: f64,
    /// Each motor's total impulse, as a fraction of it (its propellant mass scales with it).
    pub impulse_sd_fraction: f64,
    /// Each motor's burn time, as a fraction of it, at the same impulse.
    pub burn_time_sd_fraction: f64,
    /// Each motor's ejection delay, s.
    pub delay_sd_s: f64,
    /// The wind's speed at every height, as a fraction of it.
    pub wind_sd_fraction: f64,
    /// The wind's direction, degrees.
    pub wind_from_sd_deg: f64,
    /// The rail's angle above the horizon, degrees.
    pub inclination_sd_deg: f64,
    /// The rail's heading, degrees.
    pub heading_sd_deg: f64,
    /// Each parachute's lag after its trigger, s.
    pub deployment_lag_sd_s: f64,
    /// The ignition delay of each motor lit after launch (an upper stage's, an air start's)
    /// after its event, s.
    pub ignition_delay_sd_s: f64,
}

impl Dispersion {
    /// The standard deviations by name, in the order of the user's page.
    pub fn named(&self) -> [(&'static str, f64); 12] {
        [
            ("mass_sd_fraction", self.mass_sd_fraction),
            ("cg_sd_m", self.cg_sd_m),
            ("drag_sd_fraction", self.drag_sd_fraction),
            ("impulse_sd_fraction", self.impulse_sd_fraction),
            ("burn_time_sd_fraction", self.burn_time_sd_fraction),
            ("delay_sd_s", self.delay_sd_s),
            ("wind_sd_fraction", self.wind_sd_fraction),
            ("wind_from_sd_deg", self.wind_from_sd_deg),
            ("inclination_sd_deg", self.inclination_sd_deg),
            ("heading_sd_deg", self.heading_sd_deg),
            ("deployment_lag_sd_s", self.deployment_lag_sd_s),
            ("ignition_delay_sd_s", self.ignition_delay_sd_s),
        ]
    }

    /// Checks every standard deviation is finite and not negative, naming the first that is not.
    pub fn validate(&self) -> Result<()> {
        for (name, value) in self.named() {
            if !(value.is_finite() && value >= 0.0) {
                return Err(HprError::invalid(format!(
                    "{name} must be a finite standard deviation, zero or more, got {value}"
                )));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_negative_or_non_finite_deviation_is_named() {
        let negative = Dispersion { wind_sd_fraction: -0.1, ..Default::default() };
        assert_eq!(
            negative.validate().unwrap_err().to_string(),
            "wind_sd_fraction must be a finite standard deviation, zero or more, got -0.1"
        );
        let nan = Dispersion { heading_sd_deg: f64::NAN, ..Default::default() };
        assert!(nan.validate().unwrap_err().to_string().starts_with("heading_sd_deg must be"));
        assert!(Dispersion::default().validate().is_ok());
    }
}
