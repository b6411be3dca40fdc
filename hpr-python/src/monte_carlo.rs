//! `hpr.MonteCarlo`: the rocket flown many times with its inputs scattered, as `hpr mc` flies it.

use hpr_api::HprError;
use hpr_engine::flight::FlightOptions;
use hpr_engine::monte_carlo::statistics::landings_by_body;
use hpr_engine::monte_carlo::{Dispersion, MonteCarlo, MonteCarloOptions};
use numpy::PyArray1;
use pyo3::exceptions::{PyImportError, PyKeyError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use std::path::PathBuf;

use hpr_api::Site;
use hpr_formats::{geojson, kml};
use hpr_pictures::monte_carlo_plots::{plot_monte_carlo, MonteCarloPlot};

use crate::arrays::read_only_array;
use crate::callables::Failure;
use crate::drag_table::PyDragTable;
use crate::environment::PyEnvironment;
use crate::errors::IntoPyResult;
use crate::exports::{data_frame, picture, write_text};
use crate::flight::drag_override;
use crate::json_value::serialized_to_python;
use crate::rocket::PyRocket;

/// A Monte Carlo run: the rocket flown ``runs`` times from the rail, each flight with its
/// uncertain inputs drawn afresh about their planned values, spread over the computer's cores.
/// It flies as soon as it is made. Flight ``i`` draws from its own random stream (ChaCha20 keyed
/// by ``seed``, stream ``i``), so a run is the same bit for bit on any number of threads and
/// equals ``hpr mc``'s on the same inputs.
///
/// Args:
///     rocket: the ``hpr.Rocket`` to fly.
///     environment: the ``hpr.Environment``, the site, wind and gravity.
///     rail_length_m: the launch rail's length, m.
///     runs: how many flights, 1 to 100,000 (100 by default).
///     seed: the run's seed, an integer 0 or more (0 by default).
///     inclination_deg: the rail's angle above the horizon, degrees (90 by default).
///     heading_deg: the way the rail leans, degrees clockwise from north (0 by default).
///     drag_table: an ``hpr.DragTable`` whose C_D0 replaces hpr's own.
///     drag: a drag function ``drag(mach, thrusting) -> C_D0`` instead, called from every
///         flight, one call at a time; its exception stops the run and is raised unchanged.
///     mass_sd_fraction: one standard deviation of the mass without motors, as a fraction.
///     cg_sd_m: of the centre of mass without motors along the axis, m.
///     drag_sd_fraction: of the zero-lift drag coefficient, as a fraction.
///     impulse_sd_fraction: of each motor's total impulse, as a fraction (its propellant
///         mass scales with it).
///     burn_time_sd_fraction: of each motor's burn time at the same impulse, as a fraction.
///     delay_sd_s: of each motor's ejection delay, s.
///     wind_sd_fraction: of the wind's speed at every height, as a fraction.
///     wind_from_sd_deg: of the wind's direction, degrees.
///     inclination_sd_deg: of the rail's angle above the horizon, degrees.
///     heading_sd_deg: of the rail's heading, degrees.
///     deployment_lag_sd_s: of each parachute's lag after its trigger, s.
///     ignition_delay_sd_s: of the ignition delay of each motor lit after launch (an upper
///         stage's, an air start's), s.
///     flights: ``(start, stop)`` to fly only flights ``start`` to ``stop - 1`` of the run (a
///         slice, flown elsewhere and joined with ``join``; ``hpr.dask`` flies a run so);
///         every flight by default. A slice's flights are the whole run's, bit for bit.
///     progress: show a progress bar as the flights fly (tqdm's: in a terminal or a
///         notebook, ``pip install hpr-sim[progress]``); not with ``flights``.
///
/// Raises:
///     HprError: a standard deviation negative or not finite (named), a ``runs``, ``seed``
///         or ``flights`` bound below zero or too large (named), a drag function beside a drag table, a nominal flight that can't fly, or
///         ``progress`` with ``flights``.
///     ImportError: ``progress=True`` without tqdm installed.
#[pyclass(name = "MonteCarlo", module = "hpr", frozen, mapping)]
#[derive(Debug)]
pub struct PyMonteCarlo {
    inner: MonteCarlo,
    /// The launch site, where the maps put the landings.
    site: Site,
}

#[pymethods]
impl PyMonteCarlo {
    #[new]
    #[pyo3(signature = (
        rocket, environment, rail_length_m, runs=100, seed=0, inclination_deg=90.0, heading_deg=0.0,
        drag_table=None, drag=None, mass_sd_fraction=0.0, cg_sd_m=0.0, drag_sd_fraction=0.0,
        impulse_sd_fraction=0.0, burn_time_sd_fraction=0.0, delay_sd_s=0.0, wind_sd_fraction=0.0,
        wind_from_sd_deg=0.0, inclination_sd_deg=0.0, heading_sd_deg=0.0, deployment_lag_sd_s=0.0,
        ignition_delay_sd_s=0.0, flights=None, progress=false
    ))]
    #[allow(clippy::too_many_arguments)]
    fn py_new(
        py: Python<'_>,
        rocket: PyRef<'_, PyRocket>,
        environment: PyRef<'_, PyEnvironment>,
        rail_length_m: f64,
        runs: i128,
        seed: i128,
        inclination_deg: f64,
        heading_deg: f64,
        drag_table: Option<PyRef<'_, PyDragTable>>,
        drag: Option<&Bound<'_, PyAny>>,
        mass_sd_fraction: f64,
        cg_sd_m: f64,
        drag_sd_fraction: f64,
        impulse_sd_fraction: f64,
        burn_time_sd_fraction: f64,
        delay_sd_s: f64,
        wind_sd_fraction: f64,
        wind_from_sd_deg: f64,
        inclination_sd_deg: f64,
        heading_sd_deg: f64,
        deployment_lag_sd_s: f64,
        ignition_delay_sd_s: f64,
        flights: Option<(i128, i128)>,
        progress: bool,
    ) -> PyResult<Self> {
        // Taken as Python's unbounded ints, so a value out of range is an HprError naming its
        // argument rather than pyo3's OverflowError naming none.
        let runs = whole_number("runs", runs, usize::MAX)?;
        let seed = whole_number("seed", seed, u64::MAX)?;
        hpr_engine::environment::require_direction("the rail's heading", heading_deg).py()?;
        let flights = match flights {
            Some((start, stop)) => Some((
                whole_number("flights' start", start, usize::MAX)?,
                whole_number("flights' stop", stop, usize::MAX)?,
            )),
            None => None,
        };
        let drag_failure = Failure::default();
        // The same drag as a Flight of these arguments (and `hpr mc`) flies.
        let drag_model = drag_override(&rocket, drag_table, drag, &drag_failure)?;
        let options = MonteCarloOptions {
            runs,
            seed,
            dispersion: Dispersion {
                mass_sd_fraction,
                cg_sd_m,
                drag_sd_fraction,
                impulse_sd_fraction,
                burn_time_sd_fraction,
                delay_sd_s,
                wind_sd_fraction,
                wind_from_sd_deg,
                inclination_sd_deg,
                heading_sd_deg,
                deployment_lag_sd_s,
                ignition_delay_sd_s,
            },
            flight: FlightOptions { inclination_deg, heading_deg, drag: drag_model, ..FlightOptions::default() },
        };
        let (airframe, site) = (rocket.inner(), environment.inner());
        let bar = if progress { Some(ProgressBar::new(py, runs, flights.is_some())?) } else { None };
        // The run flies without the GIL; a drag or wind function takes it for each call, and
        // so does the progress bar for each flight.
        let result = py.allow_threads(|| match (flights, &bar) {
            (None, Some(bar)) => MonteCarlo::run_with_progress(airframe, site, rail_length_m, &options, &|| bar.step()),
            (None, None) => MonteCarlo::run(airframe, site, rail_length_m, &options),
            (Some((start, stop)), _) => MonteCarlo::run_slice(airframe, site, rail_length_m, &options, start..stop),
        });
        if let Some(bar) = bar {
            bar.close(py)?;
        }
        let failures = std::iter::once(&drag_failure).chain(environment.function_failure());
        if let Some(error) = Failure::take_first(failures) {
            return Err(error);
        }
        Ok(Self { inner: result.py()?, site: environment.inner().site() })
    }

    /// How many flights the run has.
    #[getter]
    fn runs(&self) -> usize {
        self.inner.runs
    }

    /// The run's seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.inner.seed
    }

    /// How many flights flew.
    #[getter]
    fn flown(&self) -> usize {
        self.inner.flown()
    }

    /// How many failed (kept, with NaN figures and their reason).
    #[getter]
    fn failed(&self) -> usize {
        self.inner.failed()
    }

    /// The failed flights grouped by why: a list of dictionaries with ``at`` (``"inputs"`` or
    /// ``"flight"``), ``reason``, ``count`` and ``first_index`` (the first one's row).
    #[getter]
    fn failures(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.failures())
    }

    /// The flight with nothing scattered, a dictionary as ``Flight.summary`` gives it.
    #[getter]
    fn nominal(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.nominal)
    }

    /// The standard deviations given, by argument name.
    #[getter]
    fn dispersion(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.dispersion)
    }

    /// The columns' names, in the order of ``hpr mc --export``'s CSV: ``flight``, the drawn
    /// inputs (``mass_scale``, ``motor_1_impulse_scale``, ...), the outcomes (``apogee_m``,
    /// ``landing_distance_m``, ...), then ``outcome``, ``failed_at`` and ``reason``.
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.inner.columns()
    }

    /// The landing ellipses, a dictionary of ``confidence_50``, ``confidence_95`` and
    /// ``prediction_95`` (each with its ``center_east_m``, ``center_north_m``,
    /// ``semi_major_m``, ``semi_minor_m`` and ``major_axis_bearing_deg``), or None with fewer
    /// than three landings.
    #[getter]
    fn landing_ellipses(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.landing_ellipses())
    }

    /// Each body's landing ellipses in a staged run, the stack's top first: a list of
    /// dictionaries with the body's name (``body``, as its ``{body}.landing_*`` columns write it)
    /// and its ``ellipses`` (as ``landing_ellipses`` gives them, or None with fewer than three
    /// landings). Empty for a rocket of one stage, whose ellipses are ``landing_ellipses``.
    #[getter]
    fn body_landing_ellipses(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.body_landing_ellipses())
    }

    /// The landings body by body, as the landing map draws them: a list with a dictionary a
    /// body (a staged run's each body in the stack's order, any other run's ``"rocket"``), each
    /// with its ``body`` name, the ``flights`` that landed (their indices), read-only arrays of
    /// their ``east_m``, ``north_m``, ``latitude_deg`` and ``longitude_deg``, and its
    /// ``sigma_ellipses``: the 1, 2 and 3 standard-deviation ellipses (each a dictionary as in
    /// ``landing_ellipses``, with the ``probability`` a bivariate normal puts inside), or None
    /// with fewer than three landings. Failed flights, which did not land, are left out.
    fn landings_by_body<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        landings_by_body(&self.inner)
            .into_iter()
            .map(|body| {
                let dict = PyDict::new(py);
                dict.set_item("body", &body.body)?;
                dict.set_item("flights", body.flights)?;
                dict.set_item("east_m", read_only_array(py, body.east_m)?)?;
                dict.set_item("north_m", read_only_array(py, body.north_m)?)?;
                dict.set_item("latitude_deg", read_only_array(py, body.latitude_deg)?)?;
                dict.set_item("longitude_deg", read_only_array(py, body.longitude_deg)?)?;
                dict.set_item("sigma_ellipses", serialized_to_python(py, &body.sigma_ellipses)?)?;
                Ok(dict)
            })
            .collect()
    }

    /// The apogee's spread: ``count``, ``mean``, ``sd`` and the ``p05``, ``p50`` and ``p95``
    /// points, m, over the flights that flew.
    #[getter]
    fn apogee_spread(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.apogee_spread())
    }

    /// The landing distance's spread, as ``apogee_spread``, m.
    #[getter]
    fn landing_distance_spread(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.landing_distance_spread())
    }

    /// Each scattered input's effect on the apogee, top speed, rail exit speed and landing
    /// (east, north, distance), as ``hpr mc --sensitivity`` prints it: a dictionary with
    /// ``flights`` (those that flew and went in), ``inputs`` (the scattered inputs' names) and
    /// ``outcomes``, a list with one dictionary an outcome (``outcome``, ``mean``, ``sd``,
    /// ``unexplained_share`` and ``inputs``, largest share first, each with its ``input``,
    /// least-squares ``coefficient`` (the outcome's change per unit of the input),
    /// ``standard_error``, ``ci95`` (half its 95% interval), ``input_sd``,
    /// ``effect_of_one_sd`` and ``variance_share``, 0 to 1). ``outcomes`` is empty when fewer
    /// flights flew than the inputs scattered + 2.
    fn sensitivity(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.sensitivity())
    }

    /// The flights this run holds, with its seed, size, deviations and columns, as text that
    /// ``join`` reads back bit for bit (every number as its IEEE-754 bits): how a slice flown
    /// in another process comes back.
    fn flights_json(&self) -> String {
        self.inner.flights_json()
    }

    /// This run joined with the flights of ``slices`` (each a slice's ``flights_json()``, of
    /// the same rocket, seed, runs and deviations): the whole run, in index order, the same
    /// bit for bit as flown on one machine. Raises ``HprError`` for a slice of another run or
    /// a flight missing or twice.
    fn join(&self, slices: Vec<String>) -> PyResult<Self> {
        Ok(Self { inner: self.inner.join_flights_json(&slices).py()?, site: self.site })
    }

    /// One of the run's pictures as SVG text, also written to ``path`` when given:
    /// ``"landing"`` (the landings with their 1, 2 and 3 sigma ellipses, a scale bar and a
    /// north arrow) or ``"apogee"`` (the apogee's histogram).
    ///
    /// Args:
    ///     kind: which picture (``"landing"`` by default).
    ///     path: a file to write it to (SVG; with matplotlib, any format ``savefig`` knows).
    ///     backend: ``"svg"`` (the default) returns hpr's own SVG text; ``"matplotlib"`` draws
    ///         the same picture with matplotlib (``pip install hpr-sim[plot]``) and returns its
    ///         ``Figure`` (``hpr.plotting.monte_carlo_figure``).
    ///
    /// Raises:
    ///     HprError: an unknown kind or backend.
    ///     ImportError: ``backend="matplotlib"`` without matplotlib installed.
    #[pyo3(signature = (kind="landing", path=None, backend="svg"))]
    fn plot(slf: &Bound<'_, Self>, kind: &str, path: Option<PathBuf>, backend: &str) -> PyResult<PyObject> {
        let parsed: MonteCarloPlot = kind.parse().py()?;
        picture(slf.as_any(), backend, path, ("monte_carlo_figure", parsed.name()), || {
            plot_monte_carlo(&slf.get().inner, parsed)
        })
    }

    /// Writes the landings and their 1, 2 and 3 sigma ellipses as KML, for Google Earth.
    ///
    /// Args:
    ///     path: the ``.kml`` file to write.
    ///     name: the document's name (``"hpr Monte Carlo"`` by default).
    #[pyo3(signature = (path, name=None))]
    fn to_kml(&self, path: PathBuf, name: Option<&str>) -> PyResult<()> {
        write_text(path, &kml::monte_carlo_kml(&self.inner, &self.site, name.unwrap_or("hpr Monte Carlo")))
    }

    /// Writes the landings as GeoJSON Points and their 1, 2 and 3 sigma ellipses as Polygons.
    ///
    /// Args:
    ///     path: the ``.geojson`` file to write.
    #[pyo3(signature = (path))]
    fn to_geojson(&self, path: PathBuf) -> PyResult<()> {
        write_text(path, &geojson::monte_carlo_geojson(&self.inner, &self.site).py()?)
    }

    /// The run as a pandas DataFrame, a column each, in the order of ``columns``; needs pandas.
    fn to_pandas<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        let run = slf.get();
        let columns = run
            .inner
            .columns()
            .into_iter()
            .map(|name| Ok((name.clone(), Self::__getitem__(run, slf.py(), &name)?)))
            .collect::<PyResult<Vec<_>>>()?;
        data_frame(slf.py(), columns)
    }

    /// The run as the CSV text ``hpr mc --export`` writes.
    fn to_csv(&self) -> String {
        self.inner.to_csv()
    }

    fn __len__(&self) -> usize {
        self.inner.runs
    }

    /// One column, one value a flight: a read-only float64 array, or for ``outcome``,
    /// ``failed_at`` and ``reason`` an array of strings.
    fn __getitem__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        if let Some(values) = self.inner.column(name) {
            let array: Bound<'py, PyArray1<f64>> = read_only_array(py, values)?;
            return Ok(array.into_any());
        }
        if let Some(texts) = self.inner.text_column(name) {
            let numpy = py.import("numpy")?;
            let array = numpy.call_method1("array", (texts,))?;
            array.call_method1("setflags", (false,))?;
            return Ok(array);
        }
        Err(PyKeyError::new_err(format!(
            "a run has no column `{name}`; its columns are: {}",
            self.inner.columns().join(", ")
        )))
    }

    fn __repr__(&self) -> String {
        format!(
            "MonteCarlo(runs={}, seed={}, flown={}, failed={})",
            self.inner.runs,
            self.inner.seed,
            self.inner.flown(),
            self.inner.failed()
        )
    }
}

/// A tqdm bar over a run's flights (`tqdm.auto`: a widget in a notebook, text in a terminal).
#[derive(Debug)]
struct ProgressBar {
    bar: Py<PyAny>,
}

impl ProgressBar {
    fn new(py: Python<'_>, runs: usize, slice: bool) -> PyResult<Self> {
        if slice {
            return Err(HprError::invalid("progress=True shows a whole run's flights; a slice (flights=) has none"))
                .py();
        }
        let tqdm = py
            .import("tqdm.auto")
            .map_err(|_| PyImportError::new_err("progress=True needs tqdm: pip install tqdm (or hpr-sim[progress])"))?;
        let keywords = PyDict::new(py);
        keywords.set_item("total", runs)?;
        keywords.set_item("unit", "flight")?;
        keywords.set_item("desc", "hpr.MonteCarlo")?;
        Ok(Self { bar: tqdm.getattr("tqdm")?.call((), Some(&keywords))?.unbind() })
    }

    /// One more flight flown (from any thread; takes the GIL). A bar that fails to draw does
    /// not stop the run.
    fn step(&self) {
        Python::with_gil(|py| {
            let _ = self.bar.call_method1(py, "update", (1,));
        });
    }

    fn close(self, py: Python<'_>) -> PyResult<()> {
        self.bar.call_method0(py, "close").map(|_| ())
    }
}

/// `value` as a whole number type whose largest value is `max`, or an HprError naming `what`
/// with the range expected.
fn whole_number<T: TryFrom<i128> + std::fmt::Display>(what: &str, value: i128, max: T) -> PyResult<T> {
    T::try_from(value)
        .map_err(|_| crate::errors::hpr_error(format!("{what} must be a whole number from 0 to {max}, got {value}")))
}
