//! The drag that best matches a flight log with a correction that changes with the Mach number:
//! C_D0 times `scale + slope·(M − M_ref)`, both found from the log's ascent, with their
//! uncertainties. The fit is made about the mean Mach number of the ascent compared, and the
//! scale is then given at the Mach number where it is best known, `M_ref`, where it and the
//! slope are uncorrelated: however narrow the log's range of speeds, the scale there is known
//! about as well as a single scale is.
//!
//! A single scale ([`crate::flight_log::fit_drag`]) says how far a drag curve is off on the
//! whole; a log of a flight that reaches high subsonic or transonic speeds also says whether it
//! is off more at its fast boost than at its slow coast. The two numbers are found by
//! Levenberg-Marquardt least squares on the altitude residuals (K. Levenberg, Q. Appl. Math. 2,
//! 164, 1944; D. W. Marquardt, J. SIAM 11, 431, 1963), each residual the flight's altitude less
//! the log's at one log sample of the ascent, and their covariance is σ² (JᵀJ)⁻¹ with σ² the
//! residuals' variance: a lower bound, since a log's errors are correlated in time.

use std::sync::Arc;

use hpr_api::{HprError, Result};
use hpr_engine::airframe::Airframe;
use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_engine::monte_carlo::scaled_models::MachScaledDrag;

use crate::flight_log::{ascent, compare_ascent, time_offset, value_at, FlightLog, LogComparison};

/// A Mach-dependent drag correction fitted to a log: C_D0 times `scale + slope_per_mach · (M −
/// reference_mach)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MachDragFit {
    /// The Mach number the scale is given at: where it is best known (and uncorrelated with
    /// the slope), within the Mach range flown.
    pub reference_mach: f64,
    /// The factor on C_D0 at the reference Mach number.
    pub scale: f64,
    /// Its growth per unit of Mach number.
    pub slope_per_mach: f64,
    /// The standard uncertainty of `scale`.
    pub scale_sd: f64,
    /// The standard uncertainty of `slope_per_mach`.
    pub slope_sd: f64,
    /// The correlation of the two (0 but where the best-known Mach number lies outside the
    /// range flown).
    pub correlation: f64,
    /// The fitted flight's lowest and highest Mach number over the ascent: the correction is
    /// measured there only.
    pub mach_range: [f64; 2],
    /// The comparison at the fitted correction.
    pub comparison: LogComparison,
    /// Flights flown to find it.
    pub flights: usize,
}

/// The step each parameter is moved by for the Jacobian.
const STEP: f64 = 0.01;
/// The most Levenberg-Marquardt iterations.
const MAX_ITERATIONS: usize = 20;

/// Finds `scale` and `slope_per_mach` that make the flight of `airframe` match `log` best.
/// `options.drag`, when given, is corrected; otherwise the airframe's own drag is.
pub fn fit_drag_mach(
    airframe: &dyn Airframe,
    environment: &Environment,
    rail_length_m: f64,
    options: &FlightOptions,
    log: &FlightLog,
) -> Result<MachDragFit> {
    let mut flights = 0;
    let base = options.drag.clone().unwrap_or_else(|| airframe.own_drag());
    let mut fly = |p: [f64; 2], reference_mach: f64| -> Result<Flight> {
        flights += 1;
        let mut options = options.clone();
        options.interval_s = options.interval_s.or(Some(0.05));
        let (scale, slope_per_mach) = (p[0] - p[1] * reference_mach, p[1]);
        options.drag = Some(Arc::new(MachScaledDrag { inner: Arc::clone(&base), scale, slope_per_mach }));
        Flight::new(airframe, environment, rail_length_m, options)
    };
    // The log samples compared, chosen once (at the uncorrected drag) so every residual vector
    // has the same samples, and their mean Mach number.
    let [apogee_t, _] = log.apogee();
    let uncorrected = fly([1.0, 0.0], 0.0)?;
    let first = ascent(&uncorrected)?;
    let offset = time_offset(log, &first)?;
    let samples: Vec<[f64; 2]> = log.samples.iter().copied().filter(|s| s[0] >= offset && s[0] <= apogee_t).collect();
    let machs: Vec<[f64; 2]> =
        uncorrected.column("time_s")?.into_iter().zip(uncorrected.column("mach")?).map(|(t, m)| [t, m]).collect();
    let reference_mach =
        samples.iter().map(|s| value_at(&machs, s[0] - offset)).sum::<f64>() / samples.len().max(1) as f64;
    let mut fly = |p: [f64; 2]| fly(p, reference_mach);
    if samples.len() < 3 {
        return Err(HprError::invalid(format!(
            "a Mach-dependent drag fit needs at least 3 log samples on the ascent, got {}",
            samples.len()
        )));
    }
    let residuals_of = |ascent: &[[f64; 2]]| -> Result<Vec<f64>> {
        let offset = time_offset(log, ascent)?;
        Ok(samples.iter().map(|s| value_at(ascent, s[0] - offset) - s[1]).collect())
    };
    let cost = |r: &[f64]| r.iter().map(|x| x * x).sum::<f64>();
    let mut p = [1.0, 0.0];
    let mut r = residuals_of(&first)?;
    let mut lambda = 1e-3;
    let mut normal = [[0.0; 2]; 2];
    for _ in 0..MAX_ITERATIONS {
        let mut jacobian = [vec![0.0; r.len()], vec![0.0; r.len()]];
        for (j, column) in jacobian.iter_mut().enumerate() {
            let mut q = p;
            q[j] += STEP;
            let moved = residuals_of(&ascent(&fly(q)?)?)?;
            for (c, (m, r0)) in column.iter_mut().zip(moved.iter().zip(&r)) {
                *c = (m - r0) / STEP;
            }
        }
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        normal = [
            [dot(&jacobian[0], &jacobian[0]), dot(&jacobian[0], &jacobian[1])],
            [dot(&jacobian[1], &jacobian[0]), dot(&jacobian[1], &jacobian[1])],
        ];
        let gradient = [dot(&jacobian[0], &r), dot(&jacobian[1], &r)];
        let mut accepted = None;
        while lambda < 1e8 {
            let a = [[normal[0][0] * (1.0 + lambda), normal[0][1]], [normal[1][0], normal[1][1] * (1.0 + lambda)]];
            let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
            let step = [
                -(a[1][1] * gradient[0] - a[0][1] * gradient[1]) / det,
                -(a[0][0] * gradient[1] - a[1][0] * gradient[0]) / det,
            ];
            let q = [p[0] + step[0], p[1] + step[1]];
            if det.is_finite() && det != 0.0 && q[0] > 0.05 {
                let trial = residuals_of(&ascent(&fly(q)?)?)?;
                if cost(&trial) < cost(&r) {
                    accepted = Some((q, trial, step));
                    lambda = (lambda / 3.0).max(1e-9);
                    break;
                }
            }
            lambda *= 10.0;
        }
        let Some((q, trial, step)) = accepted else { break };
        (p, r) = (q, trial);
        if step[0].abs().max(step[1].abs()) < 1e-4 {
            break;
        }
    }
    let n = r.len() as f64;
    let variance = cost(&r) / (n - 2.0).max(1.0);
    let det = normal[0][0] * normal[1][1] - normal[0][1] * normal[1][0];
    let (var_scale, var_slope, covar) =
        (variance * normal[1][1] / det, variance * normal[0][0] / det, -variance * normal[0][1] / det);
    let best = fly(p)?;
    let climb = ascent(&best)?;
    let machs: Vec<f64> = best.column("mach")?.into_iter().take(climb.len()).collect();
    let mach_range = [machs.iter().copied().fold(f64::INFINITY, f64::min), machs.iter().copied().fold(0.0, f64::max)];
    // The factor is best known where its variance, var_a + d² var_b + 2 d cov at d = M − M_ref,
    // is least: d = −cov / var_b. Given there (within the Mach range flown), the scale and the
    // slope are uncorrelated.
    let shift = if var_slope > 0.0 { -covar / var_slope } else { 0.0 };
    let at_mach = (reference_mach + shift).clamp(mach_range[0], mach_range[1].max(mach_range[0]));
    let d = at_mach - reference_mach;
    let var_at = (var_scale + d * d * var_slope + 2.0 * d * covar).max(0.0);
    let covar_at = covar + d * var_slope;
    Ok(MachDragFit {
        reference_mach: at_mach,
        scale: p[0] + p[1] * d,
        slope_per_mach: p[1],
        scale_sd: var_at.sqrt(),
        slope_sd: var_slope.max(0.0).sqrt(),
        correlation: if var_at > 0.0 && var_slope > 0.0 { covar_at / (var_at * var_slope).sqrt() } else { 0.0 },
        mach_range,
        comparison: compare_ascent(log, &climb)?,
        flights,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A log made by flying the example rocket with its own drag times 0.9 + 0.3 M: the fit
    /// finds that correction again.
    #[test]
    fn a_logs_mach_dependent_drag_is_found_again() {
        let rocket = crate::example::rocket().unwrap();
        let environment = crate::example::environment().unwrap();
        let mut options = crate::example::flight_options();
        options.interval_s = Some(0.05);
        let truth = FlightOptions {
            drag: Some(Arc::new(MachScaledDrag { inner: rocket.own_drag(), scale: 0.9, slope_per_mach: 0.3 })),
            ..options.clone()
        };
        let flown = Flight::new(&rocket, &environment, 1.8, truth).unwrap();
        let log = FlightLog { samples: ascent(&flown).unwrap(), glitches: 0 };
        let fit = fit_drag_mach(&rocket, &environment, 1.8, &options, &log).unwrap();
        let at_zero = fit.scale - fit.slope_per_mach * fit.reference_mach;
        assert!((at_zero - 0.9).abs() < 0.01, "{fit:?}");
        assert!((fit.slope_per_mach - 0.3).abs() < 0.03, "{fit:?}");
        assert!(fit.reference_mach > 0.1 && fit.reference_mach < fit.mach_range[1], "{fit:?}");
        assert!(fit.comparison.altitude_rms_m < 0.5, "{fit:?}");
        assert!(fit.mach_range[1] > 0.3 && fit.mach_range[0] < 0.05, "{fit:?}");
        assert!(fit.correlation.abs() < 1e-6 && fit.scale_sd > 0.0 && fit.slope_sd > 0.0, "{fit:?}");
    }
}
