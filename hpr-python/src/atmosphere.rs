//! `hpr.Atmosphere`: the day's air as a profile of levels, read from a weather file or made from
//! arrays, to give an `hpr.Environment` (`atmosphere=`) or to look at.

use std::path::PathBuf;

use hpr_api::{AtmosphereContext, HprError};
use hpr_models::atmosphere::ProfileAtmosphere;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::errors::IntoPyResult;
use crate::pickling::{read_state, reduce_to, state_json};

/// The air of one day at levels: pressure, temperature, wind and optionally humidity, as the
/// book's Weather chapter describes (log-linear pressure and linear temperature and wind between
/// levels, blended into the 1976 standard beyond them). Make one with ``Atmosphere.from_file``
/// or ``Atmosphere.from_arrays``; ``hpr.Environment(..., atmosphere=)`` flies its air and its
/// wind.
#[pyclass(name = "Atmosphere", module = "hpr", frozen)]
#[derive(Debug, Clone)]
pub struct PyAtmosphere {
    profile: ProfileAtmosphere,
}

impl PyAtmosphere {
    /// The engine's profile.
    pub fn profile(&self) -> &ProfileAtmosphere {
        &self.profile
    }
}

#[pymethods]
impl PyAtmosphere {
    /// Reads the profile of a weather file, its kind told by its first bytes and its name: an
    /// ERA5 or GFS netCDF file (at the site, bilinear, and ``time``), a University of Wyoming
    /// sounding list (``time`` picks one of a page of several), or a CSV or JSON profile.
    ///
    /// Args:
    ///     path: the file.
    ///     latitude_deg: the site's latitude, degrees north, where a netCDF file's grid is read
    ///         (a sounding or a profile is of its own place, and needs none).
    ///     longitude_deg: the site's longitude, degrees east.
    ///     time: the time, ISO 8601 in UTC (``"2020-02-22T13:00Z"``): needed by a netCDF file.
    ///     ensemble_member: the member of a netCDF file that holds several.
    ///
    /// Raises:
    ///     HprError: a file that can't be read, with its name, line and what was expected.
    #[staticmethod]
    #[pyo3(signature = (path, latitude_deg=None, longitude_deg=None, time=None, ensemble_member=None))]
    fn from_file(
        path: PathBuf,
        latitude_deg: Option<f64>,
        longitude_deg: Option<f64>,
        time: Option<&str>,
        ensemble_member: Option<usize>,
    ) -> PyResult<Self> {
        let (latitude_deg, longitude_deg) = match (latitude_deg, longitude_deg) {
            (Some(latitude_deg), Some(longitude_deg)) => (latitude_deg, longitude_deg),
            (None, None) if !hpr_formats::weather::is_netcdf(&path) => (0.0, 0.0),
            _ => {
                return Err(crate::errors::hpr_error(format!(
                    "{} is a netCDF file of a grid: give the site, latitude_deg and longitude_deg, to read it at",
                    path.display()
                )))
            }
        };
        let profile =
            hpr_formats::weather::read_profile(&path, latitude_deg, longitude_deg, time, ensemble_member).py()?;
        Ok(Self { profile })
    }

    /// A profile from arrays, a value a level from the ground up, named as a CSV profile's
    /// columns are, units in the names: a height (``height_m``, ``height_ft`` or
    /// ``geopotential_height_m``) or a pressure (``pressure_pa``, ``pressure_hpa``) or both,
    /// a temperature (``temperature_k``, ``temperature_c``), the wind as ``wind_speed_m_s`` (or
    /// ``wind_speed_kt``) with ``wind_from_deg``, or as ``wind_east_m_s`` with
    /// ``wind_north_m_s``, and optionally ``specific_humidity_kg_kg``. With heights alone the
    /// pressures are hydrostatic from the 1976 standard's at the lowest level (and heights
    /// from pressures alone likewise).
    ///
    /// Args:
    ///     source: where the levels come from, in words.
    ///     columns: the arrays, by name.
    ///
    /// Raises:
    ///     HprError: an unknown name, arrays of different lengths, a level not above the one
    ///         before, a quantity missing.
    #[staticmethod]
    #[pyo3(signature = (source=None, **columns))]
    fn from_arrays(source: Option<&str>, columns: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut named = Vec::new();
        if let Some(columns) = columns {
            for (name, values) in columns.iter() {
                let name: String = name.extract()?;
                let values: Vec<f64> = values.extract().map_err(|_| {
                    crate::errors::hpr_error(format!("`{name}` must be a sequence of numbers, a value a level"))
                })?;
                named.push((name, values));
            }
        }
        if named.is_empty() {
            return Err(HprError::invalid(
                "from_arrays needs its levels as arrays by name (height_m=..., temperature_k=..., ...), got none",
            ))
            .py();
        }
        Ok(Self { profile: hpr_formats::weather::profile_from_columns(source.unwrap_or(""), named).py()? })
    }

    /// The air at a height above sea level, m: a dictionary of ``temperature_k``,
    /// ``pressure_pa``, ``density_kg_m3``, ``speed_of_sound_m_s`` and ``viscosity_pa_s``.
    ///
    /// Args:
    ///     height_m: geometric height above sea level, m.
    #[pyo3(signature = (height_m))]
    fn air<'py>(&self, py: Python<'py>, height_m: f64) -> PyResult<Bound<'py, PyDict>> {
        hpr_api::require_finite("the height height_m", height_m, "m").py()?;
        let air = hpr_api::Atmosphere::air(&self.profile, &AtmosphereContext { height_m }).py()?;
        crate::environment::air_dict(py, &air)
    }

    /// The wind at a height above sea level, m: ``(east_m_s, north_m_s)``, the way the air moves.
    ///
    /// Args:
    ///     height_m: geometric height above sea level, m.
    #[pyo3(signature = (height_m))]
    fn wind(&self, height_m: f64) -> PyResult<(f64, f64)> {
        hpr_api::require_finite("the height height_m", height_m, "m").py()?;
        let wind = self.profile.wind().velocity_at_enu_m_s(height_m);
        Ok((wind[0], wind[1]))
    }

    /// The levels, from the ground up: a list of dictionaries of ``height_m``, ``pressure_pa``,
    /// ``temperature_k``, ``wind_east_m_s``, ``wind_north_m_s`` and ``specific_humidity``
    /// (None where not given).
    #[getter]
    fn levels<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.profile
            .levels()
            .iter()
            .map(|level| {
                let dict = PyDict::new(py);
                dict.set_item("height_m", level.height_m)?;
                dict.set_item("pressure_pa", level.pressure_pa)?;
                dict.set_item("temperature_k", level.temperature_k)?;
                dict.set_item("wind_east_m_s", level.wind_east_m_s)?;
                dict.set_item("wind_north_m_s", level.wind_north_m_s)?;
                dict.set_item("specific_humidity", level.specific_humidity)?;
                Ok(dict)
            })
            .collect()
    }

    /// The profile in words: its source, how many levels and the heights they span.
    #[getter]
    fn description(&self) -> String {
        self.profile.describe()
    }

    /// Pickles (and `copy.deepcopy`) through the profile's JSON.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        reduce_to(slf.get_type().as_any(), "_from_pickle", (state_json("an atmosphere", &slf.get().profile)?,))
    }

    /// The atmosphere `__reduce__` pickled.
    #[staticmethod]
    fn _from_pickle(state: &str) -> PyResult<Self> {
        Ok(Self { profile: read_state::<ProfileAtmosphere>("an atmosphere", state)? })
    }

    fn __repr__(&self) -> String {
        format!("Atmosphere({})", self.profile.describe())
    }
}
