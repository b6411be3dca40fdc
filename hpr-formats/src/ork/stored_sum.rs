//! A stored thrust that sums a motor hpr's catalogue lacks with motors it has, split.
//!
//! A stored simulation's `Thrust` and `Motor mass` columns are those of every motor on the
//! stack (OpenRocket reference §4.4). Where the missing motor flies with motors of the
//! catalogue (a two-stage rocket whose booster or sustainer is a motor without a public curve),
//! the catalogue's motors are known at every row: each one's curve and mass from its own
//! ignition, while its stage is on the stack. What is left of the columns is the missing motor's.
//!
//! When each motor lit: a motor lit at launch at its delay; the one motor group lit later (the
//! catalogue's or the missing motor's, not both) at the one stored `ignition` event that no
//! motor lit at launch explains. The missing motor burns out at the first stored `burnout`
//! event after its ignition that is not a catalogue motor's (its ignition plus its burn time).
//! A stage leaves the stack at a stored `stageseparation` event, the bottom stage first.
//! Anything else (motors beside the stack, several groups lit later) is not split.

use hpr_engine::motor::Motor;

use super::document::DataBranch;

/// How near a stored event must be to a time worked out from the design to be that event, s.
const EVENT_MATCH_S: f64 = 0.05;

/// A catalogue motor flying in the stored simulation: the motor, how many fly, its ignition
/// time after launch if it lights at launch (`None`: at a later event), and its stage's place in
/// the stack (0 the top).
#[derive(Debug, Clone)]
pub(crate) struct CatalogueShare {
    pub motor: Motor,
    pub count: u32,
    pub launch_ignition_s: Option<f64>,
    pub stage: usize,
}

/// The catalogue's motors as the stored simulation flew them.
pub(crate) struct Shares {
    motors: Vec<(Motor, f64, f64, usize)>,
    separations_s: Vec<f64>,
    stages: usize,
    /// The missing motor's ignition and burnout in the stored simulation, s after launch.
    pub missing_ignition_s: f64,
    pub missing_burnout_s: f64,
}

fn event_times(branch: &DataBranch, kind: &str) -> Vec<f64> {
    let mut times: Vec<f64> =
        branch.events.iter().filter(|(t, k)| k == kind && t.is_finite() && *t >= 0.0).map(|(t, _)| *t).collect();
    times.sort_by(f64::total_cmp);
    times
}

fn distinct(times: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for &t in times {
        if out.last().is_none_or(|last| t - last > EVENT_MATCH_S) {
            out.push(t);
        }
    }
    out
}

impl Shares {
    /// The catalogue's motors in `branch` (the stack's), or why they cannot be told apart
    /// from the missing motor. `missing_launch_ignition_s` is the missing motor's ignition if
    /// it lights at launch; `stages` the stack's stages (top first), none beside it.
    pub fn new(
        branch: &DataBranch,
        catalogue: &[CatalogueShare],
        missing_launch_ignition_s: Option<f64>,
        stages: usize,
    ) -> std::result::Result<Self, String> {
        let ignitions = distinct(&event_times(branch, "ignition"));
        let known: Vec<f64> =
            catalogue.iter().filter_map(|c| c.launch_ignition_s).chain(missing_launch_ignition_s).collect();
        let later: Vec<f64> =
            ignitions.iter().copied().filter(|t| known.iter().all(|k| (t - k).abs() > EVENT_MATCH_S)).collect();
        let catalogue_later = catalogue.iter().any(|c| c.launch_ignition_s.is_none());
        let one_later = || {
            match later.as_slice() {
            [t] => Ok(*t),
            _ => Err(format!(
                "its stored ignitions at {ignitions:?} s leave {} not lit at launch, where one motor group lit later needs one",
                later.len()
            )),
        }
        };
        let (catalogue_later_s, missing_ignition_s) = match (catalogue_later, missing_launch_ignition_s) {
            (true, None) => return Err("both the catalogue's motors and the missing one light after launch".into()),
            (true, Some(missing)) => (Some(one_later()?), missing),
            (false, None) => (None, one_later()?),
            (false, Some(missing)) => (None, missing),
        };
        let motors: Vec<(Motor, f64, f64, usize)> = catalogue
            .iter()
            .map(|c| {
                let ignition_s = c.launch_ignition_s.or(catalogue_later_s).unwrap_or(0.0);
                (c.motor.clone(), f64::from(c.count.max(1)), ignition_s, c.stage)
            })
            .collect();
        let theirs: Vec<f64> = motors.iter().map(|(m, _, t, _)| t + m.burn_time_s()).collect();
        let missing_burnout_s = distinct(&event_times(branch, "burnout"))
            .into_iter()
            .filter(|t| *t > missing_ignition_s + EVENT_MATCH_S)
            .find(|t| theirs.iter().all(|b| (t - b).abs() > EVENT_MATCH_S))
            .ok_or_else(|| {
                format!("no stored burnout after its ignition at {missing_ignition_s} s is not a catalogue motor's")
            })?;
        Ok(Self {
            motors,
            separations_s: event_times(branch, "stageseparation"),
            stages: stages.max(1),
            missing_ignition_s,
            missing_burnout_s,
        })
    }

    /// True while the stage at `stage` is on the stack at `time_s` (the bottom stage leaves at
    /// the first separation).
    fn on_stack(&self, stage: usize, time_s: f64) -> bool {
        let dropped = self.separations_s.iter().filter(|s| **s < time_s).count();
        stage + dropped < self.stages
    }

    /// The catalogue motors' thrust at `time_s` after launch, N.
    pub fn thrust_n(&self, time_s: f64) -> f64 {
        self.motors
            .iter()
            .filter(|(_, _, t0, stage)| time_s >= *t0 && self.on_stack(*stage, time_s))
            .map(|(motor, count, t0, _)| count * motor.thrust_n(time_s - t0).unwrap_or(0.0))
            .sum()
    }

    /// The catalogue motors' mass at `time_s` after launch, kg (loaded before ignition).
    pub fn mass_kg(&self, time_s: f64) -> f64 {
        self.motors
            .iter()
            .filter(|(_, _, _, stage)| self.on_stack(*stage, time_s))
            .map(|(motor, count, t0, _)| count * motor.state((time_s - t0).max(0.0)).map_or(0.0, |s| s.mass_kg))
            .sum()
    }
}

/// The impulse of `points` after `from_s`, N·s (trapezoids, the part of a segment past it).
fn impulse_after(points: &[[f64; 2]], from_s: f64) -> f64 {
    points
        .windows(2)
        .map(|pair| {
            let ([t0, f0], [t1, f1]) = (pair[0], pair[1]);
            if t1 <= from_s || t1 <= t0 {
                return 0.0;
            }
            let start = t0.max(from_s);
            let f_start = f0 + (f1 - f0) * (start - t0) / (t1 - t0);
            0.5 * (f_start + f1) * (t1 - start)
        })
        .sum()
}

impl Shares {
    /// The missing motor's thrust curve (time from its own ignition, N; the motors of every
    /// mount it fills together): the stored thrust less the catalogue's, from its ignition to
    /// its burnout, where the rest is above zero, closed by zero thrust at burnout.
    pub fn curve(&self, branch: &DataBranch, time: usize, thrust: usize) -> Vec<[f64; 2]> {
        let value = |row: &Vec<f64>, i: usize| row.get(i).copied().filter(|v| v.is_finite());
        let mut points: Vec<[f64; 2]> = Vec::new();
        for row in &branch.rows {
            let (Some(t), Some(f)) = (value(row, time), value(row, thrust)) else { continue };
            if t < self.missing_ignition_s - 1e-9 || t >= self.missing_burnout_s - 1e-9 {
                continue;
            }
            let own = f - self.thrust_n(t);
            let since = t - self.missing_ignition_s;
            if own <= 0.0 || points.last().is_some_and(|p| since <= p[0]) {
                continue;
            }
            points.push([since, own]);
        }
        points.push([self.missing_burnout_s - self.missing_ignition_s, 0.0]);
        points
    }

    /// The missing motor's propellant and case masses, kg, from the stored `Motor mass` column
    /// less the catalogue's: loaded at the first row; at the last row before its burnout the
    /// case plus the propellant still to burn, taken in proportion to the impulse still to come
    /// (the propellant burns with the impulse), which gives the case.
    pub fn masses(
        &self,
        branch: &DataBranch,
        time: usize,
        motor_mass: usize,
        curve: &[[f64; 2]],
    ) -> Option<(f64, f64)> {
        let value = |row: &Vec<f64>, i: usize| row.get(i).copied().filter(|v| v.is_finite());
        let (t_first, m_first) =
            branch.rows.iter().find_map(|row| Some((value(row, time)?, value(row, motor_mass)?)))?;
        let loaded_kg = m_first - self.mass_kg(t_first);
        let (t_last, m_last) = branch
            .rows
            .iter()
            .filter_map(|row| Some((value(row, time)?, value(row, motor_mass)?)))
            .take_while(|(t, _)| *t < self.missing_burnout_s - 1e-9)
            .last()?;
        let left_kg = m_last - self.mass_kg(t_last);
        let total = impulse_after(curve, 0.0);
        let to_come = impulse_after(curve, t_last - self.missing_ignition_s) / total;
        if !(total > 0.0 && to_come < 1.0) {
            return None;
        }
        let case_kg = (left_kg - loaded_kg * to_come) / (1.0 - to_come);
        Some((loaded_kg - case_kg, case_kg))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    /// A catalogue motor (hpr's example curve) in the top stage, lit at `ignition_s`.
    fn example(launch_ignition_s: Option<f64>) -> CatalogueShare {
        let model = Arc::new(hpr_models::motor::ThrustCurveMotor::example());
        CatalogueShare { motor: Motor::new(model, None).unwrap(), count: 1, launch_ignition_s, stage: 0 }
    }

    /// The rows of a two-stage flight: a missing booster of 100 N from 0 to 0.99 s falling to
    /// nothing at 1 s (0.5 kg of propellant burnt with the impulse, a 0.3 kg case) below the
    /// catalogue's motor lit at `upper_ignition_s`; the booster drops at 1.2 s.
    fn two_stage(upper: &CatalogueShare, upper_ignition_s: f64) -> DataBranch {
        let booster: Vec<[f64; 2]> =
            (0..100).map(|k| [f64::from(k) * 0.01, 100.0]).chain(std::iter::once([1.0, 0.0])).collect();
        let impulse = impulse_after(&booster, 0.0);
        let mut rows = Vec::new();
        for k in 0..=400 {
            let t = f64::from(k) * 0.01;
            let on = t < 1.2;
            let booster_thrust = if t < 0.995 { 100.0 } else { 0.0 };
            let booster_mass = if on { 0.3 + 0.5 * impulse_after(&booster, t) / impulse } else { 0.0 };
            let since = t - upper_ignition_s;
            let upper_thrust = if since >= 0.0 { upper.motor.thrust_n(since).unwrap() } else { 0.0 };
            let upper_mass = upper.motor.state(since.max(0.0)).unwrap().mass_kg;
            rows.push(vec![t, booster_thrust + upper_thrust, booster_mass + upper_mass]);
        }
        let burnout = upper_ignition_s + upper.motor.burn_time_s();
        DataBranch {
            name: "Sustainer".into(),
            columns: vec!["Time".into(), "Thrust".into(), "Motor mass".into()],
            events: vec![
                (0.0, "ignition".into()),
                (1.0, "burnout".into()),
                (1.2, "stageseparation".into()),
                (upper_ignition_s, "ignition".into()),
                (burnout, "burnout".into()),
            ],
            rows,
        }
    }

    #[test]
    fn a_missing_booster_is_what_the_stored_sum_leaves_after_the_catalogue_sustainer() {
        let upper = example(None);
        let branch = two_stage(&upper, 1.2);
        let shares = Shares::new(&branch, std::slice::from_ref(&upper), Some(0.0), 2).unwrap();
        assert_eq!((shares.missing_ignition_s, shares.missing_burnout_s), (0.0, 1.0));
        let curve = shares.curve(&branch, 0, 1);
        assert!(curve.iter().take(curve.len() - 1).all(|[_, f]| (f - 100.0).abs() < 1e-9), "{curve:?}");
        assert_eq!(curve.last(), Some(&[1.0, 0.0]));
        let (propellant_kg, case_kg) = shares.masses(&branch, 0, 2, &curve).unwrap();
        assert!((propellant_kg - 0.5).abs() < 1e-9 && (case_kg - 0.3).abs() < 1e-9, "{propellant_kg} {case_kg}");
    }

    #[test]
    fn a_sum_of_two_motors_lit_after_launch_is_not_split() {
        let upper = example(None);
        let branch = two_stage(&upper, 1.2);
        let error = Shares::new(&branch, std::slice::from_ref(&upper), None, 2).err().unwrap();
        assert_eq!(error, "both the catalogue's motors and the missing one light after launch");
    }

    #[test]
    fn the_impulse_after_a_time_takes_the_part_of_a_segment_past_it() {
        let points = [[0.0, 0.0], [1.0, 10.0], [3.0, 10.0], [4.0, 0.0]];
        assert!((impulse_after(&points, 0.0) - 30.0).abs() < 1e-12);
        assert!((impulse_after(&points, 2.0) - 15.0).abs() < 1e-12);
        assert!((impulse_after(&points, 0.5) - 28.75).abs() < 1e-12);
        assert_eq!(impulse_after(&points, 4.0), 0.0);
    }
}
