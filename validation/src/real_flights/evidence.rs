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
use hpr_formats::flight_log::{read_column, value_at, FlightLog, FOOT_M};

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

/// Half the span of the parabola fitted to a log's altitude for its vertical speed, s: wide
/// enough to average a barometer's noise, narrow against the boost's few seconds.
const SLOPE_HALF_WINDOW_S: f64 = 0.5;
/// The fewest samples such a window needs (a log at one sample a second has no such window).
const SLOPE_MIN_SAMPLES: usize = 5;
/// The span at the start of an accelerometer's record taken as its reading on the pad, s.
const PAD_READING_S: f64 = 0.1;

/// The log's top vertical speed on the ascent from its altitude, m/s: the largest slope at a
/// sample of the least-squares parabola through the samples within [`SLOPE_HALF_WINDOW_S`] of
/// it. A logged speed column or the altitude's sample-to-sample slope carries the barometer's
/// noise (Andromeda's column peaks 10% above its neighbours); a local fit averages it out.
/// `None` where the log is too sparse.
pub fn top_vertical_speed_from_altitude(log: &FlightLog) -> Option<f64> {
    let apogee_t = log.apogee()[0];
    vertical_speeds_from_altitude(log)
        .into_iter()
        .filter(|s| s[0] <= apogee_t && s[1].abs() <= GLITCH_SPEED_M_S)
        .map(|s| s[1])
        .reduce(f64::max)
}

/// The log's vertical speed from its altitude at each sample whose window is full on both
/// sides (a parabola fitted to one side and read at its end extrapolates): (time s, m/s).
pub fn vertical_speeds_from_altitude(log: &FlightLog) -> Vec<[f64; 2]> {
    log.samples
        .iter()
        .filter_map(|&[t, _]| {
            let window: Vec<[f64; 2]> = log
                .samples
                .iter()
                .filter(|s| (s[0] - t).abs() <= SLOPE_HALF_WINDOW_S)
                .map(|s| [s[0] - t, s[1]])
                .collect();
            let spans_both = window.first().is_some_and(|s| s[0] <= -0.8 * SLOPE_HALF_WINDOW_S)
                && window.last().is_some_and(|s| s[0] >= 0.8 * SLOPE_HALF_WINDOW_S);
            (spans_both && window.len() >= SLOPE_MIN_SAMPLES)
                .then(|| parabola_slope_at_zero(&window))
                .flatten()
                .map(|v| [t, v])
        })
        .collect()
}

/// The slope at x = 0 of the least-squares parabola through `points` (x, y): the normal
/// equations solved by Cramer's rule; `None` when they are singular.
fn parabola_slope_at_zero(points: &[[f64; 2]]) -> Option<f64> {
    let mut s = [0.0; 5];
    let mut r = [0.0; 3];
    for &[x, y] in points {
        let mut p = 1.0;
        for (k, sk) in s.iter_mut().enumerate() {
            *sk += p;
            if k < 3 {
                r[k] += p * y;
            }
            p *= x;
        }
    }
    let det3 = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let a = [[s[0], s[1], s[2]], [s[1], s[2], s[3]], [s[2], s[3], s[4]]];
    let det = det3(a);
    if det.abs() < 1e-12 {
        return None;
    }
    let mut b = a;
    for (row, rk) in b.iter_mut().zip(r) {
        row[1] = rk;
    }
    Some(det3(b) / det)
}

/// The top speed the log's accelerometer gives, m/s: its reading less its mean over the first
/// [`PAD_READING_S`] (the pad's, gravity and the instrument's offset together), integrated by
/// trapezoids from the start. Along the axis that is the speed along the axis, neglecting the
/// small turn of gravity's component as the path leans; for a vertical acceleration it is the
/// vertical speed. `None` where the log has no accelerometer.
pub fn top_speed_from_accelerometer(log: &LogSpec) -> Result<Option<f64>> {
    let Some(accelerometer) = &log.accelerometer else { return Ok(None) };
    let text = read_text(&rocketpy_data_dir().join(&log.file))?;
    let series = read_column(&text, &log.file, &accelerometer.time_column, &accelerometer.column, 1)?;
    let scale = match accelerometer.unit.as_str() {
        "g" => STANDARD_GRAVITY_M_S2,
        "m/s2" => 1.0,
        other => {
            return Err(hpr_api::HprError::invalid(format!("an accelerometer's unit is `g` or `m/s2`, got `{other}`")))
        }
    };
    Ok(integrated_top_speed(&series, scale))
}

/// The largest running integral of `scale` × (reading − the mean reading over the first
/// [`PAD_READING_S`]).
fn integrated_top_speed(series: &[[f64; 2]], scale: f64) -> Option<f64> {
    let start = series.first()?[0];
    let pad: Vec<f64> = series.iter().take_while(|s| s[0] <= start + PAD_READING_S).map(|s| s[1]).collect();
    let pad_reading = pad.iter().sum::<f64>() / pad.len() as f64;
    let mut speed: f64 = 0.0;
    let mut top: f64 = 0.0;
    for w in series.windows(2) {
        speed += 0.5 * scale * (w[0][1] + w[1][1] - 2.0 * pad_reading) * (w[1][0] - w[0][0]);
        top = top.max(speed);
    }
    Some(top)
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
    /// The power of the path's sine that takes `measured_cd` to the C_D along the path: 2 for an
    /// axial accelerometer (the drag is read whole, the speed low by sin γ), 1 for a vertical
    /// one (the drag's vertical part is read, low by sin γ as well).
    pub path_sine_power: i32,
    /// The log's height there above sea level, m.
    pub height_m: f64,
}

/// The coast's drag coefficients from the log's accelerometer, speed and pressure, for a rocket
/// of `coast_mass_kg` and `reference_area_m2` in `environment`'s air. An axial accelerometer
/// zeroed on the pad reads the drag over the mass less `g sin θ_rail`; a vertical acceleration
/// is gravity and the drag's vertical part, gravity taken as
/// the environment's (the instrument's own offset, a tenth of a m/s² on Halcyon's near its
/// apogee, stays in: the coast is read above 100 m/s, where the drag is ten times that).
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
    let acceleration = column(&coast.acceleration_column)?;
    let altitude = super::log::read(log)?;
    let speed = match &coast.speed_column {
        Some(name) => column(name)?,
        None => vertical_speeds_from_altitude(&altitude),
    };
    let pressure = coast.pressure_column.as_deref().map(column).transpose()?;
    let vertical = coast.axis.as_deref() == Some("vertical");
    // What the accelerometer reads with no drag: gravity's vertical part, or on the pad's axis.
    let drag_free_reading = |height_above_pad_m: f64| -> Result<f64> {
        if vertical {
            let context = hpr_api::GravityContext {
                site: environment.site(),
                position_enu_m: hpr_api::Vector3::new(0.0, 0.0, height_above_pad_m),
            };
            Ok(environment.gravity().acceleration_enu_m_s2(&context)?.z)
        } else {
            Ok(-STANDARD_GRAVITY_M_S2 * spec.launch.inclination_deg.to_radians().sin())
        }
    };
    let ascent_end = altitude.apogee()[0];
    let Some(&[top_t, _]) =
        speed.iter().filter(|s| s[0] <= ascent_end && s[1] <= GLITCH_SPEED_M_S).max_by(|a, b| a[1].total_cmp(&b[1]))
    else {
        return Ok(Vec::new());
    };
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
        let above_pad_m = value_at(&altitude.samples, t);
        let height_m = spec.launch.elevation_m + above_pad_m;
        let air = environment.atmosphere().air(&AtmosphereContext { height_m })?;
        let pressure_pa = pressure.as_ref().map_or(air.pressure_pa, |p| value_at(p, t));
        let (mach, measured_cd) = coast_cd(
            coast_mass_kg,
            a - drag_free_reading(above_pad_m)?,
            pressure_pa,
            air.temperature_k,
            v,
            reference_area_m2,
        );
        out.push(CoastDrag { time_s: t, mach, measured_cd, path_sine_power: if vertical { 1 } else { 2 }, height_m });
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
    fn a_parabolas_slope_is_found_through_noise() {
        // h = 3 + 40 t + 5 t² sampled at t = -0.5..0.5: the slope at 0 is 40.
        let points: Vec<[f64; 2]> = (0..11)
            .map(|i| {
                let t = -0.5 + 0.1 * f64::from(i);
                [t, 3.0 + 40.0 * t + 5.0 * t * t + if i % 2 == 0 { 0.3 } else { -0.3 }]
            })
            .collect();
        let slope = parabola_slope_at_zero(&points).unwrap();
        assert!((slope - 40.0).abs() < 0.5, "{slope}");
        assert!(parabola_slope_at_zero(&[[0.0, 1.0], [0.0, 2.0], [0.0, 3.0]]).is_none());
        // A climb at 10 + 20 t m/s to apogee at 2 s (then down): its top speed, 50 m/s at 2 s, less
        // the window's lean past the top.
        let samples: Vec<[f64; 2]> = (0..=400)
            .map(|i| {
                let t = 0.01 * f64::from(i);
                [t, if t <= 2.0 { 10.0 * t + 10.0 * t * t } else { 60.0 - 5.0 * (t - 2.0).powi(2) }]
            })
            .collect();
        let top = top_vertical_speed_from_altitude(&FlightLog { samples, glitches: 0 }).unwrap();
        assert!(top > 40.0 && top < 50.0, "{top}");
    }

    #[test]
    fn an_accelerometer_is_integrated_from_its_pad_reading() {
        // 0.9 g on the pad (an offset), then 5 g more for 2 s, then 1 g less: top 10 g·s.
        let series: Vec<[f64; 2]> = (0..=400)
            .map(|i| {
                let t = 0.01 * f64::from(i);
                [
                    t,
                    0.9 + if t > 0.5 && t <= 2.5 {
                        5.0
                    } else if t > 2.5 {
                        -1.0
                    } else {
                        0.0
                    },
                ]
            })
            .collect();
        let top = integrated_top_speed(&series, STANDARD_GRAVITY_M_S2).unwrap();
        assert!((top - 10.0 * STANDARD_GRAVITY_M_S2).abs() < 0.1, "{top}");
        assert!(integrated_top_speed(&[], 1.0).is_none());
    }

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
