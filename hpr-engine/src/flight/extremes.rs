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
/// At most this many evaluations per search (a golden section alone brings a span of 5 s, the
/// longest step, to the tolerance in 33).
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
    time_s: f64,
    values: [f64; SEARCHED.len()],
    reached_from_s: Option<f64>,
    boundary: bool,
}

impl Point {
    fn of(sample: &Sample, reached_from_s: Option<f64>, boundary: bool) -> Self {
        Self { time_s: sample.value(0), values: SEARCHED.map(|column| sample.value(column)), reached_from_s, boundary }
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
    /// The three points around the peak (before, the peak's, after), when they lie at the
    /// bracket's ends and between its steps: the search starts from them, asking none again.
    known: Option<[Point; 3]>,
}

impl Bracket<'_> {
    /// The searched columns, each with the span to search and, where known, the column's
    /// value at the span's ends and at the point between its steps.
    pub(super) fn searches(&self) -> impl Iterator<Item = Search> + '_ {
        let (lo, hi) = (self.first.t0, self.second.t1());
        SEARCHED.iter().enumerate().zip(self.peaking).filter(|(_, peaks)| *peaks).map(move |((k, &column), _)| Search {
            column,
            lo,
            hi,
            known: self.known.map(|points| points.map(|p| (p.time_s, p.values[k]))),
        })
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

/// One column's search between two steps: the span and, where known, the (time, value) at its
/// start, at the point between the steps and at its end.
#[derive(Debug, Clone, Copy)]
pub(super) struct Search {
    /// Which column of the row.
    pub column: usize,
    /// The span's start, s.
    pub lo: f64,
    /// The span's end, s.
    pub hi: f64,
    /// (time, value) before, at and after the peak's point.
    pub known: Option<[(f64, f64); 3]>,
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
        // The points' times are the steps' ends unless an event cut one; then the search asks
        // its own.
        let at = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + b.abs());
        let known = (at(before.time_s, reached.previous.t0)
            && at(middle.time_s, reached.previous.t1())
            && at(next.time_s, reached.step.t1()))
        .then_some([*before, *middle, *next]);
        peaking.contains(&true).then_some(Bracket { first: reached.previous, second: reached.step, peaking, known })
    }
}

/// The golden section's fraction of a span, (3 − √5)/2.
const GOLDEN_FRACTION: f64 = 0.381_966_011_250_105_1;

/// The time in `[lo, hi]` where `value` is largest, by Brent's search (R. P. Brent,
/// *Algorithms for Minimization without Derivatives*, Prentice-Hall 1973, ch. 5): a parabola
/// through the three best points so far, a golden section (Kiefer, Proc. AMS 4 (1953) 502–506)
/// wherever the parabola's vertex is out of the bracket or moves too little, so it never does
/// worse than the golden section and near a smooth maximum converges far faster. `start` is
/// the (time, value) at `lo`, at a point inside and at `hi` where they are known; without them
/// it starts from the golden point. `value` is called at each time it tries and answers NaN
/// where it has none. The caller keeps what each call finds, so the search need not return it.
pub(super) fn peak_search<E>(
    lo: f64,
    hi: f64,
    start: Option<[(f64, f64); 3]>,
    mut value: impl FnMut(f64) -> Result<f64, E>,
) -> Result<(), E> {
    // Minimised: the value's negative, NaN as +∞.
    let cost = |v: f64| if v.is_nan() { f64::INFINITY } else { -v };
    let (mut a, mut b) = (lo, hi);
    // x the best point, w the second best, v the one before w; `moved` the step before last.
    let (mut x, mut fx, mut w, mut fw, mut v, mut fv, mut moved);
    let mut evaluations = 0;
    match start {
        Some([(t_lo, f_lo), (t_mid, f_mid), (t_hi, f_hi)]) if lo < t_mid && t_mid < hi => {
            (x, fx) = (t_mid, cost(f_mid));
            (w, fw, v, fv) = if cost(f_lo) <= cost(f_hi) {
                (t_lo, cost(f_lo), t_hi, cost(f_hi))
            } else {
                (t_hi, cost(f_hi), t_lo, cost(f_lo))
            };
            // A span's worth, so the first parabola is tried at once.
            moved = b - a;
        }
        _ => {
            x = a + GOLDEN_FRACTION * (b - a);
            fx = cost(value(x)?);
            evaluations += 1;
            (w, fw, v, fv) = (x, fx, x, fx);
            moved = 0.0;
        }
    }
    let mut step = 0.0_f64;
    while evaluations < SEARCH_EVALUATIONS {
        let middle = 0.5 * (a + b);
        // Stops when x is within the tolerance's half of the bracket's middle, the bracket then
        // at most the tolerance wide.
        let tol = 0.25 * SEARCH_TOLERANCE_S + 4.0 * f64::EPSILON * x.abs();
        if (x - middle).abs() <= 2.0 * tol - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if moved.abs() > tol {
            // The vertex of the parabola through (v, fv), (w, fw), (x, fx), as x + p/q.
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            let before_last = moved;
            moved = step;
            // Taken when it lies inside the bracket and moves less than half the step before
            // last (else the parabola is not converging, and a golden section is taken).
            if p.abs() < (0.5 * q * before_last).abs() && p > q * (a - x) && p < q * (b - x) {
                step = p / q;
                let u = x + step;
                if u - a < 2.0 * tol || b - u < 2.0 * tol {
                    step = tol.copysign(middle - x);
                }
                golden = false;
            }
        }
        if golden {
            moved = if x >= middle { a - x } else { b - x };
            step = GOLDEN_FRACTION * moved;
        }
        let u = if step.abs() >= tol { x + step } else { x + tol.copysign(step) };
        let fu = cost(value(u)?);
        evaluations += 1;
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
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
        peak_search::<()>(0.0, 1.0, None, |t| {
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
        // A value that rises to the span's end: no parabola has a vertex inside, so every step
        // is a golden section, which would need 57 to bring 1e6 s to the tolerance.
        peak_search::<()>(0.0, 1e6, None, |t| {
            calls += 1;
            Ok(t)
        })
        .unwrap();
        assert_eq!(calls, SEARCH_EVALUATIONS);
    }

    #[test]
    fn from_three_known_points_the_search_asks_few_and_none_of_them() {
        let f = |t: f64| 2.0 - (t - 0.3141).powi(2) + 0.4 * (t - 0.3141).powi(3);
        let start = [(0.0, f(0.0)), (0.4, f(0.4)), (1.0, f(1.0))];
        let (mut best, mut calls) = ((f64::NEG_INFINITY, 0.0), 0);
        peak_search::<()>(0.0, 1.0, Some(start), |t| {
            calls += 1;
            assert!(start.iter().all(|&(known, _)| known != t), "asked {t} again");
            if f(t) > best.0 {
                best = (f(t), t);
            }
            Ok(f(t))
        })
        .unwrap();
        assert!((best.1 - 0.3141).abs() < 2.0 * SEARCH_TOLERANCE_S, "{}", best.1);
        // The golden section alone takes 30 to come to the tolerance from a span of 1 s.
        assert!(calls <= 10, "{calls} evaluations");
    }

    #[test]
    fn a_value_with_no_answer_is_never_the_peak() {
        // NaN on the left half: the search finds the maximum on the right.
        let f = |t: f64| if t < 0.5 { f64::NAN } else { -(t - 0.7).powi(2) };
        let mut best = (f64::NEG_INFINITY, 0.0);
        peak_search::<()>(0.0, 1.0, Some([(0.0, f64::NAN), (0.6, f(0.6)), (1.0, f(1.0))]), |t| {
            if f(t) > best.0 {
                best = (f(t), t);
            }
            Ok(f(t))
        })
        .unwrap();
        assert!((best.1 - 0.7).abs() < 2.0 * SEARCH_TOLERANCE_S, "{}", best.1);
    }
}
