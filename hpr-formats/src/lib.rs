//! hpr's files: motor thrust curves (RASP `.eng`, RockSim `.rse`), the bundled motor catalogue,
//! and (from other modules) design files.
//!
//! Imperial units and grams stop here: every reader converts to SI on the way in, and every
//! error is an [`hpr_api::HprError::Parse`] naming the file, the line and what was expected.
//!
//! ```
//! let text = "X10 24 70 3-5 0.01 0.03 hpr\n0.1 12\n0.9 8\n1.0 0\n";
//! let motor = &hpr_formats::eng::read(text, "x10.eng").unwrap()[0];
//! assert!((motor.total_impulse_ns() - 9.0).abs() < 1e-9); // 0.6 + 8 + 0.4 N·s of trapezoids
//! ```

pub mod catalog;
pub mod design_file;
pub mod eng;
pub mod example;
pub mod flight_log;
pub mod from_file;
pub mod geodetic_track;
pub mod geojson;
pub mod kml;
pub mod mach_drag_fit;
pub mod motor_file;
pub mod ork;
pub mod rse;
pub mod size_limit;
pub mod thrust_points;
pub mod weather;
