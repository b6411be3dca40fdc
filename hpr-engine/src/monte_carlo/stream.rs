//! A run too big to hold: flown a block of flights at a time, each flight written out as a CSV
//! row as soon as its block is flown, and only what the summaries need kept (four numbers a
//! flight for the spreads and the ellipses, the sensitivity's running sums, the failures'
//! groups). A million flights hold about 32 MB of figures, whatever the rows' width.
//!
//! The blocks are flown in parallel and written in index order, so the file is the same bytes
//! as [`MonteCarlo::to_csv`] of the whole run held, on any number of threads.

use std::collections::BTreeMap;
use std::io::Write;

use hpr_api::{HprError, Result};
use serde::Serialize;

use super::outcomes::split_body_landing_column;
use super::run::{fly_range, FailedAt, FailureGroup, FlightResult, MonteCarlo, MonteCarloOptions};
use super::sensitivity::{Sensitivity, SensitivityAccumulator};
use super::statistics::{LandingEllipses, Spread};
use crate::environment::Environment;
use crate::rocket::Rocket;

/// The most flights a streamed run takes.
pub const MAX_STREAMED_RUNS: usize = 10_000_000;

/// How many flights are flown between writes: enough to keep every core busy, few enough that
/// their rows are small beside the figures kept.
const BLOCK: usize = 8192;

/// What a run's summaries are made of, gathered one flight at a time in index order.
#[derive(Debug, Clone)]
pub struct RunFigures {
    flights: usize,
    flown: usize,
    failures: BTreeMap<(FailedAt, String), FailureGroup>,
    apogee_m: Vec<f64>,
    landing_distance_m: Vec<f64>,
    landing_east_m: Vec<f64>,
    landing_north_m: Vec<f64>,
    slots: [Option<usize>; 4],
    /// A staged run's bodies: each one's name, its landing east and north columns' slots, and
    /// the landings gathered.
    bodies: Vec<BodyFigures>,
    sensitivity: SensitivityAccumulator,
}

/// One body's landings in a staged run, for its own ellipses.
#[derive(Debug, Clone)]
struct BodyFigures {
    body: String,
    slots: [usize; 2],
    east_m: Vec<f64>,
    north_m: Vec<f64>,
}

/// One body's landing ellipses in a staged run (`hpr mc`'s summary and `--json` give each).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BodyLandingEllipses {
    /// The body's name, as its `{body}.landing_*` columns write it.
    pub body: String,
    /// Its ellipses; `None` with fewer than three landings.
    pub ellipses: Option<LandingEllipses>,
}

impl RunFigures {
    /// Nothing yet, for a run with these columns.
    pub fn new(input_columns: &[String], outcome_columns: &[String]) -> Self {
        let slot = |name: &str| outcome_columns.iter().position(|c| c == name);
        Self {
            flights: 0,
            flown: 0,
            failures: BTreeMap::new(),
            apogee_m: Vec::new(),
            landing_distance_m: Vec::new(),
            landing_east_m: Vec::new(),
            landing_north_m: Vec::new(),
            slots: [slot("apogee_m"), slot("landing_distance_m"), slot("landing_east_m"), slot("landing_north_m")],
            bodies: body_figures(outcome_columns),
            sensitivity: SensitivityAccumulator::new(input_columns, outcome_columns),
        }
    }

    /// Adds the next flight (flights come in index order).
    pub fn add(&mut self, flight: &FlightResult) {
        self.flights += 1;
        let value = |slot: Option<usize>| slot.map_or(f64::NAN, |i| flight.outcomes[i]);
        self.apogee_m.push(value(self.slots[0]));
        self.landing_distance_m.push(value(self.slots[1]));
        self.landing_east_m.push(value(self.slots[2]));
        self.landing_north_m.push(value(self.slots[3]));
        for body in &mut self.bodies {
            body.east_m.push(flight.outcomes.get(body.slots[0]).copied().unwrap_or(f64::NAN));
            body.north_m.push(flight.outcomes.get(body.slots[1]).copied().unwrap_or(f64::NAN));
        }
        match &flight.failure {
            None => {
                self.flown += 1;
                self.sensitivity.add(&flight.inputs, &flight.outcomes);
            }
            Some((at, reason)) => {
                self.failures.entry((*at, reason.clone())).and_modify(|g| g.count += 1).or_insert(FailureGroup {
                    at: *at,
                    reason: reason.clone(),
                    count: 1,
                    first_index: flight.index,
                });
            }
        }
    }

    /// How many flights flew.
    pub fn flown(&self) -> usize {
        self.flown
    }

    /// How many failed.
    pub fn failed(&self) -> usize {
        self.flights - self.flown
    }

    /// The failed flights grouped by where and why, in order of their first flight.
    pub fn failures(&self) -> Vec<FailureGroup> {
        let mut groups: Vec<_> = self.failures.values().cloned().collect();
        groups.sort_by_key(|g| g.first_index);
        groups
    }

    /// The apogee's spread, m.
    pub fn apogee_spread(&self) -> Spread {
        Spread::of(&self.apogee_m)
    }

    /// The landing distance's spread, m.
    pub fn landing_distance_spread(&self) -> Spread {
        Spread::of(&self.landing_distance_m)
    }

    /// The landing ellipses; `None` with fewer than three landings.
    pub fn landing_ellipses(&self) -> Option<LandingEllipses> {
        LandingEllipses::of(&self.landing_east_m, &self.landing_north_m)
    }

    /// Each body's landing ellipses in a staged run, in the stack's order (the top first);
    /// empty for a run of one body, whose ellipses are [`Self::landing_ellipses`].
    pub fn body_landing_ellipses(&self) -> Vec<BodyLandingEllipses> {
        self.bodies
            .iter()
            .map(|b| BodyLandingEllipses { body: b.body.clone(), ellipses: LandingEllipses::of(&b.east_m, &b.north_m) })
            .collect()
    }

    /// The sensitivity table.
    pub fn sensitivity(&self) -> Sensitivity {
        self.sensitivity.sensitivity()
    }
}

/// The bodies of a staged run's `{body}.landing_east_m` and `_north_m` columns, in column order.
fn body_figures(outcome_columns: &[String]) -> Vec<BodyFigures> {
    let slot = |name: String| outcome_columns.iter().position(|c| *c == name);
    let mut bodies: Vec<BodyFigures> = Vec::new();
    for column in outcome_columns {
        let Some((body, _)) = split_body_landing_column(column) else { continue };
        if bodies.iter().any(|b| b.body == body) {
            continue;
        }
        if let (Some(east), Some(north)) =
            (slot(format!("{body}.landing_east_m")), slot(format!("{body}.landing_north_m")))
        {
            bodies.push(BodyFigures {
                body: body.to_owned(),
                slots: [east, north],
                east_m: Vec::new(),
                north_m: Vec::new(),
            });
        }
    }
    bodies
}

/// A streamed run's summaries: the run without its flights, and their figures.
#[derive(Debug, Clone, Serialize)]
pub struct StreamedRun {
    /// The run's seed, size, deviations, nominal flight and columns; no flights.
    #[serde(flatten)]
    pub run: MonteCarlo,
    /// What its summaries are made of.
    #[serde(skip)]
    pub figures: RunFigures,
}

impl MonteCarlo {
    /// The figures of the flights this run holds.
    pub fn figures(&self) -> RunFigures {
        let mut figures = RunFigures::new(&self.input_columns, &self.outcome_columns);
        for flight in &self.flights {
            figures.add(flight);
        }
        figures
    }

    /// Flies the whole run (1 to [`MAX_STREAMED_RUNS`] flights) a block at a time, writing
    /// it to `out` as [`MonteCarlo::to_csv`] would (the same bytes) and keeping only the
    /// summaries' figures; `progress` is called after each flight.
    pub fn run_streamed(
        rocket: &Rocket,
        environment: &Environment,
        rail_length_m: f64,
        options: &MonteCarloOptions,
        out: &mut dyn Write,
        progress: &(dyn Fn() + Sync),
    ) -> Result<StreamedRun> {
        Self::run_streamed_in_blocks(rocket, environment, rail_length_m, options, BLOCK, out, progress)
    }

    /// [`MonteCarlo::run_streamed`], flying `block` flights between writes (the file is the
    /// same bytes whatever the block; a test flies small ones).
    pub fn run_streamed_in_blocks(
        rocket: &Rocket,
        environment: &Environment,
        rail_length_m: f64,
        options: &MonteCarloOptions,
        block: usize,
        out: &mut dyn Write,
        progress: &(dyn Fn() + Sync),
    ) -> Result<StreamedRun> {
        if block == 0 {
            return Err(HprError::invalid("a streamed run flies blocks of 1 flight or more, got 0"));
        }
        if !(1..=MAX_STREAMED_RUNS).contains(&options.runs) {
            return Err(HprError::invalid(format!(
                "a run written as it flies takes 1 to {MAX_STREAMED_RUNS} flights, got {}",
                options.runs
            )));
        }
        let written = |error: std::io::Error| HprError::invalid(format!("the run's CSV could not be written: {error}"));
        let run = MonteCarlo::prepare(rocket, environment, rail_length_m, options)?;
        let mut figures = RunFigures::new(&run.input_columns, &run.outcome_columns);
        let mut text = run.csv_header();
        for start in (0..options.runs).step_by(block) {
            let range = start..(start + block).min(options.runs);
            let flights =
                fly_range(rocket, environment, rail_length_m, options, &run.outcome_columns, range, progress)?;
            for flight in &flights {
                figures.add(flight);
                text.push_str(&MonteCarlo::csv_row(flight));
            }
            out.write_all(text.as_bytes()).map_err(written)?;
            text.clear();
        }
        out.flush().map_err(written)?;
        Ok(StreamedRun { run, figures })
    }
}
