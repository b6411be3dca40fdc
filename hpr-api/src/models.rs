//! The six model traits and the context each one is asked in.
//!
//! Each trait method takes `&self` and one context struct, so a new input is a new field and
//! breaks no model, and returns a [`Result`]: a model outside its range says so instead of
//! guessing. Every model is `Send + Sync` (a Monte Carlo run shares it across threads) and
//! serializes through `typetag` under its registry name, in a `"model"` field.

use std::fmt::Debug;

use serde::{Deserialize, Serialize};

use crate::{Result, Vector3};

/// A launch site on the WGS84 ellipsoid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Site {
    /// Geodetic latitude, degrees north.
    pub latitude_deg: f64,
    /// Longitude, degrees east.
    pub longitude_deg: f64,
    /// The pad's height above sea level, m.
    pub elevation_m: f64,
}

/// The state of the air at one point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AirState {
    /// Kinetic temperature, K.
    pub temperature_k: f64,
    /// Static pressure, Pa.
    pub pressure_pa: f64,
    /// Density, kg/m³.
    pub density_kg_m3: f64,
    /// Speed of sound, m/s.
    pub speed_of_sound_m_s: f64,
    /// Dynamic viscosity, Pa·s.
    pub viscosity_pa_s: f64,
}

impl AirState {
    /// The 1976 standard's sea-level air (T₀, p₀, ρ₀, a₀, μ₀ of the standard).
    pub fn sea_level_standard() -> Self {
        Self {
            temperature_k: 288.15,
            pressure_pa: 101_325.0,
            density_kg_m3: 1.225,
            speed_of_sound_m_s: 340.294,
            viscosity_pa_s: 1.7894e-5,
        }
    }
}

/// What an [`Atmosphere`] is asked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtmosphereContext {
    /// Geometric height above sea level, m.
    pub height_m: f64,
}

/// The air's temperature, pressure, density, speed of sound and viscosity against height.
#[typetag::serde(tag = "model")]
pub trait Atmosphere: Debug + Send + Sync {
    /// The air at the context's height.
    fn air(&self, context: &AtmosphereContext) -> Result<AirState>;

    /// True when a flight may ask the model once at each height of a grid 20 m apart and
    /// interpolate between them (the quadratic through the three nearest) instead of asking it
    /// at every height it passes. That is fair only for air that varies smoothly, as e^(−h/H)
    /// with H near 8 km, where the interpolation is off by at most about 0.0625·(20 m/H)³ ≈ 1e-9
    /// of itself; a model with a step or a kink inside tens of metres would be blurred across
    /// it. False by default: a model is asked exactly as written.
    fn may_be_interpolated(&self) -> bool {
        false
    }
}

/// What a [`Wind`] is asked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindContext {
    /// Time since launch, s.
    pub time_s: f64,
    /// Geometric height above sea level, m.
    pub height_m: f64,
    /// The launch site's height above sea level, m (for profiles given above the ground).
    pub ground_elevation_m: f64,
}

/// The air's velocity against height (and time).
#[typetag::serde(tag = "model")]
pub trait Wind: Debug + Send + Sync {
    /// The air's velocity in the launch site's east-north-up frame, m/s: the way the air moves,
    /// so a wind from the west has a positive east component.
    fn velocity_enu_m_s(&self, context: &WindContext) -> Result<Vector3>;

    /// The velocity [`Wind::velocity_enu_m_s`] gives, when the model gives the same one at every
    /// height and time, so what wraps it (a Monte Carlo flight's scaled and turned wind) may
    /// work its own out once instead of at every question. `None` by default: the model is
    /// asked at every height and time.
    fn steady_velocity_enu_m_s(&self) -> Option<Vector3> {
        None
    }
}

/// What a [`Gravity`] is asked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GravityContext {
    /// The launch site; the frame's origin is on the ellipsoid below the pad at its elevation.
    pub site: Site,
    /// Position in the launch site's east-north-up frame, m, with the origin at the pad.
    pub position_enu_m: Vector3,
}

/// The acceleration of gravity (including the centrifugal part of the Earth's turning).
#[typetag::serde(tag = "model")]
pub trait Gravity: Debug + Send + Sync {
    /// Gravity's acceleration in the launch east-north-up frame, m/s² (pointing down, so its
    /// up component is negative).
    fn acceleration_enu_m_s2(&self, context: &GravityContext) -> Result<Vector3>;

    /// True when a flight may use the model's value and gradient at a point (four questions)
    /// for every position within 100 m of it, instead of asking at every position. That is fair
    /// only for a field as smooth as the Earth's, whose second derivative of about 3g/R² leaves
    /// the linear patch off by under 1e-8 m/s² over 100 m. False by default: a model is asked
    /// exactly as written.
    fn may_be_linearised(&self) -> bool {
        false
    }
}

/// What a [`Drag`] is asked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragContext {
    /// Mach number of the airspeed.
    pub mach: f64,
    /// True while a motor burns.
    pub thrusting: bool,
    /// Airspeed, m/s.
    pub airspeed_m_s: f64,
    /// The air the rocket flies in.
    pub air: AirState,
    /// Time since launch, s.
    pub time_s: f64,
}

/// The rocket's zero-lift drag coefficient C_D0 on its reference area.
#[typetag::serde(tag = "model")]
pub trait Drag: Debug + Send + Sync {
    /// C_D0 at the context's Mach number, on the area of [`Drag::reference_diameter_m`] if the
    /// model has one, else on the rocket's own reference area.
    fn cd0(&self, context: &DragContext) -> Result<f64>;

    /// The diameter the coefficient was measured on, m, when it is not the rocket's; the
    /// flight rescales by the ratio of areas.
    fn reference_diameter_m(&self) -> Option<f64> {
        None
    }
}

/// What a [`Recovery`] device is asked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecoveryContext {
    /// Time since the device was fully deployed, s.
    pub time_since_deployment_s: f64,
    /// Mach number of the airspeed.
    pub mach: f64,
    /// The air the device descends in.
    pub air: AirState,
}

/// A recovery device's drag area.
#[typetag::serde(tag = "model")]
pub trait Recovery: Debug + Send + Sync {
    /// C_D·S, the drag coefficient times its reference area, m².
    fn drag_area_m2(&self, context: &RecoveryContext) -> Result<f64>;
}

/// What a [`Motor`] is asked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorContext {
    /// Time since the motor lit, s (before zero the motor is unlit and full).
    pub time_s: f64,
}

/// A motor's state at one time since ignition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MotorState {
    /// Thrust along the motor's axis, N.
    pub thrust_n: f64,
    /// The whole motor's mass (casing and remaining propellant), kg.
    pub mass_kg: f64,
    /// The rate the motor's mass falls, kg/s (zero or more).
    pub mass_flow_kg_s: f64,
    /// The motor's centre of mass aft of its forward end, m.
    pub cg_from_forward_end_m: f64,
    /// Moment of inertia about the motor's axis through its centre of mass, kg·m².
    pub inertia_axial_kg_m2: f64,
    /// Moment of inertia about a transverse axis through its centre of mass, kg·m².
    pub inertia_transverse_kg_m2: f64,
}

/// What a motor is, as a catalogue lists it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MotorInfo {
    /// Manufacturer, as the file gives it (`Cesaroni`).
    pub manufacturer: String,
    /// Designation, as the file gives it (`H54`, `168H54-10A`).
    pub designation: String,
    /// Casing diameter, m.
    pub diameter_m: f64,
    /// Casing length, m.
    pub length_m: f64,
    /// Ejection delays the motor is sold with, s (empty for a plugged motor or none given).
    pub delays_s: Vec<f64>,
    /// Propellant mass at ignition, kg.
    pub propellant_mass_kg: f64,
    /// Loaded mass at ignition, kg.
    pub total_mass_kg: f64,
    /// Total impulse, N·s.
    pub total_impulse_ns: f64,
    /// Burn time, from ignition to the last thrust point, s.
    pub burn_time_s: f64,
}

/// A motor: thrust and mass properties against time since ignition.
#[typetag::serde(tag = "model")]
pub trait Motor: Debug + Send + Sync {
    /// What the motor is.
    fn info(&self) -> &MotorInfo;
    /// Thrust and mass properties at the context's time.
    fn state(&self, context: &MotorContext) -> Result<MotorState>;

    /// The thrust alone at the context's time, N: [`Motor::state`]'s, bit for bit. A flight asks
    /// it at every stage besides the mass, so a model may answer it without its mass model.
    fn thrust_n(&self, context: &MotorContext) -> Result<f64> {
        Ok(self.state(context)?.thrust_n)
    }

    /// The nozzle exit's area, m², when the model knows it, so a flight can correct the thrust
    /// for the air's pressure: a thrust measured in air at `p_test` is `(p_test − p) A_exit`
    /// higher in air at `p` (the thrust equation F = ṁ v_e + (p_e − p) A_exit; Sutton &
    /// Biblarz, *Rocket Propulsion Elements*, 9th ed., 2017, §2.3 eq. 2-14). Zero by default:
    /// the thrust is flown as the model gives it, whatever the air.
    fn nozzle_exit_area_m2(&self) -> f64 {
        0.0
    }

    /// The times since ignition (s) where the thrust's slope changes (a curve's points), so an
    /// integrator can end its steps there instead of stepping over a kink it cannot see. None
    /// by default (a smooth thrust).
    fn breakpoints_s(&self) -> Vec<f64> {
        Vec::new()
    }

    /// True when the motor's mass and inertia change smoothly over milliseconds (with the mass
    /// flow, over tenths of a second), so a flight may reuse a rate of change of the inertia it
    /// worked out for the next 5 ms. False by default: the rate is worked out at every question.
    fn inertia_rate_may_be_reused(&self) -> bool {
        false
    }

    /// The motor as a Monte Carlo flight draws it: `impulse_scale` multiplies its total impulse
    /// (and its propellant mass), `burn_time_scale` stretches its burn at the same impulse. A
    /// model that can't be scaled says so.
    fn scaled(&self, impulse_scale: f64, burn_time_scale: f64) -> Result<std::sync::Arc<dyn Motor>> {
        let _ = (impulse_scale, burn_time_scale);
        Err(crate::HprError::Unsupported(format!(
            "the motor `{}` is of a model that can't be scaled for a Monte Carlo run",
            self.info().designation
        )))
    }
}
