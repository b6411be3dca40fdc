//! Walks every registered model, whatever its kind: builds its example through the registry,
//! round-trips it through its typetag JSON, checks its outputs are finite at sample points, and
//! checks the full set of built-in names is linked in (the `inventory` trap: a crate whose items
//! are never used is dropped by the linker, and its registrations with it). A new model is
//! covered by this file without a line added to it.

// Test code: a failed unwrap is a failed test.
#![allow(clippy::unwrap_used)]

use std::collections::BTreeSet;

use hpr_api::{
    registry, AirState, AnyModel, Atmosphere, AtmosphereContext, Drag, DragContext, Gravity, GravityContext,
    ModelDescriptor, ModelKind, Motor, MotorContext, Recovery, RecoveryContext, Site, Vector3, Wind, WindContext,
};
use serde_json::Value;

/// Every model hpr ships, by kind and name.
const EXPECTED: &[(ModelKind, &str)] = &[
    (ModelKind::Atmosphere, "ussa1976"),
    (ModelKind::Atmosphere, "profile"),
    (ModelKind::Gravity, "constant"),
    (ModelKind::Gravity, "ellipsoidal"),
    (ModelKind::Gravity, "vertical"),
    (ModelKind::Gravity, "vertical_taylor"),
    (ModelKind::Wind, "constant"),
    (ModelKind::Wind, "power_law"),
    (ModelKind::Wind, "log_law"),
    (ModelKind::Wind, "layers"),
    (ModelKind::Wind, "profile"),
    (ModelKind::Drag, "table"),
    (ModelKind::Drag, "constant"),
    (ModelKind::Recovery, "canopy"),
    (ModelKind::Recovery, "drag_area"),
    (ModelKind::Motor, "thrust_curve"),
    (ModelKind::Motor, "hybrid"),
];

fn descriptors() -> Vec<&'static ModelDescriptor> {
    hpr_models::link();
    registry()
}

fn build_example(descriptor: &ModelDescriptor) -> AnyModel {
    let model = (descriptor.build)((descriptor.example)())
        .unwrap_or_else(|error| panic!("{} {}: its example does not build: {error}", descriptor.kind, descriptor.name));
    assert_eq!(model.kind(), descriptor.kind, "{} built a model of another kind", descriptor.name);
    model
}

/// Deserializes `json` as a trait object of `kind` and serializes it again.
fn reserialize(kind: ModelKind, json: &Value) -> Value {
    fn again<T: ?Sized + serde::Serialize>(model: &T) -> Value {
        serde_json::to_value(model).unwrap()
    }
    let json = json.clone();
    match kind {
        ModelKind::Atmosphere => again(serde_json::from_value::<Box<dyn Atmosphere>>(json).unwrap().as_ref()),
        ModelKind::Wind => again(serde_json::from_value::<Box<dyn Wind>>(json).unwrap().as_ref()),
        ModelKind::Gravity => again(serde_json::from_value::<Box<dyn Gravity>>(json).unwrap().as_ref()),
        ModelKind::Drag => again(serde_json::from_value::<Box<dyn Drag>>(json).unwrap().as_ref()),
        ModelKind::Recovery => again(serde_json::from_value::<Box<dyn Recovery>>(json).unwrap().as_ref()),
        ModelKind::Motor => again(serde_json::from_value::<Box<dyn Motor>>(json).unwrap().as_ref()),
    }
}

/// Heights from 1 km below sea level to 90 km, m.
fn heights_m() -> impl Iterator<Item = f64> {
    (-10..=900).map(|step| f64::from(step) * 100.0)
}

fn assert_finite(what: &str, values: &[f64]) {
    assert!(values.iter().all(|v| v.is_finite()), "{what}: not finite: {values:?}");
}

/// Asks the model at its kind's sample points and checks every answer is finite (and, where
/// physics says so, of the right sign).
fn check_outputs(name: &str, model: &AnyModel) {
    let air = AirState::sea_level_standard();
    match model {
        AnyModel::Atmosphere(atmosphere) => {
            for height_m in heights_m() {
                let state = atmosphere.air(&AtmosphereContext { height_m }).unwrap();
                let values = [
                    state.temperature_k,
                    state.pressure_pa,
                    state.density_kg_m3,
                    state.speed_of_sound_m_s,
                    state.viscosity_pa_s,
                ];
                assert_finite(&format!("{name} at {height_m} m"), &values);
                assert!(values.iter().all(|&v| v > 0.0), "{name} at {height_m} m: {values:?}");
            }
        }
        AnyModel::Wind(wind) => {
            for ground_elevation_m in [0.0, 1_400.0] {
                for height_m in heights_m() {
                    let context = WindContext { time_s: 10.0, height_m, ground_elevation_m };
                    let velocity = wind.velocity_enu_m_s(&context).unwrap();
                    assert_finite(&format!("{name} at {height_m} m"), velocity.as_slice());
                }
            }
        }
        AnyModel::Gravity(gravity) => {
            for latitude_deg in [-90.0, -45.0, 0.0, 32.99, 60.0, 90.0] {
                let site = Site { latitude_deg, longitude_deg: -106.97, elevation_m: 1_400.0 };
                for height_m in heights_m().step_by(10) {
                    for (east_m, north_m) in [(0.0, 0.0), (20_000.0, -5_000.0)] {
                        let position_enu_m = Vector3::new(east_m, north_m, height_m);
                        let g = gravity.acceleration_enu_m_s2(&GravityContext { site, position_enu_m }).unwrap();
                        assert_finite(&format!("{name} at {position_enu_m:?}"), g.as_slice());
                        assert!(g.z < -9.0 && g.norm() < 10.0, "{name} at {position_enu_m:?}: {g:?}");
                    }
                }
            }
        }
        AnyModel::Drag(drag) => {
            for step in 0..=60 {
                let mach = f64::from(step) * 0.05;
                for thrusting in [false, true] {
                    let context = DragContext { mach, thrusting, airspeed_m_s: mach * 340.0, air, time_s: 1.0 };
                    let cd0 = drag.cd0(&context).unwrap();
                    assert!(cd0.is_finite() && cd0 >= 0.0, "{name} at mach {mach}: {cd0}");
                }
            }
            if let Some(diameter_m) = drag.reference_diameter_m() {
                assert!(diameter_m.is_finite() && diameter_m > 0.0, "{name}: reference diameter {diameter_m}");
            }
        }
        AnyModel::Recovery(recovery) => {
            for time_since_deployment_s in [0.0, 0.5, 10.0, 300.0] {
                for mach in [0.0, 0.05, 0.3] {
                    let context = RecoveryContext { time_since_deployment_s, mach, air };
                    let area_m2 = recovery.drag_area_m2(&context).unwrap();
                    assert!(area_m2.is_finite() && area_m2 > 0.0, "{name}: {area_m2} m2");
                }
            }
        }
        AnyModel::Motor(motor) => {
            let burn_time_s = motor.info().burn_time_s;
            for step in -10..=200 {
                let time_s = f64::from(step) * (burn_time_s + 5.0) / 200.0;
                let state = motor.state(&MotorContext { time_s }).unwrap();
                let values = [
                    state.thrust_n,
                    state.mass_kg,
                    state.mass_flow_kg_s,
                    state.cg_from_forward_end_m,
                    state.inertia_axial_kg_m2,
                    state.inertia_transverse_kg_m2,
                ];
                assert_finite(&format!("{name} at {time_s} s"), &values);
                assert!(
                    state.thrust_n >= 0.0 && state.mass_kg > 0.0 && state.mass_flow_kg_s >= 0.0,
                    "{name} at {time_s} s"
                );
            }
        }
    }
}

#[test]
fn every_built_in_model_is_registered() {
    let present: BTreeSet<(ModelKind, &str)> = descriptors().iter().map(|d| (d.kind, d.name)).collect();
    for expected in EXPECTED {
        assert!(
            present.contains(expected),
            "{} model `{}` is not in the registry: {present:?}",
            expected.0,
            expected.1
        );
    }
}

#[test]
fn names_are_unique_snake_case_and_described() {
    let mut seen = BTreeSet::new();
    for descriptor in descriptors() {
        assert!(
            seen.insert((descriptor.kind, descriptor.name)),
            "{} `{}` registered twice",
            descriptor.kind,
            descriptor.name
        );
        assert_eq!(
            hpr_models::normalise_choice(descriptor.name),
            descriptor.name,
            "{} is not snake_case",
            descriptor.name
        );
        assert!(
            !descriptor.summary.is_empty() && !descriptor.source.is_empty(),
            "{} has no summary or source",
            descriptor.name
        );
    }
}

#[test]
fn every_example_round_trips_through_its_typetag_json() {
    for descriptor in descriptors() {
        let model = build_example(descriptor);
        let json = model.to_json().unwrap();
        assert_eq!(json["model"], Value::from(descriptor.name), "typetag name of {}", descriptor.name);
        let again = reserialize(descriptor.kind, &json);
        assert_eq!(again, json, "{} {} changed in a round trip", descriptor.kind, descriptor.name);
        // And the registry's own form (without the tag) builds the same model.
        let mut untagged = json.clone();
        untagged.as_object_mut().unwrap().remove("model");
        assert_eq!((descriptor.build)(untagged).unwrap().to_json().unwrap(), json, "{}", descriptor.name);
    }
}

#[test]
fn every_example_answers_finitely_at_sample_points() {
    for descriptor in descriptors() {
        check_outputs(descriptor.name, &build_example(descriptor));
    }
}

#[test]
fn parameters_list_what_the_json_holds() {
    for descriptor in descriptors() {
        let example = (descriptor.example)();
        let object =
            example.as_object().unwrap_or_else(|| panic!("{}: its example is not a JSON object", descriptor.name));
        let declared: BTreeSet<&str> = descriptor.parameters.iter().map(|p| p.name).collect();
        for key in object.keys() {
            assert!(
                declared.contains(key.as_str()),
                "{} {}: `{key}` is not a declared parameter",
                descriptor.kind,
                descriptor.name
            );
        }
        for parameter in descriptor.parameters.iter().filter(|p| p.default.is_none()) {
            assert!(
                object.contains_key(parameter.name),
                "{}: required `{}` missing from its example",
                descriptor.name,
                parameter.name
            );
        }
        for parameter in descriptor.parameters {
            if let Some(default) = parameter.default {
                assert!(
                    serde_json::from_str::<Value>(default).is_ok(),
                    "{}: default of `{}` is not JSON",
                    descriptor.name,
                    parameter.name
                );
            }
        }
    }
}

#[test]
fn an_unknown_parameter_is_refused_by_every_model() {
    for descriptor in descriptors() {
        let mut example = (descriptor.example)();
        example.as_object_mut().unwrap().insert("not_a_parameter".to_string(), Value::from(1));
        let error = (descriptor.build)(example).err();
        let message = error
            .unwrap_or_else(|| panic!("{} {} took an unknown field", descriptor.kind, descriptor.name))
            .to_string();
        assert!(message.contains("not_a_parameter"), "{}: {message}", descriptor.name);
    }
}
