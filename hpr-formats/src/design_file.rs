//! hpr's own design format: `.hpr` (JSON) and `.hprz` (a ZIP holding the `.hpr` and its
//! attachments).
//!
//! A `.hpr` file is one JSON object (its JSON Schema is `hpr-formats/schema/hpr-v1.schema.json`):
//!
//! ```json
//! { "format": "hpr", "version": 1, "hpr_version": "0.1.0",
//!   "rocket": { "format": "hpr-rocket", "version": 1, ... },
//!   "source": { "file": "level-1.ork", "format": "ork", "configuration": "[H128W-6]" },
//!   "launch": { "rail_length_m": 1.5, ... },
//!   "cd_override": 0.45,
//!   "drag_table": "drag/power_off.csv",
//!   "attachments": ["motors/H128W.csv"] }
//! ```
//!
//! `rocket` is the rocket's own JSON ([`Rocket::design_json`]): every part, material, override,
//! motor (its thrust curve embedded, by its registry name) and recovery device (its drag model by
//! registry name and parameters). Everything else is optional. A `.hprz` holds `design.hpr` and
//! the files it names: a drag table, and each motor's thrust curve as CSV for people to read.

use std::io::{Cursor, Read, Write};
use std::sync::Arc;

use hpr_api::{Drag, HprError, Result};
use hpr_engine::rocket::Rocket;
use hpr_models::drag::{ConstantDrag, DragTable};
use serde::{Deserialize, Serialize};

use crate::size_limit::{read_within, InputKind};

/// The format's name, written first.
pub const HPR_FORMAT: &str = "hpr";
/// The format's version.
pub const HPR_VERSION: u32 = 1;
/// The `.hpr` entry's name inside a `.hprz`.
pub const HPRZ_DESIGN_ENTRY: &str = "design.hpr";

/// Where a design came from.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignSource {
    /// The file it was read from.
    pub file: String,
    /// Its format: `ork`, `hpr`, `hprz` or `rocket_json`.
    pub format: String,
    /// The configuration flown, as people read it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub configuration: Option<String>,
    /// The configuration's id in the source file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub configuration_id: Option<String>,
}

/// Launch conditions a design file suggests (a `.ork`'s stored simulation of the configuration):
/// defaults a flight may use, never applied silently.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LaunchDefaults {
    /// Rail length, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_length_m: Option<f64>,
    /// Rail angle above the horizon, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inclination_deg: Option<f64>,
    /// Rail heading, degrees clockwise from north.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_deg: Option<f64>,
    /// Site latitude, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub latitude_deg: Option<f64>,
    /// Site longitude, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub longitude_deg: Option<f64>,
    /// Site elevation above sea level, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub elevation_m: Option<f64>,
    /// Mean wind speed, m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind_speed_m_s: Option<f64>,
    /// The direction the wind blows from, degrees clockwise from north.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind_from_deg: Option<f64>,
}

/// A design read from any file hpr reads, ready to fly.
#[derive(Debug, Clone)]
pub struct LoadedDesign {
    /// The rocket; its `notes()` say what reading the file passed over or interpreted.
    pub rocket: Rocket,
    /// Where it came from.
    pub source: DesignSource,
    /// Launch conditions the file suggests.
    pub launch: Option<LaunchDefaults>,
    /// A whole-rocket drag coefficient the file sets, for the flight's drag in place of hpr's.
    pub cd_override: Option<f64>,
    /// A drag table the file carries (CSV text, Mach and C_D0 columns), with its entry name.
    pub drag_table: Option<(String, String)>,
}

impl LoadedDesign {
    /// The drag the file sets for its flights in place of hpr's own: its drag table if it carries
    /// one, else its whole-rocket C_D0 override, else `None`.
    pub fn drag(&self) -> Result<Option<Arc<dyn Drag>>> {
        if let Some((name, text)) = &self.drag_table {
            return Ok(Some(Arc::new(DragTable::from_rocketpy_csv(text, name)?)));
        }
        match self.cd_override {
            Some(cd0) => Ok(Some(Arc::new(ConstantDrag::new(cd0)?))),
            None => Ok(None),
        }
    }
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct HprFile {
    format: String,
    version: u32,
    #[serde(default)]
    hpr_version: Option<String>,
    rocket: serde_json::Value,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    source: Option<DesignSource>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    launch: Option<LaunchDefaults>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    cd_override: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    drag_table: Option<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    attachments: Vec<String>,
}

fn parse_error(file: &str, line: usize, message: impl Into<String>) -> HprError {
    HprError::Parse { file: file.to_string(), line, message: message.into() }
}

/// The `.hpr` JSON of a design. `attachments` names the files a `.hprz` holds beside it.
pub fn write_hpr(design: &LoadedDesign, attachments: &[String]) -> Result<String> {
    let rocket: serde_json::Value = serde_json::from_str(&design.rocket.design_json()?)
        .map_err(|error| HprError::Model(format!("the rocket's JSON would not read back: {error}")))?;
    let file = HprFile {
        format: HPR_FORMAT.into(),
        version: HPR_VERSION,
        hpr_version: Some(env!("CARGO_PKG_VERSION").into()),
        rocket,
        source: Some(design.source.clone()),
        launch: design.launch,
        cd_override: design.cd_override,
        drag_table: design.drag_table.as_ref().map(|(name, _)| name.clone()),
        attachments: attachments.to_vec(),
    };
    serde_json::to_string_pretty(&file)
        .map_err(|error| HprError::Model(format!("a design would not serialize: {error}")))
}

/// Reads `.hpr` JSON text; `file` names it in messages. A drag table it names is looked up in
/// `attachment` (the `.hprz`'s entries).
pub(crate) fn read_hpr(text: &str, file: &str, attachment: &dyn Fn(&str) -> Option<String>) -> Result<LoadedDesign> {
    let value: serde_json::Value = serde_json::from_str(text)
        .map_err(|error| parse_error(file, error.line(), format!("expected json, found {error}")))?;
    if !value.is_object() {
        return Err(parse_error(
            file,
            1,
            format!("expected a json object (an hpr design), found {}", json_kind(&value)),
        ));
    }
    let format = value.get("format").and_then(|f| f.as_str()).unwrap_or("");
    if format != HPR_FORMAT {
        return Err(parse_error(file, 1, format!("expected \"format\": \"{HPR_FORMAT}\", found \"{format}\"")));
    }
    let version = value.get("version").and_then(serde_json::Value::as_u64);
    if version != Some(u64::from(HPR_VERSION)) {
        return Err(parse_error(
            file,
            1,
            format!("expected \"version\": {HPR_VERSION}, found {}", version.map_or("none".into(), |v| v.to_string())),
        ));
    }
    let read: HprFile = serde_json::from_value(value)
        .map_err(|error| parse_error(file, 0, format!("expected an hpr design, found {error}")))?;
    let rocket_text = serde_json::to_string(&read.rocket).map_err(|error| HprError::Model(error.to_string()))?;
    let rocket = Rocket::from_json(&rocket_text).map_err(|error| match error {
        HprError::Parse { message, .. } => parse_error(file, 0, format!("in \"rocket\": {message}")),
        other => HprError::invalid(format!("{file}: in \"rocket\": {other}")),
    })?;
    let drag_table = match &read.drag_table {
        Some(name) => match attachment(name) {
            Some(text) => Some((name.clone(), text)),
            None => {
                return Err(HprError::NotFound(format!(
                    "{file}: expected the drag table `{name}` beside the design (in a .hprz), found none"
                )))
            }
        },
        None => None,
    };
    let mut source = read.source.unwrap_or_default();
    if source.file.is_empty() {
        source.file = file.to_string();
    }
    Ok(LoadedDesign { rocket, source, launch: read.launch, cd_override: read.cd_override, drag_table })
}

/// The thrust curve of each motor as a two-column CSV, named for a `.hprz`.
fn motor_curves(rocket: &Rocket) -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = Vec::new();
    for mounted in rocket.motors() {
        let motor = &mounted.motor;
        let name = format!("motors/{}.csv", motor.designation().replace(['/', '\\', ' '], "_"));
        if out.iter().any(|(existing, _)| *existing == name) {
            continue;
        }
        let burn = motor.burn_time_s();
        let mut text = String::from("time_s,thrust_n\n");
        let steps = 200;
        for i in 0..=steps {
            let t = burn * f64::from(i) / f64::from(steps);
            let thrust = motor.state(t).map(|s| s.thrust_n).unwrap_or(f64::NAN);
            text.push_str(&format!("{t},{thrust}\n"));
        }
        out.push((name, text));
    }
    out
}

/// The `.hprz` bytes of a design: `design.hpr`, its drag table and its motors' curves.
pub fn write_hprz(design: &LoadedDesign) -> Result<Vec<u8>> {
    let mut entries = motor_curves(&design.rocket);
    if let Some((name, text)) = &design.drag_table {
        entries.push((name.clone(), text.clone()));
    }
    let names: Vec<String> = entries.iter().map(|(name, _)| name.clone()).collect();
    let hpr = write_hpr(design, &names)?;
    let mut out = Cursor::new(Vec::new());
    let mut writer = zip::ZipWriter::new(&mut out);
    let options = zip::write::SimpleFileOptions::default();
    let zip_error = |error: zip::result::ZipError| HprError::Model(format!("the .hprz would not write: {error}"));
    writer.start_file(HPRZ_DESIGN_ENTRY, options).map_err(zip_error)?;
    writer.write_all(hpr.as_bytes()).map_err(|error| HprError::Model(error.to_string()))?;
    for (name, text) in entries {
        writer.start_file(name, options).map_err(zip_error)?;
        writer.write_all(text.as_bytes()).map_err(|error| HprError::Model(error.to_string()))?;
    }
    writer.finish().map_err(zip_error)?;
    Ok(out.into_inner())
}

/// What kind of JSON value `value` is, for a message.
fn json_kind(value: &serde_json::Value) -> &'static str {
    match value {
        serde_json::Value::Null => "null",
        serde_json::Value::Bool(_) => "a boolean",
        serde_json::Value::Number(_) => "a number",
        serde_json::Value::String(_) => "a string",
        serde_json::Value::Array(_) => "an array",
        serde_json::Value::Object(_) => "an object",
    }
}

/// Reads `.hprz` bytes.
pub(crate) fn read_hprz(bytes: &[u8], file: &str) -> Result<LoadedDesign> {
    let mut archive = zip::ZipArchive::new(Cursor::new(bytes))
        .map_err(|error| parse_error(file, 0, format!("expected a zip archive, found {error}")))?;
    let mut entries: Vec<(String, String)> = Vec::new();
    // The entries together may unpack to the limit, so neither a large entry nor many small
    // ones fill memory.
    let mut left_bytes = InputKind::ArchiveEntries.limit_bytes();
    for index in 0..archive.len() {
        let mut entry = archive
            .by_index(index)
            .map_err(|error| parse_error(file, 0, format!("expected readable zip entries, found {error}")))?;
        if entry.is_dir() {
            continue;
        }
        let name = entry.name().to_string();
        let bytes = read_within(entry.by_ref(), left_bytes, InputKind::ArchiveEntries, &format!("{file}:{name}"))?;
        left_bytes -= bytes.len() as u64;
        let text = String::from_utf8(bytes).map_err(|error| {
            parse_error(
                file,
                0,
                format!(
                    "expected utf-8 text in {name}, found invalid bytes at offset {}",
                    error.utf8_error().valid_up_to()
                ),
            )
        })?;
        entries.push((name, text));
    }
    let design = entries
        .iter()
        .find(|(name, _)| name == HPRZ_DESIGN_ENTRY)
        .or_else(|| entries.iter().find(|(name, _)| name.ends_with(".hpr")))
        .ok_or_else(|| {
            let names: Vec<&str> = entries.iter().map(|(name, _)| name.as_str()).collect();
            parse_error(
                file,
                0,
                format!(
                    "expected a {HPRZ_DESIGN_ENTRY} entry, found {}",
                    if names.is_empty() { "no entries".into() } else { names.join(", ") }
                ),
            )
        })?;
    let lookup = |wanted: &str| entries.iter().find(|(name, _)| name == wanted).map(|(_, text)| text.clone());
    read_hpr(&design.1, &format!("{file}:{}", design.0), &lookup)
}
