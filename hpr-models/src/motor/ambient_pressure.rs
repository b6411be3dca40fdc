//! The thrust a nozzle gains in air thinner than the air its thrust curve was measured in.
//!
//! A nozzle's thrust is F = ṁ v_e + (p_e − p) A_exit: the momentum of the exhaust plus the
//! pressure of its exit plane (exit pressure p_e) against the air's (p) over the exit area
//! (Sutton & Biblarz, *Rocket Propulsion Elements*, 9th ed., 2017, §2.3 eq. 2-14). A static
//! test measures it at the test stand's pressure p_test; flown in air at p, with the same
//! chamber (and so the same ṁ, v_e and p_e while the nozzle flows full), the thrust is
//! F_test + (p_test − p) A_exit (the book's Motors chapter, "The motor model").

/// The air pressure a thrust curve is taken to be measured in, Pa: the standard sea-level
/// pressure (U.S. Standard Atmosphere 1976), as motor files (RASP `.eng`, RockSim `.rse`) do
/// not say where their static tests were fired.
pub const THRUST_CURVE_TEST_PRESSURE_PA: f64 = 101_325.0;

/// What a nozzle of `exit_area_m2` adds to its curve's `curve_thrust_n` in air at
/// `ambient_pressure_pa`, N: (p_test − p) A_exit while the motor burns (zero when the curve
/// gives no thrust), and never more than the curve's thrust either way, as the tail-off's
/// falling chamber pressure takes the exit pressure (and the nozzle's full flow) with it.
///
/// ```
/// use hpr_models::motor::{ambient_pressure_thrust_n, THRUST_CURVE_TEST_PRESSURE_PA};
/// let area = std::f64::consts::PI * 0.027 * 0.027;
/// let gain = ambient_pressure_thrust_n(area, THRUST_CURVE_TEST_PRESSURE_PA - 20_000.0, 1500.0);
/// assert!((gain - 20_000.0 * area).abs() < 1e-9);
/// assert_eq!(ambient_pressure_thrust_n(area, 50_000.0, 0.0), 0.0);
/// ```
pub fn ambient_pressure_thrust_n(exit_area_m2: f64, ambient_pressure_pa: f64, curve_thrust_n: f64) -> f64 {
    if !(curve_thrust_n > 0.0 && exit_area_m2 > 0.0) {
        return 0.0;
    }
    (exit_area_m2 * (THRUST_CURVE_TEST_PRESSURE_PA - ambient_pressure_pa)).clamp(-curve_thrust_n, curve_thrust_n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gain_is_the_pressure_difference_over_the_exit_and_no_more_than_the_thrust() {
        let area = 2.0e-3;
        // At the test's pressure nothing changes; thinner air adds, denser air takes away.
        assert_eq!(ambient_pressure_thrust_n(area, THRUST_CURVE_TEST_PRESSURE_PA, 800.0), 0.0);
        assert!((ambient_pressure_thrust_n(area, 71_325.0, 800.0) - 60.0).abs() < 1e-9);
        assert!((ambient_pressure_thrust_n(area, 106_325.0, 800.0) + 10.0).abs() < 1e-9);
        // A dying motor is not kept burning by the air: the gain stops at its thrust.
        assert_eq!(ambient_pressure_thrust_n(area, 1_325.0, 50.0), 50.0);
        assert_eq!(ambient_pressure_thrust_n(area, 1_325.0, 0.0), 0.0);
        assert_eq!(ambient_pressure_thrust_n(0.0, 1_325.0, 800.0), 0.0);
    }
}
