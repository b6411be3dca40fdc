//! What the pictures and exports share: writing a file a method was given, a picture in either
//! backend, and a pandas DataFrame from named columns (pandas and matplotlib are optional; their
//! absence is an ImportError saying so).

use std::path::PathBuf;

use hpr_api::HprError;
use pyo3::exceptions::PyImportError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::IntoPyResult;

/// Writes `text` to `path` when one is given; returns the text either way.
pub fn text_to(path: Option<PathBuf>, text: String) -> PyResult<String> {
    if let Some(path) = path {
        std::fs::write(&path, &text).map_err(|error| HprError::io(&path, &error)).py()?;
    }
    Ok(text)
}

/// Writes `text` to `path`.
pub fn write_text(path: PathBuf, text: &str) -> PyResult<()> {
    std::fs::write(&path, text).map_err(|error| HprError::io(&path, &error)).py()
}

/// A picture in the backend asked for: `svg` (hpr's own SVG text, `svg()` draws it, written to
/// `path` when given) or `matplotlib` (`hpr.plotting.{function}(subject, kind)`'s Figure, saved to
/// `path` when given).
pub fn picture(
    subject: &Bound<'_, PyAny>,
    backend: &str,
    path: Option<PathBuf>,
    (function, kind): (&str, &str),
    svg: impl FnOnce() -> hpr_api::Result<String>,
) -> PyResult<PyObject> {
    let py = subject.py();
    match backend {
        "svg" => Ok(text_to(path, svg().py()?)?.into_pyobject(py)?.into_any().unbind()),
        "matplotlib" => {
            let figure = py.import("hpr.plotting")?.getattr(function)?.call1((subject, kind))?;
            if let Some(path) = path {
                figure.call_method1("savefig", (path,))?;
            }
            Ok(figure.unbind())
        }
        other => Err(HprError::invalid(format!("a plot's backend is svg or matplotlib, got `{other}`"))).py(),
    }
}

/// A pandas DataFrame of `columns`, in their order.
pub fn data_frame<'py>(py: Python<'py>, columns: Vec<(String, Bound<'py, PyAny>)>) -> PyResult<Bound<'py, PyAny>> {
    let pandas = py
        .import("pandas")
        .map_err(|_| PyImportError::new_err("to_pandas needs pandas: pip install pandas (or hpr-sim[pandas])"))?;
    let data = PyDict::new(py);
    let names: Vec<String> = columns.iter().map(|(name, _)| name.clone()).collect();
    for (name, values) in columns {
        data.set_item(name, values)?;
    }
    let keywords = PyDict::new(py);
    keywords.set_item("columns", names)?;
    pandas.getattr("DataFrame")?.call((data,), Some(&keywords))
}
