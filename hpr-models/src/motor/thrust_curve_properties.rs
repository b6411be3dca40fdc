//! Property tests of the thrust-curve motor over random valid curves: its mass properties add
//! up and move the way the model says, whatever the curve.

use hpr_api::{Motor, MotorContext};
use proptest::prelude::*;

use super::thrust_curve::{ThrustCurveMotor, ThrustCurveSpec};

/// A valid spec: 2 to 40 points at increasing times, thrusts up to 5 kN, a casing heavier than
/// nothing.
fn specs() -> impl Strategy<Value = ThrustCurveSpec> {
    (
        proptest::collection::vec((0.001f64..0.5, 0.0f64..5000.0), 2..40),
        0.01f64..0.2,
        0.05f64..2.0,
        0.01f64..5.0,
        0.01f64..5.0,
    )
        .prop_filter("the curve delivers impulse", |(steps, ..)| steps.iter().any(|(_, thrust_n)| *thrust_n > 1.0))
        .prop_map(|(steps, diameter_m, length_m, propellant_mass_kg, casing_mass_kg)| {
            let mut time_s = 0.0;
            let points = steps
                .into_iter()
                .map(|(step_s, thrust_n)| {
                    time_s += step_s;
                    [time_s, thrust_n]
                })
                .collect();
            ThrustCurveSpec {
                manufacturer: "hpr".into(),
                designation: "random".into(),
                diameter_m,
                length_m,
                delays_s: Vec::new(),
                propellant_mass_kg,
                total_mass_kg: propellant_mass_kg + casing_mass_kg,
                points,
                source: None,
                nozzle_exit_diameter_m: None,
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn mass_falls_from_loaded_to_casing_as_impulse_is_delivered(spec in specs(), fractions in proptest::collection::vec(0.0f64..1.2, 1..20)) {
        let motor = ThrustCurveMotor::new(spec.clone()).unwrap();
        let casing_kg = spec.total_mass_kg - spec.propellant_mass_kg;
        let burn_s = motor.burn_time_s();
        let mut times_s: Vec<f64> = fractions.iter().map(|f| f * burn_s).collect();
        times_s.sort_by(f64::total_cmp);
        let mut previous_kg = spec.total_mass_kg;
        for time_s in times_s {
            let state = motor.state(&MotorContext { time_s }).unwrap();
            let tol_kg = 1e-12 * spec.total_mass_kg;
            prop_assert!(state.mass_kg <= previous_kg + tol_kg, "mass rose at {} s", time_s);
            prop_assert!(state.mass_kg >= casing_kg - tol_kg && state.mass_kg <= spec.total_mass_kg + tol_kg);
            // Propellant left is the impulse left, in proportion.
            let left = 1.0 - motor.impulse_delivered_ns(time_s) / motor.total_impulse_ns();
            prop_assert!((state.mass_kg - casing_kg - spec.propellant_mass_kg * left).abs() <= 1e-9 * spec.total_mass_kg);
            // Mass flow is thrust over the effective exhaust velocity.
            prop_assert!((state.mass_flow_kg_s - state.thrust_n / motor.exhaust_velocity_m_s()).abs() <= 1e-12 * (1.0 + state.mass_flow_kg_s));
            prop_assert!((state.cg_from_forward_end_m - spec.length_m / 2.0).abs() < 1e-15);
            prop_assert!(state.inertia_axial_kg_m2 > 0.0 && state.inertia_transverse_kg_m2 > 0.0);
            previous_kg = state.mass_kg;
        }
        let burnt = motor.state(&MotorContext { time_s: burn_s }).unwrap();
        prop_assert!((burnt.mass_kg - casing_kg).abs() <= 1e-12 * spec.total_mass_kg);
    }

    #[test]
    fn scaling_scales_impulse_and_time_as_asked(spec in specs(), impulse_scale in 0.5f64..1.5, burn_time_scale in 0.5f64..1.5) {
        let motor = ThrustCurveMotor::new(spec).unwrap();
        let scaled = motor.scaled(impulse_scale, burn_time_scale).unwrap();
        let tol = 1e-9;
        prop_assert!((scaled.total_impulse_ns() / motor.total_impulse_ns() - impulse_scale).abs() < tol);
        prop_assert!((scaled.burn_time_s() / motor.burn_time_s() - burn_time_scale).abs() < tol);
        prop_assert!((scaled.exhaust_velocity_m_s() / motor.exhaust_velocity_m_s() - 1.0).abs() < tol);
        let casing_kg = motor.info().total_mass_kg - motor.info().propellant_mass_kg;
        let scaled_casing_kg = scaled.info().total_mass_kg - scaled.info().propellant_mass_kg;
        prop_assert!((scaled_casing_kg - casing_kg).abs() < tol * motor.info().total_mass_kg);
    }

    #[test]
    fn any_curve_round_trips_through_json(spec in specs()) {
        let motor: Box<dyn Motor> = Box::new(ThrustCurveMotor::new(spec).unwrap());
        let json = serde_json::to_string(&motor).unwrap();
        let back: Box<dyn Motor> = serde_json::from_str(&json).unwrap();
        prop_assert_eq!(back.info(), motor.info());
    }
}
