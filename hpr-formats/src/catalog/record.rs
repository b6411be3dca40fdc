//! The catalogue's file format: JSON lines, a header line then one motor a line.
//!
//! ```text
//! {"format":"hpr-motor-catalog","version":1,"motors":916,"generated_by":"..."}
//! {"manufacturer":"Cesaroni Technology","manufacturer_in_file":"CTI","designation":"168-H54-WH_LB-10A",
//!  "common_name":"H54","diameter_m":0.029,...,"sources":["Cesaroni_H54.eng",...],"points":[[0.0,0.0],...]}
//! ```
//! (each record is on one line). Lengths are in m, masses in kg, points `[time_s, thrust_n]`
//! exactly as read from the source file, with the implied `(0, 0)` in front.

use hpr_api::{HprError, Result};
use serde::{Deserialize, Serialize};

/// The catalogue's first line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CatalogHeader {
    /// Always `hpr-motor-catalog`.
    pub format: String,
    /// The format's version, 1.
    pub version: u32,
    /// How many motor lines follow.
    pub motors: usize,
    /// The command that wrote the file.
    pub generated_by: String,
}

/// One motor of the catalogue, as a line of its file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CatalogRecord {
    /// The manufacturer's canonical name (`Cesaroni Technology`), or the file's own when hpr
    /// has no alias for it.
    pub manufacturer: String,
    /// The manufacturer as the (first) source file writes it (`CTI`).
    pub manufacturer_in_file: String,
    /// The designation: the one OpenRocket's designs use when it is known to differ, else the
    /// source file's.
    pub designation: String,
    /// Class and average thrust, `H54`.
    pub common_name: String,
    /// Other designations the same curve goes by in its sources.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub other_names: Vec<String>,
    /// Casing diameter, m.
    pub diameter_m: f64,
    /// Casing length, m.
    pub length_m: f64,
    /// Ejection delays, s.
    #[serde(default)]
    pub delays_s: Vec<f64>,
    /// Propellant mass, kg.
    pub propellant_mass_kg: f64,
    /// Loaded mass, kg.
    pub total_mass_kg: f64,
    /// The files holding this curve, the preferred one first: a file under `shared/data/motors`
    /// by its path there (a bundle's entry names its line), a motor-corpus file by its
    /// repository, commit and path (`https://github.com/OWNER/REPO/blob/COMMIT/PATH`).
    pub sources: Vec<String>,
    /// True when OpenRocket's example designs flew this very curve (their stored digest
    /// matches, OpenRocket reference §3.1): a look-up prefers it among curves of one motor.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub flown_in_openrocket_examples: bool,
    /// `[time_s, thrust_n]` points from ignition.
    pub points: Vec<[f64; 2]>,
}

/// The format's name in the header line.
pub const FORMAT_NAME: &str = "hpr-motor-catalog";

/// Writes a catalogue file's text.
pub fn write_catalog(records: &[CatalogRecord], generated_by: &str) -> Result<String> {
    let header = CatalogHeader {
        format: FORMAT_NAME.into(),
        version: 1,
        motors: records.len(),
        generated_by: generated_by.into(),
    };
    let mut text = to_line(&header)?;
    for record in records {
        text.push_str(&to_line(record)?);
    }
    Ok(text)
}

fn to_line<T: Serialize>(value: &T) -> Result<String> {
    let mut line = serde_json::to_string(value)
        .map_err(|error| HprError::invalid(format!("a catalogue line would not serialize: {error}")))?;
    line.push('\n');
    Ok(line)
}

/// Reads a catalogue file's text into its records; `file` names it in errors.
pub fn read_catalog(text: &str, file: &str) -> Result<Vec<CatalogRecord>> {
    let parse_error = |line: usize, message: String| HprError::Parse { file: file.to_owned(), line, message };
    let mut lines = text.lines().enumerate().filter(|(_, line)| !line.trim().is_empty());
    let Some((_, first)) = lines.next() else {
        return Err(parse_error(1, "expected a catalogue header line, found an empty file".into()));
    };
    let header: CatalogHeader = serde_json::from_str(first)
        .map_err(|error| parse_error(1, format!("expected a catalogue header line, found an error: {error}")))?;
    if header.format != FORMAT_NAME || header.version != 1 {
        let message =
            format!("expected format `{FORMAT_NAME}` version 1, found `{}` version {}", header.format, header.version);
        return Err(parse_error(1, message));
    }
    let records = lines
        .map(|(index, line)| {
            serde_json::from_str::<CatalogRecord>(line)
                .map_err(|error| parse_error(index + 1, format!("expected a motor record, found an error: {error}")))
        })
        .collect::<Result<Vec<_>>>()?;
    if records.len() != header.motors {
        let message = format!("expected {} motors as the header says, found {}", header.motors, records.len());
        return Err(parse_error(1, message));
    }
    Ok(records)
}
