//! A drag coefficient against Mach number, linear between rows and flat beyond them.

use hpr_api::{HprError, Result};

use crate::bracket::{bracket, Bracket};

/// C_D against Mach number: rows with strictly increasing Mach (zero or more) and finite drag
/// coefficients (zero or more), at least one. Between rows the coefficient is interpolated
/// linearly; below the first row and above the last it is held at that row's value, since a
/// measured or computed table says nothing past its ends and a flat extension neither invents a
/// trend nor turns negative. Kept as two columns so a look-up is one binary search, or, on rows
/// evenly spaced in Mach (as exported curves mostly are), one division and a check of the row
/// it names.
#[derive(Debug, Clone, PartialEq)]
pub struct DragCurve {
    mach: Vec<f64>,
    cd: Vec<f64>,
    /// dC_D/dMach of the segment starting at each row (the last is 0), divided once here so
    /// a look-up only multiplies.
    slopes: Vec<f64>,
    /// Rows per unit of Mach when the rows are evenly spaced (to a millionth of their
    /// spacing), else 0: the row a Mach number lies in is then guessed, and the guess checked
    /// against the rows, so the look-up finds the row the binary search finds.
    rows_per_mach: f64,
}

/// How far from even spacing rows may be for the look-up to guess the row, as a fraction of
/// the spacing (a guess off by one row is corrected by the check; this keeps it within one).
const EVEN_SPACING: f64 = 1e-6;

impl DragCurve {
    /// The curve through `rows` of `[mach, cd]`; `name` says which curve in errors (`power_off`).
    pub fn new(name: &str, rows: &[[f64; 2]]) -> Result<Self> {
        if rows.is_empty() {
            return Err(HprError::invalid(format!(
                "the {name} drag curve needs at least one [mach, cd] row, got none"
            )));
        }
        for (index, [mach, cd]) in rows.iter().copied().enumerate() {
            check_row(mach, cd).map_err(|problem| HprError::invalid(format!("{name} row {index}: {problem}")))?;
            if index > 0 && mach <= rows[index - 1][0] {
                return Err(HprError::invalid(format!(
                    "{name} row {index}: mach must increase from row to row, got {mach} after {}",
                    rows[index - 1][0]
                )));
            }
        }
        let slopes =
            rows.windows(2).map(|pair| (pair[1][1] - pair[0][1]) / (pair[1][0] - pair[0][0])).chain([0.0]).collect();
        let mach: Vec<f64> = rows.iter().map(|row| row[0]).collect();
        let rows_per_mach = even_spacing(&mach).map_or(0.0, |spacing| 1.0 / spacing);
        Ok(Self { mach, cd: rows.iter().map(|row| row[1]).collect(), slopes, rows_per_mach })
    }

    /// The coefficient at `mach` (finite, zero or more: the caller checks).
    pub fn at(&self, mach: f64) -> f64 {
        let row = match self.mach.as_slice() {
            [first, ..] if mach <= *first => return self.cd[0],
            [.., last] if mach >= *last => return self.cd[self.cd.len() - 1],
            _ if self.rows_per_mach > 0.0 => self.row_guessed(mach),
            _ => match bracket(&self.mach, mach) {
                Bracket::Inside(row) => row,
                Bracket::First => return self.cd[0],
                Bracket::Last => return self.cd[self.cd.len() - 1],
            },
        };
        self.cd[row] + self.slopes[row] * (mach - self.mach[row])
    }

    /// On evenly spaced rows, the last row at or below `mach` (first < mach < last): the row
    /// the spacing names, moved until it is the one.
    fn row_guessed(&self, mach: f64) -> usize {
        let last_segment = self.mach.len() - 2;
        // A cast of a number at or above zero; the guess is at most one row off.
        let mut row = (((mach - self.mach[0]) * self.rows_per_mach) as usize).min(last_segment);
        while row > 0 && self.mach[row] > mach {
            row -= 1;
        }
        while row < last_segment && self.mach[row + 1] <= mach {
            row += 1;
        }
        row
    }

    /// The rows, as given.
    pub fn rows(&self) -> Vec<[f64; 2]> {
        self.mach.iter().zip(&self.cd).map(|(&mach, &cd)| [mach, cd]).collect()
    }

    /// The Mach range the rows cover, first to last.
    pub fn mach_range(&self) -> (f64, f64) {
        (self.mach[0], self.mach[self.mach.len() - 1])
    }
}

/// The spacing of `mach` when its rows are evenly spaced (at least two rows), else None.
fn even_spacing(mach: &[f64]) -> Option<f64> {
    let (first, last) = (*mach.first()?, *mach.last()?);
    if mach.len() < 2 {
        return None;
    }
    let spacing = (last - first) / (mach.len() - 1) as f64;
    let even = mach.windows(2).all(|pair| ((pair[1] - pair[0]) - spacing).abs() <= EVEN_SPACING * spacing);
    even.then_some(spacing)
}

/// What is wrong with one row, if anything (shared with the CSV reader).
pub(crate) fn check_row(mach: f64, cd: f64) -> std::result::Result<(), String> {
    if !(mach.is_finite() && mach >= 0.0) {
        return Err(format!("mach must be a finite number, zero or more, got {mach}"));
    }
    if !(cd.is_finite() && cd >= 0.0) {
        return Err(format!("the drag coefficient must be a finite number, zero or more, got {cd}"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn evenly_spaced_rows_are_read_as_the_binary_search_reads_them() {
        // Calisto's kind of curve (rows 0.01 apart, spacing not exact in binary) and an uneven one.
        let even: Vec<[f64; 2]> =
            (1..=200).map(|i| [f64::from(i) * 0.01, 0.3 + 0.1 * (f64::from(i) * 0.07).sin()]).collect();
        let uneven: Vec<[f64; 2]> = (1..=50).map(|i| [f64::from(i * i) * 1e-3, 0.4 + 1e-3 * f64::from(i)]).collect();
        for rows in [even, uneven] {
            let curve = DragCurve::new("power_off", &rows).unwrap();
            let expected_even = rows.len() == 200;
            assert_eq!(curve.rows_per_mach > 0.0, expected_even);
            let mut mach = 0.0;
            while mach < 2.6 {
                let by_search = match bracket(&curve.mach, mach) {
                    Bracket::First => curve.cd[0],
                    Bracket::Last => curve.cd[curve.cd.len() - 1],
                    Bracket::Inside(row) => curve.cd[row] + curve.slopes[row] * (mach - curve.mach[row]),
                };
                assert_eq!(curve.at(mach).to_bits(), by_search.to_bits(), "at Mach {mach}");
                mach += 0.000_731;
            }
            // Each row's own Mach number, where the guess is most often one off.
            for &[row_mach, _] in &rows {
                let row = curve.mach.iter().position(|&m| m == row_mach).unwrap();
                if row + 1 < rows.len() && row > 0 {
                    assert_eq!(curve.at(row_mach), curve.cd[row], "at row {row}");
                }
            }
        }
    }

    #[test]
    fn linear_between_rows_and_flat_beyond() {
        let curve = DragCurve::new("power_off", &[[0.2, 0.5], [0.8, 0.5], [1.1, 0.8], [2.0, 0.6]]).unwrap();
        assert_eq!(curve.at(0.0), 0.5);
        assert_eq!(curve.at(0.5), 0.5);
        assert!((curve.at(0.95) - 0.65).abs() < 1e-15);
        assert_eq!(curve.at(1.1), 0.8);
        assert!((curve.at(1.55) - 0.7).abs() < 1e-15);
        assert_eq!(curve.at(2.0), 0.6);
        assert_eq!(curve.at(7.0), 0.6);
        assert_eq!(curve.mach_range(), (0.2, 2.0));
    }

    #[test]
    fn one_row_is_a_constant() {
        let curve = DragCurve::new("power_off", &[[0.3, 0.45]]).unwrap();
        for mach in [0.0, 0.3, 3.0] {
            assert_eq!(curve.at(mach), 0.45);
        }
    }

    #[test]
    fn bad_rows_say_which_and_why() {
        let message = |rows: &[[f64; 2]]| DragCurve::new("power_on", rows).unwrap_err().to_string();
        assert_eq!(message(&[]), "the power_on drag curve needs at least one [mach, cd] row, got none");
        assert_eq!(
            message(&[[0.0, 0.4], [0.5, 0.4], [0.5, 0.5]]),
            "power_on row 2: mach must increase from row to row, got 0.5 after 0.5"
        );
        assert_eq!(
            message(&[[0.0, -0.1]]),
            "power_on row 0: the drag coefficient must be a finite number, zero or more, got -0.1"
        );
        assert_eq!(message(&[[f64::NAN, 0.1]]), "power_on row 0: mach must be a finite number, zero or more, got NaN");
        assert_eq!(
            message(&[[0.1, 0.3], [-0.2, 0.1]]),
            "power_on row 1: mach must be a finite number, zero or more, got -0.2"
        );
    }
}
