//! A fin set's normal force, centre of pressure and roll coefficients against Mach number.

use std::f64::consts::PI;

use super::beta;
use super::fin_geometry::FinGeometry;

/// Ratio of specific heats of air, for Busemann's coefficients.
const GAMMA_AIR: f64 = 1.4;
/// The subsonic formula's upper Mach bound and the supersonic theory's lower one
/// (OpenRocket's `FinSetCalc`, Physics reference §4.3).
const SUBSONIC_END: f64 = 0.9;
const SUPERSONIC_START: f64 = 1.5;
/// Where the fin's centre of pressure leaves the quarter chord, and where the supersonic
/// formula takes over (Physics reference §4.3).
const CP_QUARTER_CHORD_END: f64 = 0.5;
const CP_SUPERSONIC_START: f64 = 2.0;

/// A fin set placed on the body.
#[derive(Debug, Clone, PartialEq)]
pub struct FinSetAero {
    /// One fin's outline integrals.
    pub geometry: FinGeometry,
    /// How many fins.
    pub count: u32,
    /// The body's radius at the fins' root, m.
    pub body_radius_m: f64,
    /// The root's leading edge aft of the nose tip, m.
    pub x_root_le_m: f64,
    /// Cant angle, rad.
    pub cant_rad: f64,
    /// The fin section's incompressible 2-D lift-curve slope, per rad (2π, thin-airfoil theory,
    /// unless a measured airfoil's is given).
    pub lift_slope_2d_per_rad: f64,
    /// Σ cᵢξᵢ²Δξᵢ = ∫c(y)(r + y)² dy, m⁴, integrated once for the roll damping.
    pub roll_damping_sum_m4: f64,
    /// The geometry's mid-chord sweep Γ_c when made and cos Γ_c, worked out once: Diederich's
    /// slope needs it at every evaluation of the flight.
    cos_midchord_sweep: (f64, f64),
}

impl FinSetAero {
    /// A fin set from its outline and placement; integrates its roll-damping sum once.
    pub fn new(
        geometry: FinGeometry,
        count: u32,
        body_radius_m: f64,
        x_root_le_m: f64,
        cant_rad: f64,
        lift_slope_2d_per_rad: f64,
    ) -> Self {
        let roll_damping_sum_m4 = geometry.roll_damping_sum_m4(body_radius_m);
        let cos_midchord_sweep = (geometry.midchord_sweep_rad, geometry.midchord_sweep_rad.cos());
        Self {
            geometry,
            count,
            body_radius_m,
            x_root_le_m,
            cant_rad,
            lift_slope_2d_per_rad,
            roll_damping_sum_m4,
            cos_midchord_sweep,
        }
    }

    /// One fin's normal-force slope on the reference area, per rad, at `mach` and (above the
    /// subsonic range) angle of attack `alpha_rad`.
    ///
    /// - M ≤ 0.9: Diederich's semi-empirical formula as Barrowman uses it (Physics reference §4.2,
    ///   Niskanen eq. 3.40): with `a = a₀/β` the compressible 2-D slope and `F = 2π·AR/(a cos Γ_c)`,
    ///   `C_Nα,1 = a F (A_fin/A_ref) cos Γ_c / (2 + √(F² + 4))`; for `a₀ = 2π` this is
    ///   `2π (s²/A_ref) / (1 + √(1 + (β s²/(A_fin cos Γ_c))²))`.
    /// - M ≥ 1.5: Busemann's third-order supersonic theory (Physics reference §4.3):
    ///   `(A_fin/A_ref)(K₁ + K₂α + K₃α²)`.
    /// - between: a cubic matching both formulas' values and slopes at the ends (hpr's own
    ///   bridge; OpenRocket uses a polynomial with the same end conditions). Unvalidated.
    pub fn cn_alpha_single_per_rad(&self, mach: f64, alpha_rad: f64, reference_area_m2: f64) -> f64 {
        if mach <= SUBSONIC_END {
            self.diederich(mach, reference_area_m2)
        } else if mach >= SUPERSONIC_START {
            self.busemann(mach, alpha_rad, reference_area_m2)
        } else {
            let h = 1e-4;
            let (m0, m1) = (SUBSONIC_END, SUPERSONIC_START);
            let (y0, y1) = (self.diederich(m0, reference_area_m2), self.busemann(m1, alpha_rad, reference_area_m2));
            let d0 = (y0 - self.diederich(m0 - h, reference_area_m2)) / h;
            let d1 = (self.busemann(m1 + h, alpha_rad, reference_area_m2) - y1) / h;
            hermite(mach, m0, m1, y0, y1, d0, d1)
        }
    }

    fn diederich(&self, mach: f64, reference_area_m2: f64) -> f64 {
        let g = &self.geometry;
        // The geometry's fields are public: a sweep changed after `new` is still honoured.
        let cos_gamma = if g.midchord_sweep_rad == self.cos_midchord_sweep.0 {
            self.cos_midchord_sweep.1
        } else {
            g.midchord_sweep_rad.cos()
        };
        let slope_2d = self.lift_slope_2d_per_rad / beta(mach);
        let f = 2.0 * PI * g.aspect_ratio() / (slope_2d * cos_gamma);
        slope_2d * f * (g.area_m2 / reference_area_m2) * cos_gamma / (2.0 + (f * f + 4.0).sqrt())
    }

    fn busemann(&self, mach: f64, alpha_rad: f64, reference_area_m2: f64) -> f64 {
        let b = (mach * mach - 1.0).sqrt();
        let m2 = mach * mach;
        let k1 = 2.0 / b;
        let k2 = ((GAMMA_AIR + 1.0) * m2 * m2 - 4.0 * b * b) / (4.0 * b.powi(4));
        let k3 = ((GAMMA_AIR + 1.0) * m2.powi(4)
            + (2.0 * GAMMA_AIR * GAMMA_AIR - 7.0 * GAMMA_AIR - 5.0) * m2.powi(3)
            + 10.0 * (GAMMA_AIR + 1.0) * m2 * m2
            + 8.0)
            / (6.0 * b.powi(7));
        let a = alpha_rad.abs();
        self.geometry.area_m2 / reference_area_m2 * (k1 + k2 * a + k3 * a * a)
    }

    /// The factor from one fin to the set: N/2 (the mean of Σ sin² over roll angles, exact for
    /// three or more evenly spaced fins) times the fin-fin interference factor for 5 to 8 and
    /// more fins (Physics reference §4.2).
    pub fn count_factor(&self) -> f64 {
        let n = self.count;
        let interference = match n {
            0..=4 => 1.0,
            5 => 0.948,
            6 => 0.913,
            7 => 0.854,
            8 => 0.810,
            _ => 0.750,
        };
        0.5 * f64::from(n) * interference
    }

    /// Body interference K_T(B) = 1 + r_t/(s + r_t) (Physics reference §4.2).
    pub fn body_interference(&self) -> f64 {
        1.0 + self.body_radius_m / (self.geometry.span_m + self.body_radius_m)
    }

    /// The set's normal-force slope with body interference, per rad.
    pub fn cn_alpha_per_rad(&self, mach: f64, alpha_rad: f64, reference_area_m2: f64) -> f64 {
        self.cn_alpha_single_per_rad(mach, alpha_rad, reference_area_m2)
            * self.count_factor()
            * self.body_interference()
    }

    /// The centre of pressure aft of the nose tip, m: the MAC's quarter point below Mach 0.5,
    /// `x/c̄ = (AR β − 0.67)/(2 AR β − 1)` from Mach 2 (Physics reference §4.3), a cubic between that
    /// matches value and slope at both ends (hpr's own bridge; unvalidated).
    pub fn cp_m(&self, mach: f64) -> f64 {
        let g = &self.geometry;
        let fraction = if mach <= CP_QUARTER_CHORD_END {
            0.25
        } else {
            let supersonic = |m: f64| {
                let ar_beta = g.aspect_ratio() * (m * m - 1.0).sqrt();
                (ar_beta - 0.67) / (2.0 * ar_beta - 1.0)
            };
            if mach >= CP_SUPERSONIC_START {
                supersonic(mach)
            } else {
                let h = 1e-4;
                let y1 = supersonic(CP_SUPERSONIC_START);
                let d1 = (supersonic(CP_SUPERSONIC_START + h) - y1) / h;
                hermite(mach, CP_QUARTER_CHORD_END, CP_SUPERSONIC_START, 0.25, y1, 0.0, d1)
            }
        };
        self.x_root_le_m + g.mac_leading_edge_m + fraction * g.mac_length_m
    }

    /// Roll-forcing coefficient per radian of cant, C_lf,δ = N (ȳ_MAC + r_t) C_Nα,1 / d
    /// (Niskanen eq. 3.66 with the body radius added as its derivation gives, Physics reference §4.6).
    pub fn roll_forcing_per_rad(&self, mach: f64, reference_area_m2: f64, reference_diameter_m: f64) -> f64 {
        let single = self.cn_alpha_single_per_rad(mach, 0.0, reference_area_m2);
        f64::from(self.count) * (self.geometry.mac_span_position_m + self.body_radius_m) * single / reference_diameter_m
    }

    /// Roll-damping coefficient per unit of ω·d/(2v) (negative), from Niskanen's subsonic
    /// C_ld = N C_Nα0 ω/(A_ref d v) Σ cᵢξᵢ²Δξᵢ with C_Nα0 = a₀/β (eqs. 3.68-3.69, Physics reference
    /// §3.3): C_lp = −2 N C_Nα0 Σ/(A_ref d²), Σ = ∫c(y)(r_t + y)² dy.
    pub fn roll_damping(&self, mach: f64, reference_area_m2: f64, reference_diameter_m: f64) -> f64 {
        let slope = self.lift_slope_2d_per_rad / beta(mach);
        let sum = self.roll_damping_sum_m4;
        -2.0 * f64::from(self.count) * slope * sum / (reference_area_m2 * reference_diameter_m * reference_diameter_m)
    }
}

/// The cubic through (x0, y0) and (x1, y1) with slopes d0 and d1 there, at x.
pub(crate) fn hermite(x: f64, x0: f64, x1: f64, y0: f64, y1: f64, d0: f64, d1: f64) -> f64 {
    let h = x1 - x0;
    let t = (x - x0) / h;
    let (t2, t3) = (t * t, t * t * t);
    (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * h * d0 + (-2.0 * t3 + 3.0 * t2) * y1 + (t3 - t2) * h * d1
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rocket::component::Planform;

    const A_REF: f64 = 7.8539816e-3;

    fn worked_example() -> FinSetAero {
        let planform = Planform::Trapezoidal { root_chord_m: 0.2, tip_chord_m: 0.1, span_m: 0.1, sweep_m: 0.1 };
        FinSetAero::new(FinGeometry::new(&planform).unwrap(), 4, 0.05, 1.3, 0.0, 2.0 * PI)
    }

    #[test]
    fn the_worked_example_fins_have_the_sheets_slopes() {
        let fins = worked_example();
        assert!((fins.body_interference() - 1.333333333).abs() < 1e-8);
        for (mach, single, set) in
            [(0.0, 3.55996, 9.49321), (0.3, 3.59226, 9.57936), (0.5, 3.65257, 9.74019), (0.7, 3.75086, 10.00230)]
        {
            assert!((fins.cn_alpha_single_per_rad(mach, 0.0, A_REF) - single).abs() < 1e-4, "M {mach}");
            assert!((fins.cn_alpha_per_rad(mach, 0.0, A_REF) - set).abs() < 1e-4, "M {mach}");
        }
        assert!((fins.cp_m(0.3) - 1.383333).abs() < 1e-6);
    }

    #[test]
    fn the_slope_is_continuous_through_the_transonic_bridge() {
        let fins = worked_example();
        let below = fins.cn_alpha_single_per_rad(0.9, 0.0, A_REF);
        let just_above = fins.cn_alpha_single_per_rad(0.9 + 1e-7, 0.0, A_REF);
        assert!((below - just_above).abs() < 1e-4);
        let at = fins.cn_alpha_single_per_rad(1.5, 0.0, A_REF);
        let before = fins.cn_alpha_single_per_rad(1.5 - 1e-7, 0.0, A_REF);
        assert!((at - before).abs() < 1e-4);
        // Busemann K₁ at Mach 2: (A/A_ref)·2/√3.
        let m2 = fins.cn_alpha_single_per_rad(2.0, 0.0, A_REF);
        assert!((m2 - 0.015 / A_REF * 1.15470).abs() < 1e-4);
    }

    #[test]
    fn the_centre_of_pressure_moves_aft_with_mach_as_the_sheet_says() {
        let fins = worked_example();
        let g = &fins.geometry;
        let quarter = fins.x_root_le_m + g.mac_leading_edge_m + 0.25 * g.mac_length_m;
        assert_eq!(fins.cp_m(0.0), quarter);
        assert_eq!(fins.cp_m(0.5), quarter);
        // From Mach 2: x/c̄ = (AR β − 0.67)/(2 AR β − 1), Physics reference §4.3.
        let ar_beta = g.aspect_ratio() * 3f64.sqrt();
        let fraction = (ar_beta - 0.67) / (2.0 * ar_beta - 1.0);
        assert!((fins.cp_m(2.0) - (fins.x_root_le_m + g.mac_leading_edge_m + fraction * g.mac_length_m)).abs() < 1e-12);
        // Between, it moves monotonically aft and meets both ends.
        let (a, b, c) = (fins.cp_m(0.8), fins.cp_m(1.2), fins.cp_m(1.9999999));
        assert!(quarter < a && a < b && b < c && (c - fins.cp_m(2.0)).abs() < 1e-6);
    }

    #[test]
    fn the_roll_coefficients_give_the_sheets_steady_roll() {
        // Physics reference §4.6: C_lf,δ = 13.44872 per rad at M ≈ 0; steady roll at 100 m/s and 1° of
        // cant 5.030 rad/s, where forcing equals damping: ω = 2v C_lf δ / (−C_lp d).
        let fins = worked_example();
        let forcing = fins.roll_forcing_per_rad(0.0, A_REF, 0.1);
        assert!((forcing - 13.44872).abs() < 1e-3);
        let damping = fins.roll_damping(0.0, A_REF, 0.1);
        let omega = 2.0 * 100.0 * forcing * 1f64.to_radians() / (-damping * 0.1);
        assert!((omega - 5.030).abs() < 1e-3, "{omega}");
    }
}
