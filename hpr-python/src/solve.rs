//! `hpr.solve`: the ballast or design dimension that puts the nominal flight on a target, as
//! `hpr solve` finds it.

use hpr_engine::flight::FlightOptions;
use hpr_engine::solve::{default_bracket, default_tolerance, solve as solve_for, SolveOptions, Vary};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::callables::Failure;
use crate::drag_table::PyDragTable;
use crate::environment::PyEnvironment;
use crate::errors::IntoPyResult;
use crate::flight::drag_override;
use crate::json_value::serialized_to_python;
use crate::rocket::PyRocket;

/// Finds the ballast or design dimension that puts the nominal flight's ``target`` on
/// ``value``, by Brent's bracketed root finder: both ends of ``bracket`` are flown first, and if
/// the target does not lie between what they give, ``HprError`` says what each end gave.
///
/// Args:
///     rocket: the ``hpr.Rocket``.
///     environment: the ``hpr.Environment``.
///     rail_length_m: the launch rail's length, m.
///     value: what the target should be, in its unit (keyword only, as every argument after
///         the rail's length).
///     target: the outcome, by its ``MonteCarlo`` column name: ``"apogee_m"``,
///         ``"static_margin_off_rail_cal"``, ``"rail_exit_speed_m_s"``, ...
///     vary: ``"ballast_kg"`` (a point mass on the axis), or a number of the design by its
///         path, ``"PART/FIELD/..."`` as ``design_json()`` names them
///         (``"fins/planform/span_m"``), or a JSON pointer into the design (``"/overrides/mass_kg"``).
///     ballast_position_m: where the ballast goes, m aft of the nose tip (half the nose's
///         length by default).
///     bracket: ``(low, high)`` searched; by default none to the rocket's own mass for
///         ballast, half to twice the value now for a dimension.
///     tolerance: how close is close enough, in the target's unit (0.01% of ``value``).
///     max_flights: the most flights the search may take (40).
///     inclination_deg, heading_deg, drag_table, drag: the flight's, as ``Flight`` takes them.
///
/// Returns:
///     a dictionary: ``vary``, ``varied`` (the value found), ``target``, ``value``,
///     ``achieved``, ``flights`` (each flight flown, in order: ``varied`` and ``outcome``),
///     ``summary`` (the flight at the value found, as ``Flight.summary``) and ``rocket``
///     (that ``hpr.Rocket``).
///
/// Raises:
///     HprError: a target or path not known, a bracket the target is not within, a flight
///         that fails, or a search that does not converge in ``max_flights``.
#[pyfunction]
#[pyo3(signature = (
    rocket, environment, rail_length_m, *, value, target="apogee_m", vary="ballast_kg",
    ballast_position_m=None, bracket=None, tolerance=None, max_flights=40, inclination_deg=90.0,
    heading_deg=0.0, drag_table=None, drag=None
))]
#[allow(clippy::too_many_arguments)]
pub fn solve<'py>(
    py: Python<'py>,
    rocket: PyRef<'_, PyRocket>,
    environment: PyRef<'_, PyEnvironment>,
    rail_length_m: f64,
    value: f64,
    target: &str,
    vary: &str,
    ballast_position_m: Option<f64>,
    bracket: Option<(f64, f64)>,
    tolerance: Option<f64>,
    max_flights: usize,
    inclination_deg: f64,
    heading_deg: f64,
    drag_table: Option<PyRef<'_, PyDragTable>>,
    drag: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let varied = match (vary, ballast_position_m) {
        ("ballast_kg", Some(position_m)) => Vary::BallastKg { position_m },
        ("ballast_kg", None) => Vary::nose_ballast(rocket.inner()),
        (_, Some(_)) => {
            return Err(hpr_api::HprError::invalid(format!(
                "ballast_position_m needs vary=\"ballast_kg\", got vary=\"{vary}\""
            )))
            .py()
        }
        (path, None) => Vary::Parameter { path: path.to_string() },
    };
    let bracket = match bracket {
        Some(bracket) => bracket,
        None => default_bracket(rocket.inner(), &varied).py()?,
    };
    let drag_failure = Failure::default();
    let drag_model = drag_override(&rocket, drag_table, drag, &drag_failure)?;
    let flight = FlightOptions { inclination_deg, heading_deg, drag: drag_model, ..FlightOptions::default() };
    let options = SolveOptions {
        target: target.to_string(),
        value,
        vary: varied,
        bracket,
        tolerance: tolerance.unwrap_or_else(|| default_tolerance(value)),
        max_flights,
    };
    let (airframe, site) = (rocket.inner(), environment.inner());
    let result = py.allow_threads(|| solve_for(airframe, site, rail_length_m, &flight, &options));
    let failures = std::iter::once(&drag_failure).chain(environment.function_failure());
    if let Some(error) = Failure::take_first(failures) {
        return Err(error);
    }
    let solution = result.py()?;
    let dict = serialized_to_python(py, &solution)?.into_bound(py).downcast_into::<PyDict>()?;
    dict.set_item("rocket", Py::new(py, rocket.with_inner(solution.rocket.clone()))?)?;
    Ok(dict)
}
