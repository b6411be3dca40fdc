//! The day's air from weather files, offline: a reanalysis or forecast on pressure levels in
//! netCDF ([`netcdf`]), read into a [`hpr_models::atmosphere::ProfileAtmosphere`] at a site and
//! a time, whose wind is its [`hpr_models::wind::ProfileWind`]; a radiosonde sounding as the
//! University of Wyoming lists it ([`wyoming`]); a profile of one's own as CSV
//! ([`profile_csv`]) or JSON ([`profile_json`]), its units in its column names.
//! [`read_profile`] and [`with_weather`] tell the kind by the file's first bytes and extension.
//!
//! ```no_run
//! use hpr_formats::weather::{netcdf::PressureLevelFile, time::parse_iso8601_utc};
//!
//! let file = PressureLevelFile::open("bella_lui_weather_data_ERA5.nc")?;
//! let profile = file.profile(47.213476, 9.003336, parse_iso8601_utc("2020-02-22T13:00Z")?, None)?;
//! let wind = profile.wind();
//! println!("{}", profile.describe());
//! # let _ = wind;
//! # Ok::<(), hpr_api::HprError>(())
//! ```

pub mod netcdf;
pub mod profile_csv;
pub mod profile_json;
mod table;
pub mod time;
pub mod wyoming;

use std::path::Path;

use hpr_api::{HprError, Result};
use hpr_engine::environment::Environment;
use hpr_models::atmosphere::ProfileAtmosphere;

/// The profile of the weather file at `path` at the site (`latitude_deg` north, `longitude_deg`
/// east) and `time` (ISO 8601 in UTC, `2020-02-22T13:00Z`), of ensemble `member` where the file
/// holds several. A netCDF file (told by its first bytes) needs the time; a page of several
/// Wyoming soundings needs the time of one; a CSV or JSON profile takes none.
pub fn read_profile(
    path: impl AsRef<Path>,
    latitude_deg: f64,
    longitude_deg: f64,
    time: Option<&str>,
    member: Option<usize>,
) -> Result<ProfileAtmosphere> {
    let pick = member.map_or(Members::TheOnlyOne, Members::One);
    let mut profiles = read_members(path.as_ref(), latitude_deg, longitude_deg, time, pick)?;
    Ok(profiles.remove(0))
}

/// `environment` in the day's air and wind of the weather file at `path` at the environment's
/// site and `time` (ISO 8601 in UTC): ensemble member `member` where the file holds several, or,
/// with no member given, every member, for a Monte Carlo run to draw one from per flight
/// ([`Environment::with_ensemble`]; a single flight refuses it).
pub fn with_weather(
    environment: Environment,
    path: impl AsRef<Path>,
    time: Option<&str>,
    member: Option<usize>,
) -> Result<Environment> {
    let site = environment.site();
    let pick = member.map_or(Members::All, Members::One);
    let mut profiles = read_members(path.as_ref(), site.latitude_deg, site.longitude_deg, time, pick)?;
    if profiles.len() > 1 {
        environment.with_ensemble(profiles)
    } else {
        Ok(environment.with_profile(profiles.remove(0)))
    }
}

/// A profile from columns named as a CSV profile's are (`height_m`, `temperature_c`,
/// `wind_speed_kt`, ...: the book's Weather chapter lists them), each a value a level from the
/// ground up, `source` saying where they come from (Python's `Atmosphere.from_arrays`).
pub fn profile_from_columns(source: &str, columns: Vec<(String, Vec<f64>)>) -> Result<ProfileAtmosphere> {
    let levels = columns.first().map_or(0, |(_, values)| values.len());
    if let Some((name, values)) = columns.iter().find(|(_, values)| values.len() != levels) {
        return Err(HprError::invalid(format!(
            "every column needs a value a level: `{}` has {levels}, `{name}` {}",
            columns[0].0,
            values.len()
        )));
    }
    let names = columns.iter().map(|(name, _)| name.clone()).collect();
    let rows = (0..levels)
        .map(|k| (table::RowPlace::Level(k), columns.iter().map(|(_, values)| values[k]).collect()))
        .collect();
    let what = if source.is_empty() { "the arrays".to_string() } else { source.to_string() };
    table::Table { file: what.clone(), names, rows }.profile(what)
}

/// Whether the file at `path` is netCDF (3 or 4), by its first bytes; false for one that can't
/// be read (reading it says why).
pub fn is_netcdf(path: impl AsRef<Path>) -> bool {
    use std::io::Read;
    let mut start = [0_u8; 4];
    std::fs::File::open(path).and_then(|mut file| file.read_exact(&mut start)).is_ok() && is_netcdf_bytes(&start)
}

fn is_netcdf_bytes(bytes: &[u8]) -> bool {
    bytes.starts_with(b"CDF") || bytes.starts_with(b"\x89HDF")
}

/// Which of a file's ensemble members to read.
#[derive(Debug, Clone, Copy)]
enum Members {
    /// This one.
    One(usize),
    /// The file's only one (an ensemble file is refused with a request to choose).
    TheOnlyOne,
    /// Every one.
    All,
}

/// The file's profiles at the site and time, as `pick` asks.
fn read_members(
    path: &Path,
    latitude_deg: f64,
    longitude_deg: f64,
    time: Option<&str>,
    pick: Members,
) -> Result<Vec<ProfileAtmosphere>> {
    let bytes = std::fs::read(path).map_err(|error| HprError::io(path, &error))?;
    let file_name = path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
    if is_netcdf_bytes(&bytes) {
        let time = time.ok_or_else(|| {
            HprError::invalid(format!(
                "{file_name} is a netCDF weather file of many times: give the launch time (ISO 8601 in UTC, such as 2020-02-22T13:00Z)"
            ))
        })?;
        let time_s = time::parse_iso8601_utc(time)?;
        let file = netcdf::PressureLevelFile::from_bytes(&bytes, &file_name)?;
        let at = |member| file.profile(latitude_deg, longitude_deg, time_s, member);
        return match pick {
            Members::One(member) => Ok(vec![at(Some(member))?]),
            Members::TheOnlyOne => Ok(vec![at(None)?]),
            Members::All if file.members() == 1 => Ok(vec![at(None)?]),
            Members::All => (0..file.members()).map(|member| at(Some(member))).collect(),
        };
    }
    let profile = read_text_profile(&bytes, &file_name, path, time)?;
    match pick {
        Members::One(member) => Err(HprError::Parse {
            file: file_name,
            line: 0,
            message: format!("ensemble member {member} asked for, but the file holds one profile, no ensemble"),
        }),
        Members::TheOnlyOne | Members::All => Ok(vec![profile]),
    }
}

/// The profile of a text weather file, its kind told by its extension or its first lines: a
/// CSV or JSON profile, or a University of Wyoming sounding list (`time` picks one of a page
/// of several).
fn read_text_profile(bytes: &[u8], file_name: &str, path: &Path, time: Option<&str>) -> Result<ProfileAtmosphere> {
    let refuse = |message: String| HprError::Parse { file: file_name.to_string(), line: 0, message };
    let extension = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    if matches!(extension.as_str(), "nc" | "nc4" | "cdf") {
        return Err(refuse(
            "expected a netCDF weather file (ERA5, GFS), found neither netCDF-3 nor netCDF-4 (HDF5) bytes".into(),
        ));
    }
    let expected = "expected a weather file: netCDF (ERA5, GFS), a University of Wyoming sounding list (TEXT:LIST), or a CSV or JSON profile";
    let text = std::str::from_utf8(bytes)
        .map_err(|_| refuse(format!("{expected}; found bytes that are neither netCDF nor text")))?;
    let one_time = |kind: &str| match time {
        Some(time) => Err(refuse(format!(
            "a {kind} is the air of one time, so --time (time=) picks nothing from it; got {time}: leave it out"
        ))),
        None => Ok(()),
    };
    if extension == "json" || text.trim_start().starts_with('{') {
        one_time("JSON profile")?;
        return profile_json::read(text, file_name);
    }
    if wyoming::looks_like(text) {
        return wyoming::pick(wyoming::read(text, file_name)?, time, file_name);
    }
    let first_line = text.lines().map(str::trim).find(|line| !line.is_empty() && !line.starts_with('#'));
    let header_of_known_columns = |line: &str| {
        let known = table::column_names();
        line.contains(',') && line.split(',').all(|name| known.contains(&name.trim()))
    };
    if extension == "csv" || first_line.is_some_and(header_of_known_columns) {
        one_time("CSV profile")?;
        return profile_csv::read(text, file_name);
    }
    Err(refuse(format!("{expected}; found text that is none of them")))
}
