//! The builder's motor: a thrust and mass model with the ejection delay it is flown with.

use std::sync::Arc;

use hpr_api::{HprError, MotorContext, MotorInfo, MotorState, Result};
use serde::{Deserialize, Serialize};

/// A motor as a rocket flies it: a model of its thrust and mass (a thrust curve from the
/// catalogue or a file, or a user's model) and the ejection delay chosen for this flight.
///
/// ```
/// # use std::sync::Arc;
/// # use hpr_engine::motor::Motor;
/// let model = Arc::new(hpr_models::motor::ThrustCurveMotor::example());
/// let motor = Motor::new(model, Some(10.0)).unwrap();
/// assert_eq!(motor.delay_s(), Some(10.0));
/// assert!(motor.total_impulse_ns() > 0.0);
/// ```
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Motor {
    /// The thrust and mass model (serialized with its registry name, e.g. an embedded thrust
    /// curve).
    model: Arc<dyn hpr_api::Motor>,
    /// Seconds from burnout to the ejection charge; `None` for no charge used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    delay_s: Option<f64>,
    /// The catalogue name it was found by, when it came from the catalogue (kept so a design
    /// names its motor; the model is stored too, so it reads back without the catalogue).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    catalog_name: Option<String>,
}

impl Motor {
    /// A motor from its model and an ejection delay, s (refused when negative or not finite).
    pub fn new(model: Arc<dyn hpr_api::Motor>, delay_s: Option<f64>) -> Result<Self> {
        if let Some(delay) = delay_s {
            if !(delay.is_finite() && delay >= 0.0) {
                return Err(HprError::invalid(format!(
                    "a motor's ejection delay must be a finite number of seconds, zero or more, got {delay} s"
                )));
            }
        }
        let info = model.info();
        for (name, value) in [("a motor's diameter", info.diameter_m), ("a motor's length", info.length_m)] {
            hpr_api::require_positive(name, value, "m")?;
        }
        Ok(Self { model, delay_s, catalog_name: None })
    }

    /// The same motor, marked as found in the catalogue under `name`.
    pub fn with_catalog_name(mut self, name: impl Into<String>) -> Self {
        self.catalog_name = Some(name.into());
        self
    }

    /// The same motor with another delay.
    pub fn with_delay(&self, delay_s: Option<f64>) -> Result<Self> {
        let mut motor = Self::new(self.model.clone(), delay_s)?;
        motor.catalog_name = self.catalog_name.clone();
        Ok(motor)
    }

    /// The model.
    pub fn model(&self) -> &Arc<dyn hpr_api::Motor> {
        &self.model
    }

    /// What the motor is: manufacturer, designation, dimensions, masses, impulse, burn time.
    pub fn info(&self) -> &MotorInfo {
        self.model.info()
    }

    /// The catalogue name, when it came from the catalogue.
    pub fn catalog_name(&self) -> Option<&str> {
        self.catalog_name.as_deref()
    }

    /// The designation (`H54`).
    pub fn designation(&self) -> &str {
        &self.info().designation
    }

    /// The ejection delay, s.
    pub fn delay_s(&self) -> Option<f64> {
        self.delay_s
    }

    /// Casing diameter, m.
    pub fn diameter_m(&self) -> f64 {
        self.info().diameter_m
    }

    /// Casing length, m.
    pub fn length_m(&self) -> f64 {
        self.info().length_m
    }

    /// Total impulse, N·s.
    pub fn total_impulse_ns(&self) -> f64 {
        self.info().total_impulse_ns
    }

    /// Propellant mass at ignition, kg.
    pub fn propellant_mass_kg(&self) -> f64 {
        self.info().propellant_mass_kg
    }

    /// Burn time, s.
    pub fn burn_time_s(&self) -> f64 {
        self.info().burn_time_s
    }

    /// Thrust alone at `time_s` since ignition, N (the same as [`Motor::state`]'s).
    pub fn thrust_n(&self, time_s: f64) -> Result<f64> {
        self.model.thrust_n(&MotorContext { time_s })
    }

    /// The nozzle exit's area, m² (zero when the model does not know it).
    pub fn nozzle_exit_area_m2(&self) -> f64 {
        self.model.nozzle_exit_area_m2()
    }

    /// What the air's pressure adds to the thrust at `time_s` since ignition, N
    /// ([`hpr_models::motor::ambient_pressure_thrust_n`]; zero when the exit is unknown).
    pub fn ambient_pressure_thrust_n(&self, time_s: f64, ambient_pressure_pa: f64) -> Result<f64> {
        let area_m2 = self.nozzle_exit_area_m2();
        if area_m2 <= 0.0 {
            return Ok(0.0);
        }
        Ok(hpr_models::motor::ambient_pressure_thrust_n(area_m2, ambient_pressure_pa, self.thrust_n(time_s)?))
    }

    /// Thrust and mass at `time_s` since ignition.
    pub fn state(&self, time_s: f64) -> Result<MotorState> {
        self.model.state(&MotorContext { time_s })
    }
}

impl PartialEq for Motor {
    /// Two motors are equal when their models serialize alike and their delays match.
    fn eq(&self, other: &Self) -> bool {
        self.delay_s == other.delay_s
            && self.catalog_name == other.catalog_name
            && serde_json::to_value(self.model.as_ref()).ok() == serde_json::to_value(other.model.as_ref()).ok()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_motor_keeps_its_delay_and_refuses_a_negative_one() {
        let model: Arc<dyn hpr_api::Motor> = Arc::new(hpr_models::motor::ThrustCurveMotor::example());
        let motor = Motor::new(model.clone(), Some(6.0)).unwrap().with_catalog_name("example");
        assert_eq!(motor.delay_s(), Some(6.0));
        assert_eq!(motor.catalog_name(), Some("example"));
        assert_eq!(motor.with_delay(None).unwrap().delay_s(), None);
        assert_eq!(motor.info().designation, motor.designation());
        let full = motor.state(-1.0).unwrap();
        let spent = motor.state(motor.burn_time_s() + 1.0).unwrap();
        assert!((full.mass_kg - spent.mass_kg - motor.propellant_mass_kg()).abs() < 1e-9);
        assert_eq!(
            Motor::new(model, Some(-2.0)).unwrap_err().to_string(),
            "a motor's ejection delay must be a finite number of seconds, zero or more, got -2 s"
        );
    }
}
