//! What a flight needs to know of a rocket: the [`Airframe`] trait and the types it answers in.
//!
//! The builder's [`crate::rocket::Rocket`] implements it; so do the idealised bodies the flight's
//! physics tests fly (a point mass in vacuum, a body with no drag), which is why the flight is
//! written against this trait and not against `Rocket` itself. Positions along the body are
//! measured aft of the nose tip, in metres.

use std::fmt::Debug;
use std::sync::Arc;

use hpr_api::{AirState, Drag, Recovery, Result};
use serde::{Deserialize, Serialize};

/// Mass, centre of mass and inertia at one time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MassProperties {
    /// The whole rocket's mass, kg.
    pub mass_kg: f64,
    /// The rate the mass falls, kg/s (zero or more; the motors' propellant burning).
    pub mass_flow_kg_s: f64,
    /// Centre of mass aft of the nose tip, m.
    pub cg_m: f64,
    /// Moment of inertia about the body axis through the centre of mass, kg·m².
    pub inertia_axial_kg_m2: f64,
    /// Moment of inertia about a transverse axis through the centre of mass, kg·m².
    pub inertia_transverse_kg_m2: f64,
}

/// The flight condition the aerodynamics are asked at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroQuery {
    /// Mach number of the airspeed.
    pub mach: f64,
    /// Airspeed, m/s.
    pub airspeed_m_s: f64,
    /// The local air.
    pub air: AirState,
    /// Total angle of attack, rad.
    pub alpha_rad: f64,
    /// True while a motor burns (base drag falls under thrust).
    pub thrusting: bool,
    /// Time since launch, s.
    pub time_s: f64,
}

/// One lifting part (nose, transition, fin set, body lift) at one Mach number: its normal-force
/// slope on the reference area and its centre of pressure. The flight applies each at its own
/// centre of pressure with the local airflow there, so rotation damps through ω × r.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiftingSurface {
    /// Normal-force coefficient slope C_Nα on the reference area, per rad.
    pub cn_alpha_per_rad: f64,
    /// Centre of pressure aft of the nose tip, m.
    pub cp_m: f64,
}

/// The whole rocket's roll coefficients (on the reference area and diameter) at one condition;
/// its zero-lift drag is a [`Drag`] model of its own ([`Airframe::own_drag`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroCoefficients {
    /// Roll-forcing moment coefficient from fin cant, C_l (already times the cant angle).
    pub roll_forcing: f64,
    /// Roll-damping moment coefficient per unit of ω₃·d/(2v), C_lp (negative: it opposes roll).
    pub roll_damping: f64,
}

/// The rail guides (launch lugs, rail buttons), aft of the nose tip.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RailGuides {
    /// The forward-most guide's position, m.
    pub forward_m: Option<f64>,
    /// The aft-most guide's position, m.
    pub aft_m: Option<f64>,
}

/// When a recovery device's charge fires.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Trigger {
    /// At apogee.
    Apogee,
    /// Descending past a height above the pad, m.
    Altitude {
        /// Height above the pad, m.
        altitude_m: f64,
    },
    /// At a time after launch, s.
    Time {
        /// Time after launch, s.
        time_s: f64,
    },
    /// At a motor's burnout plus its ejection delay.
    MotorDelay {
        /// The motor's index, from 0.
        motor: usize,
    },
    /// When the stage below the device's separates (OpenRocket's `lowerstageseparation`: a
    /// payload's parachute); never in a rocket with no stage below it.
    LowerStageSeparation,
}

/// A recovery device: its drag area model, its trigger, its lag and what releases it.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parachute {
    /// The device's name.
    pub name: String,
    /// Its drag area once open.
    pub drag: Arc<dyn Recovery>,
    /// When its charge fires.
    pub trigger: Trigger,
    /// From the charge firing to fully open, s.
    pub lag_s: f64,
    /// Cut away once this other device (its index, from 0) is fully open.
    pub released_by: Option<usize>,
    /// The stage it is in, from 0 at the top (a rocket of one stage: 0).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub stage: usize,
}

fn is_zero(value: &usize) -> bool {
    *value == 0
}

/// The flight's whole view of a rocket.
///
/// Implementations must be cheap to ask: the integrator asks several times a step. The mass
/// properties and the thrust are functions of the time alone, and no longer change after
/// [`Airframe::burnout_time_s`] (a flight asks them once for a time, and once after burnout).
/// Methods may be added with a default body so no implementation breaks.
pub trait Airframe: Debug + Send + Sync {
    /// The reference diameter, m; the reference area is the circle of that diameter.
    fn reference_diameter_m(&self) -> f64;
    /// The body's length from nose tip to the aft end, m.
    fn length_m(&self) -> f64;
    /// Mass properties at a time since launch (motors light at 0 s).
    fn mass_properties(&self, time_s: f64) -> Result<MassProperties>;
    /// The centre of mass without propellant, aft of the nose tip, m (RocketPy's reference point).
    fn dry_cg_m(&self) -> f64;
    /// The total thrust along the body axis at a time since launch, N.
    fn thrust_n(&self, time_s: f64) -> Result<f64>;
    /// [`Airframe::mass_properties`] and [`Airframe::thrust_n`] at one time, the same bit for bit
    /// (a flight under power asks both at every new time). By default each is asked; a rocket
    /// works both out of one state of each motor.
    fn mass_and_thrust(&self, time_s: f64) -> Result<(MassProperties, f64)> {
        Ok((self.mass_properties(time_s)?, self.thrust_n(time_s)?))
    }
    /// What the air's pressure adds to [`Airframe::thrust_n`] at a time since launch, N: the
    /// motors' nozzles in air thinner than their thrust curves were measured in
    /// ([`hpr_models::motor::ambient_pressure_thrust_n`]). Zero by default (no nozzle known).
    fn ambient_pressure_thrust_n(&self, time_s: f64, ambient_pressure_pa: f64) -> Result<f64> {
        let _ = (time_s, ambient_pressure_pa);
        Ok(0.0)
    }
    /// When the last motor burns out, s since launch.
    fn burnout_time_s(&self) -> f64;
    /// When motor `motor`'s ejection charge fires (burnout plus delay), s since launch, or
    /// `None` when it has no delay (or there is no such motor).
    fn ejection_time_s(&self, motor: usize) -> Option<f64>;
    /// The lifting surfaces at a Mach number, written into `surfaces` (cleared first), and the
    /// whole rocket's roll coefficients at the query's condition.
    fn aerodynamics(&self, query: &AeroQuery, surfaces: &mut Vec<LiftingSurface>) -> Result<AeroCoefficients>;
    /// The rocket's own zero-lift drag, the model a flight asks when it is given none: for a
    /// [`crate::rocket::Rocket`], hpr's build-up of its parts (the `build_up` drag model).
    fn own_drag(&self) -> Arc<dyn Drag>;
    /// The axial-force coefficient at an angle of attack, from a zero-lift C_D0 (the rocket's own,
    /// a drag table's or a user's), as OpenRocket scales drag with angle of attack.
    fn axial_drag_coefficient(&self, cd0: f64, alpha_rad: f64) -> f64;
    /// The rail guides.
    fn rail_guides(&self) -> RailGuides;
    /// The nozzle exit's position aft of the nose tip, m, and its radius, m (jet damping).
    fn nozzle(&self) -> (f64, f64);
    /// The recovery devices, in the order they were added.
    fn parachutes(&self) -> &[Parachute];
    /// The times since launch (s) where the thrust's slope changes (the motors' curve points),
    /// so the integrator ends steps there: an embedded error estimate cannot see a kink inside a
    /// step. None by default.
    fn thrust_breakpoints_s(&self) -> Vec<f64> {
        Vec::new()
    }
    /// True when the flight may reuse a rate of change of the inertia for 5 ms
    /// ([`hpr_api::Motor::inertia_rate_may_be_reused`] of every motor). False by default: the
    /// rate is worked out at every question.
    fn inertia_rate_may_be_reused(&self) -> bool {
        false
    }
    /// The motors lit after launch: (motor index, ignition time s since launch). None by
    /// default (every motor lights at launch).
    fn ignitions_s(&self) -> Vec<(usize, f64)> {
        Vec::new()
    }
    /// The plan of a staged flight (`None`, the default, for a body of one stage), or why the
    /// rocket's stages cannot be flown.
    fn staging(&self) -> Result<Option<crate::rocket::Staging>> {
        Ok(None)
    }
    /// The lifting surfaces alone at the query's condition (the static margin needs nothing
    /// else). By default through [`Airframe::aerodynamics`].
    fn lifting_surfaces_at(&self, query: &AeroQuery, surfaces: &mut Vec<LiftingSurface>) -> Result<()> {
        self.aerodynamics(query, surfaces).map(|_| ())
    }
    /// The body's cross-flow pitch damping, where it is flown ([`crate::aero::cross_flow`]).
    fn cross_flow_damping(&self) -> Option<&crate::aero::cross_flow::CrossFlowDamping> {
        None
    }
    /// The highest Mach number the aerodynamics are trusted to; a flight past it raises the
    /// `beyond_validated_range` envelope flag. Infinite (no bound stated) by default.
    fn validated_mach_limit(&self) -> f64 {
        f64::INFINITY
    }
    /// The largest angle of attack the normal-force model is trusted to, rad. By default 10°,
    /// where the linear slender-body normal force of Barrowman's method (Niskanen 2009, §3.2)
    /// stops being a fair approximation.
    fn validated_alpha_limit_rad(&self) -> f64 {
        10f64.to_radians()
    }
    /// The parts as the known issues of hpr's drag and stability see them
    /// ([`crate::known_issues`]), nose first. None by default (an idealised body has no parts).
    fn shape_parts(&self) -> Vec<crate::known_issues::ShapePart> {
        Vec::new()
    }
}
