//! Python functions as hpr models: a drag, a wind and an atmosphere function, each adapted into the
//! `hpr-api` trait the native models implement, so the flight calls them as it calls its own.
//!
//! The flight runs with the GIL released; each call takes it for the call alone. A function
//! that raises (or answers something that isn't a valid number) stops the flight: its adapter
//! keeps the Python exception in a [`Failure`], answers this call and every later one with an
//! `HprError::Callback` (which a Monte Carlo run takes as a stop, not a failed flight), and the
//! binding raises the kept exception, unchanged, once the flight returns. Refusing every later
//! call matters: the integrator retries a refused trial step with a shorter one, and must not go
//! on past the exception.

mod atmosphere;
mod drag;
mod failure;
mod wind;

pub use atmosphere::PyAtmosphereFunction;
pub use drag::PyDrag;
pub use failure::Failure;
pub use wind::PyWind;

use pyo3::prelude::*;

use crate::errors::hpr_error;

/// `function`, kept to be called as the flight flies, or an `HprError` saying what it must be
/// (`expected`) and what it is when it can't be called.
fn kept_callable(function: &Bound<'_, PyAny>, expected: &str) -> PyResult<Py<PyAny>> {
    if !function.is_callable() {
        return Err(hpr_error(format!("{expected}, got a {}", type_name(function))));
    }
    Ok(function.clone().unbind())
}

/// The name of `value`'s Python type, for a message.
fn type_name(value: &Bound<'_, PyAny>) -> String {
    value.get_type().name().map(|n| n.to_string()).unwrap_or_default()
}

/// What a saved flight or design says in place of a Python function: typetag needs every model
/// to serialize, and a Python function has no form in a file.
const NOT_SAVED: &str =
    "a Python function can't be saved: give a drag table, a built-in wind or an hpr.Atmosphere instead";

/// The typetag `Serialize`/`Deserialize` pair of an adapter, both refusing with [`NOT_SAVED`].
macro_rules! refuse_serde {
    ($ty:ty) => {
        impl serde::Serialize for $ty {
            fn serialize<S: serde::Serializer>(&self, _serializer: S) -> Result<S::Ok, S::Error> {
                Err(serde::ser::Error::custom(crate::callables::NOT_SAVED))
            }
        }

        impl<'de> serde::Deserialize<'de> for $ty {
            fn deserialize<D: serde::Deserializer<'de>>(_deserializer: D) -> Result<Self, D::Error> {
                Err(serde::de::Error::custom(crate::callables::NOT_SAVED))
            }
        }
    };
}
use refuse_serde;
