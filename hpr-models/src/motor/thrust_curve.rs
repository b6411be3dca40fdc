//! The thrust-curve motor: a solid (or any) motor given by its thrust against time and its
//! loaded and propellant masses, as RASP `.eng` and RockSim `.rse` files describe one.

use hpr_api::{
    require_finite, require_non_negative, require_positive, HprError, Motor, MotorContext, MotorInfo, MotorState,
    Parameter, Result,
};
use serde::{Deserialize, Serialize};

use super::impulse_class::impulse_class;
use super::mass_model::MotorMassModel;

/// What a thrust-curve motor is made from: the facts a motor file gives, in SI units.
///
/// `points` are `[time_s, thrust_n]` pairs with increasing times from ignition. A curve that
/// does not start at 0 s gets a `(0 s, 0 N)` point put in front of it, as the RASP format
/// implies one (Physics reference §7.1); the motor's [`ThrustCurveMotor::spec`] holds the curve with
/// that point. After the last point the motor is burnt out and gives no thrust.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrustCurveSpec {
    /// Manufacturer, as the file gives it (`CTI`, `AeroTech`).
    pub manufacturer: String,
    /// Designation, as the file gives it (`168-H54-WH_LB-10A`, `H54`).
    pub designation: String,
    /// Casing diameter, m.
    pub diameter_m: f64,
    /// Casing length, m.
    pub length_m: f64,
    /// The ejection delays it is sold with, s (empty when plugged or none given).
    #[serde(default)]
    pub delays_s: Vec<f64>,
    /// Propellant mass at ignition, kg.
    pub propellant_mass_kg: f64,
    /// Loaded mass at ignition (casing, hardware and propellant), kg.
    pub total_mass_kg: f64,
    /// `[time_s, thrust_n]` points of the thrust curve.
    pub points: Vec<[f64; 2]>,
    /// Where the curve comes from (a file name), if known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// The nozzle exit's diameter, m, when known: the thrust then gains what the air's lower
    /// pressure adds to the curve's ([`super::ambient_pressure_thrust_n`]); unknown, the curve
    /// is flown as measured. Motor files do not give it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nozzle_exit_diameter_m: Option<f64>,
}

/// A motor whose thrust is interpolated linearly on a curve of points and whose propellant
/// burns in proportion to the impulse delivered.
///
/// Model (Physics reference §7.3, the constant effective exhaust velocity rule OpenRocket's motor
/// loaders and RocketPy's `SolidMotor` use): with `I(t) = ∫₀ᵗ T dt` over the linearly
/// interpolated curve (exact trapezoids) and `I_tot` its value at burnout, the propellant left
/// is `m_p(t) = m_p0 (1 − I(t)/I_tot)` and the mass flow is `ṁ = T(t) m_p0 / I_tot`, that is
/// `T / v_e` with `v_e = I_tot / m_p0`. The casing and propellant are placed and given inertia
/// by [`MotorMassModel`]. Valid for the curve as given: before 0 s the motor is unlit and full,
/// from the last point on it is burnt out (no thrust, casing mass only).
///
/// [`Motor::state`] finds the curve segment by binary search and reads the impulse delivered
/// from a table of cumulative impulse made once, so one call costs a few comparisons.
///
/// The motor serializes as its [`ThrustCurveSpec`] and is rebuilt (and checked) from it.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "ThrustCurveSpec", into = "ThrustCurveSpec")]
pub struct ThrustCurveMotor {
    spec: ThrustCurveSpec,
    info: MotorInfo,
    times_s: Vec<f64>,
    thrusts_n: Vec<f64>,
    /// Impulse delivered from ignition to each point, N·s.
    cumulative_impulse_ns: Vec<f64>,
    /// dT/dt of the segment starting at each point (the last is 0), N/s, divided once here so
    /// a look-up only multiplies.
    slopes_n_s: Vec<f64>,
    /// m_p0 / I_tot, kg/(N·s): propellant burnt per unit impulse (1 / v_e).
    propellant_per_impulse_kg_ns: f64,
    peak_thrust_n: f64,
    mass_model: MotorMassModel,
}

impl ThrustCurveMotor {
    /// Checks `spec` and builds the motor.
    ///
    /// Refused: a non-finite or non-positive diameter, length or mass; a propellant mass not
    /// below the loaded mass; a negative or non-finite delay; a curve without points, with a
    /// time that is negative, non-finite or not after the one before it, with a thrust that is
    /// negative or non-finite, or that delivers no impulse.
    pub fn new(mut spec: ThrustCurveSpec) -> Result<Self> {
        if spec.designation.trim().is_empty() {
            return Err(HprError::invalid("a motor's designation must not be empty, got an empty text"));
        }
        require_positive("a motor's diameter_m", spec.diameter_m, "m")?;
        require_positive("a motor's length_m", spec.length_m, "m")?;
        require_positive("a motor's propellant_mass_kg", spec.propellant_mass_kg, "kg")?;
        require_positive("a motor's total_mass_kg", spec.total_mass_kg, "kg")?;
        at_most("a motor's diameter_m", spec.diameter_m, MAX_DIAMETER_M, "m")?;
        at_most("a motor's length_m", spec.length_m, MAX_LENGTH_M, "m")?;
        at_most("a motor's total_mass_kg", spec.total_mass_kg, MAX_MASS_KG, "kg")?;
        if let Some(&[time_s, thrust_n]) = spec.points.iter().find(|[_, thrust_n]| *thrust_n > MAX_THRUST_N) {
            at_most(&format!("a motor's thrust at {time_s} s"), thrust_n, MAX_THRUST_N, "N")?;
        }
        // A motor may be all propellant: a team's motor whose casing is counted in the airframe's
        // mass (RocketPy's examples give such motors a dry mass of zero).
        if spec.propellant_mass_kg > spec.total_mass_kg {
            return Err(HprError::invalid(format!(
                "a motor's propellant mass must be at most its loaded mass, got {} kg of propellant in {} kg",
                spec.propellant_mass_kg, spec.total_mass_kg
            )));
        }
        for delay_s in &spec.delays_s {
            require_non_negative("a motor's ejection delay", *delay_s, "s")?;
        }
        if let Some(exit_m) = spec.nozzle_exit_diameter_m {
            require_positive("a motor's nozzle_exit_diameter_m", exit_m, "m")?;
            if exit_m > spec.diameter_m {
                return Err(HprError::invalid(format!(
                    "a motor's nozzle_exit_diameter_m must be at most its casing's diameter, {} m, got {} m",
                    spec.diameter_m, exit_m
                )));
            }
        }
        check_points(&spec.points)?;
        if spec.points[0][0] > 0.0 {
            spec.points.insert(0, [0.0, 0.0]);
        }

        let times_s: Vec<f64> = spec.points.iter().map(|p| p[0]).collect();
        let thrusts_n: Vec<f64> = spec.points.iter().map(|p| p[1]).collect();
        let mut cumulative_impulse_ns = Vec::with_capacity(times_s.len());
        let mut impulse_ns = 0.0;
        cumulative_impulse_ns.push(0.0);
        for i in 1..times_s.len() {
            impulse_ns += 0.5 * (thrusts_n[i] + thrusts_n[i - 1]) * (times_s[i] - times_s[i - 1]);
            cumulative_impulse_ns.push(impulse_ns);
        }
        if !(impulse_ns > 0.0 && impulse_ns.is_finite()) {
            return Err(HprError::invalid(format!(
                "a motor's thrust curve must deliver some impulse, got {impulse_ns} N·s"
            )));
        }
        let peak_thrust_n = thrusts_n.iter().copied().fold(0.0, f64::max);
        let slopes_n_s = times_s
            .windows(2)
            .zip(thrusts_n.windows(2))
            .map(|(t, f)| (f[1] - f[0]) / (t[1] - t[0]))
            .chain([0.0])
            .collect();
        let propellant_per_impulse_kg_ns = spec.propellant_mass_kg / impulse_ns;
        let burn_time_s = times_s[times_s.len() - 1];

        let info = MotorInfo {
            manufacturer: spec.manufacturer.clone(),
            designation: spec.designation.clone(),
            diameter_m: spec.diameter_m,
            length_m: spec.length_m,
            delays_s: spec.delays_s.clone(),
            propellant_mass_kg: spec.propellant_mass_kg,
            total_mass_kg: spec.total_mass_kg,
            total_impulse_ns: impulse_ns,
            burn_time_s,
        };
        let mass_model = MotorMassModel {
            casing_mass_kg: spec.total_mass_kg - spec.propellant_mass_kg,
            radius_m: 0.5 * spec.diameter_m,
            length_m: spec.length_m,
        };
        Ok(Self {
            spec,
            info,
            times_s,
            thrusts_n,
            cumulative_impulse_ns,
            slopes_n_s,
            propellant_per_impulse_kg_ns,
            peak_thrust_n,
            mass_model,
        })
    }

    /// The motor scaled as a Monte Carlo draws it: `impulse_scale` multiplies the thrust and
    /// the propellant mass (the casing stays), `burn_time_scale` stretches time while dividing
    /// thrust by the same factor, so the impulse is unchanged by it. Both must be above zero.
    pub fn scaled(&self, impulse_scale: f64, burn_time_scale: f64) -> Result<Self> {
        require_positive("a motor's impulse scale", impulse_scale, "")?;
        require_positive("a motor's burn time scale", burn_time_scale, "")?;
        let mut spec = self.spec.clone();
        let casing_mass_kg = spec.total_mass_kg - spec.propellant_mass_kg;
        spec.propellant_mass_kg *= impulse_scale;
        spec.total_mass_kg = casing_mass_kg + spec.propellant_mass_kg;
        let thrust_scale = impulse_scale / burn_time_scale;
        for point in &mut spec.points {
            point[0] *= burn_time_scale;
            point[1] *= thrust_scale;
        }
        Self::new(spec)
    }

    /// The same motor sold with other ejection delays, s.
    pub fn with_delays(&self, delays_s: Vec<f64>) -> Result<Self> {
        let mut spec = self.spec.clone();
        spec.delays_s = delays_s;
        Self::new(spec)
    }

    /// What the motor is (also [`Motor::info`], here without the trait in scope).
    pub fn info(&self) -> &MotorInfo {
        &self.info
    }

    /// The facts it was built from, with the `(0, 0)` point in front if it was added.
    pub fn spec(&self) -> &ThrustCurveSpec {
        &self.spec
    }

    /// The thrust curve's `[time_s, thrust_n]` points, from 0 s.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.spec.points
    }

    /// Total impulse, N·s.
    pub fn total_impulse_ns(&self) -> f64 {
        self.info.total_impulse_ns
    }

    /// From ignition to the last point, s.
    pub fn burn_time_s(&self) -> f64 {
        self.info.burn_time_s
    }

    /// Total impulse over burn time, N (not NFPA 1125's average over the time above 5 % of
    /// peak, whose rule is unconfirmed at its source: Physics reference §7.4).
    pub fn average_thrust_n(&self) -> f64 {
        self.info.total_impulse_ns / self.info.burn_time_s
    }

    /// The highest thrust on the curve, N.
    pub fn peak_thrust_n(&self) -> f64 {
        self.peak_thrust_n
    }

    /// The letter class of its total impulse (`H`).
    pub fn impulse_class(&self) -> &'static str {
        impulse_class(self.info.total_impulse_ns)
    }

    /// The effective exhaust velocity `I_tot / m_p0`, m/s.
    pub fn exhaust_velocity_m_s(&self) -> f64 {
        self.info.total_impulse_ns / self.info.propellant_mass_kg
    }

    /// Where its curve comes from, if known.
    pub fn source(&self) -> Option<&str> {
        self.spec.source.as_deref()
    }

    /// The casing and propellant model its mass properties come from.
    pub fn mass_model(&self) -> MotorMassModel {
        self.mass_model
    }

    /// Thrust at `time_s` since ignition, N (zero before 0 s and from the last point on).
    pub fn thrust_n(&self, time_s: f64) -> f64 {
        match self.segment(time_s) {
            Some(i) => self.thrust_in_segment(i, time_s),
            None => 0.0,
        }
    }

    /// Impulse delivered from ignition to `time_s`, N·s.
    pub fn impulse_delivered_ns(&self, time_s: f64) -> f64 {
        if time_s <= 0.0 {
            return 0.0;
        }
        match self.segment(time_s) {
            Some(i) => {
                let thrust_n = self.thrust_in_segment(i, time_s);
                self.cumulative_impulse_ns[i] + 0.5 * (self.thrusts_n[i] + thrust_n) * (time_s - self.times_s[i])
            }
            None => self.info.total_impulse_ns,
        }
    }

    /// The index `i` of the segment `[t_i, t_i+1)` holding `time_s`, or `None` before ignition
    /// and from burnout on.
    fn segment(&self, time_s: f64) -> Option<usize> {
        if time_s < 0.0 || time_s >= self.info.burn_time_s {
            return None;
        }
        // times_s[0] is 0 ≤ time_s < the last time, so the count of times ≤ time_s is in 1..len.
        Some(self.times_s.partition_point(|&t| t <= time_s) - 1)
    }

    fn thrust_in_segment(&self, i: usize, time_s: f64) -> f64 {
        self.thrusts_n[i] + self.slopes_n_s[i] * (time_s - self.times_s[i])
    }

    /// A small motor of hpr's own (not a real one), the registry's example.
    pub fn example() -> Self {
        Self::new(ThrustCurveSpec {
            manufacturer: "hpr".into(),
            designation: "H100-example".into(),
            diameter_m: 0.029,
            length_m: 0.2,
            delays_s: vec![6.0, 10.0],
            propellant_mass_kg: 0.1,
            total_mass_kg: 0.2,
            points: vec![[0.05, 150.0], [0.3, 110.0], [1.4, 90.0], [1.8, 0.0]],
            source: Some("hpr's own example".into()),
            nozzle_exit_diameter_m: None,
        })
        .expect("the example motor's spec is valid")
    }
}

/// The largest motor a curve may describe. No solid motor ever flown comes near: the Space
/// Launch System's five-segment boosters are 3.7 m across, 54 m long, 730 t loaded and give
/// 16 MN (NASA SLS fact sheet). A larger figure is a unit mistaken (millimetres for metres) or a
/// damaged file, and is refused where it enters, by name, before it reaches the flight.
const MAX_DIAMETER_M: f64 = 10.0;
/// See [`MAX_DIAMETER_M`].
const MAX_LENGTH_M: f64 = 100.0;
/// See [`MAX_DIAMETER_M`].
const MAX_MASS_KG: f64 = 2e6;
/// See [`MAX_DIAMETER_M`].
const MAX_THRUST_N: f64 = 1e8;

/// `value` if it is at most `bound`, else an error naming it.
fn at_most(name: &str, value: f64, bound: f64, unit: &str) -> Result<f64> {
    if value <= bound {
        Ok(value)
    } else {
        Err(HprError::invalid(format!(
            "{name} must be at most {} {unit}, larger than any motor flown, got {} {unit}",
            hpr_api::readable_number(bound),
            hpr_api::readable_number(value)
        )))
    }
}

fn check_points(points: &[[f64; 2]]) -> Result<()> {
    if points.is_empty() {
        return Err(HprError::invalid("a motor's thrust curve needs at least one point, got none"));
    }
    let mut previous_s = f64::NEG_INFINITY;
    for (index, [time_s, thrust_n]) in points.iter().copied().enumerate() {
        let number = index + 1;
        require_non_negative(&format!("thrust point {number}'s time"), time_s, "s")?;
        require_non_negative(&format!("thrust point {number}'s thrust"), thrust_n, "N")?;
        if time_s <= previous_s {
            return Err(HprError::invalid(format!(
                "thrust point {number}: expected a time after the previous point's {previous_s} s, got {time_s} s"
            )));
        }
        previous_s = time_s;
    }
    Ok(())
}

/// The context's time, refused as a model's error when it is not finite.
fn checked_time_s(context: &MotorContext) -> Result<f64> {
    require_finite("a motor's time since ignition", context.time_s, "s")
        .map_err(|error| HprError::Model(error.to_string()))
}

impl TryFrom<ThrustCurveSpec> for ThrustCurveMotor {
    type Error = HprError;

    fn try_from(spec: ThrustCurveSpec) -> Result<Self> {
        Self::new(spec)
    }
}

impl From<ThrustCurveMotor> for ThrustCurveSpec {
    fn from(motor: ThrustCurveMotor) -> Self {
        motor.spec
    }
}

#[typetag::serde(name = "thrust_curve")]
impl Motor for ThrustCurveMotor {
    fn info(&self) -> &MotorInfo {
        &self.info
    }

    fn scaled(&self, impulse_scale: f64, burn_time_scale: f64) -> Result<std::sync::Arc<dyn Motor>> {
        Ok(std::sync::Arc::new(ThrustCurveMotor::scaled(self, impulse_scale, burn_time_scale)?))
    }

    fn breakpoints_s(&self) -> Vec<f64> {
        self.times_s.clone()
    }

    fn nozzle_exit_area_m2(&self) -> f64 {
        self.spec.nozzle_exit_diameter_m.map_or(0.0, |d| 0.25 * std::f64::consts::PI * d * d)
    }

    // The propellant burns with the thrust, which is continuous, so the inertia's rate is too.
    fn inertia_rate_may_be_reused(&self) -> bool {
        true
    }

    fn thrust_n(&self, context: &MotorContext) -> Result<f64> {
        let time_s = checked_time_s(context)?;
        Ok(match self.segment(time_s) {
            Some(i) => self.thrust_in_segment(i, time_s),
            None => 0.0,
        })
    }

    fn state(&self, context: &MotorContext) -> Result<MotorState> {
        let time_s = checked_time_s(context)?;
        let propellant_0_kg = self.info.propellant_mass_kg;
        let (thrust_n, propellant_kg) = match self.segment(time_s) {
            Some(i) => {
                let thrust_n = self.thrust_in_segment(i, time_s);
                let impulse_ns =
                    self.cumulative_impulse_ns[i] + 0.5 * (self.thrusts_n[i] + thrust_n) * (time_s - self.times_s[i]);
                // Rounding can take the burnt mass a hair past the load near burnout; no
                // propellant is negative.
                (thrust_n, (propellant_0_kg - impulse_ns * self.propellant_per_impulse_kg_ns).max(0.0))
            }
            None if time_s < 0.0 => (0.0, propellant_0_kg),
            None => (0.0, 0.0),
        };
        let mass = self.mass_model.properties(propellant_kg);
        Ok(MotorState {
            thrust_n,
            mass_kg: mass.mass_kg,
            mass_flow_kg_s: thrust_n * self.propellant_per_impulse_kg_ns,
            cg_from_forward_end_m: mass.cg_from_forward_end_m,
            inertia_axial_kg_m2: mass.inertia_axial_kg_m2,
            inertia_transverse_kg_m2: mass.inertia_transverse_kg_m2,
        })
    }
}

hpr_api::register_model! {
    Motor, ThrustCurveMotor,
    name: "thrust_curve",
    summary: "thrust interpolated linearly on a curve of points, propellant burnt in proportion to impulse delivered",
    source: "RASP .eng / RockSim .rse conventions (ThrustCurve.org); mass from impulse at constant exhaust velocity (Physics reference §7.3)",
    parameters: [
        Parameter { name: "manufacturer", unit: "-", default: None, summary: "the manufacturer, as the file gives it" },
        Parameter { name: "designation", unit: "-", default: None, summary: "the designation, as the file gives it" },
        Parameter { name: "diameter_m", unit: "m", default: None, summary: "casing diameter" },
        Parameter { name: "length_m", unit: "m", default: None, summary: "casing length" },
        Parameter { name: "delays_s", unit: "s", default: Some("[]"), summary: "ejection delays it is sold with" },
        Parameter { name: "propellant_mass_kg", unit: "kg", default: None, summary: "propellant mass at ignition" },
        Parameter { name: "total_mass_kg", unit: "kg", default: None, summary: "loaded mass at ignition" },
        Parameter { name: "points", unit: "-", default: None, summary: "[time_s, thrust_n] points from ignition" },
        Parameter { name: "source", unit: "-", default: Some("null"), summary: "where the curve comes from" },
    ],
    example: ThrustCurveMotor::example(),
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Cesaroni M1670 of RocketPy's `data/motors/cesaroni/Cesaroni_M1670.eng` (a RASP file
    /// from ThrustCurve.org), its 15 points written out here.
    fn m1670_spec() -> ThrustCurveSpec {
        ThrustCurveSpec {
            manufacturer: "CTI".into(),
            designation: "M1670-BS".into(),
            diameter_m: 0.075,
            length_m: 0.757,
            delays_s: vec![0.0],
            propellant_mass_kg: 3.101,
            total_mass_kg: 5.231,
            points: vec![
                [0.055, 100.0],
                [0.092, 1500.0],
                [0.1, 2000.0],
                [0.15, 2200.0],
                [0.2, 1800.0],
                [0.5, 1950.0],
                [1.0, 2034.0],
                [1.5, 2000.0],
                [2.0, 1900.0],
                [2.5, 1760.0],
                [2.9, 1700.0],
                [3.0, 1650.0],
                [3.3, 530.0],
                [3.4, 350.0],
                [3.9, 0.0],
            ],
            source: Some("Cesaroni_M1670.eng".into()),
            nozzle_exit_diameter_m: None,
        }
    }

    fn state(motor: &ThrustCurveMotor, time_s: f64) -> MotorState {
        motor.state(&MotorContext { time_s }).unwrap()
    }

    #[test]
    fn m1670_impulse_and_propellant_match_the_reference_sheet() {
        // Physics reference §7.3, computed from the same 16 points (with the implied (0, 0)), printed
        // to 0.01: half a unit of rounding is the tolerance.
        let motor = ThrustCurveMotor::new(m1670_spec()).unwrap();
        assert_eq!(motor.points().len(), 16);
        assert!((motor.total_impulse_ns() - 6026.35).abs() < 0.005);
        assert!((motor.burn_time_s() - 3.9).abs() < 1e-12);
        assert!((motor.average_thrust_n() - 1545.22).abs() < 0.005);
        assert!((motor.peak_thrust_n() - 2200.0).abs() < 1e-12);
        assert!((motor.exhaust_velocity_m_s() - 1943.36).abs() < 0.005);
        assert_eq!(motor.impulse_class(), "M");
        let casing_kg = 5.231 - 3.101;
        for (time_s, propellant_kg) in [(0.5, 2.68221), (1.0, 2.16970), (2.0, 1.14904), (3.0, 0.23593)] {
            let mass_kg = state(&motor, time_s).mass_kg;
            assert!((mass_kg - casing_kg - propellant_kg).abs() < 1e-5, "at {time_s} s: {mass_kg} kg");
        }
    }

    #[test]
    fn the_thrust_alone_is_the_states_bit_for_bit_and_refuses_the_same_times() {
        let motor = ThrustCurveMotor::new(m1670_spec()).unwrap();
        let mut time_s = -0.5;
        while time_s < 4.5 {
            let alone = Motor::thrust_n(&motor, &MotorContext { time_s }).unwrap();
            assert_eq!(alone.to_bits(), state(&motor, time_s).thrust_n.to_bits(), "at {time_s} s");
            time_s += 0.0137;
        }
        for time_s in [0.0, 0.055, 3.9, f64::MIN_POSITIVE] {
            assert_eq!(Motor::thrust_n(&motor, &MotorContext { time_s }).unwrap(), state(&motor, time_s).thrust_n);
        }
        let refused = Motor::thrust_n(&motor, &MotorContext { time_s: f64::NAN }).unwrap_err().to_string();
        assert_eq!(refused, motor.state(&MotorContext { time_s: f64::NAN }).unwrap_err().to_string());
    }

    #[test]
    fn total_impulse_is_the_area_under_the_curve() {
        let motor = ThrustCurveMotor::example();
        // Triangle 0..0.05 s, then three trapezoids.
        let expected_ns =
            0.5 * 150.0 * 0.05 + 0.5 * (150.0 + 110.0) * 0.25 + 0.5 * (110.0 + 90.0) * 1.1 + 0.5 * 90.0 * 0.4;
        assert!((motor.total_impulse_ns() - expected_ns).abs() < 1e-9);
        assert!((motor.impulse_delivered_ns(10.0) - expected_ns).abs() < 1e-9);
    }

    #[test]
    fn thrust_is_linear_between_points_and_zero_outside_the_burn() {
        let motor = ThrustCurveMotor::example();
        assert_eq!(motor.thrust_n(-0.1), 0.0);
        assert!((motor.thrust_n(0.025) - 75.0).abs() < 1e-9);
        assert!((motor.thrust_n(0.05) - 150.0).abs() < 1e-9);
        assert!((motor.thrust_n(0.85) - 100.0).abs() < 1e-9);
        assert!((motor.thrust_n(1.6) - 45.0).abs() < 1e-9);
        assert_eq!(motor.thrust_n(1.8), 0.0);
        assert_eq!(motor.thrust_n(5.0), 0.0);
    }

    #[test]
    fn mass_is_full_before_ignition_and_casing_at_burnout() {
        let motor = ThrustCurveMotor::new(m1670_spec()).unwrap();
        let before = state(&motor, -1.0);
        assert_eq!(before.mass_kg, 5.231);
        assert_eq!(before.thrust_n, 0.0);
        assert_eq!(before.mass_flow_kg_s, 0.0);
        let burnt = state(&motor, 3.9);
        assert!((burnt.mass_kg - (5.231 - 3.101)).abs() < 1e-12);
        assert_eq!(burnt.mass_flow_kg_s, 0.0);
        let late = state(&motor, 100.0);
        assert_eq!(late.mass_kg, burnt.mass_kg);
        assert_eq!(late.inertia_transverse_kg_m2, burnt.inertia_transverse_kg_m2);
        assert!(late.inertia_transverse_kg_m2 < before.inertia_transverse_kg_m2);
        assert!((late.cg_from_forward_end_m - 0.757 / 2.0).abs() < 1e-12);
    }

    #[test]
    fn mass_flow_is_the_rate_the_mass_falls() {
        let motor = ThrustCurveMotor::new(m1670_spec()).unwrap();
        // Within a segment the propellant left is quadratic in time, so a central difference
        // is exact but for rounding (about 1e-9 of the flow with this step).
        let step_s = 1e-6;
        for time_s in [0.07, 0.3, 1.2, 2.95, 3.35] {
            let ahead = state(&motor, time_s + step_s).mass_kg;
            let behind = state(&motor, time_s - step_s).mass_kg;
            let slope = (behind - ahead) / (2.0 * step_s);
            let flow = state(&motor, time_s).mass_flow_kg_s;
            assert!((slope - flow).abs() < 1e-7 * flow, "at {time_s} s: slope {slope}, flow {flow}");
        }
    }

    #[test]
    fn a_curve_from_zero_keeps_its_first_point() {
        let mut spec = m1670_spec();
        spec.points.insert(0, [0.0, 40.0]);
        let motor = ThrustCurveMotor::new(spec).unwrap();
        assert_eq!(motor.points().len(), 16);
        assert_eq!(motor.points()[0], [0.0, 40.0]);
        assert!((motor.thrust_n(0.0) - 40.0).abs() < 1e-12);
    }

    #[test]
    fn impulse_scale_scales_impulse_and_propellant() {
        let motor = ThrustCurveMotor::new(m1670_spec()).unwrap();
        let scaled = motor.scaled(1.1, 1.0).unwrap();
        assert!((scaled.total_impulse_ns() / motor.total_impulse_ns() - 1.1).abs() < 1e-12);
        assert!((scaled.info().propellant_mass_kg - 3.101 * 1.1).abs() < 1e-12);
        let casing_kg = 5.231 - 3.101;
        assert!((scaled.info().total_mass_kg - casing_kg - 3.101 * 1.1).abs() < 1e-12);
        assert_eq!(scaled.burn_time_s(), motor.burn_time_s());
        // Same exhaust velocity: the propellant scales with the impulse.
        assert!((scaled.exhaust_velocity_m_s() - motor.exhaust_velocity_m_s()).abs() < 1e-9);
    }

    #[test]
    fn burn_time_scale_stretches_time_at_the_same_impulse() {
        let motor = ThrustCurveMotor::new(m1670_spec()).unwrap();
        let scaled = motor.scaled(1.0, 1.25).unwrap();
        assert!((scaled.total_impulse_ns() - motor.total_impulse_ns()).abs() < 1e-9);
        assert!((scaled.burn_time_s() - 3.9 * 1.25).abs() < 1e-12);
        assert!((scaled.thrust_n(1.25) - motor.thrust_n(1.0) / 1.25).abs() < 1e-9);
        assert_eq!(scaled.info().total_mass_kg, motor.info().total_mass_kg);
        assert!(motor.scaled(0.0, 1.0).is_err());
        assert!(motor.scaled(1.0, f64::NAN).is_err());
    }

    #[test]
    fn bad_specs_are_refused_with_what_was_found() {
        let mut spec = m1670_spec();
        spec.points[3][0] = 0.09;
        let error = ThrustCurveMotor::new(spec).unwrap_err().to_string();
        assert_eq!(error, "thrust point 4: expected a time after the previous point's 0.1 s, got 0.09 s");

        let mut spec = m1670_spec();
        spec.points[2][1] = -5.0;
        let error = ThrustCurveMotor::new(spec).unwrap_err().to_string();
        assert_eq!(error, "thrust point 3's thrust must be a finite number, zero or more, got -5 N");

        let mut spec = m1670_spec();
        spec.propellant_mass_kg = 6.0;
        let error = ThrustCurveMotor::new(spec).unwrap_err().to_string();
        assert_eq!(
            error,
            "a motor's propellant mass must be at most its loaded mass, got 6 kg of propellant in 5.231 kg"
        );

        let mut spec = m1670_spec();
        spec.points = vec![[0.5, 0.0], [1.0, 0.0]];
        let error = ThrustCurveMotor::new(spec).unwrap_err().to_string();
        assert_eq!(error, "a motor's thrust curve must deliver some impulse, got 0 N·s");

        let mut spec = m1670_spec();
        spec.points.clear();
        assert!(ThrustCurveMotor::new(spec).is_err());

        let mut spec = m1670_spec();
        spec.diameter_m = 0.0;
        let error = ThrustCurveMotor::new(spec).unwrap_err().to_string();
        assert_eq!(error, "a motor's diameter_m must be a finite number above zero, got 0 m");
    }

    #[test]
    fn a_motor_may_be_all_propellant() {
        let mut spec = m1670_spec();
        spec.total_mass_kg = spec.propellant_mass_kg;
        let motor = ThrustCurveMotor::new(spec).unwrap();
        let empty = motor.mass_model().properties(0.0);
        assert_eq!(empty.mass_kg, 0.0);
        assert_eq!(empty.inertia_transverse_kg_m2, 0.0);
    }

    #[test]
    fn a_nan_time_is_an_error_not_a_state() {
        let motor = ThrustCurveMotor::example();
        assert!(motor.state(&MotorContext { time_s: f64::NAN }).is_err());
    }

    #[test]
    fn round_trips_through_its_typetag_json() {
        let motor: Box<dyn Motor> = Box::new(ThrustCurveMotor::new(m1670_spec()).unwrap());
        let json = serde_json::to_value(&motor).unwrap();
        assert_eq!(json["model"], "thrust_curve");
        assert_eq!(json["designation"], "M1670-BS");
        let back: Box<dyn Motor> = serde_json::from_value(json).unwrap();
        assert_eq!(back.info(), motor.info());
        for time_s in [0.0, 0.7, 3.2, 4.0] {
            let context = MotorContext { time_s };
            assert_eq!(back.state(&context).unwrap(), motor.state(&context).unwrap());
        }
    }

    #[test]
    fn json_that_breaks_the_rules_is_refused() {
        let mut json = serde_json::to_value(m1670_spec()).unwrap();
        json["total_mass_kg"] = serde_json::json!(1.0);
        json["model"] = serde_json::json!("thrust_curve");
        let error = serde_json::from_value::<Box<dyn Motor>>(json).unwrap_err().to_string();
        assert!(error.contains("propellant mass must be at most its loaded mass"), "{error}");
    }

    #[test]
    fn the_registry_builds_it_by_name() {
        let descriptor = hpr_api::find_model(hpr_api::ModelKind::Motor, "thrust_curve").unwrap();
        let built = (descriptor.build)((descriptor.example)()).unwrap();
        match built {
            hpr_api::AnyModel::Motor(motor) => assert_eq!(motor.info().designation, "H100-example"),
            other => panic!("expected a motor, got a {}", other.kind()),
        }
    }
}
