//! The day's air from weather files, offline: a reanalysis or forecast on pressure levels in
//! netCDF ([`netcdf`]), read into a [`hpr_models::atmosphere::ProfileAtmosphere`] at a site and
//! a time, whose wind is its [`hpr_models::wind::ProfileWind`].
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
pub mod time;

use std::path::Path;

use hpr_api::{HprError, Result};
use hpr_engine::environment::Environment;
use hpr_models::atmosphere::ProfileAtmosphere;

/// The profile of the weather file at `path` at the site (`latitude_deg` north, `longitude_deg`
/// east) and `time` (ISO 8601 in UTC, `2020-02-22T13:00Z`), of ensemble `member` where the file
/// holds several. A netCDF file (told by its first bytes) needs the time.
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
    if bytes.starts_with(b"CDF") || bytes.starts_with(b"\x89HDF") {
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
    Err(HprError::Parse {
        file: file_name,
        line: 0,
        message: "expected a netCDF weather file (ERA5, GFS), found neither netCDF-3 nor netCDF-4 (HDF5) bytes".into(),
    })
}
