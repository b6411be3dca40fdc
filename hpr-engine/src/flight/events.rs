//! What happens in a flight, when, and the root finding that places it inside a step.

use serde::{Deserialize, Serialize};

use super::json_read::f64_or_nan;

use super::integrator::Step;
use super::recording::Sample;

/// The kinds of event, in the spec's words.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    /// Thrust first exceeds the weight's component along the rail.
    Liftoff,
    /// The rail guide that defines the exit clears the rail's end.
    RailExit,
    /// The last motor stops burning.
    Burnout,
    /// A motor lit after launch lights (an upper stage, an air start); its index is the motor's.
    Ignition,
    /// A stage lets go of the stack above it; its index is the stage's, from 0 at the top.
    Separation,
    /// The vertical velocity passes zero going down.
    Apogee,
    /// A dropped stage, statically unstable, turns past the tumbling angle and tumbles.
    Tumble,
    /// A parachute's charge fires.
    Trigger,
    /// A parachute is fully open.
    Deployment,
    /// The centre of mass reaches the pad's height.
    GroundHit,
}

impl EventKind {
    /// The kind's `snake_case` name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Liftoff => "liftoff",
            Self::RailExit => "rail_exit",
            Self::Burnout => "burnout",
            Self::Ignition => "ignition",
            Self::Separation => "separation",
            Self::Apogee => "apogee",
            Self::Tumble => "tumble",
            Self::Trigger => "trigger",
            Self::Deployment => "deployment",
            Self::GroundHit => "ground_hit",
        }
    }
}

/// One event: its kind, the part it is about, its time and the flight's state then.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// What happened.
    pub kind: EventKind,
    /// The parachute (trigger, deployment), motor (ignition) or stage (separation) it is about,
    /// counted from 0.
    pub index: Option<usize>,
    /// When, s since ignition.
    #[serde(deserialize_with = "f64_or_nan")]
    pub time_s: f64,
    /// The flight's state then: a row of the recording.
    pub sample: Sample,
}

/// A crossing of zero by `g` inside `step` in the given direction (+1 rising, −1 falling),
/// located on the step's continuous extension by the Illinois variant of regula falsi
/// (Dowell and Jarratt, BIT 11 (1971) 168–174) to `tolerance_s`. `g` is evaluated on the
/// interpolated state.
pub fn find_crossing<G>(step: &Step, direction: f64, tolerance_s: f64, g: G) -> Option<f64>
where
    G: Fn(&super::integrator::StateVector) -> f64,
{
    let (mut a, mut b) = (step.t0, step.t1());
    let (mut ga, mut gb) = (g(&step.y0), g(&step.y1));
    let starts_on_side = if direction > 0.0 { ga < 0.0 } else { ga > 0.0 };
    let ends_past = if direction > 0.0 { gb >= 0.0 } else { gb <= 0.0 };
    if !(starts_on_side && ends_past) {
        return None;
    }
    let mut side = 0;
    for _ in 0..100 {
        if (b - a).abs() <= tolerance_s {
            break;
        }
        let c = (a * gb - b * ga) / (gb - ga);
        let c = if c.is_finite() && c > a && c < b { c } else { 0.5 * (a + b) };
        let gc = g(&step.interpolate(c));
        if gc == 0.0 {
            return Some(c);
        }
        if (gc > 0.0) == (gb > 0.0) {
            b = c;
            gb = gc;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        } else {
            a = c;
            ga = gc;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        }
    }
    // The end past the crossing, so the state handed on is on the far side of it.
    Some(b)
}
