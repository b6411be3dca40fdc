//! A Python wind function, `wind(height_m) -> (east_m_s, north_m_s)`, as an `hpr_api::Wind`.

use hpr_api::{HprError, Result, Vector3, Wind, WindContext};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

use super::{kept_callable, refuse_serde, type_name, Failure};
use crate::errors::hpr_error;

/// A user's wind function, asked at a height above sea level, m. It answers the air's velocity,
/// the way the air moves (a wind from the west is `(+speed, 0)`), m/s, as any sequence of two
/// real numbers; the air never moves up or down.
#[derive(Debug)]
pub struct PyWind {
    function: Py<PyAny>,
    failure: Failure,
}

impl PyWind {
    /// Wraps `function`, which must be callable; its exceptions go to `failure`.
    pub fn new(function: &Bound<'_, PyAny>, failure: Failure) -> PyResult<Self> {
        Ok(Self {
            function: kept_callable(function, "wind must be a function wind(height_m) -> (east_m_s, north_m_s)")?,
            failure,
        })
    }

    /// Calls the function with the GIL held, checking its answer.
    fn call(&self, py: Python<'_>, height_m: f64) -> PyResult<Vector3> {
        let answer = self.function.bind(py).call1((height_m,))?;
        let wrong_type = || {
            let type_name = type_name(&answer);
            PyTypeError::new_err(format!(
                "the wind function must return two numbers (east_m_s, north_m_s), got a {type_name}"
            ))
        };
        if answer.is_instance_of::<pyo3::types::PyString>() || answer.is_instance_of::<pyo3::types::PyBytes>() {
            return Err(wrong_type());
        }
        let parts: Vec<f64> = answer.extract().map_err(|_| wrong_type())?;
        let [east_m_s, north_m_s] = parts[..] else {
            return Err(PyTypeError::new_err(format!(
                "the wind function must return two numbers (east_m_s, north_m_s), got {}",
                parts.len()
            )));
        };
        if !east_m_s.is_finite() || !north_m_s.is_finite() {
            return Err(hpr_error(format!(
                "the wind function must return finite numbers, got ({east_m_s}, {north_m_s}) m/s at height {height_m} m"
            )));
        }
        Ok(Vector3::new(east_m_s, north_m_s, 0.0))
    }
}

refuse_serde!(PyWind);

#[typetag::serde(name = "python_wind")]
impl Wind for PyWind {
    fn velocity_enu_m_s(&self, context: &WindContext) -> Result<Vector3> {
        if self.failure.is_set() {
            return Err(HprError::Callback("the wind function raised an exception".to_owned()));
        }
        Python::with_gil(|py| {
            self.call(py, context.height_m).map_err(|error| {
                self.failure.record(error);
                HprError::Callback("the wind function raised an exception".to_owned())
            })
        })
    }
}
