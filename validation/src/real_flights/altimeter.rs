//! What a barometric altimeter reads: the pressure it measures turned into height with the
//! standard atmosphere's temperature, so that in air warmer than standard, whose pressure falls
//! more slowly with height, it reads less than the geometric height gained.
//!
//! The pressure altitude is the U.S. Standard Atmosphere 1976's troposphere solved for height,
//! `H = (T₀/L) (1 − (p/p₀)^(R* L / (g₀ M₀)))` with T₀ = 288.15 K, L = 6.5 K/km, p₀ = 101 325 Pa
//! (NOAA/NASA/USAF, *U.S. Standard Atmosphere, 1976*, eqs. 23 and 33a), the formula the suite's
//! altimeters use: the RRC3's logged height is it to a metre (Juno III: 861.7 to 573.4 hPa gives
//! 3213 m, the flight card's), as the TeleMetrum's is (86 444 to 52 425 Pa, 3904 m). An
//! altimeter reads the height gained as the pressure altitude at the top less the pad's.

use hpr_api::{AtmosphereContext, HprError, Result};
use hpr_engine::environment::Environment;

/// Sea-level temperature, K, lapse rate, K/m, and pressure, Pa, of the standard troposphere.
const T0_K: f64 = 288.15;
const LAPSE_K_M: f64 = 0.0065;
const P0_PA: f64 = 101_325.0;
/// `R* L / (g₀ M₀)`: the gas constant 8.31432 J/(mol K), standard gravity 9.80665 m/s² and the
/// air's molar mass 0.0289644 kg/mol (U.S. Standard Atmosphere 1976, table 2).
const EXPONENT: f64 = 8.31432 * LAPSE_K_M / (9.80665 * 0.0289644);
/// The troposphere's top in the standard, m of pressure altitude: the formula holds below it.
const TROPOPAUSE_M: f64 = 11_000.0;

/// The standard atmosphere's height at the pressure `pressure_pa`, m (the troposphere's).
pub fn pressure_altitude_m(pressure_pa: f64) -> Result<f64> {
    if !(pressure_pa.is_finite() && pressure_pa > 0.0) {
        return Err(HprError::invalid(format!("a pressure altitude needs a pressure above 0 Pa, got {pressure_pa}")));
    }
    let height = T0_K / LAPSE_K_M * (1.0 - (pressure_pa / P0_PA).powf(EXPONENT));
    if height > TROPOPAUSE_M {
        return Err(HprError::invalid(format!(
            "{pressure_pa:.0} Pa is above the standard troposphere ({height:.0} m of pressure altitude): the altimeter formula here stops at {TROPOPAUSE_M:.0} m"
        )));
    }
    Ok(height)
}

/// What a barometric altimeter starting at `start_asl_m` (geometric, above sea level) reads
/// after a geometric gain of `gain_m` in `environment`'s air, m.
pub fn altimeter_gain_m(environment: &Environment, start_asl_m: f64, gain_m: f64) -> Result<f64> {
    let pressure = |height_m: f64| -> Result<f64> {
        Ok(environment.atmosphere().air(&AtmosphereContext { height_m })?.pressure_pa)
    };
    Ok(pressure_altitude_m(pressure(start_asl_m + gain_m)?)? - pressure_altitude_m(pressure(start_asl_m)?)?)
}

/// The standard atmosphere's pressure at the pressure altitude `height_m`, Pa: the inverse of
/// [`pressure_altitude_m`].
pub fn standard_pressure_pa(height_m: f64) -> f64 {
    P0_PA * (1.0 - LAPSE_K_M * height_m / T0_K).powf(1.0 / EXPONENT)
}

/// The geometric gain from `start_asl_m` at which a barometric altimeter reads `reading_m` in
/// `environment`'s air, m: [`altimeter_gain_m`] solved for the gain by bisection (the air's
/// pressure falls with height, so the reading grows with the gain).
pub fn geometric_gain_m(environment: &Environment, start_asl_m: f64, reading_m: f64) -> Result<f64> {
    let pressure = |height_m: f64| -> Result<f64> {
        Ok(environment.atmosphere().air(&AtmosphereContext { height_m })?.pressure_pa)
    };
    let target_pa = standard_pressure_pa(pressure_altitude_m(pressure(start_asl_m)?)? + reading_m);
    // Air 50% warmer or colder than standard moves a reading by less than half of itself.
    let (mut low, mut high) = (-1.5 * reading_m.abs() - 100.0, 1.5 * reading_m.abs() + 100.0);
    for _ in 0..60 {
        let middle = 0.5 * (low + high);
        if pressure(start_asl_m + middle)? > target_pa {
            low = middle;
        } else {
            high = middle;
        }
    }
    Ok(0.5 * (low + high))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_standard_atmospheres_pressures_read_their_own_heights() {
        // U.S. Standard Atmosphere 1976, table I: 89 874.6 Pa at 1000 m and 54 019.9 Pa at
        // 5000 m of geopotential height.
        assert!((pressure_altitude_m(101_325.0).unwrap()).abs() < 1e-9);
        assert!((pressure_altitude_m(89_874.6).unwrap() - 1000.0).abs() < 0.5);
        assert!((pressure_altitude_m(54_019.9).unwrap() - 5000.0).abs() < 0.5);
    }

    #[test]
    fn the_suites_altimeters_logged_this_formula() {
        // Juno III's RRC3 (hPa) and Prometheus's TeleMetrum (Pa): pad and top pressures of
        // their logs against the heights they logged, 3213 m and 3903.77 m.
        let juno = pressure_altitude_m(57_270.0).unwrap() - pressure_altitude_m(86_170.0).unwrap();
        assert!((juno - 3213.4).abs() < 2.0, "{juno}");
        let prometheus = pressure_altitude_m(52_425.0).unwrap() - pressure_altitude_m(86_444.0).unwrap();
        assert!((prometheus - 3903.8).abs() < 2.0, "{prometheus}");
    }

    /// Air 20 K warmer than standard at every height, falling at the standard lapse rate from
    /// the standard's sea-level pressure (hydrostatic: p = p₀ (T/T_sl)^(g₀/(R L))).
    fn warm_air() -> Environment {
        let t_sl = T0_K + 20.0;
        let levels = (0..=10)
            .map(|k| {
                let height_m = 1000.0 * f64::from(k);
                let temperature_k = t_sl - LAPSE_K_M * height_m;
                hpr_models::atmosphere::ProfileLevel {
                    height_m,
                    pressure_pa: P0_PA * (temperature_k / t_sl).powf(1.0 / EXPONENT),
                    temperature_k,
                    wind_east_m_s: 0.0,
                    wind_north_m_s: 0.0,
                    specific_humidity: None,
                }
            })
            .collect();
        let air = hpr_models::atmosphere::ProfileAtmosphere::new("ISA+20", levels).unwrap();
        Environment::new(39.4, -8.3, 160.0).unwrap().with_atmosphere_model(std::sync::Arc::new(air))
    }

    #[test]
    fn in_warm_air_an_altimeter_reads_low_and_in_standard_air_true() {
        hpr_models::link();
        let standard = Environment::new(39.4, -8.3, 160.0).unwrap();
        let read = altimeter_gain_m(&standard, 160.0, 3000.0).unwrap();
        // Geopotential against geometric height: 3000 m reads about 1.5 m less.
        assert!((read - 3000.0).abs() < 3.0, "{read}");
        // 20 K above a column whose standard mean is about 277 K: about 20/297 low.
        let read = altimeter_gain_m(&warm_air(), 160.0, 3000.0).unwrap();
        assert!((read / 3000.0 - 277.0 / 297.0).abs() < 0.005, "{read}");
    }

    #[test]
    fn a_reading_turns_back_into_the_gain_it_was_read_from() {
        hpr_models::link();
        assert!((standard_pressure_pa(1000.0) - 89_874.6).abs() < 5.0);
        let warm = warm_air();
        for gain in [-20.0, 0.0, 450.0, 3300.0] {
            let read = altimeter_gain_m(&warm, 160.0, gain).unwrap();
            let back = geometric_gain_m(&warm, 160.0, read).unwrap();
            assert!((back - gain).abs() < 1e-6, "{gain} read {read} back {back}");
        }
    }

    #[test]
    fn a_pressure_outside_the_troposphere_is_refused() {
        assert!(pressure_altitude_m(0.0).is_err());
        assert!(pressure_altitude_m(f64::NAN).is_err());
        assert!(pressure_altitude_m(1000.0).is_err());
    }
}
