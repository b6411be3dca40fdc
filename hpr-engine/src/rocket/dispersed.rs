//! A Monte Carlo flight's rocket: this one with the structure's mass and centre of mass, the
//! motors and the parachutes' lags that the flight drew, made from the compiled form already
//! here instead of compiling the changed design again.
//!
//! Nothing a flight draws moves a part: the geometry, the aerodynamics and the drag build-up
//! are the nominal rocket's, and only the structure's mass element and the motors change. Where
//! the result can be had exactly (bit for bit what [`Rocket::from_design`] of the changed design
//! gives) it is; otherwise (a motor of other dimensions, a design that overrides only some of
//! its mass properties) the design is compiled again. Compiling was a seventh of a dispersed
//! flight's time.

use std::sync::Arc;

use hpr_api::Result;

use super::compiled::Compiled;
use super::design::Design;
use super::Rocket;
use crate::mass::MassElement;
use crate::motor::Motor;

/// What one flight changes of a rocket.
#[derive(Debug, Clone)]
pub struct DispersedParts {
    /// The structure's mass, kg, and centre of mass aft of the nose tip, m, as the rocket's
    /// overrides (`None`: the nominal structure).
    pub structure: Option<(f64, f64)>,
    /// Each motor, in the design's order.
    pub motors: Vec<Motor>,
    /// Each parachute's lag, s, in the design's order.
    pub lags_s: Vec<f64>,
    /// Motors whose ignition delay changes: (the motor's index, its delay after its event, s).
    pub ignition_delays_s: Vec<(usize, f64)>,
}

impl Rocket {
    /// This rocket with `parts` changed: the same as changing its design so (the structure as
    /// the rocket's mass and centre-of-mass overrides, the motors, the lags) and building it
    /// from that design, with the same errors.
    pub fn with_dispersed_parts(&self, parts: DispersedParts) -> Result<Rocket> {
        let mut design = Design::clone(&self.design);
        if let Some((mass_kg, cg_m)) = parts.structure {
            design.overrides.mass_kg = Some(mass_kg);
            design.overrides.cg_m = Some(cg_m);
        }
        for (mounted, motor) in design.motors.iter_mut().zip(parts.motors) {
            mounted.motor = motor;
        }
        for (parachute, lag_s) in design.parachutes.iter_mut().zip(parts.lags_s) {
            parachute.lag_s = lag_s;
        }
        for &(k, delay_s) in &parts.ignition_delays_s {
            if let Some(mounted) = design.motors.get_mut(k) {
                mounted.ignition.delay_s = delay_s;
            }
        }
        // A motor lit at another time moves the events the compiled form holds: compiled again.
        if !parts.ignition_delays_s.is_empty() {
            return Rocket::from_design(design);
        }
        match self.structure_for(parts.structure)? {
            Some(structure) if self.same_motor_dimensions(&design) => {
                let mut compiled = Compiled::clone(&self.compiled);
                compiled.structure = structure;
                for (placed, mounted) in compiled.motors.iter_mut().zip(&design.motors) {
                    placed.motor = mounted.motor.clone();
                }
                Ok(Rocket { design: Arc::new(design), compiled: Arc::new(compiled) })
            }
            _ => Rocket::from_design(design),
        }
    }

    /// The motors of `design` have this rocket's motors' lengths and diameters, so they sit
    /// where these do and fit their tubes.
    fn same_motor_dimensions(&self, design: &Design) -> bool {
        design.motors.len() == self.compiled.motors.len()
            && self.compiled.motors.iter().zip(&design.motors).all(|(placed, mounted)| {
                placed.motor.length_m() == mounted.motor.length_m()
                    && placed.motor.diameter_m() == mounted.motor.diameter_m()
            })
    }

    /// The structure's mass element with `structure` as the rocket's mass and centre-of-mass
    /// overrides, worked out as `structure_mass` does, where the compiled structure is enough to
    /// do so; `None` where it is not.
    fn structure_for(&self, structure: Option<(f64, f64)>) -> Result<Option<MassElement>> {
        let Some((mass_kg, cg_m)) = structure else {
            return Ok(Some(self.compiled.structure));
        };
        let o = &self.design.overrides;
        let checked_mass_kg = || hpr_api::require_positive("the rocket's mass override", mass_kg, "kg");
        let checked_cg_m = || hpr_api::require_finite("the rocket's centre of mass override", cg_m, "m");
        let no_overrides = o.mass_kg.is_none()
            && o.cg_m.is_none()
            && o.inertia_axial_kg_m2.is_none()
            && o.inertia_transverse_kg_m2.is_none();
        if no_overrides {
            // The compiled structure is the parts' sum, which the overrides then scale and move.
            return Ok(Some(self.compiled.structure.with_mass(checked_mass_kg()?).with_cg(checked_cg_m()?)));
        }
        if let (Some(axial), Some(transverse)) = (o.inertia_axial_kg_m2, o.inertia_transverse_kg_m2) {
            // Both inertias given: the parts' sum leaves nothing in the result.
            return Ok(Some(MassElement {
                mass_kg: checked_mass_kg()?,
                cg_m: checked_cg_m()?,
                inertia_axial_kg_m2: axial,
                inertia_transverse_kg_m2: transverse,
            }));
        }
        Ok(None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rocket::RocketOverrides;

    const CALISTO: &str =
        concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/designs/rocketpy-calisto-tests-motor-at-minus-1.373.json");

    fn calisto() -> Rocket {
        Rocket::from_json(&std::fs::read_to_string(CALISTO).unwrap()).unwrap()
    }

    /// A rocket of parts whose masses are all worked out (the book's Python chapter's first, with hpr's
    /// example motor).
    fn built() -> Rocket {
        use crate::rocket::{FinOptions, MassOptions, MotorTubeOptions, NoseOptions, NoseShape, Position, TubeOptions};
        let mut rocket = Rocket::new("built", 0.0563).unwrap();
        rocket
            .add_nose(NoseShape::Ogive, 0.22, "abs", NoseOptions { wall_m: Some(0.0015), ..Default::default() })
            .unwrap();
        rocket.add_tube(0.9, 0.00115, "kraft_phenolic", TubeOptions::default()).unwrap();
        rocket
            .add_motor_tube(
                0.2,
                0.029,
                0.001,
                "kraft_phenolic",
                MotorTubeOptions { overhang_m: 0.005, ..Default::default() },
            )
            .unwrap();
        rocket.add_fins(3, FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003175, "birch_plywood")).unwrap();
        rocket.add_mass(0.2, MassOptions { position: Position::Top, offset_m: 0.07, ..Default::default() }).unwrap();
        let motor = Motor::new(std::sync::Arc::new(hpr_models::motor::ThrustCurveMotor::example()), Some(6.0)).unwrap();
        rocket.set_motor(motor).unwrap();
        rocket
    }

    fn with_parachute(mut rocket: Rocket) -> Rocket {
        rocket
            .add_parachute(
                "drogue",
                crate::rocket::ParachuteOptions { cd_s_m2: Some(1.0), lag_s: 1.5, ..Default::default() },
            )
            .unwrap();
        rocket
    }

    /// The parts a flight might draw, from a few numbers.
    fn parts(rocket: &Rocket, mass_scale: f64, cg_shift_m: f64, impulse: f64, burn: f64, lag_s: f64) -> DispersedParts {
        let structure = rocket.structure_mass();
        DispersedParts {
            structure: Some((structure.mass_kg * mass_scale, structure.cg_m + cg_shift_m)),
            motors: rocket
                .motors()
                .iter()
                .map(|m| Motor::new(m.motor.model().scaled(impulse, burn).unwrap(), Some(1.5)).unwrap())
                .collect(),
            lags_s: vec![lag_s; rocket.parachute_devices().len()],
            ignition_delays_s: Vec::new(),
        }
    }

    /// The same rocket made both ways: every compiled number and every answer the flight asks.
    fn assert_same(quick: &Rocket, compiled: &Rocket) {
        assert_eq!(format!("{:?}", quick.compiled), format!("{:?}", compiled.compiled));
        assert_eq!(quick.design, compiled.design);
        for k in 0..200 {
            let t = -0.1 + 0.025 * f64::from(k);
            assert_eq!(format!("{:?}", quick.mass_properties(t)), format!("{:?}", compiled.mass_properties(t)));
        }
    }

    #[test]
    fn a_dispersed_rocket_is_its_changed_design_compiled_bit_for_bit() {
        let overridden = with_parachute(calisto());
        let plain = with_parachute(built());
        let mut partial = plain.clone();
        partial.set_overrides(RocketOverrides { mass_kg: Some(0.9), ..Default::default() }).unwrap();
        for (rocket, quick_path) in [(overridden, true), (plain, true), (partial, false)] {
            for (mass_scale, cg_shift_m, impulse, burn, lag_s) in
                [(1.0, 0.0, 1.0, 1.0, 1.5), (1.031, -0.012, 0.97, 1.02, 1.7), (0.95, 0.03, 1.04, 0.99, 0.0)]
            {
                let parts = parts(&rocket, mass_scale, cg_shift_m, impulse, burn, lag_s);
                let quick = rocket.with_dispersed_parts(parts.clone()).unwrap();
                let mut design = Design::clone(&rocket.design);
                let (mass_kg, cg_m) = parts.structure.unwrap();
                design.overrides.mass_kg = Some(mass_kg);
                design.overrides.cg_m = Some(cg_m);
                for (mounted, motor) in design.motors.iter_mut().zip(parts.motors.clone()) {
                    mounted.motor = motor;
                }
                for parachute in &mut design.parachutes {
                    parachute.lag_s = lag_s;
                }
                let taken =
                    rocket.structure_for(parts.structure).unwrap().is_some() && rocket.same_motor_dimensions(&design);
                assert_eq!(taken, quick_path, "{}", rocket.name());
                assert_same(&quick, &Rocket::from_design(design).unwrap());
            }
        }
    }

    #[test]
    fn a_drawn_mass_below_zero_is_refused_as_the_design_would_be() {
        let rocket = calisto();
        let mut parts = parts(&rocket, 1.0, 0.0, 1.0, 1.0, 1.0);
        parts.structure = Some((-1.0, 1.0));
        let quick = rocket.with_dispersed_parts(parts).unwrap_err().to_string();
        let mut design = Design::clone(&rocket.design);
        design.overrides.mass_kg = Some(-1.0);
        assert_eq!(quick, Rocket::from_design(design).unwrap_err().to_string());
    }
}
