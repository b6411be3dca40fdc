//! The flight's loop: liftoff, stepping, events, recovery and the ground.

use hpr_api::{HprError, Result, Vector3};

use super::dynamics::{angle_of_attack_rad, Dynamics, Evaluation, Phase};
use super::events::{find_crossing, Event, EventKind};
use super::extremes::{peak_search, FlightExtremes, Reached};
use super::geodesy::offset_to_geodetic;
use super::integrator::{
    attempt_step, Attempt, StateVector, Step, Tolerances, POSITION_LEN, STATE_LEN, TRANSLATION_LEN,
};
use super::metrics::{self, EnvelopeFlag, Landing, RowExtremes, Summary};
use super::recording::{Recording, Sample, COLUMN_COUNT};
use super::schedule::{bends_ending_steps, Schedule};
use super::state::{self, QUATERNION};
use super::{FlightOptions, RailExit};
use crate::airframe::{Airframe, Trigger};
use crate::environment::Environment;

/// The longest step, s: it keeps the recording dense enough to read between rows on a long
/// descent; accuracy is held by the tolerances, not by this.
const MAX_STEP_S: f64 = 5.0;
/// The longest step at the terminal velocity, s: there only the position is integrated, along
/// a path as smooth as the air and the wind, and the tolerances allow steps of minutes; a
/// recording that wants rows closer than this asks for an interval. Calisto's calm flight
/// takes 15 steps at its terminal velocity under it where it took 59 under [`MAX_STEP_S`], its
/// landing moved 1e-7 m.
const TERMINAL_MAX_STEP_S: f64 = 60.0;
/// The first step at liftoff, s.
const FIRST_STEP_S: f64 = 1e-3;
/// A step longer than this whose trial stages a model refuses is retried ten times shorter, s.
const RETRY_ABOVE_S: f64 = 1e-3;
/// Event times are located to this, s.
const EVENT_TOLERANCE_S: f64 = 1e-10;
/// A thrust curve whose last point is above this is noted as ending before its thrust does, N.
const ENDING_THRUST_NOTED_N: f64 = 1.0;
/// The liftoff search's first scan step, s.
const LIFTOFF_SCAN_S: f64 = 1e-3;
/// A dropped stage that is statically unstable tumbles once its angle of attack passes this,
/// rad: 17°, where the axial-drag factor of the Physics reference §5.3 peaks and the linear
/// normal-force model has long stopped describing the body (the Stages chapter). It agrees
/// with where OpenRocket's stored booster branches record their `tumble` events (17-18°).
const TUMBLE_ALPHA_RAD: f64 = 17.0 * std::f64::consts::PI / 180.0;
/// How far past the ground, s, a step at the terminal velocity may reach: its stages are asked
/// the air and wind no further below the ground than the descent covers in this time.
const PAST_THE_GROUND_S: f64 = 1e-3;

/// What a flight came to.
pub struct Outcome {
    pub summary: Summary,
    pub events: Vec<Event>,
    pub envelope_flags: Vec<EnvelopeFlag>,
    pub notes: Vec<String>,
    pub recording: Recording,
    /// The summary's extremes over this flight's own steps and events (a staged flight's
    /// bodies join those of the segments each flew).
    pub extremes: RowExtremes,
    /// Where it was when it stopped at its stop time (a separation), to go on from.
    pub end: Option<Resume>,
}

/// A parachute's state, handed from one body's flight to the next at a separation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CanopyState {
    /// Its charge has not fired.
    Waiting,
    /// Fired, fully open at this time, s.
    Fired { opens_at_s: f64 },
    /// Fully open since this time, s.
    Open { since_s: f64 },
    /// Cut away.
    Released,
}

/// Where a body's flight starts when it does not start on the rail: the stack's state at a
/// separation, moved to the body's own centre of mass.
#[derive(Debug, Clone)]
pub struct Resume {
    /// When, s since launch.
    pub time_s: f64,
    /// The body's state then.
    pub state: StateVector,
    /// The apogee has passed.
    pub apogee_seen: bool,
    /// The last motor has burnt out (the rows after are no longer under power).
    pub burnout_s: Option<f64>,
    /// Each of the body's parachutes' state.
    pub canopies: Vec<CanopyState>,
    /// Some for a dropped stage: it flies in 6-DOF with its own aerodynamics and, when it is
    /// statically unstable, tumbles past [`TUMBLE_ALPHA_RAD`] as a point mass with this drag
    /// area (m²) until a canopy opens.
    pub tumbling_drag_area_m2: Option<f64>,
    /// The event the body's flight begins with (a separation, with the stage's index).
    pub event: Option<(EventKind, Option<usize>)>,
}

/// What a flight keeps of its rows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Keep {
    /// Every row, and the envelope flags and notes made from them.
    Recording,
    /// Only the summary: the same bit for bit (its extremes are the flight's, not the rows'),
    /// the recording, flags and notes are left empty, and a point's pitch and heading (which no
    /// metric reads) and its static margin after burnout (outside an event) are not worked out.
    Summary,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Canopy {
    Waiting,
    Fired,
    Open,
    Released,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Node {
    /// A bend in the thrust curve: nothing happens, the step just ends there.
    Kink,
    Burnout,
    Fire(usize),
    Open(usize),
    /// A motor lit after launch lights.
    Ignition(usize),
    /// The flight stops here (a separation), to go on as other bodies.
    Stop,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Crossing {
    RailExit,
    Apogee,
    Ground,
    Altitude(usize),
    Tumble,
}

struct Run<'a> {
    airframe: &'a dyn Airframe,
    dynamics: Dynamics<'a>,
    tolerances: Tolerances,
    interval_s: Option<f64>,
    max_time_s: f64,
    rail_start: Vector3,
    rail_axis: Vector3,
    exit_travel_m: f64,
    canopies: Vec<Canopy>,
    nodes: Schedule<Node>,
    apogee_seen: bool,
    keep: Keep,
    recording: Recording,
    extremes: FlightExtremes,
    /// When the burnout event happened (rows after it are no longer under power).
    burnout_s: Option<f64>,
    events: Vec<Event>,
    /// The most positive pitching-moment slope seen under power where no margin exists.
    margin_less: Option<(f64, f64, f64)>,
    /// The last row's attitude (its bits) and its pitch and heading: with the attitude held
    /// (on the rail, under canopy) the rows repeat them, and the arcsine and arctangent are
    /// left out.
    axis_angles_at: Option<([u64; 4], (f64, f64))>,
    ended: bool,
    /// Where it stopped at its stop time.
    end: Option<Resume>,
    elevation_m: f64,
    /// A dropped stage unstable at its separation, flying nose first until it tumbles.
    may_tumble: bool,
    /// The wind at the start of the step being taken (ENU, m/s): the tumbling angle's
    /// crossing is found in the flow through it.
    step_wind_enu_m_s: Vector3,
}

/// Flies the airframe, keeping what `keep` says.
pub fn fly(
    airframe: &dyn Airframe,
    environment: &Environment,
    rail_length_m: f64,
    options: &FlightOptions,
    keep: Keep,
) -> Result<Outcome> {
    fly_from(airframe, environment, rail_length_m, options, keep, None, f64::INFINITY)
}

/// Flies the airframe from the rail (`start` None) or from where another body's flight left
/// it, to the ground or, when `stop_at_s` comes first, to then (the outcome's `end`).
pub fn fly_from(
    airframe: &dyn Airframe,
    environment: &Environment,
    rail_length_m: f64,
    options: &FlightOptions,
    keep: Keep,
    start: Option<Resume>,
    stop_at_s: f64,
) -> Result<Outcome> {
    if let Some(members) = environment.ensemble() {
        return Err(HprError::invalid(format!(
            "the environment holds {} ensemble members of a weather file: a flight flies one (choose an ensemble member), a Monte Carlo run draws one per flight",
            members.len()
        )));
    }
    let inclination = options.inclination_deg.to_radians();
    let heading = options.heading_deg.to_radians();
    let attitude = state::rail_attitude(inclination, heading);
    let rail_axis = state::body_to_launch(&attitude).column(2).into_owned();
    // The drag the flight is given, or the airframe's own: the flight asks one model either way.
    let own_drag = airframe.own_drag();
    let drag = options.drag.as_deref().unwrap_or(own_drag.as_ref());
    let mut dynamics = Dynamics::new(
        airframe,
        environment,
        drag,
        rail_axis,
        options.coriolis,
        options.jet_damping,
        options.moment_reference,
    );
    dynamics.phase = Phase::Rail;
    dynamics.descent_model = options.descent;
    dynamics.ambient_pressure_thrust = options.ambient_pressure_thrust;

    let length_m = airframe.length_m();
    let guides = airframe.rail_guides();
    let exit_travel_m = match options.rail_exit {
        RailExit::AftGuide => rail_length_m - (length_m - guides.aft_m.unwrap_or(length_m)),
        RailExit::ForwardGuide => {
            let forward = guides.forward_m.ok_or_else(|| {
                HprError::invalid(
                    "a rail exit at the forward guide needs a forward rail guide, and the rocket has none",
                )
            })?;
            rail_length_m - (airframe.nozzle().0 - forward)
        }
    };
    if exit_travel_m.is_nan() || exit_travel_m <= 0.0 {
        return Err(HprError::invalid(format!(
            "the rail must be longer than the rocket stands below its rail guide; a {rail_length_m} m rail leaves {exit_travel_m:.3} m of travel"
        )));
    }

    let (liftoff_s, rail_start, y) = match &start {
        None => {
            let liftoff_s = find_liftoff(airframe, environment, rail_axis, options.ambient_pressure_thrust)?;
            let start_mass = airframe.mass_properties(liftoff_s)?;
            // The rocket stands on the rail with its aft end at the rail's base, the pad.
            let rail_start = rail_axis * (length_m - start_mass.cg_m);
            let mut y = [0.0; STATE_LEN];
            y[0] = rail_start.x;
            y[1] = rail_start.y;
            y[2] = rail_start.z;
            y[QUATERNION..QUATERNION + 4].copy_from_slice(&attitude);
            (liftoff_s, rail_start, y)
        }
        Some(resume) => (resume.time_s, Vector3::zeros(), resume.state),
    };
    // From the rail, what is at liftoff has happened; a resumed flight handles what is at its
    // start first.
    let ahead = |time_s: f64| if start.is_none() { time_s > liftoff_s } else { time_s >= liftoff_s };

    let mut nodes = Vec::new();
    for time_s in bends_ending_steps(airframe.thrust_breakpoints_s()) {
        if ahead(time_s) {
            nodes.push((time_s, Node::Kink));
        }
    }
    for (motor, time_s) in airframe.ignitions_s() {
        if time_s.is_finite() && ahead(time_s) {
            nodes.push((time_s, Node::Ignition(motor)));
        }
    }
    let burnout_s = airframe.burnout_time_s();
    if burnout_s.is_finite() && ahead(burnout_s) && start.as_ref().is_none_or(|r| r.burnout_s.is_none()) {
        nodes.push((burnout_s, Node::Burnout));
    }
    if stop_at_s.is_finite() {
        nodes.push((stop_at_s, Node::Stop));
    }
    let canopies_from = |index: usize| start.as_ref().map_or(CanopyState::Waiting, |r| r.canopies[index]);
    for (index, parachute) in airframe.parachutes().iter().enumerate() {
        non_negative(|| format!("parachute `{}`'s lag", parachute.name), parachute.lag_s, "s")?;
        if let Some(releaser) = parachute.released_by {
            if releaser >= airframe.parachutes().len() || releaser == index {
                return Err(HprError::invalid(format!(
                    "parachute `{}` is released by parachute {releaser}, but that must be another of the rocket's {} parachutes",
                    parachute.name,
                    airframe.parachutes().len()
                )));
            }
        }
        match canopies_from(index) {
            CanopyState::Waiting => {}
            CanopyState::Fired { opens_at_s } => {
                nodes.push((opens_at_s, Node::Open(index)));
                continue;
            }
            _ => continue,
        }
        match parachute.trigger {
            Trigger::Time { time_s } => {
                nodes.push((hpr_api::require_finite("a trigger time", time_s, "s")?.max(liftoff_s), Node::Fire(index)))
            }
            Trigger::MotorDelay { motor } => {
                let time_s = airframe.ejection_time_s(motor).ok_or_else(|| {
                    HprError::invalid(format!(
                        "parachute `{}` opens at motor {motor}'s ejection charge, but that motor has no delay",
                        parachute.name
                    ))
                })?;
                nodes.push((time_s.max(liftoff_s), Node::Fire(index)));
            }
            Trigger::Altitude { altitude_m } => {
                non_negative(|| format!("parachute `{}`'s trigger altitude", parachute.name), altitude_m, "m")?;
            }
            // A staged flight gives each body its separation times; here none comes.
            Trigger::Apogee | Trigger::LowerStageSeparation => {}
        }
    }

    let a = options.absolute_tolerance;
    let absolute = [a, a, a, a, a, a, 1e-4 * a, 1e-4 * a, 1e-4 * a, 1e-4 * a, 0.1 * a, 0.1 * a, 0.1 * a];
    let mut run = Run {
        airframe,
        dynamics,
        tolerances: Tolerances { relative: options.relative_tolerance, absolute },
        interval_s: options.interval_s,
        max_time_s: options.max_time_s,
        rail_start,
        rail_axis,
        exit_travel_m,
        canopies: vec![Canopy::Waiting; airframe.parachutes().len()],
        nodes: Schedule::new(nodes),
        apogee_seen: start.as_ref().is_some_and(|r| r.apogee_seen),
        keep,
        // A summary keeps no rows, and makes no room for them.
        recording: if keep == Keep::Recording { Recording::for_a_flight() } else { Recording::default() },
        extremes: FlightExtremes::default(),
        burnout_s: start.as_ref().and_then(|r| r.burnout_s),
        events: Vec::new(),
        margin_less: None,
        axis_angles_at: None,
        ended: false,
        end: None,
        elevation_m: environment.site().elevation_m,
        may_tumble: false,
        step_wind_enu_m_s: Vector3::zeros(),
    };
    match start {
        None => {
            // A motor lit after launch but before liftoff (an air start of the only motor) is
            // an event on the pad.
            for (motor, time_s) in airframe.ignitions_s() {
                if time_s <= liftoff_s {
                    run.push_event(EventKind::Ignition, Some(motor), time_s, &y, None)?;
                }
            }
            run.push_event(EventKind::Liftoff, None, liftoff_s, &y, None)?
        }
        Some(resume) => run.resume(resume, &y)?,
    }
    run.integrate(liftoff_s, y)?;
    run.finish(environment)
}

/// The first time the thrust (with what the pad's air pressure adds, when `ambient_pressure`)
/// exceeds the weight's component along the rail: a scan, then bisection to a microsecond.
fn find_liftoff(
    airframe: &dyn Airframe,
    environment: &Environment,
    rail_axis: Vector3,
    ambient_pressure: bool,
) -> Result<f64> {
    let site = environment.site();
    let gravity = environment
        .gravity()
        .acceleration_enu_m_s2(&hpr_api::GravityContext { site, position_enu_m: Vector3::zeros() })?;
    let along = -gravity.dot(&rail_axis);
    let pad_pressure_pa =
        environment.atmosphere().air(&hpr_api::AtmosphereContext { height_m: site.elevation_m })?.pressure_pa;
    let thrust = |t: f64| -> Result<f64> {
        let curve_n = airframe.thrust_n(t)?;
        let gain_n = if ambient_pressure { airframe.ambient_pressure_thrust_n(t, pad_pressure_pa)? } else { 0.0 };
        Ok(curve_n + gain_n)
    };
    let excess = |t: f64| -> Result<f64> { Ok(thrust(t)? - airframe.mass_properties(t)?.mass_kg * along) };
    let end_s = airframe.burnout_time_s();
    if !(end_s.is_finite() && end_s > 0.0) {
        return Err(HprError::invalid(format!(
            "the rocket must have a motor that burns, but its burnout time is {end_s} s"
        )));
    }
    let mut before = 0.0;
    if excess(0.0)? > 0.0 {
        return Ok(0.0);
    }
    let mut t = LIFTOFF_SCAN_S;
    while t <= end_s {
        if excess(t)? > 0.0 {
            let mut after = t;
            while after - before > 1e-6 {
                let mid = 0.5 * (before + after);
                if excess(mid)? > 0.0 {
                    after = mid;
                } else {
                    before = mid;
                }
            }
            return Ok(after);
        }
        before = t;
        t += LIFTOFF_SCAN_S;
    }
    Err(HprError::invalid(format!(
        "the motor's thrust never exceeds the rocket's weight along the rail ({:.1} N at liftoff): the rocket cannot lift off",
        airframe.mass_properties(0.0)?.mass_kg * along
    )))
}

/// [`hpr_api::require_non_negative`] with its name made only when the check fails, so a flight
/// formats no message it does not show.
fn non_negative(name: impl FnOnce() -> String, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        hpr_api::require_non_negative(&name(), value, unit)
    }
}

/// The angle between the body's axis and its flow through air moving at `wind` (ENU, m/s), rad.
fn flow_angle_rad(y: &StateVector, wind: Vector3) -> f64 {
    let axis = state::body_to_launch(&state::quaternion(y)).column(2).into_owned();
    let flow = state::velocity(y) - wind;
    let speed = flow.norm();
    if speed <= 0.0 {
        return 0.0;
    }
    (axis.dot(&flow) / speed).clamp(-1.0, 1.0).acos()
}

fn normalise(y: &mut StateVector) {
    let e = state::quaternion(y);
    y[QUATERNION..QUATERNION + 4].copy_from_slice(&e);
}

impl Run<'_> {
    fn evaluate(&mut self, t: f64, y: &StateVector) -> Result<(Evaluation, StateVector)> {
        let mut dy = [0.0; STATE_LEN];
        let evaluation = self.dynamics.evaluate(t, y, &mut dy)?;
        Ok((evaluation, dy))
    }

    /// The body axis's pitch and heading at the attitude `e`, rad, from the last row's when it
    /// had the same attitude to the bit.
    fn axis_angles(&mut self, e: &[f64; 4]) -> (f64, f64) {
        let bits = e.map(f64::to_bits);
        if let Some((at, angles)) = self.axis_angles_at {
            if at == bits {
                return angles;
            }
        }
        let angles = state::axis_angles(&state::body_to_launch(e));
        self.axis_angles_at = Some((bits, angles));
        angles
    }

    /// True while the motors burn: before the burnout event, or at its time.
    fn under_power(&self, t: f64) -> bool {
        self.burnout_s.is_none_or(|burnout_s| t <= burnout_s)
    }

    /// A row, recorded when the flight keeps its rows.
    fn record(&mut self, sample: Sample) {
        if self.keep == Keep::Recording {
            self.recording.push(sample);
        }
    }

    /// A point of the flight (a step's end or an event, `reached_by` the steps that ended
    /// there) taken into the summary's extremes; where a column peaks between the points around
    /// the one before, the steps there are searched for its largest value.
    fn take_point(&mut self, sample: &Sample, reached_by: Option<Reached>, boundary: bool) -> Result<()> {
        let under_power = self.under_power(sample.0[0]);
        let Some(bracket) = self.extremes.add_point(sample, under_power, reached_by, boundary) else {
            return Ok(());
        };
        for search in bracket.searches() {
            let column = search.column;
            peak_search(search.lo, search.hi, search.known, |t| {
                let mut y = bracket.state_at(t);
                self.dynamics.settle_detached(t, &mut y)?;
                let inside = self.sample_as(t, &y, false, false)?;
                let under_power = self.under_power(t);
                self.extremes.add_inside(&inside, under_power);
                Ok(inside.value(column))
            })?;
        }
        Ok(())
    }

    /// A recording row at `(t, y)`; `event` for an event's row.
    fn sample(&mut self, t: f64, y: &StateVector, event: bool) -> Result<Sample> {
        self.sample_as(t, y, event, self.keep == Keep::Recording)
    }

    /// A row at `(t, y)`, with every column when `full` (else a row for the summary alone: no
    /// pitch or heading, and a static margin only under power or at an event).
    fn sample_as(&mut self, t: f64, y: &StateVector, event: bool, full: bool) -> Result<Sample> {
        let mut ev = match self.dynamics.last_evaluation_at(t, y) {
            Some(evaluation) => evaluation,
            None => self.dynamics.evaluate_detached(t, y)?,
        };
        ev.alpha_rad = angle_of_attack_rad(y, &ev);
        // Under canopy the body's margin means nothing, and the row leaves it out.
        if self.dynamics.phase != Phase::Descent && (full || event || self.under_power(t)) {
            self.dynamics.static_stability(t, &mut ev)?;
        }
        let e = state::quaternion(y);
        let (pitch, heading) = if full { self.axis_angles(&e) } else { (f64::NAN, f64::NAN) };
        let position = state::position(y);
        let velocity = state::velocity(y);
        let omega = state::rates(y);
        let row: [f64; COLUMN_COUNT] = [
            t,
            position.x,
            position.y,
            position.z,
            velocity.x,
            velocity.y,
            velocity.z,
            e[0],
            e[1],
            e[2],
            e[3],
            omega.z,
            omega.x,
            omega.y,
            pitch.to_degrees(),
            heading.to_degrees(),
            position.z,
            position.z + self.elevation_m,
            velocity.norm(),
            ev.airspeed_m_s,
            ev.mach,
            ev.alpha_rad,
            ev.dynamic_pressure_pa,
            ev.thrust_n,
            ev.mass.mass_kg,
            ev.mass.cg_m,
            ev.static_margin_cal,
            ev.acceleration_enu_m_s2.norm(),
            ev.axial_coefficient,
            ev.air.density_kg_m3,
        ];
        if full
            && ev.thrust_n > 0.0
            && (ev.cn_alpha_per_rad.is_nan() || ev.cn_alpha_per_rad <= 0.0)
            && ev.pitch_moment_slope_per_rad > 0.0
        {
            let worse = self.margin_less.is_none_or(|(slope, _, _)| ev.pitch_moment_slope_per_rad > slope);
            if worse {
                self.margin_less = Some((ev.pitch_moment_slope_per_rad, t, position.z));
            }
        }
        Ok(Sample(row))
    }

    /// An event at `(t, y)`, `reached_by` the step cut there (none for a later event at the
    /// same time).
    fn push_event(
        &mut self,
        kind: EventKind,
        index: Option<usize>,
        t: f64,
        y: &StateVector,
        reached_by: Option<Reached>,
    ) -> Result<()> {
        let sample = self.sample(t, y, true)?;
        self.record(sample);
        self.take_point(&sample, reached_by, true)?;
        self.events.push(Event { kind, index, time_s: t, sample });
        if kind == EventKind::Burnout && self.burnout_s.is_none() {
            self.burnout_s = Some(t);
        }
        Ok(())
    }

    /// The interval grid's rows inside `step` up to `until_s`, when the flight records them.
    fn grid_rows_in(&mut self, step: &Step, until_s: f64) -> Result<()> {
        let Some(interval) = self.interval_s.filter(|_| self.keep == Keep::Recording) else {
            return Ok(());
        };
        let mut k = (step.t0 / interval).floor() + 1.0;
        loop {
            let t = k * interval;
            if t > until_s {
                break;
            }
            if t > step.t0 {
                let mut y = step.interpolate(t);
                self.dynamics.settle_detached(t, &mut y)?;
                let sample = self.sample(t, &y, false)?;
                self.record(sample);
            }
            k += 1.0;
        }
        Ok(())
    }

    /// The point at the end of `step`, at `t1`: a row too when rows are kept at every step.
    fn step_end(&mut self, reached: Reached, t1: f64, at_node: bool) -> Result<()> {
        let row_too = self.interval_s.is_none() && self.keep == Keep::Recording;
        let sample = self.sample_as(t1, &reached.step.y1, false, row_too)?;
        if row_too {
            self.record(sample);
        }
        self.take_point(&sample, Some(reached), at_node)
    }

    /// The earliest event crossing inside `step`.
    fn earliest_crossing(&self, step: &Step) -> Option<(f64, Crossing)> {
        let mut best: Option<(f64, Crossing)> = None;
        let mut consider = |found: Option<f64>, which: Crossing| {
            if let Some(t) = found {
                if best.is_none_or(|(b, _)| t < b) {
                    best = Some((t, which));
                }
            }
        };
        match self.dynamics.phase {
            Phase::Rail => {
                let (start, axis, travel) = (self.rail_start, self.rail_axis, self.exit_travel_m);
                consider(
                    find_crossing(step, 1.0, EVENT_TOLERANCE_S, |y| (state::position(y) - start).dot(&axis) - travel),
                    Crossing::RailExit,
                );
            }
            Phase::Free | Phase::Descent => {
                if !self.apogee_seen {
                    consider(find_crossing(step, -1.0, EVENT_TOLERANCE_S, |y| y[5]), Crossing::Apogee);
                }
                consider(find_crossing(step, -1.0, EVENT_TOLERANCE_S, |y| y[2]), Crossing::Ground);
                if self.may_tumble && self.dynamics.phase == Phase::Free {
                    let wind = self.step_wind_enu_m_s;
                    consider(
                        find_crossing(step, 1.0, EVENT_TOLERANCE_S, |y| flow_angle_rad(y, wind) - TUMBLE_ALPHA_RAD),
                        Crossing::Tumble,
                    );
                }
                for (index, parachute) in self.airframe.parachutes().iter().enumerate() {
                    if let (Trigger::Altitude { altitude_m }, Canopy::Waiting) =
                        (parachute.trigger, self.canopies[index])
                    {
                        consider(
                            find_crossing(step, -1.0, EVENT_TOLERANCE_S, |y| y[2] - altitude_m),
                            Crossing::Altitude(index),
                        );
                    }
                }
            }
        }
        best
    }

    /// Takes up a body's flight where another left it: its parachutes as they were, the
    /// equations of free flight (or the tumble's, or under canopy), its first event, and what
    /// was due at its start.
    fn resume(&mut self, resume: Resume, y: &StateVector) -> Result<()> {
        for (index, canopy) in resume.canopies.iter().enumerate() {
            self.canopies[index] = match *canopy {
                CanopyState::Waiting => Canopy::Waiting,
                CanopyState::Fired { .. } => Canopy::Fired,
                CanopyState::Open { since_s } => {
                    self.dynamics.open_canopies.push((index, since_s));
                    Canopy::Open
                }
                CanopyState::Released => Canopy::Released,
            };
        }
        self.dynamics.tumbling_drag_area_m2 = resume.tumbling_drag_area_m2.unwrap_or(0.0);
        let under_canopy = !self.dynamics.open_canopies.is_empty();
        self.dynamics.phase = if under_canopy { Phase::Descent } else { Phase::Free };
        if let Some((kind, index)) = resume.event {
            self.push_event(kind, index, resume.time_s, y, None)?;
        }
        if resume.tumbling_drag_area_m2.is_some() && !under_canopy {
            // A dropped stage unstable here (its pitching moment turns it away from the flow)
            // tumbles once past the tumbling angle; at once, when it is past it already.
            let (mut evaluation, _) = self.evaluate(resume.time_s, y)?;
            self.dynamics.static_stability(resume.time_s, &mut evaluation)?;
            if evaluation.pitch_moment_slope_per_rad > 0.0 {
                self.may_tumble = true;
                if angle_of_attack_rad(y, &evaluation) >= TUMBLE_ALPHA_RAD {
                    self.tumble(resume.time_s, y, None)?;
                }
            }
        }
        self.handle_nodes(resume.time_s, y)?;
        Ok(())
    }

    /// Each parachute's state, to hand on at a separation.
    fn canopy_states(&self) -> Vec<CanopyState> {
        let open_since = |index: usize| self.dynamics.open_canopies.iter().find(|(i, _)| *i == index).map(|(_, t)| *t);
        let opens_at = |index: usize| self.nodes.time_of(|n| *n == Node::Open(index)).unwrap_or(f64::INFINITY);
        (0..self.canopies.len())
            .map(|index| match self.canopies[index] {
                Canopy::Waiting => CanopyState::Waiting,
                Canopy::Fired => CanopyState::Fired { opens_at_s: opens_at(index) },
                Canopy::Open => CanopyState::Open { since_s: open_since(index).unwrap_or(f64::NAN) },
                Canopy::Released => CanopyState::Released,
            })
            .collect()
    }

    fn integrate(&mut self, liftoff_s: f64, mut y: StateVector) -> Result<()> {
        let mut t = liftoff_s;
        let (_, mut f) = self.evaluate(t, &y)?;
        // A millisecond: short beside the thrust's rise, so no trial stage strays far; the
        // controller lengthens it tenfold a step at most.
        let mut h = FIRST_STEP_S;
        // The last two accepted steps: each attempt is written over the older, so the one
        // before stays for the summary's between-step search.
        let mut steps = [Step::default(); 2];
        let mut latest = 0;
        while !self.ended {
            if t > self.max_time_s {
                return Err(HprError::Integration(format!(
                    "the flight had not reached the ground after {} s, the longest flight allowed",
                    self.max_time_s
                )));
            }
            let next_node = self.nodes.next_after(t);
            if self.may_tumble {
                self.step_wind_enu_m_s = self.dynamics.wind_enu_m_s(t, y[2])?;
            }
            let longest_s = if self.dynamics.at_terminal_velocity { TERMINAL_MAX_STEP_S } else { MAX_STEP_S };
            let mut h_try = h.min(longest_s);
            if self.dynamics.at_terminal_velocity && f[2] < 0.0 && y[2] > 0.0 {
                // At the terminal velocity the height falls at a steady rate, and the step that
                // crosses the ground ends a millisecond past it, not seconds (9 m) below it.
                h_try = h_try.min(y[2] / -f[2] + PAST_THE_GROUND_S);
            }
            let reaches_node = t + h_try >= next_node;
            if reaches_node {
                h_try = next_node - t;
            }
            let tolerances = self.tolerances;
            let held_attitude = self.dynamics.phase != Phase::Free;
            let held_velocity = self.dynamics.at_terminal_velocity;
            let dynamics = &mut self.dynamics;
            // A step that ends at a scheduled time (burnout, a deployment) is asked its models
            // just before it, so what changes there changes in the next step, not in this one.
            let before_node = next_node - (next_node.abs() + 1.0) * 4.0 * f64::EPSILON;
            // The stepper asks its last stage at t + h_try (the same sum, so the same bits):
            // the row at the step's end reads that stage's evaluation, and only stages there
            // are kept.
            let step_end = t + h_try;
            let mut rhs = |tt: f64, yy: &StateVector, dd: &mut StateVector| {
                let model_time = if reaches_node && tt >= before_node { before_node } else { tt };
                dynamics.derivative(model_time, yy, dd, tt == step_end)
            };
            // On the rail and under canopy the attitude and rates are held (their derivatives
            // +0), and the stepper leaves their arithmetic out, the same step bit for bit.
            // At the terminal velocity the velocity is held too, and set after the step.
            let slot = 1 - latest;
            let out = &mut steps[slot];
            let stepped = if held_velocity {
                attempt_step::<POSITION_LEN, _>(&mut rhs, t, &y, &f, h_try, &tolerances, out)
            } else if held_attitude {
                attempt_step::<TRANSLATION_LEN, _>(&mut rhs, t, &y, &f, h_try, &tolerances, out)
            } else {
                attempt_step::<STATE_LEN, _>(&mut rhs, t, &y, &f, h_try, &tolerances, out)
            };
            let attempt = match stepped {
                // A trial stage of a long step can stray where a model refuses (below the
                // atmosphere's floor, say): a shorter step stays near the path. A model that
                // still refuses at a millisecond means it, and the flight ends with its error.
                Err(_) if h_try > RETRY_ABOVE_S => {
                    h = h_try / 10.0;
                    continue;
                }
                other => other?,
            };
            let next_h = match attempt {
                Attempt::Rejected { retry_h } => {
                    if retry_h < 1e-12 {
                        return Err(HprError::Integration(format!("the step length fell below 1e-12 s at {t:.6} s")));
                    }
                    h = retry_h;
                    continue;
                }
                Attempt::Accepted { next_h } => next_h,
            };
            h = next_h;
            latest = slot;
            let [first, second] = &mut steps;
            let (step, previous) = if slot == 0 { (first, &*second) } else { (second, &*first) };
            if let Some((te, crossing)) = self.earliest_crossing(step) {
                self.grid_rows_in(step, te)?;
                y = step.interpolate(te);
                normalise(&mut y);
                self.dynamics.settle(te, &mut y)?;
                t = te;
                self.handle_crossing(crossing, t, &y, Reached { step, previous })?;
                f = self.evaluate(t, &y)?.1;
                // The equations may have changed here: start again with a short step.
                h = h.min(FIRST_STEP_S);
                continue;
            }
            let t1 = if reaches_node { next_node } else { step.t1() };
            self.dynamics.settle(t1, &mut step.y1)?;
            let step = &*step;
            self.grid_rows_in(step, t1)?;
            self.step_end(Reached { step, previous }, t1, reaches_node)?;
            y = step.y1;
            normalise(&mut y);
            t = t1;
            f = step.f1;
            if self.dynamics.enter_terminal_descent() {
                // From here the velocity is set from the position: set it, and start the
                // position's steps from its derivative there.
                self.dynamics.settle(t, &mut y)?;
                f = self.evaluate(t, &y)?.1;
            }
            if reaches_node {
                if self.handle_nodes(t, &y)? {
                    h = h.min(FIRST_STEP_S);
                }
                f = self.evaluate(t, &y)?.1;
            }
        }
        Ok(())
    }

    /// The event of `crossing` at `(t, y)`, inside `step`.
    fn handle_crossing(&mut self, crossing: Crossing, t: f64, y: &StateVector, step: Reached) -> Result<()> {
        match crossing {
            Crossing::RailExit => {
                self.push_event(EventKind::RailExit, None, t, y, Some(step))?;
                self.dynamics.phase = if self.dynamics.open_canopies.is_empty() { Phase::Free } else { Phase::Descent };
            }
            Crossing::Apogee => {
                self.apogee_seen = true;
                self.push_event(EventKind::Apogee, None, t, y, Some(step))?;
                let height_m = y[2];
                for index in 0..self.canopies.len() {
                    if self.canopies[index] != Canopy::Waiting {
                        continue;
                    }
                    // An altitude trigger above the apogee fires at the apogee, as a barometric
                    // altimeter that never climbed past it would.
                    let fires = match self.airframe.parachutes()[index].trigger {
                        Trigger::Apogee => true,
                        Trigger::Altitude { altitude_m } => altitude_m >= height_m,
                        _ => false,
                    };
                    if fires {
                        self.fire(index, t, y, None)?;
                    }
                }
            }
            Crossing::Altitude(index) => self.fire(index, t, y, Some(step))?,
            Crossing::Tumble => self.tumble(t, y, Some(step))?,
            Crossing::Ground => {
                self.push_event(EventKind::GroundHit, None, t, y, Some(step))?;
                self.ended = true;
            }
        }
        Ok(())
    }

    /// A dropped stage starts to tumble: a point mass under its tumbling drag area from here.
    fn tumble(&mut self, t: f64, y: &StateVector, reached_by: Option<Reached>) -> Result<()> {
        self.may_tumble = false;
        self.dynamics.phase = Phase::Descent;
        self.push_event(EventKind::Tumble, None, t, y, reached_by)
    }

    fn fire(&mut self, index: usize, t: f64, y: &StateVector, reached_by: Option<Reached>) -> Result<()> {
        if self.canopies[index] != Canopy::Waiting {
            return Ok(());
        }
        self.canopies[index] = Canopy::Fired;
        self.push_event(EventKind::Trigger, Some(index), t, y, reached_by)?;
        let lag_s = self.airframe.parachutes()[index].lag_s;
        if lag_s > 0.0 {
            self.nodes.push(t + lag_s, Node::Open(index));
            Ok(())
        } else {
            self.open(index, t, y)
        }
    }

    fn open(&mut self, index: usize, t: f64, y: &StateVector) -> Result<()> {
        if self.canopies[index] != Canopy::Fired {
            return Ok(());
        }
        self.canopies[index] = Canopy::Open;
        self.dynamics.open_canopies.push((index, t));
        // A canopy opening (or cut away) upsets the balance: the velocity is integrated again.
        self.dynamics.at_terminal_velocity = false;
        for (other, parachute) in self.airframe.parachutes().iter().enumerate() {
            if parachute.released_by == Some(index) {
                self.canopies[other] = Canopy::Released;
                self.dynamics.open_canopies.retain(|&(i, _)| i != other);
            }
        }
        if self.dynamics.phase == Phase::Free {
            self.dynamics.phase = Phase::Descent;
        }
        self.push_event(EventKind::Deployment, Some(index), t, y, None)
    }

    /// Everything scheduled at `t`, in the order it was scheduled; true when something other
    /// than a bend in the thrust happened (the equations may have changed).
    fn handle_nodes(&mut self, t: f64, y: &StateVector) -> Result<bool> {
        let mut changed = false;
        // A stop comes before anything else due then: the bodies it splits into handle that.
        if self.nodes.due_any(t, |n| *n == Node::Stop) {
            self.ended = true;
            self.end = Some(Resume {
                time_s: t,
                state: *y,
                apogee_seen: self.apogee_seen,
                burnout_s: self.burnout_s,
                canopies: self.canopy_states(),
                tumbling_drag_area_m2: None,
                event: None,
            });
            return Ok(true);
        }
        loop {
            let Some(node) = self.nodes.take_due(t) else {
                return Ok(changed);
            };
            changed |= node != Node::Kink;
            match node {
                Node::Kink => {}
                Node::Burnout => self.push_event(EventKind::Burnout, None, t, y, None)?,
                Node::Ignition(motor) => self.push_event(EventKind::Ignition, Some(motor), t, y, None)?,
                Node::Stop => {}
                Node::Fire(index) => self.fire(index, t, y, None)?,
                Node::Open(index) => self.open(index, t, y)?,
            }
        }
    }

    fn finish(self, environment: &Environment) -> Result<Outcome> {
        if self.end.is_some() {
            // Stopped at a separation: the bodies' summaries join this part's extremes to theirs.
            let extremes = *self.extremes.extremes();
            let summary = metrics::summary_of(&extremes, &self.events, Landing::unreached());
            let envelope_flags = self.margin_less_flag().into_iter().collect();
            return Ok(Outcome {
                summary,
                events: self.events,
                envelope_flags,
                notes: Vec::new(),
                recording: self.recording,
                extremes,
                end: self.end,
            });
        }
        let ground = metrics::first_event(&self.events, EventKind::GroundHit)
            .map(|e| e.sample)
            .ok_or_else(|| HprError::Integration("the flight ended without reaching the ground".into()))?;
        let site = environment.site();
        let get = |name: &str| ground.get(name).unwrap_or(f64::NAN);
        let (east_m, north_m) = (get("position_east_m"), get("position_north_m"));
        let (latitude_deg, longitude_deg, _) =
            offset_to_geodetic(site.latitude_deg, site.longitude_deg, site.elevation_m, east_m, north_m, 0.0);
        let landing = Landing {
            time_s: get("time_s"),
            latitude_deg,
            longitude_deg,
            east_m,
            north_m,
            distance_m: east_m.hypot(north_m),
            ground_hit_speed_m_s: get("speed_m_s"),
            descent_rate_m_s: -get("velocity_up_m_s"),
            body: None,
        };
        let extremes = *self.extremes.extremes();
        let summary = metrics::summary_of(&extremes, &self.events, landing);
        if self.keep == Keep::Summary {
            return Ok(Outcome {
                summary,
                events: self.events,
                envelope_flags: Vec::new(),
                notes: Vec::new(),
                recording: self.recording,
                extremes,
                end: None,
            });
        }
        let mut notes = Vec::new();
        if self.burnout_s.is_none() {
            notes.push(format!(
                "the motor still burned at the ground hit (its thrust curve runs to {} s): the flight has no burnout, and no charge timed from it fired",
                hpr_api::readable_number(self.airframe.burnout_time_s())
            ));
        }
        // A RASP or RockSim curve ends at zero thrust; one that stops above it (a file cut short,
        // or a test stand's record ended early) is flown as it stops, and said so.
        let end_s = self.airframe.burnout_time_s();
        let last_n = self.airframe.thrust_n(end_s - end_s * 1e-9)?;
        if last_n > ENDING_THRUST_NOTED_N {
            notes.push(format!(
                "the thrust curve ends at {last_n:.1} N at {end_s:.3} s, not at zero: the thrust stops there at once (a motor file cut short ends so)"
            ));
        }
        if self.airframe.parachutes().is_empty() {
            notes.push(
                "the rocket has no parachute: it falls unslowed, and its landing numbers mean little".to_string(),
            );
        } else if !self.canopies.iter().any(|c| matches!(c, Canopy::Open | Canopy::Released)) {
            notes.push("no parachute opened before the ground: the rocket fell unslowed".to_string());
        }
        let mut envelope_flags = metrics::envelope_flags(
            &self.recording,
            &self.events,
            self.airframe.validated_mach_limit(),
            self.airframe.validated_alpha_limit_rad(),
        );
        envelope_flags.extend(self.margin_less_flag());
        Ok(Outcome {
            summary,
            events: self.events,
            envelope_flags,
            notes,
            recording: self.recording,
            extremes,
            end: None,
        })
    }

    /// The `unstable_without_margin` flag, when the flight raised it.
    fn margin_less_flag(&self) -> Option<EnvelopeFlag> {
        let (slope, time_s, height) = self.margin_less?;
        Some(EnvelopeFlag {
            flag: std::borrow::Cow::Borrowed("unstable_without_margin"),
            value: slope,
            time_s,
            height_above_ground_m: height,
            message: format!(
                "while the motor burns the pitching moment turns the rocket away from the airflow (slope {slope:.2} per rad), where its normal forces leave no margin to give"
            ),
        })
    }
}
