//! hpr's own aerodynamics: Barrowman's normal force and centre of pressure per part, as
//! OpenRocket extends it (body lift, compressibility), roll forcing and damping, and the drag
//! build-up of Physics reference §5.
//!
//! Trusted range: the subsonic models have been checked against the worked examples of
//! Physics reference §4.5-§5.4 and against RocketPy's Calisto (Mach below 0.8); above
//! [`VALIDATED_MACH_LIMIT`] the formulas go on (blended fin theory, supersonic base and
//! stagnation terms, the noses' wave drag); there the drag terms have been compared with
//! OpenRocket's working of the same build-up only (not with flight), and boattails have no wave
//! drag. The flight flags a flight that goes past it.

pub mod body;
pub mod cross_flow;
pub mod damping;
pub mod drag;
pub mod fin_geometry;
pub mod fins;
pub mod measured_nose_wave;
pub mod nose_pressure;
pub mod tube_fins;

/// The Mach number up to which hpr's own aerodynamics have been checked (subsonic Barrowman
/// and the subsonic drag build-up); past it a flight raises `beyond_validated_range`.
pub const VALIDATED_MACH_LIMIT: f64 = 0.8;

/// Prandtl–Glauert's β = √(1 − M²) below Mach 1 and √(M² − 1) above, floored at 0.25 as
/// OpenRocket floors it near Mach 1 (Physics reference §4.3).
pub fn beta(mach: f64) -> f64 {
    (1.0 - mach * mach).abs().sqrt().max(0.25)
}

/// OpenRocket's scaling of the axial force coefficient with angle of attack (Physics reference §5.3,
/// `BarrowmanCalculator.calculateAxialCD`): `C_A = f(α) C_D0`, `f` rising from 1 at 0° to 1.3
/// at 17° and falling to 0 at 90°, with zero slope at the knots; mirrored with its sign flipped
/// beyond 90° (flying backwards).
pub fn axial_drag_factor(alpha_rad: f64) -> f64 {
    let alpha = alpha_rad.abs().min(std::f64::consts::PI);
    let knee = 17f64.to_radians();
    let right = std::f64::consts::FRAC_PI_2;
    let (a, sign) = if alpha > right { (std::f64::consts::PI - alpha, -1.0) } else { (alpha, 1.0) };
    let f = if a <= knee {
        let u = a / knee;
        1.0 + 0.3 * (3.0 * u * u - 2.0 * u * u * u)
    } else {
        let u = (a - knee) / (right - knee);
        1.3 - 7.8 * u * u + 10.4 * u * u * u - 3.9 * u.powi(4)
    };
    sign * f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_axial_factor_has_the_sheets_values() {
        let tol = 1e-5;
        for (deg, f) in [
            (0.0, 1.0),
            (5.0, 1.06259),
            (10.0, 1.18929),
            (17.0, 1.3),
            (30.0, 1.10745),
            (45.0, 0.65492),
            (60.0, 0.24967),
            (90.0, 0.0),
        ] {
            assert!((axial_drag_factor(f64::to_radians(deg)) - f).abs() < tol, "{deg}°");
        }
        assert!((axial_drag_factor(f64::to_radians(150.0)) + 1.10745).abs() < tol);
    }
}
