//! Normal gravity of WGS 84 at the rocket's position, along the local normal: `ellipsoidal`.

use hpr_api::{Gravity, GravityContext, HprError, Result, Vector3};
use serde::{Deserialize, Serialize};

use super::wgs84::{ellipsoid_normal_ecef, normal_gravity_m_s2, require_finite_position, LaunchFrame};

/// WGS 84 normal gravity as a vector that turns with the rocket's position over the ellipsoid
/// (NIMA TR8350.2, 3rd ed., ch. 4; the steps of Physics reference §2.3). The position in the launch
/// east-north-up frame is carried to Earth-fixed coordinates (eq. 4-14), converted to geodetic
/// latitude, longitude and height, and gravity there is the closed ellipsoidal-harmonic formula
/// (eqs. 4-4 to 4-11, exact at any height) pointing down the local ellipsoid normal, expressed
/// back in the launch frame's axes.
///
/// Two simplifications, each far below the other errors of a rocket flight: the direction is
/// the ellipsoid normal at the point, not the slightly curved normal plumb line (about 2.5e-5
/// rad at 30 km); and, being normal gravity, it includes the centrifugal acceleration of the
/// Earth's turning but not the Coriolis term, which the flight adds from the velocity. Flat
/// launch-frame height is not ellipsoidal height: 10 km downrange of a 45° site, z = 3 000 m is
/// 3 007.8 m above the ellipsoid, and the vector leans 0.0016 rad back toward the pad.
///
/// Range: any position above the ellipsoid (and a little below it); a site latitude within
/// ±90°. Units: position m, acceleration m/s² in the launch frame (up component negative).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ellipsoidal {}

hpr_api::register_model! {
    Gravity, Ellipsoidal,
    name: "ellipsoidal",
    summary: "WGS 84 normal gravity at the rocket's position, along the local ellipsoid normal (turns with position)",
    source: "NIMA TR8350.2, World Geodetic System 1984, 3rd ed. (2000), eqs. 4-4 to 4-11 and 4-14",
    parameters: [],
    example: Ellipsoidal {},
}

impl Ellipsoidal {
    /// The magnitude of normal gravity at the context's position, m/s², with the frame it was
    /// found in and the Earth-fixed point.
    pub(crate) fn locate(context: &GravityContext) -> Result<(f64, LaunchFrame, Vector3)> {
        require_finite_position(&context.position_enu_m)?;
        let frame = LaunchFrame::cached(&context.site)?;
        let ecef_m = frame.to_ecef_m(&context.position_enu_m);
        let magnitude_m_s2 = normal_gravity_m_s2(&ecef_m);
        if !magnitude_m_s2.is_finite() {
            let p = context.position_enu_m;
            return Err(HprError::Model(format!(
                "normal gravity needs a point outside the earth's deep interior, got ({}, {}, {}) m from the pad",
                p.x, p.y, p.z
            )));
        }
        Ok((magnitude_m_s2, frame, ecef_m))
    }
}

#[typetag::serde(name = "ellipsoidal")]
impl Gravity for Ellipsoidal {
    fn acceleration_enu_m_s2(&self, context: &GravityContext) -> Result<Vector3> {
        let (magnitude_m_s2, frame, ecef_m) = Self::locate(context)?;
        let up_ecef = ellipsoid_normal_ecef(&ecef_m);
        Ok(frame.to_enu(&(up_ecef * -magnitude_m_s2)))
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

    fn at(site: Site, x: f64, y: f64, z: f64) -> Vector3 {
        Ellipsoidal {}.acceleration_enu_m_s2(&GravityContext { site, position_enu_m: Vector3::new(x, y, z) }).unwrap()
    }

    #[test]
    fn the_launch_frame_values_at_45_degrees_are_the_references() {
        // Physics reference §2.3, site 45° N, 0° E, 0 m; printed to 1e-6 m/s², so half a unit of
        // rounding (and a hair) is all the first three rows get. At 50 km out the reference's
        // up component is 7e-7 m/s² from this model's, more than its rounding: that row alone
        // is held to 1.5e-6.
        let site = Site { latitude_deg: 45.0, longitude_deg: 0.0, elevation_m: 0.0 };
        let cases = [
            ((0.0, 0.0, 3_000.0), (0.0, 0.0, -9.796_948), 6e-7),
            ((10_000.0, 0.0, 3_000.0), (-0.015_327, 0.0, -9.796_911), 6e-7),
            ((0.0, 10_000.0, 3_000.0), (0.0, -0.015_379, -9.796_993), 6e-7),
            ((50_000.0, 0.0, 10_000.0), (-0.076_377, 0.000_001, -9.774_515), 1.5e-6),
        ];
        for ((x, y, z), (east, north, up), tol_m_s2) in cases {
            let g = at(site, x, y, z);
            assert!((g.x - east).abs() < tol_m_s2, "east at ({x}, {y}, {z}): {}", g.x);
            assert!((g.y - north).abs() < tol_m_s2, "north at ({x}, {y}, {z}): {}", g.y);
            assert!((g.z - up).abs() < tol_m_s2, "up at ({x}, {y}, {z}): {}", g.z);
        }
    }

    #[test]
    fn the_geodetic_positions_downrange_are_the_references() {
        use super::super::wgs84::Geodetic;
        let frame = LaunchFrame::new(&Site { latitude_deg: 45.0, longitude_deg: 0.0, elevation_m: 0.0 }).unwrap();
        let point = Geodetic::from_ecef_m(&frame.to_ecef_m(&Vector3::new(50_000.0, 0.0, 10_000.0)));
        assert!((point.latitude_rad.to_degrees() - 44.998_245).abs() < 1e-6);
        assert!((point.longitude_rad.to_degrees() - 0.633_124).abs() < 1e-6);
        assert!((point.height_m - 10_195.345).abs() < 1e-3);
    }

    #[test]
    fn over_the_pad_it_is_the_closed_formula_straight_down_at_any_latitude() {
        for latitude_deg in [-70.0, 0.0, 32.990254, 60.0] {
            let site = Site { latitude_deg, longitude_deg: -106.97, elevation_m: 1_400.0 };
            let g = at(site, 0.0, 0.0, 2_000.0);
            let expected = super::super::wgs84::taylor_m_s2(latitude_deg.to_radians(), 3_400.0);
            assert!(g.x.abs() < 1e-12 && g.y.abs() < 1e-12, "horizontal part at {latitude_deg}: {g:?}");
            assert!((-g.z / expected - 1.0).abs() < 1e-7, "{latitude_deg} deg: {} vs {expected}", -g.z);
        }
    }

    #[test]
    fn it_leans_back_toward_the_pad_by_the_angle_travelled() {
        // Small-angle form of Physics reference §2.3: g_east ≈ −γ x/(N₀ + h₀).
        let site = Site { latitude_deg: 45.0, longitude_deg: 0.0, elevation_m: 0.0 };
        let g = at(site, 20_000.0, 0.0, 0.0);
        let n0_m = 6_388_838.3;
        assert!((g.x / (-g.z * -20_000.0 / n0_m) - 1.0).abs() < 2e-3, "{g:?}");
    }

    #[test]
    fn a_position_that_is_not_finite_is_an_error() {
        let site = Site { latitude_deg: 45.0, longitude_deg: 0.0, elevation_m: 0.0 };
        let context = GravityContext { site, position_enu_m: Vector3::new(0.0, f64::NAN, 0.0) };
        let error = Ellipsoidal {}.acceleration_enu_m_s2(&context).unwrap_err();
        assert_eq!(error.to_string(), "gravity needs a finite position, got (0, NaN, 0) m");
    }
}
