//! What a flight keeps of its models' answers between evaluations of its equations, in one
//! place: the only state the equations carry from one question to the next.
//!
//! Two kinds of answer are kept. Exact ones: the mass properties and thrust at the last time
//! asked under power (a step's last two stages share a time) and the mass properties after the
//! last burnout, when they no longer change ([`crate::airframe::Airframe`] promises both are
//! functions of the time alone). And approximations, each used only for a model that declares
//! it may be approximated so ([`Atmosphere::may_be_interpolated`],
//! [`Gravity::may_be_linearised`], [`crate::airframe::Airframe::inertia_rate_may_be_reused`]);
//! any other model is asked exactly as written, at every question.
//!
//! The approximations carry over from step to step (a patch is made afresh only when the flight
//! leaves it), so where a patch is centred depends on the path flown, the same on every run. A
//! recording row between steps puts the approximations back as they were
//! ([`ModelCache::restore_approximations`]), so the flight does not depend on where it is
//! recorded.

use nalgebra::Matrix3;

use crate::airframe::{Airframe, MassProperties};
use hpr_api::{AirState, Atmosphere, AtmosphereContext, Gravity, GravityContext, Result, Site, Vector3};

/// Half the height an air patch spans, m.
const AIR_PATCH_HALF_WIDTH_M: f64 = 20.0;
/// How far from its origin a gravity patch is used, m.
const GRAVITY_PATCH_RADIUS_M: f64 = 100.0;
/// The finite-difference step of a gravity patch's gradient, m.
const GRAVITY_GRADIENT_STEP_M: f64 = 50.0;
/// Half the span of the inertia rate's central difference, s: a tenth of the shortest step a
/// burn takes.
const INERTIA_RATE_HALF_SPAN_S: f64 = 1e-4;
/// How long one inertia rate serves, s: İ changes with the mass flow, over tenths of a second.
const INERTIA_RATE_REUSE_S: f64 = 5e-3;

/// The air at three heights, a patch's centre and ± its half-width.
#[derive(Debug, Clone, Copy)]
struct AirPatch {
    centre_m: f64,
    states: [AirState; 3],
}

/// Gravity near a point: its value there and its gradient.
#[derive(Debug, Clone, Copy)]
struct GravityPatch {
    origin: Vector3,
    value: Vector3,
    gradient: Matrix3<f64>,
}

/// The answers a flight keeps, and which of its models may be approximated.
#[derive(Debug, Clone)]
pub struct ModelCache {
    interpolate_air: bool,
    linearise_gravity: bool,
    reuse_inertia_rate: bool,
    burnout_s: f64,
    air_patch: Option<AirPatch>,
    gravity_patch: Option<GravityPatch>,
    inertia_rate: Option<(f64, Vector3)>,
    burning_at: Option<(f64, MassProperties, f64)>,
    after_burnout: Option<MassProperties>,
}

impl ModelCache {
    /// An empty cache for a flight of `airframe` through `atmosphere` and `gravity`.
    pub fn new(airframe: &dyn Airframe, atmosphere: &dyn Atmosphere, gravity: &dyn Gravity) -> Self {
        Self {
            interpolate_air: atmosphere.may_be_interpolated(),
            linearise_gravity: gravity.may_be_linearised(),
            reuse_inertia_rate: airframe.inertia_rate_may_be_reused(),
            burnout_s: airframe.burnout_time_s(),
            air_patch: None,
            gravity_patch: None,
            inertia_rate: None,
            burning_at: None,
            after_burnout: None,
        }
    }

    /// Puts back the approximations `saved` held (the exact answers kept stay as they are).
    pub fn restore_approximations(&mut self, saved: &ModelCache) {
        self.air_patch = saved.air_patch;
        self.gravity_patch = saved.gravity_patch;
        self.inertia_rate = saved.inertia_rate;
    }

    /// The air at `height_m` above sea level. For a model that may be interpolated, from a
    /// quadratic patch: the model asked at three heights [`AIR_PATCH_HALF_WIDTH_M`] apart and
    /// interpolated between them, made afresh outside them; a height where the model refuses a
    /// neighbour is asked directly.
    #[inline(always)]
    pub fn air(&mut self, atmosphere: &dyn Atmosphere, height_m: f64) -> Result<AirState> {
        let at = |h: f64| atmosphere.air(&AtmosphereContext { height_m: h });
        if !self.interpolate_air {
            return at(height_m);
        }
        if let Some(patch) = &self.air_patch {
            let u = (height_m - patch.centre_m) / AIR_PATCH_HALF_WIDTH_M;
            if u.abs() <= 1.0 {
                // Lagrange weights of the three heights at −δ, 0, +δ.
                let (below, centre, above) = (0.5 * u * (u - 1.0), 1.0 - u * u, 0.5 * u * (u + 1.0));
                let mix = |f: fn(&AirState) -> f64| {
                    below * f(&patch.states[0]) + centre * f(&patch.states[1]) + above * f(&patch.states[2])
                };
                return Ok(AirState {
                    temperature_k: mix(|a| a.temperature_k),
                    pressure_pa: mix(|a| a.pressure_pa),
                    density_kg_m3: mix(|a| a.density_kg_m3),
                    speed_of_sound_m_s: mix(|a| a.speed_of_sound_m_s),
                    viscosity_pa_s: mix(|a| a.viscosity_pa_s),
                });
            }
        }
        let centre = at(height_m)?;
        match (at(height_m - AIR_PATCH_HALF_WIDTH_M), at(height_m + AIR_PATCH_HALF_WIDTH_M)) {
            (Ok(below), Ok(above)) => {
                self.air_patch = Some(AirPatch { centre_m: height_m, states: [below, centre, above] })
            }
            _ => self.air_patch = None,
        }
        Ok(centre)
    }

    /// Gravity at `position` (ENU, m, from the pad at `site`). For a model that may be
    /// linearised, from a first-order Taylor patch: the model's value and gradient at a point,
    /// used within [`GRAVITY_PATCH_RADIUS_M`] of it and made afresh beyond (the model asked four
    /// times a patch instead of six times a step).
    #[inline(always)]
    pub fn gravity(&mut self, model: &dyn Gravity, site: Site, position: Vector3) -> Result<Vector3> {
        let at = |p: Vector3| model.acceleration_enu_m_s2(&GravityContext { site, position_enu_m: p });
        if !self.linearise_gravity {
            return at(position);
        }
        if let Some(patch) = &self.gravity_patch {
            let offset = position - patch.origin;
            if offset.norm_squared() < GRAVITY_PATCH_RADIUS_M * GRAVITY_PATCH_RADIUS_M {
                return Ok(patch.value + patch.gradient * offset);
            }
        }
        let value = at(position)?;
        let mut gradient = Matrix3::zeros();
        for axis in 0..3 {
            let mut shifted = position;
            shifted[axis] += GRAVITY_GRADIENT_STEP_M;
            gradient.set_column(axis, &((at(shifted)? - value) / GRAVITY_GRADIENT_STEP_M));
        }
        self.gravity_patch = Some(GravityPatch { origin: position, value, gradient });
        Ok(value)
    }

    /// The mass properties at `time_s` and, under power, the thrust (None after the last
    /// burnout, where the thrust is asked on its own): under power both asked once for a time
    /// and kept until another is asked; after burnout the mass properties asked once.
    #[inline(always)]
    pub fn mass_and_thrust(&mut self, airframe: &dyn Airframe, time_s: f64) -> Result<(MassProperties, Option<f64>)> {
        if time_s >= self.burnout_s {
            if let Some(dry) = self.after_burnout {
                return Ok((dry, None));
            }
            let dry = airframe.mass_properties(time_s)?;
            self.after_burnout = Some(dry);
            return Ok((dry, None));
        }
        if let Some((at_s, mass, thrust)) = self.burning_at {
            if at_s.to_bits() == time_s.to_bits() {
                return Ok((mass, Some(thrust)));
            }
        }
        let mass = airframe.mass_properties(time_s)?;
        let thrust = airframe.thrust_n(time_s)?;
        self.burning_at = Some((time_s, mass, thrust));
        Ok((mass, Some(thrust)))
    }

    /// dI/dt about the centre of mass (transverse, transverse, axial), kg·m²/s, by a central
    /// difference over ±[`INERTIA_RATE_HALF_SPAN_S`]; where the airframe allows it, one value
    /// serves [`INERTIA_RATE_REUSE_S`].
    pub fn inertia_rate(&mut self, airframe: &dyn Airframe, time_s: f64) -> Result<Vector3> {
        if let Some((at_s, rate)) = self.inertia_rate {
            if self.reuse_inertia_rate && (time_s - at_s).abs() < INERTIA_RATE_REUSE_S {
                return Ok(rate);
            }
        }
        let before = airframe.mass_properties(time_s - INERTIA_RATE_HALF_SPAN_S)?;
        let after = airframe.mass_properties(time_s + INERTIA_RATE_HALF_SPAN_S)?;
        let span_s = 2.0 * INERTIA_RATE_HALF_SPAN_S;
        let transverse = (after.inertia_transverse_kg_m2 - before.inertia_transverse_kg_m2) / span_s;
        let axial = (after.inertia_axial_kg_m2 - before.inertia_axial_kg_m2) / span_s;
        let rate = Vector3::new(transverse, transverse, axial);
        self.inertia_rate = Some((time_s, rate));
        Ok(rate)
    }
}
