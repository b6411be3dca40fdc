//! What a suite rocket's log says besides its barometric altitude: the satellite apogee beside
//! the barometric one, the top vertical speed (how the boost went), and the coast's drag
//! coefficient measured by the accelerometer.
//!
//! A barometric altimeter turns pressure into height with the standard atmosphere's
//! temperature (U.S. Standard Atmosphere 1976, the hypsometric equation): in air warmer than
//! standard the pressure falls more slowly with height, so it reads low; satellite heights are
//! geometric, as hpr's apogee is. The coast's drag is Newton's second law along the axis: an
//! accelerometer zeroed on the pad reads the specific force less its pad reading `g sin θ_rail`,
//! and on the coast the specific force is the drag over the mass, so
//! `C_D = m (−a − g sin θ_rail) / (½ ρ v² A_ref)`, with ρ from the log's static pressure and the
//! day's air temperature (ideal gas).

use hpr_api::{AtmosphereContext, Result};
use hpr_engine::environment::Environment;
use hpr_formats::flight_log::{read_column, value_at, FOOT_M};

use super::spec::{read_text, rocketpy_data_dir, LogSpec, RocketSpec};

/// Standard gravity, m/s² (what an accelerometer's pad reading is of).
const STANDARD_GRAVITY_M_S2: f64 = 9.80665;
/// Air's specific gas constant, J/(kg K), and its ratio of specific heats (U.S. Standard
/// Atmosphere 1976).
const AIR_GAS_CONSTANT: f64 = 287.053;
const AIR_GAMMA: f64 = 1.4;
/// The coast is read from half a second after the log's top speed, at every whole second, down
/// to this speed: slower, the drag is a small difference of two readings near g.
const COAST_MIN_SPEED_M_S: f64 = 100.0;
/// A speed no suite rocket reaches (past Mach 3): a log's reading above it is a glitch, m/s.
const GLITCH_SPEED_M_S: f64 = 1000.0;

/// The highest satellite altitude above the first one (the pad's), m.
pub fn satellite_apogee_gain_m(log: &LogSpec) -> Result<Option<f64>> {
    let Some(sat) = &log.satellite else { return Ok(None) };
    let text = read_text(&rocketpy_data_dir().join(&sat.file))?;
    let series = read_column(&text, &sat.file, &sat.time_column, &sat.altitude_column, sat.occurrence)?;
    let scale = if sat.altitude_unit == "ft" { FOOT_M } else { 1.0 };
    let Some(pad) = series.first().map(|s| s[1]) else { return Ok(None) };
    Ok(series.iter().map(|s| (s[1] - pad) * scale).reduce(f64::max))
}

/// The log's highest vertical speed, m/s; a reading past [`GLITCH_SPEED_M_S`] is an instrument's
/// glitch (the RRC3's last row), left out.
pub fn top_vertical_speed_m_s(log: &LogSpec) -> Result<Option<f64>> {
    let Some(column) = &log.vertical_speed_column else { return Ok(None) };
    let text = read_text(&rocketpy_data_dir().join(&log.file))?;
    let series = read_column(&text, &log.file, &log.time_column, column, 1)?;
    Ok(series.iter().map(|s| s[1]).filter(|v| v.abs() <= GLITCH_SPEED_M_S).reduce(f64::max))
}

/// The drag coefficient the accelerometer measured at one time of the coast.
#[derive(Debug, Clone, Copy)]
pub struct CoastDrag {
    /// Time in the log, s.
    pub time_s: f64,
    /// The log's speed over the speed of sound there.
    pub mach: f64,
    /// `C_D` from the accelerometer, on the rocket's reference area. The log's speed is vertical,
    /// below the airspeed on a path that leans, so this is an upper bound.
    pub measured_cd: f64,
    /// The log's height there above sea level, m.
    pub height_m: f64,
}

/// The coast's drag coefficients from the log's accelerometer, speed and pressure, for a rocket
/// of `coast_mass_kg` and `reference_area_m2` in `environment`'s air.
pub fn coast_drag(
    spec: &RocketSpec,
    environment: &Environment,
    coast_mass_kg: f64,
    reference_area_m2: f64,
) -> Result<Vec<CoastDrag>> {
    let Some(log) = &spec.log else { return Ok(Vec::new()) };
    let Some(coast) = &log.coast else { return Ok(Vec::new()) };
    let text = read_text(&rocketpy_data_dir().join(&log.file))?;
    let column = |name: &str| read_column(&text, &log.file, &log.time_column, name, 1);
    let (acceleration, speed, pressure) =
        (column(&coast.acceleration_column)?, column(&coast.speed_column)?, column(&coast.pressure_column)?);
    let height = column(&log.altitude_column)?;
    let Some(&[top_t, _]) = speed.iter().max_by(|a, b| a[1].total_cmp(&b[1])) else { return Ok(Vec::new()) };
    let pad_reading = STANDARD_GRAVITY_M_S2 * spec.launch.inclination_deg.to_radians().sin();
    let mut out = Vec::new();
    let mut t = (top_t + 0.5).ceil();
    loop {
        let v = value_at(&speed, t);
        if v < COAST_MIN_SPEED_M_S || t > speed[speed.len() - 1][0] {
            break;
        }
        // The accelerometer averaged over half a second, as its noise is the largest.
        let window: Vec<f64> = acceleration.iter().filter(|s| (s[0] - t).abs() <= 0.25).map(|s| s[1]).collect();
        let a = window.iter().sum::<f64>() / window.len().max(1) as f64;
        let height_m = spec.launch.elevation_m + value_at(&height, t);
        let temperature_k = environment.atmosphere().air(&AtmosphereContext { height_m })?.temperature_k;
        let (mach, measured_cd) =
            coast_cd(coast_mass_kg, a + pad_reading, value_at(&pressure, t), temperature_k, v, reference_area_m2);
        out.push(CoastDrag { time_s: t, mach, measured_cd, height_m });
        t += 1.0;
    }
    Ok(out)
}

/// Mach number and drag coefficient on the coast of a rocket of `mass_kg` whose accelerometer
/// reads `specific_force_m_s2` along its axis (negative: the drag slows it), at `speed_m_s` in
/// air of `pressure_pa` and `temperature_k`.
fn coast_cd(
    mass_kg: f64,
    specific_force_m_s2: f64,
    pressure_pa: f64,
    temperature_k: f64,
    speed_m_s: f64,
    reference_area_m2: f64,
) -> (f64, f64) {
    let density = pressure_pa / (AIR_GAS_CONSTANT * temperature_k);
    let drag_n = -mass_kg * specific_force_m_s2;
    let mach = speed_m_s / (AIR_GAMMA * AIR_GAS_CONSTANT * temperature_k).sqrt();
    (mach, drag_n / (0.5 * density * speed_m_s * speed_m_s * reference_area_m2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_coasts_drag_is_newtons_second_law_over_the_dynamic_pressure() {
        // Sea-level standard air (101 325 Pa, 288.15 K: ρ = 1.2250 kg/m³, a = 340.29 m/s);
        // 20 kg slowed by 10 m/s² at 170.15 m/s on 0.01 m²: D = 200 N, q A = 177.3 N.
        let (mach, cd) = coast_cd(20.0, -10.0, 101_325.0, 288.15, 170.145, 0.01);
        assert!((mach - 0.5).abs() < 1e-4, "{mach}");
        let q = 0.5 * 1.225 * 170.145f64.powi(2);
        assert!((cd - 200.0 / (q * 0.01)).abs() < 1e-3 * cd, "{cd}");
        // No drag read, none measured.
        assert_eq!(coast_cd(20.0, 0.0, 101_325.0, 288.15, 170.0, 0.01).1, 0.0);
    }
}
