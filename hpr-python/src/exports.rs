//! What the pictures and exports share: writing a file a method was given, and a pandas
//! DataFrame from named columns (pandas is optional; its absence is an ImportError saying so).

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
