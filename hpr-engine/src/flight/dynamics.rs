//! The right-hand side of the equations of motion in each phase of a flight, and the derived
//! quantities the recording keeps. The equations and their sources are the book's Physics
//! reference (`docs/src/physics-reference.md`); each phase is a function of its own.
//!
//! - **Rail** ([`Dynamics::rail_acceleration`]): the body slides along the rail's axis, attitude
//!   and body rates frozen; s̈ = (T − D)/m + g·û, never below zero, so the rocket does not slide
//!   back, with D the axial drag at zero angle of attack in the free stream.
//! - **Free flight** ([`Dynamics::free_flight_acceleration`]): the 6-DOF rigid body of varying
//!   mass. Thrust along b₃; axial drag −q A C_A(C_D0, α); each lifting surface's normal force
//!   N = q_i A C_Nα,i α_i from the flow it sees at its own centre of pressure (v + ω × r_i, so
//!   rotation damps itself); roll forcing and damping; jet damping
//!   M = −ṁ[(r_e²/4 + l²)(ω₁, ω₂), (r_e²/2) ω₃]; gravity from the environment's model; the
//!   Coriolis acceleration −2Ω × v of the Earth-fixed launch frame. Euler's equations with the
//!   axisymmetric inertia about the centre of mass, with the İω term of a body whose inertia
//!   changes (İ by a central difference of the mass properties). How strong the jet damping is
//!   can be set ([`JetDamping`]). Valid while the aerodynamics are (subsonic to low supersonic
//!   Barrowman; α below ~10°).
//! - **A dropped stage** (the book's Stages chapter): free flight as above with its own
//!   aerodynamics while it flies nose first, plus its body's cross-flow drag against its turn
//!   (Hoerner's cross-flow, [`crate::aero::cross_flow`]); once it tumbles (statically unstable and past the
//!   tumbling angle, [`super::run`]) a point mass with the attitude frozen under OpenRocket's
//!   tumbling drag area (Niskanen's technical documentation §3.5,
//!   [`Dynamics::descent_acceleration`]) until a canopy of its own opens.
//! - **Descent under canopy** ([`Dynamics::descent_acceleration`]): a point mass with the
//!   attitude frozen, drag −½ρ(Σ C_D S)|v − w|(v − w) of every open canopy; added air mass is
//!   left out, so the canopy opens faster than RocketPy's; the steady descent rate is the same.
//!   With [`DescentModel::Terminal`] (the default), once the net acceleration is under 1% of
//!   gravity the velocity is set to the terminal velocity at each position and only the
//!   position is integrated ([`super::terminal_descent`]), until another canopy opens.
//!
//! The zero-lift drag is always one [`Drag`] model: the one the flight is given, or the
//! airframe's own. What the equations keep of the models' answers between evaluations is in one
//! [`ModelCache`], which approximates only the models that allow it.

use nalgebra::Matrix3;

use super::integrator::StateVector;
use super::model_cache::ModelCache;
use super::state::{self, POSITION, QUATERNION, RATES, VELOCITY};
use super::terminal_descent::{balancing_velocity, TERMINAL_NET_FRACTION};
use crate::aero::cross_flow::CrossFlowDamping;
use crate::airframe::{AeroQuery, Airframe, LiftingSurface, MassProperties};
use crate::environment::Environment;
use hpr_api::{AirState, Drag, DragContext, RecoveryContext, Result, Vector3, WindContext};

/// Earth's rotation rate, rad/s (WGS 84, NIMA TR8350.2 §3).
const EARTH_RATE_RAD_S: f64 = 7.292115e-5;

/// Below this airspeed the aerodynamic angles are undefined and the air exerts no force, m/s.
const STILL_AIR_M_S: f64 = 1e-9;

/// The angle between a flow and the body axis, rad, from its lateral and axial parts:
/// atan2(lateral, axial). Below a ratio of 0.05 (2.9°, most of a flight) the arctangent's series
/// to its seventh power, whose first term left out, x⁹/9, is under 5e-12 of the angle.
fn angle_off_axis(lateral: f64, axial: f64) -> f64 {
    if axial > 0.0 && lateral < 0.05 * axial {
        let x = lateral / axial;
        let x2 = x * x;
        x * (1.0 - x2 * (1.0 / 3.0 - x2 * (1.0 / 5.0 - x2 / 7.0)))
    } else {
        lateral.atan2(axial)
    }
}

/// The angle between the body axis and the flow, rad, from the flow in body axes and its speed
/// (zero in still air, where it is undefined).
fn body_angle_of_attack_rad(relative_body: &Vector3, airspeed_m_s: f64) -> f64 {
    if airspeed_m_s > STILL_AIR_M_S {
        angle_off_axis(relative_body.xy().norm(), relative_body.z)
    } else {
        0.0
    }
}

/// The angle of attack of the evaluation at `y`, rad: its own where it worked it out, else
/// from `y`'s attitude, the same arithmetic as [`Dynamics::evaluate`]'s.
pub fn angle_of_attack_rad(y: &StateVector, evaluation: &Evaluation) -> f64 {
    if !evaluation.alpha_rad.is_nan() {
        return evaluation.alpha_rad;
    }
    let k = state::body_to_launch(&state::quaternion(y));
    body_angle_of_attack_rad(&k.tr_mul(&evaluation.relative_enu_m_s), evaluation.airspeed_m_s)
}

/// The attitude and the flow over the body at one state, for the free-flight equations.
struct BodyFlow {
    attitude: [f64; 4],
    body_to_launch: Matrix3<f64>,
    /// The velocity through the air in body axes, m/s.
    relative_body: Vector3,
}

/// Holds the attitude and the body rates: their derivatives are zero (on the rail, under canopy).
fn hold_attitude(dy: &mut StateVector) {
    for i in 0..4 {
        dy[QUATERNION + i] = 0.0;
    }
    for i in 0..3 {
        dy[RATES + i] = 0.0;
    }
}

/// How strong the jet damping's lever term is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JetDamping {
    /// The derivation's ṁ(r_e²/4 + l²) (RocketPy's v0 equations of motion; the book's Physics
    /// reference, "Jet damping").
    #[default]
    Full,
    /// RocketPy's v1 equations: the nozzle gyration tensor r_e²/4 + l²/4, a quarter of the
    /// lever term. For comparisons with RocketPy.
    RocketPy,
    /// None at all.
    Off,
}

impl JetDamping {
    fn lever_factor(self) -> f64 {
        match self {
            Self::Full => 1.0,
            Self::RocketPy => 0.25,
            Self::Off => 0.0,
        }
    }
}

/// The point the normal forces' moments are taken about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MomentReference {
    /// The centre of mass, as Euler's equations about it require.
    #[default]
    CentreOfMass,
    /// What RocketPy 1.13's `u_dot_generalized` does: its centre-of-mass offset runs from the
    /// centre of mass to the dry centre of mass, the opposite way to the formulas that use it
    /// (RocketPy-Team/RocketPy#1186, open), so the aerodynamic moments come out about the centre
    /// of mass mirrored through the dry centre of mass. Under power that point is forward of
    /// the dry centre of mass by the offset (0.13 m on Calisto at ignition), which stiffens the
    /// rocket's weathercocking. For comparisons with RocketPy 1.13 only.
    RocketPy113,
}

/// Which equations hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// On the rail.
    Rail,
    /// Free 6-DOF flight.
    Free,
    /// Under at least one open canopy, as a point mass.
    Descent,
}

/// Everything one evaluation of the equations found, for the derivative and the recording.
#[derive(Debug, Clone, Copy)]
pub struct Evaluation {
    /// Mass properties.
    pub mass: MassProperties,
    /// Thrust, N.
    pub thrust_n: f64,
    /// The local air.
    pub air: AirState,
    /// Speed through the air, m/s.
    pub airspeed_m_s: f64,
    /// Mach number.
    pub mach: f64,
    /// Total angle of attack, rad (NaN under canopy until [`angle_of_attack_rad`] fills it).
    pub alpha_rad: f64,
    /// The velocity through the air, m/s (ENU).
    pub relative_enu_m_s: Vector3,
    /// Dynamic pressure, Pa.
    pub dynamic_pressure_pa: f64,
    /// Axial-force coefficient.
    pub axial_coefficient: f64,
    /// Acceleration over the ground, m/s² (ENU).
    pub acceleration_enu_m_s2: Vector3,
    /// Static margin, calibres (NaN when the surfaces' normal forces add to zero or less).
    pub static_margin_cal: f64,
    /// Pitching-moment slope about the centre of mass, per rad (negative is restoring).
    pub pitch_moment_slope_per_rad: f64,
    /// Sum of the surfaces' normal-force slopes, per rad.
    pub cn_alpha_per_rad: f64,
}

/// The equations of one flight, with the scratch space they reuse.
#[derive(Debug)]
pub struct Dynamics<'a> {
    airframe: &'a dyn Airframe,
    environment: &'a Environment,
    /// The zero-lift drag flown: the one the flight is given, or the airframe's own.
    drag: &'a dyn Drag,
    /// (the drag model's diameter / reference diameter)² for a model measured on another area.
    drag_area_ratio: f64,
    reference_area_m2: f64,
    reference_diameter_m: f64,
    rail_axis_enu: Vector3,
    earth_rate_enu_rad_s: Vector3,
    nozzle_m: f64,
    nozzle_radius_m: f64,
    surfaces: Vec<LiftingSurface>,
    cross_flow: Option<&'a CrossFlowDamping>,
    jet_damping: JetDamping,
    moment_reference: MomentReference,
    dry_cg_m: f64,
    /// What the models answered that the next evaluations may use.
    cache: ModelCache,
    last: Option<(f64, StateVector, Evaluation)>,
    /// The equations in force.
    pub phase: Phase,
    /// Open canopies: (parachute index, time fully open).
    pub open_canopies: Vec<(usize, f64)>,
    /// A dropped stage's drag area while it tumbles with no canopy open, m² (0 for any other).
    pub tumbling_drag_area_m2: f64,
    /// How the descent under canopy is flown.
    pub descent_model: DescentModel,
    /// The thrust corrected for the air's pressure ([`super::FlightOptions::ambient_pressure_thrust`]).
    pub ambient_pressure_thrust: bool,
    /// Under canopy at the terminal velocity ([`DescentModel::Terminal`]): the velocity is set
    /// from the position and only the position is integrated.
    pub at_terminal_velocity: bool,
    /// An evaluation for a row between steps ([`Dynamics::evaluate_detached`]): what a row
    /// records is worked out, the rotational equations (which no column reads) are not.
    for_a_row: bool,
}

/// How a flight flies its descent under open canopies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DescentModel {
    /// The canopies' drag and gravity integrated as they are, the velocity relaxing to the
    /// terminal one: exact to the tolerances, and stiff (most of a flight's steps).
    Integrated,
    /// Once the net acceleration is under 1% of gravity, the velocity set to the terminal
    /// velocity at each position and only the position integrated
    /// ([`super::terminal_descent`]): under half the descent's steps, its landing
    /// within what the book's Recovery chapter measures of the integrated one (the default).
    #[default]
    Terminal,
}

impl<'a> Dynamics<'a> {
    /// The equations of `airframe` in `environment`, on a rail along `rail_axis_enu`.
    pub fn new(
        airframe: &'a dyn Airframe,
        environment: &'a Environment,
        drag: &'a dyn Drag,
        rail_axis_enu: Vector3,
        coriolis: bool,
        jet_damping: JetDamping,
        moment_reference: MomentReference,
    ) -> Self {
        let reference_diameter_m = airframe.reference_diameter_m();
        let drag_area_ratio = drag.reference_diameter_m().map(|d| (d / reference_diameter_m).powi(2)).unwrap_or(1.0);
        let latitude_rad = environment.site().latitude_deg.to_radians();
        let (nozzle_m, nozzle_radius_m) = airframe.nozzle();
        Self {
            airframe,
            environment,
            drag,
            drag_area_ratio,
            reference_area_m2: std::f64::consts::PI * reference_diameter_m * reference_diameter_m / 4.0,
            reference_diameter_m,
            rail_axis_enu,
            earth_rate_enu_rad_s: if coriolis {
                EARTH_RATE_RAD_S * Vector3::new(0.0, latitude_rad.cos(), latitude_rad.sin())
            } else {
                Vector3::zeros()
            },
            nozzle_m,
            nozzle_radius_m,
            surfaces: Vec::with_capacity(16),
            cross_flow: airframe.cross_flow_damping(),
            jet_damping,
            moment_reference,
            dry_cg_m: airframe.dry_cg_m(),
            cache: ModelCache::new(airframe, environment.atmosphere().as_ref(), environment.gravity().as_ref()),
            last: None,
            phase: Phase::Rail,
            open_canopies: Vec::with_capacity(airframe.parachutes().len()),
            tumbling_drag_area_m2: 0.0,
            descent_model: DescentModel::default(),
            ambient_pressure_thrust: true,
            at_terminal_velocity: false,
            for_a_row: false,
        }
    }

    /// The air at a height above the pad, and the wind there (ENU, m/s).
    // Inlined into the derivative as it was before `settle` called it too: a call returning the
    // air by copy cost a tenth of the derivative's own work.
    #[inline(always)]
    fn air_and_wind(&mut self, time_s: f64, height_above_pad_m: f64) -> Result<(AirState, Vector3)> {
        let elevation_m = self.environment.site().elevation_m;
        let height_m = elevation_m + height_above_pad_m;
        let air = self.cache.air(self.environment.atmosphere().as_ref(), height_m)?;
        let wind = self.environment.wind().velocity_enu_m_s(&WindContext {
            time_s,
            height_m,
            ground_elevation_m: elevation_m,
        })?;
        Ok((air, wind))
    }

    /// The wind at a height above the pad (ENU, m/s), asked of the environment alone (no
    /// model patch is made or moved).
    pub fn wind_enu_m_s(&self, time_s: f64, height_above_pad_m: f64) -> Result<Vector3> {
        let elevation_m = self.environment.site().elevation_m;
        self.environment.wind().velocity_enu_m_s(&WindContext {
            time_s,
            height_m: elevation_m + height_above_pad_m,
            ground_elevation_m: elevation_m,
        })
    }

    /// The zero-lift drag coefficient of the drag flown, rescaled to the reference area.
    fn cd0(&self, query: &AeroQuery) -> Result<f64> {
        let AeroQuery { mach, airspeed_m_s, air, thrusting, time_s, .. } = *query;
        let cd0 = self.drag.cd0(&DragContext { mach, thrusting, airspeed_m_s, air, time_s })?;
        if !(cd0.is_finite() && cd0 >= 0.0) {
            return Err(hpr_api::HprError::Model(format!(
                "a drag coefficient must be a finite number, zero or more, got {cd0} at Mach {mach:.3}"
            )));
        }
        Ok(cd0 * self.drag_area_ratio)
    }

    /// Writes the derivative of `y` at `time_s` into `dy` and returns what it found on the way.
    pub fn evaluate(&mut self, time_s: f64, y: &StateVector, dy: &mut StateVector) -> Result<Evaluation> {
        self.derivative(time_s, y, dy, true)?;
        match &self.last {
            Some((_, _, evaluation)) => Ok(*evaluation),
            None => Err(hpr_api::HprError::Integration(format!(
                "the equations kept no evaluation at {time_s} s, which they always keep"
            ))),
        }
    }

    /// [`Dynamics::evaluate`] for the stepper's stages, which want the derivative alone: what
    /// was found is not handed back, and is kept for [`Dynamics::last_evaluation_at`] only when
    /// `keep` is true (a stage at the step's end, whose evaluation the row there can use).
    pub fn derivative(&mut self, time_s: f64, y: &StateVector, dy: &mut StateVector, keep: bool) -> Result<()> {
        let (mass, thrust_if_burning) = self.cache.mass_and_thrust(self.airframe, time_s)?;
        let position = state::position(y);
        let (air, wind) = self.air_and_wind(time_s, position.z)?;
        let gravity = self.cache.gravity(self.environment.gravity().as_ref(), self.environment.site(), position)?;
        let velocity = if self.at_terminal_velocity {
            self.terminal_velocity(time_s, &air, wind, gravity, mass.mass_kg)?
        } else {
            state::velocity(y)
        };
        let coriolis = -2.0 * self.earth_rate_enu_rad_s.cross(&velocity);
        let relative_enu = velocity - wind;
        let airspeed = relative_enu.norm();
        let mach = airspeed / air.speed_of_sound_m_s;
        let q = 0.5 * air.density_kg_m3 * airspeed * airspeed;

        dy[POSITION] = velocity.x;
        dy[POSITION + 1] = velocity.y;
        dy[POSITION + 2] = velocity.z;
        let mut evaluation = Evaluation {
            mass,
            thrust_n: 0.0,
            air,
            airspeed_m_s: airspeed,
            mach,
            // Under canopy the attitude is frozen and the angle matters only to the recording:
            // it is worked out there ([`angle_of_attack_rad`]), not at every stage.
            alpha_rad: f64::NAN,
            relative_enu_m_s: relative_enu,
            dynamic_pressure_pa: q,
            axial_coefficient: 0.0,
            acceleration_enu_m_s2: Vector3::zeros(),
            static_margin_cal: f64::NAN,
            pitch_moment_slope_per_rad: f64::NAN,
            cn_alpha_per_rad: f64::NAN,
        };

        let acceleration = match self.phase {
            Phase::Descent => {
                hold_attitude(dy);
                let mut drag = self.descent_acceleration(time_s, &mut evaluation)?;
                // A tumbling body whose motor still burns (a booster's pods outlasting it) is
                // pushed along its airflow (its thrust's direction averaged over the tumble's
                // turns), until a canopy of its own opens.
                if self.open_canopies.is_empty() && mass.mass_flow_kg_s > 0.0 && airspeed > 0.0 {
                    let thrust = match thrust_if_burning {
                        Some(thrust) => thrust,
                        None => self.airframe.thrust_n(time_s)?,
                    };
                    evaluation.thrust_n = thrust;
                    drag += relative_enu * (thrust / (airspeed * mass.mass_kg));
                }
                drag + gravity + coriolis
            }
            Phase::Rail | Phase::Free => {
                let attitude = state::quaternion(y);
                let body_to_launch = state::body_to_launch(&attitude);
                let relative_body = body_to_launch.tr_mul(&relative_enu);
                let alpha = body_angle_of_attack_rad(&relative_body, airspeed);
                evaluation.alpha_rad = alpha;
                let mut thrust = match thrust_if_burning {
                    Some(thrust) => thrust,
                    None => self.airframe.thrust_n(time_s)?,
                };
                if self.ambient_pressure_thrust && thrust > 0.0 {
                    thrust += self.airframe.ambient_pressure_thrust_n(time_s, air.pressure_pa)?;
                }
                evaluation.thrust_n = thrust;
                let query = AeroQuery {
                    mach,
                    airspeed_m_s: airspeed,
                    air,
                    alpha_rad: alpha,
                    thrusting: mass.mass_flow_kg_s > 0.0,
                    time_s,
                };
                if self.phase == Phase::Rail {
                    hold_attitude(dy);
                    self.rail_acceleration(&query, &mut evaluation, gravity)?
                } else {
                    let flow = BodyFlow { attitude, body_to_launch, relative_body };
                    let (body_acceleration, attitude_rates) =
                        self.free_flight_acceleration(&query, &flow, &state::rates(y), &mut evaluation)?;
                    dy[QUATERNION..RATES + 3].copy_from_slice(&attitude_rates);
                    body_acceleration + gravity + coriolis
                }
            }
        };
        evaluation.acceleration_enu_m_s2 = acceleration;
        if self.at_terminal_velocity {
            // The velocity is set from the position, not integrated: the state kept is the one
            // with it set, as `settle` sets it.
            for i in 0..3 {
                dy[VELOCITY + i] = 0.0;
            }
            if keep {
                let mut settled = *y;
                settled[VELOCITY..VELOCITY + 3].copy_from_slice(velocity.as_slice());
                self.last = Some((time_s, settled, evaluation));
            }
            return Ok(());
        }
        dy[VELOCITY] = acceleration.x;
        dy[VELOCITY + 1] = acceleration.y;
        dy[VELOCITY + 2] = acceleration.z;
        if keep {
            self.last = Some((time_s, *y, evaluation));
        }
        Ok(())
    }

    /// The terminal velocity over the ground at `time_s` in `air` and `wind` (ENU, m/s): the
    /// wind plus the velocity through the air at which the open canopies' drag balances
    /// gravity and the Coriolis acceleration. The canopies' drag area is asked at Mach 0 for a
    /// first balance and again at that balance's Mach number; the Coriolis acceleration is
    /// taken at the first balance's velocity.
    fn terminal_velocity(
        &mut self,
        time_s: f64,
        air: &AirState,
        wind: Vector3,
        gravity: Vector3,
        mass_kg: f64,
    ) -> Result<Vector3> {
        let first_area_m2 = self.canopies_drag_area_m2(time_s, 0.0, air)?;
        let first = balancing_velocity(gravity, first_area_m2, air.density_kg_m3, mass_kg);
        let pull = gravity - 2.0 * self.earth_rate_enu_rad_s.cross(&(wind + first));
        let area_m2 = self.canopies_drag_area_m2(time_s, first.norm() / air.speed_of_sound_m_s, air)?;
        Ok(wind + balancing_velocity(pull, area_m2, air.density_kg_m3, mass_kg))
    }

    /// Sets the velocity of `y` at `time_s` to the terminal velocity at its position, when the
    /// descent is flown at it (else leaves `y` as it is).
    #[inline]
    pub fn settle(&mut self, time_s: f64, y: &mut StateVector) -> Result<()> {
        if !self.at_terminal_velocity {
            return Ok(());
        }
        let position = state::position(y);
        let (mass, _) = self.cache.mass_and_thrust(self.airframe, time_s)?;
        let (air, wind) = self.air_and_wind(time_s, position.z)?;
        let gravity = self.cache.gravity(self.environment.gravity().as_ref(), self.environment.site(), position)?;
        let velocity = self.terminal_velocity(time_s, &air, wind, gravity, mass.mass_kg)?;
        y[VELOCITY..VELOCITY + 3].copy_from_slice(velocity.as_slice());
        Ok(())
    }

    /// [`Dynamics::settle`] for a recording row between steps, the model patches put back after
    /// (as [`Dynamics::evaluate_detached`] does).
    pub fn settle_detached(&mut self, time_s: f64, y: &mut StateVector) -> Result<()> {
        if !self.at_terminal_velocity {
            return Ok(());
        }
        let saved = self.cache.approximations();
        let settled = self.settle(time_s, y);
        self.cache.restore_approximations(saved);
        settled
    }

    /// True when the descent may from now on be flown at the terminal velocity (and it is
    /// then): the flight asks for it ([`DescentModel::Terminal`]), only open canopies hold it
    /// up, and the last evaluation's net acceleration was under [`TERMINAL_NET_FRACTION`] of
    /// gravity.
    pub fn enter_terminal_descent(&mut self) -> bool {
        if self.at_terminal_velocity
            || self.descent_model != DescentModel::Terminal
            || self.phase != Phase::Descent
            || self.open_canopies.is_empty()
        {
            return false;
        }
        let Some((_, _, evaluation)) = &self.last else { return false };
        let net = evaluation.acceleration_enu_m_s2.norm();
        // Gravity near the ground: the net acceleration's bound need not be sharper than that.
        if net < TERMINAL_NET_FRACTION * 9.80665 {
            self.at_terminal_velocity = true;
        }
        self.at_terminal_velocity
    }

    /// The drag area of the open canopies at `time_s`, `mach` and `air`, m².
    fn canopies_drag_area_m2(&self, time_s: f64, mach: f64, air: &AirState) -> Result<f64> {
        let mut drag_area_m2 = 0.0;
        for &(index, open_time_s) in &self.open_canopies {
            let parachute = &self.airframe.parachutes()[index];
            drag_area_m2 += parachute.drag.drag_area_m2(&RecoveryContext {
                time_since_deployment_s: time_s - open_time_s,
                mach,
                air: *air,
            })?;
        }
        Ok(drag_area_m2)
    }

    /// On the rail: the acceleration along the rail's axis, (T − D)/m + g·û, never below zero,
    /// so the rocket does not slide back; D is the axial drag at zero angle of attack.
    fn rail_acceleration(&self, query: &AeroQuery, evaluation: &mut Evaluation, gravity: Vector3) -> Result<Vector3> {
        let cd0 = self.cd0(query)?;
        let axial = self.airframe.axial_drag_coefficient(cd0, 0.0);
        evaluation.axial_coefficient = axial;
        let q = evaluation.dynamic_pressure_pa;
        let along = (evaluation.thrust_n - q * self.reference_area_m2 * axial) / evaluation.mass.mass_kg
            + gravity.dot(&self.rail_axis_enu);
        Ok(along.max(0.0) * self.rail_axis_enu)
    }

    /// In free flight: the acceleration of thrust and the air's forces (ENU, m/s², without
    /// gravity and Coriolis) and the derivatives of the attitude quaternion and the body rates
    /// (Euler's equations with the İω term of a body whose inertia changes).
    fn free_flight_acceleration(
        &mut self,
        query: &AeroQuery,
        flow: &BodyFlow,
        omega: &Vector3,
        evaluation: &mut Evaluation,
    ) -> Result<(Vector3, [f64; 7])> {
        let coefficients = self.airframe.aerodynamics(query, &mut self.surfaces)?;
        let cd0 = self.cd0(query)?;
        let axial = self.airframe.axial_drag_coefficient(cd0, query.alpha_rad);
        evaluation.axial_coefficient = axial;
        let mass = evaluation.mass;
        let (force_body, moment_body) = self.free_flight_loads(
            &flow.relative_body,
            omega,
            &mass,
            query.air,
            evaluation.thrust_n,
            axial,
            coefficients.roll_forcing,
            coefficients.roll_damping,
        );
        let mut rates = [0.0; 7];
        if self.for_a_row {
            // The rates' derivatives (and the inertia's rate under power) are left out: the
            // row's columns are the forces', the same bit for bit.
            return Ok((flow.body_to_launch * force_body / mass.mass_kg, rates));
        }
        rates[..4].copy_from_slice(&state::quaternion_rate(&flow.attitude, omega));
        let inertia =
            Vector3::new(mass.inertia_transverse_kg_m2, mass.inertia_transverse_kg_m2, mass.inertia_axial_kg_m2);
        let momentum = inertia.component_mul(omega);
        let gyroscopic = omega.cross(&momentum);
        let inertia_rate = if mass.mass_flow_kg_s > 0.0 {
            self.cache.inertia_rate(self.airframe, query.time_s)?
        } else {
            Vector3::zeros()
        };
        let omega_dot = (moment_body - gyroscopic - inertia_rate.component_mul(omega)).component_div(&inertia);
        for i in 0..3 {
            rates[4 + i] = omega_dot[i];
        }
        Ok((flow.body_to_launch * force_body / mass.mass_kg, rates))
    }

    /// Under canopy: the acceleration of every open canopy's drag, −½ρ(Σ C_D S)|v − w|(v − w)/m
    /// (ENU, m/s², without gravity and Coriolis).
    fn descent_acceleration(&mut self, time_s: f64, evaluation: &mut Evaluation) -> Result<Vector3> {
        // A tumbling stage's own drag counts only until a canopy opens, as OpenRocket's descent
        // under canopy leaves the body's drag out; any other body's is 0 here.
        let drag_area_m2 = if !self.open_canopies.is_empty() {
            self.canopies_drag_area_m2(time_s, evaluation.mach, &evaluation.air)?
        } else {
            self.tumbling_drag_area_m2
        };
        let air = evaluation.air;
        let drag = -0.5 * air.density_kg_m3 * drag_area_m2 * evaluation.airspeed_m_s * evaluation.relative_enu_m_s;
        evaluation.axial_coefficient = drag_area_m2 / self.reference_area_m2;
        Ok(drag / evaluation.mass.mass_kg)
    }

    /// [`Dynamics::evaluate`] for a recording row between steps: the model patches it makes or
    /// moves are put back afterwards, so the flight does not depend on where it is recorded, and
    /// the derivative it writes holds no rotational rates (a row reads none).
    pub fn evaluate_detached(&mut self, time_s: f64, y: &StateVector) -> Result<Evaluation> {
        let (saved, last) = (self.cache.approximations(), self.last);
        let mut dy = [0.0; super::integrator::STATE_LEN];
        self.for_a_row = true;
        let evaluation = self.evaluate(time_s, y, &mut dy);
        self.for_a_row = false;
        self.cache.restore_approximations(saved);
        self.last = last;
        evaluation
    }

    /// The last evaluation if it was at `time_s` (to a picosecond) and `y` exactly: a step's
    /// last stage is the recording row at its end, so the row needs no evaluation of its own.
    pub fn last_evaluation_at(&self, time_s: f64, y: &StateVector) -> Option<Evaluation> {
        match &self.last {
            Some((t, last_y, evaluation)) if (t - time_s).abs() < 1e-12 && last_y == y => Some(*evaluation),
            _ => None,
        }
    }

    /// The static margin, the pitching-moment slope and the normal-force slope at zero angle of
    /// attack at the evaluation's Mach number (the margin is defined at α → 0; at an angle,
    /// body lift moves the centre of pressure, which the flight's forces already include).
    pub fn static_stability(&mut self, time_s: f64, evaluation: &mut Evaluation) -> Result<()> {
        let query = AeroQuery {
            mach: evaluation.mach,
            airspeed_m_s: evaluation.airspeed_m_s,
            air: evaluation.air,
            alpha_rad: 0.0,
            thrusting: evaluation.mass.mass_flow_kg_s > 0.0,
            time_s,
        };
        self.airframe.lifting_surfaces_at(&query, &mut self.surfaces)?;
        let cg_m = evaluation.mass.cg_m;
        let (mut cn, mut moment) = (0.0, 0.0);
        for surface in &self.surfaces {
            cn += surface.cn_alpha_per_rad;
            moment += surface.cn_alpha_per_rad * surface.cp_m;
        }
        evaluation.cn_alpha_per_rad = cn;
        // C_mα about the CG, positive nose-up per radian of α: −Σ C_Nα,i (x_cp,i − x_cg)/d.
        evaluation.pitch_moment_slope_per_rad = -(moment - cn * cg_m) / self.reference_diameter_m;
        if cn > 0.0 {
            evaluation.static_margin_cal = (moment / cn - cg_m) / self.reference_diameter_m;
        }
        Ok(())
    }

    /// Body-axis force (thrust, axial drag, normal forces) and moment about the centre of mass.
    #[allow(clippy::too_many_arguments)]
    fn free_flight_loads(
        &self,
        relative_body: &Vector3,
        omega: &Vector3,
        mass: &MassProperties,
        air: AirState,
        thrust_n: f64,
        axial_coefficient: f64,
        roll_forcing: f64,
        roll_damping: f64,
    ) -> (Vector3, Vector3) {
        let area = self.reference_area_m2;
        let diameter = self.reference_diameter_m;
        let airspeed = relative_body.norm();
        let q = 0.5 * air.density_kg_m3 * airspeed * airspeed;
        let mut force = Vector3::new(0.0, 0.0, thrust_n - q * area * axial_coefficient);
        let mut moment = Vector3::zeros();
        let moment_reference_m = match self.moment_reference {
            MomentReference::CentreOfMass => mass.cg_m,
            // The centre of mass mirrored through the dry centre of mass (RocketPy #1186).
            MomentReference::RocketPy113 => 2.0 * self.dry_cg_m - mass.cg_m,
        };
        for surface in &self.surfaces {
            // The surface's centre of pressure from the centre of mass along b₃ (forward): the
            // flow it sees is v + ω × (0, 0, l), written out, as the cross product's terms in
            // the lever's zeros add nothing.
            let lever = mass.cg_m - surface.cp_m;
            let (x, y, z) = (relative_body.x + omega.y * lever, relative_body.y - omega.x * lever, relative_body.z);
            let lateral_sq = x * x + y * y;
            let lateral = lateral_sq.sqrt();
            if lateral <= STILL_AIR_M_S {
                continue;
            }
            let local_speed_sq = lateral_sq + z * z;
            let alpha = angle_off_axis(lateral, z);
            let normal = 0.5 * air.density_kg_m3 * local_speed_sq * area * surface.cn_alpha_per_rad * alpha;
            // The normal force pushes the surface the way the air flows past it sideways.
            let (fx, fy) = (-normal * x / lateral, -normal * y / lateral);
            force.x += fx;
            force.y += fy;
            // Its moment about the reference, arm (0, 0, a) × (fx, fy, 0), written out.
            let arm = moment_reference_m - surface.cp_m;
            moment.x -= arm * fy;
            moment.y += arm * fx;
        }
        if let Some(cross_flow) = self.cross_flow {
            moment += cross_flow.moment(air.density_kg_m3, omega, mass.cg_m);
        }
        if airspeed > STILL_AIR_M_S {
            let roll_rate_term = omega.z * diameter / (2.0 * airspeed);
            moment.z += q * area * diameter * (roll_forcing + roll_damping * roll_rate_term);
        }
        let flow = mass.mass_flow_kg_s;
        if flow > 0.0 {
            let lever = self.nozzle_m - mass.cg_m;
            let r2 = self.nozzle_radius_m * self.nozzle_radius_m;
            let transverse = r2 / 4.0 + self.jet_damping.lever_factor() * lever * lever;
            moment -= flow * Vector3::new(transverse * omega.x, transverse * omega.y, 0.5 * r2 * omega.z);
        }
        (force, moment)
    }
}

#[cfg(test)]
mod tests {
    use super::angle_off_axis;

    #[test]
    fn the_angle_off_axis_is_the_arctangent() {
        for (lateral, axial) in
            [(0.0, 1.0), (0.01, 1.0), (0.0499, 1.0), (0.05, 1.0), (0.3, 1.0), (1.0, -2.0), (2.0, 0.0)]
        {
            let exact = f64::atan2(lateral, axial);
            let got = angle_off_axis(lateral, axial);
            assert!((got - exact).abs() <= 5e-12 * exact.abs().max(1e-300), "{lateral} {axial}: {got} vs {exact}");
        }
    }
}
