//! Motors: the thrust-curve motor ([`ThrustCurveMotor`], registered as `thrust_curve`), the
//! mass model it carries its casing and propellant with, the hybrid or liquid motor
//! ([`HybridMotor`], `hybrid`) whose tanks and grains carry theirs, and impulse classes.
//!
//! A motor file reader (`hpr-formats`) turns a RASP `.eng` or RockSim `.rse` file into a
//! [`ThrustCurveSpec`]; [`ThrustCurveMotor::new`] checks it and builds the tables a flight
//! reads thrust and mass from.

mod ambient_pressure;
mod hybrid;
mod impulse_class;
mod linear_table;
mod mass_model;
mod propellant_parts;
mod thrust_curve;
#[cfg(test)]
mod thrust_curve_properties;

pub use ambient_pressure::{ambient_pressure_thrust_n, THRUST_CURVE_TEST_PRESSURE_PA};
pub use hybrid::{HybridMotor, HybridSpec};
pub use impulse_class::impulse_class;
pub use mass_model::MotorMassModel;
pub use propellant_parts::{GrainSpec, TankSpec};
pub use thrust_curve::{ThrustCurveMotor, ThrustCurveSpec};
