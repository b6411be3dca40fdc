//! Monte Carlo runs over an ensemble of profiles (a forecast's members): a member drawn per flight
//! from the flight's own generator, the same bit for bit on any thread count and in slices, the
//! other inputs drawn as without an ensemble, and each flight the flight of its member.

use hpr_engine::environment::Environment;
use hpr_engine::flight::Flight;
use hpr_engine::monte_carlo::{Dispersion, MonteCarlo, MonteCarloOptions, ENSEMBLE_MEMBER};
use hpr_formats::example;
use hpr_models::atmosphere::{ProfileAtmosphere, ProfileLevel};

/// A member of our own: air near the standard's, with a wind toward the east of `east_m_s`
/// growing with height (two members that differ only in their wind land apart).
fn member(name: &str, east_m_s: f64) -> ProfileAtmosphere {
    let levels = (0..=6)
        .map(|k| {
            let height_m = 1000.0 * f64::from(k);
            ProfileLevel {
                height_m,
                pressure_pa: 101_325.0 * (-height_m / 8400.0).exp(),
                temperature_k: 288.15 - 0.0065 * height_m,
                wind_east_m_s: east_m_s * (1.0 + height_m / 3000.0),
                wind_north_m_s: 1.0,
                specific_humidity: None,
            }
        })
        .collect();
    ProfileAtmosphere::new(name, levels).expect("a profile of our own")
}

fn members() -> Vec<ProfileAtmosphere> {
    vec![member("member 0", 0.0), member("member 1", 6.0), member("member 2", -6.0)]
}

fn ensemble_site() -> Environment {
    example::environment().expect("the example's site").with_ensemble(members()).expect("an ensemble of three")
}

fn options(runs: usize, seed: u64, dispersion: Dispersion) -> MonteCarloOptions {
    MonteCarloOptions { runs, seed, dispersion, flight: example::flight_options() }
}

fn scattered() -> Dispersion {
    Dispersion { impulse_sd_fraction: 0.03, wind_sd_fraction: 0.2, heading_sd_deg: 3.0, ..Dispersion::default() }
}

fn run_on_threads(threads: usize, options: &MonteCarloOptions) -> MonteCarlo {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a thread pool");
    let (rocket, site) = (example::rocket().expect("the example"), ensemble_site());
    pool.install(|| MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, options).expect("the run flies"))
}

#[test]
fn an_ensemble_run_draws_a_member_per_flight_bit_for_bit_on_any_thread_count_and_in_slices() {
    let options = options(12, 2026, scattered());
    let one = run_on_threads(1, &options);
    let two = run_on_threads(2, &options);
    assert_eq!(one.to_csv(), two.to_csv());
    assert_eq!(one.input_columns.last().map(String::as_str), Some(ENSEMBLE_MEMBER));
    assert!(one.to_csv().lines().nth(2).unwrap().contains(",parachute_1_lag_s,ensemble_member,"));
    let drawn = one.column(ENSEMBLE_MEMBER).unwrap();
    for member in [0.0, 1.0, 2.0] {
        assert!(drawn.contains(&member), "member {member} never drawn in {drawn:?}");
    }

    let (rocket, site) = (example::rocket().unwrap(), ensemble_site());
    let slices = [5..12, 0..5]
        .map(|range| MonteCarlo::run_slice(&rocket, &site, example::RAIL_LENGTH_M, &options, range).unwrap());
    assert_eq!(MonteCarlo::join(slices.into()).unwrap().to_csv(), one.to_csv());
    let texts = [0..7, 7..12].map(|range| {
        MonteCarlo::run_slice(&rocket, &site, example::RAIL_LENGTH_M, &options, range).unwrap().flights_json()
    });
    let nominal_only = MonteCarlo::run_slice(&rocket, &site, example::RAIL_LENGTH_M, &options, 0..0).unwrap();
    assert_eq!(nominal_only.join_flights_json(&texts).unwrap().to_csv(), one.to_csv());

    let mut bytes = Vec::new();
    let streamed =
        MonteCarlo::run_streamed_in_blocks(&rocket, &site, example::RAIL_LENGTH_M, &options, 5, &mut bytes, &|| {})
            .unwrap();
    assert_eq!(String::from_utf8(bytes).unwrap(), one.to_csv());
    assert_eq!(streamed.figures.sensitivity(), one.sensitivity());
}

#[test]
fn the_other_inputs_are_drawn_as_without_an_ensemble_and_each_flight_is_its_members() {
    let options = options(6, 7, scattered());
    let rocket = example::rocket().unwrap();
    let site = ensemble_site();
    let run = MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, &options).unwrap();
    let apogee = run.outcome_columns.iter().position(|c| c == "apogee_m").unwrap();
    for flight in &run.flights {
        let (member, others) = flight.inputs.split_last().unwrap();
        assert_eq!(others, MonteCarlo::drawn_inputs(&rocket, &options, flight.index).as_slice());
        // The flight at its own inputs, its member chosen by the last, is the run's flight.
        let again = MonteCarlo::fly_inputs(&rocket, &site, example::RAIL_LENGTH_M, &options, &flight.inputs).unwrap();
        assert_eq!(again.apogee_m.to_bits(), flight.outcomes[apogee].to_bits(), "flight {}", flight.index);
        let alone = site.clone().with_ensemble_member(*member as usize).unwrap();
        let unscattered = MonteCarloOptions { dispersion: Dispersion::default(), ..options.clone() };
        let inputs_alone = MonteCarlo::drawn_inputs(&rocket, &unscattered, flight.index);
        let member_flight =
            MonteCarlo::fly_inputs(&rocket, &alone, example::RAIL_LENGTH_M, &unscattered, &inputs_alone).unwrap();
        let nominal = Flight::new(&rocket, &alone, example::RAIL_LENGTH_M, example::flight_options()).unwrap();
        assert_eq!(member_flight.apogee_m.to_bits(), nominal.summary().apogee_m.to_bits());
    }
    let wrong = [&run.flights[0].inputs[..run.flights[0].inputs.len() - 1], &[3.0]].concat();
    let error = MonteCarlo::fly_inputs(&rocket, &site, example::RAIL_LENGTH_M, &options, &wrong).unwrap_err();
    assert_eq!(error.to_string(), "the ensemble member must be a whole number from 0 to 2, got 3");
    // A label is not a slope: the member is left out of the sensitivity's plane.
    assert!(!run.sensitivity().inputs.iter().any(|input| input == ENSEMBLE_MEMBER));
}

#[test]
fn the_members_winds_spread_the_landings_and_the_nominal_flight_is_the_first_members() {
    let run = run_on_threads(2, &options(9, 3, Dispersion::default()));
    let east = run.column("landing_east_m").unwrap();
    let member = run.column(ENSEMBLE_MEMBER).unwrap();
    let mean_east = |m: f64| {
        let picked: Vec<f64> = east.iter().zip(&member).filter(|(_, k)| **k == m).map(|(e, _)| *e).collect();
        assert!(!picked.is_empty(), "member {m} flew no flight");
        picked.iter().sum::<f64>() / picked.len() as f64
    };
    // Member 1 blows toward the east, member 2 toward the west: the landings follow.
    assert!(mean_east(2.0) + 100.0 < mean_east(0.0) && mean_east(0.0) + 100.0 < mean_east(1.0));
    let first = ensemble_site().with_ensemble_member(0).unwrap();
    let rocket = example::rocket().unwrap();
    let nominal = Flight::new(&rocket, &first, example::RAIL_LENGTH_M, example::flight_options()).unwrap();
    assert_eq!(run.nominal, *nominal.summary());
}

#[test]
fn a_single_flight_refuses_an_ensemble_and_a_member_out_of_range_is_named() {
    let rocket = example::rocket().unwrap();
    let error = Flight::new(&rocket, &ensemble_site(), example::RAIL_LENGTH_M, example::flight_options()).unwrap_err();
    assert_eq!(
        error.to_string(),
        "the environment holds 3 ensemble members of a weather file: a flight flies one (choose an ensemble member), a Monte Carlo run draws one per flight"
    );
    let error = ensemble_site().with_ensemble_member(3).unwrap_err();
    assert_eq!(error.to_string(), "ensemble member 3 asked for, but the ensemble holds 3 (0 to 2)");
    let error = example::environment().unwrap().with_ensemble(vec![member("alone", 0.0)]).unwrap_err();
    assert_eq!(error.to_string(), "an ensemble needs at least two members, got 1");
}

#[test]
fn a_wind_given_after_the_ensemble_replaces_every_members_wind_but_not_their_air() {
    let calm = ensemble_site().with_constant_wind(0.0, 0.0).unwrap();
    assert_eq!(calm.ensemble().map(<[_]>::len), Some(3), "the members' air still drawn");
    let member_one = calm.clone().with_ensemble_member(1).unwrap();
    assert_eq!(member_one.wind_description(), "0 m/s from 0°");
    assert!(member_one.atmosphere_description().contains("member 1"), "{}", member_one.atmosphere_description());
    // Air and wind both replaced: nothing of the ensemble is left to draw.
    let standard = calm.with_atmosphere_named("ussa1976", serde_json::json!({})).unwrap();
    assert!(standard.ensemble().is_none());
    // An ensemble travels through the environment's JSON.
    let site = ensemble_site();
    let back = Environment::from_json(&site.to_json().unwrap()).unwrap();
    assert_eq!(back.ensemble(), site.ensemble());
}
