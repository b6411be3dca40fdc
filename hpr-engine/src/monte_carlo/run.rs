//! A Monte Carlo run: the rocket flown `runs` times, flight `i` with its inputs drawn from its
//! own stream (see [`super::draws`]), in parallel over the cores, kept in index order.

use std::ops::Range;

use hpr_api::{HprError, Result};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::dispersion::Dispersion;
use super::drawn::{dispersed_inputs, draw, drawn_from_columns, input_columns, rocket_input_columns, Drawn};
use super::outcomes::{body_landing_columns, OutcomeSlots};
use super::sensitivity::Sensitivity;
use super::statistics::{LandingEllipses, Spread};
use crate::environment::Environment;
use crate::flight::{fly_body_summaries, fly_summary, Flight, FlightOptions, Summary};
use crate::rocket::Rocket;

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
