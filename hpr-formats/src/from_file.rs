//! `Rocket.from_file`: any design file hpr reads, by its content and extension: an OpenRocket
//! `.ork`, hpr's `.hpr` or `.hprz`, or the rocket's JSON.
//!
//! ```
//! use hpr_formats::from_file::{rocket_from_file, FromFileOptions};
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/fixtures/ork/guides/level-1.ork");
//! let design = rocket_from_file(path, &FromFileOptions { recovery: true, ..Default::default() }).unwrap();
//! assert_eq!(design.rocket.parachute_devices().len(), 1);
//! assert_eq!(design.source.configuration.as_deref(), Some("[H128W-6]"));
//! ```

use std::path::Path;

use hpr_api::{HprError, Result};
use hpr_engine::motor::Motor;
use hpr_engine::rocket::Rocket;

use crate::design_file::{read_hpr, read_hprz, DesignSource, LaunchDefaults, LoadedDesign};
use crate::ork::{read_ork_bytes, rocket_from_ork, OrkDocument, OrkFlightOptions};

/// How to read a design.
#[derive(Debug, Clone, Default)]
pub struct FromFileOptions {
    /// The configuration to fly (a `.ork`'s id, name, label or 1-based number); the file's
    /// default or only one when `None`. An hpr design has one; naming another is an error.
    pub configuration: Option<String>,
    /// Fly the recovery devices the file stores; without it they are left out (and noted).
    pub recovery: bool,
    /// A motor flown in place of the file's (in every mount that has one).
    pub motor_override: Option<Motor>,
}

/// The kinds of design file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DesignFormat {
    /// OpenRocket.
    Ork,
    /// hpr's JSON design.
    Hpr,
    /// hpr's ZIP design.
    Hprz,
    /// The rocket's JSON (`Rocket::design_json`).
    RocketJson,
}

impl DesignFormat {
    /// The name written in a design's source.
    pub fn name(self) -> &'static str {
        match self {
            DesignFormat::Ork => "ork",
            DesignFormat::Hpr => "hpr",
            DesignFormat::Hprz => "hprz",
            DesignFormat::RocketJson => "rocket_json",
        }
    }
}

/// Tells the format from the bytes, with the extension to break ties (a ZIP is a `.hprz` when
/// it holds `design.hpr` or is named so, else a `.ork`; JSON is `.hpr` when its format says so).
pub fn detect_format(bytes: &[u8], file_name: &str) -> DesignFormat {
    let lower = file_name.to_ascii_lowercase();
    let text = without_byte_order_mark(bytes);
    let start = text.iter().position(|b| !b.is_ascii_whitespace()).map_or(&[][..], |i| &text[i..]);
    let json_by_name = || {
        if lower.ends_with(".hpr") {
            Some(DesignFormat::Hpr)
        } else if lower.ends_with(".json") {
            Some(DesignFormat::RocketJson)
        } else {
            None
        }
    };
    if bytes.starts_with(b"PK") {
        let holds_hpr = bytes
            .windows(crate::design_file::HPRZ_DESIGN_ENTRY.len())
            .any(|w| w == crate::design_file::HPRZ_DESIGN_ENTRY.as_bytes());
        if lower.ends_with(".hprz") || (holds_hpr && !lower.ends_with(".ork")) {
            DesignFormat::Hprz
        } else {
            DesignFormat::Ork
        }
    } else if start.starts_with(b"{") {
        let head = String::from_utf8_lossy(&start[..start.len().min(4096)]).into_owned();
        if head.contains("\"format\": \"hpr\"") || head.contains("\"format\":\"hpr\"") {
            DesignFormat::Hpr
        } else {
            DesignFormat::RocketJson
        }
    } else if let Some(json) = json_by_name() {
        // An empty `.hpr`, or one that is `null` or `[]`, is JSON that is no design, and its
        // message says so in JSON's terms.
        json
    } else if start.starts_with(b"[") || start.starts_with(b"null") {
        DesignFormat::RocketJson
    } else {
        DesignFormat::Ork
    }
}

/// `bytes` without a UTF-8 byte-order mark at the start (which JSON may not carry, and some
/// editors write).
fn without_byte_order_mark(bytes: &[u8]) -> &[u8] {
    bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]).unwrap_or(bytes)
}

/// Reads a design file (see the module's list).
pub fn rocket_from_file(path: impl AsRef<Path>, options: &FromFileOptions) -> Result<LoadedDesign> {
    let path = path.as_ref();
    let bytes = crate::size_limit::read_file(path, crate::size_limit::InputKind::Design)?;
    let name = path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
    rocket_from_bytes(&bytes, &name, options)
}

/// Reads a design from its bytes; `file_name` names it and hints at its format.
pub fn rocket_from_bytes(bytes: &[u8], file_name: &str, options: &FromFileOptions) -> Result<LoadedDesign> {
    let format = detect_format(bytes, file_name);
    let mut loaded = match format {
        DesignFormat::Ork => return from_ork(&read_ork_bytes(bytes, file_name)?, options),
        DesignFormat::Hprz => read_hprz(bytes, file_name)?,
        DesignFormat::Hpr => {
            let text = String::from_utf8_lossy(without_byte_order_mark(bytes));
            read_hpr(&text, file_name, &|_| None)?
        }
        DesignFormat::RocketJson => {
            let text = String::from_utf8_lossy(without_byte_order_mark(bytes));
            let rocket = Rocket::from_json(&text).map_err(|error| match error {
                HprError::Parse { line, message, .. } => HprError::Parse { file: file_name.to_string(), line, message },
                other => other,
            })?;
            let configuration = rocket.configuration().map(str::to_string);
            LoadedDesign {
                rocket,
                source: DesignSource {
                    file: file_name.to_string(),
                    format: format.name().into(),
                    configuration,
                    configuration_id: None,
                },
                launch: None,
                cd_override: None,
                drag_table: None,
            }
        }
    };
    if let Some(wanted) = &options.configuration {
        let stored = loaded.source.configuration.clone().or_else(|| loaded.rocket.configuration().map(str::to_string));
        if stored.as_deref() != Some(wanted.as_str())
            && loaded.source.configuration_id.as_deref() != Some(wanted.as_str())
        {
            return Err(HprError::NotFound(format!(
                "{file_name}: expected the configuration `{wanted}`, found a design of one configuration, `{}`",
                stored.unwrap_or_else(|| "unnamed".into())
            )));
        }
    }
    note_overhangs(&mut loaded.rocket)?;
    apply_options(&mut loaded.rocket, options)?;
    Ok(loaded)
}

/// Notes each part outside the body that reaches past its body part, whatever the file's
/// format, once (a design converted from another file may carry the note already).
fn note_overhangs(rocket: &mut Rocket) -> Result<()> {
    let overhangs = hpr_engine::rocket::parts_past_their_body_part(rocket.design()).unwrap_or_default();
    let new: Vec<String> = overhangs.into_iter().filter(|note| !rocket.design().notes.contains(note)).collect();
    if new.is_empty() {
        return Ok(());
    }
    rocket.update(|design| {
        design.notes.extend(new);
        Ok(())
    })
}

/// Recovery and motor options on a design that already holds its devices and motors.
fn apply_options(rocket: &mut Rocket, options: &FromFileOptions) -> Result<()> {
    if !options.recovery && !rocket.parachute_devices().is_empty() {
        let count = rocket.parachute_devices().len();
        rocket.update(|design| {
            design.parachutes.clear();
            design.notes.push(format!("the file's {count} recovery devices are not flown (recovery is off)"));
            Ok(())
        })?;
    }
    if let Some(motor) = &options.motor_override {
        rocket.update(|design| {
            if design.motors.is_empty() {
                return Err(HprError::invalid(
                    "expected a motor in the design to replace, found none; add one with a motor mount",
                ));
            }
            for mounted in &mut design.motors {
                mounted.motor = motor.clone();
            }
            design.notes.push(format!("flown with the motor {} in place of the file's", motor.designation()));
            Ok(())
        })?;
    }
    Ok(())
}

fn from_ork(document: &OrkDocument, options: &FromFileOptions) -> Result<LoadedDesign> {
    let ork_options = OrkFlightOptions {
        configuration: options.configuration.clone(),
        recovery: options.recovery,
        motor_override: options.motor_override.clone(),
    };
    let design = rocket_from_ork(document, &ork_options)?;
    let simulation = document
        .simulations
        .iter()
        .filter(|s| s.conditions.configuration_id.is_some() && s.conditions.configuration_id == design.configuration_id)
        .max_by_key(|s| s.status == "uptodate");
    let launch = simulation.map(|s| {
        let c = &s.conditions;
        LaunchDefaults {
            rail_length_m: c.rod_length_m,
            inclination_deg: c.rod_angle_deg.map(|angle| 90.0 - angle.abs()),
            heading_deg: c.rod_direction_deg,
            latitude_deg: c.latitude_deg,
            longitude_deg: c.longitude_deg,
            elevation_m: c.launch_altitude_m,
            wind_speed_m_s: c.wind_speed_m_s,
            wind_from_deg: c.wind_from_rad.map(f64::to_degrees),
        }
    });
    Ok(LoadedDesign {
        rocket: design.rocket,
        source: DesignSource {
            file: document.file_name.clone(),
            format: DesignFormat::Ork.name().into(),
            configuration: design.configuration_label,
            configuration_id: design.configuration_id,
        },
        launch,
        cd_override: design.cd_override,
        drag_table: None,
    })
}

/// Writes a design to `path` as `.hpr`, `.hprz` or the rocket's JSON (`.json`), by extension.
pub fn write_design_file(path: impl AsRef<Path>, design: &LoadedDesign) -> Result<()> {
    let path = path.as_ref();
    let lower = path.to_string_lossy().to_ascii_lowercase();
    check_faithful(design).map_err(|problem| {
        HprError::invalid(format!("{}: the design cannot be written faithfully: {problem}", path.display()))
    })?;
    let bytes = if lower.ends_with(".hprz") {
        crate::design_file::write_hprz(design)?
    } else if lower.ends_with(".hpr") {
        crate::design_file::write_hpr(design, &[])?.into_bytes()
    } else if lower.ends_with(".json") {
        design.rocket.design_json()?.into_bytes()
    } else {
        return Err(HprError::invalid(format!(
            "expected an output file ending in .hpr, .hprz or .json, found {}",
            path.display()
        )));
    };
    std::fs::write(path, bytes).map_err(|error| HprError::io(path, &error))
}

/// Whether `design` written as `.hpr` reads back as itself: JSON has no NaN or infinity (they
/// would be written as `null`, and read back as a default or not at all), so a design holding
/// one is refused, naming the first value that does not come back.
fn check_faithful(design: &LoadedDesign) -> std::result::Result<(), String> {
    let written = crate::design_file::write_hpr(design, &[]).map_err(|error| error.to_string())?;
    let mut back = crate::design_file::read_hpr(&written, "the written design", &|_| None)
        .map_err(|error| format!("what it writes would not read back ({error})"))?;
    // A source with no file name reads back named for the file read: provenance, not design.
    back.source = design.source.clone();
    let again = crate::design_file::write_hpr(&back, &[]).map_err(|error| error.to_string())?;
    if again == written {
        return Ok(());
    }
    let parse = |text: &str| serde_json::from_str::<serde_json::Value>(text).unwrap_or(serde_json::Value::Null);
    let (first, second) = (parse(&written), parse(&again));
    Err(match first_difference(&first, &second, String::new()) {
        Some((at, serde_json::Value::Null)) => {
            format!("`{at}` is not a finite number (NaN or infinity), which JSON cannot hold")
        }
        Some((at, value)) => format!("`{at}` ({value}) does not read back as itself"),
        None => "it does not read back as itself".to_string(),
    })
}

/// The first place (a dotted path) where `a` and `b` differ, with `a`'s value there.
fn first_difference(a: &serde_json::Value, b: &serde_json::Value, at: String) -> Option<(String, serde_json::Value)> {
    use serde_json::Value;
    let join = |key: &str| if at.is_empty() { key.to_string() } else { format!("{at}.{key}") };
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (key, value) in x {
                match y.get(key) {
                    Some(other) => {
                        if let Some(found) = first_difference(value, other, join(key)) {
                            return Some(found);
                        }
                    }
                    None => return Some((join(key), value.clone())),
                }
            }
            y.keys().find(|key| !x.contains_key(*key)).map(|key| (join(key), Value::Null))
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => {
            x.iter().zip(y).enumerate().find_map(|(i, (p, q))| first_difference(p, q, join(&i.to_string())))
        }
        _ if a == b => None,
        _ => Some((at, a.clone())),
    }
}

/// The motor `--motor` names: a `.eng` or `.rse` file (its first motor), else a catalogue name
/// (a catalogue curve's source file's name among them).
/// A delay written on the name (`H128W-10`, `-P` for plugged) is flown; a file's motor or a
/// name without one keeps `default_delay_s`.
pub fn motor_from_name_or_file(text: &str, default_delay_s: Option<f64>) -> Result<Motor> {
    let path = Path::new(text);
    if names_a_motor_file(text) {
        let motors = crate::motor_file::read_motor_file(path)?;
        let Some(first) = motors.into_iter().next() else {
            return Err(HprError::invalid(format!("expected a motor in {text}, found none")));
        };
        return Motor::new(std::sync::Arc::new(first), default_delay_s);
    }
    let (name, delay) = crate::catalog::names::split_delay(text);
    let delay_s = match delay {
        None => default_delay_s,
        Some(d) if d.eq_ignore_ascii_case("p") => None,
        Some(d) => d.trim_end_matches(['A', 'a']).parse::<f64>().ok().or(default_delay_s),
    };
    let model = catalog_entry_of(text)?.motor().clone();
    Ok(Motor::new(std::sync::Arc::new(model), delay_s)?.with_catalog_name(name))
}

/// The note [`motor_from_name_or_file`]'s motor gets when its name fits several curves of one
/// motor ([`crate::catalog::choice_note`]): which was taken, which passed over.
pub fn motor_name_note(text: &str) -> Option<String> {
    if names_a_motor_file(text) {
        return None;
    }
    crate::catalog::choice_note(text, catalog_entry_of(text).ok()?)
}

/// True when `--motor` names a `.eng` or `.rse` file to read: one that is there, or one that
/// is not a catalogue curve's source file either (`AeroTech_G80_3.eng` names that curve).
fn names_a_motor_file(text: &str) -> bool {
    let lower = text.to_ascii_lowercase();
    (lower.ends_with(".eng") || lower.ends_with(".rse"))
        && (Path::new(text).exists() || crate::catalog::find_entry(text).is_err())
}

/// The catalogue's entry a `--motor` name stands for: names ThrustCurve.org writes with the
/// delay (`168H54-10A`) resolve whole first, then without their delay.
fn catalog_entry_of(text: &str) -> Result<&'static crate::catalog::CatalogEntry> {
    let (name, _) = crate::catalog::names::split_delay(text);
    crate::catalog::find_entry(text).or_else(|_| crate::catalog::find_entry(name))
}
