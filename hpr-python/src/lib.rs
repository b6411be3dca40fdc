//! The `hpr` Python package's native module, `hpr._hpr`: a thin pyo3 layer over hpr's Rust
//! crates. Each call converts its arguments, calls the Rust builder and converts back; no
//! physics lives here, so a flight made in Python runs the same code as one made in Rust.
//!
//! Built by maturin (`hpr-python/pyproject.toml`) into one abi3 wheel for CPython 3.10 and
//! later; the Python side (`python/hpr/`) re-exports this module and carries its type stubs.

mod arrays;
mod atmosphere;
mod callables;
mod drag_table;
mod environment;
mod errors;
mod exports;
mod flight;
mod flight_log;
mod hybrid_parts;
mod json_value;
mod materials;
mod monte_carlo;
mod motor;
mod pickling;
mod registry;
mod rocket;
mod solve;

use pyo3::prelude::*;

#[pymodule]
fn _hpr(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // inventory only sees the models of crates the linker keeps (dtolnay/inventory#7).
    hpr_models::link();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("HprError", m.py().get_type::<errors::HprError>())?;
    m.add_function(wrap_pyfunction!(registry::models, m)?)?;
    m.add_function(wrap_pyfunction!(materials::materials, m)?)?;
    m.add_function(wrap_pyfunction!(solve::solve, m)?)?;
    m.add_function(wrap_pyfunction!(flight_log::fit_drag, m)?)?;
    m.add_class::<drag_table::PyDragTable>()?;
    m.add_class::<motor::PyMotor>()?;
    m.add_class::<atmosphere::PyAtmosphere>()?;
    m.add_class::<environment::PyEnvironment>()?;
    m.add_class::<rocket::PyRocket>()?;
    m.add_class::<flight::PyFlight>()?;
    m.add_class::<flight_log::PyFlightLog>()?;
    m.add_class::<monte_carlo::PyMonteCarlo>()?;
    Ok(())
}
