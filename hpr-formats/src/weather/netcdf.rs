//! Reanalyses and forecasts on pressure levels in netCDF (ERA5, GFS/GEFS-style), netCDF-3 and
//! netCDF-4: the day's profile at a site and a time.
//!
//! The file is read by `netcdf-reader` (pure Rust, both formats). A file holds geopotential (or
//! geopotential height), temperature and the wind's two components on a grid of time, pressure
//! level, latitude and longitude, and optionally an ensemble-member dimension. A profile is the
//! values at a site (bilinear between the four grid points around it) and a time (linear
//! between the two file times around it), one level per pressure level.

use std::path::Path;

use hpr_api::{HprError, Result};
use hpr_models::atmosphere::{geometric_height_m, ProfileAtmosphere, ProfileLevel};
use netcdf_reader::{NcFile, NcVariable};

use super::time::{format_utc, parse_cf_time_units};

/// Standard gravity, m/s²: geopotential over it is geopotential height (WMO's definition).
const STANDARD_GRAVITY_M_S2: f64 = 9.806_65;

/// Names the dimensions and coordinates go by in ERA5 (old and new CDS), GFS/GEFS (NOMADS)
/// and CMIP-style files.
const TIME_NAMES: &[&str] = &["time", "valid_time", "t"];
const LEVEL_NAMES: &[&str] = &["level", "pressure_level", "isobaricInhPa", "lev", "plev"];
const LATITUDE_NAMES: &[&str] = &["latitude", "lat"];
const LONGITUDE_NAMES: &[&str] = &["longitude", "lon"];
const MEMBER_NAMES: &[&str] = &["number", "ens", "member", "realization"];
/// The variables, as ERA5, GFS and CMIP name them.
const GEOPOTENTIAL_NAMES: &[&str] = &["z", "gh", "hgtprs", "hgt", "zg"];
const TEMPERATURE_NAMES: &[&str] = &["t", "tmpprs", "ta", "air"];
const EAST_WIND_NAMES: &[&str] = &["u", "ugrdprs", "ua", "uwnd"];
const NORTH_WIND_NAMES: &[&str] = &["v", "vgrdprs", "va", "vwnd"];
const HUMIDITY_NAMES: &[&str] = &["q", "spfhprs", "hus", "shum"];

/// A pressure-level weather file, read whole: its grid and its fields.
#[derive(Debug, Clone)]
pub struct PressureLevelFile {
    file_name: String,
    times_s: Vec<f64>,
    levels_pa: Vec<f64>,
    latitudes_deg: Vec<f64>,
    longitudes_deg: Vec<f64>,
    members: usize,
    geopotential_height_m: Field,
    temperature_k: Field,
    east_m_s: Field,
    north_m_s: Field,
    specific_humidity: Option<Field>,
}

/// One variable's values with the stride of each of its axes (member, time, level, lat, lon);
/// an axis the variable does not have has a stride of zero.
#[derive(Debug, Clone)]
struct Field {
    name: String,
    values: Vec<f64>,
    strides: [usize; 5],
}

impl Field {
    fn at(&self, index: [usize; 5]) -> f64 {
        self.values[index.iter().zip(&self.strides).map(|(i, s)| i * s).sum::<usize>()]
    }
}

/// Where a site or a time falls between two points of an axis: the lower point and the weight
/// of the upper.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Between {
    lower: usize,
    upper_weight: f64,
}

impl PressureLevelFile {
    /// Reads the file at `path`.
    pub fn open(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let file_name =
            path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
        let bytes = std::fs::read(path).map_err(|error| HprError::io(path, &error))?;
        Self::from_bytes(&bytes, &file_name)
    }

    /// Reads a file's bytes, `file_name` naming it in errors.
    pub fn from_bytes(bytes: &[u8], file_name: &str) -> Result<Self> {
        let refuse = |message: String| HprError::Parse { file: file_name.to_string(), line: 0, message };
        let file = NcFile::from_bytes(bytes).map_err(|error| {
            refuse(format!("expected a netCDF-3 or netCDF-4 file, found what netCDF could not read: {error}"))
        })?;
        let variables =
            file.variables().map_err(|error| refuse(format!("its variables could not be read: {error}")))?;
        let find = |names: &[&str], what: &str| -> Result<&NcVariable> {
            variables.iter().find(|v| names.contains(&v.name())).ok_or_else(|| {
                let present: Vec<_> = variables.iter().map(NcVariable::name).collect();
                refuse(format!(
                    "expected a {what} variable (named {}), found only {}",
                    names.join(", "),
                    present.join(", ")
                ))
            })
        };
        let read = |variable: &NcVariable| -> Result<Vec<f64>> {
            let values = file
                .read_variable_unpacked_masked(variable.name())
                .map_err(|error| refuse(format!("variable `{}` could not be read: {error}", variable.name())))?;
            Ok(values.iter().copied().collect())
        };
        let coordinate = |names: &[&str], what: &str| -> Result<Vec<f64>> {
            let variable = find(names, what)?;
            let values = read(variable)?;
            if let Some(bad) = values.iter().position(|v| !v.is_finite()) {
                return Err(refuse(format!(
                    "the {what} coordinate `{}` has a missing value at index {bad}",
                    variable.name()
                )));
            }
            Ok(values)
        };
        let units =
            |variable: &NcVariable| variable.attribute("units").and_then(|a| a.value.as_string()).unwrap_or_default();

        let time = find(TIME_NAMES, "time")?;
        let (seconds_per_unit, epoch_s) = parse_cf_time_units(&units(time))
            .map_err(|error| refuse(format!("the time variable `{}`: {error}", time.name())))?;
        let times_s: Vec<f64> =
            coordinate(TIME_NAMES, "time")?.iter().map(|t| epoch_s + t * seconds_per_unit).collect();
        increasing(&times_s, "time", time.name()).map_err(refuse)?;

        let level = find(LEVEL_NAMES, "pressure level")?;
        let pascals_per_unit = match units(level).to_lowercase().as_str() {
            "millibars" | "millibar" | "hpa" | "mb" | "mbar" => 100.0,
            "pa" => 1.0,
            other => {
                return Err(refuse(format!(
                    "the pressure level variable `{}` has units `{other}`; expected hPa, millibars or Pa",
                    level.name()
                )))
            }
        };
        let levels_pa: Vec<f64> =
            coordinate(LEVEL_NAMES, "pressure level")?.iter().map(|p| p * pascals_per_unit).collect();
        if let Some(bad) = levels_pa.iter().find(|p| **p <= 0.0) {
            return Err(refuse(format!("the pressure levels must be above zero, found {bad} Pa")));
        }
        let latitudes_deg = coordinate(LATITUDE_NAMES, "latitude")?;
        let longitudes_deg = coordinate(LONGITUDE_NAMES, "longitude")?;
        monotonic(&latitudes_deg, "latitude").map_err(refuse)?;
        monotonic(&longitudes_deg, "longitude").map_err(refuse)?;
        let member_dimension = file
            .dimensions()
            .ok()
            .and_then(|dims| dims.iter().find(|d| MEMBER_NAMES.contains(&d.name.as_str())).cloned());
        let members = member_dimension.map_or(1, |d| d.size.max(1) as usize);

        let sizes = [members, times_s.len(), levels_pa.len(), latitudes_deg.len(), longitudes_deg.len()];
        let field = |names: &[&str], what: &str, scale: &dyn Fn(&str) -> Result<f64>| -> Result<Field> {
            let variable = find(names, what)?;
            let strides = axis_strides(variable, sizes).map_err(refuse)?;
            let factor = scale(&units(variable))?;
            let values = read(variable)?.into_iter().map(|v| v * factor).collect();
            Ok(Field { name: variable.name().to_string(), values, strides })
        };
        let geopotential = find(GEOPOTENTIAL_NAMES, "geopotential")?;
        let geopotential_height_m = field(GEOPOTENTIAL_NAMES, "geopotential", &|u: &str| {
            match u {
            "m**2 s**-2" | "m2 s-2" | "m^2/s^2" | "m2/s2" | "m**2/s**2" => Ok(1.0 / STANDARD_GRAVITY_M_S2),
            "m" | "gpm" => Ok(1.0),
            other => Err(refuse(format!(
                "the geopotential variable `{}` has units `{other}`; expected m**2 s**-2 (geopotential) or gpm (geopotential height)",
                geopotential.name()
            ))),
        }
        })?;
        let kelvin = |u: &str| match u {
            "K" | "k" | "kelvin" | "degK" => Ok(1.0),
            other => Err(refuse(format!("the temperature has units `{other}`; expected K"))),
        };
        let metres_per_second = |u: &str| match u {
            "m s**-1" | "m s-1" | "m/s" | "m s^-1" => Ok(1.0),
            other => Err(refuse(format!("a wind component has units `{other}`; expected m s**-1"))),
        };
        let temperature_k = field(TEMPERATURE_NAMES, "temperature", &kelvin)?;
        let east_m_s = field(EAST_WIND_NAMES, "eastward wind (u)", &metres_per_second)?;
        let north_m_s = field(NORTH_WIND_NAMES, "northward wind (v)", &metres_per_second)?;
        let specific_humidity = if variables.iter().any(|v| HUMIDITY_NAMES.contains(&v.name())) {
            Some(field(HUMIDITY_NAMES, "specific humidity", &|u: &str| match u {
                "kg kg**-1" | "kg kg-1" | "kg/kg" | "1" | "" => Ok(1.0),
                other => Err(refuse(format!("the specific humidity has units `{other}`; expected kg kg**-1"))),
            })?)
        } else {
            None
        };
        Ok(Self {
            file_name: file_name.to_string(),
            times_s,
            levels_pa,
            latitudes_deg,
            longitudes_deg,
            members,
            geopotential_height_m,
            temperature_k,
            east_m_s,
            north_m_s,
            specific_humidity,
        })
    }

    /// The file's name, as errors give it.
    pub fn file_name(&self) -> &str {
        &self.file_name
    }

    /// The file's times, seconds since 1970-01-01T00:00Z.
    pub fn times_s(&self) -> &[f64] {
        &self.times_s
    }

    /// The grid's latitudes, degrees north, in the file's order.
    pub fn latitudes_deg(&self) -> &[f64] {
        &self.latitudes_deg
    }

    /// The grid's longitudes, degrees east, in the file's order.
    pub fn longitudes_deg(&self) -> &[f64] {
        &self.longitudes_deg
    }

    /// How many ensemble members the file holds (1 for a file without a member dimension).
    pub fn members(&self) -> usize {
        self.members
    }

    /// The pressure levels, Pa, in the file's order.
    pub fn levels_pa(&self) -> &[f64] {
        &self.levels_pa
    }

    /// The profile at the site (`latitude_deg` north, `longitude_deg` east) at `time_s` (seconds
    /// since 1970, UTC), of ensemble member `member` (required when the file holds more than one).
    /// Errors name the file and what was expected: a time outside the file's, a site outside the
    /// grid, a member it does not hold, a missing value.
    pub fn profile(
        &self,
        latitude_deg: f64,
        longitude_deg: f64,
        time_s: f64,
        member: Option<usize>,
    ) -> Result<ProfileAtmosphere> {
        let refuse = |message: String| HprError::Parse { file: self.file_name.clone(), line: 0, message };
        let member = match (member, self.members) {
            (Some(m), n) if m < n => m,
            (Some(m), n) => {
                return Err(refuse(format!("ensemble member {m} asked for, but the file holds {n} (0 to {})", n - 1)))
            }
            (None, 1) => 0,
            (None, n) => {
                return Err(refuse(format!(
                    "the file holds {n} ensemble members; choose one from 0 to {} (ensemble_member)",
                    n - 1
                )))
            }
        };
        let when = between(&self.times_s, time_s).ok_or_else(|| {
            refuse(format!(
                "the time {} is outside the file's, from {} to {}",
                format_utc(time_s),
                format_utc(self.times_s[0]),
                format_utc(self.times_s[self.times_s.len() - 1])
            ))
        })?;
        let latitude = between(&self.latitudes_deg, latitude_deg).ok_or_else(|| {
            refuse(format!(
                "the site's latitude {latitude_deg}° is outside the file's grid, from {}° to {}°",
                self.latitudes_deg[0],
                self.latitudes_deg[self.latitudes_deg.len() - 1]
            ))
        })?;
        let longitude = [longitude_deg, longitude_deg + 360.0, longitude_deg - 360.0]
            .into_iter()
            .find_map(|lon| between(&self.longitudes_deg, lon))
            .ok_or_else(|| {
                refuse(format!(
                    "the site's longitude {longitude_deg}° is outside the file's grid, from {}° to {}°",
                    self.longitudes_deg[0],
                    self.longitudes_deg[self.longitudes_deg.len() - 1]
                ))
            })?;
        let sample = |field: &Field, level: usize| -> Result<f64> {
            let mut total = 0.0;
            for (t, wt) in corners(when) {
                for (la, wla) in corners(latitude) {
                    for (lo, wlo) in corners(longitude) {
                        let weight = wt * wla * wlo;
                        if weight == 0.0 {
                            continue;
                        }
                        let value = field.at([member, t, level, la, lo]);
                        if !value.is_finite() {
                            return Err(refuse(format!(
                                "variable `{}` has a missing value at {} hPa, {}° N {}° E, {}",
                                field.name,
                                self.levels_pa[level] / 100.0,
                                self.latitudes_deg[la],
                                self.longitudes_deg[lo],
                                format_utc(self.times_s[t])
                            )));
                        }
                        total += weight * value;
                    }
                }
            }
            Ok(total)
        };
        let mut levels = Vec::with_capacity(self.levels_pa.len());
        for (index, &pressure_pa) in self.levels_pa.iter().enumerate() {
            let specific_humidity = match &self.specific_humidity {
                Some(field) => Some(sample(field, index)?.max(0.0)),
                None => None,
            };
            levels.push(ProfileLevel {
                height_m: geometric_height_m(sample(&self.geopotential_height_m, index)?),
                pressure_pa,
                temperature_k: sample(&self.temperature_k, index)?,
                wind_east_m_s: sample(&self.east_m_s, index)?,
                wind_north_m_s: sample(&self.north_m_s, index)?,
                specific_humidity,
            });
        }
        levels.sort_by(|a, b| a.height_m.total_cmp(&b.height_m));
        let member_text = if self.members > 1 { format!(", ensemble member {member}") } else { String::new() };
        let source =
            format!("{} at {}, {latitude_deg}° N {longitude_deg}° E{member_text}", self.file_name, format_utc(time_s));
        ProfileAtmosphere::new(source, levels).map_err(|error| refuse(format!("its profile at the site: {error}")))
    }
}

/// The two points of a `Between` with their weights.
fn corners(between: Between) -> [(usize, f64); 2] {
    [(between.lower, 1.0 - between.upper_weight), (between.lower + 1, between.upper_weight)]
}

/// Where `x` falls on a monotonic axis (increasing or decreasing): the lower index of its
/// segment and the weight of the other end; `None` outside the axis. An axis of one point holds
/// only that point.
fn between(axis: &[f64], x: f64) -> Option<Between> {
    if !x.is_finite() {
        return None;
    }
    if axis.len() == 1 {
        return (axis[0] == x).then_some(Between { lower: 0, upper_weight: 0.0 });
    }
    for lower in 0..axis.len() - 1 {
        let (a, b) = (axis[lower], axis[lower + 1]);
        if (a <= x && x <= b) || (b <= x && x <= a) {
            return Some(Between { lower, upper_weight: (x - a) / (b - a) });
        }
    }
    None
}

/// Checks an axis strictly increases.
fn increasing(axis: &[f64], what: &str, name: &str) -> std::result::Result<(), String> {
    match axis.windows(2).position(|pair| pair[1] <= pair[0]) {
        Some(at) => Err(format!(
            "the {what} variable `{name}` must increase from one value to the next, found {} after {} at index {}",
            axis[at + 1],
            axis[at],
            at + 1
        )),
        None if axis.is_empty() => Err(format!("the {what} variable `{name}` is empty")),
        None => Ok(()),
    }
}

/// Checks an axis strictly increases or strictly decreases.
fn monotonic(axis: &[f64], what: &str) -> std::result::Result<(), String> {
    let up = axis.windows(2).all(|pair| pair[1] > pair[0]);
    let down = axis.windows(2).all(|pair| pair[1] < pair[0]);
    if axis.is_empty() {
        Err(format!("the {what} coordinate is empty"))
    } else if up || down {
        Ok(())
    } else {
        Err(format!("the {what} coordinate must increase or decrease throughout, found {axis:?}"))
    }
}

/// The strides of a variable's values along (member, time, level, latitude, longitude), from
/// its dimensions' names; any other dimension must have size 1.
fn axis_strides(variable: &NcVariable, sizes: [usize; 5]) -> std::result::Result<[usize; 5], String> {
    let roles = [MEMBER_NAMES, TIME_NAMES, LEVEL_NAMES, LATITUDE_NAMES, LONGITUDE_NAMES];
    let axis_names = ["ensemble member", "time", "pressure level", "latitude", "longitude"];
    let mut strides = [0; 5];
    let mut seen = [false; 5];
    let mut stride = 1;
    for dimension in variable.dimensions().iter().rev() {
        let size = dimension.size as usize;
        match roles.iter().position(|names| names.contains(&dimension.name.as_str())) {
            Some(role) => {
                if size != sizes[role] && !(role == 0 && size == 1) {
                    return Err(format!(
                        "variable `{}` has {size} points along `{}`, but the file's {} coordinate has {}",
                        variable.name(),
                        dimension.name,
                        axis_names[role],
                        sizes[role]
                    ));
                }
                strides[role] = if size == 1 { 0 } else { stride };
                seen[role] = true;
            }
            None if size == 1 => {}
            None => {
                return Err(format!(
                    "variable `{}` has a dimension `{}` of {size} points that is none of time, pressure level, latitude, longitude or ensemble member",
                    variable.name(),
                    dimension.name
                ))
            }
        }
        stride *= size;
    }
    for role in 1..5 {
        if !seen[role] && sizes[role] > 1 {
            return Err(format!("variable `{}` has no {} dimension", variable.name(), axis_names[role]));
        }
    }
    Ok(strides)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_is_placed_on_rising_and_falling_axes() {
        assert_eq!(between(&[0.0, 1.0, 2.0], 1.5), Some(Between { lower: 1, upper_weight: 0.5 }));
        assert_eq!(
            between(&[48.0, 47.75, 47.5], 47.6),
            Some(Between { lower: 1, upper_weight: (47.6 - 47.75) / -0.25 })
        );
        assert_eq!(between(&[0.0, 1.0], 1.0), Some(Between { lower: 0, upper_weight: 1.0 }));
        assert_eq!(between(&[0.0, 1.0], 1.1), None);
        assert_eq!(between(&[5.0], 5.0), Some(Between { lower: 0, upper_weight: 0.0 }));
        assert_eq!(between(&[5.0], 5.1), None);
    }
}
