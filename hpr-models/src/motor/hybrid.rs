//! The hybrid (or liquid) motor: a thrust curve with its propellant in tanks drained at their
//! own flow and in solid fuel grains, so the propellant's centre of mass moves as it burns.

use hpr_api::{
    readable_number, require_finite, require_non_negative, require_positive, HprError, Motor, MotorContext, MotorInfo,
    MotorState, Parameter, Result,
};
use serde::{Deserialize, Serialize};

use super::linear_table::LinearTable;
use super::propellant_parts::{combined, GrainSpec, PartMass, Tank, TankSpec};

/// What a hybrid or liquid motor is made from, in SI units, every position forward of the
/// nozzle exit (the motor's aft end).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HybridSpec {
    /// Who made it.
    pub manufacturer: String,
    /// Its name.
    pub designation: String,
    /// The diameter it takes in its mount, m.
    pub diameter_m: f64,
    /// From the nozzle exit to its forward end, m: every part lies within it.
    pub length_m: f64,
    /// The ejection delays it is sold with, s (usually none).
    #[serde(default)]
    pub delays_s: Vec<f64>,
    /// `[time_s, thrust_n]` points of the thrust from ignition, linear between them (a curve
    /// that does not start at 0 s gets a `(0 s, 0 N)` point in front, as for a thrust curve).
    pub points: Vec<[f64; 2]>,
    /// Everything that is not propellant (casing, plumbing, valves, nozzle), kg; 0 when the
    /// airframe's mass holds it.
    pub dry_mass_kg: f64,
    /// The dry mass's centre forward of the nozzle exit, m.
    pub dry_cg_m: f64,
    /// The dry mass's inertia about the motor's axis, kg·m².
    #[serde(default)]
    pub dry_inertia_axial_kg_m2: f64,
    /// The dry mass's inertia about a transverse axis through its centre, kg·m².
    #[serde(default)]
    pub dry_inertia_transverse_kg_m2: f64,
    /// The tanks of liquid propellant.
    #[serde(default)]
    pub tanks: Vec<TankSpec>,
    /// The solid fuel grains (none for a liquid motor).
    #[serde(default)]
    pub grains: Vec<GrainSpec>,
    /// Where it comes from, if known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// The nozzle exit's diameter, m, when known (the thrust then gains what thinner air adds,
    /// as for a thrust curve).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nozzle_exit_diameter_m: Option<f64>,
}

/// A motor whose propellant is not spent with the thrust alone: each tank's liquid leaves at
/// the flow its points give, the solid fuel grains burn in proportion to the impulse
/// delivered, and each part keeps its place, so the motor's centre of mass moves as the tanks
/// drain ahead of the grains.
///
/// Model (the book's Motors chapter, "Hybrid and liquid motors"):
/// - Thrust is interpolated linearly on the points, zero before ignition and from the last
///   point on.
/// - A tank's liquid is `m_l(t) = m_l0 − ∫₀ᵗ ṁ dt` with its given flow `ṁ`, a feed system's
///   flow measured or designed apart from the thrust (Sutton & Biblarz, *Rocket Propulsion
///   Elements*, 9th ed., 2017, §6.1 and §16.1: an oxidizer fed to the chamber at a set flow).
///   It lies as a solid cylinder of the tank's radius against the tank's aft end, where the
///   thrust's acceleration settles it; the vapour above it is left out (nitrous oxide's gas is
///   about 2 kg/m³, grams in a tank).
/// - A fuel grain's mass falls in proportion to the impulse delivered, `m_f(t) = m_f0 (1 −
///   I(t)/I_tot)`, the rule a thrust-curve motor spends its propellant by (Physics reference
///   §7.3), since a thrust curve gives no regression law (`ṙ = a G_ox^n`, Sutton & Biblarz
///   §16.2) to burn it by. It burns outward from its port (its length kept, its bore widening),
///   a hollow cylinder about its fixed centre.
/// - The dry mass has the centre and inertia given.
/// - The motor's inertia is the parts' about their common centre (parallel-axis theorem; the
///   cylinders' formulas as in J. L. Meriam & L. G. Kraige, *Engineering Mechanics:
///   Dynamics*, Appendix B).
///
/// Valid for a motor flown nozzle aft under thrust; in a coast with liquid left the real liquid
/// may slosh forward, which the model does not follow.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "HybridSpec", into = "HybridSpec")]
pub struct HybridMotor {
    spec: HybridSpec,
    info: MotorInfo,
    thrust: LinearTable,
    tanks: Vec<Tank>,
    /// Each grain's mass at ignition, kg.
    grain_masses_kg: Vec<f64>,
}

impl HybridMotor {
    /// Checks `spec` and builds the motor.
    ///
    /// Refused: a size, mass or inertia out of range; a part reaching past the nozzle exit or
    /// the forward end; a tank too small for its liquid or drained of more than it holds; a
    /// thrust curve that is not increasing in time, has a negative thrust or delivers no
    /// impulse; no propellant at all.
    pub fn new(mut spec: HybridSpec) -> Result<Self> {
        if spec.designation.trim().is_empty() {
            return Err(HprError::invalid("a motor's designation must not be empty, got an empty text"));
        }
        require_positive("a motor's diameter_m", spec.diameter_m, "m")?;
        require_positive("a motor's length_m", spec.length_m, "m")?;
        require_non_negative("a motor's dry_mass_kg", spec.dry_mass_kg, "kg")?;
        require_non_negative("a motor's dry_inertia_axial_kg_m2", spec.dry_inertia_axial_kg_m2, "kg·m²")?;
        require_non_negative("a motor's dry_inertia_transverse_kg_m2", spec.dry_inertia_transverse_kg_m2, "kg·m²")?;
        require_finite("a motor's dry_cg_m", spec.dry_cg_m, "m")?;
        for delay_s in &spec.delays_s {
            require_non_negative("a motor's ejection delay", *delay_s, "s")?;
        }
        if let Some(exit_m) = spec.nozzle_exit_diameter_m {
            require_positive("a motor's nozzle_exit_diameter_m", exit_m, "m")?;
        }
        let length_m = spec.length_m;
        let within = |what: &str, ends: [f64; 2]| -> Result<()> {
            if ends[1] < 0.0 || ends[0] > length_m || !(ends[0].is_finite() && ends[1].is_finite()) {
                return Err(HprError::invalid(format!(
                    "{what} must lie between the nozzle exit and the motor's forward end (0 to {} m), got {:.4} to {:.4} m",
                    readable_number(length_m),
                    ends[1],
                    ends[0]
                )));
            }
            Ok(())
        };
        within("a motor's dry_cg_m", [spec.dry_cg_m, spec.dry_cg_m])?;
        let tanks: Vec<Tank> = spec.tanks.iter().cloned().map(Tank::new).collect::<Result<_>>()?;
        for tank in &tanks {
            within(&format!("the tank `{}`", tank.spec().name), tank.ends_m())?;
        }
        for (index, grain) in spec.grains.iter().enumerate() {
            grain.check(index + 1)?;
            require_finite(&format!("grain {}'s centre_m", index + 1), grain.centre_m, "m")?;
            within(&format!("grain {}", index + 1), grain.ends_m())?;
        }
        if spec.points.first().is_some_and(|p| p[0] > 0.0) {
            spec.points.insert(0, [0.0, 0.0]);
        }
        let thrust = LinearTable::new(&spec.points, "thrust point", "N")?;
        let total_impulse_ns = thrust.total();
        if !(total_impulse_ns > 0.0 && total_impulse_ns.is_finite()) {
            return Err(HprError::invalid(format!(
                "a motor's thrust curve must deliver some impulse, got {total_impulse_ns} N·s"
            )));
        }
        let grain_masses_kg: Vec<f64> = spec.grains.iter().map(GrainSpec::initial_mass_kg).collect();
        let propellant_mass_kg =
            tanks.iter().map(|t| t.spec().liquid_mass_kg).sum::<f64>() + grain_masses_kg.iter().sum::<f64>();
        if propellant_mass_kg <= 0.0 {
            return Err(HprError::invalid(format!(
                "the hybrid motor `{}` needs some propellant in a tank or a grain, got none",
                spec.designation
            )));
        }
        let info = MotorInfo {
            manufacturer: spec.manufacturer.clone(),
            designation: spec.designation.clone(),
            diameter_m: spec.diameter_m,
            length_m: spec.length_m,
            delays_s: spec.delays_s.clone(),
            propellant_mass_kg,
            total_mass_kg: spec.dry_mass_kg + propellant_mass_kg,
            total_impulse_ns,
            burn_time_s: thrust.end_s(),
        };
        Ok(Self { spec, info, thrust, tanks, grain_masses_kg })
    }

    /// What it was built from, with the `(0, 0)` thrust point in front if it was added.
    pub fn spec(&self) -> &HybridSpec {
        &self.spec
    }

    /// The thrust curve's `[time_s, thrust_n]` points, from 0 s.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.spec.points
    }

    /// The motor's parts at `time_s` since ignition: the dry mass, each tank's liquid, each
    /// grain, and the propellant's mass flow then, kg/s.
    fn parts(&self, time_s: f64) -> (Vec<PartMass>, f64) {
        let (thrust_n, impulse_ns) = if time_s < 0.0 { (0.0, 0.0) } else { self.thrust.at(time_s) };
        let burnt = impulse_ns / self.info.total_impulse_ns;
        let mut parts = Vec::with_capacity(1 + self.tanks.len() + self.grain_masses_kg.len());
        parts.push(PartMass {
            mass_kg: self.spec.dry_mass_kg,
            centre_m: self.spec.dry_cg_m,
            axial_kg_m2: self.spec.dry_inertia_axial_kg_m2,
            transverse_kg_m2: self.spec.dry_inertia_transverse_kg_m2,
        });
        let mut flow_kg_s = 0.0;
        for tank in &self.tanks {
            let (liquid_kg, flow) = tank.liquid_at(time_s);
            parts.push(tank.liquid_mass(liquid_kg));
            flow_kg_s += flow;
        }
        for (grain, mass_0_kg) in self.spec.grains.iter().zip(&self.grain_masses_kg) {
            // Rounding can take the burnt share a hair past 1 near burnout.
            parts.push(grain.mass((mass_0_kg * (1.0 - burnt)).max(0.0)));
            flow_kg_s += mass_0_kg * thrust_n / self.info.total_impulse_ns;
        }
        (parts, flow_kg_s)
    }

    /// The motor scaled as a Monte Carlo draws it: `impulse_scale` multiplies the thrust, the
    /// liquid and the flows, and the liquid's and the grains' density (their sizes stay, so a
    /// larger load still fits); `burn_time_scale`
    /// stretches the thrust's and the flows' times, dividing both by it. The dry mass stays.
    pub fn scaled(&self, impulse_scale: f64, burn_time_scale: f64) -> Result<Self> {
        require_positive("a motor's impulse scale", impulse_scale, "")?;
        require_positive("a motor's burn time scale", burn_time_scale, "")?;
        let stretch = |points: &mut Vec<[f64; 2]>| {
            for point in points.iter_mut() {
                point[0] *= burn_time_scale;
                point[1] *= impulse_scale / burn_time_scale;
            }
        };
        let mut spec = self.spec.clone();
        stretch(&mut spec.points);
        for tank in &mut spec.tanks {
            tank.liquid_mass_kg *= impulse_scale;
            tank.liquid_density_kg_m3 *= impulse_scale;
            stretch(&mut tank.mass_flow_points);
        }
        for grain in &mut spec.grains {
            grain.density_kg_m3 *= impulse_scale;
        }
        Self::new(spec)
    }

    /// A small hybrid of hpr's own (not a real one), the registry's example.
    pub fn example() -> Self {
        Self::new(HybridSpec {
            manufacturer: "hpr".into(),
            designation: "hybrid-example".into(),
            diameter_m: 0.054,
            length_m: 0.8,
            delays_s: Vec::new(),
            points: vec![[0.1, 400.0], [2.5, 350.0], [3.0, 0.0]],
            dry_mass_kg: 2.0,
            dry_cg_m: 0.35,
            dry_inertia_axial_kg_m2: 0.001,
            dry_inertia_transverse_kg_m2: 0.1,
            tanks: vec![TankSpec {
                name: "oxidizer".into(),
                centre_m: 0.6,
                radius_m: 0.024,
                height_m: 0.35,
                liquid_density_kg_m3: 800.0,
                liquid_mass_kg: 0.4,
                mass_flow_points: vec![[0.0, 0.15], [2.5, 0.15]],
            }],
            grains: vec![GrainSpec {
                centre_m: 0.2,
                outer_radius_m: 0.022,
                inner_radius_m: 0.01,
                height_m: 0.2,
                density_kg_m3: 920.0,
            }],
            source: Some("hpr's own example".into()),
            nozzle_exit_diameter_m: None,
        })
        .expect("the example hybrid's spec is valid")
    }
}

impl TryFrom<HybridSpec> for HybridMotor {
    type Error = HprError;

    fn try_from(spec: HybridSpec) -> Result<Self> {
        Self::new(spec)
    }
}

impl From<HybridMotor> for HybridSpec {
    fn from(motor: HybridMotor) -> Self {
        motor.spec
    }
}

#[typetag::serde(name = "hybrid")]
impl Motor for HybridMotor {
    fn info(&self) -> &MotorInfo {
        &self.info
    }

    fn scaled(&self, impulse_scale: f64, burn_time_scale: f64) -> Result<std::sync::Arc<dyn Motor>> {
        Ok(std::sync::Arc::new(HybridMotor::scaled(self, impulse_scale, burn_time_scale)?))
    }

    fn breakpoints_s(&self) -> Vec<f64> {
        let mut times: Vec<f64> = self.thrust.times_s().to_vec();
        for tank in &self.tanks {
            times.extend_from_slice(tank.flow().times_s());
        }
        times.sort_by(f64::total_cmp);
        times.dedup();
        times
    }

    fn nozzle_exit_area_m2(&self) -> f64 {
        self.spec.nozzle_exit_diameter_m.map_or(0.0, |d| 0.25 * std::f64::consts::PI * d * d)
    }

    fn thrust_n(&self, context: &MotorContext) -> Result<f64> {
        let time_s = checked_time_s(context)?;
        Ok(if time_s < 0.0 { 0.0 } else { self.thrust.at(time_s).0 })
    }

    fn state(&self, context: &MotorContext) -> Result<MotorState> {
        let time_s = checked_time_s(context)?;
        let thrust_n = if time_s < 0.0 { 0.0 } else { self.thrust.at(time_s).0 };
        let (parts, mass_flow_kg_s) = self.parts(time_s);
        let whole = combined(&parts).unwrap_or(PartMass { centre_m: 0.5 * self.spec.length_m, ..PartMass::default() });
        Ok(MotorState {
            thrust_n,
            mass_kg: whole.mass_kg,
            mass_flow_kg_s,
            cg_from_forward_end_m: self.spec.length_m - whole.centre_m,
            inertia_axial_kg_m2: whole.axial_kg_m2,
            inertia_transverse_kg_m2: whole.transverse_kg_m2,
        })
    }
}

/// The context's time, refused as a model's error when it is not finite.
fn checked_time_s(context: &MotorContext) -> Result<f64> {
    require_finite("a motor's time since ignition", context.time_s, "s")
        .map_err(|error| HprError::Model(error.to_string()))
}

hpr_api::register_model! {
    Motor, HybridMotor,
    name: "hybrid",
    summary: "a thrust curve with its propellant in tanks drained at their own flow and in fuel grains burnt with the impulse; the centre of mass moves",
    source: "tank feed at a set flow (Sutton & Biblarz, Rocket Propulsion Elements, 9th ed., §6.1, §16.1); grains spent with the impulse (Physics reference §7.3)",
    parameters: [
        Parameter { name: "manufacturer", unit: "-", default: None, summary: "who made it" },
        Parameter { name: "designation", unit: "-", default: None, summary: "its name" },
        Parameter { name: "diameter_m", unit: "m", default: None, summary: "the diameter it takes in its mount" },
        Parameter { name: "length_m", unit: "m", default: None, summary: "from the nozzle exit to its forward end" },
        Parameter { name: "points", unit: "-", default: None, summary: "[time_s, thrust_n] points from ignition" },
        Parameter { name: "dry_mass_kg", unit: "kg", default: None, summary: "all but the propellant (0 when the airframe holds it)" },
        Parameter { name: "dry_cg_m", unit: "m", default: None, summary: "the dry mass's centre forward of the nozzle exit" },
        Parameter { name: "dry_inertia_axial_kg_m2", unit: "kg·m²", default: Some("0"), summary: "the dry mass's axial inertia" },
        Parameter { name: "dry_inertia_transverse_kg_m2", unit: "kg·m²", default: Some("0"), summary: "the dry mass's transverse inertia about its centre" },
        Parameter { name: "tanks", unit: "-", default: Some("[]"), summary: "tanks: name, centre_m, radius_m, height_m, liquid_density_kg_m3, liquid_mass_kg, mass_flow_points" },
        Parameter { name: "grains", unit: "-", default: Some("[]"), summary: "fuel grains: centre_m, outer_radius_m, inner_radius_m, height_m, density_kg_m3" },
        Parameter { name: "delays_s", unit: "s", default: Some("[]"), summary: "ejection delays it is sold with" },
        Parameter { name: "source", unit: "-", default: Some("null"), summary: "where it comes from" },
    ],
    example: HybridMotor::example(),
}

#[cfg(test)]
mod tests;
