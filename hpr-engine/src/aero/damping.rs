//! OpenRocket's empirical pitch (and yaw) damping moment, for flights that want it as an
//! explicit term instead of the damping each lifting part's ω × r already gives.

use super::fins::FinSetAero;

/// OpenRocket's extra damping factor: its code triples the thesis's sum "for a more realistic
/// apogee turn" (Physics reference §3.3).
const OPENROCKET_FACTOR: f64 = 3.0;

/// The damping moment coefficient (on A_ref·d) against a pitch or yaw rate, as OpenRocket's
/// `BarrowmanCalculator` computes it from Niskanen's thesis §3.2.3 (Physics reference §3.3 (b)):
///
/// - body: `0.275 d̄ (x_cg⁴ + (L − x_cg)⁴) / (A_ref d) · (ω/v)²`, with d̄ the body's planform area
///   over its length;
/// - each fin set: `0.6 min(N, 4) A_fin |x_f − x_cg|³ / (A_ref d) · (ω/v)²`, x_f the middle of the
///   mean aerodynamic chord;
/// - the sum times 3, with the sign of ω (it opposes the rate).
///
/// OpenRocket also caps its size at the current pitch moment coefficient's, which the caller
/// (who knows that moment) applies. Quadratic in ω/v: negligible under power, it matters near
/// apogee. Empirical, with no stated validity range; hpr's flight does not add it by default.
#[allow(clippy::too_many_arguments)]
pub fn pitch_damping_coefficient(
    body_plan_area_m2: f64,
    body_length_m: f64,
    fins: &[FinSetAero],
    cg_m: f64,
    reference_area_m2: f64,
    reference_diameter_m: f64,
    rate_rad_s: f64,
    airspeed_m_s: f64,
) -> f64 {
    if airspeed_m_s.abs() < 1e-9 || rate_rad_s == 0.0 {
        return 0.0;
    }
    let ratio2 = (rate_rad_s / airspeed_m_s).powi(2);
    let mean_diameter = body_plan_area_m2 / body_length_m;
    let aft = body_length_m - cg_m;
    let body = 0.275 * mean_diameter * (cg_m.powi(4) + aft.powi(4));
    let fin_sets: f64 = fins
        .iter()
        .map(|f| {
            let x = f.x_root_le_m + f.geometry.mac_leading_edge_m + 0.5 * f.geometry.mac_length_m;
            0.6 * f64::from(f.count.min(4)) * f.geometry.area_m2 * (x - cg_m).abs().powi(3)
        })
        .sum();
    -OPENROCKET_FACTOR * (body + fin_sets) / (reference_area_m2 * reference_diameter_m) * ratio2 * rate_rad_s.signum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::fin_geometry::FinGeometry;
    use crate::rocket::component::Planform;

    #[test]
    fn the_damping_sums_body_and_fins_and_opposes_the_rate() {
        // Physics reference §4.5's rocket: 1.5 m, d = 0.1, four fins of 0.015 m², CG at 0.95 m.
        let planform = Planform::Trapezoidal { root_chord_m: 0.2, tip_chord_m: 0.1, span_m: 0.1, sweep_m: 0.1 };
        let fins =
            [FinSetAero::new(FinGeometry::new(&planform).unwrap(), 4, 0.05, 1.3, 0.0, 2.0 * std::f64::consts::PI)];
        let a_ref = std::f64::consts::PI * 0.0025;
        let plan = 0.020111 + 0.12;
        let c = pitch_damping_coefficient(plan, 1.5, &fins, 0.95, a_ref, 0.1, 1.0, 50.0);
        // Body: 0.275 · (0.140111/1.5) · (0.95⁴ + 0.55⁴); fins: 0.6 · 4 · 0.015 · |1.3 + 0.0611 + 0.0778 − 0.95|³.
        let x_f = 1.3 + (0.1 / 3.0) * (0.2 + 0.2) / 0.3 + 0.5 * 0.155556;
        let body = 0.275 * (plan / 1.5) * (0.95f64.powi(4) + 0.55f64.powi(4));
        let fin = 0.6 * 4.0 * 0.015 * (x_f - 0.95f64).abs().powi(3);
        let expected = -3.0 * (body + fin) / (a_ref * 0.1) * (1.0f64 / 50.0).powi(2);
        assert!((c - expected).abs() < 1e-6 * expected.abs(), "{c} vs {expected}");
        assert!(pitch_damping_coefficient(plan, 1.5, &fins, 0.95, a_ref, 0.1, -1.0, 50.0) > 0.0);
        assert_eq!(pitch_damping_coefficient(plan, 1.5, &fins, 0.95, a_ref, 0.1, 1.0, 0.0), 0.0);
    }
}
