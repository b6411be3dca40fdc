//! A 1,000-flight Monte Carlo run of the book's Python chapter's first rocket (every input scattered) and
//! of RocketPy's Calisto as `validation/rocketpy/speed_ratio_mc.py` flies it through
//! `hpr.MonteCarlo` (its parachutes, RocketPy's drag table, a 5 m/s wind from the west, the nine
//! inputs both tools can scatter), on all the machine's cores:
//! `cargo bench -p hpr-engine --bench monte_carlo`.

mod support;

use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use hpr_engine::flight::{FlightOptions, RailExit};
use hpr_engine::monte_carlo::{MonteCarlo, MonteCarloOptions};
use hpr_formats::example;

fn runs(c: &mut Criterion) {
    hpr_models::link();
    let mut group = c.benchmark_group("monte_carlo_1000_flights");
    group.sample_size(10).measurement_time(Duration::from_secs(20));

    let first = (example::rocket().expect("the example builds"), example::environment().expect("its site"));
    let options = MonteCarloOptions {
        runs: 1000,
        seed: 1,
        dispersion: example::every_input_dispersion(),
        flight: example::flight_options(),
    };
    group.bench_function("first_rocket", |b| {
        b.iter(|| MonteCarlo::run(&first.0, &first.1, example::RAIL_LENGTH_M, &options).expect("the run flies"))
    });

    let (calisto, calm, flight) = support::calisto();
    // hpr.MonteCarlo there leaves the rail exit at its default, the aft guide.
    let flight = FlightOptions { rail_exit: RailExit::AftGuide, ..flight };
    let site = calm.with_constant_wind(5.0, 270.0).expect("the wind");
    let options = MonteCarloOptions { runs: 1000, seed: 2026, dispersion: support::speed_ratio_dispersion(), flight };
    group.bench_function("calisto", |b| {
        b.iter(|| MonteCarlo::run(&calisto, &site, 5.2, &options).expect("the run flies"))
    });
    group.finish();
}

criterion_group!(benches, runs);
criterion_main!(benches);
