//! A crate that ships a model of its own and the whole `hpr` command with it: the Ekman spiral,
//! the wind of the atmosphere's boundary layer turning and strengthening with height to the
//! geostrophic wind above it. Its binary, `hpr-ekman`, is `hpr` with this model registered
//! (the book's "Models of your own", "A command of your own").

use hpr_api::{HprError, Parameter, Result, Vector3, Wind, WindContext};
use serde::{Deserialize, Serialize};

/// The Ekman spiral of the Northern Hemisphere (Holton and Hakim, *An Introduction to Dynamic
/// Meteorology*, 5th ed., §8.3.4, the Ekman layer): with a constant eddy viscosity K and the Coriolis
/// parameter f, the wind z above the ground is u = G(1 − e^(−γz) cos γz) along the geostrophic
/// wind G and v = G e^(−γz) sin γz to its left, γ = √(f/2K) = π/D for a layer of depth D. At the
/// ground it blows 45° to the left of G and at D it is G's within e^(−π) ≈ 4%. Range: the
/// boundary layer of mid-latitudes, D of a few hundred metres to 2 km; calm at the ground and
/// below. Units: m/s, m, degrees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EkmanWind {
    /// The geostrophic wind's speed, above the layer, m/s.
    pub geostrophic_speed_m_s: f64,
    /// Where the geostrophic wind blows from, degrees clockwise from north.
    pub from_deg: f64,
    /// The layer's depth D = π/γ, m, the height at which the wind first blows along G.
    #[serde(default = "default_depth_m")]
    pub depth_m: f64,
}

fn default_depth_m() -> f64 {
    1_000.0
}

hpr_api::register_model! {
    Wind, EkmanWind,
    name: "ekman",
    summary: "the Ekman spiral: the boundary layer's wind turning to the geostrophic wind with height",
    source: "Holton and Hakim, An Introduction to Dynamic Meteorology, 5th ed., §8.3.4",
    parameters: [
        Parameter { name: "geostrophic_speed_m_s", unit: "m/s", default: None, summary: "the wind above the layer" },
        Parameter { name: "from_deg", unit: "deg", default: None, summary: "where the geostrophic wind blows from, clockwise from north" },
        Parameter { name: "depth_m", unit: "m", default: Some("1000"), summary: "the layer's depth, pi/gamma" },
    ],
    example: EkmanWind { geostrophic_speed_m_s: 10.0, from_deg: 270.0, depth_m: 1_000.0 },
}

/// Keeps this crate's registration in a binary that calls it (a linker drops a crate none of
/// whose items is used, and its registrations with it).
#[inline(never)]
pub fn link() {
    std::hint::black_box(());
}

#[typetag::serde(name = "ekman")]
impl Wind for EkmanWind {
    fn velocity_enu_m_s(&self, context: &WindContext) -> Result<Vector3> {
        let checks = [
            ("geostrophic_speed_m_s", self.geostrophic_speed_m_s.is_finite() && self.geostrophic_speed_m_s >= 0.0),
            ("from_deg", self.from_deg.is_finite()),
            ("depth_m", self.depth_m.is_finite() && self.depth_m > 0.0),
        ];
        if let Some((name, _)) = checks.iter().find(|(_, good)| !good) {
            return Err(HprError::invalid(format!(
                "the ekman wind's {name} must be a finite number (a speed zero or more, a depth above zero), got {self:?}"
            )));
        }
        let above_m = (context.height_m - context.ground_elevation_m).max(0.0);
        let gamma_z = std::f64::consts::PI * above_m / self.depth_m;
        let decay = (-gamma_z).exp();
        let along = self.geostrophic_speed_m_s * (1.0 - decay * gamma_z.cos());
        let left = self.geostrophic_speed_m_s * decay * gamma_z.sin();
        // The geostrophic wind blows toward from_deg + 180°; its left is 90° counter-clockwise.
        let toward = (self.from_deg + 180.0).to_radians();
        let (east, north) = (toward.sin(), toward.cos());
        Ok(Vector3::new(along * east - left * north, along * north + left * east, 0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(height_above_m: f64) -> Vector3 {
        let wind = EkmanWind { geostrophic_speed_m_s: 10.0, from_deg: 270.0, depth_m: 1_000.0 };
        wind.velocity_enu_m_s(&WindContext { time_s: 0.0, height_m: 400.0 + height_above_m, ground_elevation_m: 400.0 })
            .unwrap()
    }

    #[test]
    fn near_the_ground_it_blows_45_degrees_left_of_the_geostrophic_wind() {
        // A west wind blows east; 45° to its left is toward the north-east.
        let low = at(1.0);
        assert!((low.y / low.x - 1.0).abs() < 0.01, "{low:?}");
        assert_eq!(at(0.0), Vector3::zeros());
        assert_eq!(at(-50.0), Vector3::zeros());
    }

    #[test]
    fn at_the_layers_depth_it_is_the_geostrophic_wind_to_within_e_to_the_minus_pi() {
        let top = at(1_000.0);
        assert!((top.x - 10.0 * (1.0 + (-std::f64::consts::PI).exp())).abs() < 1e-9, "{top:?}");
        assert!(top.y.abs() < 1e-9, "{top:?}");
        // Half way up (γz = π/2) its along-wind part is G's and it still blows G·e^(−π/2) to the left.
        let middle = at(500.0);
        assert!((middle.x - 10.0).abs() < 1e-9, "{middle:?}");
        assert!((middle.y - 10.0 * (-std::f64::consts::FRAC_PI_2).exp()).abs() < 1e-9, "{middle:?}");
    }

    #[test]
    fn a_depth_not_above_zero_is_refused() {
        let wind = EkmanWind { geostrophic_speed_m_s: 10.0, from_deg: 270.0, depth_m: 0.0 };
        let error = wind.velocity_enu_m_s(&WindContext { time_s: 0.0, height_m: 10.0, ground_elevation_m: 0.0 });
        assert!(error.unwrap_err().to_string().starts_with("the ekman wind's depth_m must be"));
    }
}
