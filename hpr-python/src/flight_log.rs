//! `hpr.FlightLog` and `hpr.fit_drag`: an altimeter's log read as altitude against time, a flight
//! compared with it, and the drag scale that makes a flight match it (`hpr_formats::flight_log`,
//! as `hpr compare DESIGN LOG --fit` uses it).

use std::path::PathBuf;

use hpr_engine::flight::FlightOptions;
use hpr_formats::flight_log::{fit_drag as fit_drag_to_log, FlightLog, LogColumns, LogComparison};
use hpr_formats::mach_drag_fit::fit_drag_mach;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::read_only_array;
use crate::callables::Failure;
use crate::drag_table::PyDragTable;
use crate::environment::PyEnvironment;
use crate::errors::IntoPyResult;
use crate::flight::drag_override;
use crate::rocket::PyRocket;

/// A flight log: an altimeter's or flight computer's CSV export (Raven, TeleMetrum, RRC3, CATS
/// and spreadsheet exports) read as altitude above the pad against time. Made by
/// ``FlightLog.from_csv``; rows whose cells are not numbers are skipped, and a sample whose
/// altitude jumps faster than 1000 m/s from the one before is an instrument's glitch, dropped.
#[pyclass(name = "FlightLog", module = "hpr", frozen)]
#[derive(Debug)]
pub struct PyFlightLog {
    inner: FlightLog,
    path: PathBuf,
}

impl PyFlightLog {
    /// The log read.
    pub fn inner(&self) -> &FlightLog {
        &self.inner
    }
}

#[pymethods]
impl PyFlightLog {
    /// Reads a log's CSV file.
    ///
    /// Args:
    ///     path: the file; its first line names the columns (spaces and a leading ``#`` trimmed).
    ///     time_column: the time column's header, s.
    ///     altitude_column: the header of the altitude above the pad (the first column of
    ///         that name).
    ///     altitude_unit: ``"m"`` (the default) or ``"ft"``.
    ///
    /// Raises:
    ///     HprError: the file can't be read, a column is missing, the unit is neither, or
    ///         fewer than two rows hold numbers.
    #[staticmethod]
    #[pyo3(signature = (path, time_column="time", altitude_column="altitude", altitude_unit="m"))]
    fn from_csv(path: PathBuf, time_column: &str, altitude_column: &str, altitude_unit: &str) -> PyResult<Self> {
        let columns = LogColumns {
            time: time_column.into(),
            altitude: altitude_column.into(),
            altitude_unit: altitude_unit.into(),
        };
        Ok(Self { inner: FlightLog::from_csv(&path, &columns).py()?, path })
    }

    /// The samples' times, s, as in the file.
    #[getter]
    fn times_s<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        read_only_array(py, self.inner.samples.iter().map(|s| s[0]).collect())
    }

    /// The samples' altitudes above the pad, m.
    #[getter]
    fn altitudes_m<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        read_only_array(py, self.inner.samples.iter().map(|s| s[1]).collect())
    }

    /// The highest altitude in the log, m.
    #[getter]
    fn apogee_m(&self) -> f64 {
        self.inner.apogee()[1]
    }

    /// When the log reached it, s in the log's time.
    #[getter]
    fn apogee_time_s(&self) -> f64 {
        self.inner.apogee()[0]
    }

    /// Samples dropped as glitches.
    #[getter]
    fn glitches(&self) -> usize {
        self.inner.glitches
    }

    fn __len__(&self) -> usize {
        self.inner.samples.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "FlightLog({:?}, {} samples, apogee {:.1} m at {:.2} s)",
            self.path.display().to_string(),
            self.inner.samples.len(),
            self.apogee_m(),
            self.apogee_time_s()
        )
    }
}

/// A comparison as Python's dictionary.
pub fn comparison_dict<'py>(py: Python<'py>, c: &LogComparison) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("apogee_error_m", c.apogee_error_m)?;
    d.set_item("apogee_error_fraction", c.apogee_error_fraction)?;
    d.set_item("time_offset_s", c.time_offset_s)?;
    d.set_item("log_apogee_time_s", c.log_apogee_time_s)?;
    d.set_item("altitude_rms_m", c.altitude_rms_m)?;
    d.set_item("samples", c.samples)?;
    Ok(d)
}

/// The factor on the drag that makes the flight's altitude nearest a log's: golden-section
/// search on the altitude RMS over the log's ascent, the factor between 0.2 and 5, to 0.1%; or
/// with ``mach=True`` a factor that changes with the Mach number, ``scale + slope_per_mach ×
/// (Mach − reference_mach)``, found by least squares on the altitude residuals
/// (Levenberg-Marquardt), ``reference_mach`` the mean Mach number of the ascent compared.
///
/// Args:
///     rocket: the ``hpr.Rocket`` flown.
///     environment: the ``hpr.Environment`` it flew in.
///     log: the ``hpr.FlightLog`` to match.
///     rail_length_m: the launch rail's length, m.
///     inclination_deg: the rail's angle above the horizon, degrees (90 by default).
///     heading_deg: the way the rail leans, degrees clockwise from north (0 by default).
///     drag_table: an ``hpr.DragTable`` to scale instead of hpr's own drag.
///     mach: True to fit a factor that changes with the Mach number as well.
///
/// Returns:
///     A dictionary: ``scale`` (the factor on C_D0; with ``mach``, at ``reference_mach``),
///     ``scale_sd`` (its standard uncertainty, with the residuals taken as independent: a
///     lower bound, as a log's errors are correlated in time), ``flights`` (how many were
///     flown to find it) and ``comparison`` (``Flight.compare``'s dictionary at that factor);
///     with ``mach`` also ``reference_mach``, ``slope_per_mach`` and ``slope_sd``, the two's
///     ``correlation``, and ``mach_range``, the fitted flight's lowest and highest Mach number
///     on the ascent, where the correction is measured.
///
/// Raises:
///     HprError: a flight that can't be flown, or a log or flight that never passes 10 m.
#[pyfunction]
#[pyo3(signature = (rocket, environment, log, rail_length_m, inclination_deg=90.0, heading_deg=0.0, drag_table=None, *, mach=false))]
#[allow(clippy::too_many_arguments)]
pub fn fit_drag<'py>(
    py: Python<'py>,
    rocket: PyRef<'_, PyRocket>,
    environment: PyRef<'_, PyEnvironment>,
    log: PyRef<'_, PyFlightLog>,
    rail_length_m: f64,
    inclination_deg: f64,
    heading_deg: f64,
    drag_table: Option<PyRef<'_, PyDragTable>>,
    mach: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let failure = Failure::default();
    let drag = drag_override(&rocket, drag_table, None, &failure)?;
    let options = FlightOptions { inclination_deg, heading_deg, drag, ..FlightOptions::default() };
    let (site, wind_failure) = environment.for_one_flight(py)?;
    let (airframe, log) = (rocket.inner(), log.inner());
    let d = PyDict::new(py);
    if mach {
        let result = py.allow_threads(|| fit_drag_mach(airframe, &site, rail_length_m, &options, log));
        if let Some(error) = Failure::take_first(std::iter::once(&failure).chain(wind_failure.as_ref())) {
            return Err(error);
        }
        let fit = result.py()?;
        d.set_item("reference_mach", fit.reference_mach)?;
        d.set_item("scale", fit.scale)?;
        d.set_item("scale_sd", fit.scale_sd)?;
        d.set_item("slope_per_mach", fit.slope_per_mach)?;
        d.set_item("slope_sd", fit.slope_sd)?;
        d.set_item("correlation", fit.correlation)?;
        d.set_item("mach_range", (fit.mach_range[0], fit.mach_range[1]))?;
        d.set_item("flights", fit.flights)?;
        d.set_item("comparison", comparison_dict(py, &fit.comparison)?)?;
        return Ok(d);
    }
    let result = py.allow_threads(|| fit_drag_to_log(airframe, &site, rail_length_m, &options, log));
    if let Some(error) = Failure::take_first(std::iter::once(&failure).chain(wind_failure.as_ref())) {
        return Err(error);
    }
    let fit = result.py()?;
    d.set_item("scale", fit.scale)?;
    d.set_item("scale_sd", fit.scale_sd)?;
    d.set_item("flights", fit.flights)?;
    d.set_item("comparison", comparison_dict(py, &fit.comparison)?)?;
    Ok(d)
}
