//! `hpr.DragTable`: a zero-lift drag coefficient against Mach number, power off and on.

use std::path::PathBuf;
use std::sync::Arc;

use hpr_api::Drag;
use hpr_models::drag::{read_drag_curve_csv, read_drag_curve_csv_any_order, DragTable};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::errors::IntoPyResult;
use crate::pickling::{read_state, reduce_to, state_json};

/// The rocket's zero-lift drag coefficient C_D0 against Mach number, as RocketPy's
/// ``power_off_drag`` and ``power_on_drag`` give it. Rows are interpolated linearly and held at
/// the end values beyond the table. Its power-on curve is flown while a motor burns, its
/// power-off curve the rest of the time. Given to a flight as ``drag_table=``, it replaces
/// hpr's own C_D0 and nothing else.
///
/// Args:
///     power_off: rows of ``(mach, cd)``, Mach strictly increasing: C_D0 with no motor burning.
///     power_on: rows of ``(mach, cd)`` while a motor burns (``power_off`` serves when None).
///     reference_diameter_m: the diameter the coefficients are on, m, when it is not the
///         rocket's reference diameter; the flight rescales them by the ratio of areas.
///
/// Raises:
///     HprError: no rows, a Mach number not above the one before, or a C_D0 negative or not
///         finite.
#[pyclass(name = "DragTable", module = "hpr", frozen)]
#[derive(Debug, Clone)]
pub struct PyDragTable {
    table: Arc<DragTable>,
}

impl PyDragTable {
    /// The table as the flight's drag model.
    pub fn model(&self) -> Arc<dyn Drag> {
        Arc::clone(&self.table) as Arc<dyn Drag>
    }
}

/// Rows of `(mach, cd)` from any sequence of pairs, or a TypeError naming the argument.
fn rows(name: &str, value: &Bound<'_, PyAny>) -> PyResult<Vec<[f64; 2]>> {
    if value.is_instance_of::<pyo3::types::PyString>() {
        return Err(PyTypeError::new_err(format!("{name} must be rows of (mach, cd), got a str")));
    }
    value.extract().map_err(|_| {
        let type_name = value.get_type().name().map(|n| n.to_string()).unwrap_or_default();
        PyTypeError::new_err(format!("{name} must be rows of (mach, cd), got a {type_name}"))
    })
}

/// The rows of a RocketPy drag CSV file.
fn csv_rows(path: &PathBuf, any_order: bool) -> PyResult<Vec<[f64; 2]>> {
    let text = hpr_formats::size_limit::read_text_file(path, hpr_formats::size_limit::InputKind::DragTable).py()?;
    let file = path.display().to_string();
    if any_order {
        read_drag_curve_csv_any_order(&text, &file).py()
    } else {
        read_drag_curve_csv(&text, &file).py()
    }
}

#[pymethods]
impl PyDragTable {
    #[new]
    #[pyo3(signature = (power_off, power_on=None, reference_diameter_m=None))]
    fn py_new(
        power_off: &Bound<'_, PyAny>,
        power_on: Option<&Bound<'_, PyAny>>,
        reference_diameter_m: Option<f64>,
    ) -> PyResult<Self> {
        let power_off = rows("power_off", power_off)?;
        let power_on = power_on.map(|rows_on| rows("power_on", rows_on)).transpose()?;
        let table = DragTable::new(power_off, power_on, reference_diameter_m).py()?;
        Ok(Self { table: Arc::new(table) })
    }

    /// Reads a table from RocketPy's two-column drag CSV files (Mach, C_D0; a header line is
    /// allowed).
    ///
    /// A file whose Mach numbers repeat or go back (some of RocketPy's examples are written
    /// so) is refused by default, naming the line, since it may be two curves pasted together;
    /// with ``any_order=True`` its rows are sorted by Mach number and the rows of one Mach
    /// number averaged into one.
    ///
    /// Args:
    ///     power_off: the path of the power-off curve's file.
    ///     power_on: the path of the power-on curve's file, if there is one.
    ///     reference_diameter_m: the diameter the coefficients are on, m, when it is not the
    ///         rocket's.
    ///     any_order: True to take the rows in any order, sorted and merged (False by
    ///         default).
    ///
    /// Raises:
    ///     HprError: a file that can't be read, a line that isn't two numbers, or, without
    ///         ``any_order``, a Mach number not above the row before (the message names the
    ///         file and line).
    #[staticmethod]
    #[pyo3(signature = (power_off, power_on=None, reference_diameter_m=None, *, any_order=false))]
    fn from_csv(
        power_off: PathBuf,
        power_on: Option<PathBuf>,
        reference_diameter_m: Option<f64>,
        any_order: bool,
    ) -> PyResult<Self> {
        let power_off = csv_rows(&power_off, any_order)?;
        let power_on = power_on.as_ref().map(|path| csv_rows(path, any_order)).transpose()?;
        let table = DragTable::new(power_off, power_on, reference_diameter_m).py()?;
        Ok(Self { table: Arc::new(table) })
    }

    /// C_D0 at a Mach number, from the power-on curve while thrusting (when there is one).
    ///
    /// Args:
    ///     mach: the Mach number, zero or more.
    ///     thrusting: True for a motor burning.
    #[pyo3(signature = (mach, thrusting=false))]
    fn cd0(&self, mach: f64, thrusting: bool) -> PyResult<f64> {
        self.table.cd0_at(mach, thrusting).py()
    }

    /// True when the table has a power-on curve of its own.
    #[getter]
    fn has_power_on(&self) -> bool {
        self.table.has_power_on()
    }

    /// The diameter the coefficients are on, m, or None for the rocket's own.
    #[getter]
    fn reference_diameter_m(&self) -> Option<f64> {
        self.table.reference_diameter_m()
    }

    /// The power-off rows, ``(mach, cd)``.
    #[getter]
    fn power_off(&self) -> Vec<(f64, f64)> {
        self.table.power_off().rows().into_iter().map(|[mach, cd]| (mach, cd)).collect()
    }

    /// The power-on rows, ``(mach, cd)``, or None.
    #[getter]
    fn power_on(&self) -> Option<Vec<(f64, f64)>> {
        self.table.power_on().map(|curve| curve.rows().into_iter().map(|[mach, cd]| (mach, cd)).collect())
    }

    /// Pickles (and `copy.deepcopy`) through the table's JSON.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        reduce_to(slf.get_type().as_any(), "_from_pickle", (state_json("a drag table", slf.get().table.as_ref())?,))
    }

    /// The table `__reduce__` pickled.
    #[staticmethod]
    fn _from_pickle(state: &str) -> PyResult<Self> {
        Ok(Self { table: Arc::new(read_state::<DragTable>("a drag table", state)?) })
    }

    fn __repr__(&self) -> String {
        format!(
            "DragTable({} power-off rows{})",
            self.table.power_off().rows().len(),
            match self.table.power_on() {
                Some(curve) => format!(", {} power-on rows", curve.rows().len()),
                None => String::new(),
            }
        )
    }
}
