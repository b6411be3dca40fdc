//! What the benchmarks fly: RocketPy's Calisto as the validation flies it (its design JSON,
//! RocketPy's drag curve as a table from the recorded reference, `vertical_taylor` gravity,
//! drogue at apogee and main at 800 m) and the Monte Carlo dispersion the speed-ratio script
//! gives both tools.

// Each benchmark binary uses only part of what is here.
#![allow(dead_code)]

use std::sync::Arc;

use hpr_engine::environment::Environment;
use hpr_engine::flight::{FlightOptions, RailExit};
use hpr_engine::monte_carlo::Dispersion;
use hpr_engine::motor::Motor;
use hpr_engine::rocket::{
    CrossSection, FinOptions, MassOptions, MotorTubeOptions, NoseOptions, NoseShape, ParachuteOptions, Position,
    Rocket, TubeOptions,
};
use hpr_models::drag::DragTable;

const CALISTO: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/designs/rocketpy-calisto-tests-motor-at-minus-1.373.json");
const CALM_REFERENCE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/rocketpy/reference/calisto-calm.json");

/// Calisto with its two parachutes, its site and its flight options, as `validation` flies it.
pub fn calisto() -> (Rocket, Environment, FlightOptions) {
    calisto_with_main(10.0)
}

/// [`calisto`] with a main of drag area `main_cd_s_m2` (10 m² as validation flies it): a
/// smaller one comes down sooner, a larger one later, the same flight to the main.
pub fn calisto_with_main(main_cd_s_m2: f64) -> (Rocket, Environment, FlightOptions) {
    let mut rocket = Rocket::from_json(&std::fs::read_to_string(CALISTO).expect("the design")).expect("it reads");
    rocket
        .add_parachute(
            "drogue",
            ParachuteOptions { cd_s_m2: Some(1.0), lag_s: 1.5, released_by: Some(1), ..Default::default() },
        )
        .expect("the drogue");
    rocket
        .add_parachute(
            "main",
            ParachuteOptions {
                cd_s_m2: Some(main_cd_s_m2),
                trigger: "altitude".into(),
                altitude_m: Some(801.25),
                lag_s: 1.5,
                ..Default::default()
            },
        )
        .expect("the main");
    let reference: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(CALM_REFERENCE).expect("the reference")).expect("it is JSON");
    let rows: Vec<[f64; 2]> = reference["inputs"]["rocket"]["drag"]["power_off_mach_cd"]
        .as_array()
        .expect("drag rows")
        .iter()
        .map(|r| [r[0].as_f64().expect("mach"), r[1].as_f64().expect("cd")])
        .collect();
    let drag = DragTable::new(rows, None, None).expect("a valid table");
    let environment = Environment::new(32.990254, -106.974998, 1400.0)
        .expect("the site")
        .with_gravity("vertical_taylor")
        .expect("gravity");
    let options = FlightOptions {
        inclination_deg: 85.0,
        drag: Some(Arc::new(drag)),
        rail_exit: RailExit::ForwardGuide,
        ..FlightOptions::default()
    };
    (rocket, environment, options)
}

/// The nine inputs `validation/rocketpy/speed_ratio_mc.py` scatters on both sides (its
/// `time_rocketpy_mc.DISPERSION` less the delay and the wind's direction, which RocketPy can't).
pub fn speed_ratio_dispersion() -> Dispersion {
    Dispersion {
        mass_sd_fraction: 0.02,
        cg_sd_m: 0.01,
        drag_sd_fraction: 0.05,
        impulse_sd_fraction: 0.03,
        burn_time_sd_fraction: 0.02,
        wind_sd_fraction: 0.25,
        inclination_sd_deg: 1.0,
        heading_sd_deg: 2.0,
        deployment_lag_sd_s: 0.2,
        ..Dispersion::default()
    }
}

/// The book's first rocket (`hpr_formats::example::rocket`) with its 0.9 m body tube built as
/// `tubes` tubes end to end: the same airframe in more components (each a body part the
/// aerodynamics and the mass properties go through).
pub fn first_rocket_in_tubes(tubes: usize) -> Rocket {
    let mut rocket = Rocket::new("My 54 mm rocket", 0.0563).expect("the rocket");
    let nose = NoseOptions { wall_m: Some(0.0015), ..Default::default() };
    rocket.add_nose(NoseShape::Ogive, 0.22, "abs", nose).expect("the nose");
    let tube_m = 0.9 / tubes.max(1) as f64;
    rocket.add_tube(tube_m, 0.00115, "kraft_phenolic", TubeOptions::default()).expect("a tube");
    // The recovery bay in the first tube, where the one tube holds it; the motor tube and the
    // fins at the last tube's aft end, where the one tube's are.
    let bay = MassOptions {
        position: Position::Top,
        offset_m: 0.07,
        name: Some("recovery bay".into()),
        ..Default::default()
    };
    rocket.add_mass(0.2, bay).expect("the recovery bay");
    for _ in 1..tubes {
        rocket.add_tube(tube_m, 0.00115, "kraft_phenolic", TubeOptions::default()).expect("a tube");
    }
    let motor_tube = MotorTubeOptions { overhang_m: 0.005, ..Default::default() };
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", motor_tube).expect("the motor tube");
    let fins = FinOptions {
        cross_section: CrossSection::Rounded,
        ..FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003175, "birch_plywood")
    };
    rocket.add_fins(3, fins).expect("the fins");
    let h54 = hpr_formats::catalog::find_motor("H54").expect("the H54");
    rocket.set_motor(Motor::new(Arc::new(h54), Some(10.0)).expect("the motor")).expect("it mounts");
    let chute = ParachuteOptions { diameter_m: Some(0.9), trigger: "motor_delay".into(), ..Default::default() };
    rocket.add_parachute("parachute", chute).expect("the parachute");
    rocket
}

/// The machine's load averages over 1, 5 and 15 minutes (`/proc/loadavg`), to print beside a
/// time.
pub fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|text| text.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

/// The CPU time this process's threads have taken so far, s (user and system, from
/// `/proc/self/stat`'s 14th and 15th fields, in Linux's fixed 100 ticks a second); NaN where
/// that can't be read.
pub fn process_cpu_s() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else { return f64::NAN };
    // The command name (field 2) may hold spaces; the fields after its closing parenthesis don't.
    let fields: Vec<&str> = stat.rsplit_once(')').map_or("", |(_, rest)| rest).split_whitespace().collect();
    let ticks = |field: usize| fields.get(field - 3).and_then(|t| t.parse::<f64>().ok()).unwrap_or(f64::NAN);
    (ticks(14) + ticks(15)) / 100.0
}

/// One flight the cost benches fly again and again, by name: `calisto` (its summary alone, as a
/// Monte Carlo flies it), `calisto-recorded` (every step's row), `interval:S` (Calisto recorded
/// every S seconds), `main:A` (Calisto's summary with a main of A m²), `tubes:K` (the first
/// rocket in K body tubes, its summary, at its site), `first` (the first rocket at its site) and
/// `two-stage` (the same rocket on the Stages chapter's booster, both bodies to the ground).
#[derive(Debug)]
pub struct Case {
    rocket: Rocket,
    environment: Environment,
    rail_length_m: f64,
    options: FlightOptions,
    recorded: bool,
}

impl Case {
    /// The case `name`, its descent flown as `descent` says.
    pub fn named(name: &str, descent: hpr_engine::flight::DescentModel) -> Option<Case> {
        let (kind, value) = name.split_once(':').unwrap_or((name, ""));
        let number = value.parse::<f64>().ok();
        let (rocket, environment, rail_length_m, mut options, recorded) = match kind {
            "calisto" | "calisto-recorded" => {
                let (rocket, environment, options) = calisto();
                (rocket, environment, 5.2, options, kind == "calisto-recorded")
            }
            "interval" => {
                let (rocket, environment, options) = calisto();
                (rocket, environment, 5.2, FlightOptions { interval_s: Some(number?), ..options }, true)
            }
            "main" => {
                let (rocket, environment, options) = calisto_with_main(number?);
                (rocket, environment, 5.2, options, false)
            }
            "first" | "two-stage" => {
                use hpr_formats::example;
                let site = example::environment().expect("the example's site");
                let rocket = if kind == "first" { example::rocket() } else { example::two_stage_rocket() };
                (rocket.expect("the example builds"), site, example::RAIL_LENGTH_M, example::flight_options(), false)
            }
            "tubes" => {
                let site = hpr_formats::example::environment().expect("the example's site");
                let rocket = first_rocket_in_tubes(number? as usize);
                (rocket, site, hpr_formats::example::RAIL_LENGTH_M, hpr_formats::example::flight_options(), false)
            }
            _ => return None,
        };
        options.descent = descent;
        Some(Case { rocket, environment, rail_length_m, options, recorded })
    }

    /// Flies it once; returns the landing time, s.
    pub fn fly(&self) -> f64 {
        if self.recorded {
            let flight = hpr_engine::flight::Flight::new(
                &self.rocket,
                &self.environment,
                self.rail_length_m,
                self.options.clone(),
            )
            .expect("it flies");
            flight.landing().time_s
        } else {
            hpr_engine::flight::fly_summary(&self.rocket, &self.environment, self.rail_length_m, &self.options)
                .expect("it flies")
                .landing
                .time_s
        }
    }

    /// The recording's rows of one flight (0 for a summary).
    pub fn rows(&self) -> usize {
        if !self.recorded {
            return 0;
        }
        hpr_engine::flight::Flight::new(&self.rocket, &self.environment, self.rail_length_m, self.options.clone())
            .expect("it flies")
            .recording()
            .len()
    }
}
