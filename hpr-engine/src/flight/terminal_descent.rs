//! The descent under canopy at its terminal velocity: a documented approximation a flight flies
//! by default ([`super::DescentModel::Terminal`]) in place of integrating the canopy's drag
//! ([`super::DescentModel::Integrated`] integrates it).
//!
//! Under an open canopy the velocity through the air relaxes to the one at which the drag
//! balances gravity, ½ρ(Σ C_D S)|u|u/m = g, in a time τ = |u|/(2g) (0.3 s under a main falling
//! at 5.5 m/s). The equations are then stiff for an explicit integrator: Dormand–Prince's
//! stability region bounds its step near 3.3/(2g/|u|), under a second for a main, whatever the
//! tolerance (Hairer and Wanner, *Solving Ordinary Differential Equations II*, 2nd ed., §IV.2), and the
//! descent takes most of a flight's steps. Once the net acceleration is under
//! [`TERMINAL_NET_FRACTION`] of gravity, the flight instead sets the velocity from the position,
//! v = w + u with u the balancing velocity at the local air, gravity and wind (the Coriolis
//! acceleration at that velocity taken into the balance), and integrates the position alone;
//! its steps are then set by the tolerance on the position. What it leaves out is the lag of
//! the velocity behind a terminal velocity that changes as the air thickens (under a drogue
//! falling at 25 m/s, about 0.05 m/s) and behind a wind that changes faster than τ; the book's
//! Recovery chapter measures what that does to the landing.

use hpr_api::Vector3;

/// The net acceleration, as a fraction of gravity's, below which a descent under open canopies
/// is taken to be at its terminal velocity. At 1% the velocity is within 0.01·g·τ of the
/// balancing one (3 mm/s under a main).
pub const TERMINAL_NET_FRACTION: f64 = 0.01;

/// The velocity through the air, m/s, at which a drag area `drag_area_m2` in air of
/// `density_kg_m3` balances the pull `pull_m_s2` (gravity and the Coriolis acceleration) on a
/// mass of `mass_kg`: along the pull, of speed √(2m|g|/(ρ C_D S)) (Physics reference §6.2).
pub fn balancing_velocity(pull_m_s2: Vector3, drag_area_m2: f64, density_kg_m3: f64, mass_kg: f64) -> Vector3 {
    let pull = pull_m_s2.norm();
    if pull == 0.0 {
        return Vector3::zeros();
    }
    let speed_m_s = (2.0 * mass_kg * pull / (density_kg_m3 * drag_area_m2)).sqrt();
    pull_m_s2 * (speed_m_s / pull)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_balancing_velocity_cancels_the_pull() {
        let pull = Vector3::new(0.001, -0.002, -9.80665);
        let (area_m2, density, mass_kg) = (10.0, 1.225, 10.0);
        let u = balancing_velocity(pull, area_m2, density, mass_kg);
        let drag = -0.5 * density * area_m2 * u.norm() * u / mass_kg;
        assert!((drag + pull).norm() < 1e-12, "{drag:?} against {pull:?}");
        // The Physics reference's 10 kg under 10 m² at sea level: 4.0014 m/s.
        let straight_down = balancing_velocity(Vector3::new(0.0, 0.0, -9.80665), area_m2, density, mass_kg);
        assert!((straight_down.norm() - 4.0014).abs() < 5e-5, "{}", straight_down.norm());
    }
}
