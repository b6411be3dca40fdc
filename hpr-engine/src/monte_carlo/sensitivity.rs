//! Which scattered input moves each outcome, and how much of its spread it explains.
//!
//! Over the flights that flew, each outcome `y` (apogee, top speed, rail exit speed, the
//! landing's east, north and distance) is fitted by ordinary least squares as a plane in the
//! scattered inputs `x_j` (each drawn column whose values vary): `y ≈ b_0 + Σ b_j x_j`. This is
//! the first-order (linear) sensitivity analysis of a Monte Carlo: `b_j` is the outcome's slope
//! in input `j` with the others held, `b_j σ_j` what one standard deviation of the input moves
//! it, and `(b_j σ_j)² / var(y)` the share of the outcome's variance the input explains if the
//! inputs are independent (they are drawn so). What the plane leaves (`1 − R²`) is the share
//! the linear model does not explain: curvature, interactions and inputs not scattered. The
//! ensemble member a flight flew is a label, not a quantity (member 2 is not twice member 1), so
//! it is left out of the plane, and what the members move falls into that share.
//! Confidence is the slope's 95% interval, `b_j ± t·se(b_j)`, from the residual variance and
//! `(XᵀX)⁻¹` (Montgomery, Peck and Vining, *Introduction to Linear Regression Analysis*, 5th
//! ed., §3.3), with the normal quantile 1.96 for `t` (the runs are large: with 100 flights and
//! a dozen inputs the t quantile is 1.99). The book's Monte Carlo chapter explains how to read
//! the table.
//!
//! The sums are gathered one flight at a time in index order (the co-moment update of Welford
//! 1962, Technometrics 4(3):419-420, extended to pairs), so a run streamed to a file and never
//! held gives the same table, and the table is the same bit for bit on any number of threads.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::drawn::ENSEMBLE_MEMBER;

/// The outcomes a sensitivity table explains, by column name.
pub const SENSITIVITY_OUTCOMES: [&str; 6] =
    ["apogee_m", "max_speed_m_s", "rail_exit_speed_m_s", "landing_east_m", "landing_north_m", "landing_distance_m"];

/// The normal distribution's two-sided 95% quantile.
const Z_95: f64 = 1.959_963_984_540_054;

/// One input's effect on one outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputEffect {
    /// The input's column name (`drag_scale`, `motor_1_impulse_scale`, ...).
    pub input: String,
    /// The outcome's change per unit of the input (the outcome's unit over the input's).
    pub coefficient: f64,
    /// The coefficient's standard error.
    pub standard_error: f64,
    /// Half the coefficient's 95% confidence interval.
    pub ci95: f64,
    /// The input's sample standard deviation over the run.
    pub input_sd: f64,
    /// What one standard deviation of the input moves the outcome: `coefficient · input_sd`.
    pub effect_of_one_sd: f64,
    /// The share of the outcome's variance the input explains, 0 to 1.
    pub variance_share: f64,
}

/// How the scattered inputs move one outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OutcomeSensitivity {
    /// The outcome's column name.
    pub outcome: String,
    /// The outcome's mean over the flights that flew.
    pub mean: f64,
    /// Its sample standard deviation.
    pub sd: f64,
    /// Each scattered input, largest share first.
    pub inputs: Vec<InputEffect>,
    /// The share of the variance the plane leaves (`1 − R²`): curvature, interactions, noise.
    pub unexplained_share: f64,
}

/// A run's sensitivity table: every outcome of [`SENSITIVITY_OUTCOMES`] the run has.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    /// How many flights went in (those that flew).
    pub flights: usize,
    /// The scattered inputs, in the run's column order.
    pub inputs: Vec<String>,
    /// One entry an outcome, in the order of [`SENSITIVITY_OUTCOMES`]; empty when fewer
    /// flights flew than the fit has unknowns (inputs + 2).
    pub outcomes: Vec<OutcomeSensitivity>,
}

/// Running means and co-moments of the inputs and outcomes, fed one flight at a time.
#[derive(Debug, Clone)]
pub struct SensitivityAccumulator {
    input_names: Vec<String>,
    outcome_names: Vec<String>,
    /// Where each outcome is in a flight's outcome values.
    outcome_slots: Vec<usize>,
    count: usize,
    mean: Vec<f64>,
    /// Σ (z − mean)(z − mean)ᵀ over the flights, row-major, z = inputs then outcomes.
    comoment: Vec<f64>,
}

impl SensitivityAccumulator {
    /// An empty accumulator for a run with these input and outcome columns.
    pub fn new(input_columns: &[String], outcome_columns: &[String]) -> Self {
        let (outcome_names, outcome_slots): (Vec<String>, Vec<usize>) = SENSITIVITY_OUTCOMES
            .iter()
            .filter_map(|name| outcome_columns.iter().position(|c| c == name).map(|slot| (name.to_string(), slot)))
            .unzip();
        let width = input_columns.len() + outcome_names.len();
        Self {
            input_names: input_columns.to_vec(),
            outcome_names,
            outcome_slots,
            count: 0,
            mean: vec![0.0; width],
            comoment: vec![0.0; width * width],
        }
    }

    /// Adds one flight: its drawn inputs and outcomes. A flight with an outcome not finite (a
    /// failed flight's NaN) is left out; an input not finite (the delay of a motor that has
    /// none, NaN in every flight) counts as 0, the same in every flight, so unscattered.
    pub fn add(&mut self, inputs: &[f64], outcomes: &[f64]) {
        let outcomes = self.outcome_slots.iter().map(|&s| outcomes[s]);
        if outcomes.clone().any(|v| !v.is_finite()) {
            return;
        }
        let z: Vec<f64> = inputs.iter().map(|&v| if v.is_finite() { v } else { 0.0 }).chain(outcomes).collect();
        self.count += 1;
        let n = self.count as f64;
        let width = z.len();
        let deviation: Vec<f64> = z.iter().zip(&self.mean).map(|(v, m)| v - m).collect();
        for (mean, d) in self.mean.iter_mut().zip(&deviation) {
            *mean += d / n;
        }
        // (z − new mean)(z − old mean) = (n − 1)/n d dᵀ, written so the matrix stays symmetric.
        let weight = (n - 1.0) / n;
        for i in 0..width {
            for j in 0..width {
                self.comoment[i * width + j] += deviation[i] * deviation[j] * weight;
            }
        }
    }

    /// The table of the flights added so far.
    pub fn sensitivity(&self) -> Sensitivity {
        let width = self.mean.len();
        let p_all = self.input_names.len();
        let c = |i: usize, j: usize| self.comoment[i * width + j];
        // Only inputs that varied can be fitted (an unscattered input is one number).
        let scattered: Vec<usize> =
            (0..p_all).filter(|&j| c(j, j) > 0.0 && self.input_names[j] != ENSEMBLE_MEMBER).collect();
        let inputs: Vec<String> = scattered.iter().map(|&j| self.input_names[j].clone()).collect();
        let p = scattered.len();
        let mut table = Sensitivity { flights: self.count, inputs, outcomes: Vec::new() };
        if self.count < p + 2 {
            return table;
        }
        let dof = (self.count - p - 1) as f64;
        let sxx = DMatrix::from_fn(p, p, |a, b| c(scattered[a], scattered[b]));
        let Some(sxx_inverse) = sxx.clone().try_inverse() else {
            return table;
        };
        let variance_divisor = (self.count - 1) as f64;
        for (k, name) in self.outcome_names.iter().enumerate() {
            let y = p_all + k;
            let syy = c(y, y);
            let sxy = DVector::from_fn(p, |a, _| c(scattered[a], y));
            let b = &sxx_inverse * &sxy;
            let residual = (syy - b.dot(&sxy)).max(0.0);
            let sigma2 = residual / dof;
            let mut effects: Vec<InputEffect> = scattered
                .iter()
                .enumerate()
                .map(|(a, &j)| {
                    let standard_error = (sigma2 * sxx_inverse[(a, a)]).max(0.0).sqrt();
                    let input_sd = (c(j, j) / variance_divisor).sqrt();
                    InputEffect {
                        input: self.input_names[j].clone(),
                        coefficient: b[a],
                        standard_error,
                        ci95: Z_95 * standard_error,
                        input_sd,
                        effect_of_one_sd: b[a] * input_sd,
                        variance_share: if syy > 0.0 { b[a] * b[a] * c(j, j) / syy } else { f64::NAN },
                    }
                })
                .collect();
            effects.sort_by(|l, r| r.variance_share.total_cmp(&l.variance_share));
            table.outcomes.push(OutcomeSensitivity {
                outcome: name.clone(),
                mean: self.mean[y],
                sd: (syy / variance_divisor).sqrt(),
                inputs: effects,
                unexplained_share: if syy > 0.0 { residual / syy } else { f64::NAN },
            });
        }
        table
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::monte_carlo::draws::FlightRng;

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn a_known_plane_is_recovered_with_its_shares_and_confidence() {
        // y = 3 + 2 a − 5 b + noise(0.5), a ~ N(0, 1), b ~ N(0, 0.2), c constant (not scattered).
        let mut accumulator = SensitivityAccumulator::new(&names(&["a", "b", "c"]), &names(&["apogee_m"]));
        let mut rng = FlightRng::new(5, 0);
        for _ in 0..20_000 {
            let (a, b) = (rng.standard_normal(), 0.2 * rng.standard_normal());
            let y = 3.0 + 2.0 * a - 5.0 * b + 0.5 * rng.standard_normal();
            accumulator.add(&[a, b, 7.0], &[y]);
        }
        let table = accumulator.sensitivity();
        assert_eq!(table.inputs, names(&["a", "b"]));
        let apogee = &table.outcomes[0];
        let (a, b) = (&apogee.inputs[0], &apogee.inputs[1]);
        assert_eq!((a.input.as_str(), b.input.as_str()), ("a", "b"));
        // The slopes lie within their 95% intervals of the truth, which are about 1/sqrt(n) wide.
        assert!((a.coefficient - 2.0).abs() < a.ci95 * 1.5, "{a:?}");
        assert!((b.coefficient + 5.0).abs() < b.ci95 * 1.5, "{b:?}");
        assert!((a.standard_error - 0.5 / 20_000_f64.sqrt()).abs() < 1e-4);
        // Variances: 4 from a, 1 from b, 0.25 of noise, of 5.25 in all.
        assert!((a.variance_share - 4.0 / 5.25).abs() < 0.01, "{}", a.variance_share);
        assert!((b.variance_share - 1.0 / 5.25).abs() < 0.01, "{}", b.variance_share);
        assert!((apogee.unexplained_share - 0.25 / 5.25).abs() < 0.005);
        assert!((apogee.mean - 3.0).abs() < 0.05);
    }

    #[test]
    fn the_moments_are_those_of_the_data_and_failed_flights_are_left_out() {
        let mut accumulator = SensitivityAccumulator::new(&names(&["x"]), &names(&["max_speed_m_s"]));
        for (x, y) in [(1.0, 2.0), (2.0, 4.5), (3.0, 5.5), (4.0, 8.0)] {
            accumulator.add(&[x], &[y]);
        }
        accumulator.add(&[5.0], &[f64::NAN]);
        let table = accumulator.sensitivity();
        assert_eq!(table.flights, 4);
        // Least squares through (1,2) (2,4.5) (3,5.5) (4,8): slope 1.9.
        let speed = &table.outcomes[0];
        assert!((speed.inputs[0].coefficient - 1.9).abs() < 1e-12);
        assert!((speed.mean - 5.0).abs() < 1e-12);
    }

    #[test]
    fn too_few_flights_give_no_fit_rather_than_a_wrong_one() {
        let mut accumulator = SensitivityAccumulator::new(&names(&["x", "y"]), &names(&["apogee_m"]));
        accumulator.add(&[1.0, 2.0], &[3.0]);
        accumulator.add(&[2.0, 1.0], &[4.0]);
        let table = accumulator.sensitivity();
        assert_eq!(table.flights, 2);
        assert!(table.outcomes.is_empty());
    }
}
