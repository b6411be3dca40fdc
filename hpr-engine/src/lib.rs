//! hpr's engine: the builder types ([`environment::Environment`], [`motor::Motor`],
//! [`rocket::Rocket`], [`flight::Flight`]), mass properties, aerodynamics, the 6-DOF flight with
//! its events and recording, Monte Carlo runs and the known issues a flight meets.
//!
//! It sits between the vocabulary and the files: it flies the model traits of `hpr-api` with the
//! built-in models of `hpr-models`, and `hpr-formats` builds its rockets and motors from design
//! and motor files. Nothing here reads a file or knows Python or a terminal. The equations and
//! their sources are the book's Physics reference (`docs/src/physics-reference.md`), cited by
//! section in the code.
//!
//! A flight of the book's first rocket (a 54 mm airframe on a Cesaroni H54, built part by part
//! in `hpr_formats::example`) from a 1.8 m rail leaning 5° into a 5 m/s west wind:
//!
//! ```
//! use hpr_engine::environment::Environment;
//! use hpr_engine::flight::{Flight, FlightOptions};
//!
//! hpr_models::link();
//! let rocket = hpr_formats::example::rocket()?;
//! let environment = Environment::new(32.99, -106.97, 1400.0)?.with_constant_wind(5.0, 270.0)?;
//! let options = FlightOptions { inclination_deg: 85.0, heading_deg: 270.0, ..FlightOptions::default() };
//! let flight = Flight::new(&rocket, &environment, 1.8, options)?;
//! // It climbs, leaves the rail faster than it was going, comes down under its parachute.
//! assert!(flight.apogee_m() > 500.0 && flight.rail_exit_speed_m_s() > 15.0);
//! assert!(flight.landing().descent_rate_m_s < 10.0);
//! # Ok::<(), hpr_api::HprError>(())
//! ```
//!
//! A Monte Carlo run of the same rocket, its flights seeded one by one, is
//! [`monte_carlo::MonteCarlo`]; a model of your own plugs into a flight as the built-ins do, by
//! implementing an `hpr-api` trait (the book's Models of your own).

pub mod aero;
pub mod airframe;
pub mod environment;
pub mod flight;
pub mod known_issues;
pub mod mass;
pub mod monte_carlo;
pub mod motor;
pub mod rocket;
pub mod solve;
