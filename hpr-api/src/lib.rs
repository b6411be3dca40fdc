//! hpr's vocabulary: the six model traits, the context each one sees, the model registry and
//! [`HprError`].
//!
//! Everything a flight asks of the world goes through one of these traits: the air
//! ([`Atmosphere`]), its motion ([`Wind`]), the Earth's pull ([`Gravity`]), the rocket's zero-lift
//! drag ([`Drag`]), a recovery device's drag area ([`Recovery`]) and a motor's thrust and mass
//! ([`Motor`]). A built-in model lives in `hpr-models` and registers a [`ModelDescriptor`] with
//! `inventory`; a user's model, in Rust or a Python callable, implements the same trait.
//!
//! ```
//! use hpr_api::{AirState, Atmosphere, AtmosphereContext, Result};
//!
//! /// An isothermal toy atmosphere, to show the shape of a model.
//! #[derive(Debug, serde::Serialize, serde::Deserialize)]
//! struct Flat;
//!
//! #[typetag::serde(name = "doc_flat")]
//! impl Atmosphere for Flat {
//!     fn air(&self, _context: &AtmosphereContext) -> Result<AirState> {
//!         Ok(AirState::sea_level_standard())
//!     }
//! }
//!
//! let air = Flat.air(&AtmosphereContext { height_m: 100.0 }).unwrap();
//! assert_eq!(air.density_kg_m3, 1.225);
//! ```

mod error;
mod models;
mod registry;

pub use error::{readable_number, require_finite, require_non_negative, require_positive, HprError, Result};
pub use models::*;
pub use registry::*;

/// A vector in 3-D space; its frame is named by the variable that holds it (`_enu_`, `_body_`).
pub type Vector3 = nalgebra::Vector3<f64>;

#[doc(hidden)]
pub use inventory;
#[doc(hidden)]
pub use serde_json;
