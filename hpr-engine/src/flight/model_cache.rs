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
//! The air is read off a fixed height grid ([`super::air_grid`]), the same at a height however
//! the flight came there. The gravity patch and the inertia rate carry over from step to step
//! (made afresh only when the flight leaves them), so where they are taken depends on the path
//! flown, the same on every run. A recording row between steps puts those back as they were
//! ([`ModelCache::restore_approximations`]), so the flight does not depend on where it is
//! recorded.

use nalgebra::Matrix3;

use super::air_grid::AirGrid;
use crate::airframe::{Airframe, MassProperties};
use hpr_api::{AirState, Atmosphere, AtmosphereContext, Gravity, GravityContext, Result, Site, Vector3};

/// How far from its origin a gravity patch is used, m.
const GRAVITY_PATCH_RADIUS_M: f64 = 100.0;
/// The finite-difference step of a gravity patch's gradient, m.
const GRAVITY_GRADIENT_STEP_M: f64 = 50.0;
/// Half the span of the inertia rate's central difference, s: a tenth of the shortest step a
/// burn takes.
const INERTIA_RATE_HALF_SPAN_S: f64 = 1e-4;
/// How long one inertia rate serves, s: İ changes with the mass flow, over tenths of a second.
const INERTIA_RATE_REUSE_S: f64 = 5e-3;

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
    air_grid: AirGrid,
    approximations: Approximations,
    burning_at: Option<(f64, MassProperties, f64)>,
    after_burnout: Option<MassProperties>,
}

/// The approximations that depend on the path flown, which a row between steps puts back.
#[derive(Debug, Clone, Copy, Default)]
pub struct Approximations {
    gravity_patch: Option<GravityPatch>,
    inertia_rate: Option<(f64, Vector3)>,
}

impl ModelCache {
    /// An empty cache for a flight of `airframe` through `atmosphere` and `gravity`.
    pub fn new(airframe: &dyn Airframe, atmosphere: &dyn Atmosphere, gravity: &dyn Gravity) -> Self {
        Self {
            interpolate_air: atmosphere.may_be_interpolated(),
            linearise_gravity: gravity.may_be_linearised(),
            reuse_inertia_rate: airframe.inertia_rate_may_be_reused(),
            burnout_s: airframe.burnout_time_s(),
            air_grid: AirGrid::default(),
            approximations: Approximations::default(),
            burning_at: None,
            after_burnout: None,
        }
    }

    /// The approximations that depend on the path flown, to put back with
    /// [`ModelCache::restore_approximations`].
    pub fn approximations(&self) -> Approximations {
        self.approximations
    }

    /// Puts back the approximations `saved` held (the exact answers kept, and the air grid,
    /// which is the same whatever the path, stay as they are).
    pub fn restore_approximations(&mut self, saved: Approximations) {
        self.approximations = saved;
    }

    /// The air at `height_m` above sea level. For a model that may be interpolated, from the
    /// flight's air grid ([`super::air_grid`]); any other is asked at the height itself.
    #[inline(always)]
    pub fn air(&mut self, atmosphere: &dyn Atmosphere, height_m: f64) -> Result<AirState> {
        if !self.interpolate_air {
            return atmosphere.air(&AtmosphereContext { height_m });
        }
        self.air_grid.air(atmosphere, height_m)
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
        if let Some(patch) = &self.approximations.gravity_patch {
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
        self.approximations.gravity_patch = Some(GravityPatch { origin: position, value, gradient });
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
        let (mass, thrust) = airframe.mass_and_thrust(time_s)?;
        self.burning_at = Some((time_s, mass, thrust));
        Ok((mass, Some(thrust)))
    }

    /// dI/dt about the centre of mass (transverse, transverse, axial), kg·m²/s, by a central
    /// difference over ±[`INERTIA_RATE_HALF_SPAN_S`]; where the airframe allows it, one value
    /// serves [`INERTIA_RATE_REUSE_S`].
    pub fn inertia_rate(&mut self, airframe: &dyn Airframe, time_s: f64) -> Result<Vector3> {
        if let Some((at_s, rate)) = self.approximations.inertia_rate {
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
        self.approximations.inertia_rate = Some((time_s, rate));
        Ok(rate)
    }
}
