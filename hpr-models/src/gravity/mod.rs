//! Models of the Earth's pull, implementing [`hpr_api::Gravity`]. The first three give normal gravity
//! of the WGS 84 ellipsoid (the attraction plus the centrifugal part of the Earth's turning);
//! they differ in where they evaluate it and which way it points:
//!
//! - [`Ellipsoidal`] (`ellipsoidal`): the closed WGS 84 formula at the rocket's own position over
//!   the ellipsoid, along the local ellipsoid normal, so it turns as the rocket travels.
//! - [`Vertical`] (`vertical`): the same magnitude, always along the launch frame's down.
//! - [`VerticalTaylor`] (`vertical_taylor`): RocketPy's default, Somigliana's formula at the
//!   launch latitude with the second-order height correction in height above sea level.
//!
//! - [`ConstantGravity`] (`constant`): one size everywhere, straight down (9.806 65 m/s² or a
//!   value given), to match another program or a hand calculation.
//!
//! [`wgs84`] holds the ellipsoid's constants and the formulas the three share.

mod constant;
mod ellipsoidal;
mod vertical;
mod vertical_taylor;
pub mod wgs84;

pub use constant::{ConstantGravity, ConstantGravityConfig, STANDARD_GRAVITY_M_S2};
pub use ellipsoidal::Ellipsoidal;
pub use vertical::Vertical;
pub use vertical_taylor::VerticalTaylor;
