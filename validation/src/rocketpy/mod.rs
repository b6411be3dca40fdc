//! RocketPy's Calisto, flown by hpr as RocketPy flies it, and compared.
//!
//! The reference flights are RocketPy 1.13.0's, recorded as JSON in `rocketpy/reference/` by the
//! scripts beside them (`calisto.py`). hpr flies the same inputs, read from those files: the
//! design `designs/rocketpy-calisto-tests-motor-at-minus-1.373.json`, RocketPy's drag curve as a
//! `table` drag, `vertical_taylor` gravity, RocketPy's site, rail and wind, the drogue at apogee
//! and the main at its height, each opening 1.5 s after its trigger and the drogue cut away when
//! the main is open (`released_by`: RocketPy flies only the latest parachute), and the rail exit
//! at the forward button (RocketPy's `effective_1rl`). Each metric is then measured as RocketPy
//! defines it ([`rocketpy_metrics`]): heights are the dry centre of mass's above its own start,
//! the flight ends when that point is back at its starting height.
//!
//! RocketPy 1.13's rotational equation takes the aerodynamic moments about the wrong point
//! while the motor burns (RocketPy-Team/RocketPy#1186: its centre-of-mass offset has the wrong
//! sign), which makes Calisto weathercock faster in a wind. The comparison held to the bounds
//! flies that point too ([`Equations::RocketPy113`], with RocketPy's quarter-strength jet
//! damping); the report also shows hpr's own equations ([`Equations::Hpr`]) beside RocketPy.

mod metrics;
mod report;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use hpr_api::{HprError, Result};
use hpr_engine::airframe::Airframe;
use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions, JetDamping, MomentReference, RailExit};
use hpr_engine::rocket::{ParachuteOptions, Rocket};
use hpr_models::drag::DragTable;
use serde_json::Value;

pub use metrics::{rocketpy_metrics, MetricValues};
pub use report::{comparison, report_markdown, Comparison, ComparisonRow};

// The recording keeps a row at every step, and every step ends at a point of the thrust curve it
// would otherwise cross, so the maxima (the thrust's peak at 0.15 s above all) are read off rows
// as RocketPy reads its own off its solution points.

/// The 14 metrics of the spec's table, in its order.
pub const METRICS: [&str; 14] = [
    "apogee_agl_m",
    "apogee_time_s",
    "max_speed_m_s",
    "max_mach",
    "max_acceleration_m_s2",
    "max_acceleration_power_on_m_s2",
    "rail_exit_speed_m_s",
    "rail_exit_time_s",
    "burnout_altitude_agl_m",
    "burnout_speed_m_s",
    "flight_time_s",
    "apogee_drift_m",
    "landing_drift_m",
    "impact_speed_m_s",
];

/// The flights compared, by the reference's variant name (`reference/calisto-<variant>.json`);
/// `calm-converged` is RocketPy's calm flight integrated to 1e-10 (DOP853).
pub const VARIANTS: [&str; 6] =
    ["calm", "calm-converged", "wind-5-from-west", "inclination-80-heading-45", "main-500", "wind-8-from-30"];

/// Which rotational equations hpr flies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Equations {
    /// As RocketPy 1.13 flies them: its aerodynamic moments about the centre of mass mirrored
    /// through the dry centre of mass (RocketPy-Team/RocketPy#1186) and its quarter-strength
    /// jet damping lever. The comparison held to the bounds.
    RocketPy113,
    /// hpr's own: moments about the centre of mass, the full jet damping.
    Hpr,
}

/// The bound every metric is held to, as a fraction of RocketPy's value.
pub const METRIC_BOUND: f64 = 0.01;
/// The tighter bound on the apogee.
pub const APOGEE_BOUND: f64 = 0.002;

/// The validation crate's folder.
pub fn validation_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The design flown.
pub fn design_path() -> PathBuf {
    validation_dir().join("designs/rocketpy-calisto-tests-motor-at-minus-1.373.json")
}

/// A reference flight's file.
pub fn reference_path(variant: &str) -> PathBuf {
    validation_dir().join(format!("rocketpy/reference/calisto-{variant}.json"))
}

/// One RocketPy reference flight, as recorded.
#[derive(Debug, Clone)]
pub struct Reference {
    /// The variant's name.
    pub variant: String,
    /// The whole recorded JSON.
    pub json: Value,
}

fn read_json(path: &Path) -> Result<Value> {
    let text = std::fs::read_to_string(path).map_err(|error| HprError::io(path, &error))?;
    serde_json::from_str(&text).map_err(|error| HprError::Parse {
        file: path.display().to_string(),
        line: error.line(),
        message: error.to_string(),
    })
}

fn number(value: &Value, path: &str) -> Result<f64> {
    let mut at = value;
    for key in path.split('.') {
        at = &at[key];
    }
    at.as_f64().ok_or_else(|| HprError::invalid(format!("the reference should hold a number at `{path}`, got {at}")))
}

impl Reference {
    /// Reads `reference/calisto-<variant>.json`.
    pub fn load(variant: &str) -> Result<Self> {
        Ok(Self { variant: variant.to_string(), json: read_json(&reference_path(variant))? })
    }

    /// Reads `reference/weather-<day>.json`, a launch day of a weather file (`weather.py`).
    pub fn load_weather_day(day: &str) -> Result<Self> {
        let path = validation_dir().join(format!("rocketpy/reference/weather-{day}.json"));
        Ok(Self { variant: day.to_string(), json: read_json(&path)? })
    }

    /// RocketPy's value of each of the 14 metrics.
    pub fn metrics(&self) -> Result<BTreeMap<String, f64>> {
        METRICS.iter().map(|name| Ok((name.to_string(), number(&self.json["metrics"], name)?))).collect()
    }

    /// The number at a dotted path of the reference's `inputs`.
    pub fn input(&self, path: &str) -> Result<f64> {
        number(&self.json["inputs"], path)
    }
}

/// What hpr flew for a reference, and the flight.
#[derive(Debug)]
pub struct HprFlight {
    /// The flight.
    pub flight: Flight,
    /// The rocket flown (with its parachutes).
    pub rocket: Rocket,
    /// hpr's dry centre of mass's start height above the pad, m: RocketPy's heights are above it.
    pub start_height_m: f64,
}

/// The drag curve recorded in the reference, as a `table` drag (RocketPy's power-on curve is the
/// same as its power-off one for Calisto; the reference says so).
pub fn drag_table(reference: &Reference) -> Result<DragTable> {
    let drag = &reference.json["inputs"]["rocket"]["drag"];
    let rows = |key: &str| -> Result<Vec<[f64; 2]>> {
        let bad = || HprError::invalid(format!("the reference's drag rows `{key}` should be pairs of numbers"));
        drag[key]
            .as_array()
            .ok_or_else(bad)?
            .iter()
            .map(|row| Ok([row[0].as_f64().ok_or_else(bad)?, row[1].as_f64().ok_or_else(bad)?]))
            .collect()
    };
    let power_off = rows("power_off_mach_cd")?;
    let power_on =
        if drag["power_on_is_identical"].as_bool() == Some(true) { None } else { Some(rows("power_on_mach_cd")?) };
    DragTable::new(power_off, power_on, None)
}

/// hpr's flight of a reference's inputs, with RocketPy 1.13's rotational equations.
pub fn fly(reference: &Reference) -> Result<HprFlight> {
    fly_as(reference, Equations::RocketPy113)
}

/// hpr's flight of a reference's inputs with the rotational equations chosen.
pub fn fly_as(reference: &Reference, equations: Equations) -> Result<HprFlight> {
    fly_with(reference, |options| {
        if equations == Equations::RocketPy113 {
            options.moment_reference = MomentReference::RocketPy113;
            options.jet_damping = JetDamping::RocketPy;
        }
    })
}

/// hpr's flight of a reference's inputs, with its flight options changed by `adjust` (to see
/// what a setting does to the comparison).
pub fn fly_with(reference: &Reference, adjust: impl FnOnce(&mut FlightOptions)) -> Result<HprFlight> {
    fly_in(reference, Ok, adjust)
}

/// hpr's flight of a reference's inputs in the environment `environment_of` makes of the
/// reference's site (a weather file's day, say), with its flight options changed by `adjust`.
pub fn fly_in(
    reference: &Reference,
    environment_of: impl FnOnce(Environment) -> Result<Environment>,
    adjust: impl FnOnce(&mut FlightOptions),
) -> Result<HprFlight> {
    hpr_models::link();
    let design = std::fs::read_to_string(design_path()).map_err(|error| HprError::io(design_path(), &error))?;
    let mut rocket = Rocket::from_json(&design)?;
    let inclination_deg = reference.input("rail.inclination_deg")?;
    // hpr's dry centre of mass's start above the pad, the aft end at the rail's base.
    let start_height_m = (rocket.length_m() - rocket.dry_cg_m()) * inclination_deg.to_radians().sin();
    let parachutes = reference.json["inputs"]["parachutes"]["list"].as_array().cloned().unwrap_or_default();
    let find = |name: &str| {
        parachutes
            .iter()
            .find(|p| p["name"] == name)
            .cloned()
            .ok_or_else(|| HprError::NotFound(format!("the reference has no parachute `{name}`")))
    };
    let drogue = find("calisto_drogue_chute")?;
    let main = find("calisto_main_chute")?;
    let lag = |p: &Value| number(p, "lag_s");
    // Added in the order drogue (0), main (1); the main's opening releases the drogue.
    rocket.add_parachute(
        "drogue",
        ParachuteOptions {
            cd_s_m2: Some(number(&drogue, "cd_s_m2")?),
            lag_s: lag(&drogue)?,
            released_by: Some(1),
            ..Default::default()
        },
    )?;
    // RocketPy's trigger height is its dry centre of mass's above its start; hpr's is the centre
    // of mass's above the pad, the same point once the motor has burnt out.
    rocket.add_parachute(
        "main",
        ParachuteOptions {
            cd_s_m2: Some(number(&main, "cd_s_m2")?),
            trigger: "altitude".into(),
            altitude_m: Some(number(&main, "trigger")? + start_height_m),
            lag_s: lag(&main)?,
            ..Default::default()
        },
    )?;
    let environment = Environment::new(
        reference.input("site.latitude_deg")?,
        reference.input("site.longitude_deg")?,
        reference.input("site.elevation_m")?,
    )?
    .with_gravity("vertical_taylor")?;
    let (east, north) = (reference.input("wind.east_m_s")?, reference.input("wind.north_m_s")?);
    let speed = east.hypot(north);
    // The wind's from-direction, clockwise from north: the opposite of where the air goes.
    let from_deg = if speed > 0.0 { (-east).atan2(-north).to_degrees().rem_euclid(360.0) } else { 0.0 };
    let environment = environment_of(environment.with_constant_wind(speed, from_deg)?)?;
    let mut options = FlightOptions {
        inclination_deg,
        heading_deg: reference.input("rail.heading_deg")?,
        drag: Some(Arc::new(drag_table(reference)?)),
        rail_exit: RailExit::ForwardGuide,
        ..FlightOptions::default()
    };
    adjust(&mut options);
    let flight = Flight::new(&rocket, &environment, reference.input("rail.length_m")?, options)?;
    Ok(HprFlight { flight, rocket, start_height_m })
}
