//! Launch-frame offsets to latitude and longitude on the WGS 84 ellipsoid (Physics reference §2.3,
//! steps 1–3): the pad's ECEF position, the east/north/up offset added along the pad's local
//! axes, and the geodetic latitude found by fixed-point iteration (it contracts by about e² a
//! pass; eight passes reach 1e-12 rad).

const SEMI_MAJOR_AXIS_M: f64 = 6_378_137.0;
const FLATTENING: f64 = 1.0 / 298.257_223_563;

/// The geodetic latitude and longitude (degrees) and ellipsoidal height (m) of a point
/// `east_m`, `north_m`, `up_m` from a pad at `latitude_deg`, `longitude_deg`, `elevation_m`.
pub fn offset_to_geodetic(
    latitude_deg: f64,
    longitude_deg: f64,
    elevation_m: f64,
    east_m: f64,
    north_m: f64,
    up_m: f64,
) -> (f64, f64, f64) {
    let e2 = FLATTENING * (2.0 - FLATTENING);
    let (phi, lambda) = (latitude_deg.to_radians(), longitude_deg.to_radians());
    let (sp, cp, sl, cl) = (phi.sin(), phi.cos(), lambda.sin(), lambda.cos());
    let n = SEMI_MAJOR_AXIS_M / (1.0 - e2 * sp * sp).sqrt();
    let origin = [(n + elevation_m) * cp * cl, (n + elevation_m) * cp * sl, (n * (1.0 - e2) + elevation_m) * sp];
    let east = [-sl, cl, 0.0];
    let north = [-sp * cl, -sp * sl, cp];
    let up = [cp * cl, cp * sl, sp];
    let mut r = [0.0; 3];
    for i in 0..3 {
        r[i] = origin[i] + east_m * east[i] + north_m * north[i] + up_m * up[i];
    }
    let p = (r[0] * r[0] + r[1] * r[1]).sqrt();
    let longitude = r[1].atan2(r[0]);
    let mut latitude = r[2].atan2(p * (1.0 - e2));
    let mut height = 0.0;
    for _ in 0..8 {
        let s = latitude.sin();
        let n = SEMI_MAJOR_AXIS_M / (1.0 - e2 * s * s).sqrt();
        height = p / latitude.cos() - n;
        latitude = r[2].atan2(p * (1.0 - e2 * n / (n + height)));
    }
    (latitude.to_degrees(), longitude.to_degrees(), height)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_match_the_reference_sheet() {
        // Physics reference §2.3 test values, site 45° N, 0° E, sea level.
        let (lat, lon, h) = offset_to_geodetic(45.0, 0.0, 0.0, 10_000.0, 0.0, 3_000.0);
        assert!(
            (lat - 44.999930).abs() < 1e-6 && (lon - 0.126768).abs() < 1e-6 && (h - 3007.822).abs() < 1e-3,
            "{lat} {lon} {h}"
        );
        let (lat, lon, h) = offset_to_geodetic(45.0, 0.0, 0.0, 0.0, 10_000.0, 3_000.0);
        assert!((lat - 45.089940).abs() < 1e-6 && lon.abs() < 1e-12 && (h - 3007.849).abs() < 1e-3, "{lat} {lon} {h}");
        let (lat, lon, h) = offset_to_geodetic(45.0, 0.0, 0.0, 50_000.0, 0.0, 10_000.0);
        assert!(
            (lat - 44.998245).abs() < 1e-6 && (lon - 0.633124).abs() < 1e-6 && (h - 10195.345).abs() < 1e-3,
            "{lat} {lon} {h}"
        );
    }

    #[test]
    fn no_offset_is_the_pad() {
        let (lat, lon, h) = offset_to_geodetic(32.99, -106.97, 1400.0, 0.0, 0.0, 0.0);
        assert!((lat - 32.99).abs() < 1e-10 && (lon + 106.97).abs() < 1e-10 && (h - 1400.0).abs() < 1e-6);
    }
}
