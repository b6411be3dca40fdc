//! A flight's cost against the number of points on its motor's thrust curve: the example rocket
//! (the Python page's first flight) with its H54's curve resampled to 1,000, 100,000 and
//! 1,000,000 points, the same thrust at every time. A step finds the next scheduled time by
//! bisection and the curve's segment by bisection, so the cost grows no faster than the points
//! do. `cargo bench -p hpr-engine --bench thrust_points` prints the medians.

use criterion::{criterion_group, criterion_main, Criterion};
use hpr_engine::flight::Flight;
use hpr_formats::example;

fn flights_by_thrust_points(c: &mut Criterion) {
    hpr_models::link();
    let site = example::environment().expect("its site");
    let mut group = c.benchmark_group("thrust_points");
    group.sample_size(10);
    for count in [1_000, 100_000, 1_000_000] {
        let mut rocket = example::rocket().expect("the example builds");
        rocket
            .set_motor(example::h54_resampled(count).expect("the resampled curve is a curve"))
            .expect("the motor fits");
        group.bench_function(format!("first_flight_{count}_points"), |b| {
            b.iter(|| Flight::new(&rocket, &site, example::RAIL_LENGTH_M, example::flight_options()).expect("it flies"))
        });
    }
    group.finish();
}

criterion_group!(benches, flights_by_thrust_points);
criterion_main!(benches);
