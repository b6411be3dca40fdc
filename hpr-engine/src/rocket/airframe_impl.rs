//! The rocket as the flight sees it.

use std::sync::Arc;

use hpr_api::{Drag, Result};

use super::{BuildUpDrag, Rocket};
use crate::airframe::{AeroCoefficients, AeroQuery, Airframe, LiftingSurface, MassProperties, Parachute, RailGuides};

impl Airframe for Rocket {
    fn reference_diameter_m(&self) -> f64 {
        self.compiled.reference_diameter_m
    }

    fn length_m(&self) -> f64 {
        self.compiled.length_m
    }

    fn mass_properties(&self, time_s: f64) -> Result<MassProperties> {
        Rocket::mass_properties(self, time_s)
    }

    fn dry_cg_m(&self) -> f64 {
        self.dry_mass_properties().map_or(self.compiled.structure.cg_m, |d| d.cg_m)
    }

    fn mass_and_thrust(&self, time_s: f64) -> Result<(MassProperties, f64)> {
        Rocket::mass_and_thrust(self, time_s)
    }

    fn thrust_n(&self, time_s: f64) -> Result<f64> {
        let mut total = 0.0;
        for m in &self.compiled.motors {
            total += f64::from(m.count) * m.motor.thrust_n(time_s - m.ignition_s)?;
        }
        Ok(total)
    }

    fn ambient_pressure_thrust_n(&self, time_s: f64, ambient_pressure_pa: f64) -> Result<f64> {
        let mut total = 0.0;
        for m in &self.compiled.motors {
            total +=
                f64::from(m.count) * m.motor.ambient_pressure_thrust_n(time_s - m.ignition_s, ambient_pressure_pa)?;
        }
        Ok(total)
    }

    fn burnout_time_s(&self) -> f64 {
        self.compiled.motors.iter().map(|m| m.ignition_s + m.motor.burn_time_s()).fold(0.0, f64::max)
    }

    fn ejection_time_s(&self, motor: usize) -> Option<f64> {
        let m = self.compiled.motors.get(motor)?;
        m.motor.delay_s().map(|delay| m.ignition_s + m.motor.burn_time_s() + delay)
    }

    fn aerodynamics(&self, query: &AeroQuery, surfaces: &mut Vec<LiftingSurface>) -> Result<AeroCoefficients> {
        self.lifting_surfaces(query.mach, query.alpha_rad, surfaces);
        let (roll_forcing, roll_damping) = self.roll_coefficients(query.mach);
        Ok(AeroCoefficients { roll_forcing, roll_damping })
    }

    fn own_drag(&self) -> Arc<dyn Drag> {
        Arc::new(BuildUpDrag::of(self))
    }

    fn inertia_rate_may_be_reused(&self) -> bool {
        self.compiled.motors.iter().all(|m| m.motor.model().inertia_rate_may_be_reused())
    }

    fn axial_drag_coefficient(&self, cd0: f64, alpha_rad: f64) -> f64 {
        crate::aero::axial_drag_factor(alpha_rad) * cd0
    }

    fn rail_guides(&self) -> RailGuides {
        self.compiled.rail_guides
    }

    fn nozzle(&self) -> (f64, f64) {
        // The aft-most nozzle; its exit radius taken as the motor's radius (no nozzle geometry
        // is in a thrust-curve file).
        self.compiled
            .motors
            .iter()
            .map(|m| (m.nozzle_m, 0.5 * m.motor.diameter_m()))
            .fold(None, |best: Option<(f64, f64)>, n| match best {
                Some(b) if b.0 >= n.0 => Some(b),
                _ => Some(n),
            })
            .unwrap_or((self.compiled.length_m, 0.0))
    }

    fn validated_mach_limit(&self) -> f64 {
        crate::aero::VALIDATED_MACH_LIMIT
    }

    fn lifting_surfaces_at(&self, query: &AeroQuery, surfaces: &mut Vec<LiftingSurface>) -> Result<()> {
        self.lifting_surfaces(query.mach, query.alpha_rad, surfaces);
        Ok(())
    }

    fn thrust_breakpoints_s(&self) -> Vec<f64> {
        // A motor lit after launch starts its thrust at its ignition, a kink too.
        let mut points: Vec<f64> = self
            .compiled
            .motors
            .iter()
            .flat_map(|m| m.motor.model().breakpoints_s().into_iter().map(move |t| t + m.ignition_s))
            .collect();
        points.extend(self.compiled.motors.iter().map(|m| m.ignition_s).filter(|&t| t > 0.0));
        points
    }

    fn ignitions_s(&self) -> Vec<(usize, f64)> {
        self.compiled.motors.iter().enumerate().map(|(k, m)| (k, m.ignition_s)).filter(|&(_, t)| t > 0.0).collect()
    }

    fn staging(&self) -> Result<Option<crate::rocket::Staging>> {
        Rocket::staging(self)
    }

    fn cross_flow_damping(&self) -> Option<&crate::aero::cross_flow::CrossFlowDamping> {
        Some(&self.compiled.cross_flow).filter(|damping| **damping != Default::default())
    }

    fn parachutes(&self) -> &[Parachute] {
        &self.design.parachutes
    }

    fn shape_parts(&self) -> Vec<crate::known_issues::ShapePart> {
        crate::known_issues::shape_parts(&self.design)
    }
}
