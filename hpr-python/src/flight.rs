//! `hpr.Flight`: a rocket flown from a rail, with its metrics, events and recording.

use std::sync::Arc;

use hpr_api::Drag;
use hpr_api::HprError;
use hpr_engine::flight::{DescentModel, Flight, FlightOptions, JetDamping, MomentReference, RailExit, COLUMNS};
use hpr_formats::flight_log::compare;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

use std::path::PathBuf;

use hpr_formats::geodetic_track::flight_track;
use hpr_formats::{geojson, kml};
use hpr_pictures::flight_plots::{plot_flight, FlightPlot};

use crate::arrays::read_only_array;
use crate::callables::{Failure, PyDrag};
use crate::drag_table::PyDragTable;
use crate::environment::PyEnvironment;
use crate::errors::{hpr_error, IntoPyResult};
use crate::exports::{data_frame, picture, write_text};
use crate::flight_log::{comparison_dict, PyFlightLog};
use crate::json_value::serialized_to_python;
use crate::pickling::reduce_to;
use crate::rocket::PyRocket;

/// A flight: the rocket flown from a rail at the environment's site, as soon as it is made,
/// through the rail phase, free flight, descent under its parachutes and the ground hit.
///
/// Args:
///     rocket: the ``hpr.Rocket`` to fly.
///     environment: the ``hpr.Environment``, the site, wind and gravity.
///     rail_length_m: the launch rail's length, m.
///     inclination_deg: the rail's angle above the horizon, degrees (90, vertical, by default).
///     heading_deg: the way the rail leans, degrees clockwise from north (0 by default).
///     interval_s: a recording row every ``interval_s`` seconds (at least 0.001) instead of
///         at every step of the integrator; there is a row at every event either way.
///     drag_table: an ``hpr.DragTable`` whose C_D0 replaces hpr's own (and a design file's
///         drag, when the rocket's file set one).
///     drag: a drag function ``drag(mach, thrusting) -> C_D0`` instead: the whole rocket's
///         zero-lift drag coefficient on its reference area, ``thrusting`` true while a motor
///         burns. Its exception stops the flight and is raised unchanged.
///     rail_exit: which rail guide ends the rail phase as it clears the rail's end:
///         ``"aft_guide"`` (the default, the physical exit) or ``"forward_guide"`` (RocketPy's
///         ``effective_1rl``, for comparisons with RocketPy).
///     equations: the rotational equations: ``"hpr"`` (the default: moments about the centre
///         of mass, the full jet damping) or ``"rocketpy_1_13"``, as RocketPy 1.13 flies them
///         (its moments about the centre of mass mirrored through the dry centre of mass,
///         RocketPy-Team/RocketPy#1186, and its quarter-strength jet damping), for comparisons
///         with RocketPy only.
///     descent: how the descent under open canopies is flown: ``"terminal"`` (the default: at
///         the terminal velocity once the canopies hold the rocket there, under half the
///         descent's steps, its landing within 0.5% of the drift of the integrated
///         one's; the book's Recovery chapter) or ``"integrated"`` (the canopies' drag and
///         gravity integrated as they are).
///
/// Raises:
///     HprError: a value out of range, a drag function that can't be called or is given
///         beside ``drag_table``, a drag function's answer negative or not finite, a wind
///         function's answer not finite, or a flight the integrator can't finish.
///     TypeError: a drag or wind function's answer of the wrong type.
#[pyclass(name = "Flight", module = "hpr", frozen)]
#[derive(Debug)]
pub struct PyFlight {
    inner: Flight,
}

#[pymethods]
impl PyFlight {
    #[new]
    #[pyo3(signature = (rocket, environment, rail_length_m, inclination_deg=90.0, heading_deg=0.0, interval_s=None, drag_table=None, drag=None, *, rail_exit="aft_guide", equations="hpr", descent="terminal"))]
    #[allow(clippy::too_many_arguments)]
    fn py_new(
        py: Python<'_>,
        rocket: PyRef<'_, PyRocket>,
        environment: PyRef<'_, PyEnvironment>,
        rail_length_m: f64,
        inclination_deg: f64,
        heading_deg: f64,
        interval_s: Option<f64>,
        drag_table: Option<PyRef<'_, PyDragTable>>,
        drag: Option<&Bound<'_, PyAny>>,
        rail_exit: &str,
        equations: &str,
        descent: &str,
    ) -> PyResult<Self> {
        // Checked where it enters, as `hpr sim` checks its flag: a flight takes any finite
        // heading, since a Monte Carlo draw round a heading near north may pass 360.
        hpr_engine::environment::require_direction("the rail's heading", heading_deg).py()?;
        let drag_failure = Failure::default();
        let drag_model = drag_override(&rocket, drag_table, drag, &drag_failure)?;
        let (moment_reference, jet_damping) = rotational_equations(equations)?;
        let options = FlightOptions {
            inclination_deg,
            heading_deg,
            interval_s,
            drag: drag_model,
            rail_exit: rail_exit_named(rail_exit)?,
            moment_reference,
            jet_damping,
            descent: descent_named(descent)?,
            ..FlightOptions::default()
        };
        let airframe = rocket.inner();
        let (site, wind_failure) = environment.for_one_flight(py)?;
        // The flight runs without the GIL; a drag or wind function takes it for each call.
        let result = py.allow_threads(|| Flight::new(airframe, &site, rail_length_m, options));
        let failures = std::iter::once(&drag_failure).chain(wind_failure.as_ref());
        if let Some(error) = Failure::take_first(failures) {
            return Err(error);
        }
        Ok(Self { inner: result.py()? })
    }

    /// The flight against a flight log, both timed from where each first passes 10 m, over the
    /// log's ascent.
    ///
    /// Args:
    ///     log: the ``hpr.FlightLog``.
    ///
    /// Returns:
    ///     A dictionary: ``apogee_error_m`` (the flight's apogee less the log's, m),
    ///     ``apogee_error_fraction`` (the same over the log's), ``time_offset_s`` (the log's time
    ///     at the flight's ignition, s), ``log_apogee_time_s`` (the log's time from that
    ///     ignition to its apogee, s), ``altitude_rms_m`` (root mean square of the flight's
    ///     altitude less the log's, m) and ``samples`` (the log samples compared).
    ///
    /// Raises:
    ///     HprError: the log or the flight never passes 10 m.
    fn compare<'py>(&self, py: Python<'py>, log: PyRef<'_, PyFlightLog>) -> PyResult<Bound<'py, PyDict>> {
        comparison_dict(py, &compare(log.inner(), &self.inner).py()?)
    }

    /// The highest height of the centre of mass above the pad, m.
    #[getter]
    fn apogee_m(&self) -> f64 {
        self.inner.apogee_m()
    }

    /// When the apogee was reached, s since ignition.
    #[getter]
    fn apogee_time_s(&self) -> f64 {
        self.inner.apogee_time_s()
    }

    /// The highest speed over the ground, m/s.
    #[getter]
    fn max_speed_m_s(&self) -> f64 {
        self.inner.max_speed_m_s()
    }

    /// The highest Mach number.
    #[getter]
    fn max_mach(&self) -> f64 {
        self.inner.max_mach()
    }

    /// The speed as the rail guide clears the rail, m/s.
    #[getter]
    fn rail_exit_speed_m_s(&self) -> f64 {
        self.inner.rail_exit_speed_m_s()
    }

    /// The landing, a dictionary: ``time_s`` (s), ``latitude_deg``, ``longitude_deg``,
    /// ``east_m`` and ``north_m`` of the pad (m), ``distance_m`` from it (m),
    /// ``ground_hit_speed_m_s`` (over the ground, drift included, m/s), ``descent_rate_m_s``
    /// (m/s down) and ``body`` (which separated body landed; None for one that didn't come
    /// apart).
    #[getter]
    fn landing(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, self.inner.landing())
    }

    /// Every metric of the flight, a dictionary (See Flight metrics); a metric that doesn't
    /// apply, such as a burnout the flight never reached, is None.
    #[getter]
    fn summary(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, self.inner.summary())
    }

    /// What happened, in order: a list of dictionaries, each with its ``kind`` (``"liftoff"``,
    /// ``"rail_exit"``, ``"burnout"``, ``"ignition"``, ``"separation"``, ``"apogee"``,
    /// ``"tumble"`` (a dropped stage's), ``"trigger"``, ``"deployment"``, ``"ground_hit"``),
    /// ``index`` (the parachute, motor or stage it is about, or None),
    /// ``time_s`` (s) and ``sample``, the flight's state then (the recording's columns).
    #[getter]
    fn events(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.events())
    }

    /// Where the flight went past what hpr's numbers have been checked for, or was unstable
    /// under power: a list of dictionaries with ``flag``, ``value``, ``time_s``,
    /// ``height_above_ground_m`` and ``message``; empty for a flight that raises none.
    #[getter]
    fn envelope_flags(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.envelope_flags())
    }

    /// The known errors in hpr's drag or stability this flight meets (the book's Known issues
    /// chapter): a list of dictionaries with ``issue`` (its number there), ``kind``
    /// (``"drag"`` or ``"stability"``), ``url`` (its entry), ``max_mach`` (the flight's highest
    /// Mach number) and ``time_s`` (when, s), ``parts`` (the names of the parts whose shape meets
    /// it) and ``message`` (which way hpr's numbers lean, by how much, and where that was
    /// measured); empty for a flight that meets none. A drag issue is met only by a flight of
    /// hpr's own drag: a ``drag_table`` or ``drag`` function replaces it.
    #[getter]
    fn issue_warnings(&self, py: Python<'_>) -> PyResult<PyObject> {
        serialized_to_python(py, &self.inner.issue_warnings())
    }

    /// What the flight says about itself, such as a rocket that fell without a parachute.
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.inner.notes().to_vec()
    }

    /// The recording's column names, in order; each name ends in its unit (``time_s``,
    /// ``height_above_ground_m``; a pure number such as ``mach`` has none).
    #[getter]
    fn columns(&self) -> Vec<&'static str> {
        COLUMNS.iter().map(|column| column.name).collect()
    }

    /// Each column's unit and meaning: a list of ``(name, unit, description)``, in order.
    #[getter]
    fn column_units(&self) -> Vec<(&'static str, &'static str, &'static str)> {
        COLUMNS.iter().map(|column| (column.name, column.unit, column.description)).collect()
    }

    /// Each body of a staged flight, the stack's top (this flight's own record) first, then each
    /// stage in the order it dropped away: a list of dictionaries with its ``name``,
    /// ``separation_time_s`` (None for the top), ``summary`` (its landing names the body),
    /// ``events``, ``envelope_flags``, ``notes`` and ``series`` (each column's read-only array,
    /// from the pad). Empty for a rocket of one stage.
    #[getter]
    fn bodies<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        let mut out = Vec::new();
        for body in self.inner.bodies() {
            let dict = PyDict::new(py);
            dict.set_item("name", &body.name)?;
            dict.set_item("separation_time_s", body.separation_time_s)?;
            dict.set_item("summary", serialized_to_python(py, &body.summary)?)?;
            dict.set_item("landing", serialized_to_python(py, &body.summary.landing)?)?;
            dict.set_item("events", serialized_to_python(py, &body.events)?)?;
            dict.set_item("envelope_flags", serialized_to_python(py, &body.envelope_flags)?)?;
            dict.set_item("notes", body.notes.clone())?;
            let series = PyDict::new(py);
            for (index, column) in COLUMNS.iter().enumerate() {
                series.set_item(column.name, read_only_array(py, body.recording.column_values(index))?)?;
            }
            dict.set_item("series", series)?;
            out.push(dict);
        }
        Ok(out)
    }

    /// The whole recording: a dictionary from each column's name to its read-only array.
    #[getter]
    fn series<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        for (index, column) in COLUMNS.iter().enumerate() {
            dict.set_item(column.name, read_only_array(py, self.inner.recording().column_values(index))?)?;
        }
        Ok(dict)
    }

    /// One column of the recording as a read-only float64 NumPy array, one value a row.
    fn __getitem__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyArray1<f64>>> {
        read_only_array(py, self.inner.column(name).py()?)
    }

    /// How many rows the recording has.
    fn __len__(&self) -> usize {
        self.inner.recording().len()
    }

    /// The whole record as JSON text: the settings, summary, events, flags, notes and the
    /// recording, with the hpr version that flew it.
    fn to_json(&self) -> PyResult<String> {
        self.inner.to_json().py()
    }

    /// One of the flight's plots as SVG text, also written to ``path`` when given:
    /// ``"altitude_speed"`` (height and speed against time), ``"trajectory"`` (plan and two
    /// elevations), ``"stability"`` (static margin, angle of attack and Mach number against
    /// time) or ``"drag"`` (the axial drag coefficient against Mach number, launch to apogee);
    /// the events are marked on the plots against time.
    ///
    /// Args:
    ///     kind: which plot (``"altitude_speed"`` by default).
    ///     path: a file to write it to (SVG; with matplotlib, any format ``savefig`` knows).
    ///     backend: ``"svg"`` (the default) returns hpr's own SVG text; ``"matplotlib"``
    ///         draws the same plot with matplotlib (``pip install hpr-sim[plot]``) and returns
    ///         its ``Figure`` (``hpr.plotting.flight_figure``).
    ///
    /// Raises:
    ///     HprError: an unknown kind or backend, with the choices named.
    ///     ImportError: ``backend="matplotlib"`` without matplotlib installed.
    #[pyo3(signature = (kind="altitude_speed", path=None, backend="svg"))]
    fn plot(slf: &Bound<'_, Self>, kind: &str, path: Option<PathBuf>, backend: &str) -> PyResult<PyObject> {
        let parsed: FlightPlot = kind.parse().py()?;
        picture(slf.as_any(), backend, path, ("flight_figure", parsed.name()), || plot_flight(&slf.get().inner, parsed))
    }

    /// Writes the flight's path (longitude, latitude, altitude above sea level) and its events
    /// as KML, for Google Earth.
    ///
    /// Args:
    ///     path: the ``.kml`` file to write.
    ///     name: the document's name (``"hpr flight"`` by default).
    #[pyo3(signature = (path, name=None))]
    fn to_kml(&self, path: PathBuf, name: Option<&str>) -> PyResult<()> {
        write_text(path, &kml::flight_kml(&self.inner, name.unwrap_or("hpr flight")))
    }

    /// Writes the flight's path as a GeoJSON LineString and its events as Points.
    ///
    /// Args:
    ///     path: the ``.geojson`` file to write.
    #[pyo3(signature = (path))]
    fn to_geojson(&self, path: PathBuf) -> PyResult<()> {
        write_text(path, &geojson::flight_geojson(&self.inner).py()?)
    }

    /// The path on the WGS 84 ellipsoid, a point a recorded row: a dictionary of read-only
    /// arrays ``latitude_deg``, ``longitude_deg`` and ``altitude_m`` (above sea level, m), the
    /// points ``to_kml`` and ``to_geojson`` write.
    fn geodetic_track<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let track = flight_track(&self.inner);
        let dict = PyDict::new(py);
        dict.set_item("latitude_deg", read_only_array(py, track.iter().map(|p| p.latitude_deg).collect())?)?;
        dict.set_item("longitude_deg", read_only_array(py, track.iter().map(|p| p.longitude_deg).collect())?)?;
        dict.set_item("altitude_m", read_only_array(py, track.iter().map(|p| p.altitude_m).collect())?)?;
        Ok(dict)
    }

    /// The recording as a pandas DataFrame, a column each (named with its unit, as
    /// ``columns``); a staged flight's every body's rows, the stack's top first, with a first
    /// column ``body`` naming whose row it is. Needs pandas.
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mut columns = Vec::new();
        if let Some(names) = self.inner.recorded_row_bodies() {
            columns.push(("body".to_owned(), PyList::new(py, names)?.into_any()));
        }
        for (i, column) in COLUMNS.iter().enumerate() {
            columns.push((column.name.to_owned(), read_only_array(py, self.inner.recorded_column(i))?.into_any()));
        }
        data_frame(py, columns)
    }

    /// A flight read back from ``to_json()``'s text, every number as it was (a value that is
    /// not finite, written as null, comes back as NaN).
    ///
    /// Args:
    ///     text: the JSON text ``to_json()`` wrote.
    ///
    /// Raises:
    ///     HprError: text that is not a flight's record, saying what is missing or wrong.
    #[staticmethod]
    #[pyo3(signature = (text))]
    fn from_json(text: &str) -> PyResult<Self> {
        Ok(Self { inner: Flight::from_json(text).py()? })
    }

    /// Pickles (and `copy.deepcopy`) through the flight's JSON record.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        reduce_to(slf.get_type().as_any(), "from_json", (slf.get().inner.to_json().py()?,))
    }

    fn __repr__(&self) -> String {
        format!("Flight(apogee_m={:.1}, {} rows)", self.inner.apogee_m(), self.inner.recording().len())
    }
}

/// The rail exit named `name` (any case, a space or hyphen for `_`).
fn rail_exit_named(name: &str) -> PyResult<RailExit> {
    match hpr_models::normalise_choice(name).as_str() {
        "aft_guide" => Ok(RailExit::AftGuide),
        "forward_guide" => Ok(RailExit::ForwardGuide),
        _ => Err(HprError::invalid(format!("rail_exit must be one of aft_guide, forward_guide, got `{name}`"))).py(),
    }
}

/// The descent under canopy named `name`.
fn descent_named(name: &str) -> PyResult<DescentModel> {
    match hpr_models::normalise_choice(name).as_str() {
        "terminal" => Ok(DescentModel::Terminal),
        "integrated" => Ok(DescentModel::Integrated),
        _ => Err(HprError::invalid(format!("descent must be one of terminal, integrated, got `{name}`"))).py(),
    }
}

/// The moment reference and jet damping of the rotational equations named `name`.
fn rotational_equations(name: &str) -> PyResult<(MomentReference, JetDamping)> {
    match hpr_models::normalise_choice(name).as_str() {
        "hpr" => Ok((MomentReference::CentreOfMass, JetDamping::Full)),
        "rocketpy_1_13" => Ok((MomentReference::RocketPy113, JetDamping::RocketPy)),
        _ => Err(HprError::invalid(format!("equations must be one of hpr, rocketpy_1_13, got `{name}`"))).py(),
    }
}

/// The drag that replaces hpr's own C_D0 in a flight or a Monte Carlo run: a drag table, a drag
/// function (whose exception `failure` keeps), or else a design file's own drag (a C_D override
/// or a table it carries), as `hpr sim` and `hpr mc` fly it.
pub fn drag_override(
    rocket: &PyRocket,
    drag_table: Option<PyRef<'_, PyDragTable>>,
    drag: Option<&Bound<'_, PyAny>>,
    failure: &Failure,
) -> PyResult<Option<Arc<dyn Drag>>> {
    Ok(match (drag_table, drag) {
        (Some(_), Some(_)) => {
            return Err(hpr_error("give either a drag function (drag=) or a drag table (drag_table=), not both"))
        }
        (Some(table), None) => Some(table.model()),
        (None, Some(function)) => Some(Arc::new(PyDrag::new(function, failure.clone())?)),
        (None, None) => rocket.file_drag(),
    })
}
