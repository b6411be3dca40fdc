//! hpr's own zero-lift drag as a [`Drag`] model, `build_up`: the sum of a rocket's parts'
//! friction, pressure, base and protrusion drag ([`crate::aero::drag`]).
//!
//! A rocket flies it when it is given no other drag ([`crate::airframe::Airframe::own_drag`]),
//! so a flight always asks one [`Drag`], and a drag table, a user's function and the build-up
//! are three choices of the same thing.

use hpr_api::{Drag, DragContext, HprError, Parameter, Result};
use serde::{Deserialize, Serialize};

use super::{Design, FinOptions, NoseOptions, NoseShape, Rocket, TubeOptions};

/// The zero-lift drag coefficient of a rocket's parts, built up as OpenRocket's technical
/// documentation does (Niskanen 2013, §3.4 and Appendix B; the book's "How a flight is
/// simulated"): skin friction at the flight's Reynolds number over the body's length, the
/// nose's and shoulders' pressure and wave drag, the fins' edges, the base (less the motors'
/// area while they burn) and the launch lugs and rail buttons. Dimensionless, on the rocket's
/// reference area; trusted subsonic, to [`crate::aero::VALIDATED_MACH_LIMIT`].
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "BuildUpConfig", into = "BuildUpConfig")]
pub struct BuildUpDrag {
    rocket: Rocket,
}

/// The serde form of a [`BuildUpDrag`]: the design whose parts it sums.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BuildUpConfig {
    /// The rocket's design, as its JSON holds it.
    pub rocket: Design,
}

hpr_api::register_model! {
    Drag, BuildUpDrag,
    name: "build_up",
    summary: "hpr's own zero-lift drag, built up from a rocket's parts (what a rocket flies unless given another)",
    source: "S. Niskanen, Development of an Open Source model rocket simulation software, 2013, §3.4 and Appendix B",
    parameters: [Parameter { name: "rocket", unit: "-", default: None, summary: "the design whose parts' drag it sums" }],
    example: BuildUpDrag::example(),
}

impl BuildUpDrag {
    /// The build-up of `rocket`'s parts.
    pub fn of(rocket: &Rocket) -> Self {
        Self { rocket: rocket.clone() }
    }

    /// A 54 mm rocket of a nose, a tube and three fins, for the model registry.
    fn example() -> Self {
        let built = || -> Result<Rocket> {
            let mut rocket = Rocket::new("build_up example", 0.0563)?;
            rocket.add_nose(NoseShape::Ogive, 0.22, "abs", NoseOptions::default())?;
            rocket.add_tube(0.9, 0.00115, "kraft_phenolic", TubeOptions::default())?;
            rocket.add_fins(3, FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003175, "birch_plywood"))?;
            Ok(rocket)
        };
        Self::of(&built().expect("the registry's example rocket is a valid design"))
    }
}

impl TryFrom<BuildUpConfig> for BuildUpDrag {
    type Error = HprError;

    fn try_from(config: BuildUpConfig) -> Result<Self> {
        Ok(Self { rocket: Rocket::from_design(config.rocket)? })
    }
}

impl From<BuildUpDrag> for BuildUpConfig {
    fn from(model: BuildUpDrag) -> Self {
        Self { rocket: model.rocket.design().clone() }
    }
}

#[typetag::serde(name = "build_up")]
impl Drag for BuildUpDrag {
    fn cd0(&self, context: &DragContext) -> Result<f64> {
        Ok(self.rocket.drag_breakdown_in(context.mach, context.airspeed_m_s, &context.air, context.thrusting)?.total)
    }

    /// The coefficient is on its own rocket's reference area, so another rocket flying it
    /// rescales it to its own (its own rocket, by a factor of exactly 1).
    fn reference_diameter_m(&self) -> Option<f64> {
        Some(crate::airframe::Airframe::reference_diameter_m(&self.rocket))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hpr_api::AirState;

    #[test]
    fn the_model_is_the_rockets_own_build_up_and_reads_back_the_same() {
        let model = BuildUpDrag::example();
        let air = AirState::sea_level_standard();
        for (mach, thrusting) in [(0.1, true), (0.5, false), (0.9, true)] {
            let airspeed_m_s = mach * air.speed_of_sound_m_s;
            let context = DragContext { mach, thrusting, airspeed_m_s, air, time_s: 1.0 };
            let expected = model.rocket.drag_breakdown_in(mach, airspeed_m_s, &air, thrusting).unwrap().total;
            assert_eq!(model.cd0(&context).unwrap().to_bits(), expected.to_bits());
            let saved = serde_json::to_value(&model as &dyn Drag).unwrap();
            assert_eq!(saved["model"], "build_up");
            let read: Box<dyn Drag> = serde_json::from_value(saved).unwrap();
            assert_eq!(read.cd0(&context).unwrap().to_bits(), expected.to_bits());
        }
    }
}
