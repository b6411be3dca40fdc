//! The design as data: everything a rocket is, serializable as the rocket's JSON.

use serde::{Deserialize, Serialize};

use super::component::Component;
use super::stages::{Ignition, Stage};
use crate::airframe::Parachute;
use crate::motor::Motor;

/// A motor in a motor mount.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MountedMotor {
    /// The index of the [`super::component::InnerTube`] with a motor mount that holds it.
    pub mount: usize,
    /// The motor (one of the mount's cluster; the cluster count multiplies it).
    pub motor: Motor,
    /// The nozzle's position aft of the nose tip, m, in place of the mount's aft end plus its
    /// overhang (for designs that give motor positions directly, as RocketPy's do).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nozzle_m: Option<f64>,
    /// When it lights (at launch by default).
    #[serde(default, skip_serializing_if = "Ignition::is_at_launch")]
    pub ignition: Ignition,
}

/// Overrides of the whole structure without its motors, as RocketPy's `mass`, `inertia` and
/// `center_of_mass_without_motor` give it, or OpenRocket's rocket-level overrides.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct RocketOverrides {
    /// Mass without motors, kg (the computed inertia scales with it unless given below).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// Centre of mass without motors, aft of the nose tip, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cg_m: Option<f64>,
    /// Inertia about the body axis without motors, kg·m².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia_axial_kg_m2: Option<f64>,
    /// Inertia about a transverse axis through the centre of mass without motors, kg·m².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia_transverse_kg_m2: Option<f64>,
}

/// The whole design of a rocket.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// The rocket's name.
    pub name: String,
    /// The airframe's outside diameter, m (the nose's default base diameter).
    pub diameter_m: f64,
    /// The parts, nose first.
    pub components: Vec<Component>,
    /// The motors, each lit at its ignition.
    #[serde(default)]
    pub motors: Vec<MountedMotor>,
    /// The recovery devices, in order.
    #[serde(default)]
    pub parachutes: Vec<Parachute>,
    /// Overrides of the structure's mass properties.
    #[serde(default)]
    pub overrides: RocketOverrides,
    /// Whether the body's parts add Galejs's lift at angle of attack (OpenRocket does;
    /// RocketPy does not).
    #[serde(default = "yes")]
    pub body_lift: bool,
    /// How the aft end's base drag is worked out (OpenRocket's unless chosen).
    #[serde(default, skip_serializing_if = "is_openrocket_base")]
    pub base_drag: crate::aero::drag::BaseDrag,
    /// The motor configuration a design file's rocket was read in, if it named one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub configuration: Option<String>,
    /// What reading a design file said (warnings, parts not flown), in order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
    /// The stages, top first (none: the rocket is one stage).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stages: Vec<Stage>,
    /// What the program that wrote the design file flies without checking, which hpr then flies
    /// too (set only by a reader, which notes each part it lets through).
    #[serde(default, skip_serializing_if = "Unchecked::is_none")]
    pub unchecked: Unchecked,
}

/// Checks a design file's own program does not make, and that hpr leaves out for a design read
/// from such a file. OpenRocket flies a motor wider than the bore of its mount and a mass placed
/// well past the end of the rocket (its component model only sums them), and stores its
/// simulations of them; hpr flies them the same so that its results can be compared. A design
/// written by hand has both checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Unchecked {
    /// A motor may be wider than its mount's bore, up to the rocket's widest body.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub motor_fit: bool,
    /// A part other than a body part may lie up to the rocket's own length ahead of the nose tip
    /// or past the aft end, not only a tenth of it.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub placement: bool,
}

impl Unchecked {
    /// Every check made.
    pub fn is_none(&self) -> bool {
        *self == Self::default()
    }
}

fn yes() -> bool {
    true
}

fn is_openrocket_base(model: &crate::aero::drag::BaseDrag) -> bool {
    *model == crate::aero::drag::BaseDrag::OpenRocket
}

impl PartialEq for Design {
    fn eq(&self, other: &Self) -> bool {
        // Parachutes hold models without PartialEq: compare their JSON.
        let chutes = |d: &Design| serde_json::to_value(&d.parachutes).ok();
        self.name == other.name
            && self.diameter_m == other.diameter_m
            && self.components == other.components
            && self.motors == other.motors
            && self.overrides == other.overrides
            && self.body_lift == other.body_lift
            && self.base_drag == other.base_drag
            && self.configuration == other.configuration
            && self.notes == other.notes
            && self.stages == other.stages
            && self.unchecked == other.unchecked
            && chutes(self) == chutes(other)
    }
}
