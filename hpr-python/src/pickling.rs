//! What `pickle` and `copy.deepcopy` need of the package's objects: each reduces to one of its
//! class's constructors and its JSON text, so an object shipped to another process
//! (`multiprocessing`, `joblib`, Dask) is rebuilt from the same numbers and flies the same
//! flight to the bit.

use pyo3::prelude::*;
use pyo3::types::PyTuple;
use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::errors::hpr_error;

/// `(constructor, arguments)`, what `__reduce__` returns: `pickle` stores the constructor (a
/// class's static method, found again by the class's name) and calls it with the arguments.
pub fn reduce_to<'py>(
    class: &Bound<'py, PyAny>,
    constructor: &str,
    arguments: impl IntoPyObject<'py, Target = PyTuple, Output = Bound<'py, PyTuple>, Error = PyErr>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
    let py = class.py();
    let arguments = arguments.into_pyobject(py)?;
    Ok((class.getattr(constructor)?, arguments))
}

/// An object's state as JSON text, or `hpr.HprError` saying what would not convert.
pub fn state_json<T: Serialize>(what: &str, state: &T) -> PyResult<String> {
    serde_json::to_string(state).map_err(|error| hpr_error(format!("{what} can't be pickled: {error}")))
}

/// The state `state_json` wrote, read back.
pub fn read_state<T: DeserializeOwned>(what: &str, text: &str) -> PyResult<T> {
    serde_json::from_str(text).map_err(|error| hpr_error(format!("{what}'s pickled state can't be read: {error}")))
}
