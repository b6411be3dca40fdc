//! Issue 12, case 1: a thrust curve of many points cost a step per point at best and a scan of
//! every point per step at worst (64k points took 7 s, 700k did not end in 20 s). Bends closer
//! than a tenth of a millisecond after the last one a step ended at are stepped across, so past
//! a point per 0.1 ms of burn more points cost no more steps. Counted in steps (the recording's
//! rows, one per accepted step), not timed; `cargo bench -p hpr-engine --bench thrust_points`
//! times 1k, 100k and 1M points.

use hpr_engine::flight::{Flight, FlightOptions};
use hpr_formats::example;

/// The example rocket's flight with its H54's curve sampled at `count` points evenly in time,
/// each on the catalogue's curve, recorded at every step: its rows.
fn steps_with_points(count: usize) -> usize {
    let motor = example::h54_resampled(count).unwrap();
    let mut rocket = example::rocket().unwrap();
    rocket.set_motor(motor).unwrap();
    let options = FlightOptions { interval_s: None, ..example::flight_options() };
    let flight = Flight::new(&rocket, &example::environment().unwrap(), example::RAIL_LENGTH_M, options).unwrap();
    flight.recording().len()
}

#[test]
fn a_million_point_curve_costs_the_steps_of_a_hundred_thousand() {
    hpr_models::link();
    let burn_s = hpr_formats::catalog::find_motor("H54").unwrap().burn_time_s();
    let (hundred_thousand, million) = (steps_with_points(100_000), steps_with_points(1_000_000));
    println!("steps: {hundred_thousand} with 100,000 points, {million} with 1,000,000 ({burn_s} s burn)");
    // Both sample the curve more finely than a step per 0.1 ms: the steps are set by the burn.
    let most = (burn_s / 1e-4) as usize + 2000;
    assert!(hundred_thousand <= most && million <= most, "{hundred_thousand} and {million} steps, at most {most}");
    assert!(million <= hundred_thousand + hundred_thousand / 10, "{million} steps against {hundred_thousand}");
}
