//! A flight's cost against the number of points on its motor's thrust curve: the example rocket
//! (the Python page's first flight) with its H54's curve resampled to 1,000, 100,000 and
//! 1,000,000 points, the same thrust at every time. A step finds the next scheduled time by
//! bisection and the curve's segment by bisection, so the cost grows no faster than the points
//! do. `cargo bench -p hpr-engine --bench thrust_points` prints the medians.

use std::sync::Arc;

use criterion::{criterion_group, criterion_main, Criterion};
use hpr_engine::flight::Flight;
use hpr_engine::motor::Motor;
use hpr_formats::example;
use hpr_models::motor::ThrustCurveMotor;

/// The H54's curve at `count` points evenly spaced in time, each on the catalogue's curve.
fn resampled_h54(count: usize) -> Motor {
    let h54 = hpr_formats::catalog::find_motor("H54").expect("the catalogue has the H54");
    let mut spec = h54.spec().clone();
    let burn_s = h54.burn_time_s();
    spec.points = (0..count)
        .map(|i| {
            let time_s = burn_s * i as f64 / (count - 1) as f64;
            [time_s, if i + 1 == count { 0.0 } else { h54.thrust_n(time_s) }]
        })
        .collect();
    let motor = ThrustCurveMotor::new(spec).expect("the resampled curve is a curve");
    Motor::new(Arc::new(motor), Some(example::DELAY_S)).expect("with its delay")
}

fn flights_by_thrust_points(c: &mut Criterion) {
    hpr_models::link();
    let site = example::environment().expect("its site");
    let mut group = c.benchmark_group("thrust_points");
    group.sample_size(10);
    for count in [1_000, 100_000, 1_000_000] {
        let mut rocket = example::rocket().expect("the example builds");
        rocket.set_motor(resampled_h54(count)).expect("the motor fits");
        group.bench_function(format!("first_flight_{count}_points"), |b| {
            b.iter(|| Flight::new(&rocket, &site, example::RAIL_LENGTH_M, example::flight_options()).expect("it flies"))
        });
    }
    group.finish();
}

criterion_group!(benches, flights_by_thrust_points);
criterion_main!(benches);
