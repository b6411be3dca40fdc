//! The flight's scheduled times (a thrust curve's bends, burnout, the charges and canopies),
//! kept in time order so a step finds the next one by bisection and takes what falls due from
//! the front, and the bends a step ends at at most one a tenth of a millisecond: a curve of a
//! million points costs its sorting and a step per tenth of a millisecond of burn, not a million
//! steps, nor a million squared.

use std::collections::VecDeque;

/// Bends of a thrust curve closer than this after the last one a step ends at are stepped
/// across, s. A step ends at a bend because its error estimate cannot see a kink inside it (the
/// book's How a flight is simulated); where a curve's points lie closer than this, as in a file
/// sampled every microsecond, the steps still end every tenth of a millisecond, so the thrust
/// is followed to a tenth of a millisecond and a flight's steps are bounded by its burn time,
/// not by its curve's points. No catalogue curve but one has points this close.
pub(super) const BEND_SPACING_S: f64 = 1e-4;

/// The times of `bends_s` (a thrust curve's points, in any order) a step ends at, in time
/// order: each finite bend at least [`BEND_SPACING_S`] after the last one kept.
pub(super) fn bends_ending_steps(mut bends_s: Vec<f64>) -> Vec<f64> {
    bends_s.retain(|t| t.is_finite());
    bends_s.sort_by(f64::total_cmp);
    let mut kept: Vec<f64> = Vec::with_capacity(bends_s.len().min(1 << 16));
    for time_s in bends_s {
        if kept.last().is_none_or(|&last| time_s - last >= BEND_SPACING_S) {
            kept.push(time_s);
        }
    }
    kept
}

/// What is scheduled, in time order; among what falls due together, in the order scheduled.
#[derive(Debug, Clone, Default)]
pub(super) struct Schedule<N> {
    /// `(time_s, order scheduled, what)`, sorted by time, then by order.
    queue: VecDeque<(f64, u64, N)>,
    scheduled: u64,
}

impl<N: Copy> Schedule<N> {
    /// A schedule of `entries`, in any order.
    pub(super) fn new(entries: impl IntoIterator<Item = (f64, N)>) -> Self {
        let mut listed: Vec<(f64, u64, N)> =
            entries.into_iter().enumerate().map(|(order, (time_s, what))| (time_s, order as u64, what)).collect();
        listed.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        Self { scheduled: listed.len() as u64, queue: listed.into() }
    }

    /// Schedules `what` at `time_s`.
    pub(super) fn push(&mut self, time_s: f64, what: N) {
        let at = self.queue.partition_point(|entry| entry.0.total_cmp(&time_s).is_le());
        self.queue.insert(at, (time_s, self.scheduled, what));
        self.scheduled += 1;
    }

    /// The earliest scheduled time after `t`, s (infinite when there is none).
    pub(super) fn next_after(&self, t: f64) -> f64 {
        let at = self.queue.partition_point(|entry| entry.0 <= t);
        self.queue.get(at).map_or(f64::INFINITY, |entry| entry.0)
    }

    /// Whether something that falls due by `t` is as `is` asks.
    pub(super) fn due_any(&self, t: f64, is: impl Fn(&N) -> bool) -> bool {
        self.queue.iter().take_while(|entry| entry.0 <= t).any(|entry| is(&entry.2))
    }

    /// When the first in time of what is as `is` asks is scheduled, s.
    pub(super) fn time_of(&self, is: impl Fn(&N) -> bool) -> Option<f64> {
        self.queue.iter().find(|entry| is(&entry.2)).map(|entry| entry.0)
    }

    /// Takes out the first-scheduled of what falls due by `t`.
    pub(super) fn take_due(&mut self, t: f64) -> Option<N> {
        let due = self.queue.iter().take_while(|entry| entry.0 <= t).enumerate().min_by_key(|(_, entry)| entry.1)?.0;
        self.queue.remove(due).map(|entry| entry.2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn what_falls_due_comes_out_in_the_order_it_was_scheduled() {
        let mut schedule = Schedule::new([(2.0, 'b'), (1.0, 'a'), (2.0, 'c')]);
        schedule.push(1.5, 'd');
        schedule.push(2.0, 'e');
        assert_eq!(schedule.next_after(0.0), 1.0);
        assert!(schedule.due_any(1.5, |&n| n == 'd') && !schedule.due_any(1.4, |&n| n == 'd'));
        assert_eq!(schedule.time_of(|&n| n == 'c'), Some(2.0));
        assert_eq!(schedule.next_after(1.0), 1.5);
        assert_eq!(schedule.take_due(1.9), Some('a'));
        assert_eq!(schedule.take_due(1.9), Some('d'));
        assert_eq!(schedule.take_due(1.9), None);
        assert_eq!(schedule.next_after(1.9), 2.0);
        let taken: Vec<char> = std::iter::from_fn(|| schedule.take_due(2.0)).collect();
        assert_eq!(taken, ['b', 'c', 'e']);
        assert_eq!(schedule.next_after(2.0), f64::INFINITY);
    }

    #[test]
    fn bends_closer_than_the_spacing_are_stepped_across() {
        // Sorted, repeats and NaN left out, and a curve sampled every microsecond ends a step
        // every tenth of a millisecond.
        assert_eq!(bends_ending_steps(vec![0.3, f64::NAN, 0.1, 0.3, 0.2]), [0.1, 0.2, 0.3]);
        let dense: Vec<f64> = (0..=10_000).map(|i| f64::from(i) * 1e-6).collect();
        let kept = bends_ending_steps(dense);
        assert!((95..=101).contains(&kept.len()), "{} bends kept", kept.len());
        let gaps_s: Vec<f64> = kept.windows(2).map(|pair| pair[1] - pair[0]).collect();
        assert!(gaps_s.iter().all(|&gap| (BEND_SPACING_S..BEND_SPACING_S + 1.5e-6).contains(&gap)), "{gaps_s:?}");
    }

    #[test]
    fn a_time_at_or_before_now_is_due_before_a_later_one_scheduled_first() {
        // A charge at liftoff is not the next time after liftoff, and falls due with the first.
        let mut schedule = Schedule::new([(0.3, 'k'), (0.1, 'f')]);
        assert_eq!(schedule.next_after(0.1), 0.3);
        assert_eq!(schedule.take_due(0.3), Some('k'));
        assert_eq!(schedule.take_due(0.3), Some('f'));
    }
}
