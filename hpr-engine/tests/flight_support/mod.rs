//! Idealised bodies and worlds the flight's physics tests fly: each simple enough that what it
//! must do follows in closed form.
#![allow(dead_code, clippy::unwrap_used)]

use std::sync::Arc;

use hpr_api::{
    AirState, Atmosphere, AtmosphereContext, Drag, Gravity, GravityContext, Recovery, RecoveryContext, Result, Site,
    Vector3, Wind, WindContext,
};
use hpr_engine::airframe::{
    AeroCoefficients, AeroQuery, Airframe, LiftingSurface, MassProperties, Parachute, RailGuides, Trigger,
};
use hpr_engine::environment::Environment;
use hpr_models::drag::ConstantDrag;
use serde::{Deserialize, Serialize};

/// Air of one density at every height (0 for a vacuum), with sea-level sound speed.
#[derive(Debug, Serialize, Deserialize)]
pub struct UniformAir {
    pub density_kg_m3: f64,
}

#[typetag::serde(name = "test_uniform_air")]
impl Atmosphere for UniformAir {
    fn air(&self, _context: &AtmosphereContext) -> Result<AirState> {
        Ok(AirState { density_kg_m3: self.density_kg_m3, ..AirState::sea_level_standard() })
    }
}

/// Gravity of one size, straight down, everywhere.
#[derive(Debug, Serialize, Deserialize)]
pub struct UniformGravity {
    pub g_m_s2: f64,
}

#[typetag::serde(name = "test_uniform_gravity")]
impl Gravity for UniformGravity {
    fn acceleration_enu_m_s2(&self, _context: &GravityContext) -> Result<Vector3> {
        Ok(Vector3::new(0.0, 0.0, -self.g_m_s2))
    }
}

/// The same wind at every height, as (east, north) m/s.
#[derive(Debug, Serialize, Deserialize)]
pub struct SteadyWind {
    pub east_m_s: f64,
    pub north_m_s: f64,
}

#[typetag::serde(name = "test_steady_wind")]
impl Wind for SteadyWind {
    fn velocity_enu_m_s(&self, _context: &WindContext) -> Result<Vector3> {
        Ok(Vector3::new(self.east_m_s, self.north_m_s, 0.0))
    }
}

/// A canopy of a fixed drag area.
#[derive(Debug, Serialize, Deserialize)]
pub struct FixedDragArea {
    pub cd_s_m2: f64,
}

#[typetag::serde(name = "test_fixed_drag_area")]
impl Recovery for FixedDragArea {
    fn drag_area_m2(&self, _context: &RecoveryContext) -> Result<f64> {
        Ok(self.cd_s_m2)
    }
}

pub const G_M_S2: f64 = 9.80665;

/// A world of uniform air and gravity at `latitude_deg`, with a steady wind.
pub fn world(density_kg_m3: f64, latitude_deg: f64, wind_east_m_s: f64) -> Environment {
    Environment::from_models(
        Site { latitude_deg, longitude_deg: 0.0, elevation_m: 0.0 },
        Arc::new(UniformAir { density_kg_m3 }),
        Arc::new(SteadyWind { east_m_s: wind_east_m_s, north_m_s: 0.0 }),
        Arc::new(UniformGravity { g_m_s2: G_M_S2 }),
    )
    .unwrap()
}

/// A body with a constant thrust for a burn, a mass that falls linearly by `propellant_kg`
/// over it, a constant zero-lift drag and optional lifting surfaces.
#[derive(Debug, Clone)]
pub struct TestBody {
    pub diameter_m: f64,
    pub length_m: f64,
    pub dry_mass_kg: f64,
    pub propellant_kg: f64,
    pub thrust_n: f64,
    pub burn_time_s: f64,
    pub cd0: f64,
    pub surfaces: Vec<LiftingSurface>,
    pub cg_m: f64,
    pub parachutes: Vec<Parachute>,
    pub delay_s: Option<f64>,
}

impl TestBody {
    /// A 1 kg, 1 m, 50 mm point mass with 100 N for 1 s, no drag, no surfaces, no parachute.
    pub fn point_mass() -> Self {
        Self {
            diameter_m: 0.05,
            length_m: 1.0,
            dry_mass_kg: 1.0,
            propellant_kg: 0.0,
            thrust_n: 100.0,
            burn_time_s: 1.0,
            cd0: 0.0,
            surfaces: Vec::new(),
            cg_m: 0.6,
            parachutes: Vec::new(),
            delay_s: None,
        }
    }

    /// A stable finned body: a nose (C_Nα 2 at 0.15 m) and fins (C_Nα 8 at 0.95 m), the CG at
    /// 0.6 m (margin 0.44 m, 8.8 calibres), C_D0 0.5, burning 0.1 kg of propellant.
    pub fn finned() -> Self {
        Self {
            propellant_kg: 0.1,
            cd0: 0.5,
            surfaces: vec![
                LiftingSurface { cn_alpha_per_rad: 2.0, cp_m: 0.15 },
                LiftingSurface { cn_alpha_per_rad: 8.0, cp_m: 0.95 },
            ],
            ..Self::point_mass()
        }
    }

    pub fn with_parachute(mut self, cd_s_m2: f64, trigger: Trigger, lag_s: f64) -> Self {
        self.parachutes.push(Parachute {
            name: format!("parachute {}", self.parachutes.len()),
            drag: Arc::new(FixedDragArea { cd_s_m2 }),
            trigger,
            lag_s,
            released_by: None,
            stage: 0,
        });
        self
    }
}

impl Airframe for TestBody {
    fn reference_diameter_m(&self) -> f64 {
        self.diameter_m
    }
    fn length_m(&self) -> f64 {
        self.length_m
    }
    fn mass_properties(&self, time_s: f64) -> Result<MassProperties> {
        let burning = time_s >= 0.0 && time_s < self.burn_time_s;
        let left = (1.0 - (time_s / self.burn_time_s).clamp(0.0, 1.0)) * self.propellant_kg;
        let mass_kg = self.dry_mass_kg + left;
        Ok(MassProperties {
            mass_kg,
            mass_flow_kg_s: if burning { self.propellant_kg / self.burn_time_s } else { 0.0 },
            cg_m: self.cg_m,
            inertia_axial_kg_m2: 0.001 * mass_kg,
            inertia_transverse_kg_m2: 0.08 * mass_kg,
        })
    }
    fn dry_cg_m(&self) -> f64 {
        self.cg_m
    }
    fn thrust_n(&self, time_s: f64) -> Result<f64> {
        Ok(if (0.0..self.burn_time_s).contains(&time_s) { self.thrust_n } else { 0.0 })
    }
    fn burnout_time_s(&self) -> f64 {
        self.burn_time_s
    }
    fn ejection_time_s(&self, motor: usize) -> Option<f64> {
        (motor == 0).then_some(self.burn_time_s + self.delay_s?)
    }
    fn aerodynamics(&self, _query: &AeroQuery, surfaces: &mut Vec<LiftingSurface>) -> Result<AeroCoefficients> {
        surfaces.clear();
        surfaces.extend_from_slice(&self.surfaces);
        Ok(AeroCoefficients { roll_forcing: 0.0, roll_damping: 0.0 })
    }
    fn own_drag(&self) -> Arc<dyn Drag> {
        Arc::new(ConstantDrag::new(self.cd0).unwrap())
    }
    fn axial_drag_coefficient(&self, cd0: f64, _alpha_rad: f64) -> f64 {
        cd0
    }
    fn rail_guides(&self) -> RailGuides {
        RailGuides { forward_m: Some(0.3), aft_m: Some(0.9) }
    }
    fn nozzle(&self) -> (f64, f64) {
        (self.length_m, 0.01)
    }
    fn parachutes(&self) -> &[Parachute] {
        &self.parachutes
    }
}
