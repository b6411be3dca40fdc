//! Heights from pressures and pressures from heights between levels of a profile, for a table
//! that gives only one of the two (the book's Weather chapter, `docs/src/weather.md`).
//!
//! Between two levels the hypsometric equation relates the thickness of the layer to its
//! pressures: H₂ − H₁ = (R_d T̄ / g₀) ln(p₁/p₂), with H geopotential height and T̄ the layer's
//! mean temperature (Wallace & Hobbs, *Atmospheric Science*, 2nd ed., 2006, eq. 3.29). With the
//! temperature linear in height between the levels, as a profile takes it, the mean that makes
//! the equation exact is the logarithmic one, T̄ = (T₂ − T₁)/ln(T₂/T₁) (T₁ when the two are
//! equal). The table's one missing anchor, the lowest level's pressure or height, is the 1976
//! standard's there.

use hpr_api::{HprError, Result};

use super::profile::{geometric_height_m, geopotential_height_m, DRY_AIR_GAS_CONSTANT_J_KG_K};
use super::Ussa1976;

/// Standard gravity, the geopotential's g₀, m/s².
const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// The temperature that makes the hypsometric equation exact for a layer whose temperature runs
/// linearly in height from `lower_k` to `upper_k`.
fn layer_mean_temperature_k(lower_k: f64, upper_k: f64) -> f64 {
    if (upper_k - lower_k).abs() <= 1e-9 * lower_k {
        0.5 * (lower_k + upper_k)
    } else {
        (upper_k - lower_k) / (upper_k / lower_k).ln()
    }
}

/// The geometric heights, m, of levels given by pressure (Pa, falling) and temperature (K), the
/// lowest at the 1976 standard's height of its pressure.
pub fn heights_from_pressures_m(pressures_pa: &[f64], temperatures_k: &[f64]) -> Result<Vec<f64>> {
    let Some(&lowest_pa) = pressures_pa.first() else { return Ok(Vec::new()) };
    let mut geopotential_m = geopotential_height_m(standard_height_of_pressure_m(lowest_pa)?);
    let mut heights_m = vec![geometric_height_m(geopotential_m)];
    for k in 1..pressures_pa.len() {
        let mean_k = layer_mean_temperature_k(temperatures_k[k - 1], temperatures_k[k]);
        geopotential_m +=
            DRY_AIR_GAS_CONSTANT_J_KG_K * mean_k / STANDARD_GRAVITY_M_S2 * (pressures_pa[k - 1] / pressures_pa[k]).ln();
        heights_m.push(geometric_height_m(geopotential_m));
    }
    Ok(heights_m)
}

/// The pressures, Pa, of levels given by geometric height (m, rising) and temperature (K), the
/// lowest at the 1976 standard's pressure at its height.
pub fn pressures_from_heights_pa(heights_m: &[f64], temperatures_k: &[f64]) -> Result<Vec<f64>> {
    let Some(&lowest_m) = heights_m.first() else { return Ok(Vec::new()) };
    let mut pressures_pa = vec![Ussa1976::air_at(lowest_m)?.pressure_pa];
    for k in 1..heights_m.len() {
        let mean_k = layer_mean_temperature_k(temperatures_k[k - 1], temperatures_k[k]);
        let thickness_m = geopotential_height_m(heights_m[k]) - geopotential_height_m(heights_m[k - 1]);
        let ratio = (-STANDARD_GRAVITY_M_S2 * thickness_m / (DRY_AIR_GAS_CONSTANT_J_KG_K * mean_k)).exp();
        pressures_pa.push(pressures_pa[k - 1] * ratio);
    }
    Ok(pressures_pa)
}

/// The geometric height, m, at which the 1976 standard's pressure is `pressure_pa`, found by
/// bisection (the standard's pressure falls with height), from −5 km to 86 km.
fn standard_height_of_pressure_m(pressure_pa: f64) -> Result<f64> {
    let (mut low_m, mut high_m) = (-5_000.0, 86_000.0);
    let (most_pa, least_pa) = (Ussa1976::air_at(low_m)?.pressure_pa, Ussa1976::air_at(high_m)?.pressure_pa);
    if !(pressure_pa.is_finite() && (least_pa..=most_pa).contains(&pressure_pa)) {
        return Err(HprError::invalid(format!(
            "a pressure of {pressure_pa} Pa is outside the 1976 standard's, from {most_pa:.0} Pa (-5 km) to {least_pa:.3} Pa (86 km)"
        )));
    }
    for _ in 0..60 {
        let middle_m = 0.5 * (low_m + high_m);
        if Ussa1976::air_at(middle_m)?.pressure_pa > pressure_pa {
            low_m = middle_m;
        } else {
            high_m = middle_m;
        }
    }
    Ok(0.5 * (low_m + high_m))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_standards_own_levels_come_back_from_either_half() {
        // The 1976 standard is hydrostatic with temperature linear in geopotential height, so its
        // levels' pressures from their heights (and heights from their pressures) are its own.
        let heights_m: Vec<f64> = (0..=10).map(|k| 1_000.0 * f64::from(k)).collect();
        let air: Vec<_> = heights_m.iter().map(|&z| Ussa1976::air_at(z).unwrap()).collect();
        let temperatures_k: Vec<f64> = air.iter().map(|a| a.temperature_k).collect();
        let pressures_pa: Vec<f64> = air.iter().map(|a| a.pressure_pa).collect();
        let from_heights = pressures_from_heights_pa(&heights_m, &temperatures_k).unwrap();
        let from_pressures = heights_from_pressures_m(&pressures_pa, &temperatures_k).unwrap();
        for k in 0..heights_m.len() {
            // The standard's temperature is linear in geopotential, not geometric, height: the
            // difference over a kilometre layer is a few parts in a million.
            assert!((from_heights[k] / pressures_pa[k] - 1.0).abs() < 2e-5, "level {k}: {}", from_heights[k]);
            assert!((from_pressures[k] - heights_m[k]).abs() < 0.2, "level {k}: {} m", from_pressures[k]);
        }
    }

    #[test]
    fn an_isothermal_layer_thins_by_its_scale_height() {
        // At 250 K the scale height R_d T/g₀ is 7 317.8 m: one e-fold of pressure.
        let p = pressures_from_heights_pa(&[0.0, geometric_height_m(7_317.8)], &[250.0, 250.0]).unwrap();
        assert!((p[0] / p[1] - std::f64::consts::E).abs() < 1e-4, "{}", p[0] / p[1]);
    }

    #[test]
    fn a_pressure_no_standard_height_has_is_refused() {
        let error = heights_from_pressures_m(&[200_000.0, 100_000.0], &[288.0, 280.0]).unwrap_err();
        assert!(error.to_string().starts_with("a pressure of 200000 Pa is outside the 1976 standard's"), "{error}");
    }
}
