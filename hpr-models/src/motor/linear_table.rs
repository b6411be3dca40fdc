//! A rate given at points in time, linear between them, and its exact integral: a hybrid or
//! liquid motor's thrust and each tank's mass flow.

use hpr_api::{require_non_negative, HprError, Result};

/// `[time_s, value]` points with increasing times, the value linear between them and zero
/// before the first and from the last on; the integral from 0 s is exact (trapezoids, and
/// within a segment the area under a straight line).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearTable {
    times_s: Vec<f64>,
    values: Vec<f64>,
    /// The integral from the first point to each point.
    cumulative: Vec<f64>,
}

impl LinearTable {
    /// Checks the points (`what` names one in errors: `"thrust point"`, `"tank `ox`'s flow
    /// point"`; `unit` is the value's) and builds the table. Times must be zero or more and
    /// increase; values must be finite and zero or more; at least one point.
    pub fn new(points: &[[f64; 2]], what: &str, unit: &str) -> Result<Self> {
        if points.is_empty() {
            return Err(HprError::invalid(format!("{what}s: expected at least one point, got none")));
        }
        let mut previous_s = f64::NEG_INFINITY;
        for (index, [time_s, value]) in points.iter().copied().enumerate() {
            let number = index + 1;
            require_non_negative(&format!("{what} {number}'s time"), time_s, "s")?;
            require_non_negative(&format!("{what} {number}'s value"), value, unit)?;
            if time_s <= previous_s {
                return Err(HprError::invalid(format!(
                    "{what} {number}: expected a time after the previous point's {previous_s} s, got {time_s} s"
                )));
            }
            previous_s = time_s;
        }
        let times_s: Vec<f64> = points.iter().map(|p| p[0]).collect();
        let values: Vec<f64> = points.iter().map(|p| p[1]).collect();
        let mut cumulative = vec![0.0];
        for i in 1..times_s.len() {
            let area = 0.5 * (values[i] + values[i - 1]) * (times_s[i] - times_s[i - 1]);
            cumulative.push(cumulative[i - 1] + area);
        }
        Ok(Self { times_s, values, cumulative })
    }

    /// The points' times, s.
    pub fn times_s(&self) -> &[f64] {
        &self.times_s
    }

    /// The last point's time, s.
    pub fn end_s(&self) -> f64 {
        self.times_s[self.times_s.len() - 1]
    }

    /// The integral over all time.
    pub fn total(&self) -> f64 {
        self.cumulative[self.cumulative.len() - 1]
    }

    /// The value at `time_s` (zero before the first point and from the last on) and the
    /// integral up to it.
    pub fn at(&self, time_s: f64) -> (f64, f64) {
        if time_s < self.times_s[0] {
            return (0.0, 0.0);
        }
        if time_s >= self.end_s() {
            return (0.0, self.total());
        }
        let i = self.times_s.partition_point(|&t| t <= time_s) - 1;
        let (t0, t1) = (self.times_s[i], self.times_s[i + 1]);
        let value = self.values[i] + (self.values[i + 1] - self.values[i]) * (time_s - t0) / (t1 - t0);
        (value, self.cumulative[i] + 0.5 * (self.values[i] + value) * (time_s - t0))
    }
}

#[cfg(test)]
mod tests {
    use super::LinearTable;

    #[test]
    fn values_are_linear_and_the_integral_exact() {
        let table = LinearTable::new(&[[1.0, 2.0], [3.0, 4.0]], "point", "N").unwrap();
        assert_eq!(table.at(0.5), (0.0, 0.0));
        let (value, integral) = table.at(2.0);
        assert!((value - 3.0).abs() < 1e-12);
        assert!((integral - 2.5).abs() < 1e-12);
        assert_eq!(table.at(3.0), (0.0, 6.0));
        assert_eq!(table.total(), 6.0);
    }

    #[test]
    fn bad_points_are_refused_by_name() {
        let error = LinearTable::new(&[[0.0, 1.0], [0.0, 1.0]], "flow point", "kg/s").unwrap_err().to_string();
        assert_eq!(error, "flow point 2: expected a time after the previous point's 0 s, got 0 s");
        let error = LinearTable::new(&[[0.0, -1.0]], "flow point", "kg/s").unwrap_err().to_string();
        assert_eq!(error, "flow point 1's value must be a finite number, zero or more, got -1 kg/s");
        assert!(LinearTable::new(&[], "flow point", "kg/s").is_err());
    }
}
