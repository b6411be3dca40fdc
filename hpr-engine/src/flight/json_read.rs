//! A flight's JSON read back: [`Flight::from_json`] turns [`Flight::to_json`]'s text into the
//! same flight, so a flight can be stored, shipped to another process (Python's `pickle`) and
//! asked again. JSON has no NaN, and the record writes a value that is not finite as null; it
//! comes back as NaN.

use std::borrow::Cow;

use hpr_api::{HprError, Result};
use serde::de::{Deserializer, Error as _};
use serde::Deserialize;

use super::recording::{column_index, Recording, Sample, COLUMNS, COLUMN_COUNT};
use super::Flight;

/// A number the record wrote as null (not finite) read back as NaN.
pub(crate) fn f64_or_nan<'de, D: Deserializer<'de>>(deserializer: D) -> std::result::Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(deserializer)?.unwrap_or(f64::NAN))
}

/// A row written as a map from column name to value: every column once, no other.
impl<'de> Deserialize<'de> for Sample {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> std::result::Result<Self, D::Error> {
        let map = std::collections::BTreeMap::<String, Option<f64>>::deserialize(deserializer)?;
        let mut values = [f64::NAN; COLUMN_COUNT];
        for (name, value) in &map {
            let index =
                column_index(name).ok_or_else(|| D::Error::custom(format!("a flight's row has no column `{name}`")))?;
            values[index] = value.unwrap_or(f64::NAN);
        }
        if let Some(missing) = COLUMNS.iter().find(|column| !map.contains_key(column.name)) {
            return Err(D::Error::custom(format!("a flight's row has no value for `{}`", missing.name)));
        }
        Ok(Sample(values))
    }
}

/// The recording as written: its column names (which must be today's, in order) and its rows.
#[derive(Deserialize)]
struct RecordingRead {
    columns: Vec<String>,
    rows: Vec<Vec<Option<f64>>>,
}

impl<'de> Deserialize<'de> for Recording {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> std::result::Result<Self, D::Error> {
        let read = RecordingRead::deserialize(deserializer)?;
        let expected: Vec<&str> = COLUMNS.iter().map(|column| column.name).collect();
        if read.columns != expected {
            return Err(D::Error::custom(format!(
                "a flight's recording has the columns {}, expected {}",
                read.columns.join(", "),
                expected.join(", ")
            )));
        }
        let mut recording = Recording::default();
        for (number, row) in read.rows.iter().enumerate() {
            let values: [Option<f64>; COLUMN_COUNT] = row.as_slice().try_into().map_err(|_| {
                D::Error::custom(format!("a flight's row {number} has {} values, expected {COLUMN_COUNT}", row.len()))
            })?;
            recording.push(Sample(values.map(|value| value.unwrap_or(f64::NAN))));
        }
        Ok(recording)
    }
}

impl Flight {
    /// The flight whose [`Flight::to_json`] text this is, the same to the bit (a value that is
    /// not finite comes back as NaN).
    pub fn from_json(text: &str) -> Result<Self> {
        let mut flight: Flight = serde_json::from_str(text).map_err(|error| HprError::Parse {
            file: "<flight json>".into(),
            line: error.line(),
            message: error.to_string(),
        })?;
        if flight.hpr_version == env!("CARGO_PKG_VERSION") {
            flight.hpr_version = Cow::Borrowed(env!("CARGO_PKG_VERSION"));
        }
        Ok(flight)
    }
}
