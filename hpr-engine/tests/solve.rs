//! A target solved for: ballast or a dimension that puts the nominal flight's apogee or margin on
//! a chosen value, on the bundled rocket and on RocketPy's Calisto.

#![allow(clippy::unwrap_used)]

mod rocket_support;

use hpr_engine::environment::Environment;
use hpr_engine::flight::{fly_summary, FlightOptions};
use hpr_engine::rocket::Rocket;
use hpr_engine::solve::{solve, varied_rocket, SolveOptions, Vary};
use hpr_formats::example;
use rocket_support::calisto::calisto;

fn bundled() -> (Rocket, Environment, FlightOptions) {
    (example::rocket().unwrap(), example::environment().unwrap(), example::flight_options())
}

fn apogee_with(rocket: &Rocket, site: &Environment, rail_m: f64, flight: &FlightOptions, vary: &Vary, v: f64) -> f64 {
    fly_summary(&varied_rocket(rocket, vary, v).unwrap(), site, rail_m, flight).unwrap().apogee_m
}

#[test]
fn nose_ballast_brings_the_bundled_rocket_down_to_a_chosen_apogee() {
    let (rocket, site, flight) = bundled();
    let nominal = fly_summary(&rocket, &site, example::RAIL_LENGTH_M, &flight).unwrap().apogee_m;
    let options = SolveOptions {
        target: "apogee_m".into(),
        value: nominal - 100.0,
        vary: Vary::nose_ballast(&rocket),
        bracket: (0.0, 1.0),
        tolerance: 0.5,
        max_flights: 30,
    };
    let solution = solve(&rocket, &site, example::RAIL_LENGTH_M, &flight, &options).unwrap();
    println!("{} kg of ballast in {} flights: {} m", solution.varied, solution.flights.len(), solution.achieved);
    assert!((solution.achieved - options.value).abs() <= 0.5);
    assert!(solution.varied > 0.0 && solution.varied < 1.0);
    // The two ends first, then Brent's steps; far fewer than bisection's 10 for this tolerance.
    assert_eq!((solution.flights[0].varied, solution.flights[1].varied), (0.0, 1.0));
    assert!(solution.flights.len() <= 8, "{:?}", solution.flights);
    // The answer flies again to the same apogee, and the rocket returned is that rocket.
    let again = apogee_with(&rocket, &site, example::RAIL_LENGTH_M, &flight, &options.vary, solution.varied);
    assert_eq!(again.to_bits(), solution.achieved.to_bits());
    assert_eq!(solution.summary.apogee_m.to_bits(), again.to_bits());
    assert!(solution.rocket.structure_mass().mass_kg > rocket.structure_mass().mass_kg + 0.9 * solution.varied);
}

#[test]
fn a_bracket_that_cannot_reach_the_target_says_what_its_ends_give() {
    let (rocket, site, flight) = bundled();
    let options = SolveOptions {
        target: "apogee_m".into(),
        value: 5000.0,
        vary: Vary::nose_ballast(&rocket),
        bracket: (0.0, 0.5),
        tolerance: 1.0,
        max_flights: 20,
    };
    let error = solve(&rocket, &site, example::RAIL_LENGTH_M, &flight, &options).unwrap_err().to_string();
    assert!(error.starts_with("no ballast_kg in [0, 0.5] puts apogee_m at 5000: it is "), "{error}");
    let wrong = SolveOptions { target: "apogee_ft".into(), ..options.clone() };
    let error = solve(&rocket, &site, example::RAIL_LENGTH_M, &flight, &wrong).unwrap_err().to_string();
    assert!(error.starts_with("a solve's target is one of apogee_m, "), "{error}");
    let outside = SolveOptions { vary: Vary::BallastKg { position_m: 9.0 }, ..options.clone() };
    let error = solve(&rocket, &site, example::RAIL_LENGTH_M, &flight, &outside).unwrap_err().to_string();
    assert!(error.starts_with("ballast goes inside the body, 0 to 1.120 m aft of the nose tip, got 9 m"), "{error}");
    let no_part = SolveOptions { vary: Vary::Parameter { path: "wings/span_m".into() }, ..options };
    let error = solve(&rocket, &site, example::RAIL_LENGTH_M, &flight, &no_part).unwrap_err().to_string();
    assert!(error.contains("starts with a part's name (") && error.ends_with("got `wings`"), "{error}");
}

#[test]
fn the_fin_span_that_gives_a_chosen_static_margin_off_the_rail() {
    let (rocket, site, flight) = bundled();
    let vary = Vary::Parameter { path: "fins/planform/span_m".into() };
    let options = SolveOptions {
        target: "static_margin_off_rail_cal".into(),
        value: 1.5,
        vary,
        bracket: (0.03, 0.1),
        tolerance: 0.005,
        max_flights: 30,
    };
    let solution = solve(&rocket, &site, example::RAIL_LENGTH_M, &flight, &options).unwrap();
    println!("span {} m in {} flights: {} cal", solution.varied, solution.flights.len(), solution.achieved);
    assert!((solution.achieved - 1.5).abs() <= 0.005);
    assert!(solution.varied > 0.03 && solution.varied < 0.1);
}

#[test]
fn calisto_carries_nose_ballast_down_to_ten_thousand_feet() {
    let rocket = calisto();
    let site = Environment::new(32.99, -106.97, 1400.0).unwrap();
    let flight = FlightOptions::default();
    // Calisto overrides its mass properties: the ballast goes into the overrides.
    let options = SolveOptions {
        target: "apogee_m".into(),
        value: 3048.0,
        vary: Vary::nose_ballast(&rocket),
        bracket: (0.0, 10.0),
        tolerance: 1.0,
        max_flights: 30,
    };
    let solution = solve(&rocket, &site, 5.2, &flight, &options).unwrap();
    println!("Calisto: {} kg in {} flights, {} m", solution.varied, solution.flights.len(), solution.achieved);
    assert!(solution.flights[0].outcome > 3048.0, "Calisto unballasted flies above the target");
    assert!((solution.achieved - 3048.0).abs() <= 1.0);
    let added_kg = solution.rocket.structure_mass().mass_kg - rocket.structure_mass().mass_kg;
    assert!((added_kg - solution.varied).abs() < 1e-12, "{added_kg}");
    // Weight in the nose moves the centre of mass forward: more margin.
    assert!(solution.rocket.structure_mass().cg_m < rocket.structure_mass().cg_m);
}
