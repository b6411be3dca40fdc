//! Issue 12, case 4: the summary's extremes are the flight's, taken from every accepted step and
//! searched for between steps, never from the recording's rows, so the recording interval does
//! not move them (`hpr sim` printed top speeds of 185.1 and 159.8 m/s with and without
//! `--interval 10`).

use hpr_engine::flight::{column_index, fly_summary, DescentModel, Flight, FlightOptions, Summary};
use hpr_formats::example;

/// The summary's extremes, each named, to compare and to print.
fn extremes(summary: &Summary) -> [(&'static str, f64); 7] {
    [
        ("max_speed_m_s", summary.max_speed_m_s),
        ("max_speed_time_s", summary.max_speed_time_s),
        ("max_mach", summary.max_mach),
        ("max_dynamic_pressure_pa", summary.max_dynamic_pressure_pa),
        ("max_acceleration_m_s2", summary.max_acceleration_m_s2),
        ("max_acceleration_power_on_m_s2", summary.max_acceleration_power_on_m_s2),
        ("min_static_margin_under_power_cal", summary.min_static_margin_under_power_cal),
    ]
}

#[test]
fn one_flight_at_several_intervals_has_one_summary() {
    let (rocket, site) = (example::rocket().unwrap(), example::environment().unwrap());
    for descent in [DescentModel::Integrated, DescentModel::Terminal] {
        let base = FlightOptions { descent, ..example::flight_options() };
        at_several_intervals(&rocket, &site, &base);
    }
}

fn at_several_intervals(
    rocket: &hpr_engine::rocket::Rocket,
    site: &hpr_engine::environment::Environment,
    base: &FlightOptions,
) {
    let stepped = Flight::new(rocket, site, example::RAIL_LENGTH_M, base.clone()).unwrap();
    let expected = extremes(stepped.summary());
    println!("every step: {expected:?}");
    for interval_s in [0.001, 0.01, 0.05, 0.5, 10.0] {
        let options = FlightOptions { interval_s: Some(interval_s), ..base.clone() };
        let gridded = Flight::new(rocket, site, example::RAIL_LENGTH_M, options.clone()).unwrap();
        assert_eq!(extremes(gridded.summary()), expected, "interval {interval_s} s");
        let alone = fly_summary(rocket, site, example::RAIL_LENGTH_M, &options).unwrap();
        assert_eq!(extremes(&alone), expected, "interval {interval_s} s, summary alone");
    }
}

#[test]
fn the_largest_speed_and_pressure_lie_between_steps_and_are_found_there() {
    let flight = example::fly().unwrap();
    let summary = flight.summary();
    let recording = flight.recording();
    for (name, found) in [
        ("speed_m_s", summary.max_speed_m_s),
        ("dynamic_pressure_pa", summary.max_dynamic_pressure_pa),
        ("mach", summary.max_mach),
    ] {
        let column = column_index(name).unwrap();
        let best_row = recording.column_values(column).into_iter().fold(f64::NEG_INFINITY, f64::max);
        println!("{name}: the flight's {found}, the rows' {best_row}");
        // The search keeps the rows' maximum as a candidate, and finds a larger value inside a
        // step: the peak of a smooth curve falls between the integrator's points.
        assert!(found > best_row, "{name}: {found} is not above the rows' {best_row}");
    }
    let time_column = column_index("time_s").unwrap();
    let at_a_row = recording.rows().iter().any(|row| row.value(time_column) == summary.max_speed_time_s);
    assert!(!at_a_row, "the top speed's time {} is a row's", summary.max_speed_time_s);
}

#[test]
fn every_body_of_a_staged_flight_has_the_same_extremes_at_any_interval() {
    let (rocket, site) = (example::two_stage_rocket().unwrap(), example::environment().unwrap());
    let stepped = Flight::new(&rocket, &site, example::RAIL_LENGTH_M, example::flight_options()).unwrap();
    assert_eq!(stepped.bodies().len(), 2, "the sustainer and the booster");
    let expected: Vec<_> = stepped.bodies().iter().map(|body| extremes(&body.summary)).collect();
    println!("every step: {expected:?}");
    for interval_s in [0.05, 10.0] {
        let options = FlightOptions { interval_s: Some(interval_s), ..example::flight_options() };
        let gridded = Flight::new(&rocket, &site, example::RAIL_LENGTH_M, options.clone()).unwrap();
        let found: Vec<_> = gridded.bodies().iter().map(|body| extremes(&body.summary)).collect();
        assert_eq!(found, expected, "interval {interval_s} s");
        let alone = fly_summary(&rocket, &site, example::RAIL_LENGTH_M, &options).unwrap();
        assert_eq!(extremes(&alone), expected[0], "interval {interval_s} s, summary alone");
    }
    // Each body's extremes are at or above its rows', the stack's part and its own together.
    for body in stepped.bodies() {
        for (name, found) in [("speed_m_s", body.summary.max_speed_m_s), ("mach", body.summary.max_mach)] {
            let column = column_index(name).unwrap();
            let best_row = body.recording.column_values(column).into_iter().fold(f64::NEG_INFINITY, f64::max);
            assert!(found >= best_row, "{}: {name} {found} below the rows' {best_row}", body.name);
        }
    }
}
