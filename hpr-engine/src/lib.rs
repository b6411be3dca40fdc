//! hpr's engine: the builder types (`Environment`, `Motor`, `Rocket`, `Flight`), mass
//! properties, aerodynamics, the 6-DOF flight with its events and recording, and Monte Carlo.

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
