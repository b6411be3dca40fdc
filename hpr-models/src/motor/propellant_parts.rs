//! The parts a hybrid or liquid motor carries its propellant in: tanks of liquid drained at a
//! given flow, and solid fuel grains burning from their port, each with the mass, centre and
//! inertia it has with some propellant left.

use std::f64::consts::PI;

use hpr_api::{require_non_negative, require_positive, HprError, Result};
use serde::{Deserialize, Serialize};

use super::linear_table::LinearTable;

/// A mass with its centre (forward of the motor's nozzle exit, m) and its inertia about that
/// centre (axial and transverse, kg·m²).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PartMass {
    /// kg.
    pub mass_kg: f64,
    /// Centre of mass forward of the nozzle exit, m.
    pub centre_m: f64,
    /// About the motor's axis, kg·m².
    pub axial_kg_m2: f64,
    /// About a transverse axis through the part's centre, kg·m².
    pub transverse_kg_m2: f64,
}

/// A cylindrical tank of liquid propellant (a hybrid's oxidizer, a liquid motor's oxidizer or
/// fuel), drained at the flow its points give.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TankSpec {
    /// The tank's name, for messages (`"oxidizer"`).
    pub name: String,
    /// The tank's centre forward of the nozzle exit, m.
    pub centre_m: f64,
    /// Its inside radius, m.
    pub radius_m: f64,
    /// Its inside height, m.
    pub height_m: f64,
    /// The liquid's density, kg/m³.
    pub liquid_density_kg_m3: f64,
    /// The liquid in it at ignition, kg.
    pub liquid_mass_kg: f64,
    /// `[time_s, kg_s]` points of the flow out of it from ignition, linear between them, zero
    /// before the first and from the last on (a steady flow is two points of the same flow).
    pub mass_flow_points: Vec<[f64; 2]>,
}

/// A tank checked, with its flow's table.
#[derive(Debug, Clone, PartialEq)]
pub struct Tank {
    spec: TankSpec,
    flow: LinearTable,
}

/// Rounding room for a flow that drains exactly the tank's load (4.2 kg at 0.84 kg/s for 5 s).
const DRAIN_ROUNDING: f64 = 1e-9;

impl Tank {
    /// Checks `spec` (its sizes above zero, the liquid fitting the tank, the flow taking no
    /// more than the tank holds) and builds the tank.
    pub fn new(spec: TankSpec) -> Result<Self> {
        let name = format!("the tank `{}`", spec.name);
        require_positive(&format!("{name}'s radius_m"), spec.radius_m, "m")?;
        require_positive(&format!("{name}'s height_m"), spec.height_m, "m")?;
        require_positive(&format!("{name}'s liquid_density_kg_m3"), spec.liquid_density_kg_m3, "kg/m³")?;
        require_non_negative(&format!("{name}'s liquid_mass_kg"), spec.liquid_mass_kg, "kg")?;
        let volume_m3 = PI * spec.radius_m * spec.radius_m * spec.height_m;
        let liquid_m3 = spec.liquid_mass_kg / spec.liquid_density_kg_m3;
        if liquid_m3 > volume_m3 * (1.0 + DRAIN_ROUNDING) {
            return Err(HprError::invalid(format!(
                "{name} holds {:.6} m³, too little for {} kg of liquid at {} kg/m³ ({:.6} m³)",
                volume_m3, spec.liquid_mass_kg, spec.liquid_density_kg_m3, liquid_m3
            )));
        }
        let flow = LinearTable::new(&spec.mass_flow_points, &format!("{name}'s flow point"), "kg/s")?;
        if flow.total() > spec.liquid_mass_kg * (1.0 + DRAIN_ROUNDING) + 1e-12 {
            return Err(HprError::invalid(format!(
                "{name}'s flow takes {} kg, more than the {} kg it holds",
                flow.total(),
                spec.liquid_mass_kg
            )));
        }
        Ok(Self { spec, flow })
    }

    /// What it was built from.
    pub fn spec(&self) -> &TankSpec {
        &self.spec
    }

    /// Its flow's table.
    pub fn flow(&self) -> &LinearTable {
        &self.flow
    }

    /// The liquid left at `time_s` since ignition (full before it) and the flow out then, kg/s.
    pub fn liquid_at(&self, time_s: f64) -> (f64, f64) {
        if time_s < 0.0 {
            return (self.spec.liquid_mass_kg, 0.0);
        }
        let (flow, drained) = self.flow.at(time_s);
        let left = (self.spec.liquid_mass_kg - drained).max(0.0);
        (left, if left > 0.0 { flow } else { 0.0 })
    }

    /// The liquid's mass, centre and inertia with `liquid_kg` left: a solid cylinder of the
    /// tank's radius settled against its aft end, as the thrust's acceleration holds it.
    pub fn liquid_mass(&self, liquid_kg: f64) -> PartMass {
        let r2 = self.spec.radius_m * self.spec.radius_m;
        let height_m = liquid_kg / (self.spec.liquid_density_kg_m3 * PI * r2);
        PartMass {
            mass_kg: liquid_kg,
            centre_m: self.spec.centre_m - 0.5 * self.spec.height_m + 0.5 * height_m,
            axial_kg_m2: 0.5 * liquid_kg * r2,
            transverse_kg_m2: liquid_kg * (0.25 * r2 + height_m * height_m / 12.0),
        }
    }

    /// Its forward and aft ends forward of the nozzle exit, m.
    pub fn ends_m(&self) -> [f64; 2] {
        [self.spec.centre_m + 0.5 * self.spec.height_m, self.spec.centre_m - 0.5 * self.spec.height_m]
    }
}

/// A hollow cylindrical grain of solid fuel (a hybrid's) burning outward from its port: its
/// length and outside stay, its bore widens as it burns.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GrainSpec {
    /// The grain's centre forward of the nozzle exit, m.
    pub centre_m: f64,
    /// Its outside radius, m.
    pub outer_radius_m: f64,
    /// Its port's radius at ignition, m (0 for a solid rod).
    pub inner_radius_m: f64,
    /// Its length, m.
    pub height_m: f64,
    /// The fuel's density, kg/m³.
    pub density_kg_m3: f64,
}

impl GrainSpec {
    /// Checks the grain's sizes: above zero, the port inside the outside.
    pub fn check(&self, number: usize) -> Result<()> {
        let name = format!("grain {number}");
        require_positive(&format!("{name}'s outer_radius_m"), self.outer_radius_m, "m")?;
        require_non_negative(&format!("{name}'s inner_radius_m"), self.inner_radius_m, "m")?;
        require_positive(&format!("{name}'s height_m"), self.height_m, "m")?;
        require_positive(&format!("{name}'s density_kg_m3"), self.density_kg_m3, "kg/m³")?;
        if self.inner_radius_m >= self.outer_radius_m {
            return Err(HprError::invalid(format!(
                "{name}'s inner_radius_m must be less than its outer_radius_m of {} m, got {} m",
                self.outer_radius_m, self.inner_radius_m
            )));
        }
        Ok(())
    }

    /// The grain's mass at ignition, kg.
    pub fn initial_mass_kg(&self) -> f64 {
        let (outer, inner) = (self.outer_radius_m, self.inner_radius_m);
        self.density_kg_m3 * PI * (outer * outer - inner * inner) * self.height_m
    }

    /// The grain's mass, centre and inertia with `fuel_kg` left: a hollow cylinder whose bore
    /// is as wide as that mass leaves it.
    pub fn mass(&self, fuel_kg: f64) -> PartMass {
        let outer2 = self.outer_radius_m * self.outer_radius_m;
        let inner2 = (outer2 - fuel_kg / (self.density_kg_m3 * PI * self.height_m)).max(0.0);
        PartMass {
            mass_kg: fuel_kg,
            centre_m: self.centre_m,
            axial_kg_m2: 0.5 * fuel_kg * (outer2 + inner2),
            transverse_kg_m2: fuel_kg * (0.25 * (outer2 + inner2) + self.height_m * self.height_m / 12.0),
        }
    }

    /// Its forward and aft ends forward of the nozzle exit, m.
    pub fn ends_m(&self) -> [f64; 2] {
        [self.centre_m + 0.5 * self.height_m, self.centre_m - 0.5 * self.height_m]
    }
}

/// The parts together: their mass, their centre forward of the nozzle exit and their inertia
/// about it (the parallel-axis theorem), or `None` when they weigh nothing.
pub fn combined(parts: &[PartMass]) -> Option<PartMass> {
    let mass_kg: f64 = parts.iter().map(|p| p.mass_kg).sum();
    if mass_kg <= 0.0 {
        return None;
    }
    let centre_m = parts.iter().map(|p| p.mass_kg * p.centre_m).sum::<f64>() / mass_kg;
    Some(PartMass {
        mass_kg,
        centre_m,
        axial_kg_m2: parts.iter().map(|p| p.axial_kg_m2).sum(),
        transverse_kg_m2: parts
            .iter()
            .map(|p| p.transverse_kg_m2 + p.mass_kg * (p.centre_m - centre_m) * (p.centre_m - centre_m))
            .sum(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tank() -> Tank {
        Tank::new(TankSpec {
            name: "ox".into(),
            centre_m: 1.0,
            radius_m: 0.07,
            height_m: 0.32,
            liquid_density_kg_m3: 960.0,
            liquid_mass_kg: 4.2,
            mass_flow_points: vec![[0.0, 0.84], [5.0, 0.84]],
        })
        .unwrap()
    }

    #[test]
    fn a_tank_drains_at_its_flow_and_its_liquid_sinks_to_the_aft_end() {
        let tank = tank();
        assert_eq!(tank.liquid_at(-1.0), (4.2, 0.0));
        let (left, flow) = tank.liquid_at(2.5);
        assert!((left - 2.1).abs() < 1e-12 && (flow - 0.84).abs() < 1e-12);
        assert_eq!(tank.liquid_at(5.0), (0.0, 0.0));
        // 2.1 kg of 960 kg/m³ in a 70 mm radius stands 142.1 mm high on the aft end (0.84 m).
        let half = tank.liquid_mass(2.1);
        let height_m = 2.1 / (960.0 * PI * 0.0049);
        assert!((half.centre_m - (0.84 + 0.5 * height_m)).abs() < 1e-12);
        assert!((half.transverse_kg_m2 - 2.1 * (0.25 * 0.0049 + height_m * height_m / 12.0)).abs() < 1e-12);
    }

    #[test]
    fn a_tank_that_cannot_hold_its_liquid_or_gives_more_than_it_holds_is_refused() {
        let mut spec = tank().spec().clone();
        spec.liquid_mass_kg = 5.0;
        let error = Tank::new(spec.clone()).unwrap_err().to_string();
        assert_eq!(error, "the tank `ox` holds 0.004926 m³, too little for 5 kg of liquid at 960 kg/m³ (0.005208 m³)");
        spec.liquid_mass_kg = 4.0;
        let error = Tank::new(spec).unwrap_err().to_string();
        assert_eq!(error, "the tank `ox`'s flow takes 4.2 kg, more than the 4 kg it holds");
    }

    #[test]
    fn a_grain_widens_its_bore_as_it_burns() {
        let grain = GrainSpec {
            centre_m: 0.385,
            outer_radius_m: 0.043,
            inner_radius_m: 0.0225,
            height_m: 0.31,
            density_kg_m3: 920.0,
        };
        let full = grain.initial_mass_kg();
        assert!((full - 1.2031).abs() < 1e-4, "{full}");
        let loaded = grain.mass(full);
        let axial = 0.5 * full * (0.043f64.powi(2) + 0.0225f64.powi(2));
        assert!((loaded.axial_kg_m2 - axial).abs() < 1e-12);
        // Burnt down to a thin shell, the bore is the outside.
        let thin = grain.mass(1e-9);
        assert!((thin.axial_kg_m2 - 1e-9 * 0.043f64.powi(2)).abs() < 1e-15);
        assert!(GrainSpec { inner_radius_m: 0.05, ..grain }.check(1).is_err());
    }

    #[test]
    fn parts_add_by_the_parallel_axis_theorem() {
        let a = PartMass { mass_kg: 1.0, centre_m: 0.0, axial_kg_m2: 0.1, transverse_kg_m2: 0.2 };
        let b = PartMass { mass_kg: 3.0, centre_m: 1.0, axial_kg_m2: 0.3, transverse_kg_m2: 0.4 };
        let both = combined(&[a, b]).unwrap();
        assert!((both.centre_m - 0.75).abs() < 1e-12);
        assert!((both.transverse_kg_m2 - (0.6 + 0.5625 + 3.0 * 0.0625)).abs() < 1e-12);
        assert!((both.axial_kg_m2 - 0.4).abs() < 1e-12);
        assert_eq!(combined(&[PartMass::default()]), None);
    }
}
