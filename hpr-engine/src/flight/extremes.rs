//! The summary's extremes taken from the flight itself: every accepted step's end and every
//! event, and, where a largest value lies between two steps' ends, the step's continuous
//! extension searched for it (see the book's Flight metrics). The recording's rows play no part,
//! so the recording interval never moves a summary.

use super::integrator::{StateVector, Step};
use super::metrics::{RowExtremes, ACCELERATION_M_S2, DYNAMIC_PRESSURE_PA, MACH, SPEED_M_S};
use super::recording::Sample;

/// The columns whose largest value the summary gives, and which are searched for between steps.
const SEARCHED: [usize; 4] = [SPEED_M_S, MACH, DYNAMIC_PRESSURE_PA, ACCELERATION_M_S2];

/// A largest value is located to this, s: near a smooth maximum the value's error goes as the
/// square of the time's, far below any digit a summary prints.
pub(super) const SEARCH_TOLERANCE_S: f64 = 1e-6;
/// At most this many golden-section evaluations per search (a step of 5 s, the longest, comes
/// to the tolerance in 33).
const SEARCH_EVALUATIONS: usize = 40;

/// The step a point was reached by, and the step before it: a flight keeps its last two steps
/// (each written over the older), so a bracket is two references, never a copy.
#[derive(Debug, Clone, Copy)]
pub(super) struct Reached<'s> {
    /// The step that ended at the point (or was cut there by an event).
    pub step: &'s Step,
    /// The step accepted before it (the one that reached the point before, when that point was
    /// reached by a step).
    pub previous: &'s Step,
}

/// One point of the flight as the tracker keeps it: the searched columns' values, whether a
/// step led to it (none after an event at the same time) and that step's start, and whether
/// the equations may change after it (an event or a scheduled time), so no search reaches
/// across it.
#[derive(Debug, Clone, Copy)]
struct Point {
    values: [f64; SEARCHED.len()],
    reached_from_s: Option<f64>,
    boundary: bool,
}

impl Point {
    fn of(sample: &Sample, reached_from_s: Option<f64>, boundary: bool) -> Self {
        Self { values: SEARCHED.map(|column| sample.value(column)), reached_from_s, boundary }
    }
}

/// Two adjacent steps around a point where some column peaks, to be searched between the
/// point before and the point after.
#[derive(Debug, Clone, Copy)]
pub(super) struct Bracket<'s> {
    /// The step from the point before to the peak's point.
    first: &'s Step,
    /// The step from the peak's point to the point after.
    second: &'s Step,
    /// Which of [`SEARCHED`] peak there.
    peaking: [bool; SEARCHED.len()],
}

impl Bracket<'_> {
    /// The searched columns, each with the span to search.
    pub(super) fn searches(&self) -> impl Iterator<Item = (usize, f64, f64)> + '_ {
        let (lo, hi) = (self.first.t0, self.second.t1());
        SEARCHED.iter().zip(self.peaking).filter(|(_, peaks)| *peaks).map(move |(&column, _)| (column, lo, hi))
    }

    /// The state at `t`, from the step that holds it.
    pub(super) fn state_at(&self, t: f64) -> StateVector {
        if t <= self.first.t1() {
            self.first.interpolate(t)
        } else {
            self.second.interpolate(t)
        }
    }
}

/// The summary's extremes, gathered point by point through a flight.
#[derive(Debug, Clone, Default)]
pub(super) struct FlightExtremes {
    extremes: RowExtremes,
    before: Option<Point>,
    middle: Option<Point>,
}

impl FlightExtremes {
    /// The extremes so far.
    pub(super) fn extremes(&self) -> &RowExtremes {
        &self.extremes
    }

    /// Takes in a point between steps (`reached_by` the steps that ended there, if any), and
    /// hands back the bracket to search when the point before it is, for some column, the
    /// largest value yet and above both its neighbours.
    pub(super) fn add_point<'s>(
        &mut self,
        sample: &Sample,
        under_power: bool,
        reached_by: Option<Reached<'s>>,
        boundary: bool,
    ) -> Option<Bracket<'s>> {
        let next = Point::of(sample, reached_by.map(|r| r.step.t0), boundary);
        let bracket = self.peak_before(&next, reached_by);
        self.extremes.add(sample, under_power);
        self.before = self.middle.replace(next);
        bracket
    }

    /// Takes in a state inside a step, found by a search.
    pub(super) fn add_inside(&mut self, sample: &Sample, under_power: bool) {
        self.extremes.add(sample, under_power);
    }

    fn peak_before<'s>(&self, next: &Point, reached_by: Option<Reached<'s>>) -> Option<Bracket<'s>> {
        let (before, middle, reached) = (self.before.as_ref()?, self.middle.as_ref()?, reached_by?);
        let middle_from_s = middle.reached_from_s?;
        if middle.boundary {
            return None;
        }
        // The middle point was reached by the step before the next one's (every accepted step
        // ends at a point, so the two are the flight's last two steps).
        debug_assert_eq!(middle_from_s.to_bits(), reached.previous.t0.to_bits(), "the step before is the middle's");
        let mut peaking = [false; SEARCHED.len()];
        for (k, (peaks, &column)) in peaking.iter_mut().zip(&SEARCHED).enumerate() {
            let (b, m, n) = (before.values[k], middle.values[k], next.values[k]);
            let highest = self.extremes.best(column) == Some(m);
            *peaks = highest && m >= b && m >= n && (m > b || m > n);
        }
        peaking.contains(&true).then_some(Bracket { first: reached.previous, second: reached.step, peaking })
    }
}

/// The time in `[lo, hi]` where `value` is largest, by golden-section search (Kiefer, Proc. AMS
/// 4 (1953) 502–506), calling `value` at each time it tries; `value` answers NaN where it has
/// none. The caller keeps what each call finds, so the search need not return it.
pub(super) fn golden_section<E>(lo: f64, hi: f64, mut value: impl FnMut(f64) -> Result<f64, E>) -> Result<(), E> {
    let shrink = (5f64.sqrt() - 1.0) / 2.0;
    let or_lowest = |v: f64| if v.is_nan() { f64::NEG_INFINITY } else { v };
    let (mut a, mut b) = (lo, hi);
    let mut c = b - shrink * (b - a);
    let mut d = a + shrink * (b - a);
    let mut fc = or_lowest(value(c)?);
    let mut fd = or_lowest(value(d)?);
    for _ in 2..SEARCH_EVALUATIONS {
        if b - a <= SEARCH_TOLERANCE_S {
            break;
        }
        if fc >= fd {
            b = d;
            (d, fd) = (c, fc);
            c = b - shrink * (b - a);
            fc = or_lowest(value(c)?);
        } else {
            a = c;
            (c, fc) = (d, fd);
            d = a + shrink * (b - a);
            fd = or_lowest(value(d)?);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_search_finds_a_smooth_maximum_inside_its_span() {
        let mut best = (f64::NEG_INFINITY, 0.0);
        golden_section::<()>(0.0, 1.0, |t| {
            let v = -(t - 0.3141).powi(2);
            if v > best.0 {
                best = (v, t);
            }
            Ok(v)
        })
        .unwrap();
        assert!((best.1 - 0.3141).abs() < 2.0 * SEARCH_TOLERANCE_S, "{}", best.1);
    }

    #[test]
    fn the_search_stops_at_its_bound_of_evaluations() {
        let mut calls = 0;
        golden_section::<()>(0.0, 1e6, |t| {
            calls += 1;
            Ok(t.sin())
        })
        .unwrap();
        assert_eq!(calls, SEARCH_EVALUATIONS);
    }
}
