//! The damping a body's own cross-flow drag gives its pitch and yaw.
//!
//! A body turning at a transverse rate ω about its centre of mass meets the air sideways at
//! ω·|x − x_cg| at each station x. Each slice of it drags as a cylinder in cross-flow (Hoerner,
//! *Fluid-Dynamic Drag*, 1965, ch. 3, "cross-flow"): ½ ρ (ω r)² C_dc d(x) dx with C_dc ≈ 1.1
//! for a circular cylinder below the critical Reynolds number, and its moment about the centre
//! of mass opposes the turn:
//!
//!   M = −½ ρ C_dc |ω| ω ∫ d(x) |x − x_cg|³ dx.
//!
//! For a tube of diameter d and ends a and b from the centre of mass this is the 0.275 d (a⁴ + b⁴)
//! (ω/v)² of Niskanen's thesis §3.2.3 (0.275 = C_dc/4) on the dynamic pressure and the
//! reference area and diameter, without the factor of 3 OpenRocket's code puts on it
//! ([`super::damping`]). The lifting parts' own damping (ω × r at each centre of pressure)
//! already holds the linear part; this is the quadratic one, which is what stops a short body
//! with small fins from turning over fast (a dropped booster). Its rate against the flow speed
//! is unbounded in principle; it is only a fair model where the turn's cross-flow is well below
//! the speed of sound and the body is slender.

use hpr_api::Vector3;

use super::body::BodySection;

/// A circular cylinder's cross-flow drag coefficient below the critical Reynolds number
/// (Hoerner 1965, ch. 3).
pub const CROSS_FLOW_DRAG_COEFFICIENT: f64 = 1.1;

/// Slices each body part is cut into for the integral: each slice's diameter is its middle's,
/// and the cubic lever is integrated exactly over it (exact for tubes).
const SLICES_PER_PART: usize = 8;

/// A body's outline as slices: each one's forward and aft end aft of the nose tip, m, and its
/// diameter (times the copies of a part beside the stack), m.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CrossFlowDamping {
    slices: Vec<(f64, f64, f64)>,
}

/// ∫₀ᵘ |s|³ ds with the sign of u.
fn quartic(u: f64) -> f64 {
    u.signum() * u.powi(4) / 4.0
}

impl CrossFlowDamping {
    /// The outline of `sections`, each with how many copies of it fly.
    pub fn new<'a>(sections: impl IntoIterator<Item = (&'a BodySection, f64)>) -> Self {
        let mut slices = Vec::new();
        for (section, copies) in sections {
            let dx = section.length_m / SLICES_PER_PART as f64;
            for k in 0..SLICES_PER_PART {
                let fore = k as f64 * dx;
                let diameter = copies * 2.0 * section.radius_at(fore + 0.5 * dx);
                slices.push((section.x_fore_m + fore, section.x_fore_m + fore + dx, diameter));
            }
        }
        Self { slices }
    }

    /// ∫ d(x) |x − cg|³ dx over the outline, m⁵.
    pub fn lever_integral_m5(&self, cg_m: f64) -> f64 {
        self.slices.iter().map(|(fore, aft, d)| d * (quartic(aft - cg_m) - quartic(fore - cg_m))).sum()
    }

    /// The moment about the centre of mass (body axes, the third forward) of a body turning at
    /// `omega` (body axes, rad/s) in air of `density_kg_m3`, N·m. Its roll part is zero.
    pub fn moment(&self, density_kg_m3: f64, omega: &Vector3, cg_m: f64) -> Vector3 {
        let transverse = Vector3::new(omega.x, omega.y, 0.0);
        let rate = transverse.norm();
        if rate == 0.0 || self.slices.is_empty() {
            return Vector3::zeros();
        }
        -0.5 * density_kg_m3 * CROSS_FLOW_DRAG_COEFFICIENT * self.lever_integral_m5(cg_m) * rate * transverse
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tube(x_fore_m: f64, length_m: f64, radius_m: f64) -> BodySection {
        BodySection { x_fore_m, length_m, r_fore_m: radius_m, r_aft_m: radius_m, profile: None }
    }

    #[test]
    fn a_tube_damps_as_a_cylinder_in_cross_flow_about_its_centre() {
        // A 1 m tube of 0.1 m diameter turning about its middle: ∫ d |x|³ dx = 2 d (0.5)⁴ / 4.
        let damping = CrossFlowDamping::new([(&tube(0.0, 1.0, 0.05), 1.0)]);
        let exact = 2.0 * 0.1 * 0.5f64.powi(4) / 4.0;
        let got = damping.lever_integral_m5(0.5);
        assert!((got - exact).abs() < 1e-12 * exact, "{got} vs {exact}");
        // Niskanen's 0.275 d (a⁴ + b⁴) is C_dc times the integral.
        let niskanen = 0.275 * 0.1 * (2.0 * 0.5f64.powi(4));
        assert!((CROSS_FLOW_DRAG_COEFFICIENT * exact - niskanen).abs() < 1e-12);
        let moment = damping.moment(1.2, &Vector3::new(2.0, 0.0, 5.0), 0.5);
        let expected = -0.5 * 1.2 * CROSS_FLOW_DRAG_COEFFICIENT * got * 2.0 * 2.0;
        assert!((moment.x - expected).abs() < 1e-12 * expected.abs());
        assert_eq!((moment.y, moment.z), (0.0, 0.0));
    }

    #[test]
    fn the_damping_opposes_the_turn_grows_as_its_square_and_with_the_lever() {
        let damping = CrossFlowDamping::new([(&tube(0.0, 0.6, 0.02), 1.0), (&tube(0.6, 0.4, 0.03), 2.0)]);
        let slow = damping.moment(1.0, &Vector3::new(0.0, 1.0, 0.0), 0.4);
        let fast = damping.moment(1.0, &Vector3::new(0.0, -3.0, 0.0), 0.4);
        assert!(slow.y < 0.0 && fast.y > 0.0);
        assert!((fast.y / slow.y + 9.0).abs() < 1e-12);
        assert!(damping.lever_integral_m5(0.0) > damping.lever_integral_m5(0.4));
        assert_eq!(damping.moment(1.0, &Vector3::new(0.0, 0.0, 7.0), 0.4), Vector3::zeros());
    }
}
