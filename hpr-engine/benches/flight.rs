//! One whole flight, rail to ground: RocketPy's Calisto as the validation flies it (its design
//! JSON, RocketPy's drag curve as a table, `vertical_taylor` gravity, drogue at apogee and main at
//! 800 m), the book's Python chapter's first flight (the bundled example, hpr's own drag, in a wind), and
//! that rocket on a booster (the Stages chapter's): both bodies to the ground, against the
//! first flight's sustainer alone (the bound: at most 2.5 times).
//! `cargo bench -p hpr-engine --bench flight` prints the medians.

mod support;

use criterion::{criterion_group, criterion_main, Criterion};
use hpr_engine::flight::Flight;
use hpr_formats::example;
use support::calisto;

fn flights(c: &mut Criterion) {
    hpr_models::link();
    let (rocket, environment, options) = calisto();
    c.bench_function("calisto_rail_to_ground", |b| {
        b.iter(|| Flight::new(&rocket, &environment, 5.2, options.clone()).expect("it flies"))
    });
    let first = example::rocket().expect("the example builds");
    let site = example::environment().expect("its site");
    c.bench_function("first_flight_rail_to_ground", |b| {
        b.iter(|| Flight::new(&first, &site, example::RAIL_LENGTH_M, example::flight_options()).expect("it flies"))
    });
    let staged = example::two_stage_rocket().expect("the two-stage example builds");
    c.bench_function("two_stage_both_bodies_to_ground", |b| {
        b.iter(|| Flight::new(&staged, &site, example::RAIL_LENGTH_M, example::flight_options()).expect("it flies"))
    });
}

criterion_group!(benches, flights);
criterion_main!(benches);
