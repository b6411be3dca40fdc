//! Monte Carlo dispersion: the rocket flown many times with its uncertain inputs drawn afresh.
//!
//! ```no_run
//! # fn rocket() -> hpr_engine::rocket::Rocket { unimplemented!() }
//! use hpr_engine::environment::Environment;
//! use hpr_engine::monte_carlo::{Dispersion, MonteCarlo, MonteCarloOptions};
//!
//! let site = Environment::new(32.99, -106.97, 1400.0).unwrap().with_constant_wind(4.0, 270.0).unwrap();
//! let options = MonteCarloOptions {
//!     runs: 200,
//!     seed: 2026,
//!     dispersion: Dispersion { impulse_sd_fraction: 0.03, wind_sd_fraction: 0.25, ..Default::default() },
//!     ..Default::default()
//! };
//! let run = MonteCarlo::run(&rocket(), &site, 1.5, &options).unwrap();
//! println!("apogee {:.0} m ± {:.0} m", run.apogee_spread().mean, run.apogee_spread().sd);
//! ```

mod csv;
pub mod dispersion;
mod drawn;
pub mod draws;
pub(crate) mod outcomes;
pub mod run;
pub mod scaled_models;
pub mod sensitivity;
mod slice_state;
pub mod statistics;
pub mod stream;

pub use dispersion::Dispersion;
pub use drawn::ENSEMBLE_MEMBER;
pub use draws::FlightRng;
pub use run::{FailedAt, FailureGroup, FlightResult, MonteCarlo, MonteCarloOptions, MAX_RUNS};
pub use sensitivity::{InputEffect, OutcomeSensitivity, Sensitivity, SensitivityAccumulator, SENSITIVITY_OUTCOMES};
pub use statistics::{Ellipse, LandingEllipses, Spread};
pub use stream::{BodyLandingEllipses, RunFigures, StreamedRun, MAX_STREAMED_RUNS};
