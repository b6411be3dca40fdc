//! The air on a fixed height grid, for an atmosphere that may be interpolated
//! ([`Atmosphere::may_be_interpolated`]): the model is asked once at each grid height a flight
//! comes near, and the air between is the quadratic through the three grid heights nearest
//! (Lagrange's, Abramowitz and Stegun 25.2.11). With the heights [`AIR_GRID_M`] apart the
//! quadratic's error is at most (δ³/6)·max|u(u² − 1)|·|f'''| for |u| ≤ ½, 0.0625·δ³|f'''|: for
//! air that falls as e^(−h/H), H near 8 km, (20/8000)³ × 0.0625 ≈ 1e-9 of itself.
//!
//! The air at a height is a function of the height alone (not of the path flown to it), so a
//! row recorded between steps may fill in grid heights without moving the flight.

use hpr_api::{AirState, Atmosphere, AtmosphereContext, Result};

/// The grid's spacing, m.
pub const AIR_GRID_M: f64 = 20.0;
/// The most grid heights a flight keeps (330 km of them): a height farther from the first
/// one asked is asked of the model itself, so a wild flight cannot grow the grid without end.
const MOST_NODES: i64 = 1 << 14;

/// One grid height's air as the model gave it, and the quadratic centred there (each of the
/// five quantities as c₀ + u(c₁ + u c₂), u in grid spacings from the height), once worked out.
#[derive(Debug, Clone, Copy, Default)]
struct Node {
    air: Option<AirState>,
    quadratic: Option<[[f64; 3]; 5]>,
}

/// The five quantities of an air state, in a fixed order.
fn quantities(air: &AirState) -> [f64; 5] {
    [air.temperature_k, air.pressure_pa, air.density_kg_m3, air.speed_of_sound_m_s, air.viscosity_pa_s]
}

/// The integer nearest `x` (|x| < 1e15), halves away from zero, as `f64::round` gives it: the
/// whole part by truncation, then its exact remainder compared with a half (a call into the
/// maths library, which `round` is on a plain x86-64 target, cost a tenth of a look-up).
#[inline(always)]
fn nearest(x: f64) -> i64 {
    let whole = x as i64;
    let fraction = x - whole as f64;
    if fraction >= 0.5 {
        whole + 1
    } else if fraction <= -0.5 {
        whole - 1
    } else {
        whole
    }
}

/// The air `u` grid spacings from a grid height, from the quadratic centred there.
#[inline(always)]
fn evaluate(quadratic: &[[f64; 3]; 5], u: f64) -> AirState {
    let at = |[c0, c1, c2]: [f64; 3]| c0 + u * (c1 + u * c2);
    AirState {
        temperature_k: at(quadratic[0]),
        pressure_pa: at(quadratic[1]),
        density_kg_m3: at(quadratic[2]),
        speed_of_sound_m_s: at(quadratic[3]),
        viscosity_pa_s: at(quadratic[4]),
    }
}

/// The grid heights a flight has come near, from the lowest.
#[derive(Debug, Clone, Default)]
pub struct AirGrid {
    /// The grid index (height / [`AIR_GRID_M`]) of `nodes[0]`.
    first: i64,
    nodes: Vec<Node>,
}

impl AirGrid {
    /// The node of grid index `k`, made room for.
    fn node(&mut self, k: i64) -> &mut Node {
        if self.nodes.is_empty() {
            // A flight's heights span a few kilometres: room for 6 km of them at once.
            self.first = k - 16;
            self.nodes.resize(300, Node::default());
        }
        if k < self.first {
            let more = (self.first - k) as usize + 16;
            self.nodes.splice(0..0, std::iter::repeat_n(Node::default(), more));
            self.first -= more as i64;
        }
        let index = (k - self.first) as usize;
        if index >= self.nodes.len() {
            self.nodes.resize(index + 1 + self.nodes.len() / 2, Node::default());
        }
        &mut self.nodes[index]
    }

    /// The model's air at grid index `k`, asked once.
    fn air_at(&mut self, atmosphere: &dyn Atmosphere, k: i64) -> Result<AirState> {
        if let Some(air) = self.node(k).air {
            return Ok(air);
        }
        let air = atmosphere.air(&AtmosphereContext { height_m: k as f64 * AIR_GRID_M })?;
        self.node(k).air = Some(air);
        Ok(air)
    }

    /// The air at `height_m` above sea level, from the quadratic through the three grid heights
    /// nearest; where the model refuses one of them, the model asked at the height itself.
    pub fn air(&mut self, atmosphere: &dyn Atmosphere, height_m: f64) -> Result<AirState> {
        let scaled = height_m / AIR_GRID_M;
        // Beyond what an index holds (or not a number) the model answers for itself.
        if scaled.is_nan() || scaled.abs() >= 1e15 {
            return atmosphere.air(&AtmosphereContext { height_m });
        }
        let k = nearest(scaled);
        let u = scaled - k as f64;
        // and beyond the heights the grid keeps.
        if !self.nodes.is_empty() && (k - self.first).abs() >= MOST_NODES {
            return atmosphere.air(&AtmosphereContext { height_m });
        }
        // Most questions fall near a grid height asked before: read its quadratic in place.
        if let Some(Node { quadratic: Some(quadratic), .. }) = self.nodes.get(k.wrapping_sub(self.first) as usize) {
            return Ok(evaluate(quadratic, u));
        }
        match self.quadratic_at(atmosphere, k) {
            Ok(quadratic) => Ok(evaluate(&quadratic, u)),
            Err(_) => atmosphere.air(&AtmosphereContext { height_m }),
        }
    }

    /// The quadratic centred on grid index `k`, worked out and kept.
    fn quadratic_at(&mut self, atmosphere: &dyn Atmosphere, k: i64) -> Result<[[f64; 3]; 5]> {
        let below = quantities(&self.air_at(atmosphere, k - 1)?);
        let centre = quantities(&self.air_at(atmosphere, k)?);
        let above = quantities(&self.air_at(atmosphere, k + 1)?);
        let mut quadratic = [[0.0; 3]; 5];
        for (i, c) in quadratic.iter_mut().enumerate() {
            *c = [centre[i], 0.5 * (above[i] - below[i]), 0.5 * (above[i] + below[i]) - centre[i]];
        }
        self.node(k).quadratic = Some(quadratic);
        Ok(quadratic)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hpr_api::HprError;

    use hpr_models::atmosphere::Ussa1976;

    /// A model that refuses below a floor (USSA 1976's is −5 km): the grid asks it there.
    #[derive(Debug, serde::Serialize, serde::Deserialize)]
    struct Floored;

    #[typetag::serde(name = "test_floored_air")]
    impl Atmosphere for Floored {
        fn air(&self, context: &AtmosphereContext) -> Result<AirState> {
            if context.height_m < -100.0 {
                return Err(HprError::Model("below the floor".into()));
            }
            Ussa1976 {}.air(context)
        }
    }

    #[test]
    fn the_grid_is_within_2e9_of_ussa_1976_through_its_first_layer() {
        // Layer 0 runs to 11 km geopotential (11,019 m geometric), where the lapse rate stops.
        let model = Ussa1976 {};
        let mut grid = AirGrid::default();
        let mut worst: f64 = 0.0;
        let mut height_m = -1000.0;
        while height_m < 10_900.0 {
            let got = quantities(&grid.air(&model, height_m).unwrap());
            let exact = quantities(&model.air(&AtmosphereContext { height_m }).unwrap());
            for (g, e) in got.iter().zip(exact) {
                worst = worst.max(((g - e) / e).abs());
            }
            height_m += 0.731;
        }
        println!("the grid is {worst:e} off USSA 1976");
        assert!(worst < 2e-9, "the grid's air is {worst:e} off the model's");
        // and the grid is not exact, so the bound says something.
        assert!(worst > 1e-12, "{worst:e}");
    }

    #[test]
    fn the_nearest_integer_is_rounds() {
        for x in [0.0, 0.49999999999999994, 0.5, 1.5, 2.5, -0.5, -1.5, -2.4999999, 71.50000001, -1e14 - 0.5, 123.456] {
            assert_eq!(nearest(x) as f64, f64::round(x), "{x}");
        }
    }

    #[test]
    fn a_grid_height_is_the_models_air_and_a_refused_neighbour_asks_the_model() {
        let mut grid = AirGrid::default();
        let at = |h: f64| Floored.air(&AtmosphereContext { height_m: h }).unwrap();
        assert_eq!(grid.air(&Floored, 1400.0).unwrap(), at(1400.0));
        // The grid height below the floor is refused: the model is asked at the height itself.
        assert_eq!(grid.air(&Floored, -95.0).unwrap(), at(-95.0));
        // Far below the first height asked, the grid makes room and still answers.
        let low = grid.air(&Floored, -60.3).unwrap();
        assert!((low.density_kg_m3 / at(-60.3).density_kg_m3 - 1.0).abs() < 2e-9);
        // Far above, beyond the heights the grid keeps, the model answers for itself.
        assert_eq!(grid.air(&Floored, 5.0e7).unwrap(), at(5.0e7));
    }
}
