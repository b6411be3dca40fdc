//! A dropped stage's drag while it tumbles with nothing open.
//!
//! Niskanen's OpenRocket technical documentation, §3.5 "Tumbling bodies", fits the drag of a
//! body tumbling end over end to measured drop tests: each fin set adds 1.42 times one fin's
//! area times an efficiency that depends on the fin count (0.5, 1.0, 1.41, 1.81, 1.73, 1.90,
//! 1.85 for one to seven fins), the body 0.56 times its side (planform) area. The sum is the
//! drag area C_D·A; the body falls as a point mass under it.

use super::Rocket;

/// The drag coefficient of a fin's area when tumbling, per fin efficiency (technical
/// documentation §3.5).
const FIN_CD: f64 = 1.42;
/// The drag coefficient of the body's planform area when tumbling.
const BODY_CD: f64 = 0.56;
/// The efficiency of a set of 1 to 7 fins; more fins take the seventh's.
const FIN_EFFICIENCY: [f64; 7] = [0.5, 1.0, 1.41, 1.81, 1.73, 1.90, 1.85];

/// The drag area of one fin set of `count` fins each `fin_area_m2`, tumbling, m².
pub(crate) fn fin_set_tumbling_area_m2(count: u32, fin_area_m2: f64) -> f64 {
    if count == 0 {
        return 0.0;
    }
    let efficiency = FIN_EFFICIENCY[(count as usize).min(FIN_EFFICIENCY.len()) - 1];
    FIN_CD * efficiency * fin_area_m2
}

impl Rocket {
    /// The drag area C_D·A of the rocket tumbling end over end, m² (the module's model).
    pub fn tumbling_drag_area_m2(&self) -> f64 {
        let c = &self.compiled;
        let fins: f64 = c.fins.iter().map(|f| fin_set_tumbling_area_m2(f.count, f.geometry.area_m2)).sum();
        let planform: f64 = c.bodies.iter().chain(&c.side_bodies).map(|b| b.integrals.plan_area_m2).sum();
        fins + BODY_CD * planform
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_fins_tumble_with_the_table_s_efficiency() {
        assert!((fin_set_tumbling_area_m2(3, 0.01) - 1.42 * 1.41 * 0.01).abs() < 1e-15);
        assert!((fin_set_tumbling_area_m2(12, 0.01) - 1.42 * 1.85 * 0.01).abs() < 1e-15);
        assert_eq!(fin_set_tumbling_area_m2(0, 0.01), 0.0);
    }
}
