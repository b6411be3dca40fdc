//! RocketPy's default gravity: Somigliana with the Taylor height correction, `vertical_taylor`.

use hpr_api::{Gravity, GravityContext, HprError, Result, Vector3};
use serde::{Deserialize, Serialize};

use super::wgs84::{require_finite_position, taylor_m_s2, Geodetic};

/// Somigliana's normal gravity at the launch site's latitude, fixed for the whole flight, with
/// the second-order Taylor height correction of NIMA TR8350.2 eq. 4-3 in the height above sea
/// level (the site's elevation plus the launch frame's z), along the launch frame's −z. This is
/// what RocketPy's `Environment` uses when it is given no gravity (its `somigliana_gravity`,
/// Physics reference §2.2), so a flight meant to match RocketPy's should pick it.
///
/// Range: heights up to about 20 km, where the series is meant to hold (at 30 km it is still
/// within 5e-7 of the closed formula); latitude within ±90°. It ignores how far the rocket
/// travels from the pad. Units: position m, acceleration m/s² (up component negative).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VerticalTaylor {}

hpr_api::register_model! {
    Gravity, VerticalTaylor,
    name: "vertical_taylor",
    summary: "RocketPy's default: Somigliana at the launch latitude with the Taylor height correction, straight down",
    source: "NIMA TR8350.2, World Geodetic System 1984, 3rd ed. (2000), eqs. 4-1 and 4-3; RocketPy Environment.somigliana_gravity",
    parameters: [],
    example: VerticalTaylor {},
}

#[typetag::serde(name = "vertical_taylor")]
impl Gravity for VerticalTaylor {
    fn acceleration_enu_m_s2(&self, context: &GravityContext) -> Result<Vector3> {
        require_finite_position(&context.position_enu_m)?;
        let site = Geodetic::of_site(&context.site)?;
        let height_m = site.height_m + context.position_enu_m.z;
        let gravity_m_s2 = taylor_m_s2(site.latitude_rad, height_m);
        if gravity_m_s2 <= 0.0 {
            // The quadratic series turns negative only thousands of kilometres up.
            return Err(HprError::Model(format!(
                "the vertical_taylor gravity series needs a height where it stays positive (below some thousands of km), got {height_m} m above sea level"
            )));
        }
        Ok(Vector3::new(0.0, 0.0, -gravity_m_s2))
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
    fn the_reference_table_of_somigliana_with_the_taylor_correction() {
        // Physics reference §2.2, m/s², printed to 1e-7 m/s².
        let table = [
            (0.0, [9.780_325_3, 9.777_238_4, 9.776_004_0, 9.749_520_6, 9.688_343_7]),
            (30.0, [9.793_247_3, 9.790_161_4, 9.788_927_4, 9.762_453_3, 9.701_298_6]),
            (32.990254, [9.795_652_7, 9.792_567_0, 9.791_333_1, 9.764_860_7, 9.703_710_1]),
            (45.0, [9.806_197_8, 9.803_112_9, 9.801_879_4, 9.775_414_6, 9.714_282_1]),
            (60.0, [9.819_177_0, 9.816_093_2, 9.814_860_1, 9.788_404_7, 9.727_294_5]),
            (90.0, [9.832_184_9, 9.829_102_3, 9.827_869_6, 9.801_423_6, 9.740_335_8]),
        ];
        let heights_m = [0.0, 1_000.0, 1_400.0, 10_000.0, 30_000.0];
        for (latitude_deg, row) in table {
            for (height_m, expected) in heights_m.iter().zip(row) {
                // The same height above sea level from the ground or from a raised pad.
                for elevation_m in [0.0, 700.0] {
                    let site = Site { latitude_deg, longitude_deg: 12.0, elevation_m };
                    let context =
                        GravityContext { site, position_enu_m: Vector3::new(3_000.0, -800.0, height_m - elevation_m) };
                    let g = VerticalTaylor {}.acceleration_enu_m_s2(&context).unwrap();
                    assert_eq!((g.x, g.y), (0.0, 0.0));
                    assert!((-g.z - expected).abs() < 6e-8, "{latitude_deg} deg, {height_m} m: {}", -g.z);
                }
            }
        }
    }

    #[test]
    fn a_bad_site_is_refused() {
        let site = Site { latitude_deg: -95.0, longitude_deg: 0.0, elevation_m: 0.0 };
        let context = GravityContext { site, position_enu_m: Vector3::zeros() };
        assert!(VerticalTaylor {}.acceleration_enu_m_s2(&context).is_err());
    }
}
