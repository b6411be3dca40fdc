//! A Python drag function, `drag(mach, thrusting) -> C_D0`, as an `hpr_api::Drag`.

use hpr_api::{Drag, DragContext, HprError, Result};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

use super::{kept_callable, refuse_serde, type_name, Failure};
use crate::errors::hpr_error;

/// A user's drag function. It answers the whole rocket's zero-lift drag coefficient on the
/// rocket's own reference area (it is never rescaled, so it has no reference diameter). Its
/// answer must be a real number, finite and not negative; anything else stops the flight.
#[derive(Debug)]
pub struct PyDrag {
    function: Py<PyAny>,
    failure: Failure,
}

impl PyDrag {
    /// Wraps `function`, which must be callable; its exceptions go to `failure`.
    pub fn new(function: &Bound<'_, PyAny>, failure: Failure) -> PyResult<Self> {
        Ok(Self {
            function: kept_callable(function, "drag must be a function drag(mach, thrusting) -> C_D0")?,
            failure,
        })
    }

    /// Calls the function with the GIL held, checking its answer.
    fn call(&self, py: Python<'_>, context: &DragContext) -> PyResult<f64> {
        let answer = self.function.bind(py).call1((context.mach, context.thrusting))?;
        let cd0: f64 = answer.extract().map_err(|_| {
            let type_name = type_name(&answer);
            PyTypeError::new_err(format!("the drag function must return a number, C_D0, got a {type_name}"))
        })?;
        if !cd0.is_finite() || cd0 < 0.0 {
            return Err(hpr_error(format!(
                "the drag function must return a finite C_D0, zero or more, got {cd0} at mach {} (thrusting {})",
                context.mach, context.thrusting
            )));
        }
        Ok(cd0)
    }
}

refuse_serde!(PyDrag);

#[typetag::serde(name = "python_drag")]
impl Drag for PyDrag {
    fn cd0(&self, context: &DragContext) -> Result<f64> {
        if self.failure.is_set() {
            return Err(HprError::Callback("the drag function raised an exception".to_owned()));
        }
        Python::with_gil(|py| {
            self.call(py, context).map_err(|error| {
                self.failure.record(error);
                HprError::Callback("the drag function raised an exception".to_owned())
            })
        })
    }
}
