//! WGS 84 normal gravity at the rocket's position, always straight down: `vertical`.

use hpr_api::{Gravity, GravityContext, Result, Vector3};
use serde::{Deserialize, Serialize};

use super::Ellipsoidal;

/// The magnitude of [`Ellipsoidal`] (WGS 84 normal gravity by the closed formula of NIMA
/// TR8350.2 eqs. 4-4 to 4-11, at the rocket's geodetic position) along the launch frame's −z.
/// It keeps how gravity weakens with height and changes with latitude but drops its turn with
/// the rocket's travel over the curved Earth, the way a flat-Earth simulator does: the
/// horizontal part it leaves out is g·(range/6 371 km), 0.015 m/s² at 10 km downrange.
///
/// Range: as [`Ellipsoidal`]. Units: position m, acceleration m/s² (up component negative).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vertical {}

hpr_api::register_model! {
    Gravity, Vertical,
    name: "vertical",
    summary: "WGS 84 normal gravity at the rocket's position, along the launch frame's down",
    source: "NIMA TR8350.2, World Geodetic System 1984, 3rd ed. (2000), eqs. 4-4 to 4-11",
    parameters: [],
    example: Vertical {},
}

#[typetag::serde(name = "vertical")]
impl Gravity for Vertical {
    fn acceleration_enu_m_s2(&self, context: &GravityContext) -> Result<Vector3> {
        let (magnitude_m_s2, _, _) = Ellipsoidal::locate(context)?;
        Ok(Vector3::new(0.0, 0.0, -magnitude_m_s2))
    }
    // The Earth's field: smooth to within 1e-8 m/s² of a linear patch over 100 m.
    fn may_be_linearised(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hpr_api::Site;

    #[test]
    fn it_has_the_ellipsoidal_magnitude_pointing_down() {
        let site = Site { latitude_deg: 45.0, longitude_deg: 0.0, elevation_m: 0.0 };
        for position in [Vector3::new(0.0, 0.0, 3_000.0), Vector3::new(50_000.0, 0.0, 10_000.0)] {
            let context = GravityContext { site, position_enu_m: position };
            let vertical = Vertical {}.acceleration_enu_m_s2(&context).unwrap();
            let ellipsoidal = Ellipsoidal {}.acceleration_enu_m_s2(&context).unwrap();
            assert_eq!((vertical.x, vertical.y), (0.0, 0.0));
            assert!((vertical.norm() - ellipsoidal.norm()).abs() < 1e-12);
        }
        // Physics reference §2.3: 50 km east and 10 km up of a 45° site is 10 195.345 m above the
        // ellipsoid, where g is (-0.076 377, 0.000 001, -9.774 515) m/s², so |g| = 9.774 813.
        let far = GravityContext { site, position_enu_m: Vector3::new(50_000.0, 0.0, 10_000.0) };
        assert!((Vertical {}.acceleration_enu_m_s2(&far).unwrap().z + 9.774_813).abs() < 1.5e-6);
    }
}
