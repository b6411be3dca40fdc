//! Monte Carlo runs of the bundled example rocket: determinism over threads, slices, each input
//! scattering what it says, and failures kept.

use hpr_engine::monte_carlo::{Dispersion, FailedAt, MonteCarlo, MonteCarloOptions};
use hpr_formats::example;

fn options(runs: usize, seed: u64, dispersion: Dispersion) -> MonteCarloOptions {
    MonteCarloOptions { runs, seed, dispersion, flight: example::flight_options() }
}

fn run_on_threads(threads: usize, options: &MonteCarloOptions) -> MonteCarlo {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a thread pool");
    let (rocket, site) = (example::rocket().expect("the example"), example::environment().expect("its site"));
    pool.install(|| MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, options).expect("the run flies"))
}

#[test]
fn a_run_is_the_same_bit_for_bit_on_one_thread_and_on_two() {
    let options = options(12, 2026, example::every_input_dispersion());
    let one = run_on_threads(1, &options);
    let two = run_on_threads(2, &options);
    assert_eq!(one.to_csv(), two.to_csv());
    assert_eq!(one.flown() + one.failed(), 12);
}

#[test]
fn slices_join_into_the_whole_run() {
    let options = options(9, 7, example::every_input_dispersion());
    let (rocket, site) = (example::rocket().unwrap(), example::environment().unwrap());
    let whole = MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, &options).unwrap();
    let slices = [0..4, 4..5, 5..9]
        .map(|range| MonteCarlo::run_slice(&rocket, &site, example::RAIL_LENGTH_M, &options, range).unwrap());
    let joined = MonteCarlo::join(slices.into_iter().rev().collect()).unwrap();
    assert_eq!(joined.to_csv(), whole.to_csv());
    let missing = MonteCarlo::run_slice(&rocket, &site, example::RAIL_LENGTH_M, &options, 0..4).unwrap();
    assert!(MonteCarlo::join(vec![missing]).unwrap_err().to_string().contains("each of the run's 9 flights once"));
}

/// A drawn column, how to set its deviation, and the deviation.
type Case = (&'static str, fn(&mut Dispersion, f64), f64);

/// Each deviation on its own: its drawn column has the requested standard deviation (within
/// sampling error) and every other drawn column stays at its planned value.
#[test]
fn each_input_scatters_what_it_says_and_nothing_else() {
    let rocket = example::rocket().unwrap();
    let columns = MonteCarlo::input_column_names(&rocket);
    let planned = MonteCarlo::drawn_inputs(&rocket, &options(1, 0, Dispersion::default()), 0);
    let cases: [Case; 11] = [
        ("mass_scale", |d, v| d.mass_sd_fraction = v, 0.02),
        ("cg_shift_m", |d, v| d.cg_sd_m = v, 0.01),
        ("drag_scale", |d, v| d.drag_sd_fraction = v, 0.05),
        ("motor_1_impulse_scale", |d, v| d.impulse_sd_fraction = v, 0.03),
        ("motor_1_burn_time_scale", |d, v| d.burn_time_sd_fraction = v, 0.04),
        ("motor_1_delay_s", |d, v| d.delay_sd_s = v, 0.5),
        ("wind_speed_scale", |d, v| d.wind_sd_fraction = v, 0.25),
        ("wind_from_shift_deg", |d, v| d.wind_from_sd_deg = v, 15.0),
        ("inclination_deg", |d, v| d.inclination_sd_deg = v, 1.0),
        ("heading_deg", |d, v| d.heading_sd_deg = v, 5.0),
        ("parachute_1_lag_s", |d, v| d.deployment_lag_sd_s = v, 0.2),
    ];
    let draws = 4000;
    for (column, set, sd) in cases {
        let mut dispersion = Dispersion::default();
        set(&mut dispersion, sd);
        let options = options(draws, 11, dispersion);
        let rows: Vec<Vec<f64>> = (0..draws).map(|i| MonteCarlo::drawn_inputs(&rocket, &options, i)).collect();
        for (c, name) in columns.iter().enumerate() {
            let values: Vec<f64> = rows.iter().map(|r| r[c]).collect();
            let mean = values.iter().sum::<f64>() / draws as f64;
            let measured = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (draws - 1) as f64).sqrt();
            if name == column {
                // The sample standard deviation's own relative error is about 1/sqrt(2n) = 1.1%.
                assert!((measured / sd - 1.0).abs() < 0.05, "{column}: sd {measured}, asked {sd}");
                assert!((mean - planned[c]).abs() < 4.0 * sd / (draws as f64).sqrt(), "{column}: mean {mean}");
            } else {
                assert!(values.iter().all(|v| *v == planned[c]), "{column} moved {name}");
            }
        }
    }
}

/// The ignition delay of a motor lit after launch (the two-stage rocket's sustainer's) scatters
/// alone, drawn after every other input: the others are drawn as they were without it.
#[test]
fn an_ignition_delay_scatters_alone_after_the_other_draws() {
    let rocket = example::two_stage_rocket().unwrap();
    let columns = MonteCarlo::input_column_names(&rocket);
    assert_eq!(columns.iter().filter(|c| c.ends_with("_ignition_delay_s")).count(), 1);
    let at = columns.iter().position(|c| c == "motor_1_ignition_delay_s").unwrap();
    assert_eq!(at, columns.len() - 1, "{columns:?}");
    let (draws, sd) = (4000, 0.3);
    let scattered = options(draws, 11, Dispersion { ignition_delay_sd_s: sd, ..example::every_input_dispersion() });
    let without = options(draws, 11, Dispersion { ignition_delay_sd_s: 0.0, ..example::every_input_dispersion() });
    let mut delays = Vec::with_capacity(draws);
    for i in 0..draws {
        let (with, plain) =
            (MonteCarlo::drawn_inputs(&rocket, &scattered, i), MonteCarlo::drawn_inputs(&rocket, &without, i));
        let same = |a: &f64, b: &f64| a == b || (a.is_nan() && b.is_nan());
        assert!(with[..at].iter().zip(&plain[..at]).all(|(a, b)| same(a, b)), "flight {i}");
        assert_eq!(plain[at], 0.0);
        delays.push(with[at]);
    }
    let mean = delays.iter().sum::<f64>() / draws as f64;
    let measured = (delays.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (draws - 1) as f64).sqrt();
    assert!((measured / sd - 1.0).abs() < 0.05 && mean.abs() < 4.0 * sd / (draws as f64).sqrt(), "{mean} {measured}");
}

#[test]
fn the_flights_respond_to_what_they_drew() {
    let (rocket, site) = (example::rocket().unwrap(), example::environment().unwrap());
    let spread_of = |dispersion: Dispersion, outcome: &str| {
        let run = MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, &options(6, 3, dispersion)).unwrap();
        assert_eq!(run.failed(), 0, "{:?}", run.failures());
        run.column(outcome)
            .unwrap()
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(*v), hi.max(*v)))
    };
    let (lo, hi) = spread_of(Dispersion { impulse_sd_fraction: 0.05, ..Default::default() }, "apogee_m");
    assert!(hi - lo > 10.0, "impulse scatter moved the apogee only {lo}..{hi}");
    let (lo, hi) = spread_of(Dispersion::default(), "apogee_m");
    assert_eq!(lo, hi, "nothing scattered, yet the apogee moved");
    let (lo, hi) = spread_of(Dispersion { wind_from_sd_deg: 20.0, ..Default::default() }, "landing_north_m");
    assert!(hi - lo > 10.0, "the wind's direction moved the landing only {lo}..{hi} m north");
}

#[test]
fn failed_flights_are_kept_counted_and_grouped() {
    // A 150% mass deviation draws masses below zero about a quarter of the time.
    let dispersion = Dispersion { mass_sd_fraction: 1.5, ..Default::default() };
    let (rocket, site) = (example::rocket().unwrap(), example::environment().unwrap());
    let run = MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, &options(16, 5, dispersion)).unwrap();
    assert_eq!(run.flights.len(), 16);
    assert!(run.failed() > 0, "no flight drew a negative mass");
    // One cause, one group, however many flights it failed.
    let groups = run.failures();
    assert_eq!(groups.len(), 1, "{groups:?}");
    assert_eq!(groups[0].count, run.failed());
    let at_inputs: usize = groups.iter().filter(|g| g.at == FailedAt::Inputs).map(|g| g.count).sum();
    let negative_masses = run.column("mass_scale").unwrap().iter().filter(|s| **s <= 0.0).count();
    assert_eq!(at_inputs, negative_masses);
    let apogees = run.column("apogee_m").unwrap();
    let outcomes = run.text_column("outcome").unwrap();
    for (apogee, outcome) in apogees.iter().zip(&outcomes) {
        assert_eq!(apogee.is_nan(), outcome == "failed");
    }
    let first = run.failures()[0].first_index;
    assert_eq!(run.text_column("failed_at").unwrap()[first], "inputs");
    assert!(run.to_csv().contains(",failed,inputs,\"the drawn mass without motors is zero or below\""));
}

#[test]
fn a_bad_deviation_or_run_count_is_refused_by_name() {
    let (rocket, site) = (example::rocket().unwrap(), example::environment().unwrap());
    let bad = options(10, 0, Dispersion { drag_sd_fraction: -0.1, ..Default::default() });
    let error = MonteCarlo::run(&rocket, &site, 1.8, &bad).unwrap_err().to_string();
    assert!(error.starts_with("drag_sd_fraction must be"), "{error}");
    let none = options(0, 0, Dispersion::default());
    assert_eq!(
        MonteCarlo::run(&rocket, &site, 1.8, &none).unwrap_err().to_string(),
        "a run takes 1 to 100000 flights, got 0"
    );
}

#[test]
fn a_lag_or_delay_drawn_below_zero_opens_at_its_trigger_and_the_flight_flies() {
    // The example's parachute opens with no lag: half its drawn lags are below zero.
    let (rocket, site) = (example::rocket().unwrap(), example::environment().unwrap());
    let dispersion = Dispersion { deployment_lag_sd_s: 0.5, delay_sd_s: 20.0, ..Default::default() };
    let run = MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, &options(8, 4, dispersion)).unwrap();
    assert_eq!(run.failed(), 0, "{:?}", run.failures());
    assert!(run.column("parachute_1_lag_s").unwrap().iter().any(|lag| *lag < 0.0));
    assert!(run.column("motor_1_delay_s").unwrap().iter().any(|delay| *delay < 0.0));
}

/// A flight drawn with nothing scattered is the nominal flight, every outcome bit for bit: a
/// dispersed flight is flown exactly as the rocket is flown alone.
#[test]
fn a_flight_with_nothing_scattered_is_the_nominal_flight() {
    let (rocket, site) = (example::rocket().unwrap(), example::environment().unwrap());
    let run = MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, &options(2, 5, Dispersion::default())).unwrap();
    let flight =
        hpr_engine::flight::Flight::new(&rocket, &site, example::RAIL_LENGTH_M, example::flight_options()).unwrap();
    assert_eq!(flight.summary(), &run.nominal);
    let summary = flight.summary();
    for (name, expected) in [
        ("apogee_m", summary.apogee_m),
        ("apogee_time_s", summary.apogee_time_s),
        ("max_speed_m_s", summary.max_speed_m_s),
        ("max_mach", summary.max_mach),
        ("max_acceleration_m_s2", summary.max_acceleration_m_s2),
        ("burnout_height_m", summary.burnout_height_m),
        ("min_static_margin_under_power_cal", summary.min_static_margin_under_power_cal),
        ("landing_east_m", summary.landing.east_m),
        ("landing_north_m", summary.landing.north_m),
        ("landing_time_s", summary.landing.time_s),
    ] {
        let column = run.column(name).unwrap_or_else(|| panic!("no column {name}"));
        for value in column {
            assert_eq!(value.to_bits(), expected.to_bits(), "{name}: {value} drawn, {expected} alone");
        }
    }
}

/// What a run flies, the summary without a recording, is the summary of the whole flight bit
/// for bit: for the example (with a recording interval, a drag table, no parachute) and Calisto.
#[test]
fn the_summary_alone_is_the_whole_flights_summary_bit_for_bit() {
    use hpr_engine::flight::{fly_summary, Flight, FlightOptions};
    use std::sync::Arc;
    let (example_rocket, site) = (example::rocket().unwrap(), example::environment().unwrap());
    let table =
        hpr_models::drag::DragTable::new(vec![[0.0, 0.45], [0.5, 0.43], [0.9, 0.5], [1.2, 0.62]], None, None).unwrap();
    let with_table = FlightOptions { drag: Some(Arc::new(table)), ..example::flight_options() };
    let with_interval = FlightOptions { interval_s: Some(0.05), ..example::flight_options() };
    let mut no_parachute = example_rocket.clone();
    no_parachute
        .update(|design| {
            design.parachutes.clear();
            Ok(())
        })
        .unwrap();
    let calisto = hpr_engine::rocket::Rocket::from_json(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../validation/designs/rocketpy-calisto-tests-motor-at-minus-1.373.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let calisto_options = FlightOptions { inclination_deg: 85.0, ..with_table.clone() };
    let cases = [
        (&example_rocket, example::flight_options(), example::RAIL_LENGTH_M),
        (&example_rocket, with_table, example::RAIL_LENGTH_M),
        (&example_rocket, with_interval, example::RAIL_LENGTH_M),
        (&no_parachute, example::flight_options(), example::RAIL_LENGTH_M),
        (&calisto, calisto_options, 5.2),
    ];
    for (rocket, options, rail_m) in cases {
        let whole = Flight::new(rocket, &site, rail_m, options.clone()).unwrap();
        let alone = fly_summary(rocket, &site, rail_m, &options).unwrap();
        assert_eq!(format!("{alone:?}"), format!("{:?}", whole.summary()), "{}", rocket.name());
    }
    let refused = fly_summary(&example_rocket, &site, -1.0, &example::flight_options()).unwrap_err();
    assert_eq!(
        refused.to_string(),
        Flight::new(&example_rocket, &site, -1.0, example::flight_options()).unwrap_err().to_string()
    );
}

#[test]
fn slices_carried_as_text_join_bit_for_bit_failed_flights_and_all() {
    // A mass deviation this wide draws masses below zero: failed flights, NaN in their columns.
    let dispersion = Dispersion { mass_sd_fraction: 1.5, ..example::every_input_dispersion() };
    let options = options(10, 11, dispersion);
    let (rocket, site) = (example::rocket().unwrap(), example::environment().unwrap());
    let whole = MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, &options).unwrap();
    assert!(whole.failed() > 0 && whole.flown() > 0, "{} failed", whole.failed());
    let texts: Vec<String> = [6..10, 0..3, 3..6]
        .map(|range| {
            MonteCarlo::run_slice(&rocket, &site, example::RAIL_LENGTH_M, &options, range).unwrap().flights_json()
        })
        .into();
    let nominal_only = MonteCarlo::run_slice(&rocket, &site, example::RAIL_LENGTH_M, &options, 0..0).unwrap();
    let joined = nominal_only.join_flights_json(&texts).unwrap();
    assert_eq!(joined.to_csv(), whole.to_csv());
    let other_seed =
        MonteCarlo::run_slice(&rocket, &site, example::RAIL_LENGTH_M, &crate::options(10, 12, dispersion), 0..3)
            .unwrap()
            .flights_json();
    let error = nominal_only.join_flights_json(&[other_seed, texts[0].clone(), texts[2].clone()]).unwrap_err();
    assert!(error.to_string().starts_with("slices of one run must share seed, runs and deviations"), "{error}");
    let error = nominal_only.join_flights_json(&["{}".into()]).unwrap_err();
    assert!(error.to_string().starts_with("slice 0 is not a run's flights as flights_json writes them"), "{error}");
}

#[test]
fn a_streamed_run_writes_the_held_runs_bytes_and_keeps_the_same_summaries() {
    let options = options(11, 3, Dispersion { mass_sd_fraction: 0.8, ..example::every_input_dispersion() });
    let (rocket, site) = (example::rocket().unwrap(), example::environment().unwrap());
    let held = MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, &options).unwrap();
    assert!(held.failed() > 0);
    let mut bytes = Vec::new();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
    let streamed = pool
        .install(|| {
            MonteCarlo::run_streamed_in_blocks(&rocket, &site, example::RAIL_LENGTH_M, &options, 4, &mut bytes, &|| {})
        })
        .unwrap();
    assert_eq!(String::from_utf8(bytes).unwrap(), held.to_csv());
    assert!(streamed.run.flights.is_empty(), "a streamed run holds no flights");
    let figures = &streamed.figures;
    assert_eq!((figures.flown(), figures.failed()), (held.flown(), held.failed()));
    assert_eq!(figures.failures(), held.failures());
    assert_eq!(figures.apogee_spread(), held.apogee_spread());
    assert_eq!(figures.landing_distance_spread(), held.landing_distance_spread());
    assert_eq!(figures.landing_ellipses(), held.landing_ellipses());
    assert_eq!(figures.sensitivity(), held.sensitivity());
    let mut sink = Vec::new();
    let too_many = MonteCarloOptions { runs: 10_000_001, ..options.clone() };
    let error = MonteCarlo::run_streamed(&rocket, &site, example::RAIL_LENGTH_M, &too_many, &mut sink, &|| {});
    assert_eq!(error.unwrap_err().to_string(), "a run written as it flies takes 1 to 10000000 flights, got 10000001");
    assert!(sink.is_empty(), "nothing written for a run refused");
}
