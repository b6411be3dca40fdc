//! Where a motor's mass is: its casing and its propellant, as simple solids.

/// A motor's mass as two coaxial solids centred on the motor's middle.
///
/// - The casing (loaded mass less propellant) is a thin-walled tube of the motor's outer
///   radius `r` and length `l`: axial inertia `m r²`, transverse `m (r²/2 + l²/12)`.
/// - The propellant is a solid cylinder of the same radius and length whose density falls
///   evenly as it burns, so its centre stays at the middle: axial inertia `m r²/2`, transverse
///   `m (r²/4 + l²/12)`.
///
/// The inertia formulas are the standard ones for a thin cylindrical shell and a solid
/// cylinder about their centres (e.g. J. L. Meriam & L. G. Kraige, *Engineering Mechanics:
/// Dynamics*, Appendix B, table B-4). A thrust-curve file gives no grain geometry, so the model
/// keeps the centre of mass fixed at half the length, as OpenRocket does for RASP motors
/// (Physics reference §7.1). It overstates the propellant's radius (the grain sits inside a liner and
/// has a bore) and so its axial inertia by some tens of percent, which matters little beside
/// the airframe's; the transverse inertia, dominated by `l²/12`, is close. Valid for any motor
/// whose propellant fills its casing's length; a motor with a long empty forward closure, a
/// hybrid's tank or a grain that burns from one end is outside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorMassModel {
    /// The casing's (and hardware's) mass, kg: loaded mass less propellant.
    pub casing_mass_kg: f64,
    /// The motor's outer radius, m.
    pub radius_m: f64,
    /// The motor's length, m.
    pub length_m: f64,
}

/// The mass, centre of mass and inertia of a motor holding some propellant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorMassProperties {
    /// Casing plus propellant, kg.
    pub mass_kg: f64,
    /// Centre of mass aft of the forward end, m.
    pub cg_from_forward_end_m: f64,
    /// Inertia about the axis through the centre of mass, kg·m².
    pub inertia_axial_kg_m2: f64,
    /// Inertia about a transverse axis through the centre of mass, kg·m².
    pub inertia_transverse_kg_m2: f64,
}

impl MotorMassModel {
    /// The motor's properties with `propellant_mass_kg` of propellant left.
    pub fn properties(&self, propellant_mass_kg: f64) -> MotorMassProperties {
        let r2 = self.radius_m * self.radius_m;
        let l2_12 = self.length_m * self.length_m / 12.0;
        let casing = self.casing_mass_kg;
        let propellant = propellant_mass_kg;
        MotorMassProperties {
            mass_kg: casing + propellant,
            // Both solids are centred on the middle, so their sum is too.
            cg_from_forward_end_m: 0.5 * self.length_m,
            inertia_axial_kg_m2: casing * r2 + propellant * 0.5 * r2,
            inertia_transverse_kg_m2: casing * (0.5 * r2 + l2_12) + propellant * (0.25 * r2 + l2_12),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::MotorMassModel;

    #[test]
    fn a_thin_tube_and_a_solid_cylinder_add_up() {
        let model = MotorMassModel { casing_mass_kg: 2.0, radius_m: 0.05, length_m: 0.6 };
        let empty = model.properties(0.0);
        let tol = 1e-12;
        assert!((empty.inertia_axial_kg_m2 - 2.0 * 0.0025).abs() < tol);
        assert!((empty.inertia_transverse_kg_m2 - 2.0 * (0.00125 + 0.03)).abs() < tol);
        let full = model.properties(3.0);
        assert!((full.mass_kg - 5.0).abs() < tol);
        assert!((full.cg_from_forward_end_m - 0.3).abs() < tol);
        let propellant_axial = full.inertia_axial_kg_m2 - empty.inertia_axial_kg_m2;
        assert!((propellant_axial - 3.0 * 0.5 * 0.0025).abs() < tol);
        let propellant_transverse = full.inertia_transverse_kg_m2 - empty.inertia_transverse_kg_m2;
        assert!((propellant_transverse - 3.0 * (0.000625 + 0.03)).abs() < tol);
    }
}
