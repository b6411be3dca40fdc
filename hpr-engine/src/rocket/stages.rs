//! A rocket in stages: which parts each stage holds, when each motor lights and when each stage
//! lets go of the stack above it.
//!
//! The events are OpenRocket's (its technical documentation, Niskanen 2013, §2.3 on staging, and
//! its file format's ignition and separation events; the book's Stages chapter): a motor lights
//! at launch, at the burnout or the ejection charge of the stage below, each plus a delay (an air
//! start); a stage below the top one separates at launch, at its own motors' ignition, burnout or
//! ejection charge, when the stage above lights, each plus a delay, or never. Every one of these
//! is a time fixed by the motors' burn times and delays, so the whole plan is worked out before
//! the flight, and an event can only name the stage below, which makes loops impossible.

use serde::{Deserialize, Serialize};

/// What a motor's ignition waits for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum IgnitionEvent {
    /// Launch (the motors of the bottom stage).
    #[default]
    Launch,
    /// The burnout of the last motor of the stage below.
    BurnoutBelow,
    /// The first ejection charge of the stage below (its motor's burnout plus its delay).
    EjectionBelow,
}

impl IgnitionEvent {
    /// Every event with its `snake_case` name.
    pub const NAMED: [(IgnitionEvent, &'static str); 3] = [
        (IgnitionEvent::Launch, "launch"),
        (IgnitionEvent::BurnoutBelow, "burnout_below"),
        (IgnitionEvent::EjectionBelow, "ejection_below"),
    ];

    /// The event's `snake_case` name.
    pub fn name(self) -> &'static str {
        Self::NAMED.iter().find(|(e, _)| *e == self).map_or("launch", |(_, n)| n)
    }
}

impl std::str::FromStr for IgnitionEvent {
    type Err = hpr_api::HprError;

    fn from_str(text: &str) -> hpr_api::Result<Self> {
        let wanted = hpr_models::normalise_choice(text);
        Self::NAMED.iter().find(|(_, name)| *name == wanted).map(|(e, _)| *e).ok_or_else(|| {
            hpr_api::HprError::invalid(format!(
                "a motor's ignition must be one of launch, burnout_below, ejection_below, got `{text}`"
            ))
        })
    }
}

/// When a motor lights: an event and a delay after it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Ignition {
    /// What it waits for.
    pub event: IgnitionEvent,
    /// Seconds after the event, zero or more.
    #[serde(default)]
    pub delay_s: f64,
}

impl Ignition {
    /// True for the default, at launch with no delay (left out of a design's JSON).
    pub fn is_at_launch(&self) -> bool {
        *self == Self::default()
    }
}

/// What a stage's separation from the stack above it waits for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SeparationEvent {
    /// It stays on to the ground.
    Never,
    /// Launch (plus the delay: a separation at a time).
    Launch,
    /// The first ignition of the stage's own motors.
    Ignition,
    /// The burnout of the stage's own last motor.
    Burnout,
    /// The stage's own first ejection charge.
    Ejection,
    /// The first ignition of the stage above (OpenRocket's default).
    #[default]
    UpperIgnition,
}

impl SeparationEvent {
    /// Every event with its `snake_case` name.
    pub const NAMED: [(SeparationEvent, &'static str); 6] = [
        (SeparationEvent::Never, "never"),
        (SeparationEvent::Launch, "launch"),
        (SeparationEvent::Ignition, "ignition"),
        (SeparationEvent::Burnout, "burnout"),
        (SeparationEvent::Ejection, "ejection"),
        (SeparationEvent::UpperIgnition, "upper_ignition"),
    ];

    /// The event's `snake_case` name.
    pub fn name(self) -> &'static str {
        Self::NAMED.iter().find(|(e, _)| *e == self).map_or("never", |(_, n)| n)
    }
}

impl std::str::FromStr for SeparationEvent {
    type Err = hpr_api::HprError;

    fn from_str(text: &str) -> hpr_api::Result<Self> {
        let wanted = hpr_models::normalise_choice(text);
        Self::NAMED.iter().find(|(_, name)| *name == wanted).map(|(e, _)| *e).ok_or_else(|| {
            hpr_api::HprError::invalid(format!(
                "a stage's separation must be one of never, launch, ignition, burnout, ejection, upper_ignition, got `{text}`"
            ))
        })
    }
}

/// When a stage separates: an event and a delay after it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Separation {
    /// What it waits for.
    pub event: SeparationEvent,
    /// Seconds after the event, zero or more.
    #[serde(default)]
    pub delay_s: f64,
}

/// Where a stage flown beside the stack sits: OpenRocket's parallel stage (strap-on boosters) or
/// a pod set, `count` copies of its parts spaced evenly round the rocket's axis.
///
/// Its parts are a little rocket of their own (a nose or tube first, then its other body parts
/// and what they hold), drawn and weighed once and flown `count` times: their mass at the copies'
/// distance off the axis (the parallel-axis terms averaged over the roll angle), their drag and
/// their fins' and bodies' normal force added to the stack's, their motors' thrust along the
/// stack's axis (an even set's moments cancel; an uneven one's are left out, as OpenRocket
/// leaves them; see the book's Stages chapter).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Beside {
    /// How many copies, 1 or more.
    pub count: u32,
    /// Each copy's axis from the rocket's, m.
    pub radial_m: f64,
    /// The first copy's angle round the axis, rad (the others follow at 2π/count).
    #[serde(default)]
    pub angle_rad: f64,
    /// Its forward end aft of the nose tip, m.
    pub forward_end_m: f64,
}

/// One stage: its name, where its parts begin in the design's list, and its separation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stage {
    /// The stage's name (`sustainer`, `booster`).
    pub name: String,
    /// The index of its first part; its parts run to the next stage's first (the top stage's
    /// is 0). Stages are listed top first.
    pub first_component: usize,
    /// When it lets go of the stack above it (never, for the top stage).
    #[serde(default)]
    pub separation: Separation,
    /// Set for a stage flown beside the stack (boosters, pods), not below it: its parts come
    /// after those of the stage it sits on, which it separates from (when the stage it sits on
    /// drops away, it goes with it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beside: Option<Beside>,
}

impl Stage {
    /// True for a stage flown beside the stack.
    pub fn is_beside(&self) -> bool {
        self.beside.is_some()
    }
}

impl super::Rocket {
    /// Starts a new stage below the parts so far, named `name`: the parts, motors and
    /// parachutes added from now on are in it. The first call makes the parts before it the top
    /// stage, `sustainer`. The new stage separates when the stage above lights (OpenRocket's
    /// default) until [`super::Rocket::separate`] says otherwise. Returns the stage's index.
    pub fn add_stage(&mut self, name: &str) -> hpr_api::Result<usize> {
        let name = name.trim();
        if name.is_empty() {
            return Err(hpr_api::HprError::invalid("a stage needs a name, got an empty one"));
        }
        self.update(|design| {
            if design.components.is_empty() {
                return Err(hpr_api::HprError::invalid(format!(
                    "stage `{name}` goes below the stage above it; add the top stage's parts first, got none"
                )));
            }
            if design.stages.is_empty() {
                design.stages.push(Stage {
                    name: "sustainer".into(),
                    first_component: 0,
                    separation: Separation { event: SeparationEvent::Never, delay_s: 0.0 },
                    beside: None,
                });
            }
            if design.stages.iter().any(|s| s.name == name) {
                return Err(hpr_api::HprError::invalid(format!(
                    "the rocket has a stage named `{name}` already; give each stage its own name"
                )));
            }
            let first_component = design.components.len();
            if design.stages.last().is_some_and(|s| s.first_component == first_component) {
                let empty = &design.stages.last().map(|s| s.name.clone()).unwrap_or_default();
                return Err(hpr_api::HprError::invalid(format!(
                    "stage `{empty}` has no parts; add a body part to it before adding stage `{name}`"
                )));
            }
            design.stages.push(Stage {
                name: name.to_string(),
                first_component,
                separation: Separation::default(),
                beside: None,
            });
            Ok(design.stages.len() - 1)
        })
    }

    /// Starts a stage flown beside the stack, named `name`: `beside.count` boosters or pods
    /// round the axis, beside the stage added before it. The parts added from now on are each
    /// copy's, the first a tube (or a nose) from `beside.forward_end_m` aft. It separates at its
    /// own motors' burnout until [`super::Rocket::separate`] says otherwise (never, for pods
    /// that stay on). Returns the stage's index.
    pub fn add_beside_stage(&mut self, name: &str, beside: Beside) -> hpr_api::Result<usize> {
        if beside.count == 0 || !(beside.radial_m.is_finite() && beside.radial_m >= 0.0) {
            return Err(hpr_api::HprError::invalid(format!(
                "stage `{name}` flies beside the stack as copies off the axis: expected at least one copy and a distance of zero or more, got {} copies at {} m",
                beside.count, beside.radial_m
            )));
        }
        if !(beside.angle_rad.is_finite() && beside.forward_end_m.is_finite()) {
            return Err(hpr_api::HprError::invalid(format!(
                "stage `{name}`'s angle and forward end must be finite, got {} rad and {} m",
                beside.angle_rad, beside.forward_end_m
            )));
        }
        let index = self.add_stage(name)?;
        self.update(|design| {
            let stage = &mut design.stages[index];
            stage.beside = Some(beside);
            stage.separation = Separation { event: SeparationEvent::Burnout, delay_s: 0.0 };
            Ok(index)
        })
    }

    /// Sets when stage `stage` (its name) lets go of the stack above it.
    pub fn separate(&mut self, stage: &str, separation: Separation) -> hpr_api::Result<()> {
        self.update(|design| {
            let names: Vec<&str> = design.stages.iter().map(|s| s.name.as_str()).collect();
            let index = design.stages.iter().position(|s| s.name == stage).ok_or_else(|| {
                hpr_api::HprError::NotFound(format!(
                    "no stage named `{stage}`; the stages are: {}",
                    if names.is_empty() { "none (add one with add_stage)".to_string() } else { names.join(", ") }
                ))
            })?;
            if index == 0 && separation.event != SeparationEvent::Never {
                return Err(hpr_api::HprError::invalid(format!(
                    "stage `{stage}` is the top stage, with nothing above it to separate from; separate a stage below it"
                )));
            }
            if !(separation.delay_s.is_finite() && separation.delay_s >= 0.0) {
                return Err(hpr_api::HprError::invalid(format!(
                    "stage `{stage}`'s separation delay must be a finite number of seconds, zero or more, got {} s",
                    separation.delay_s
                )));
            }
            design.stages[index].separation = separation;
            Ok(())
        })
    }

    /// Sets when motor `motor` (its index) lights.
    pub fn set_ignition(&mut self, motor: usize, ignition: Ignition) -> hpr_api::Result<()> {
        if !(ignition.delay_s.is_finite() && ignition.delay_s >= 0.0) {
            return Err(hpr_api::HprError::invalid(format!(
                "a motor's ignition delay must be a finite number of seconds, zero or more, got {} s",
                ignition.delay_s
            )));
        }
        self.update(|design| {
            let count = design.motors.len();
            let mounted = design.motors.get_mut(motor).ok_or_else(|| {
                hpr_api::HprError::invalid(format!("there is no motor {motor}; the rocket has {count} motors"))
            })?;
            mounted.ignition = ignition;
            Ok(())
        })
    }

    /// The stages, top first (empty for a rocket of one stage).
    pub fn stages(&self) -> &[Stage] {
        &self.design.stages
    }
}
