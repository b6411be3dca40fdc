//! hpr's pictures, as SVG text: a flight's plots ([`flight_plots`]), several altitude series on
//! one chart ([`chart::altitude_against_time`]), the rocket drawn to scale with its CG and CP
//! ([`rocket_drawing`]), and a Monte Carlo run's landing map and apogee histogram
//! ([`monte_carlo_plots`]).
//!
//! It sits above `hpr-engine` (it reads a flight's recording, a rocket's design and a run's
//! columns) and below the `hpr` command and the Python package, which both hand its SVG out
//! unchanged. Charts are drawn with `plotters`' SVG backend; the rocket is written as SVG by
//! hand, each part an element of its own class, so a test can find it.
//!
//! ```no_run
//! # fn show(flight: &hpr_engine::flight::Flight) -> hpr_api::Result<()> {
//! use hpr_pictures::flight_plots::{plot_flight, FlightPlot};
//!
//! let svg = plot_flight(flight, FlightPlot::AltitudeSpeed)?;
//! std::fs::write("altitude_speed.svg", svg).map_err(|e| hpr_api::HprError::io("altitude_speed.svg", &e))?;
//! # Ok(()) }
//! ```

pub mod chart;
pub mod flight_plots;
pub mod monte_carlo_plots;
pub mod rocket_drawing;
mod svg;

/// A picture that could not be drawn, as the library's error.
pub(crate) fn drawing_error(what: &str, error: impl std::fmt::Display) -> hpr_api::HprError {
    hpr_api::HprError::Model(format!("the {what} could not be drawn: {error}"))
}
