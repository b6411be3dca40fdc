//! The body's parts (nose, tubes, transitions) as solids of revolution: their outline, the
//! integrals over it, and Barrowman's normal force and centre of pressure with OpenRocket's body
//! lift.

use crate::rocket::shape::Profile;

/// Intervals of the Simpson's-rule integrals along a part.
const INTERVALS: usize = 512;

/// Galejs's body-lift constant K = 1.1 (OpenRocket technical documentation §3.2.1, Physics reference
/// §4.4).
pub const BODY_LIFT_K: f64 = 1.1;

/// One body part placed on the axis.
#[derive(Debug, Clone, PartialEq)]
pub struct BodySection {
    /// Its forward end, aft of the nose tip, m.
    pub x_fore_m: f64,
    /// Length, m.
    pub length_m: f64,
    /// Radius at the forward end, m (0 for a pointed nose).
    pub r_fore_m: f64,
    /// Radius at the aft end, m.
    pub r_aft_m: f64,
    /// The curve between the ends; `None` for a straight tube.
    pub profile: Option<Profile>,
}

/// Integrals over a body part's outline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyIntegrals {
    /// Volume inside the outline, m³.
    pub volume_m3: f64,
    /// Planform (side-view) area ∫2r dx, m².
    pub plan_area_m2: f64,
    /// The planform's centroid, aft of the nose tip, m.
    pub plan_centroid_m: f64,
    /// Wetted area ∫2πr√(1 + r′²) dx, m².
    pub wetted_area_m2: f64,
}

impl BodySection {
    /// The radius at `x_local_m` aft of the part's forward end.
    pub fn radius_at(&self, x_local_m: f64) -> f64 {
        let Some(profile) = self.profile else { return self.r_fore_m };
        let xi = (x_local_m / self.length_m).clamp(0.0, 1.0);
        let (small, large) = (self.r_fore_m.min(self.r_aft_m), self.r_fore_m.max(self.r_aft_m));
        let rise = large - small;
        if rise <= 0.0 {
            return large;
        }
        // The profile runs from the small end to the large one.
        let from_small = if self.r_aft_m >= self.r_fore_m { xi } else { 1.0 - xi };
        small + rise * profile.radius_fraction(from_small, self.length_m / rise)
    }

    /// Volume, planform and wetted area by Simpson's rule.
    pub fn integrals(&self) -> BodyIntegrals {
        let n = INTERVALS;
        let h = self.length_m / n as f64;
        let r: Vec<f64> = (0..=n).map(|i| self.radius_at(i as f64 * h)).collect();
        let weight = |i: usize| {
            if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            }
        };
        let (mut volume, mut plan, mut plan_moment) = (0.0, 0.0, 0.0);
        for (i, ri) in r.iter().enumerate() {
            let w = weight(i) * h / 3.0;
            let x = i as f64 * h;
            volume += w * std::f64::consts::PI * ri * ri;
            plan += w * 2.0 * ri;
            plan_moment += w * 2.0 * ri * (self.x_fore_m + x);
        }
        // The wetted area from the slant length of each interval (exact for a cone, and free of
        // the infinite slope at a rounded tip).
        let wetted: f64 =
            r.windows(2).map(|w| std::f64::consts::PI * (w[0] + w[1]) * (h * h + (w[1] - w[0]).powi(2)).sqrt()).sum();
        BodyIntegrals {
            volume_m3: volume,
            plan_area_m2: plan,
            plan_centroid_m: if plan > 0.0 { plan_moment / plan } else { self.x_fore_m + 0.5 * self.length_m },
            wetted_area_m2: wetted,
        }
    }

    /// Barrowman's normal-force slope at small angles, C_Nα = 2(A_aft − A_fore)/A_ref, per rad
    /// (Physics reference §4.1; Mach-independent, as OpenRocket and RocketPy take it).
    pub fn cn_alpha_per_rad(&self, reference_area_m2: f64) -> f64 {
        let pi = std::f64::consts::PI;
        2.0 * pi * (self.r_aft_m.powi(2) - self.r_fore_m.powi(2)) / reference_area_m2
    }

    /// Barrowman's centre of pressure, x = (L·A_aft − V)/(A_aft − A_fore) aft of the part's
    /// front, returned aft of the nose tip, m; the middle for a part whose ends are equal.
    pub fn cp_m(&self, volume_m3: f64) -> f64 {
        let pi = std::f64::consts::PI;
        let (a_fore, a_aft) = (pi * self.r_fore_m.powi(2), pi * self.r_aft_m.powi(2));
        if (a_aft - a_fore).abs() < 1e-15 {
            return self.x_fore_m + 0.5 * self.length_m;
        }
        self.x_fore_m + (self.length_m * a_aft - volume_m3) / (a_aft - a_fore)
    }

    /// Barrowman's slope and centre of pressure (per rad, m aft of the nose tip) of a part that
    /// begins the body with a flat front, as a stage flown alone after it dropped away begins
    /// with its open tube: the front face is the limit of a nose of no length, so the area
    /// grows from zero there, C_Nα = 2A_aft/A_ref, and the centre of pressure is the part's
    /// formula with A_fore = 0, x = (L·A_aft − V)/A_aft (the front face itself for a tube).
    /// Slender-body theory puts a normal force wherever the area grows (Physics reference §4.1).
    pub fn blunt_front_lift(&self, volume_m3: f64, reference_area_m2: f64) -> (f64, f64) {
        let a_aft = std::f64::consts::PI * self.r_aft_m.powi(2);
        if a_aft <= 0.0 {
            return (0.0, self.x_fore_m);
        }
        (2.0 * a_aft / reference_area_m2, self.x_fore_m + (self.length_m * a_aft - volume_m3) / a_aft)
    }

    /// The slope of the outline where the part meets the next one aft (rad, positive when it
    /// widens aft), from the last interval.
    pub fn aft_slope_rad(&self) -> f64 {
        let h = self.length_m / INTERVALS as f64;
        ((self.radius_at(self.length_m) - self.radius_at(self.length_m - h)) / h).atan()
    }
}

/// The body-lift normal-force slope of a part at angle of attack `alpha_rad`: Galejs's
/// C_N = K (A_plan/A_ref) sin²α as C_N/α, acting at the planform centroid (OpenRocket
/// technical documentation §3.2.1, Physics reference §4.4). Zero at α = 0.
///
/// Below Mach 0.05 and above 45° (a rocket nearly at rest, or tumbling slowly) OpenRocket fades
/// it by (M/0.05)², so a rocket leaving the pad sideways in a wind is not thrown by it
/// (Physics reference §4.4); so does hpr.
pub fn body_lift_cn_alpha(plan_area_m2: f64, reference_area_m2: f64, alpha_rad: f64, mach: f64) -> f64 {
    body_lift_cn_alpha_given_sin(plan_area_m2, reference_area_m2, alpha_rad, alpha_rad.abs().sin(), mach)
}

/// [`body_lift_cn_alpha`] with sin|α| given, for a caller that asks it of every body part and
/// works the sine out once; the same number bit for bit.
pub fn body_lift_cn_alpha_given_sin(
    plan_area_m2: f64,
    reference_area_m2: f64,
    alpha_rad: f64,
    sin_abs_alpha: f64,
    mach: f64,
) -> f64 {
    let alpha = alpha_rad.abs();
    if alpha < 1e-9 {
        return 0.0;
    }
    let fade = if mach < 0.05 && alpha > std::f64::consts::FRAC_PI_4 { (mach / 0.05).powi(2) } else { 1.0 };
    fade * BODY_LIFT_K * plan_area_m2 / reference_area_m2 * sin_abs_alpha.powi(2) / alpha
}

/// sin α/α, the factor on the potential-flow normal force at angle of attack (→ 1 at 0).
pub fn sin_alpha_over_alpha(alpha_rad: f64) -> f64 {
    sin_alpha_over_alpha_given_sin(alpha_rad, alpha_rad.abs().sin())
}

/// [`sin_alpha_over_alpha`] with sin|α| given; the same number bit for bit.
pub fn sin_alpha_over_alpha_given_sin(alpha_rad: f64, sin_abs_alpha: f64) -> f64 {
    let a = alpha_rad.abs();
    if a < 1e-6 {
        1.0 - a * a / 6.0
    } else {
        sin_abs_alpha / a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rocket::shape::NoseShape;

    fn nose(shape: NoseShape, parameter: Option<f64>, fineness: f64) -> BodySection {
        BodySection {
            x_fore_m: 0.0,
            length_m: fineness * 0.1,
            r_fore_m: 0.0,
            r_aft_m: 0.05,
            profile: Some(Profile::new(shape, parameter).unwrap()),
        }
    }

    /// X_n/L for the shapes of Physics reference §4.1.
    #[test]
    fn the_given_sine_gives_the_same_numbers_bit_for_bit() {
        for alpha_deg in [-80.0, -2.0, -1e-9, 0.0, 1e-8, 1e-5, 0.5, 3.0, 44.0, 46.0, 90.0] {
            let alpha = f64::to_radians(alpha_deg);
            let sin = alpha.abs().sin();
            assert_eq!(sin_alpha_over_alpha(alpha).to_bits(), sin_alpha_over_alpha_given_sin(alpha, sin).to_bits());
            for mach in [0.01, 0.3] {
                let plain = body_lift_cn_alpha(0.14, 7.854e-3, alpha, mach);
                let given = body_lift_cn_alpha_given_sin(0.14, 7.854e-3, alpha, sin, mach);
                assert_eq!(plain.to_bits(), given.to_bits(), "{alpha_deg}° at Mach {mach}");
            }
        }
    }

    #[test]
    fn every_nose_shape_has_barrowmans_cp() {
        let tol = 2e-4;
        let cases = [
            (NoseShape::Conical, None, 3.0, 2.0 / 3.0),
            (NoseShape::Ogive, None, 2.0, 0.45724),
            (NoseShape::Ogive, None, 3.0, 0.46245),
            (NoseShape::Ogive, None, 5.0, 0.46515),
            (NoseShape::Elliptical, None, 3.0, 1.0 / 3.0),
            (NoseShape::PowerSeries, Some(0.5), 3.0, 0.5),
            (NoseShape::PowerSeries, Some(0.75), 3.0, 0.6),
            (NoseShape::ParabolicSeries, Some(0.5), 3.0, 0.60741),
            (NoseShape::ParabolicSeries, Some(1.0), 3.0, 7.0 / 15.0),
            (NoseShape::Haack, None, 3.0, 0.5),
            (NoseShape::Haack, Some(1.0 / 3.0), 3.0, 0.4375),
        ];
        for (shape, parameter, fineness, expected) in cases {
            let section = nose(shape, parameter, fineness);
            let k = section.cp_m(section.integrals().volume_m3) / section.length_m;
            assert!((k - expected).abs() < tol, "{shape} {parameter:?} f={fineness}: {k} vs {expected}");
            assert!((section.cn_alpha_per_rad(std::f64::consts::PI * 0.0025) - 2.0).abs() < 1e-12);
        }
    }

    #[test]
    fn the_worked_example_nose_has_the_sheets_volume_and_planform() {
        let section = BodySection { length_m: 0.3, ..nose(NoseShape::Ogive, None, 3.0) };
        let i = section.integrals();
        assert!((i.volume_m3 - 1.26656e-3).abs() < 1e-8);
        assert!((section.cp_m(i.volume_m3) - 0.138736).abs() < 1e-6);
        assert!((i.plan_area_m2 - 0.020111).abs() < 1e-6);
        assert!((i.plan_centroid_m - 0.18708).abs() < 1e-5);
        assert!((i.wetted_area_m2 - 0.06387).abs() < 1e-5);
    }

    #[test]
    fn the_boattail_has_the_closed_form_cp() {
        // Physics reference §4.1: 0.10 → 0.08 m over 0.06 m, d = 0.10: C_Nα = −0.72, X − X_front = 0.028889.
        let tail = BodySection {
            x_fore_m: 1.0,
            length_m: 0.06,
            r_fore_m: 0.05,
            r_aft_m: 0.04,
            profile: Some(Profile::new(NoseShape::Conical, None).unwrap()),
        };
        let area = std::f64::consts::PI * 0.0025;
        assert!((tail.cn_alpha_per_rad(area) + 0.72).abs() < 1e-12);
        assert!((tail.cp_m(tail.integrals().volume_m3) - 1.028889).abs() < 1e-6);
    }

    #[test]
    fn body_lift_has_the_sheets_slope() {
        // Physics reference §4.5 at α = 2°: nose 0.020111 m² + tube 0.12 m² on A_ref 7.854e-3 → 0.68471.
        let slope = body_lift_cn_alpha(0.020111 + 0.12, 7.8540e-3, 2f64.to_radians(), 0.3);
        assert!((slope - 0.68471).abs() < 1e-4);
        // Nearly at rest and sideways, it fades with the square of the Mach number.
        let sideways = body_lift_cn_alpha(0.14, 7.854e-3, 80f64.to_radians(), 0.3);
        assert!((body_lift_cn_alpha(0.14, 7.854e-3, 80f64.to_radians(), 0.025) - 0.25 * sideways).abs() < 1e-12);
        assert!((2.0 * sin_alpha_over_alpha(2f64.to_radians()) - 1.99959).abs() < 1e-5);
    }
}
