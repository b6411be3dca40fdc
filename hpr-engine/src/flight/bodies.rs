//! A staged flight: the stack flies until a stage separates, then splits in two bodies, each
//! flown on from the stack's state with its own mass, aerodynamics and recovery, to its own
//! landing (the book's Stages chapter).
//!
//! At a separation at time t the stack's state (its centre of mass at p, velocity v, attitude
//! K, body rates ω) hands each body its own: its centre of mass x aft of the stack's nose tip is
//! at p + K(0, 0, x_cg − x), moving at v + K(ω × (0, 0, x_cg − x)), with the same attitude and
//! rates. The stack above flies on in 6-DOF as the rocket of its own stages (its new aft end's
//! base drag, only its fins); the body that drops flies in 6-DOF too, with its own mass and
//! aerodynamics (its open front lifts as a nose of no length: a booster with small fins is
//! unstable alone), and when it is statically unstable it tumbles once it turns past the
//! tumbling angle, a point mass from then on under the drag area of OpenRocket's tumbling model
//! ([`crate::rocket::Rocket::tumbling_drag_area_m2`]) until its own parachutes open. Each body's
//! recording, events and summary run from the pad: the stack's part, then its own (the
//! summary's extremes over every step and event of both parts, never over the rows).

use hpr_api::{Result, Vector3};
use serde::{Deserialize, Serialize};

use super::events::{Event, EventKind};
use super::integrator::StateVector;
use super::metrics::{self, EnvelopeFlag, RowExtremes, Summary};
use super::recording::Recording;
use super::run::{self, CanopyState, Keep, Resume};
use super::state::{self, POSITION, VELOCITY};
use super::FlightOptions;
use crate::environment::Environment;
use crate::rocket::Staging;

/// One body of a staged flight: the stack's top as it flies to the end, or a stage that
/// dropped away.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Body {
    /// Its top stage's name.
    pub name: String,
    /// Its top stage's index, from 0 at the top.
    pub stage: usize,
    /// When it left the stack, s since launch (`None` for the stack's top, which never did).
    pub separation_time_s: Option<f64>,
    /// Its metrics over its whole flight, pad to ground; the landing names the body.
    pub summary: Summary,
    /// What happened to it, in order, from liftoff.
    pub events: Vec<Event>,
    /// Where its flight went past what the models are trusted for.
    pub envelope_flags: Vec<EnvelopeFlag>,
    /// What its flight has to say about itself.
    pub notes: Vec<String>,
    /// Its rows, from the pad.
    pub recording: Recording,
}

/// What the stack had flown when it split.
struct Flown {
    recording: Recording,
    events: Vec<Event>,
    envelope_flags: Vec<EnvelopeFlag>,
    /// The summary's extremes over every step and event flown (not over the rows).
    extremes: RowExtremes,
}

/// Flies every body of `staging` to the ground: the stack's top first, then each dropped
/// body in the order it separated; with the stack's top's extremes (the known issues read its
/// highest Mach number and when).
pub fn fly_staged(
    staging: &Staging,
    environment: &Environment,
    rail_length_m: f64,
    options: &FlightOptions,
) -> Result<(Vec<Body>, RowExtremes)> {
    let mut flown = Flown {
        recording: Recording::for_a_flight(),
        events: Vec::new(),
        envelope_flags: Vec::new(),
        extremes: RowExtremes::default(),
    };
    let mut resume: Option<Resume> = None;
    let mut dropped_bodies = Vec::new();
    for (index, segment) in staging.segments.iter().enumerate() {
        let outcome = run::fly_from(
            &segment.rocket,
            environment,
            rail_length_m,
            options,
            Keep::Recording,
            resume.take(),
            segment.until_s,
        )?;
        flown.recording.extend(&outcome.recording);
        flown.events.extend(outcome.events.iter().copied());
        flown.envelope_flags.extend(outcome.envelope_flags.iter().cloned());
        flown.extremes.join(&outcome.extremes);
        let Some(end) = outcome.end else {
            // The stack's top reached the ground.
            let mut notes = outcome.notes;
            notes.extend(staging.notes.iter().cloned());
            let mut top = body(&segment.name, 0, None, &flown, outcome.summary.landing.clone(), notes);
            top.envelope_flags = flown.envelope_flags.clone();
            top.envelope_flags.extend(outcome.envelope_flags);
            top.envelope_flags.dedup_by(|a, b| a.flag == b.flag && a.time_s == b.time_s);
            let mut bodies = vec![top];
            bodies.append(&mut dropped_bodies);
            return Ok((bodies, flown.extremes));
        };
        let (Some(next), Some(dropped)) = (staging.segments.get(index + 1), staging.dropped.get(index)) else {
            return Err(hpr_api::HprError::Integration(format!(
                "the stack stopped at {:.3} s with no body to go on as",
                end.time_s
            )));
        };
        let t = end.time_s;
        if end.state[POSITION + 2] < 0.0 || flown.events.iter().all(|e| e.kind != EventKind::RailExit) {
            return Err(hpr_api::HprError::invalid(format!(
                "stage `{}` separates at {t:.3} s, before the rocket has left the rail; give it a later separation",
                dropped.name
            )));
        }
        let stack_cg_m = segment.rocket.mass_properties(t)?.cg_m;
        let stage_index = Some(dropped.stages.start);
        let separation = Some((EventKind::Separation, stage_index));
        let up = Resume {
            time_s: t,
            state: moved_to(&end.state, stack_cg_m, next.rocket.mass_properties(t)?.cg_m),
            apogee_seen: end.apogee_seen,
            burnout_s: None,
            canopies: handed_on(&end.canopies, &segment.parachutes, &next.parachutes),
            tumbling_drag_area_m2: None,
            event: separation,
        };
        let dropped_cg_m = dropped.forward_end_m + dropped.rocket.mass_properties(t)?.cg_m;
        let down = Resume {
            time_s: t,
            state: moved_to(&end.state, stack_cg_m, dropped_cg_m),
            apogee_seen: end.apogee_seen,
            burnout_s: end.burnout_s,
            canopies: handed_on(&end.canopies, &segment.parachutes, &dropped.parachutes),
            tumbling_drag_area_m2: Some(dropped.tumbling_drag_area_m2),
            event: separation,
        };
        let fell = run::fly_from(
            &dropped.rocket,
            environment,
            rail_length_m,
            options,
            Keep::Recording,
            Some(down),
            f64::INFINITY,
        )?;
        let mut own = Flown {
            recording: flown.recording.clone(),
            events: flown.events.clone(),
            envelope_flags: flown.envelope_flags.clone(),
            extremes: flown.extremes,
        };
        own.recording.extend(&fell.recording);
        own.events.extend(fell.events.iter().copied());
        own.extremes.join(&fell.extremes);
        let mut lost =
            body(&dropped.name, dropped.stages.start, Some(t), &own, fell.summary.landing.clone(), fell.notes);
        lost.envelope_flags = own.envelope_flags;
        lost.envelope_flags.extend(fell.envelope_flags);
        dropped_bodies.push(lost);
        resume = Some(up);
    }
    Err(hpr_api::HprError::Integration("a staged flight's last segment stopped in the air".into()))
}

/// A body's record from its rows, events and extremes.
fn body(
    name: &str,
    stage: usize,
    separation_time_s: Option<f64>,
    flown: &Flown,
    mut landing: metrics::Landing,
    notes: Vec<String>,
) -> Body {
    landing.body = Some(name.to_string());
    let summary = metrics::summary_of(&flown.extremes, &flown.events, landing);
    Body {
        name: name.to_string(),
        stage,
        separation_time_s,
        summary,
        events: flown.events.clone(),
        envelope_flags: Vec::new(),
        notes,
        recording: flown.recording.clone(),
    }
}

/// The state of a body whose centre of mass is `to_cg_m` aft of the nose tip, from the state
/// of one whose is `from_cg_m` (the same rigid motion; see the module's note).
fn moved_to(y: &StateVector, from_cg_m: f64, to_cg_m: f64) -> StateVector {
    let k = state::body_to_launch(&state::quaternion(y));
    let arm_body = Vector3::new(0.0, 0.0, from_cg_m - to_cg_m);
    let offset = k * arm_body;
    let spin = k * state::rates(y).cross(&arm_body);
    let mut moved = *y;
    for axis in 0..3 {
        moved[POSITION + axis] += offset[axis];
        moved[VELOCITY + axis] += spin[axis];
    }
    moved
}

/// The parachutes' states for a body, from the stack's: each of the body's by the design's
/// index both share.
fn handed_on(stack: &[CanopyState], stack_origins: &[usize], body_origins: &[usize]) -> Vec<CanopyState> {
    body_origins
        .iter()
        .map(|origin| stack_origins.iter().position(|o| o == origin).map_or(CanopyState::Waiting, |index| stack[index]))
        .collect()
}
