//! The bundled example: the book's Python chapter's first flight, built exactly as "A first flight"
//! builds it. `hpr sim` with no file flies it; the book's Getting started shows it.
//!
//! A 54 mm airframe with a 0.22 m ABS tangent-ogive nose (1.5 mm wall, no shoulder), a 0.9 m
//! kraft-phenolic tube, a 29 mm motor tube, three rounded birch-plywood fins, a 200 g recovery
//! bay as a point mass 7 cm below the tube's top, a Cesaroni H54 with a 10 s delay and a 0.9 m
//! flat circular parachute fired by the motor's ejection charge. It flies from a 1.8 m rail
//! leaning 5° (inclination 85°) toward heading 270° into a 5 m/s wind from the west, at
//! 32.99° N, 106.97° W, 1400 m.
//!
//! ```
//! let flight = hpr_formats::example::fly().unwrap();
//! assert!(flight.apogee_m() > 500.0);
//! ```

use std::sync::Arc;

use hpr_api::Result;
use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_engine::monte_carlo::Dispersion;
use hpr_engine::motor::Motor;
use hpr_engine::rocket::{
    CrossSection, FinOptions, MassOptions, MotorTubeOptions, NoseOptions, NoseShape, ParachuteOptions, Position,
    Rocket, TubeOptions,
};

/// The launch site's latitude, degrees north.
pub const LATITUDE_DEG: f64 = 32.99;
/// The launch site's longitude, degrees east.
pub const LONGITUDE_DEG: f64 = -106.97;
/// The pad's elevation, m.
pub const ELEVATION_M: f64 = 1400.0;
/// The wind's speed, m/s.
pub const WIND_SPEED_M_S: f64 = 5.0;
/// Where the wind blows from, degrees clockwise from north.
pub const WIND_FROM_DEG: f64 = 270.0;
/// The rail's length, m.
pub const RAIL_LENGTH_M: f64 = 1.8;
/// The rail's angle above the horizon, degrees.
pub const INCLINATION_DEG: f64 = 85.0;
/// The rail's heading, degrees clockwise from north.
pub const HEADING_DEG: f64 = 270.0;
/// The H54's ejection delay, s.
pub const DELAY_S: f64 = 10.0;

/// The changes the book's builder chapter makes to the example rocket, each on or off.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct BuilderChanges {
    /// The recovery bay packed 15 cm long ([`PACKED_BAY_M`]) instead of a point mass.
    pub packed_bay: bool,
    /// The nose given a capped shoulder [`SHOULDER_LENGTH_M`] long, its wall the nose's.
    pub capped_shoulder: bool,
}

/// The packed recovery bay's length in the builder chapter, m.
pub const PACKED_BAY_M: f64 = 0.15;
/// The nose shoulder's length in the builder chapter, m.
pub const SHOULDER_LENGTH_M: f64 = 0.05;

/// The example rocket.
pub fn rocket() -> Result<Rocket> {
    rocket_with(BuilderChanges::default())
}

/// The builder chapter's example: the example rocket with both of its changes.
pub fn builders_rocket() -> Result<Rocket> {
    rocket_with(BuilderChanges { packed_bay: true, capped_shoulder: true })
}

/// The example rocket with the builder chapter's `changes`.
pub fn rocket_with(changes: BuilderChanges) -> Result<Rocket> {
    let mut rocket = Rocket::new("My 54 mm rocket", 0.0563)?;
    let mut nose = NoseOptions { wall_m: Some(0.0015), ..Default::default() };
    if changes.capped_shoulder {
        nose.shoulder_length_m = Some(SHOULDER_LENGTH_M);
        nose.capped_shoulder = true;
    }
    rocket.add_nose(NoseShape::Ogive, 0.22, "abs", nose)?;
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic", TubeOptions::default())?;
    add_motor_mount(&mut rocket)?;
    rocket.add_fins(
        3,
        FinOptions {
            cross_section: CrossSection::Rounded,
            ..FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003175, "birch_plywood")
        },
    )?;
    rocket.add_mass(
        0.2,
        MassOptions {
            position: Position::Top,
            offset_m: 0.07,
            name: Some("recovery bay".into()),
            packed_length_m: changes.packed_bay.then_some(PACKED_BAY_M),
            ..Default::default()
        },
    )?;
    rocket.set_motor(h54(Some(DELAY_S))?)?;
    rocket.add_parachute(
        "parachute",
        ParachuteOptions { diameter_m: Some(0.9), trigger: "motor_delay".into(), ..Default::default() },
    )?;
    Ok(rocket)
}

/// The 29 mm motor tube both of the example's stages carry, 5 mm out of the aft end.
pub fn add_motor_mount(rocket: &mut Rocket) -> Result<usize> {
    rocket.add_motor_tube(
        0.2,
        0.029,
        0.001,
        "kraft_phenolic",
        MotorTubeOptions { overhang_m: 0.005, ..Default::default() },
    )
}

/// The bundled catalogue's H54, with an ejection delay or none.
pub fn h54(delay_s: Option<f64>) -> Result<Motor> {
    Ok(Motor::new(Arc::new(crate::catalog::find_motor("H54")?), delay_s)?.with_catalog_name("H54"))
}

/// The bundled H54 with its curve sampled at `count` points (two or more) evenly in time, each on
/// the catalogue's curve and the last at zero thrust, with the example's delay: a many-point
/// curve of a known motor, for the tests and benches of how a flight's cost grows with points.
pub fn h54_resampled(count: usize) -> Result<Motor> {
    let h54 = crate::catalog::find_motor("H54")?;
    let mut spec = h54.spec().clone();
    let burn_s = h54.burn_time_s();
    spec.points = (0..count)
        .map(|i| {
            let time_s = burn_s * i as f64 / (count - 1) as f64;
            [time_s, if i + 1 == count { 0.0 } else { h54.thrust_n(time_s) }]
        })
        .collect();
    let motor = hpr_models::motor::ThrustCurveMotor::new(spec)?;
    Motor::new(Arc::new(motor), Some(DELAY_S))
}

/// The example's site, with its wind.
pub fn environment() -> Result<Environment> {
    Environment::new(LATITUDE_DEG, LONGITUDE_DEG, ELEVATION_M)?.with_constant_wind(WIND_SPEED_M_S, WIND_FROM_DEG)
}

/// The example's rail direction; everything else as by default.
pub fn flight_options() -> FlightOptions {
    FlightOptions { inclination_deg: INCLINATION_DEG, heading_deg: HEADING_DEG, ..FlightOptions::default() }
}

/// The example flown.
pub fn fly() -> Result<Flight> {
    Flight::new(&rocket()?, &environment()?, RAIL_LENGTH_M, flight_options())
}

/// Every input a Monte Carlo run draws, each scattered by a typical amount: the run the tests and
/// benches make of the example.
pub fn every_input_dispersion() -> Dispersion {
    Dispersion {
        mass_sd_fraction: 0.02,
        cg_sd_m: 0.01,
        drag_sd_fraction: 0.05,
        impulse_sd_fraction: 0.03,
        burn_time_sd_fraction: 0.03,
        delay_sd_s: 0.5,
        wind_sd_fraction: 0.25,
        wind_from_sd_deg: 15.0,
        inclination_sd_deg: 1.0,
        heading_sd_deg: 5.0,
        deployment_lag_sd_s: 0.2,
        ignition_delay_sd_s: 0.3,
    }
}

/// The booster of [`two_stage_rocket`]: a 0.5 m tube of the same diameter with its own fins
/// and an H54 (no ejection charge used) lit at launch.
pub const BOOSTER_TUBE_M: f64 = 0.5;

/// The Python page's rocket on a booster: the booster's H54 lights at launch, the sustainer's
/// at the booster's burnout, and the booster separates then (when the stage above lights, the
/// default) and comes down on its own parachute at its apogee; the sustainer keeps its
/// parachute at its ejection charge. The Stages chapter's rocket.
pub fn two_stage_rocket() -> Result<Rocket> {
    let mut rocket = rocket()?;
    rocket.set_ignition(
        0,
        hpr_engine::rocket::Ignition { event: hpr_engine::rocket::IgnitionEvent::BurnoutBelow, delay_s: 0.0 },
    )?;
    rocket.add_stage("booster")?;
    rocket.add_tube(BOOSTER_TUBE_M, 0.00115, "kraft_phenolic", TubeOptions::default())?;
    add_motor_mount(&mut rocket)?;
    rocket.add_fins(
        3,
        FinOptions {
            cross_section: CrossSection::Rounded,
            ..FinOptions::trapezoidal(0.12, 0.05, 0.055, 0.06, 0.003175, "birch_plywood")
        },
    )?;
    rocket.set_motor(h54(None)?)?;
    rocket.add_parachute(
        "booster chute",
        ParachuteOptions { diameter_m: Some(0.6), trigger: "apogee".into(), ..Default::default() },
    )?;
    Ok(rocket)
}
