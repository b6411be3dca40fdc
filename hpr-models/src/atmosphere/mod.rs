//! Models of the air: temperature, pressure, density, speed of sound and viscosity against
//! height, implementing [`hpr_api::Atmosphere`].
//!
//! - [`Ussa1976`] (`ussa1976`): the U.S. Standard Atmosphere 1976, 0 to 86 km geometric.
//! - [`ProfileAtmosphere`] (`profile`): the day's air at levels, from a sounding, a reanalysis or
//!   a forecast, blended into the standard beyond them; its wind is a [`crate::wind::ProfileWind`].

pub mod hypsometric;
mod profile;
mod ussa1976;

pub use profile::{
    dry_air, geometric_height_m, geopotential_height_m, ProfileAtmosphere, ProfileConfig, ProfileLevel, BLEND_SCALE_M,
};
pub use ussa1976::Ussa1976;
