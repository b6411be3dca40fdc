//! The rocket: its design (a list of [`Component`]s, motors, parachutes and overrides), the
//! builder's `add_*` calls over it, and what it answers: mass properties, stability, drag.
//!
//! Build one part by part from the nose back, as the book's Python chapter does:
//!
//! ```
//! use hpr_engine::rocket::{FinOptions, NoseOptions, NoseShape, Rocket, TubeOptions};
//!
//! let mut rocket = Rocket::new("My 54 mm rocket", 0.0563).unwrap();
//! rocket.add_nose(NoseShape::Ogive, 0.22, "abs", NoseOptions { wall_m: Some(0.0015), ..Default::default() }).unwrap();
//! rocket.add_tube(0.9, 0.00115, "kraft_phenolic", TubeOptions::default()).unwrap();
//! rocket.add_fins(3, FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003175, "birch_plywood")).unwrap();
//! let margin = rocket.margin(0.0, 0.3).unwrap();
//! assert!(margin.cp_m > margin.cg_m);
//! ```
//!
//! Or give the parts as data with [`Rocket::add_component`] (what a design-file reader does):
//! the `add_*` calls are thin sugar over it. Every change re-checks and re-compiles the design,
//! so a misuse is refused where it happens and the flight's questions ([`crate::airframe::Airframe`])
//! are answered from geometry worked out once.

mod airframe_impl;
mod build_up_drag;
mod builder;
mod compiled;
pub mod component;
mod design;
mod dispersed;
mod json;
mod layout;
mod outline;
pub mod shape;
mod stability;
pub mod stages;
mod staging;
mod structure;
mod tumbling;

use std::sync::Arc;

use hpr_api::{AirState, HprError, Result};

pub use build_up_drag::BuildUpDrag;
pub use builder::{
    FinOptions, MassOptions, MotorTubeOptions, NoseOptions, ParachuteOptions, TransitionOptions, TubeOptions,
};
pub use component::{
    BodyTube, Component, ComponentKind, CrossSection, FinSet, InnerTube, LaunchLug, MassKind, MassPart, MotorMount,
    Nose, Overrides, PartMaterial, Placement, Planform, Position, RailButton, Repeat, Ring, Shoulder, Transition,
    TubeFinSet, REGULAR_PAINT_ROUGHNESS_M,
};
pub use design::{Design, MountedMotor, RocketOverrides, Unchecked};
pub use dispersed::DispersedParts;
pub use hpr_models::normalise_choice;
pub use layout::{parts_off_the_rocket, parts_past_their_body_part};
pub use outline::PlacedMotor;
pub use shape::{NoseShape, Profile};
pub use stability::Margin;
pub use stages::{Beside, Ignition, IgnitionEvent, Separation, SeparationEvent, Stage};
pub use staging::{DroppedBody, StackSegment, Staging};

use crate::aero::drag::DragBreakdown;
use crate::airframe::{LiftingSurface, MassProperties, Parachute};
use crate::mass::MassElement;
use crate::motor::Motor;
use compiled::Compiled;
use layout::Piece;

/// A rocket: its design and the compiled form the flight reads, each shared, so a copy of the
/// rocket (its own drag model holds one) costs two reference counts.
#[derive(Debug, Clone)]
pub struct Rocket {
    design: Arc<Design>,
    compiled: Arc<Compiled>,
}

impl PartialEq for Rocket {
    fn eq(&self, other: &Self) -> bool {
        self.design == other.design
    }
}

impl Rocket {
    /// An empty rocket: a name and the airframe's outside diameter, m.
    pub fn new(name: impl Into<String>, diameter_m: f64) -> Result<Self> {
        hpr_api::require_positive("a rocket's diameter", diameter_m, "m")?;
        Self::from_design(Design {
            name: name.into(),
            diameter_m,
            components: Vec::new(),
            motors: Vec::new(),
            parachutes: Vec::new(),
            overrides: RocketOverrides::default(),
            body_lift: true,
            base_drag: crate::aero::drag::BaseDrag::OpenRocket,
            configuration: None,
            notes: Vec::new(),
            stages: Vec::new(),
            unchecked: Default::default(),
        })
    }

    /// A rocket from a whole design, checked.
    pub fn from_design(design: Design) -> Result<Self> {
        hpr_api::require_positive("a rocket's diameter", design.diameter_m, "m")?;
        let compiled = Compiled::new(&design, Piece::Whole)?;
        Ok(Self { design: Arc::new(design), compiled: Arc::new(compiled) })
    }

    /// The stack of a staged rocket's upper stages, part of a rocket already checked whole.
    pub(crate) fn from_stack_design(design: Design) -> Result<Self> {
        let compiled = Compiled::new(&design, Piece::Stack)?;
        Ok(Self { design: Arc::new(design), compiled: Arc::new(compiled) })
    }

    /// A stage that has dropped away, whose first part is a body tube or a transition, not a
    /// nose: flown as a tumbling body, its mass properties and outline are all it needs.
    pub(crate) fn from_dropped_design(design: Design) -> Result<Self> {
        let compiled = Compiled::new(&design, Piece::Dropped)?;
        Ok(Self { design: Arc::new(design), compiled: Arc::new(compiled) })
    }

    /// The design.
    pub fn design(&self) -> &Design {
        &self.design
    }

    /// Changes the design through `change`, keeping the change only if the result is a valid
    /// rocket.
    pub fn update<T>(&mut self, change: impl FnOnce(&mut Design) -> Result<T>) -> Result<T> {
        let mut design = Design::clone(&self.design);
        let value = change(&mut design)?;
        let compiled = Compiled::new(&design, Piece::Whole)?;
        self.design = Arc::new(design);
        self.compiled = Arc::new(compiled);
        Ok(value)
    }

    /// The rocket's name.
    pub fn name(&self) -> &str {
        &self.design.name
    }

    /// The diameter it was made with, m.
    pub fn diameter_m(&self) -> f64 {
        self.design.diameter_m
    }

    /// The parts, nose first.
    pub fn components(&self) -> &[Component] {
        &self.design.components
    }

    /// Each part's forward and aft ends aft of the nose tip, m, in the order of
    /// [`Rocket::components`].
    pub fn component_extents_m(&self) -> &[(f64, f64)] {
        &self.compiled.extents_m
    }

    /// Where each instance of component `index` lies, its forward and aft ends aft of the nose
    /// tip, m, first to last: a part that is not repeated has one, its
    /// [`Rocket::component_extents_m`]; a repeat ([`Repeat`]) has its count. Empty for an index
    /// past the last part.
    pub fn instance_extents_m(&self, index: usize) -> impl Iterator<Item = (f64, f64)> + '_ {
        let part = self.design.components.get(index).zip(self.compiled.extents_m.get(index));
        let (repeat, extent) =
            part.map_or((Repeat { count: 0, spacing_m: 0.0 }, (0.0, 0.0)), |(c, e)| (c.kind.repeat(), *e));
        let anchor_m = self.compiled.anchors_m.get(index).copied().unwrap_or_default();
        let length_m = part.map_or(0.0, |(c, _)| layout::attached_length(&c.kind, None));
        (0..repeat.count).map(move |k| if repeat.count > 1 { repeat.instance_m(k, anchor_m, length_m) } else { extent })
    }

    /// The motors.
    pub fn motors(&self) -> &[MountedMotor] {
        &self.design.motors
    }

    /// The motor configuration a design file was read in.
    pub fn configuration(&self) -> Option<&str> {
        self.design.configuration.as_deref()
    }

    /// What reading a design file said.
    pub fn notes(&self) -> &[String] {
        &self.design.notes
    }

    /// Adds a note (a design-file reader's warning).
    pub fn add_note(&mut self, note: impl Into<String>) {
        Arc::make_mut(&mut self.design).notes.push(note.into());
    }

    /// Sets the configuration name.
    pub fn set_configuration(&mut self, configuration: Option<String>) {
        Arc::make_mut(&mut self.design).configuration = configuration;
    }

    /// Adds a part; returns its index (the `parent` of parts attached to it). Refused, with
    /// the rocket unchanged, when the part does not fit the design.
    pub fn add_component(&mut self, component: Component) -> Result<usize> {
        self.update(|design| {
            design.components.push(component);
            Ok(design.components.len() - 1)
        })
    }

    /// Replaces the structure's overrides.
    pub fn set_overrides(&mut self, overrides: RocketOverrides) -> Result<()> {
        self.update(|design| {
            design.overrides = overrides;
            Ok(())
        })
    }

    /// The structure's overrides.
    pub fn overrides(&self) -> RocketOverrides {
        self.design.overrides
    }

    /// Whether body lift is added at angle of attack (default true, as OpenRocket).
    pub fn set_body_lift(&mut self, body_lift: bool) {
        Arc::make_mut(&mut self.design).body_lift = body_lift;
    }

    /// How the aft end's base drag is worked out (default OpenRocket's, Niskanen eq. 3.94).
    pub fn set_base_drag(&mut self, model: crate::aero::drag::BaseDrag) -> Result<()> {
        // The drag build-up is compiled with the rocket: compile it again.
        self.update(|design| {
            design.base_drag = model;
            Ok(())
        })
    }

    /// Puts `motor` in the motor mount that is component `mount`; `nozzle_m` places its nozzle
    /// aft of the nose tip instead of at the mount's end plus overhang. Returns the motor's
    /// index.
    pub fn add_motor(&mut self, mount: usize, motor: Motor, nozzle_m: Option<f64>) -> Result<usize> {
        self.update(|design| {
            design.motors.push(MountedMotor { mount, motor, nozzle_m, ignition: Ignition::default() });
            Ok(design.motors.len() - 1)
        })
    }

    /// Puts `motor` in the last motor tube added, replacing any motor there (the builder's
    /// `set_motor`).
    pub fn set_motor(&mut self, motor: Motor) -> Result<()> {
        let mount = self
            .design
            .components
            .iter()
            .rposition(|c| matches!(&c.kind, ComponentKind::InnerTube(t) if t.motor_mount.is_some()))
            .ok_or_else(|| {
                HprError::invalid("a motor goes in a motor tube; add one with add_motor_tube first, got none")
            })?;
        self.update(|design| {
            design.motors.retain(|m| m.mount != mount);
            design.motors.push(MountedMotor { mount, motor, nozzle_m: None, ignition: Ignition::default() });
            Ok(())
        })
    }

    /// Adds a recovery device as the flight's [`Parachute`] (its drag model, trigger, lag and
    /// release); returns its index.
    pub fn add_parachute_device(&mut self, parachute: Parachute) -> Result<usize> {
        self.update(|design| {
            check_parachute(&parachute, design)?;
            design.parachutes.push(parachute);
            Ok(design.parachutes.len() - 1)
        })
    }

    /// The recovery devices.
    pub fn parachute_devices(&self) -> &[Parachute] {
        &self.design.parachutes
    }

    /// The reference diameter, m: the body's largest.
    pub fn reference_diameter_m(&self) -> f64 {
        self.compiled.reference_diameter_m
    }

    /// The reference area, m².
    pub fn reference_area_m2(&self) -> f64 {
        self.compiled.reference_area_m2
    }

    /// Nose tip to aft end, m.
    pub fn body_length_m(&self) -> f64 {
        self.compiled.length_m
    }

    /// The structure without motors (after overrides): mass, centre, inertia.
    pub fn structure_mass(&self) -> MassElement {
        self.compiled.structure
    }

    /// Mass, centre of mass and inertia at `time_s` since launch (motors light at 0 s).
    pub fn mass_properties(&self, time_s: f64) -> Result<MassProperties> {
        Ok(self.mass_and_thrust(time_s)?.0)
    }

    /// [`Rocket::mass_properties`] and the motors' total thrust at `time_s` since launch, from
    /// one state of each motor (a motor's state holds its thrust, the same bit for bit as its
    /// thrust alone).
    pub fn mass_and_thrust(&self, time_s: f64) -> Result<(MassProperties, f64)> {
        hpr_api::require_finite("a time", time_s, "s")?;
        let (motors, flow, thrust_n) = self.compiled.motors_mass(time_s)?;
        let total = MassElement::sum([self.compiled.structure, motors]);
        if total.mass_kg.is_nan() || total.mass_kg <= 0.0 {
            return Err(HprError::invalid(format!(
                "rocket `{}` must weigh something to fly, got {} kg",
                self.design.name, total.mass_kg
            )));
        }
        let mass = MassProperties {
            mass_kg: total.mass_kg,
            mass_flow_kg_s: flow,
            cg_m: total.cg_m,
            inertia_axial_kg_m2: total.inertia_axial_kg_m2,
            inertia_transverse_kg_m2: total.inertia_transverse_kg_m2,
        };
        Ok((mass, thrust_n))
    }

    /// The dry rocket: the structure and the motors' burnt-out casings.
    pub fn dry_mass_properties(&self) -> Result<MassElement> {
        let burnt_out =
            self.compiled.motors.iter().map(|m| m.ignition_s + m.motor.burn_time_s()).fold(0.0, f64::max) + 1.0;
        let (motors, _, _) = self.compiled.motors_mass(burnt_out)?;
        Ok(MassElement::sum([self.compiled.structure, motors]))
    }

    /// The lifting surfaces at `mach` and angle of attack `alpha_rad`: each body part whose
    /// ends differ, each fin set (with body interference) and, at angle of attack with body
    /// lift on, each body part's lift.
    pub fn lifting_surfaces(&self, mach: f64, alpha_rad: f64, surfaces: &mut Vec<LiftingSurface>) {
        surfaces.clear();
        let c = &self.compiled;
        // sin|α| once, for the potential-flow factor and every part's body lift (it was a
        // sine per part and evaluation); below 1e-9 rad neither reads it.
        let sin_abs_alpha = if alpha_rad.abs() >= 1e-9 { alpha_rad.abs().sin() } else { 0.0 };
        let factor = crate::aero::body::sin_alpha_over_alpha_given_sin(alpha_rad, sin_abs_alpha);
        for body in c.bodies.iter().chain(&c.side_bodies) {
            if body.cn_alpha_per_rad != 0.0 {
                surfaces.push(LiftingSurface { cn_alpha_per_rad: body.cn_alpha_per_rad * factor, cp_m: body.cp_m });
            }
        }
        for fins in &c.fins {
            surfaces.push(LiftingSurface {
                cn_alpha_per_rad: fins.cn_alpha_per_rad(mach, alpha_rad, c.reference_area_m2),
                cp_m: fins.cp_m(mach),
            });
        }
        for tubes in &c.tube_fins {
            surfaces.push(LiftingSurface {
                cn_alpha_per_rad: tubes.cn_alpha_per_rad(mach, c.reference_area_m2),
                cp_m: tubes.cp_m(),
            });
        }
        if self.design.body_lift && alpha_rad.abs() > 1e-9 {
            for body in c.bodies.iter().chain(&c.side_bodies) {
                let slope = crate::aero::body::body_lift_cn_alpha_given_sin(
                    body.integrals.plan_area_m2,
                    c.reference_area_m2,
                    alpha_rad,
                    sin_abs_alpha,
                    mach,
                );
                surfaces.push(LiftingSurface { cn_alpha_per_rad: slope, cp_m: body.integrals.plan_centroid_m });
            }
        }
    }

    /// hpr's own C_D0 at `mach` in sea-level standard air (the airspeed `mach` × 340.294 m/s
    /// sets the Reynolds number), on the reference area; `thrusting` lowers the base drag.
    pub fn cd0(&self, mach: f64, thrusting: bool) -> Result<f64> {
        Ok(self.drag_breakdown(mach, thrusting)?.total)
    }

    /// C_D0 and its parts at `mach` in sea-level standard air.
    pub fn drag_breakdown(&self, mach: f64, thrusting: bool) -> Result<DragBreakdown> {
        let air = AirState::sea_level_standard();
        self.drag_breakdown_in(mach, mach * air.speed_of_sound_m_s, &air, thrusting)
    }

    /// C_D0 and its parts at `mach` and `airspeed_m_s` in `air`.
    pub fn drag_breakdown_in(
        &self,
        mach: f64,
        airspeed_m_s: f64,
        air: &AirState,
        thrusting: bool,
    ) -> Result<DragBreakdown> {
        hpr_api::require_non_negative("a Mach number", mach, "")?;
        let reynolds = airspeed_m_s.abs() * self.compiled.length_m * air.density_kg_m3 / air.viscosity_pa_s;
        Ok(self.compiled.drag.breakdown_with(mach, reynolds, thrusting, &self.compiled.rough_frictions))
    }

    /// The Mach number hpr's own aerodynamics are trusted to
    /// ([`crate::aero::VALIDATED_MACH_LIMIT`]).
    pub fn validated_mach_limit() -> f64 {
        crate::aero::VALIDATED_MACH_LIMIT
    }

    /// Roll forcing (times each fin set's cant) and roll damping coefficients at `mach`.
    pub fn roll_coefficients(&self, mach: f64) -> (f64, f64) {
        let c = &self.compiled;
        let (mut forcing, mut damping) = (0.0, 0.0);
        for fins in &c.fins {
            // Fins without cant force no roll, and their forcing (a second Diederich slope per
            // evaluation) is not worked out: adding its 0 × slope would leave the sum as it is.
            if fins.cant_rad != 0.0 {
                forcing += fins.roll_forcing_per_rad(mach, c.reference_area_m2, c.reference_diameter_m) * fins.cant_rad;
            }
            damping += fins.roll_damping(mach, c.reference_area_m2, c.reference_diameter_m);
        }
        (forcing, damping)
    }

    /// OpenRocket's empirical pitch (or yaw) damping moment coefficient on A_ref·d at `time_s`
    /// for a rate `rate_rad_s` at `airspeed_m_s` ([`crate::aero::damping::pitch_damping_coefficient`];
    /// the flight's own damping comes from each lifting part's ω × r instead).
    pub fn pitch_damping_coefficient(&self, time_s: f64, rate_rad_s: f64, airspeed_m_s: f64) -> Result<f64> {
        let cg_m = self.mass_properties(time_s)?.cg_m;
        let c = &self.compiled;
        let plan: f64 = c.bodies.iter().map(|b| b.integrals.plan_area_m2).sum();
        Ok(crate::aero::damping::pitch_damping_coefficient(
            plan,
            c.length_m,
            &c.fins,
            cg_m,
            c.reference_area_m2,
            c.reference_diameter_m,
            rate_rad_s,
            airspeed_m_s,
        ))
    }

    /// Shares the motors' models (e.g. to list them).
    pub fn motor_models(&self) -> Vec<Arc<dyn hpr_api::Motor>> {
        self.design.motors.iter().map(|m| m.motor.model().clone()).collect()
    }
}

fn check_parachute(parachute: &Parachute, design: &Design) -> Result<()> {
    let name = &parachute.name;
    hpr_api::require_non_negative(&format!("parachute `{name}`'s lag"), parachute.lag_s, "s")?;
    if let Some(other) = parachute.released_by {
        if other == design.parachutes.len() {
            return Err(HprError::invalid(format!(
                "parachute `{name}` can't be released by itself, got released_by {other}"
            )));
        }
    }
    match parachute.trigger {
        crate::airframe::Trigger::Altitude { altitude_m } => {
            hpr_api::require_non_negative(&format!("parachute `{name}`'s trigger altitude"), altitude_m, "m")?;
        }
        crate::airframe::Trigger::Time { time_s } => {
            hpr_api::require_non_negative(&format!("parachute `{name}`'s trigger time"), time_s, "s")?;
        }
        crate::airframe::Trigger::MotorDelay { motor } => {
            if motor >= design.motors.len() {
                return Err(HprError::invalid(format!(
                    "parachute `{name}` opens at motor {motor}'s ejection charge; set a motor first, got {} motors",
                    design.motors.len()
                )));
            }
            if design.motors[motor].motor.delay_s().is_none() {
                return Err(HprError::invalid(format!(
                    "parachute `{name}` opens at motor {motor}'s ejection charge, which needs a delay; give the motor a delay_s, got none"
                )));
            }
        }
        crate::airframe::Trigger::Apogee | crate::airframe::Trigger::LowerStageSeparation => {}
    }
    Ok(())
}
