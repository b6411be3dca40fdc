use super::*;
use crate::motor::{ThrustCurveMotor, ThrustCurveSpec};

/// A hybrid laid out as Aerospace Team Graz's Halcyon motor is in RocketPy's example notebook
/// (its dry mass, tank and grain), with a flat 2 kN thrust for 5 s in place of the hot-fire file.
fn halcyon_like() -> HybridSpec {
    HybridSpec {
        manufacturer: "test".into(),
        designation: "halcyon-like".into(),
        diameter_m: 0.106,
        length_m: 1.1,
        delays_s: Vec::new(),
        points: vec![[0.0, 2000.0], [5.0, 2000.0]],
        dry_mass_kg: 10.67,
        dry_cg_m: 0.78,
        dry_inertia_axial_kg_m2: 0.026,
        dry_inertia_transverse_kg_m2: 1.668,
        tanks: vec![TankSpec {
            name: "oxidizer".into(),
            centre_m: 0.93475,
            radius_m: 0.07,
            height_m: 0.32,
            liquid_density_kg_m3: 960.0,
            liquid_mass_kg: 4.2,
            mass_flow_points: vec![[0.0, 0.84], [5.0, 0.84]],
        }],
        grains: vec![GrainSpec {
            centre_m: 0.385,
            outer_radius_m: 0.043,
            inner_radius_m: 0.0225,
            height_m: 0.31,
            density_kg_m3: 920.0,
        }],
        source: None,
        nozzle_exit_diameter_m: None,
    }
}

fn state(motor: &HybridMotor, time_s: f64) -> MotorState {
    Motor::state(motor, &MotorContext { time_s }).unwrap()
}

#[test]
fn the_tank_drains_at_its_flow_and_the_grain_with_the_impulse() {
    let motor = HybridMotor::new(halcyon_like()).unwrap();
    let grain_kg = motor.spec().grains[0].initial_mass_kg();
    assert!((motor.info().propellant_mass_kg - 4.2 - grain_kg).abs() < 1e-12);
    assert!((motor.info().total_mass_kg - 10.67 - 4.2 - grain_kg).abs() < 1e-12);
    assert!((motor.info().total_impulse_ns - 10_000.0).abs() < 1e-9);
    for (time_s, burnt) in [(1.0, 0.2), (2.5, 0.5), (4.0, 0.8)] {
        let expected = 10.67 + 4.2 * (1.0 - burnt) + grain_kg * (1.0 - burnt);
        assert!((state(&motor, time_s).mass_kg - expected).abs() < 1e-12, "at {time_s} s");
    }
    assert!((state(&motor, 6.0).mass_kg - 10.67).abs() < 1e-12);
    assert!((state(&motor, -1.0).mass_kg - motor.info().total_mass_kg).abs() < 1e-12);
}

#[test]
fn the_centre_of_mass_moves_aft_as_the_tank_ahead_of_the_grain_drains() {
    let motor = HybridMotor::new(halcyon_like()).unwrap();
    let full = state(&motor, 0.0);
    let half = state(&motor, 2.5);
    let empty = state(&motor, 5.0);
    // Measured from the forward end, aft is larger: 14 mm aft by mid-burn (the liquid sinks
    // and drains), then back to the dry mass's centre as the grain's aft weight burns away.
    let moved_m = half.cg_from_forward_end_m - full.cg_from_forward_end_m;
    assert!(moved_m > 0.01, "{moved_m} m");
    assert!(empty.cg_from_forward_end_m < half.cg_from_forward_end_m);
    // Burnt out, only the dry mass is left, at its own centre with its own inertia.
    assert!((empty.cg_from_forward_end_m - (1.1 - 0.78)).abs() < 1e-12);
    assert!((empty.inertia_transverse_kg_m2 - 1.668).abs() < 1e-12);
    assert!((empty.inertia_axial_kg_m2 - 0.026).abs() < 1e-12);
    // At ignition: the three parts' centre, worked out by hand.
    let grain_kg = motor.spec().grains[0].initial_mass_kg();
    let liquid_height_m = 4.2 / (960.0 * std::f64::consts::PI * 0.0049);
    let liquid_centre_m = 0.93475 - 0.16 + 0.5 * liquid_height_m;
    let centre_m = (10.67 * 0.78 + 4.2 * liquid_centre_m + grain_kg * 0.385) / (10.67 + 4.2 + grain_kg);
    assert!((full.cg_from_forward_end_m - (1.1 - centre_m)).abs() < 1e-12);
}

#[test]
fn the_mass_flow_is_the_rate_the_mass_falls() {
    let motor = HybridMotor::new(halcyon_like()).unwrap();
    let step_s = 1e-6;
    for time_s in [0.3, 1.7, 4.2] {
        let slope = (state(&motor, time_s - step_s).mass_kg - state(&motor, time_s + step_s).mass_kg) / (2.0 * step_s);
        let flow = state(&motor, time_s).mass_flow_kg_s;
        assert!((slope - flow).abs() < 1e-6 * flow, "at {time_s} s: slope {slope}, flow {flow}");
    }
    assert_eq!(state(&motor, 5.5).mass_flow_kg_s, 0.0);
}

#[test]
fn grains_alone_burn_as_a_thrust_curve_motor_spends_its_propellant() {
    let mut spec = halcyon_like();
    spec.tanks.clear();
    spec.points = vec![[0.1, 500.0], [1.0, 2500.0], [4.0, 1800.0], [4.6, 0.0]];
    let hybrid = HybridMotor::new(spec.clone()).unwrap();
    let grain_kg = spec.grains[0].initial_mass_kg();
    let curve = ThrustCurveMotor::new(ThrustCurveSpec {
        manufacturer: "test".into(),
        designation: "same curve".into(),
        diameter_m: 0.106,
        length_m: 1.1,
        delays_s: Vec::new(),
        propellant_mass_kg: grain_kg,
        total_mass_kg: grain_kg + 10.67,
        points: spec.points.clone(),
        source: None,
        nozzle_exit_diameter_m: None,
    })
    .unwrap();
    let mut time_s = -0.2;
    while time_s < 5.0 {
        let (a, b) = (state(&hybrid, time_s), Motor::state(&curve, &MotorContext { time_s }).unwrap());
        assert!((a.thrust_n - b.thrust_n).abs() < 1e-9, "thrust at {time_s} s");
        assert!((a.mass_kg - b.mass_kg).abs() < 1e-12, "mass at {time_s} s");
        assert!((a.mass_flow_kg_s - b.mass_flow_kg_s).abs() < 1e-12, "flow at {time_s} s");
        time_s += 0.0731;
    }
}

#[test]
fn a_liquid_motor_with_no_dry_mass_flies_and_one_with_no_propellant_is_refused() {
    let mut spec = halcyon_like();
    spec.grains.clear();
    spec.dry_mass_kg = 0.0;
    spec.dry_inertia_axial_kg_m2 = 0.0;
    spec.dry_inertia_transverse_kg_m2 = 0.0;
    let liquid = HybridMotor::new(spec.clone()).unwrap();
    assert!((state(&liquid, 0.0).mass_kg - 4.2).abs() < 1e-12);
    let empty = state(&liquid, 9.0);
    assert_eq!((empty.mass_kg, empty.inertia_transverse_kg_m2), (0.0, 0.0));
    assert!((empty.cg_from_forward_end_m - 0.55).abs() < 1e-12);
    spec.tanks.clear();
    let error = HybridMotor::new(spec).unwrap_err().to_string();
    assert_eq!(error, "the hybrid motor `halcyon-like` needs some propellant in a tank or a grain, got none");
}

#[test]
fn a_part_outside_the_motor_is_refused_with_where_it_is() {
    let mut spec = halcyon_like();
    spec.length_m = 1.0;
    let error = HybridMotor::new(spec).unwrap_err().to_string();
    assert_eq!(
        error,
        "the tank `oxidizer` must lie between the nozzle exit and the motor's forward end (0 to 1 m), got 0.7747 to 1.0947 m"
    );
    let mut spec = halcyon_like();
    spec.dry_cg_m = -0.1;
    assert!(HybridMotor::new(spec).unwrap_err().to_string().contains("a motor's dry_cg_m must lie between"));
}

#[test]
fn scaling_multiplies_the_propellant_and_stretches_the_flows() {
    let motor = HybridMotor::new(halcyon_like()).unwrap();
    let scaled = motor.scaled(1.1, 1.25).unwrap();
    assert!((scaled.info().total_impulse_ns / motor.info().total_impulse_ns - 1.1).abs() < 1e-12);
    assert!((scaled.info().propellant_mass_kg / motor.info().propellant_mass_kg - 1.1).abs() < 1e-12);
    assert!((scaled.info().burn_time_s - 6.25).abs() < 1e-12);
    assert!((state(&scaled, 6.25).mass_kg - 10.67).abs() < 1e-9);
}

#[test]
fn round_trips_through_its_typetag_json_and_the_registry_builds_it() {
    let motor: Box<dyn Motor> = Box::new(HybridMotor::new(halcyon_like()).unwrap());
    let json = serde_json::to_value(&motor).unwrap();
    assert_eq!(json["model"], "hybrid");
    let back: Box<dyn Motor> = serde_json::from_value(json).unwrap();
    assert_eq!(back.info(), motor.info());
    for time_s in [0.0, 0.7, 3.2, 6.0] {
        let context = MotorContext { time_s };
        assert_eq!(back.state(&context).unwrap(), motor.state(&context).unwrap());
    }
    let descriptor = hpr_api::find_model(hpr_api::ModelKind::Motor, "hybrid").unwrap();
    match (descriptor.build)((descriptor.example)()).unwrap() {
        hpr_api::AnyModel::Motor(motor) => assert_eq!(motor.info().designation, "hybrid-example"),
        other => panic!("expected a motor, got a {}", other.kind()),
    }
}
