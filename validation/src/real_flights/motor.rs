//! The teams' motors as hpr motors, from RocketPy's motor definitions in the notebooks: the
//! thrust file read as RocketPy reads it, cut at the notebook's burn time (or stretched to its
//! reshaped burn and impulse). A solid or generic motor is a thrust-curve motor, its propellant
//! mass from the grains and its length set so hpr's motor, whose centre stays at mid-length,
//! puts the loaded motor's centre where the notebook's is; a hybrid is hpr's hybrid motor
//! ([`super::hybrid`]), its tank and grain where the notebook puts them.

use std::f64::consts::PI;
use std::sync::Arc;

use hpr_api::{HprError, Result};
use hpr_engine::motor::Motor;
use hpr_models::motor::{ThrustCurveMotor, ThrustCurveSpec};
use serde_json::Value;

use super::spec::{read_text, rocketpy_data_dir, RocketSpec};

/// The thrust points of a RocketPy thrust source: a RASP `.eng` whose header may be missing
/// or a two-column CSV (read as hpr reads such files for its users).
pub use hpr_formats::thrust_points::read_thrust_points;

fn thrust_at(points: &[[f64; 2]], t: f64) -> f64 {
    let i = points.partition_point(|p| p[0] < t);
    if i == 0 {
        return points[0][1];
    }
    if i >= points.len() {
        return points[points.len() - 1][1];
    }
    let ([t0, f0], [t1, f1]) = (points[i - 1], points[i]);
    f0 + (f1 - f0) * (t - t0) / (t1 - t0)
}

fn impulse_ns(points: &[[f64; 2]]) -> f64 {
    points.windows(2).map(|w| 0.5 * (w[0][1] + w[1][1]) * (w[1][0] - w[0][0])).sum()
}

/// The curve RocketPy flies: an `.eng`'s implied (0, 0) first, then cut to [0, burn time]
/// (the end point interpolated and kept, the thrust zero after it), or reshaped to a burn time
/// and a total impulse.
pub fn rocketpy_thrust_points(motor: &Value, file: &str, text: &str) -> Result<Vec<[f64; 2]>> {
    let mut points = read_thrust_points(text, file)?;
    if file.ends_with(".eng") && points[0][0] > 0.0 {
        points.insert(0, [0.0, 0.0]);
    }
    if let Some([burn_s, total_ns]) = motor["reshape_thrust_curve"]
        .as_array()
        .map(|a| [a.first().and_then(Value::as_f64).unwrap_or(0.0), a.get(1).and_then(Value::as_f64).unwrap_or(0.0)])
    {
        let (t_first, t_last) = (points[0][0], points[points.len() - 1][0]);
        let time_scale = burn_s / (t_last - t_first);
        let stretched: Vec<[f64; 2]> = points.iter().map(|p| [(p[0] - t_first) * time_scale, p[1]]).collect();
        let thrust_scale = total_ns / impulse_ns(&stretched);
        return Ok(stretched.iter().map(|p| [p[0], p[1] * thrust_scale]).collect());
    }
    if let Some(burn_s) = motor["burn_time"].as_f64() {
        let end = burn_s.min(points[points.len() - 1][0]);
        let start = 0f64.max(points[0][0]);
        let mut cut = vec![[start, thrust_at(&points, start)]];
        cut.extend(points.iter().filter(|p| p[0] > start && p[0] < end));
        cut.push([end, thrust_at(&points, end)]);
        return Ok(cut);
    }
    Ok(points)
}

fn number(motor: &Value, key: &str) -> f64 {
    motor[key].as_f64().unwrap_or(0.0)
}

/// A mass and its distance forward of the nozzle, m.
struct PointMass {
    mass_kg: f64,
    from_nozzle_m: f64,
}

/// The motor's masses at ignition, from RocketPy's definition: (propellant, dry casing).
fn motor_masses(motor: &Value) -> Result<(Vec<PointMass>, PointMass)> {
    let class = motor["class"].as_str().unwrap_or("");
    let sign = if motor["coordinate_system_orientation"].as_str() == Some("combustion_chamber_to_nozzle") {
        -1.0
    } else {
        1.0
    };
    let nozzle = number(motor, "nozzle_position");
    let from_nozzle = |position: f64| (position - nozzle) * sign;
    let grains = || {
        let (outer, inner) = (number(motor, "grain_outer_radius"), number(motor, "grain_initial_inner_radius"));
        let grain_kg = number(motor, "grain_density")
            * PI
            * (outer * outer - inner * inner)
            * number(motor, "grain_initial_height");
        PointMass {
            mass_kg: number(motor, "grain_number") * grain_kg,
            from_nozzle_m: from_nozzle(number(motor, "grains_center_of_mass_position")),
        }
    };
    let dry = |position_key: &str| PointMass {
        mass_kg: number(motor, "dry_mass"),
        from_nozzle_m: from_nozzle(number(motor, position_key)),
    };
    match class {
        "SolidMotor" => Ok((vec![grains()], dry("center_of_dry_mass_position"))),
        "GenericMotor" => {
            let at = from_nozzle(number(motor, "chamber_position"));
            Ok((
                vec![PointMass { mass_kg: number(motor, "propellant_initial_mass"), from_nozzle_m: at }],
                PointMass { mass_kg: number(motor, "dry_mass"), from_nozzle_m: at },
            ))
        }
        "HybridMotor" => {
            let tank = &motor["tank"];
            let liquid_kg = number(tank, "initial_liquid_mass");
            let radius = number(tank, "radius");
            let height = number(tank, "height");
            // The liquid fills the cylinder from its aft end.
            let fill_m = liquid_kg / number(tank, "liquid_density") / (PI * radius * radius);
            let liquid_centre = number(tank, "position") - 0.5 * height + 0.5 * fill_m;
            Ok((
                vec![grains(), PointMass { mass_kg: liquid_kg, from_nozzle_m: from_nozzle(liquid_centre) }],
                dry("center_of_dry_mass_position"),
            ))
        }
        other => Err(HprError::invalid(format!(
            "a RocketPy motor class of SolidMotor, GenericMotor or HybridMotor, got `{other}`"
        ))),
    }
}

/// The rocket's motor as hpr flies it (the notebook's with `notebook`, else with the suite's
/// [`super::spec::FlownMotorSpec`] changes), and its nozzle's position aft of the nose tip, m;
/// with `nozzle_exit`, its exit diameter is the notebook's ([`nozzle_exit_diameter_m`]).
pub fn motor(spec: &RocketSpec, notebook: bool, nozzle_exit: bool) -> Result<(Motor, f64)> {
    let definition = &spec.motor_definition(notebook);
    let file = definition["thrust_source"].as_str().unwrap_or("");
    let text = read_text(&rocketpy_data_dir().join(file))?;
    // A load cell's offset leaves a few negative points at the end of some static fires
    // (Mandioca's last 0.1 s, about 3 N·s of 8800); hpr's thrust is never negative.
    let points: Vec<[f64; 2]> =
        rocketpy_thrust_points(definition, file, &text)?.into_iter().map(|[t, f]| [t, f.max(0.0)]).collect();
    let (propellant, dry) = motor_masses(definition)?;
    let propellant_kg: f64 = propellant.iter().map(|p| p.mass_kg).sum();
    let loaded_kg = propellant_kg + dry.mass_kg;
    let centre_m = (propellant.iter().map(|p| p.mass_kg * p.from_nozzle_m).sum::<f64>()
        + dry.mass_kg * dry.from_nozzle_m)
        / loaded_kg;
    let sign = if definition["coordinate_system_orientation"].as_str() == Some("combustion_chamber_to_nozzle") {
        -1.0
    } else {
        1.0
    };
    // The motor's origin is at the rocket's `motor_origin_m`; its nozzle `nozzle_position` from
    // there, forward when the motor's coordinates run toward its chamber.
    let nozzle_m = spec.motor_origin_m - sign * number(definition, "nozzle_position");
    let designation = file.rsplit('/').next().unwrap_or(file).trim_end_matches(".eng").trim_end_matches(".csv");
    let manufacturer = definition["manufacturer"].as_str().unwrap_or(&spec.team).to_string();
    let exit_m = if nozzle_exit { nozzle_exit_diameter_m(definition, spec.motor_diameter_m) } else { None };
    if definition["class"].as_str() == Some("HybridMotor") {
        let source = format!(
            "RocketPy data/{file} thrust ({} notebook's burn); the dry mass, oxidizer tank and grain as the notebook's HybridMotor places them, forward of the nozzle",
            spec.notebook
        );
        let from_nozzle = |position: f64| (position - number(definition, "nozzle_position")) * sign;
        let identity = [manufacturer, designation.to_string(), source];
        let motor =
            super::hybrid::hybrid_motor(definition, points, from_nozzle, identity, spec.motor_diameter_m, exit_m)?;
        return Ok((motor, nozzle_m));
    }
    let model = ThrustCurveMotor::new(ThrustCurveSpec {
        manufacturer,
        designation: designation.to_string(),
        diameter_m: spec.motor_diameter_m,
        length_m: 2.0 * centre_m,
        delays_s: vec![],
        propellant_mass_kg: propellant_kg,
        total_mass_kg: loaded_kg,
        points,
        source: Some(format!(
            "RocketPy data/{file} thrust ({} notebook's burn); masses from the notebook's motor; length set to place the loaded motor's centre as the notebook's",
            spec.notebook
        )),
        nozzle_exit_diameter_m: exit_m,
    })?;
    Ok((Motor::new(Arc::new(model), None)?, nozzle_m))
}

/// The nozzle exit's diameter, m: twice the notebook's `nozzle_radius`, where it gives one that
/// fits in the casing (Bella Lui's 88.9 mm exit on a 54 mm motor cannot be the motor's, so its
/// thrust is flown as measured).
fn nozzle_exit_diameter_m(definition: &Value, casing_diameter_m: f64) -> Option<f64> {
    let exit_m = 2.0 * definition["nozzle_radius"].as_f64()?;
    (exit_m > 0.0 && exit_m <= casing_diameter_m).then_some(exit_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_eng_with_its_header_in_a_comment_reads() {
        let text = ";L1395-BS 75 621 0 2.475 4.323 CTI \n0.02 100\n0.04 1400\n3.45 0";
        let points = read_thrust_points(text, "x.eng").unwrap();
        assert_eq!(points, vec![[0.02, 100.0], [0.04, 1400.0], [3.45, 0.0]]);
        let with_header = "; c\nK828FJ  54.0 579.00 6-10-14-18 1.45000 2.25500 AT\n   0.01    1112.06 \n 2.5 0.0\n";
        assert_eq!(read_thrust_points(with_header, "k.eng").unwrap(), vec![[0.01, 1112.06], [2.5, 0.0]]);
        assert!(read_thrust_points("0,1\n1,2\nbad line here\n", "c.csv").is_err());
    }

    #[test]
    fn a_burn_time_cuts_the_curve_as_rocketpy_does() {
        let motor = serde_json::json!({"burn_time": 1.5});
        let points = rocketpy_thrust_points(&motor, "m.csv", "0,10\n1,20\n2,30\n3,0\n").unwrap();
        assert_eq!(points, vec![[0.0, 10.0], [1.0, 20.0], [1.5, 25.0]]);
        let reshaped = serde_json::json!({"reshape_thrust_curve": [4.0, 100.0]});
        let points = rocketpy_thrust_points(&reshaped, "m.csv", "0,10\n1,20\n2,0\n").unwrap();
        assert!((impulse_ns(&points) - 100.0).abs() < 1e-9);
        assert_eq!(points[2][0], 4.0);
    }
}
