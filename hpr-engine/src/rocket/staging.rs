//! The plan of a staged flight, worked out before it flies: when each motor lights, when each
//! stage separates, and the rocket each body flies as (the stack as it shrinks, and each body
//! that drops away), each a rocket of its own with its own mass, aerodynamics and recovery.

use std::ops::Range;

use hpr_api::{HprError, Result};

use super::component::{ComponentKind, Placement, Position};
use super::design::{Design, MountedMotor, RocketOverrides};
use super::layout::label;
use super::stages::{Ignition, IgnitionEvent, SeparationEvent, Stage};
use super::Rocket;
use crate::airframe::Trigger;

/// The stack as it flies between two separations.
#[derive(Debug, Clone)]
pub struct StackSegment {
    /// The top stage's name (the body the stack becomes at the end).
    pub name: String,
    /// The stack's stages, top first.
    pub stages: Range<usize>,
    /// The stack as a rocket of its own.
    pub rocket: Rocket,
    /// When it splits, s since launch (infinite for the last segment).
    pub until_s: f64,
    /// For each of its parachutes, the design's index of it.
    pub parachutes: Vec<usize>,
}

/// A body that drops away from the stack.
#[derive(Debug, Clone)]
pub struct DroppedBody {
    /// Its top stage's name.
    pub name: String,
    /// Its stages.
    pub stages: Range<usize>,
    /// The body as a rocket of its own (its positions from its own forward end).
    pub rocket: Rocket,
    /// When it separates, s since launch.
    pub separation_s: f64,
    /// Its forward end aft of the stack's nose tip, m.
    pub forward_end_m: f64,
    /// Its drag area while it tumbles with nothing open, m² ([`Rocket::tumbling_drag_area_m2`]).
    pub tumbling_drag_area_m2: f64,
    /// For each of its parachutes, the design's index of it.
    pub parachutes: Vec<usize>,
}

/// A staged flight's plan: the stack's segments in time order, and the body that drops at the
/// end of each segment but the last (`dropped[i]` leaves `segments[i]`).
#[derive(Debug, Clone)]
pub struct Staging {
    /// The stack, segment by segment.
    pub segments: Vec<StackSegment>,
    /// The bodies that drop away, in order.
    pub dropped: Vec<DroppedBody>,
    /// What the plan has to say (a separation inside a body already dropped, ...).
    pub notes: Vec<String>,
}

/// The stage a part belongs to: the last whose first part is at or before it.
pub(crate) fn stage_of(stages: &[Stage], component: usize) -> usize {
    stages.iter().rposition(|s| s.first_component <= component).unwrap_or(0)
}

/// The axial stage below stage `s` (the next one not flown beside the stack), if any.
fn axial_below(stages: &[Stage], s: usize) -> Option<usize> {
    (s + 1..stages.len()).find(|&k| !stages[k].is_beside())
}

/// The axial stage above stage `s`: for a stage beside the stack, the one it sits on.
fn axial_above(stages: &[Stage], s: usize) -> Option<usize> {
    (0..s).rev().find(|&k| !stages[k].is_beside())
}

/// A motor as people name it: its catalogue name, else its designation.
fn motor_name(m: &MountedMotor) -> &str {
    m.motor.catalog_name().unwrap_or(m.motor.designation())
}

fn stage_name(design: &Design, stage: usize) -> String {
    match design.stages.get(stage) {
        Some(s) => format!("stage `{}`", s.name),
        None => "the rocket".to_string(),
    }
}

/// Each motor's ignition time, s since launch, from its event and delay: the bottom stage's
/// first, since an event can only wait on the stage below.
pub(crate) fn ignition_times_s(design: &Design) -> Result<Vec<f64>> {
    let stage_count = design.stages.len().max(1);
    let motor_stage: Vec<usize> = design.motors.iter().map(|m| stage_of(&design.stages, m.mount)).collect();
    let mut times = vec![f64::NAN; design.motors.len()];
    let describe =
        |k: usize, m: &MountedMotor| format!("motor {k} ({}) in {}", motor_name(m), stage_name(design, motor_stage[k]));
    for stage in (0..stage_count).rev() {
        for (k, m) in design.motors.iter().enumerate() {
            if motor_stage[k] != stage {
                continue;
            }
            let Ignition { event, delay_s } = m.ignition;
            if !(delay_s.is_finite() && delay_s >= 0.0) {
                return Err(HprError::invalid(format!(
                    "{}'s ignition delay must be a finite number of seconds, zero or more, got {delay_s} s",
                    describe(k, m)
                )));
            }
            let below = if design.stages.is_empty() { None } else { axial_below(&design.stages, stage) };
            let below = below.unwrap_or(stage_count);
            let in_below = || (0..design.motors.len()).filter(|&j| motor_stage[j] == below);
            let base = match event {
                IgnitionEvent::Launch => 0.0,
                IgnitionEvent::BurnoutBelow | IgnitionEvent::EjectionBelow if below >= stage_count => {
                    return Err(HprError::invalid(format!(
                        "{} lights at {} of the stage below, but {} is the bottom stage",
                        describe(k, m),
                        if event == IgnitionEvent::BurnoutBelow { "the burnout" } else { "the ejection charge" },
                        stage_name(design, stage)
                    )))
                }
                IgnitionEvent::BurnoutBelow => {
                    in_below().map(|j| times[j] + design.motors[j].motor.burn_time_s()).reduce(f64::max).ok_or_else(
                        || {
                            HprError::invalid(format!(
                                "{} lights at the burnout of the stage below, but {} has no motor",
                                describe(k, m),
                                stage_name(design, below)
                            ))
                        },
                    )?
                }
                IgnitionEvent::EjectionBelow => in_below()
                    .filter_map(|j| {
                        let below_motor = &design.motors[j].motor;
                        below_motor.delay_s().map(|charge_s| times[j] + below_motor.burn_time_s() + charge_s)
                    })
                    .reduce(f64::min)
                    .ok_or_else(|| {
                        HprError::invalid(format!(
                            "{} lights at the ejection charge of the stage below, but no motor of {} has an ejection charge (a delay)",
                            describe(k, m),
                            stage_name(design, below)
                        ))
                    })?,
            };
            times[k] = base + delay_s;
        }
    }
    Ok(times)
}

/// The separation time of each stage, s since launch (infinite for never and for the top one).
fn separation_times_s(design: &Design, ignitions_s: &[f64]) -> Result<Vec<f64>> {
    let motor_stage: Vec<usize> = design.motors.iter().map(|m| stage_of(&design.stages, m.mount)).collect();
    let motor_stage = &motor_stage;
    let in_stage = |s: usize| (0..design.motors.len()).filter(move |&j| motor_stage[j] == s);
    let mut times = vec![f64::INFINITY; design.stages.len()];
    for (s, stage) in design.stages.iter().enumerate() {
        let separation = stage.separation;
        let name = &stage.name;
        if s == 0 {
            if separation.event != SeparationEvent::Never {
                return Err(HprError::invalid(format!(
                    "stage `{name}` is the top stage, with nothing above it to separate from; its separation must be never, got {}",
                    separation.event.name()
                )));
            }
            continue;
        }
        let delay_s = separation.delay_s;
        if !(delay_s.is_finite() && delay_s >= 0.0) {
            return Err(HprError::invalid(format!(
                "stage `{name}`'s separation delay must be a finite number of seconds, zero or more, got {delay_s} s"
            )));
        }
        let base = match separation.event {
            SeparationEvent::Never => continue,
            SeparationEvent::Launch => Some(0.0),
            SeparationEvent::Ignition => in_stage(s).map(|j| ignitions_s[j]).reduce(f64::min),
            SeparationEvent::Burnout => {
                in_stage(s).map(|j| ignitions_s[j] + design.motors[j].motor.burn_time_s()).reduce(f64::max)
            }
            SeparationEvent::Ejection => in_stage(s)
                .filter_map(|j| {
                    let motor = &design.motors[j].motor;
                    motor.delay_s().map(|charge_s| ignitions_s[j] + motor.burn_time_s() + charge_s)
                })
                .reduce(f64::min),
            SeparationEvent::UpperIgnition => {
                let above = axial_above(&design.stages, s).unwrap_or(0);
                in_stage(above).map(|j| ignitions_s[j]).reduce(f64::min)
            }
        };
        let base = base.ok_or_else(|| {
            let why = match separation.event {
                SeparationEvent::Burnout | SeparationEvent::Ignition => format!("stage `{name}` has no motor"),
                SeparationEvent::Ejection => format!("no motor of stage `{name}` has an ejection charge (a delay)"),
                _ => format!(
                    "stage `{}` above it has no motor",
                    design.stages[axial_above(&design.stages, s).unwrap_or(0)].name
                ),
            };
            HprError::invalid(format!(
                "stage `{name}` separates at {}, which never comes: {why}",
                separation.event.name()
            ))
        })?;
        times[s] = base + delay_s;
    }
    Ok(times)
}

/// The part's placement, for the parts that have one.
fn placement_mut(kind: &mut ComponentKind) -> Option<&mut Placement> {
    match kind {
        ComponentKind::FinSet(f) => Some(&mut f.placement),
        ComponentKind::TubeFinSet(t) => Some(&mut t.placement),
        ComponentKind::InnerTube(t) => Some(&mut t.placement),
        ComponentKind::Ring(r) => Some(&mut r.placement),
        ComponentKind::LaunchLug(l) => Some(&mut l.placement),
        ComponentKind::RailButton(b) => Some(&mut b.placement),
        ComponentKind::Mass(m) => Some(&mut m.placement),
        _ => None,
    }
}

/// The stages' part ranges in the design's list.
fn part_ranges(design: &Design) -> Vec<Range<usize>> {
    let stages = &design.stages;
    (0..stages.len())
        .map(|s| stages[s].first_component..stages.get(s + 1).map_or(design.components.len(), |n| n.first_component))
        .collect()
}

impl Rocket {
    /// The staged flight's plan, or `None` for a rocket of one stage. Refused, naming the stage,
    /// when it cannot be flown: a stage with no parts, a part attached across stages, a
    /// separation of the top stage or one that never comes, a motor that lights or still burns
    /// after its stage has dropped away.
    pub fn staging(&self) -> Result<Option<Staging>> {
        let design = &self.design;
        let ignitions_s = ignition_times_s(design)?;
        if design.stages.len() <= 1 {
            return Ok(None);
        }
        let o = design.overrides;
        if o.inertia_axial_kg_m2.is_some() || o.inertia_transverse_kg_m2.is_some() {
            return Err(HprError::invalid(
                "a staged rocket's inertia overrides go on its parts (each stage flies on its own), got overrides of the whole structure's inertia",
            ));
        }
        // A whole structure's mass and centre of mass (a Monte Carlo draw's) scale each body's
        // structure by the same fraction and shift it by the same distance.
        let structure_draw = if o == RocketOverrides::default() {
            None
        } else {
            let mut plain = Design::clone(design);
            plain.overrides = RocketOverrides::default();
            let nominal = Rocket::from_design(plain)?.compiled.structure;
            Some((o.mass_kg.map_or(1.0, |kg| kg / nominal.mass_kg), o.cg_m.map_or(0.0, |cg| cg - nominal.cg_m)))
        };
        if design.stages[0].first_component != 0 {
            return Err(HprError::invalid(format!(
                "the top stage `{}` must begin at the first part, got part {}",
                design.stages[0].name, design.stages[0].first_component
            )));
        }
        if design.stages[0].is_beside() {
            return Err(HprError::invalid(format!(
                "the top stage `{}` must be the stack's own, not one flown beside it",
                design.stages[0].name
            )));
        }
        let ranges = part_ranges(design);
        for (s, range) in ranges.iter().enumerate() {
            let name = &design.stages[s].name;
            if let Some(beside) = design.stages[s].beside {
                if !(beside.count >= 1 && beside.radial_m.is_finite() && beside.radial_m >= 0.0) {
                    return Err(HprError::invalid(format!(
                        "stage `{name}` flies beside the stack as copies at a distance off the axis: expected at least one copy and a distance of zero or more, got {} copies at {} m",
                        beside.count, beside.radial_m
                    )));
                }
                if !(beside.angle_rad.is_finite() && beside.forward_end_m.is_finite()) {
                    return Err(HprError::invalid(format!(
                        "stage `{name}`'s angle and forward end beside the stack must be finite, got {} rad and {} m",
                        beside.angle_rad, beside.forward_end_m
                    )));
                }
            }
            if range.is_empty() {
                return Err(HprError::invalid(format!("stage `{name}` has no parts; add a body part to it")));
            }
            if !design.components[range.start].kind.is_body() {
                return Err(HprError::invalid(format!(
                    "stage `{name}` must begin with a body part, got the {}",
                    label(&design.components[range.start], range.start)
                )));
            }
            for i in range.clone() {
                if let Some(parent) = design.components[i].parent {
                    if !range.contains(&parent) {
                        return Err(HprError::invalid(format!(
                            "the {} in stage `{name}` is attached to a part of another stage (part {parent})",
                            label(&design.components[i], i)
                        )));
                    }
                }
            }
        }
        for parachute in &design.parachutes {
            if parachute.stage >= design.stages.len() {
                return Err(HprError::invalid(format!(
                    "parachute `{}` is in stage {}, but the rocket has {} stages",
                    parachute.name,
                    parachute.stage,
                    design.stages.len()
                )));
            }
        }
        let separations_s = separation_times_s(design, &ignitions_s)?;

        // The drops in time order, the lower stage first at a tie.
        let mut order: Vec<usize> = (1..design.stages.len()).filter(|&s| separations_s[s].is_finite()).collect();
        order.sort_by(|&a, &b| separations_s[a].total_cmp(&separations_s[b]).then(b.cmp(&a)));
        let mut notes = Vec::new();
        let mut bottom = design.stages.len();
        let mut splits: Vec<(usize, f64, Range<usize>)> = Vec::new();
        for s in order {
            if s < bottom {
                let name = &design.stages[s].name;
                if design.stages[s].is_beside() && s + 1 != bottom {
                    return Err(HprError::invalid(format!(
                        "stage `{name}`, beside the stack, separates at {:.3} s while stage `{}` below it is still on; hpr flies a beside stage's separation once the stages after it have dropped away",
                        separations_s[s], design.stages[s + 1].name
                    )));
                }
                // A stage beside the stack goes with the stage it sits on.
                for k in s + 1..bottom {
                    let host = axial_above(&design.stages, k).unwrap_or(0);
                    if design.stages[k].is_beside() && host < s {
                        return Err(HprError::invalid(format!(
                            "stage `{}`, beside stage `{}`, would drop away with stage `{name}` at {:.3} s; list a beside stage right after the stage it sits on",
                            design.stages[k].name, design.stages[host].name, separations_s[s]
                        )));
                    }
                }
                splits.push((s, separations_s[s], s..bottom));
                bottom = s;
            } else {
                notes.push(format!(
                    "stage `{}` would separate at {:.3} s, but it had already dropped away with the stages above it; they fly on as one body",
                    design.stages[s].name, separations_s[s]
                ));
            }
        }
        // When each stage leaves the stack (infinite for the stages that stay).
        let mut dropped_at = vec![f64::INFINITY; design.stages.len()];
        for (_, time_s, stages) in &splits {
            for s in stages.clone() {
                dropped_at[s] = *time_s;
            }
        }
        // A dropped body's motor still burning pushes it along its airflow (the Stages
        // chapter); one that would light only after its stage has gone cannot be flown.
        for (k, m) in design.motors.iter().enumerate() {
            let s = stage_of(&design.stages, m.mount);
            if ignitions_s[k] >= dropped_at[s] {
                return Err(HprError::invalid(format!(
                    "motor {k} ({}) in stage `{}` lights at {:.3} s, but the stage drops away at {:.3} s; a dropped stage's motors must light before it goes",
                    motor_name(m),
                    design.stages[s].name,
                    ignitions_s[k],
                    dropped_at[s]
                )));
            }
        }
        // Stages beside the stack that never leave it fly as part of one rocket.
        if splits.is_empty() && design.stages[1..].iter().all(Stage::is_beside) {
            return Ok(None);
        }

        let mut segments = Vec::new();
        let mut dropped = Vec::new();
        let mut top_end = design.stages.len();
        for (_, time_s, stages) in &splits {
            let (rocket, parachutes) = self.body(0..top_end, &ignitions_s, &separations_s, structure_draw)?;
            segments.push(StackSegment {
                name: design.stages[0].name.clone(),
                stages: 0..top_end,
                rocket,
                until_s: *time_s,
                parachutes,
            });
            let (rocket, parachutes) = self.body(stages.clone(), &ignitions_s, &separations_s, structure_draw)?;
            let forward_end_m = self.compiled.extents_m[design.stages[stages.start].first_component].0;
            dropped.push(DroppedBody {
                name: design.stages[stages.start].name.clone(),
                stages: stages.clone(),
                tumbling_drag_area_m2: rocket.tumbling_drag_area_m2(),
                rocket,
                separation_s: *time_s,
                forward_end_m,
                parachutes,
            });
            top_end = stages.start;
        }
        let (rocket, parachutes) = self.body(0..top_end, &ignitions_s, &separations_s, structure_draw)?;
        segments.push(StackSegment {
            name: design.stages[0].name.clone(),
            stages: 0..top_end,
            rocket,
            until_s: f64::INFINITY,
            parachutes,
        });
        Ok(Some(Staging { segments, dropped, notes }))
    }

    /// The rocket of the stages `stages` alone, its positions from its own forward end, every
    /// motor lit at its resolved time, and the design's index of each of its parachutes.
    fn body(
        &self,
        stages: Range<usize>,
        ignitions_s: &[f64],
        separations_s: &[f64],
        structure_draw: Option<(f64, f64)>,
    ) -> Result<(Rocket, Vec<usize>)> {
        let design = &self.design;
        let ranges = part_ranges(design);
        let parts = ranges[stages.start].start..ranges[stages.end - 1].end;
        let forward_end_m = self.compiled.extents_m[parts.start].0;
        let mut components = Vec::with_capacity(parts.len());
        for i in parts.clone() {
            let mut component = design.components[i].clone();
            component.parent = component.parent.map(|p| p - parts.start);
            // Body radii as the whole stack resolved them (a tube's default is its neighbour's).
            if let Some(body) = self.compiled.bodies.iter().chain(&self.compiled.side_bodies).find(|b| b.component == i)
            {
                match &mut component.kind {
                    ComponentKind::BodyTube(tube) => tube.outer_radius_m = Some(body.section.r_fore_m),
                    ComponentKind::Transition(t) => t.fore_radius_m = Some(body.section.r_fore_m),
                    _ => {}
                }
            }
            if let Some(placement) = placement_mut(&mut component.kind) {
                if placement.position == Position::FromNoseTip {
                    placement.offset_m -= forward_end_m;
                }
            }
            components.push(component);
        }
        let mut motor_index = vec![None; design.motors.len()];
        let mut motors = Vec::new();
        for (k, m) in design.motors.iter().enumerate() {
            if parts.contains(&m.mount) {
                motor_index[k] = Some(motors.len());
                motors.push(MountedMotor {
                    mount: m.mount - parts.start,
                    motor: m.motor.clone(),
                    nozzle_m: m.nozzle_m.map(|x| x - forward_end_m),
                    ignition: Ignition { event: IgnitionEvent::Launch, delay_s: ignitions_s[k] },
                });
            }
        }
        let origins: Vec<usize> =
            (0..design.parachutes.len()).filter(|&p| stages.contains(&design.parachutes[p].stage)).collect();
        let mut parachutes = Vec::with_capacity(origins.len());
        for &p in &origins {
            let mut parachute = design.parachutes[p].clone();
            let stage = stage_name(design, parachute.stage);
            if parachute.trigger == Trigger::LowerStageSeparation {
                // At the separation of the stage below, a time the plan knows (never, when none).
                let below_s = separations_s.get(parachute.stage + 1).copied().unwrap_or(f64::INFINITY);
                if below_s.is_finite() {
                    parachute.trigger = Trigger::Time { time_s: below_s };
                }
            }
            parachute.stage = 0;
            if let Trigger::MotorDelay { motor } = parachute.trigger {
                let own = motor_index.get(motor).copied().flatten().ok_or_else(|| {
                    HprError::invalid(format!(
                        "parachute `{}` in {stage} opens at the ejection charge of motor {motor}, which is not in the body it flies with",
                        parachute.name
                    ))
                })?;
                parachute.trigger = Trigger::MotorDelay { motor: own };
            }
            if let Some(other) = parachute.released_by {
                let own = origins.iter().position(|&q| q == other).ok_or_else(|| {
                    HprError::invalid(format!(
                        "parachute `{}` in {stage} is released by parachute {other}, which is not in the body it flies with",
                        parachute.name
                    ))
                })?;
                parachute.released_by = Some(own);
            }
            parachutes.push(parachute);
        }
        // The stages beside the stack that fly with this body keep their places (the body's first
        // stage is its own stack: a dropped set of boosters flies as one of its copies).
        let body_stages: Vec<Stage> = if stages.clone().skip(1).any(|s| design.stages[s].is_beside()) {
            stages
                .clone()
                .map(|s| {
                    let mut stage = design.stages[s].clone();
                    stage.first_component -= parts.start;
                    if s == stages.start {
                        stage.beside = None;
                        stage.separation = super::stages::Separation { event: SeparationEvent::Never, delay_s: 0.0 };
                    }
                    if let Some(beside) = &mut stage.beside {
                        beside.forward_end_m -= forward_end_m;
                    }
                    stage
                })
                .collect()
        } else {
            Vec::new()
        };
        let mut body = Design {
            name: design.stages[stages.start].name.clone(),
            diameter_m: design.diameter_m,
            components,
            motors,
            parachutes,
            overrides: RocketOverrides::default(),
            body_lift: design.body_lift,
            base_drag: design.base_drag,
            configuration: design.configuration.clone(),
            notes: Vec::new(),
            stages: body_stages,
            unchecked: design.unchecked,
        };
        let build = |design: Design| {
            if stages.start == 0 {
                Rocket::from_stack_design(design)
            } else {
                Rocket::from_dropped_design(design)
            }
        };
        if let Some((mass_scale, cg_shift_m)) = structure_draw {
            let own = build(body.clone())?.compiled.structure;
            body.overrides.mass_kg = Some(own.mass_kg * mass_scale);
            body.overrides.cg_m = Some(own.cg_m + cg_shift_m);
        }
        Ok((build(body)?, origins))
    }
}
