//! The descent flown at the terminal velocity (`DescentModel::Terminal`, the default) against
//! the descent integrated as it is (`DescentModel::Integrated`): the landing within 0.5% of the
//! drift, in fewer than half the steps, and the ground hit no further past the ground than a
//! millisecond's descent. The numbers printed here are the book's Recovery chapter's (`cargo
//! test -p hpr-engine --test flight_terminal_descent -- --nocapture`).

#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

use hpr_engine::environment::Environment;
use hpr_engine::flight::{DescentModel, EventKind, Flight, FlightOptions, RailExit};
use hpr_engine::rocket::{ParachuteOptions, Rocket};
use hpr_formats::example;

const CALISTO: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/designs/rocketpy-calisto-tests-motor-at-minus-1.373.json");

/// Calisto with its drogue at apogee and its main at 800 m, as the validation flies it (its own
/// drag build-up: the drag table is the validation's, not needed for the descent).
fn calisto() -> Rocket {
    let mut rocket = Rocket::from_json(&std::fs::read_to_string(CALISTO).unwrap()).unwrap();
    let drogue = ParachuteOptions { cd_s_m2: Some(1.0), lag_s: 1.5, released_by: Some(1), ..Default::default() };
    rocket.add_parachute("drogue", drogue).unwrap();
    let main = ParachuteOptions {
        cd_s_m2: Some(10.0),
        trigger: "altitude".into(),
        altitude_m: Some(801.25),
        lag_s: 1.5,
        ..Default::default()
    };
    rocket.add_parachute("main", main).unwrap();
    rocket
}

/// The rows after the first deployment (the recording has one a step).
fn descent_rows(flight: &Flight) -> usize {
    let deployed_s = flight.events().iter().find(|e| e.kind == EventKind::Deployment).unwrap().time_s;
    flight.column("time_s").unwrap().iter().filter(|&&t| t > deployed_s).count()
}

/// The ground hit is found inside the step that crosses the ground, as every event is: the
/// state handed on lies past the ground by no more than a millisecond's descent.
fn ground_hit_within_a_millisecond(name: &str, flight: &Flight) {
    let hit = flight.events().iter().find(|e| e.kind == EventKind::GroundHit).unwrap();
    let height_m = hit.sample.get("height_above_ground_m").unwrap();
    let rate_m_s = -hit.sample.get("velocity_up_m_s").unwrap();
    assert!(
        height_m <= 0.0 && -height_m <= 1e-3 * rate_m_s,
        "{name}: the ground hit at {height_m} m falling at {rate_m_s} m/s"
    );
}

/// Flies `rocket` both ways and checks the terminal descent's landing against the integrated
/// one's: within 0.5% of the drift (the landing's distance from the pad), in fewer steps.
fn compare(name: &str, rocket: &Rocket, site: &Environment, rail_m: f64, options: FlightOptions) {
    hpr_models::link();
    let integrated =
        Flight::new(rocket, site, rail_m, FlightOptions { descent: DescentModel::Integrated, ..options.clone() })
            .unwrap();
    let terminal =
        Flight::new(rocket, site, rail_m, FlightOptions { descent: DescentModel::Terminal, ..options.clone() })
            .unwrap();
    let default = Flight::new(rocket, site, rail_m, options).unwrap();
    assert_eq!(default.to_json().unwrap(), terminal.to_json().unwrap(), "{name}: the terminal descent is the default");
    ground_hit_within_a_millisecond(name, &terminal);
    let (a, b) = (integrated.landing(), terminal.landing());
    let miss_m = (a.east_m - b.east_m).hypot(a.north_m - b.north_m);
    let share = miss_m / a.distance_m;
    let (rows_a, rows_b) = (descent_rows(&integrated), descent_rows(&terminal));
    println!(
        "{name}: drift {:.1} m, landings {:.3} m apart ({:.4}% of the drift), landing time {:.2} s against {:.2} s, descent rate {:.3} against {:.3} m/s, descent steps {rows_a} against {rows_b}",
        a.distance_m,
        miss_m,
        100.0 * share,
        a.time_s,
        b.time_s,
        a.descent_rate_m_s,
        b.descent_rate_m_s
    );
    assert!(
        share < 0.005,
        "{name}: the landings are {miss_m} m apart, {:.3}% of the {} m drift",
        100.0 * share,
        a.distance_m
    );
    assert!((a.descent_rate_m_s - b.descent_rate_m_s).abs() < 1e-3 * a.descent_rate_m_s, "{name}: descent rates");
    // What happens before the first canopy is the same flight, bit for bit.
    assert_eq!(integrated.apogee_m().to_bits(), terminal.apogee_m().to_bits(), "{name}: apogee");
    assert!(2 * rows_b < rows_a, "{name}: {rows_b} descent steps at the terminal velocity, {rows_a} integrated");
}

#[test]
fn calistos_terminal_descent_lands_where_the_integrated_one_does() {
    let site = Environment::new(32.990254, -106.974998, 1400.0).unwrap().with_constant_wind(5.0, 270.0).unwrap();
    let options =
        FlightOptions { inclination_deg: 85.0, rail_exit: RailExit::ForwardGuide, ..FlightOptions::default() };
    compare("Calisto in a 5 m/s wind", &calisto(), &site, 5.2, options);
}

#[test]
fn the_first_rockets_terminal_descent_lands_where_the_integrated_one_does() {
    let rocket = example::rocket().unwrap();
    compare(
        "the first rocket",
        &rocket,
        &example::environment().unwrap(),
        example::RAIL_LENGTH_M,
        example::flight_options(),
    );
}

#[test]
fn a_staged_flights_bodies_land_where_they_do_integrated() {
    hpr_models::link();
    let rocket = example::two_stage_rocket().unwrap();
    let site = example::environment().unwrap();
    let options = FlightOptions { descent: DescentModel::Integrated, ..example::flight_options() };
    let integrated = Flight::new(&rocket, &site, example::RAIL_LENGTH_M, options).unwrap();
    let options = FlightOptions { descent: DescentModel::Terminal, ..example::flight_options() };
    let terminal = Flight::new(&rocket, &site, example::RAIL_LENGTH_M, options).unwrap();
    for (a, b) in integrated.bodies().iter().zip(terminal.bodies()) {
        let (la, lb) = (&a.summary.landing, &b.summary.landing);
        let miss_m = (la.east_m - lb.east_m).hypot(la.north_m - lb.north_m);
        println!("{}: drift {:.1} m, landings {:.3} m apart", a.name, la.distance_m, miss_m);
        assert!(miss_m < 0.005 * la.distance_m, "{}: {miss_m} m apart of {} m", a.name, la.distance_m);
    }
}
