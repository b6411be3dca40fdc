//! One part's mass, centre and inertia, and how parts add up.

use serde::{Deserialize, Serialize};

use crate::aero::body::BodySection;

/// A mass with its centre along the body axis and its inertia about that centre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct MassElement {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Centre of mass aft of the nose tip, m.
    pub cg_m: f64,
    /// Inertia about the body axis, kg·m².
    pub inertia_axial_kg_m2: f64,
    /// Inertia about a transverse axis through the centre of mass, kg·m².
    pub inertia_transverse_kg_m2: f64,
}

impl MassElement {
    /// Nothing: the sum's starting point.
    pub const ZERO: MassElement =
        MassElement { mass_kg: 0.0, cg_m: 0.0, inertia_axial_kg_m2: 0.0, inertia_transverse_kg_m2: 0.0 };

    /// `n` of this element at one place (copies on one axis): mass and inertias `n` times, the
    /// centre where it was.
    pub fn times(self, n: f64) -> Self {
        Self {
            mass_kg: n * self.mass_kg,
            cg_m: self.cg_m,
            inertia_axial_kg_m2: n * self.inertia_axial_kg_m2,
            inertia_transverse_kg_m2: n * self.inertia_transverse_kg_m2,
        }
    }

    /// A point mass on the axis at `x_m`.
    pub fn point(mass_kg: f64, x_m: f64) -> Self {
        Self { mass_kg, cg_m: x_m, ..Self::ZERO }
    }

    /// A hollow (or, with `inner_radius_m` 0, solid) circular cylinder of uniform density
    /// starting at `x_fore_m`.
    pub fn annular_cylinder(
        x_fore_m: f64,
        length_m: f64,
        outer_radius_m: f64,
        inner_radius_m: f64,
        density_kg_m3: f64,
    ) -> Self {
        let ro2 = outer_radius_m * outer_radius_m;
        let ri2 = inner_radius_m * inner_radius_m;
        let mass_kg = density_kg_m3 * std::f64::consts::PI * (ro2 - ri2).max(0.0) * length_m;
        Self::annular_cylinder_of_mass(mass_kg, x_fore_m, length_m, outer_radius_m, inner_radius_m)
    }

    /// A hollow circular cylinder of a given mass.
    pub fn annular_cylinder_of_mass(
        mass_kg: f64,
        x_fore_m: f64,
        length_m: f64,
        outer_radius_m: f64,
        inner_radius_m: f64,
    ) -> Self {
        let r2_sum = outer_radius_m * outer_radius_m + inner_radius_m * inner_radius_m;
        Self {
            mass_kg,
            cg_m: x_fore_m + 0.5 * length_m,
            inertia_axial_kg_m2: 0.5 * mass_kg * r2_sum,
            inertia_transverse_kg_m2: mass_kg * (0.25 * r2_sum + length_m * length_m / 12.0),
        }
    }

    /// A solid of revolution between an outer and an inner radius (functions of the distance
    /// aft of `x_fore_m`), cut into `slices` annular slices.
    pub fn revolved(
        x_fore_m: f64,
        length_m: f64,
        slices: usize,
        density_kg_m3: f64,
        outer_radius_m: impl Fn(f64) -> f64,
        inner_radius_m: impl Fn(f64) -> f64,
    ) -> Self {
        let dx = length_m / slices as f64;
        let parts = (0..slices).map(|i| {
            let x = (i as f64 + 0.5) * dx;
            let ro = outer_radius_m(x).max(0.0);
            let ri = inner_radius_m(x).clamp(0.0, ro);
            Self::annular_cylinder(x_fore_m + i as f64 * dx, dx, ro, ri, density_kg_m3)
        });
        Self::sum(parts)
    }

    /// A nose, shoulder or transition: its outline revolved and cut into `slices` slices,
    /// hollow with a wall of `wall_m` measured normal to the surface (the slope by central
    /// differences), or solid for `None`. It sits where the section's `x_fore_m` says.
    pub fn body_section(section: &BodySection, wall_m: Option<f64>, density_kg_m3: f64, slices: usize) -> Self {
        let h = section.length_m * 1e-4;
        let outer = |x: f64| section.radius_at(x);
        let inner = |x: f64| match wall_m {
            None => 0.0,
            Some(w) => {
                let slope = (section.radius_at((x + h).min(section.length_m)) - section.radius_at((x - h).max(0.0)))
                    / (2.0 * h);
                (section.radius_at(x) - w * (1.0 + slope * slope).sqrt()).max(0.0)
            }
        };
        Self::revolved(section.x_fore_m, section.length_m, slices, density_kg_m3, outer, inner)
    }

    /// The sum of several elements about their common centre (parallel-axis theorem).
    pub fn sum(elements: impl IntoIterator<Item = MassElement>) -> Self {
        let mut sum = MassSum::default();
        for e in elements {
            sum.add(e);
        }
        sum.total()
    }

    /// The same distribution scaled to `mass_kg` (inertias scale with it).
    pub fn with_mass(self, mass_kg: f64) -> Self {
        if self.mass_kg <= 0.0 {
            return Self { mass_kg, ..self };
        }
        let ratio = mass_kg / self.mass_kg;
        Self {
            mass_kg,
            cg_m: self.cg_m,
            inertia_axial_kg_m2: self.inertia_axial_kg_m2 * ratio,
            inertia_transverse_kg_m2: self.inertia_transverse_kg_m2 * ratio,
        }
    }

    /// The same distribution moved so its centre is at `cg_m` (the inertia about the centre
    /// is kept).
    pub fn with_cg(self, cg_m: f64) -> Self {
        Self { cg_m, ..self }
    }

    /// The inertia about a transverse axis through `x_m`.
    pub fn transverse_about(&self, x_m: f64) -> f64 {
        let d = self.cg_m - x_m;
        self.inertia_transverse_kg_m2 + self.mass_kg * d * d
    }
}

/// [`MassElement::sum`] taken one element at a time, for parts whose elements are made as they
/// are added (a repeat's instances): the same numbers, bit for bit, as summing them all at once.
#[derive(Debug, Clone, Copy, Default)]
pub struct MassSum {
    mass_kg: f64,
    moment_kg_m: f64,
    axial_kg_m2: f64,
    /// Σ (I_c + m x²), shifted to the common centre by [`MassSum::total`].
    transverse_about_tip_kg_m2: f64,
}

impl MassSum {
    /// Adds one element.
    pub fn add(&mut self, e: MassElement) {
        self.mass_kg += e.mass_kg;
        self.moment_kg_m += e.mass_kg * e.cg_m;
        self.axial_kg_m2 += e.inertia_axial_kg_m2;
        self.transverse_about_tip_kg_m2 += e.inertia_transverse_kg_m2 + e.mass_kg * e.cg_m * e.cg_m;
    }

    /// What has been added, about its common centre; [`MassElement::ZERO`] when it weighs nothing.
    pub fn total(&self) -> MassElement {
        let mass = self.mass_kg;
        if mass <= 0.0 {
            return MassElement::ZERO;
        }
        let cg = self.moment_kg_m / mass;
        MassElement {
            mass_kg: mass,
            cg_m: cg,
            inertia_axial_kg_m2: self.axial_kg_m2,
            inertia_transverse_kg_m2: (self.transverse_about_tip_kg_m2 - mass * cg * cg).max(0.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::MassElement;

    #[test]
    fn slices_of_a_cylinder_add_up_to_the_cylinder() {
        let whole = MassElement::annular_cylinder(0.2, 0.5, 0.05, 0.045, 1200.0);
        let sliced = MassElement::revolved(0.2, 0.5, 400, 1200.0, |_| 0.05, |_| 0.045);
        let tol = 1e-9;
        assert!((whole.mass_kg - sliced.mass_kg).abs() < tol);
        assert!((whole.cg_m - sliced.cg_m).abs() < tol);
        assert!((whole.inertia_axial_kg_m2 - sliced.inertia_axial_kg_m2).abs() < tol);
        // Thin slices lose their own L²/12, which the parallel-axis sum restores exactly.
        assert!((whole.inertia_transverse_kg_m2 - sliced.inertia_transverse_kg_m2).abs() < 1e-9);
    }

    #[test]
    fn two_points_have_the_dumbbell_inertia() {
        let sum = MassElement::sum([MassElement::point(1.0, 0.0), MassElement::point(3.0, 2.0)]);
        assert_eq!(sum.mass_kg, 4.0);
        assert!((sum.cg_m - 1.5).abs() < 1e-12);
        // 1·1.5² + 3·0.5² = 3.0
        assert!((sum.inertia_transverse_kg_m2 - 3.0).abs() < 1e-12);
    }

    #[test]
    fn a_solid_cone_has_the_textbook_inertia() {
        // Solid cone, tip forward: m = ρπR²L/3, centre 3L/4 from the tip, I_axial = 3mR²/10.
        let (l, r, rho) = (0.3, 0.05, 1000.0);
        let cone = MassElement::revolved(0.0, l, 2000, rho, |x| r * x / l, |_| 0.0);
        let m = rho * std::f64::consts::PI * r * r * l / 3.0;
        assert!((cone.mass_kg - m).abs() / m < 1e-5);
        assert!((cone.cg_m - 0.75 * l).abs() < 1e-5);
        assert!((cone.inertia_axial_kg_m2 - 0.3 * m * r * r).abs() / (0.3 * m * r * r) < 1e-5);
        // About the centre, transverse: 3m(R²/4 + L²)/20 − m(L/4)²... = 3m/20 (R² + L²/4).
        let expected = 3.0 * m / 20.0 * (r * r + l * l / 4.0);
        assert!((cone.inertia_transverse_kg_m2 - expected).abs() / expected < 1e-5);
    }
}
