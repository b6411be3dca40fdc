//! A set of tube fins: short open tubes round the body, their axes along the rocket's, each a
//! ring wing. hpr's own model, derived in the book's Tube fins chapter (`docs/src/tube-fins.md`):
//!
//! - **Long tubes, slender-body theory** (Munk 1924, NACA Report 184; the ring wing in Ashley and
//!   Landahl, *Aerodynamics of Wings and Bodies*, 1965, ch. 6): the normal force of a slender
//!   body is the rate at which its cross-section's apparent mass grows along it. A thin circular
//!   contour of radius r carries the fluid inside it with it and pushes aside as much outside,
//!   2ρπr² a unit length, twice a solid circle's; so a tube gains C_Nα·A = 4πr² at its leading
//!   edge and, its trailing edge sharp, keeps it (a wing's wake keeps its lift).
//! - **Short tubes, strip theory**: each strip of the wall at angle φ round the tube sees the
//!   cross flow's component α·cos φ and lifts along the same direction with a section slope of
//!   2π (thin-airfoil theory, Prandtl–Glauert's 1/β for compressibility); over the circumference
//!   that is C_Nα·A = 2π·πr·c/β.
//! - Between the two, Helmbold's low-aspect-ratio blend (Helmbold 1942, the form planar wings
//!   use, C_Lα/C_Lα,2D = 2x/(1 + √(1 + 4x²)) with x the slender value over the strip value),
//!   which tends to each limit at its end.
//! - The centre of pressure at the quarter chord (thin-airfoil theory).
//!
//! The tubes are summed as if each flew alone: the tubes and the body they touch shield each
//! other in the cross flow, which the sum leaves out. Their drag is the fin build-up's
//! (Physics reference §5): skin friction inside and out, the wall's leading edge as a square
//! edge's stagnation and its trailing edge as a base.

use std::f64::consts::PI;

use super::beta;

/// A tube fin set placed on the body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TubeFinAero {
    /// How many tubes.
    pub count: u32,
    /// Each tube's outer radius, m.
    pub outer_radius_m: f64,
    /// Each tube's length (its chord), m.
    pub length_m: f64,
    /// The tubes' leading edge aft of the nose tip, m.
    pub x_fore_m: f64,
}

impl TubeFinAero {
    /// The set's normal-force slope on `reference_area_m2`, per rad, at `mach` (the strip
    /// limit's Prandtl–Glauert factor held above Mach 0.9, where the subsonic theory ends).
    pub fn cn_alpha_per_rad(&self, mach: f64, reference_area_m2: f64) -> f64 {
        let r = self.outer_radius_m;
        let slender_m2 = 4.0 * PI * r * r;
        let strip_m2 = 2.0 * PI * PI * r * self.length_m / beta(mach.min(0.9));
        let x = slender_m2 / strip_m2;
        let one_m2 = strip_m2 * 2.0 * x / (1.0 + (1.0 + 4.0 * x * x).sqrt());
        f64::from(self.count) * one_m2 / reference_area_m2
    }

    /// The set's centre of pressure aft of the nose tip, m: the quarter chord.
    pub fn cp_m(&self) -> f64 {
        self.x_fore_m + 0.25 * self.length_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tube(length_m: f64) -> TubeFinAero {
        TubeFinAero { count: 1, outer_radius_m: 0.01, length_m, x_fore_m: 0.0 }
    }

    #[test]
    fn a_long_tube_lifts_as_slender_body_theory_says_and_a_short_one_as_its_strips() {
        let area = PI * 0.01 * 0.01;
        // Slender: 4πr² on πr² is 4 per rad, reached as the tube grows long.
        let long = tube(10.0).cn_alpha_per_rad(0.0, area);
        assert!((long - 4.0).abs() < 0.01, "{long}");
        // Short: 2π²rc, the strips' lift, reached as the tube grows short.
        let c = 1e-4;
        let short = tube(c).cn_alpha_per_rad(0.0, area);
        let strips = 2.0 * PI * PI * 0.01 * c / area;
        assert!((short / strips - 1.0).abs() < 0.01, "{short} vs {strips}");
        // Between them it grows with the length, never past either limit.
        let mid = tube(0.05).cn_alpha_per_rad(0.0, area);
        assert!(mid < 4.0 && mid < 2.0 * PI * PI * 0.01 * 0.05 / area && mid > tube(0.02).cn_alpha_per_rad(0.0, area));
        // Six tubes lift six times one; the centre of pressure is the quarter chord.
        let six = TubeFinAero { count: 6, ..tube(0.05) };
        assert!((six.cn_alpha_per_rad(0.0, area) - 6.0 * mid).abs() < 1e-12);
        assert!((TubeFinAero { x_fore_m: 0.3, ..tube(0.08) }.cp_m() - 0.32).abs() < 1e-15);
    }
}
