//! A motor whose nozzle exit is known gains (p_test − p) A_exit over its thrust curve in thinner
//! air (hpr_models::motor::ambient_pressure_thrust_n); one without is flown as its curve says.

#![allow(clippy::unwrap_used)]

mod rocket_support;

use std::sync::Arc;

use hpr_api::AtmosphereContext;
use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_engine::motor::Motor;
use hpr_engine::rocket::Rocket;
use hpr_models::motor::{ThrustCurveMotor, THRUST_CURVE_TEST_PRESSURE_PA};

const EXIT_DIAMETER_M: f64 = 0.02;

fn with_exit(exit_m: Option<f64>) -> Rocket {
    let mut spec = rocket_support::h54().spec().clone();
    spec.nozzle_exit_diameter_m = exit_m;
    let mut rocket = rocket_support::first_rocket();
    rocket.set_motor(Motor::new(Arc::new(ThrustCurveMotor::new(spec).unwrap()), Some(10.0)).unwrap()).unwrap();
    rocket
}

fn fly(rocket: &Rocket, environment: &Environment, ambient_pressure_thrust: bool) -> Flight {
    let options = FlightOptions { interval_s: Some(0.05), ambient_pressure_thrust, ..FlightOptions::default() };
    Flight::new(rocket, environment, 2.0, options).unwrap()
}

#[test]
fn the_thrust_gains_the_pressure_difference_over_the_exit_while_it_burns() {
    // A high site (3 km, standard air at 70.1 kPa): the gain is about 31 kPa over the exit.
    let environment = Environment::new(32.99, -106.97, 3000.0).unwrap();
    let rocket = with_exit(Some(EXIT_DIAMETER_M));
    let flight = fly(&rocket, &environment, true);
    let curve = rocket_support::h54();
    let area_m2 = 0.25 * std::f64::consts::PI * EXIT_DIAMETER_M * EXIT_DIAMETER_M;
    let (times, thrusts) = (flight.column("time_s").unwrap(), flight.column("thrust_n").unwrap());
    let heights = flight.column("height_above_ground_m").unwrap();
    let mut checked = 0;
    for ((t, thrust), h) in times.iter().zip(&thrusts).zip(&heights) {
        let curve_n = curve.thrust_n(*t);
        if !(0.2..3.0).contains(t) || curve_n <= 0.0 {
            continue;
        }
        let height_m = 3000.0 + h;
        let p = environment.atmosphere().air(&AtmosphereContext { height_m }).unwrap().pressure_pa;
        let expected = curve_n + area_m2 * (THRUST_CURVE_TEST_PRESSURE_PA - p);
        assert!((thrust - expected).abs() < 1e-6 * expected, "at {t} s: {thrust} N, expected {expected} N");
        checked += 1;
    }
    assert!(checked > 20, "only {checked} rows of the burn checked");
    // The gain (about 10 N on 40-70 N) flies it higher than the curve alone.
    let as_measured = fly(&rocket, &environment, false);
    assert!(flight.apogee_m() > as_measured.apogee_m() + 10.0, "{} {}", flight.apogee_m(), as_measured.apogee_m());
}

#[test]
fn a_motor_without_a_known_exit_flies_its_curve_bit_for_bit() {
    let environment = Environment::new(32.99, -106.97, 3000.0).unwrap();
    let unknown = with_exit(None);
    let corrected = fly(&unknown, &environment, true);
    let as_measured = fly(&unknown, &environment, false);
    assert_eq!(corrected.apogee_m().to_bits(), as_measured.apogee_m().to_bits());
    // At the test's own pressure the exit changes nothing either.
    let sea = Environment::new(0.0, 0.0, 0.0).unwrap();
    let at_test = fly(&with_exit(Some(EXIT_DIAMETER_M)), &sea, true);
    let row = at_test.column("thrust_n").unwrap()[2];
    let curve_n = rocket_support::h54().thrust_n(at_test.column("time_s").unwrap()[2]);
    assert!((row - curve_n).abs() < 0.01, "{row} N against the curve's {curve_n} N at the pad");
}

#[test]
fn an_exit_wider_than_the_casing_is_refused() {
    let mut spec = rocket_support::h54().spec().clone();
    spec.nozzle_exit_diameter_m = Some(0.04);
    assert_eq!(
        ThrustCurveMotor::new(spec).unwrap_err().to_string(),
        "a motor's nozzle_exit_diameter_m must be at most its casing's diameter, 0.029 m, got 0.04 m"
    );
}
