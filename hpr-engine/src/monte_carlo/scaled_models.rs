//! The wrappers a dispersed flight flies through: a drag scaled by a factor (the rocket's own
//! or the one it is given), and a wind scaled in speed and turned in direction; and a drag
//! corrected in proportion to the Mach number, as a log's fit finds it.

use std::sync::Arc;

use hpr_api::{Drag, DragContext, Result, Vector3, Wind, WindContext};
use serde::{Deserialize, Serialize};

/// A drag model's C_D0 times a factor.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScaledDrag {
    /// The drag model scaled.
    pub inner: Arc<dyn Drag>,
    /// The factor.
    pub scale: f64,
}

#[typetag::serde(name = "scaled_drag")]
impl Drag for ScaledDrag {
    fn cd0(&self, context: &DragContext) -> Result<f64> {
        Ok(self.scale * self.inner.cd0(context)?)
    }

    fn reference_diameter_m(&self) -> Option<f64> {
        self.inner.reference_diameter_m()
    }
}

/// A drag model's C_D0 times `scale + slope_per_mach · M`, never below zero: the correction a
/// flight log's Mach-dependent drag fit finds (`hpr_formats::mach_drag_fit`).
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MachScaledDrag {
    /// The drag model corrected.
    pub inner: Arc<dyn Drag>,
    /// The factor at Mach 0.
    pub scale: f64,
    /// How much the factor grows per unit of Mach number.
    pub slope_per_mach: f64,
}

#[typetag::serde(name = "mach_scaled_drag")]
impl Drag for MachScaledDrag {
    fn cd0(&self, context: &DragContext) -> Result<f64> {
        Ok((self.scale + self.slope_per_mach * context.mach).max(0.0) * self.inner.cd0(context)?)
    }

    fn reference_diameter_m(&self) -> Option<f64> {
        self.inner.reference_diameter_m()
    }
}

/// A wind's velocity times a factor and turned clockwise (seen from above) by an angle, so the
/// direction it blows from turns by the same angle. It is saved as the wind, the factor and the
/// angle; the turn's sine and cosine are worked out once, when it is made (a flight asks its
/// wind six times a step, and they were a tenth of a dispersed flight), and so is the velocity
/// itself of a wind steady in height and time (the call through to it and the turn were 2% of
/// a dispersed flight in a constant wind).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(from = "DispersedWindSpec", into = "DispersedWindSpec")]
pub struct DispersedWind {
    spec: DispersedWindSpec,
    turn_sin: f64,
    turn_cos: f64,
    /// The velocity, when the wind dispersed is steady.
    steady: Option<Vector3>,
}

/// What a dispersed wind is made of, as it is saved.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct DispersedWindSpec {
    /// The wind dispersed.
    inner: Arc<dyn Wind>,
    /// The factor on its speed.
    speed_scale: f64,
    /// The turn of its direction, degrees clockwise.
    turn_deg: f64,
}

impl DispersedWind {
    /// `inner` times `speed_scale`, turned clockwise by `turn_deg`.
    pub fn new(inner: Arc<dyn Wind>, speed_scale: f64, turn_deg: f64) -> Self {
        Self::from(DispersedWindSpec { inner, speed_scale, turn_deg })
    }
}

impl DispersedWind {
    /// The wind dispersed's velocity `v` scaled and turned.
    fn turned(&self, v: Vector3) -> Vector3 {
        // A clockwise turn by θ of (east, north): east' = e cos θ + n sin θ, north' = −e sin θ + n cos θ.
        let (sin, cos) = (self.turn_sin, self.turn_cos);
        self.spec.speed_scale * Vector3::new(v.x * cos + v.y * sin, -v.x * sin + v.y * cos, v.z)
    }
}

impl From<DispersedWindSpec> for DispersedWind {
    fn from(spec: DispersedWindSpec) -> Self {
        let (turn_sin, turn_cos) = spec.turn_deg.to_radians().sin_cos();
        let steady = spec.inner.steady_velocity_enu_m_s();
        let mut wind = Self { spec, turn_sin, turn_cos, steady: None };
        wind.steady = steady.map(|v| wind.turned(v));
        wind
    }
}

impl From<DispersedWind> for DispersedWindSpec {
    fn from(wind: DispersedWind) -> Self {
        wind.spec
    }
}

#[typetag::serde(name = "dispersed_wind")]
impl Wind for DispersedWind {
    fn velocity_enu_m_s(&self, context: &WindContext) -> Result<Vector3> {
        match self.steady {
            Some(velocity) => Ok(velocity),
            None => Ok(self.turned(self.spec.inner.velocity_enu_m_s(context)?)),
        }
    }

    fn steady_velocity_enu_m_s(&self) -> Option<Vector3> {
        self.steady
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Serialize, Deserialize)]
    struct FromWest {}

    #[typetag::serde(name = "test_from_west")]
    impl Wind for FromWest {
        fn velocity_enu_m_s(&self, _context: &WindContext) -> Result<Vector3> {
            Ok(Vector3::new(4.0, 0.0, 0.0))
        }
    }

    #[test]
    fn turning_the_wind_clockwise_turns_where_it_comes_from() {
        // From the west (270°) turned 90° clockwise comes from the north (360°): it blows south.
        let wind = DispersedWind::new(Arc::new(FromWest {}), 1.5, 90.0);
        let context = WindContext { time_s: 0.0, height_m: 1500.0, ground_elevation_m: 1400.0 };
        let v = wind.velocity_enu_m_s(&context).unwrap();
        assert!(v.x.abs() < 1e-12 && (v.y + 6.0).abs() < 1e-12, "{v:?}");
        // Saved, it is the wind, the factor and the turn; read back, it works its turn out again.
        let saved = serde_json::to_value(&wind as &dyn Wind).unwrap();
        assert_eq!(saved["model"], "dispersed_wind", "{saved}");
        assert_eq!((saved["speed_scale"].as_f64(), saved["turn_deg"].as_f64()), (Some(1.5), Some(90.0)), "{saved}");
        assert!(saved.get("turn_sin").is_none(), "{saved}");
        let read: Box<dyn Wind> = serde_json::from_value(saved).unwrap();
        assert_eq!(read.velocity_enu_m_s(&context).unwrap(), v);
    }

    /// A wind asked at every question: the one it wraps, with its steadiness hidden.
    #[derive(Debug, Serialize, Deserialize)]
    struct AskedEveryTime {
        inner: Arc<dyn Wind>,
    }

    #[typetag::serde(name = "test_asked_every_time")]
    impl Wind for AskedEveryTime {
        fn velocity_enu_m_s(&self, context: &WindContext) -> Result<Vector3> {
            self.inner.velocity_enu_m_s(context)
        }
    }

    #[test]
    fn a_steady_wind_dispersed_once_is_the_same_bit_for_bit_as_asked_each_time() {
        for (speed_m_s, from_deg) in [(5.0, 270.0), (3.7, 12.5), (0.0, 0.0), (11.0, 181.0)] {
            let steady: Arc<dyn Wind> = Arc::new(hpr_models::wind::ConstantWind::new(speed_m_s, from_deg).unwrap());
            let asked: Arc<dyn Wind> = Arc::new(AskedEveryTime { inner: steady.clone() });
            for (scale, turn_deg) in [(1.0, 0.0), (1.23, -7.5), (0.61, 33.0), (1.0, 180.0)] {
                let once = DispersedWind::new(steady.clone(), scale, turn_deg);
                let each = DispersedWind::new(asked.clone(), scale, turn_deg);
                assert!(once.steady.is_some() && each.steady.is_none());
                assert_eq!(once.steady_velocity_enu_m_s(), once.steady);
                for height_m in [1400.0, 2500.0, 9000.0] {
                    let context = WindContext { time_s: 0.5 * height_m, height_m, ground_elevation_m: 1400.0 };
                    let (a, b) = (once.velocity_enu_m_s(&context).unwrap(), each.velocity_enu_m_s(&context).unwrap());
                    let bits = |v: Vector3| [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()];
                    assert_eq!(bits(a), bits(b), "{speed_m_s} m/s from {from_deg}, x{scale} turned {turn_deg}");
                }
            }
        }
    }
}
