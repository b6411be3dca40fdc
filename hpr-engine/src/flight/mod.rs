//! The flight: a rocket flown from a rail to the ground, with its events, recording and metrics.
//!
//! [`Flight::new`] flies as soon as it is called: the rail phase, 6-DOF free flight, descent
//! under canopy and the ground hit, integrated by an adaptive Dormand–Prince 5(4) pair whose
//! continuous extension places every event inside its step (see the book's How a flight is
//! simulated). The flight sees the rocket only through the [`Airframe`] trait and the world
//! through the [`Environment`]'s models.
//!
//! ```no_run
//! # fn fly(rocket: &dyn hpr_engine::airframe::Airframe) -> hpr_api::Result<()> {
//! use hpr_engine::environment::Environment;
//! use hpr_engine::flight::{Flight, FlightOptions};
//!
//! let site = Environment::new(32.99, -106.97, 1400.0)?.with_constant_wind(5.0, 270.0)?;
//! let options = FlightOptions { inclination_deg: 85.0, heading_deg: 270.0, ..FlightOptions::default() };
//! let flight = Flight::new(rocket, &site, 1.8, options)?;
//! println!("apogee {:.1} m at {:.2} s", flight.apogee_m(), flight.apogee_time_s());
//! # Ok(()) }
//! ```

mod air_grid;
mod bodies;
mod dynamics;
mod events;
mod extremes;
mod geodesy;
pub mod integrator;
pub(crate) mod json_read;
mod metrics;
mod model_cache;
mod recording;
mod run;
mod schedule;
mod state;
mod terminal_descent;

use std::borrow::Cow;
use std::sync::Arc;

use hpr_api::{Drag, HprError, Result, Site};
use serde::{Deserialize, Serialize};

pub use bodies::Body;
pub use dynamics::{DescentModel, JetDamping, MomentReference};
pub use events::{Event, EventKind};
pub use geodesy::offset_to_geodetic;
pub use metrics::{EnvelopeFlag, Landing, Summary, ALPHA_WATCH_MIN_MACH};
pub use recording::{column_index, Column, Recording, Sample, COLUMNS, COLUMN_COUNT};

use crate::airframe::Airframe;
use crate::environment::Environment;
use crate::known_issues::{self, IssueWarning};

/// Which rail guide ends the rail phase when it clears the rail's end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RailExit {
    /// The aft-most guide (the physical exit, Physics reference §3.5): travel = rail length − the aft
    /// guide's distance above the rocket's aft end (the aft end itself when there are no guides).
    #[default]
    AftGuide,
    /// RocketPy's `effective_1rl`: the forward guide passes the rail's end, the nozzle standing
    /// at the rail's base: travel = rail length − (nozzle − forward guide). For comparisons.
    ForwardGuide,
}

/// How to fly: the rail's direction, the recording's spacing, a drag override, the tolerances.
#[derive(Debug, Clone)]
pub struct FlightOptions {
    /// The rail's angle above the horizon, degrees (more than 0, at most 90; 90 by default).
    pub inclination_deg: f64,
    /// The rail's heading, degrees clockwise from north (0 by default).
    pub heading_deg: f64,
    /// A recording row every `interval_s` seconds (at least 0.001) instead of at every step.
    pub interval_s: Option<f64>,
    /// A drag model that replaces the rocket's own zero-lift drag C_D0 (and nothing else).
    pub drag: Option<Arc<dyn Drag>>,
    /// Which guide ends the rail phase.
    pub rail_exit: RailExit,
    /// The integrator's relative tolerance (1e-8 by default).
    pub relative_tolerance: f64,
    /// The integrator's absolute tolerance on position (m) and velocity (m/s), 1e-3 by default;
    /// the quaternion's is 1e-4 of it and the body rates' (rad/s) 0.1 of it.
    pub absolute_tolerance: f64,
    /// The longest flight, s, before it is given up (3600 by default).
    pub max_time_s: f64,
    /// The Coriolis acceleration of the Earth-fixed launch frame (on by default, as RocketPy
    /// flies; off for comparisons with codes that leave it out, or closed-form tests).
    pub coriolis: bool,
    /// The thrust corrected for the air's pressure where a motor's nozzle exit is known
    /// ([`crate::airframe::Airframe::ambient_pressure_thrust_n`]; on by default, off for
    /// comparisons with codes that fly the curve as measured, as RocketPy does).
    pub ambient_pressure_thrust: bool,
    /// How strong the jet damping is (the full derivation by default).
    pub jet_damping: JetDamping,
    /// The point the aerodynamic moments are taken about (the centre of mass by default).
    pub moment_reference: MomentReference,
    /// How the descent under canopy is flown: at the terminal velocity once the canopies hold
    /// the rocket there (by default: under half its steps, its landing within 0.5% of the
    /// drift of the integrated one's), or integrated as it is.
    pub descent: DescentModel,
}

impl Default for FlightOptions {
    fn default() -> Self {
        Self {
            inclination_deg: 90.0,
            heading_deg: 0.0,
            interval_s: None,
            drag: None,
            rail_exit: RailExit::AftGuide,
            relative_tolerance: 1e-8,
            absolute_tolerance: 1e-3,
            max_time_s: 3600.0,
            coriolis: true,
            ambient_pressure_thrust: true,
            jet_damping: JetDamping::Full,
            moment_reference: MomentReference::CentreOfMass,
            descent: DescentModel::Terminal,
        }
    }
}

/// A flown flight: its recording, events, metrics and flags.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Flight {
    /// hpr's version, as every file it writes records (a flight read back keeps its writer's).
    hpr_version: Cow<'static, str>,
    site: Site,
    rail_length_m: f64,
    inclination_deg: f64,
    heading_deg: f64,
    summary: Summary,
    events: Vec<Event>,
    envelope_flags: Vec<EnvelopeFlag>,
    /// The known errors of hpr's drag and stability the flight meets (after the envelope flags
    /// in the JSON, which is additive for readers of the record).
    issue_warnings: Vec<IssueWarning>,
    notes: Vec<String>,
    recording: Recording,
    /// Each body of a staged flight, the stack's top first (empty for a rocket of one stage,
    /// which stays one body).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    bodies: Vec<Body>,
}

/// Flies `airframe` as [`Flight::new`] does and returns its summary alone, the same bit for
/// bit, keeping no recording (what a Monte Carlo flight needs, at a tenth less work).
pub fn fly_summary(
    airframe: &dyn Airframe,
    environment: &Environment,
    rail_length_m: f64,
    options: &FlightOptions,
) -> Result<Summary> {
    Ok(fly_body_summaries(airframe, environment, rail_length_m, options)?.swap_remove(0))
}

/// Flies `airframe` as [`fly_summary`] does and returns every body's summary: the flight's own
/// first (the one [`fly_summary`] returns), then, for a staged flight, each body that dropped
/// away, in [`Flight::bodies`]' order (each landing names its body).
pub fn fly_body_summaries(
    airframe: &dyn Airframe,
    environment: &Environment,
    rail_length_m: f64,
    options: &FlightOptions,
) -> Result<Vec<Summary>> {
    check_options(rail_length_m, options)?;
    if let Some(staging) = airframe.staging()? {
        let (bodies, _) = bodies::fly_staged(&staging, environment, rail_length_m, options)?;
        return Ok(bodies.into_iter().map(|body| body.summary).collect());
    }
    Ok(vec![run::fly(airframe, environment, rail_length_m, options, run::Keep::Summary)?.summary])
}

/// The longest launch rail a flight may start on, m: far past any rail or tower rockets are
/// flown from (a few metres to some tens), so that a rail no rocket leaves is refused by name
/// instead of flying for the longest flight time on it.
pub const MAX_RAIL_LENGTH_M: f64 = 100.0;

/// The rail and options a flight is flown with, checked.
fn check_options(rail_length_m: f64, options: &FlightOptions) -> Result<()> {
    hpr_api::require_positive("the rail length", rail_length_m, "m")?;
    if rail_length_m > MAX_RAIL_LENGTH_M {
        return Err(HprError::invalid(format!(
            "the rail length must be at most {MAX_RAIL_LENGTH_M} m, longer than any launch rail or tower, got {} m",
            hpr_api::readable_number(rail_length_m)
        )));
    }
    if !(options.inclination_deg.is_finite() && options.inclination_deg > 0.0 && options.inclination_deg <= 90.0) {
        return Err(HprError::invalid(format!(
            "the rail's inclination must be above 0 and at most 90 degrees, got {} deg",
            hpr_api::readable_number(options.inclination_deg)
        )));
    }
    hpr_api::require_finite("the rail's heading", options.heading_deg, "deg")?;
    if let Some(interval_s) = options.interval_s {
        if !(interval_s.is_finite() && interval_s >= 0.001) {
            return Err(HprError::invalid(format!(
                "the recording interval must be at least 0.001 s, got {} s",
                hpr_api::readable_number(interval_s)
            )));
        }
    }
    if !(options.relative_tolerance.is_finite() && options.relative_tolerance > 0.0 && options.relative_tolerance < 0.1)
    {
        return Err(HprError::invalid(format!(
            "the relative tolerance must be above 0 and below 0.1, got {}",
            options.relative_tolerance
        )));
    }
    hpr_api::require_positive("the longest flight time", options.max_time_s, "s")?;
    hpr_api::require_positive("the absolute tolerance", options.absolute_tolerance, "m")?;
    Ok(())
}

impl Flight {
    /// Flies `airframe` from a rail `rail_length_m` long at the environment's site.
    pub fn new(
        airframe: &dyn Airframe,
        environment: &Environment,
        rail_length_m: f64,
        options: FlightOptions,
    ) -> Result<Self> {
        check_options(rail_length_m, &options)?;
        if let Some(staging) = airframe.staging()? {
            return Self::staged(&staging, environment, rail_length_m, options);
        }
        let outcome = run::fly(airframe, environment, rail_length_m, &options, run::Keep::Recording)?;
        let issue_warnings = known_issues::for_flight(
            airframe,
            environment,
            options.drag.is_none(),
            outcome.extremes.max_mach_and_time_s(),
            &outcome.events,
        )?;
        Ok(Self {
            hpr_version: Cow::Borrowed(env!("CARGO_PKG_VERSION")),
            site: environment.site(),
            rail_length_m,
            inclination_deg: options.inclination_deg,
            heading_deg: options.heading_deg,
            summary: outcome.summary,
            events: outcome.events,
            envelope_flags: outcome.envelope_flags,
            issue_warnings,
            notes: outcome.notes,
            recording: outcome.recording,
            bodies: Vec::new(),
        })
    }

    /// A staged flight: every body flown to the ground; the flight's own record is the stack's
    /// top's (the body that carries the nose), each body's is in [`Flight::bodies`].
    fn staged(
        staging: &crate::rocket::Staging,
        environment: &Environment,
        rail_length_m: f64,
        options: FlightOptions,
    ) -> Result<Self> {
        let (bodies, top_extremes) = bodies::fly_staged(staging, environment, rail_length_m, &options)?;
        let top = &bodies[0];
        let sustainer = staging.segments.last().map(|s| &s.rocket).ok_or_else(|| {
            HprError::Integration("a staged flight needs a stack to fly, and its plan has none".into())
        })?;
        let issue_warnings = known_issues::for_flight(
            sustainer,
            environment,
            options.drag.is_none(),
            top_extremes.max_mach_and_time_s(),
            &top.events,
        )?;
        Ok(Self {
            hpr_version: env!("CARGO_PKG_VERSION").into(),
            site: environment.site(),
            rail_length_m,
            inclination_deg: options.inclination_deg,
            heading_deg: options.heading_deg,
            summary: top.summary.clone(),
            events: top.events.clone(),
            envelope_flags: top.envelope_flags.clone(),
            issue_warnings,
            notes: top.notes.clone(),
            recording: top.recording.clone(),
            bodies,
        })
    }

    /// Each body of a staged flight, the stack's top (the flight's own record) first, then each
    /// stage that dropped away in the order it separated; empty for a rocket of one stage.
    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }

    /// Every recorded row's body in turn: a staged flight's each body with its name (the stack's
    /// top first, then each stage in the order it dropped, each from the pad to its own ground
    /// hit); any other flight's own recording, with no name. What the exports write.
    pub fn body_recordings(&self) -> Vec<(Option<&str>, &Recording)> {
        if self.bodies.is_empty() {
            vec![(None, &self.recording)]
        } else {
            self.bodies.iter().map(|body| (Some(body.name.as_str()), &body.recording)).collect()
        }
    }

    /// Each recorded row's body name, in [`Self::body_recordings`]' order; `None` for a flight of
    /// one body, whose rows name none.
    pub fn recorded_row_bodies(&self) -> Option<Vec<&str>> {
        let bodies = self.body_recordings();
        bodies[0].0.is_some().then(|| {
            bodies.iter().flat_map(|(body, recording)| vec![body.unwrap_or_default(); recording.len()]).collect()
        })
    }

    /// Column `index` of every recorded row, in [`Self::body_recordings`]' order.
    pub fn recorded_column(&self, index: usize) -> Vec<f64> {
        self.body_recordings().iter().flat_map(|(_, recording)| recording.column_values(index)).collect()
    }

    /// Highest height of the centre of mass above the pad, m.
    pub fn apogee_m(&self) -> f64 {
        self.summary.apogee_m
    }

    /// When the apogee was reached, s.
    pub fn apogee_time_s(&self) -> f64 {
        self.summary.apogee_time_s
    }

    /// Highest speed, m/s.
    pub fn max_speed_m_s(&self) -> f64 {
        self.summary.max_speed_m_s
    }

    /// Highest Mach number.
    pub fn max_mach(&self) -> f64 {
        self.summary.max_mach
    }

    /// Speed as the rail guide clears the rail, m/s.
    pub fn rail_exit_speed_m_s(&self) -> f64 {
        self.summary.rail_exit_speed_m_s
    }

    /// The landing.
    pub fn landing(&self) -> &Landing {
        &self.summary.landing
    }

    /// Every metric.
    pub fn summary(&self) -> &Summary {
        &self.summary
    }

    /// What happened, in order.
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Where the flight went past what the models are trusted for (empty when nowhere).
    pub fn envelope_flags(&self) -> &[EnvelopeFlag] {
        &self.envelope_flags
    }

    /// The known errors of hpr's drag and stability this flight meets (empty when none), each
    /// with its number in the book's Known issues chapter ([`crate::known_issues`]).
    pub fn issue_warnings(&self) -> &[IssueWarning] {
        &self.issue_warnings
    }

    /// What the flight has to say about itself (a rocket with no parachute, ...).
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// The launch site.
    pub fn site(&self) -> Site {
        self.site
    }

    /// The recording.
    pub fn recording(&self) -> &Recording {
        &self.recording
    }

    /// The recording's columns, in order.
    pub fn columns(&self) -> &'static [Column] {
        &COLUMNS
    }

    /// One column's values, one per row.
    pub fn column(&self, name: &str) -> Result<Vec<f64>> {
        let index = column_index(name).ok_or_else(|| {
            let names: Vec<&str> = COLUMNS.iter().map(|c| c.name).collect();
            HprError::NotFound(format!("no column named `{name}`; the columns are: {}", names.join(", ")))
        })?;
        Ok(self.recording.column_values(index))
    }

    /// The whole record (settings, summary, events, flags, notes and recording) as JSON text.
    pub fn to_json(&self) -> Result<String> {
        serde_json::to_string(self).map_err(|error| HprError::Model(format!("the flight would not serialize: {error}")))
    }
}
