//! `hpr.Environment`: the launch site, its wind and its gravity model.

use std::sync::Arc;

use hpr_api::{build_model, AnyModel, Atmosphere, AtmosphereContext, HprError, ModelKind, Wind};
use hpr_engine::environment::Environment;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::atmosphere::PyAtmosphere;
use crate::callables::{Failure, PyAtmosphereFunction, PyWind};
use crate::errors::{hpr_error, IntoPyResult};
use crate::pickling::reduce_to;

/// The launch site: where it is, the air (the US Standard Atmosphere 1976), the wind and the
/// gravity model.
///
/// Args:
///     latitude_deg: the site's geodetic latitude, degrees north (-90 to 90).
///     longitude_deg: its longitude, degrees east (negative in the Americas).
///     elevation_m: the pad's height above sea level, m.
///     wind_speed_m_s: a wind the same at every height, m/s (calm by default); given with
///         ``wind_from_deg``.
///     wind_from_deg: where that wind blows from, degrees clockwise from north; given with
///         ``wind_speed_m_s`` (one without the other raises: a direction of 0, north, is not
///         assumed).
///     gravity: ``"ellipsoidal"`` (the default: WGS 84 normal gravity, turning with the
///         rocket's position over the ellipsoid), ``"vertical"`` (the same size, straight
///         down) or ``"vertical_taylor"`` (RocketPy's formula).
///     wind: a wind function ``wind(height_m) -> (east_m_s, north_m_s)`` instead of
///         ``wind_speed_m_s``/``wind_from_deg``: asked at a height above sea level, m, it
///         answers the way the air moves, m/s (a wind from the west is ``(+speed, 0)``).
///     wind_model: a built-in wind of ``hpr.models()`` by name instead (``"power_law"``,
///         ``"log_law"``, ``"layers"``, ``"constant"``), with its parameters in
///         ``wind_parameters``, as the registry lists them with their units.
///     wind_parameters: the built-in wind's parameters, a dictionary.
///     weather: a weather file to fly the day's air and wind from (a path): an ERA5 or GFS
///         netCDF file on pressure levels, netCDF-3 or netCDF-4, read at the site (bilinear
///         between the grid points around it) and ``time``; a University of Wyoming sounding
///         list (``time`` picks one of a page of several); or a CSV or JSON profile, its units
///         in its column names (the book's Weather chapter). Its wind replaces the calm default;
///         a wind given as well (``wind_speed_m_s``, ``wind=``, ``wind_model=``) replaces it.
///     time: the launch time in the weather file, ISO 8601 in UTC (``"2020-02-22T13:00Z"``);
///         between two of the file's times the air is interpolated linearly.
///     ensemble_member: the member of a weather file that holds several (0, 1, ...). Left
///         out for such a file, the environment holds every member: a ``MonteCarlo`` run
///         draws one per flight (its column ``ensemble_member``), and a ``Flight`` refuses it.
///     atmosphere: an ``hpr.Atmosphere`` to fly the air and wind of, instead of a weather
///         file (a wind given as well replaces its wind); or an atmosphere function
///         ``atmosphere(height_m) -> dict``: asked at a height above sea level, m, it answers a
///         dict with ``temperature_k`` and ``pressure_pa``, and ``density_kg_m3``,
///         ``speed_of_sound_m_s`` and ``viscosity_pa_s`` where it has them (each left out is
///         dry air's at that temperature and pressure), the keys ``air()`` gives. The wind
///         stays the environment's own.
///
/// Raises:
///     HprError: a value out of range, an unknown gravity model, a wind or atmosphere function
///         that can't be called, or a wind function given beside ``wind_speed_m_s`` or
///         ``wind_from_deg``; a wind
///         speed without its direction or a direction without its speed; a weather
///         file that can't be read, a time outside it or a site outside its grid.
#[pyclass(name = "Environment", module = "hpr", frozen)]
#[derive(Debug, Clone)]
pub struct PyEnvironment {
    inner: Environment,
    /// Where the wind or atmosphere function's exception is kept, when there is one.
    function_failure: Option<Failure>,
    /// The wind function, kept to give each flight an adapter of its own.
    wind_function: Option<Arc<Py<PyAny>>>,
    /// The atmosphere function, likewise.
    atmosphere_function: Option<Arc<Py<PyAny>>>,
}

impl PyEnvironment {
    /// The engine's environment.
    pub fn inner(&self) -> &Environment {
        &self.inner
    }

    /// Where the wind or atmosphere function's exception is kept, when either is a function.
    pub fn function_failure(&self) -> Option<&Failure> {
        self.function_failure.as_ref()
    }

    /// The engine's environment for one flight, with adapters of its own for the wind and
    /// atmosphere functions and where their exception is kept: two flights of one environment
    /// in two threads can't take each other's exception.
    pub fn for_one_flight(&self, py: Python<'_>) -> PyResult<(Environment, Option<Failure>)> {
        if self.wind_function.is_none() && self.atmosphere_function.is_none() {
            return Ok((self.inner.clone(), None));
        }
        let failure = Failure::default();
        let inner = with_functions(
            self.inner.clone(),
            self.wind_function.as_deref().map(|f| f.bind(py)),
            self.atmosphere_function.as_deref().map(|f| f.bind(py)),
            &failure,
        )?;
        Ok((inner, Some(failure)))
    }

    /// `inner` with the wind and atmosphere functions given, both keeping their exception in
    /// one new [`Failure`] (none when neither is given).
    fn from_parts(
        inner: Environment,
        wind: Option<&Bound<'_, PyAny>>,
        atmosphere: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let failure = (wind.is_some() || atmosphere.is_some()).then(Failure::default);
        let inner = match &failure {
            Some(failure) => with_functions(inner, wind, atmosphere, failure)?,
            None => inner,
        };
        let keep = |function: Option<&Bound<'_, PyAny>>| function.map(|f| Arc::new(f.clone().unbind()));
        Ok(Self { inner, function_failure: failure, wind_function: keep(wind), atmosphere_function: keep(atmosphere) })
    }
}

/// `inner` with an adapter for each function given, their exceptions kept in `failure`.
fn with_functions(
    mut inner: Environment,
    wind: Option<&Bound<'_, PyAny>>,
    atmosphere: Option<&Bound<'_, PyAny>>,
    failure: &Failure,
) -> PyResult<Environment> {
    if let Some(function) = atmosphere {
        let adapter: Arc<dyn Atmosphere> = Arc::new(PyAtmosphereFunction::new(function, failure.clone())?);
        inner = inner.with_atmosphere_model(adapter);
    }
    if let Some(function) = wind {
        let adapter: Arc<dyn Wind> = Arc::new(PyWind::new(function, failure.clone())?);
        inner = inner.with_wind_model(adapter);
    }
    Ok(inner)
}

/// The air as a dictionary of its five quantities, by their names with units.
pub fn air_dict<'py>(py: Python<'py>, air: &hpr_api::AirState) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    dict.set_item("temperature_k", air.temperature_k)?;
    dict.set_item("pressure_pa", air.pressure_pa)?;
    dict.set_item("density_kg_m3", air.density_kg_m3)?;
    dict.set_item("speed_of_sound_m_s", air.speed_of_sound_m_s)?;
    dict.set_item("viscosity_pa_s", air.viscosity_pa_s)?;
    Ok(dict)
}

#[pymethods]
impl PyEnvironment {
    #[new]
    #[pyo3(signature = (latitude_deg, longitude_deg, elevation_m, wind_speed_m_s=None, wind_from_deg=None, gravity="ellipsoidal", wind=None, *, wind_model=None, wind_parameters=None, weather=None, time=None, ensemble_member=None, atmosphere=None))]
    #[allow(clippy::too_many_arguments)]
    fn py_new(
        latitude_deg: f64,
        longitude_deg: f64,
        elevation_m: f64,
        wind_speed_m_s: Option<f64>,
        wind_from_deg: Option<f64>,
        gravity: &str,
        wind: Option<&Bound<'_, PyAny>>,
        wind_model: Option<&str>,
        wind_parameters: Option<&Bound<'_, PyDict>>,
        weather: Option<std::path::PathBuf>,
        time: Option<&str>,
        ensemble_member: Option<usize>,
        atmosphere: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let mut inner = Environment::new(latitude_deg, longitude_deg, elevation_m).py()?.with_gravity(gravity).py()?;
        let from_weather = weather.is_some();
        match weather {
            Some(path) => inner = hpr_formats::weather::with_weather(inner, &path, time, ensemble_member).py()?,
            None if time.is_some() || ensemble_member.is_some() => {
                return Err(hpr_error("time and ensemble_member pick from a weather file, and no weather= was given"));
            }
            None => {}
        }
        // An hpr.Atmosphere's profile is flown here; a function gets its adapter below.
        let mut atmosphere_function = None;
        if let Some(atmosphere) = atmosphere {
            if from_weather {
                return Err(hpr_error(
                    "give the air once: a weather file (weather=) or an atmosphere (atmosphere=), not both",
                ));
            }
            match atmosphere.downcast::<PyAtmosphere>() {
                Ok(profile) => inner = inner.with_profile(profile.get().profile().clone()),
                Err(_) => {
                    // Checked now, so a wrong value is refused here and not at the first flight.
                    PyAtmosphereFunction::new(atmosphere, Failure::default())?;
                    atmosphere_function = Some(atmosphere);
                }
            }
        }
        if let Some(name) = wind_model {
            if wind.is_some() || wind_speed_m_s.is_some() || wind_from_deg.is_some() {
                return Err(hpr_error(
                    "give one wind: a built-in wind model (wind_model=), a wind function (wind=) or a constant wind (wind_speed_m_s=, wind_from_deg=)",
                ));
            }
            let model = built_in_wind(name, wind_parameters)?;
            return Self::from_parts(inner.with_wind_model(model), None, atmosphere_function);
        }
        if wind_parameters.is_some() {
            return Err(hpr_error("wind_parameters go with a wind_model, got no wind_model"));
        }
        match wind {
            Some(_) => {
                if wind_speed_m_s.is_some() || wind_from_deg.is_some() {
                    return Err(hpr_error(
                        "give either a wind function (wind=) or a constant wind (wind_speed_m_s=, wind_from_deg=), not both",
                    ));
                }
            }
            // A constant wind is a speed and a direction: one without the other is refused,
            // not flown with a calm or a north wind in its place.
            None => match (wind_speed_m_s, wind_from_deg) {
                (Some(speed_m_s), Some(from_deg)) => inner = inner.with_constant_wind(speed_m_s, from_deg).py()?,
                (Some(speed_m_s), None) => {
                    return Err(hpr_error(format!(
                        "a constant wind needs wind_from_deg, where it blows from, beside wind_speed_m_s={speed_m_s}, got none"
                    )))
                }
                (None, Some(from_deg)) => {
                    return Err(hpr_error(format!(
                        "a constant wind needs wind_speed_m_s beside wind_from_deg={from_deg}, got none"
                    )))
                }
                (None, None) => {}
            },
        }
        Self::from_parts(inner, wind, atmosphere_function)
    }

    /// The site's latitude, degrees north.
    #[getter]
    fn latitude_deg(&self) -> f64 {
        self.inner.site().latitude_deg
    }

    /// The site's longitude, degrees east.
    #[getter]
    fn longitude_deg(&self) -> f64 {
        self.inner.site().longitude_deg
    }

    /// The pad's height above sea level, m.
    #[getter]
    fn elevation_m(&self) -> f64 {
        self.inner.site().elevation_m
    }

    /// The gravity model's name.
    #[getter]
    fn gravity(&self) -> String {
        self.inner.gravity_name().to_owned()
    }

    /// The atmosphere in words: ``"ussa1976"``, or a weather profile's file, time, site and
    /// levels.
    #[getter]
    fn atmosphere(&self) -> String {
        self.inner.atmosphere_description().to_owned()
    }

    /// The wind in words (``"calm"``, ``"5 m/s from 270°"``, a weather profile's).
    #[getter]
    fn wind_description(&self) -> String {
        self.inner.wind_description().to_owned()
    }

    /// The air at a height above sea level (not above the site), m, from the environment's
    /// atmosphere: a dictionary of ``temperature_k`` (K), ``pressure_pa`` (Pa),
    /// ``density_kg_m3`` (kg/m³), ``speed_of_sound_m_s`` (m/s) and ``viscosity_pa_s`` (Pa·s).
    ///
    /// Args:
    ///     height_m: geometric height above sea level, m.
    #[pyo3(signature = (height_m))]
    fn air<'py>(&self, py: Python<'py>, height_m: f64) -> PyResult<Bound<'py, PyDict>> {
        hpr_api::require_finite("the height height_m", height_m, "m").py()?;
        let air = self.inner.atmosphere().air(&AtmosphereContext { height_m });
        // An atmosphere function's own exception, unchanged, rather than hpr's word for it.
        if let Some(error) = self.function_failure.as_ref().and_then(Failure::take) {
            return Err(error.1);
        }
        air_dict(py, &air.py()?)
    }

    /// Pickles (and `copy.deepcopy`) through the environment's JSON, every model with its
    /// parameters; a wind or atmosphere function is pickled beside it, as Python pickles a
    /// function (by its name: a function defined at a module's top level).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let environment = slf.get();
        let py = slf.py();
        // An adapter has no JSON: each function goes beside the standard air or a calm wind.
        let mut saved = environment.inner.clone();
        if environment.atmosphere_function.is_some() {
            saved = saved.with_atmosphere_named("ussa1976", serde_json::json!({})).py()?;
        }
        if environment.wind_function.is_some() {
            saved = saved.with_constant_wind(0.0, 0.0).py()?;
        }
        let function = |f: &Option<Arc<Py<PyAny>>>| f.as_ref().map_or_else(|| py.None(), |f| f.clone_ref(py));
        let wind = function(&environment.wind_function);
        let atmosphere = function(&environment.atmosphere_function);
        reduce_to(slf.get_type().as_any(), "_from_pickle", (saved.to_json().py()?, wind, atmosphere))
    }

    /// The environment `__reduce__` pickled, with its wind and atmosphere functions (None for
    /// none).
    #[staticmethod]
    #[pyo3(signature = (state, wind=None, atmosphere=None))]
    fn _from_pickle(
        state: &str,
        wind: Option<&Bound<'_, PyAny>>,
        atmosphere: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        Self::from_parts(Environment::from_json(state).py()?, wind, atmosphere)
    }

    fn __repr__(&self) -> String {
        let site = self.inner.site();
        format!(
            "Environment({}, {}, {}, air {}, wind {}, gravity {})",
            site.latitude_deg,
            site.longitude_deg,
            site.elevation_m,
            self.inner.atmosphere_description(),
            self.inner.wind_description(),
            self.inner.gravity_name()
        )
    }
}

/// A built-in wind from the registry by name, with its parameters as a Python dictionary
/// (turned to JSON by Python's own `json`, so the model reads exactly what a design file gives).
fn built_in_wind(name: &str, parameters: Option<&Bound<'_, PyDict>>) -> PyResult<Arc<dyn Wind>> {
    let json_text: String = match parameters {
        Some(parameters) => {
            let json = parameters.py().import("json")?;
            json.call_method1("dumps", (parameters,))?.extract()?
        }
        None => "{}".to_owned(),
    };
    let value: serde_json::Value = serde_json::from_str(&json_text)
        .map_err(|error| HprError::invalid(format!("wind_parameters must be JSON-like values, got {error}")))
        .py()?;
    match build_model(ModelKind::Wind, &hpr_models::normalise_choice(name), value).py()? {
        AnyModel::Wind(model) => Ok(model),
        other => Err(HprError::Model(format!("the registry gave a {} model for the wind `{name}`", other.kind()))).py(),
    }
}
