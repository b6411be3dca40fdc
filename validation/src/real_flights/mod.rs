//! Eight flown rockets (RocketPy's real-flight examples) flown by hpr with its own drag and with
//! the team's drag curve, against the measured apogees, the flight logs and RocketPy 1.13.
//!
//! The inputs are `real-flights/flights.json` (the notebooks' figures and the suite's
//! assumptions); the designs hpr builds from them are written to `real-flights/<rocket>.hpr`;
//! RocketPy's flights of the same inputs are recorded in `rocketpy/reference/real-flights.json`
//! by `rocketpy/real_flights.py`. The thrust curves, drag curves and logs are read from
//! RocketPy's data folder ([`spec::rocketpy_data_dir`]); without it nothing here runs.

pub mod altimeter;
pub mod evidence;
pub mod hybrid;
pub mod log;
pub mod motor;
pub mod report;
pub mod rocket;
pub mod spec;

use std::sync::Arc;

use hpr_api::{HprError, Result};
use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions, JetDamping, MomentReference, RailExit};
use hpr_engine::rocket::Rocket;
use hpr_models::atmosphere::{ProfileAtmosphere, ProfileLevel};
use hpr_models::drag::{read_drag_curve_csv_any_order, DragCurve, DragTable};
use serde_json::Value;

use spec::{read_text, rocketpy_data_dir, CurveSpec, RocketSpec};

/// Which drag a flight flies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DragChoice {
    /// hpr's own build-up from the design.
    Own,
    /// The team's curve.
    Team,
}

/// One curve's rows: a file read sorted (its repeated Mach rows averaged), rows, or a constant.
fn curve_rows(curve: &CurveSpec) -> Result<Vec<[f64; 2]>> {
    if let Some(cd) = curve.constant {
        return Ok(vec![[0.0, cd]]);
    }
    if let Some(points) = &curve.points {
        return Ok(points.clone());
    }
    let file = curve
        .file
        .as_deref()
        .ok_or_else(|| HprError::invalid("a drag curve needs a file, points or a constant, got none"))?;
    read_drag_curve_csv_any_order(&read_text(&rocketpy_data_dir().join(file))?, file)
}

/// The team's drag as a table, scaled as the notebook scales it.
pub fn team_drag(spec: &RocketSpec) -> Result<DragTable> {
    let mut off = curve_rows(&spec.drag.power_off)?;
    let mut on = spec.drag.power_on.as_ref().map(curve_rows).transpose()?;
    if let Some([mach, cd]) = spec.drag.scale_to_cd_at_mach {
        let factor = cd / DragCurve::new("power_off", &off)?.at(mach);
        for row in off.iter_mut().chain(on.iter_mut().flatten()) {
            row[1] *= factor;
        }
    }
    if let Some(factor) = spec.drag.power_on_factor {
        on = Some(off.iter().map(|r| [r[0], r[1] * factor]).collect());
    }
    DragTable::new(off, on, None)
}

/// The day's air of `real-flights/weather/<rocket>.json` (written by `real-flights/weather.py`
/// from the day's ERA5 file or the flight's own sounding), when there is one.
pub fn weather(spec: &RocketSpec) -> Result<Option<ProfileAtmosphere>> {
    #[derive(serde::Deserialize)]
    struct WeatherFile {
        source: String,
        levels: Vec<ProfileLevel>,
    }
    let path = spec::suite_dir().join("weather").join(format!("{}.json", spec.file));
    if !path.exists() {
        return Ok(None);
    }
    let file: WeatherFile = serde_json::from_str(&read_text(&path)?).map_err(|error| HprError::Parse {
        file: path.display().to_string(),
        line: error.line(),
        message: error.to_string(),
    })?;
    Ok(Some(ProfileAtmosphere::new(file.source, file.levels)?))
}

/// A flight of a suite rocket and what is read off it.
#[derive(Debug)]
pub struct SuiteFlight {
    /// The flight.
    pub flight: Flight,
    /// (time since ignition s, centre of mass's height above its start m) to apogee.
    pub ascent: Vec<[f64; 2]>,
    /// Apogee: the centre of mass's highest height above its start, m.
    pub apogee_gain_m: f64,
    /// That gain as a barometric altimeter riding along reads it in the flight's air
    /// ([`altimeter::altimeter_gain_m`]), m.
    pub altimeter_gain_m: f64,
    /// The centre of mass's start above sea level, m.
    pub start_asl_m: f64,
}

/// How a suite flight is flown.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Setup {
    /// hpr as a user flies it: its own equations, body lift, `ellipsoidal` gravity.
    Hpr,
    /// RocketPy's inputs and conventions: no body lift, its gravity, its rotational equations
    /// (RocketPy-Team/RocketPy#1186), rail exit at the forward button, the thrust curve flown as
    /// measured (no correction for the air's pressure).
    AsRocketPy,
}

/// The environment and flight options a suite flight flies: the day's air ([`weather`]; the
/// standard atmosphere and calm where there is none), the rail, the drag chosen and the setup's
/// conventions.
pub fn flight_inputs(spec: &RocketSpec, drag: DragChoice, setup: Setup) -> Result<(Environment, FlightOptions)> {
    hpr_models::link();
    let launch = &spec.launch;
    let mut environment = Environment::new(launch.latitude_deg, launch.longitude_deg, launch.elevation_m)?;
    if let Some(air) = weather(spec)? {
        environment = environment.with_wind_model(Arc::new(air.wind())).with_atmosphere_model(Arc::new(air));
    }
    let mut options = FlightOptions {
        inclination_deg: launch.inclination_deg,
        heading_deg: launch.heading_deg,
        // Rows every 0.1 s: the log is compared between them, and a coasting step is seconds long.
        interval_s: Some(0.1),
        drag: match drag {
            DragChoice::Own => None,
            DragChoice::Team => Some(Arc::new(team_drag(spec)?)),
        },
        ..FlightOptions::default()
    };
    if setup == Setup::AsRocketPy {
        environment = environment.with_gravity("vertical_taylor")?;
        options.moment_reference = MomentReference::RocketPy113;
        options.jet_damping = JetDamping::RocketPy;
        options.rail_exit = RailExit::ForwardGuide;
        // RocketPy flies the thrust curve as measured, whatever the air's pressure.
        options.ambient_pressure_thrust = false;
    }
    Ok((environment, options))
}

/// Flies `rocket` (built from `spec`) with the drag chosen ([`flight_inputs`]); RocketPy's
/// setup also takes the body's lift off, as RocketPy has none.
pub fn fly(spec: &RocketSpec, rocket: &Rocket, drag: DragChoice, setup: Setup) -> Result<SuiteFlight> {
    let mut rocket = rocket.clone();
    if setup == Setup::AsRocketPy {
        rocket.set_body_lift(false);
    }
    let (environment, options) = flight_inputs(spec, drag, setup)?;
    let flight = Flight::new(&rocket, &environment, spec.launch.rail_length_m, options)?;
    let ascent = hpr_formats::flight_log::ascent(&flight)?;
    let start = flight.column("height_above_ground_m")?.first().copied().unwrap_or(0.0);
    let apogee_gain_m = flight.apogee_m() - start;
    let start_asl_m = spec.launch.elevation_m + start;
    let altimeter_gain_m = altimeter::altimeter_gain_m(&environment, start_asl_m, apogee_gain_m)?;
    Ok(SuiteFlight { flight, ascent, apogee_gain_m, altimeter_gain_m, start_asl_m })
}

/// RocketPy's recorded flights (`rocketpy/reference/real-flights.json`).
pub fn rocketpy_reference() -> Result<Value> {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("rocketpy/reference/real-flights.json");
    let text = read_text(&path)?;
    serde_json::from_str(&text).map_err(|error| HprError::Parse {
        file: path.display().to_string(),
        line: error.line(),
        message: error.to_string(),
    })
}

/// The rocket's `.hpr` design file: the design, where it came from, and its launch.
pub fn design_file(spec: &RocketSpec) -> Result<String> {
    let launch = &spec.launch;
    let design = hpr_formats::design_file::LoadedDesign {
        rocket: rocket::build(spec)?,
        source: hpr_formats::design_file::DesignSource {
            file: format!("RocketPy docs/examples/{} (validation/real-flights/flights.json)", spec.notebook),
            format: "rocketpy_notebook".into(),
            configuration: Some(format!("{}, {}", spec.team, spec.event)),
            configuration_id: None,
        },
        launch: Some(hpr_formats::design_file::LaunchDefaults {
            rail_length_m: Some(launch.rail_length_m),
            inclination_deg: Some(launch.inclination_deg),
            heading_deg: Some(launch.heading_deg),
            latitude_deg: Some(launch.latitude_deg),
            longitude_deg: Some(launch.longitude_deg),
            elevation_m: Some(launch.elevation_m),
            wind_speed_m_s: None,
            wind_from_deg: None,
        }),
        cd_override: None,
        drag_table: None,
    };
    hpr_formats::design_file::write_hpr(&design, &[])
}
