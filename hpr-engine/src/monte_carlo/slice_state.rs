//! A run's flown flights as text that reads back to the same bits, to carry a slice flown in
//! one process (a Dask worker, a cluster job) to another and join it there.
//!
//! Every number is written as its IEEE-754 bit pattern (a `u64`), so NaN (a failed flight's
//! figures), infinities and the last bit of every value come back exactly; JSON's own numbers
//! can hold none of NaN. The run's seed, size, deviations and columns travel with the flights,
//! and joining refuses a slice of another run.

use hpr_api::{HprError, Result};
use serde::{Deserialize, Serialize};

use super::dispersion::Dispersion;
use super::run::{FailedAt, FlightResult, MonteCarlo};

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SliceState {
    hpr_version: String,
    seed: u64,
    runs: usize,
    dispersion: Dispersion,
    input_columns: Vec<String>,
    outcome_columns: Vec<String>,
    flights: Vec<FlightBits>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FlightBits {
    index: usize,
    inputs: Vec<u64>,
    outcomes: Vec<u64>,
    failure: Option<(FailedAt, String)>,
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

fn floats(bits: &[u64]) -> Vec<f64> {
    bits.iter().map(|b| f64::from_bits(*b)).collect()
}

impl MonteCarlo {
    /// This run's flights, with what they belong to, as text [`MonteCarlo::join_flights_json`]
    /// reads back bit for bit.
    pub fn flights_json(&self) -> String {
        let state = SliceState {
            hpr_version: self.hpr_version.to_string(),
            seed: self.seed,
            runs: self.runs,
            dispersion: self.dispersion,
            input_columns: self.input_columns.clone(),
            outcome_columns: self.outcome_columns.clone(),
            flights: self
                .flights
                .iter()
                .map(|f| FlightBits {
                    index: f.index,
                    inputs: bits(&f.inputs),
                    outcomes: bits(&f.outcomes),
                    failure: f.failure.clone(),
                })
                .collect(),
        };
        serde_json::to_string(&state).unwrap_or_default()
    }

    /// This run (its nominal flight and whatever flights it holds) joined with the flights of
    /// `slices`, each written by [`MonteCarlo::flights_json`] from a slice of the same run: the
    /// whole run, as [`MonteCarlo::join`] makes it.
    pub fn join_flights_json(&self, slices: &[String]) -> Result<MonteCarlo> {
        let mut parts = vec![self.clone()];
        for (k, text) in slices.iter().enumerate() {
            let state: SliceState = serde_json::from_str(text).map_err(|e| {
                HprError::invalid(format!("slice {k} is not a run's flights as flights_json writes them: {e}"))
            })?;
            if state.hpr_version != self.hpr_version {
                return Err(HprError::invalid(format!(
                    "slice {k} was flown by hpr {}, this run by hpr {}: flights of two releases may differ",
                    state.hpr_version, self.hpr_version
                )));
            }
            if state.input_columns != self.input_columns || state.outcome_columns != self.outcome_columns {
                return Err(HprError::invalid(format!("slice {k} has other columns than this run: another rocket's")));
            }
            let mut part = self.clone();
            part.seed = state.seed;
            part.runs = state.runs;
            part.dispersion = state.dispersion;
            part.flights = state
                .flights
                .into_iter()
                .map(|f| FlightResult {
                    index: f.index,
                    inputs: floats(&f.inputs),
                    outcomes: floats(&f.outcomes),
                    failure: f.failure,
                })
                .collect();
            parts.push(part);
        }
        MonteCarlo::join(parts)
    }
}
