//! How long one `state` of the thrust-curve motor takes: a flight asks it several times per
//! integrator step, some 10⁵ times a flight. Two curves: the 16 points of the M1670 and a
//! 200-point curve, to show the binary search keeps the cost nearly flat in the curve's size.
//! `cargo bench -p hpr-models --bench motor_state`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use hpr_api::{Motor, MotorContext};
use hpr_models::motor::{ThrustCurveMotor, ThrustCurveSpec};

/// A curve of `points` points rising and falling over 4 s (invented, not a real motor).
fn motor(points: usize) -> ThrustCurveMotor {
    let curve = (1..=points)
        .map(|i| {
            let time_s = 4.0 * i as f64 / points as f64;
            let thrust_n = if i == points { 0.0 } else { 1500.0 + 500.0 * (time_s * 1.3).sin() };
            [time_s, thrust_n]
        })
        .collect();
    ThrustCurveMotor::new(ThrustCurveSpec {
        manufacturer: "hpr".into(),
        designation: format!("bench-{points}"),
        diameter_m: 0.075,
        length_m: 0.757,
        delays_s: Vec::new(),
        propellant_mass_kg: 3.1,
        total_mass_kg: 5.2,
        points: curve,
        source: None,
        nozzle_exit_diameter_m: None,
    })
    .expect("the bench's curve is valid")
}

fn state(c: &mut Criterion) {
    for points in [16, 200] {
        let motor = motor(points);
        let mut time_s = 0.0;
        c.bench_function(&format!("thrust_curve state, {points} points"), |b| {
            b.iter(|| {
                // Walk through the burn and past it, as a flight does.
                time_s = (time_s + 0.0137) % 5.0;
                motor.state(black_box(&MotorContext { time_s })).map(|state| state.mass_kg)
            })
        });
    }
}

criterion_group!(benches, state);
criterion_main!(benches);
