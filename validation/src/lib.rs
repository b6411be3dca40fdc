//! hpr's validation: reference flights flown by hpr and compared with what other codes computed.
//!
//! - [`rocketpy`]: RocketPy's Calisto, flown as RocketPy flies it, against RocketPy 1.13.0's
//!   recorded flights (`rocketpy/reference/`); `cargo run -p hpr-validation --bin rocketpy-report`
//!   writes the table to `reports/rocketpy.md`.

pub mod conformance;
pub mod real_flights;
pub mod rocketpy;
