//! A Monte Carlo run: the rocket flown `runs` times, flight `i` with its inputs drawn from its
//! own stream (see [`super::draws`]), in parallel over the cores, kept in index order.

use std::ops::Range;
use std::sync::Arc;

use hpr_api::{HprError, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::dispersion::Dispersion;
use super::draws::FlightRng;
use super::outcomes::{body_landing_columns, OutcomeSlots};
use super::scaled_models::{DispersedWind, ScaledDrag};
use super::sensitivity::Sensitivity;
use super::statistics::{LandingEllipses, Spread};
use crate::airframe::Airframe;
use crate::environment::Environment;
use crate::flight::{fly_body_summaries, fly_summary, Flight, FlightOptions, Summary};
use crate::motor::Motor;
use crate::rocket::{DispersedParts, Rocket};

/// The most flights one run takes.
pub const MAX_RUNS: usize = 100_000;

/// What to fly: how many flights, the seed, the deviations and the nominal flight's options.
#[derive(Debug, Clone)]
pub struct MonteCarloOptions {
    /// How many flights (1 to [`MAX_RUNS`]; 100 by default).
    pub runs: usize,
    /// The seed (0 by default).
    pub seed: u64,
    /// One standard deviation per input; zero leaves an input unscattered.
    pub dispersion: Dispersion,
    /// The nominal flight's rail direction, drag override and integrator settings.
    pub flight: FlightOptions,
}

impl Default for MonteCarloOptions {
    fn default() -> Self {
        Self { runs: 100, seed: 0, dispersion: Dispersion::default(), flight: FlightOptions::default() }
    }
}

/// Where a failed flight failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FailedAt {
    /// Its drawn inputs can't be flown (a mass below zero, say).
    Inputs,
    /// The flight itself stopped with an error.
    Flight,
}

impl FailedAt {
    /// `inputs` or `flight`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Inputs => "inputs",
            Self::Flight => "flight",
        }
    }
}

/// One flight of a run: what it drew and what it came to.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlightResult {
    /// Its index in the run, from 0.
    pub index: usize,
    /// The drawn inputs, in the order of [`MonteCarlo::input_columns`].
    pub inputs: Vec<f64>,
    /// The outcomes, in the order of [`MonteCarlo::outcome_columns`]; NaN for a failed flight.
    pub outcomes: Vec<f64>,
    /// Where and why it failed, for a failed flight.
    pub failure: Option<(FailedAt, String)>,
}

/// Failed flights of one cause.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FailureGroup {
    /// Where they failed.
    pub at: FailedAt,
    /// Why.
    pub reason: String,
    /// How many.
    pub count: usize,
    /// The first one's index.
    pub first_index: usize,
}

/// A flown run.
#[derive(Debug, Clone, Serialize)]
pub struct MonteCarlo {
    /// hpr's version, as every file it writes records.
    pub hpr_version: &'static str,
    /// How many flights.
    pub runs: usize,
    /// The seed.
    pub seed: u64,
    /// The deviations given.
    pub dispersion: Dispersion,
    /// The flight with nothing scattered.
    pub nominal: Summary,
    /// The drawn inputs' names (see [`MonteCarlo::input_column_names`]).
    pub input_columns: Vec<String>,
    /// The outcomes' names.
    pub outcome_columns: Vec<String>,
    /// Every flight, in index order.
    pub flights: Vec<FlightResult>,
}

impl MonteCarlo {
    /// Flies the whole run.
    pub fn run(
        rocket: &Rocket,
        environment: &Environment,
        rail_length_m: f64,
        options: &MonteCarloOptions,
    ) -> Result<Self> {
        Self::run_with_progress(rocket, environment, rail_length_m, options, &|| {})
    }

    /// Flies the whole run, calling `progress` after each flight (from any thread).
    pub fn run_with_progress(
        rocket: &Rocket,
        environment: &Environment,
        rail_length_m: f64,
        options: &MonteCarloOptions,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Self> {
        check_runs(options.runs)?;
        let mut run = Self::prepare(rocket, environment, rail_length_m, options)?;
        run.flights =
            fly_range(rocket, environment, rail_length_m, options, &run.outcome_columns, 0..options.runs, progress)?;
        Ok(run)
    }

    /// Flies flights `range` of the run only (a slice to fly elsewhere and [`MonteCarlo::join`]).
    pub fn run_slice(
        rocket: &Rocket,
        environment: &Environment,
        rail_length_m: f64,
        options: &MonteCarloOptions,
        range: Range<usize>,
    ) -> Result<Self> {
        check_runs(options.runs)?;
        if range.start > range.end || range.end > options.runs {
            return Err(HprError::invalid(format!(
                "a slice of a run of {} flights must lie within 0..{}, got {}..{}",
                options.runs, options.runs, range.start, range.end
            )));
        }
        let mut run = Self::prepare(rocket, environment, rail_length_m, options)?;
        run.flights = fly_range(rocket, environment, rail_length_m, options, &run.outcome_columns, range, &|| {})?;
        Ok(run)
    }

    /// Joins slices of one run (same seed, runs and deviations) into the whole, in index order.
    pub fn join(slices: Vec<MonteCarlo>) -> Result<Self> {
        let mut slices = slices.into_iter();
        let mut whole = slices.next().ok_or_else(|| HprError::invalid("joining a run needs at least one slice"))?;
        for slice in slices {
            if slice.seed != whole.seed || slice.runs != whole.runs || slice.dispersion != whole.dispersion {
                return Err(HprError::invalid(format!(
                    "slices of one run must share seed, runs and deviations; got seed {} and {}, runs {} and {}",
                    whole.seed, slice.seed, whole.runs, slice.runs
                )));
            }
            whole.flights.extend(slice.flights);
        }
        whole.flights.sort_by_key(|f| f.index);
        let indices: Vec<usize> = whole.flights.iter().map(|f| f.index).collect();
        if indices != (0..whole.runs).collect::<Vec<_>>() {
            return Err(HprError::invalid(format!(
                "the slices must hold each of the run's {} flights once, got {} flights",
                whole.runs,
                indices.len()
            )));
        }
        Ok(whole)
    }

    pub(super) fn prepare(
        rocket: &Rocket,
        environment: &Environment,
        rail_length_m: f64,
        options: &MonteCarloOptions,
    ) -> Result<Self> {
        options.dispersion.validate()?;
        // An ensemble's nominal flight flies its first member (a forecast ensemble's control).
        let nominal_environment = match environment.ensemble() {
            Some(_) => environment.clone().with_ensemble_member(0)?,
            None => environment.clone(),
        };
        let nominal_flight = Flight::new(rocket, &nominal_environment, rail_length_m, options.flight.clone())?;
        let nominal = nominal_flight.summary().clone();
        let mut outcome_columns: Vec<String> = outcome_values(&nominal).into_iter().map(|(name, _)| name).collect();
        // A staged run keeps each body's landing too, to map each body's own scatter.
        let bodies: Vec<&str> = nominal_flight.bodies().iter().map(|body| body.name.as_str()).collect();
        outcome_columns.extend(body_landing_columns(&bodies));
        Ok(Self {
            hpr_version: env!("CARGO_PKG_VERSION"),
            runs: options.runs,
            seed: options.seed,
            dispersion: options.dispersion,
            outcome_columns,
            nominal,
            input_columns: input_columns(rocket, environment),
            flights: Vec::new(),
        })
    }

    /// The names of the inputs a run of `rocket` draws, in the order they are drawn (in an
    /// ensemble's environment `ensemble_member` comes last: see [`MonteCarlo::input_columns`]).
    pub fn input_column_names(rocket: &Rocket) -> Vec<String> {
        rocket_input_columns(rocket)
    }

    /// How many flights flew.
    pub fn flown(&self) -> usize {
        self.flights.iter().filter(|f| f.failure.is_none()).count()
    }

    /// How many failed.
    pub fn failed(&self) -> usize {
        self.flights.len() - self.flown()
    }

    /// The failed flights grouped by where and why, in order of their first flight.
    pub fn failures(&self) -> Vec<FailureGroup> {
        self.figures().failures()
    }

    /// Every column's name, in the order of the CSV: `flight`, the drawn inputs, the outcomes,
    /// then `outcome`, `failed_at` and `reason`.
    pub fn columns(&self) -> Vec<String> {
        let mut columns = vec!["flight".to_string()];
        columns.extend(self.input_columns.iter().cloned());
        columns.extend(self.outcome_columns.iter().cloned());
        columns.extend(["outcome", "failed_at", "reason"].map(String::from));
        columns
    }

    /// One numeric column, one value a flight; `None` for an unknown name or a text column.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        if name == "flight" {
            return Some(self.flights.iter().map(|f| f.index as f64).collect());
        }
        if let Some(i) = self.input_columns.iter().position(|c| c == name) {
            return Some(self.flights.iter().map(|f| f.inputs[i]).collect());
        }
        let i = self.outcome_columns.iter().position(|c| c == name)?;
        Some(self.flights.iter().map(|f| f.outcomes[i]).collect())
    }

    /// One text column (`outcome`, `failed_at`, `reason`), one value a flight.
    pub fn text_column(&self, name: &str) -> Option<Vec<String>> {
        let pick = |f: &FlightResult| -> String {
            match (name, &f.failure) {
                ("outcome", None) => "flown".into(),
                ("outcome", Some(_)) => "failed".into(),
                ("failed_at", Some((at, _))) => at.name().into(),
                ("reason", Some((_, reason))) => reason.clone(),
                _ => String::new(),
            }
        };
        matches!(name, "outcome" | "failed_at" | "reason").then(|| self.flights.iter().map(pick).collect())
    }

    /// The apogee's spread, m.
    pub fn apogee_spread(&self) -> Spread {
        self.figures().apogee_spread()
    }

    /// The landing distance's spread, m.
    pub fn landing_distance_spread(&self) -> Spread {
        self.figures().landing_distance_spread()
    }

    /// The inputs flight `index` of a run with these options draws, in the order of
    /// [`MonteCarlo::input_columns`], without flying it.
    pub fn drawn_inputs(rocket: &Rocket, options: &MonteCarloOptions, index: usize) -> Vec<f64> {
        draw(rocket, options, None, index).columns
    }

    /// Each scattered input's effect on the apogee, top speed, rail exit speed and landing, over
    /// the flights that flew (see [`super::sensitivity`]).
    pub fn sensitivity(&self) -> Sensitivity {
        self.figures().sensitivity()
    }

    /// Flies one flight of a run with these options, with `inputs` (in the order of
    /// [`MonteCarlo::input_column_names`], and the ensemble member last in an ensemble's
    /// environment) in place of what its stream would draw, and returns its summary: a single
    /// flight at chosen inputs, to check a run's sensitivities by finite differences. An input
    /// whose deviation in `options` is zero is flown at its nominal value, as in a run.
    pub fn fly_inputs(
        rocket: &Rocket,
        environment: &Environment,
        rail_length_m: f64,
        options: &MonteCarloOptions,
        inputs: &[f64],
    ) -> Result<Summary> {
        let columns = input_columns(rocket, environment);
        if inputs.len() != columns.len() {
            return Err(HprError::invalid(format!(
                "a flight of this rocket takes {} inputs ({}), got {}",
                columns.len(),
                columns.join(", "),
                inputs.len()
            )));
        }
        options.dispersion.validate()?;
        let drawn = drawn_from_columns(rocket, environment.ensemble().map(<[_]>::len), inputs.to_vec())?;
        let (dispersed, environment, flight_options) = dispersed_inputs(rocket, environment, options, &drawn)?;
        fly_summary(&dispersed, &environment, rail_length_m, &flight_options)
    }

    /// The landing ellipses; `None` with fewer than three landings.
    pub fn landing_ellipses(&self) -> Option<LandingEllipses> {
        self.figures().landing_ellipses()
    }

    /// Each body's landing ellipses in a staged run, the stack's top first; empty for a run of
    /// one body.
    pub fn body_landing_ellipses(&self) -> Vec<super::BodyLandingEllipses> {
        self.figures().body_landing_ellipses()
    }
}

fn check_runs(runs: usize) -> Result<()> {
    if (1..=MAX_RUNS).contains(&runs) {
        Ok(())
    } else {
        Err(HprError::invalid(format!("a run takes 1 to {MAX_RUNS} flights, got {runs}")))
    }
}

/// The drawn inputs' names, in the order they are drawn: the rocket's and the rail's, then
/// `ensemble_member` where the environment holds an ensemble.
fn input_columns(rocket: &Rocket, environment: &Environment) -> Vec<String> {
    let mut columns = rocket_input_columns(rocket);
    if environment.ensemble().is_some() {
        columns.push(ENSEMBLE_MEMBER.into());
    }
    columns
}

/// The input column of the ensemble member a flight flew (a label, 0, 1, ..., not a quantity).
pub const ENSEMBLE_MEMBER: &str = "ensemble_member";

/// The inputs every run of `rocket` draws, in the order they are drawn.
fn rocket_input_columns(rocket: &Rocket) -> Vec<String> {
    let mut columns: Vec<String> = ["mass_scale", "cg_shift_m", "drag_scale"].map(String::from).into();
    for k in 1..=rocket.motors().len() {
        columns.extend([
            format!("motor_{k}_impulse_scale"),
            format!("motor_{k}_burn_time_scale"),
            format!("motor_{k}_delay_s"),
        ]);
    }
    columns.extend(["wind_speed_scale", "wind_from_shift_deg", "inclination_deg", "heading_deg"].map(String::from));
    for p in 1..=rocket.parachute_devices().len() {
        columns.push(format!("parachute_{p}_lag_s"));
    }
    for k in lit_after_launch(rocket) {
        columns.push(format!("motor_{}_ignition_delay_s", k + 1));
    }
    columns
}

/// The motors lit after launch (an upper stage's, an air start's), by index: each has its
/// ignition delay drawn.
fn lit_after_launch(rocket: &Rocket) -> impl Iterator<Item = usize> + '_ {
    rocket.motors().iter().enumerate().filter(|(_, m)| !m.ignition.is_at_launch()).map(|(k, _)| k)
}

/// A summary's numbers by name, the landing's prefixed `landing_`, in the summary's order.
fn outcome_values(summary: &Summary) -> Vec<(String, f64)> {
    let mut values = Vec::new();
    let Ok(serde_json::Value::Object(fields)) = serde_json::to_value(summary) else {
        return values;
    };
    for (name, value) in fields {
        match value {
            serde_json::Value::Object(inner) => {
                for (inner_name, inner_value) in inner {
                    if let Some(number) = number_or_nan(&inner_value) {
                        values.push((format!("{name}_{inner_name}"), number));
                    }
                }
            }
            other => {
                if let Some(number) = number_or_nan(&other) {
                    values.push((name, number));
                }
            }
        }
    }
    values
}

/// A JSON number as f64; a null (how serde_json writes NaN) as NaN; anything else `None`.
fn number_or_nan(value: &serde_json::Value) -> Option<f64> {
    match value {
        serde_json::Value::Number(n) => n.as_f64(),
        serde_json::Value::Null => Some(f64::NAN),
        _ => None,
    }
}

pub(super) fn fly_range(
    rocket: &Rocket,
    environment: &Environment,
    rail_length_m: f64,
    options: &MonteCarloOptions,
    outcome_columns: &[String],
    range: Range<usize>,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<FlightResult>> {
    let slots = OutcomeSlots::new(outcome_columns);
    range
        .into_par_iter()
        .map(|index| {
            let result = fly_one(rocket, environment, rail_length_m, options, &slots, index);
            progress();
            result
        })
        .collect()
}

/// The inputs one flight drew.
struct Drawn {
    columns: Vec<f64>,
    mass_scale: f64,
    cg_shift_m: f64,
    drag_scale: f64,
    motors: Vec<(f64, f64, Option<f64>)>,
    wind_speed_scale: f64,
    wind_from_shift_deg: f64,
    inclination_deg: f64,
    heading_deg: f64,
    lags_s: Vec<f64>,
    /// The ignition delay of each motor lit after launch, s, in the motors' order.
    ignition_delays_s: Vec<f64>,
    /// The ensemble member flown, in an ensemble's environment.
    ensemble_member: Option<usize>,
}

/// Draws every input of flight `index`, in a fixed order, whether or not it is scattered, so
/// turning one input's scatter on or off leaves the others' draws as they were. Of an ensemble
/// of `members`, the member is drawn last (uniform over them), so the other inputs are drawn as
/// in a run without an ensemble; the ignition delays of the motors lit after launch come after
/// it, so a run drew every other input as it did before they were scattered.
fn draw(rocket: &Rocket, options: &MonteCarloOptions, members: Option<usize>, index: usize) -> Drawn {
    let d = &options.dispersion;
    let mut rng = FlightRng::new(options.seed, index as u64);
    let mass_scale = 1.0 + d.mass_sd_fraction * rng.standard_normal();
    let cg_shift_m = d.cg_sd_m * rng.standard_normal();
    let drag_scale = 1.0 + d.drag_sd_fraction * rng.standard_normal();
    let motors: Vec<_> = rocket
        .motors()
        .iter()
        .map(|mounted| {
            let impulse = 1.0 + d.impulse_sd_fraction * rng.standard_normal();
            let burn_time = 1.0 + d.burn_time_sd_fraction * rng.standard_normal();
            let delay_z = rng.standard_normal();
            (impulse, burn_time, mounted.motor.delay_s().map(|delay| delay + d.delay_sd_s * delay_z))
        })
        .collect();
    let wind_speed_scale = 1.0 + d.wind_sd_fraction * rng.standard_normal();
    let wind_from_shift_deg = d.wind_from_sd_deg * rng.standard_normal();
    let inclination_deg = options.flight.inclination_deg + d.inclination_sd_deg * rng.standard_normal();
    let heading_deg = options.flight.heading_deg + d.heading_sd_deg * rng.standard_normal();
    let lags_s: Vec<f64> =
        rocket.parachute_devices().iter().map(|p| p.lag_s + d.deployment_lag_sd_s * rng.standard_normal()).collect();
    let ensemble_member = members.map(|count| rng.below(count));
    let ignition_delays_s = lit_after_launch(rocket)
        .map(|k| rocket.motors()[k].ignition.delay_s + d.ignition_delay_sd_s * rng.standard_normal())
        .collect();
    drawn_with_columns(
        [mass_scale, cg_shift_m, drag_scale],
        motors,
        [wind_speed_scale, wind_from_shift_deg, inclination_deg, heading_deg],
        lags_s,
        ignition_delays_s,
        ensemble_member,
    )
}

/// The draws that `columns` (in the order of [`input_columns`]) hold, the last the member of an
/// ensemble of `members` when there is one.
fn drawn_from_columns(rocket: &Rocket, members: Option<usize>, mut columns: Vec<f64>) -> Result<Drawn> {
    let ensemble_member = match members {
        None => None,
        Some(count) => {
            let member = columns.pop().unwrap_or(f64::NAN);
            if !(member >= 0.0 && member < count as f64 && member.fract() == 0.0) {
                return Err(HprError::invalid(format!(
                    "the ensemble member must be a whole number from 0 to {}, got {member}",
                    count - 1
                )));
            }
            Some(member as usize)
        }
    };
    let motor_count = rocket.motors().len();
    let motors = rocket
        .motors()
        .iter()
        .enumerate()
        .map(|(k, mounted)| {
            let at = 3 + 3 * k;
            (columns[at], columns[at + 1], mounted.motor.delay_s().map(|_| columns[at + 2]))
        })
        .collect();
    let wind_at = 3 + 3 * motor_count;
    let wind_and_rail = [columns[wind_at], columns[wind_at + 1], columns[wind_at + 2], columns[wind_at + 3]];
    let lags_at = wind_at + 4;
    let ignitions_at = lags_at + rocket.parachute_devices().len();
    let lags_s = columns[lags_at..ignitions_at].to_vec();
    let ignition_delays_s = columns[ignitions_at..].to_vec();
    Ok(drawn_with_columns(
        [columns[0], columns[1], columns[2]],
        motors,
        wind_and_rail,
        lags_s,
        ignition_delays_s,
        ensemble_member,
    ))
}

/// The draws with their columns, in the order of [`input_columns`].
fn drawn_with_columns(
    [mass_scale, cg_shift_m, drag_scale]: [f64; 3],
    motors: Vec<(f64, f64, Option<f64>)>,
    [wind_speed_scale, wind_from_shift_deg, inclination_deg, heading_deg]: [f64; 4],
    lags_s: Vec<f64>,
    ignition_delays_s: Vec<f64>,
    ensemble_member: Option<usize>,
) -> Drawn {
    let mut columns = vec![mass_scale, cg_shift_m, drag_scale];
    for (impulse, burn_time, delay) in &motors {
        columns.extend([*impulse, *burn_time, delay.unwrap_or(f64::NAN)]);
    }
    columns.extend([wind_speed_scale, wind_from_shift_deg, inclination_deg, heading_deg]);
    columns.extend(&lags_s);
    columns.extend(&ignition_delays_s);
    columns.extend(ensemble_member.map(|member| member as f64));
    Drawn {
        columns,
        mass_scale,
        cg_shift_m,
        drag_scale,
        motors,
        wind_speed_scale,
        wind_from_shift_deg,
        inclination_deg,
        heading_deg,
        lags_s,
        ignition_delays_s,
        ensemble_member,
    }
}

fn fly_one(
    rocket: &Rocket,
    environment: &Environment,
    rail_length_m: f64,
    options: &MonteCarloOptions,
    slots: &OutcomeSlots,
    index: usize,
) -> Result<FlightResult> {
    let drawn = draw(rocket, options, environment.ensemble().map(<[_]>::len), index);
    fly_drawn(rocket, environment, rail_length_m, options, slots, index, drawn)
}

/// Flies flight `index` with the inputs `drawn`.
fn fly_drawn(
    rocket: &Rocket,
    environment: &Environment,
    rail_length_m: f64,
    options: &MonteCarloOptions,
    slots: &OutcomeSlots,
    index: usize,
    drawn: Drawn,
) -> Result<FlightResult> {
    let failed = |at: FailedAt, reason: String, inputs: Vec<f64>| FlightResult {
        index,
        inputs,
        outcomes: vec![f64::NAN; slots.count()],
        failure: Some((at, reason)),
    };
    let (dispersed, environment, flight_options) = match dispersed_inputs(rocket, environment, options, &drawn) {
        Ok(inputs) => inputs,
        Err(error) => return Ok(failed(FailedAt::Inputs, error.to_string(), drawn.columns)),
    };
    // The summary alone: no recording, flags or notes, which the run does not keep.
    match fly_body_summaries(&dispersed, &environment, rail_length_m, &flight_options) {
        Ok(summaries) => {
            Ok(FlightResult { index, inputs: drawn.columns, outcomes: slots.values_of(&summaries), failure: None })
        }
        // A user's function that raised stops the run (its caller raises the function's own
        // exception); any other error is this flight's failure, kept and counted.
        Err(error @ HprError::Callback(_)) => Err(error),
        Err(error) => Ok(failed(FailedAt::Flight, error.to_string(), drawn.columns)),
    }
}

/// The rocket, environment and flight options of one flight's draws.
fn dispersed_inputs(
    rocket: &Rocket,
    environment: &Environment,
    options: &MonteCarloOptions,
    drawn: &Drawn,
) -> Result<(Rocket, Environment, FlightOptions)> {
    let d = &options.dispersion;
    let structure = rocket.structure_mass();
    // Reasons carry no drawn numbers (the drawn columns hold them), so failures group.
    if drawn.mass_scale <= 0.0 {
        return Err(HprError::invalid("the drawn mass without motors is zero or below"));
    }
    let structure = (d.mass_sd_fraction > 0.0 || d.cg_sd_m > 0.0)
        .then_some((structure.mass_kg * drawn.mass_scale, structure.cg_m + drawn.cg_shift_m));
    let mut motors = Vec::with_capacity(drawn.motors.len());
    for (mounted, (impulse, burn_time, delay)) in rocket.motors().iter().zip(&drawn.motors) {
        if *impulse <= 0.0 || *burn_time <= 0.0 {
            return Err(HprError::invalid(format!(
                "motor `{}` drew an impulse or burn time scale of zero or below",
                mounted.motor.designation()
            )));
        }
        // A charge can't fire before the burn ends: a delay drawn below zero fires at
        // burnout (the drawn column keeps the number drawn).
        let delay = delay.map(|delay| delay.max(0.0));
        let model = if d.impulse_sd_fraction > 0.0 || d.burn_time_sd_fraction > 0.0 {
            mounted.motor.model().scaled(*impulse, *burn_time)?
        } else {
            mounted.motor.model().clone()
        };
        motors.push(Motor::new(model, delay)?);
    }
    // A canopy can't open before its charge fires: a lag drawn below zero opens at the
    // trigger (the drawn column keeps the number drawn).
    let lags_s = drawn.lags_s.iter().map(|lag_s| lag_s.max(0.0)).collect();
    // A motor can't light before its event: a delay drawn below zero lights at it (the drawn
    // column keeps the number drawn). Unscattered, the nominal delays stand.
    let ignition_delays_s = if d.ignition_delay_sd_s > 0.0 {
        lit_after_launch(rocket).zip(&drawn.ignition_delays_s).map(|(k, delay_s)| (k, delay_s.max(0.0))).collect()
    } else {
        Vec::new()
    };
    // The nominal rocket's compiled form with these parts changed (not compiled again).
    let dispersed = rocket.with_dispersed_parts(DispersedParts { structure, motors, lags_s, ignition_delays_s })?;

    // The member's air and wind, before the wind is scattered.
    let mut environment = match drawn.ensemble_member {
        Some(member) => environment.clone().with_ensemble_member(member)?,
        None => environment.clone(),
    };
    if d.wind_sd_fraction > 0.0 || d.wind_from_sd_deg > 0.0 {
        if drawn.wind_speed_scale < 0.0 {
            return Err(HprError::invalid("the drawn wind speed is below zero"));
        }
        let wind = DispersedWind::new(environment.wind().clone(), drawn.wind_speed_scale, drawn.wind_from_shift_deg);
        environment = environment.with_wind_model(Arc::new(wind));
    }

    let mut flight = options.flight.clone();
    // A rail tipped past the vertical leans the other way: toward the opposite heading.
    let (inclination_deg, heading_deg) = if drawn.inclination_deg > 90.0 {
        (180.0 - drawn.inclination_deg, drawn.heading_deg + 180.0)
    } else {
        (drawn.inclination_deg, drawn.heading_deg)
    };
    if inclination_deg <= 0.0 {
        return Err(HprError::invalid("the drawn rail inclination is not above the horizon"));
    }
    flight.inclination_deg = inclination_deg;
    flight.heading_deg = heading_deg.rem_euclid(360.0);
    if d.drag_sd_fraction > 0.0 {
        // The drag the flight is given, or the rocket's own build-up, scaled.
        let inner = flight.drag.take().unwrap_or_else(|| dispersed.own_drag());
        flight.drag = Some(Arc::new(ScaledDrag { inner, scale: drawn.drag_scale }));
    }
    Ok((dispersed, environment, flight))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flight::Landing;
    use crate::monte_carlo::outcomes::{summary_numbers, SUMMARY_NAMES};

    /// A summary whose every number differs, with a NaN and an infinity among them.
    fn distinct_summary(body: Option<String>) -> Summary {
        let mut next = 0.0;
        let mut n = || {
            next += 1.25;
            next
        };
        Summary {
            apogee_m: n(),
            apogee_time_s: n(),
            apogee_altitude_m: n(),
            apogee_east_m: -n(),
            apogee_north_m: n(),
            max_speed_m_s: n(),
            max_speed_time_s: n(),
            max_mach: n(),
            max_acceleration_m_s2: n(),
            max_acceleration_power_on_m_s2: n(),
            max_dynamic_pressure_pa: n(),
            rail_exit_time_s: n(),
            rail_exit_speed_m_s: n(),
            burnout_time_s: f64::NAN,
            burnout_height_m: f64::INFINITY,
            burnout_speed_m_s: n(),
            static_margin_off_rail_cal: n(),
            min_static_margin_under_power_cal: n(),
            flight_time_s: n(),
            landing: Landing {
                time_s: n(),
                latitude_deg: n(),
                longitude_deg: -n(),
                east_m: n(),
                north_m: n(),
                distance_m: n(),
                ground_hit_speed_m_s: n(),
                descent_rate_m_s: n(),
                body,
            },
        }
    }

    #[test]
    fn the_outcomes_read_off_a_summary_are_its_json_numbers_bit_for_bit() {
        for body in [None, Some("booster".to_string())] {
            let summary = distinct_summary(body);
            let through_json = outcome_values(&summary);
            let columns: Vec<String> = through_json.iter().map(|(name, _)| name.clone()).collect();
            let direct = OutcomeSlots::new(&columns).values_of(std::slice::from_ref(&summary));
            assert_eq!(direct.len(), through_json.len());
            for ((name, expected), got) in through_json.iter().zip(&direct) {
                assert_eq!(got.to_bits(), expected.to_bits(), "{name}: {got} read, {expected} through JSON");
            }
            // Every number of the summary has its name (a field added to Summary needs one too).
            let numbers = summary_numbers(&summary);
            for (name, value) in &through_json {
                let i = SUMMARY_NAMES.iter().position(|n| n == name).unwrap_or_else(|| panic!("{name} has no slot"));
                assert_eq!(numbers[i].to_bits(), value.to_bits(), "{name}");
            }
        }
    }
}
