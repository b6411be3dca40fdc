//! The rocket's JSON reads back to an identical rocket, over many generated designs.

#![allow(clippy::unwrap_used)]

mod rocket_support;

use hpr_engine::rocket::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rocket_support::{builders_example, first_rocket, h54_motor};

fn random_material(rng: &mut ChaCha8Rng) -> PartMaterial {
    let ids = ["abs", "kraft_phenolic", "birch_plywood", "fiberglass_g10", "blue_tube", "balsa", "aluminium"];
    let id = ids[rng.gen_range(0..ids.len())];
    let found = hpr_models::material::find_material(id).unwrap();
    PartMaterial { name: found.id.into(), density_kg_m3: found.bulk_density_kg_m3().unwrap() }
}

fn random_placement(rng: &mut ChaCha8Rng) -> Placement {
    let positions = [Position::Top, Position::Middle, Position::Bottom, Position::After, Position::FromNoseTip];
    Placement { position: positions[rng.gen_range(0..4)], offset_m: rng.gen_range(-0.02..0.02) }
}

/// Now and then a part repeated a few times, a few centimetres apart.
fn random_repeat(rng: &mut ChaCha8Rng) -> Option<Repeat> {
    rng.gen_bool(0.3).then(|| Repeat { count: rng.gen_range(1..5), spacing_m: rng.gen_range(0.0..0.03) })
}

fn random_overrides(rng: &mut ChaCha8Rng) -> Overrides {
    if rng.gen_bool(0.7) {
        return Overrides::default();
    }
    Overrides {
        mass_kg: rng.gen_bool(0.5).then(|| rng.gen_range(0.01..0.5)),
        cg_m: rng.gen_bool(0.5).then(|| rng.gen_range(0.0..0.1)),
        overrides_subcomponents: rng.gen_bool(0.3),
        cd: rng.gen_bool(0.3).then(|| rng.gen_range(0.0..0.2)),
    }
}

/// A random but valid design: a nose, one to three tubes and transitions, and on the first
/// tube fins of every planform, a motor mount with the H54, rings, lugs, buttons and masses.
fn random_rocket(seed: u64) -> Rocket {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let radius = rng.gen_range(0.02..0.08);
    let mut rocket = Rocket::new(format!("random {seed}"), 2.0 * radius).unwrap();
    let shape = NoseShape::ALL[rng.gen_range(0..NoseShape::ALL.len())];
    let parameter = match shape {
        NoseShape::Ogive | NoseShape::PowerSeries => Some(rng.gen_range(0.2..1.0)),
        NoseShape::ParabolicSeries => Some(rng.gen_range(0.0..1.0)),
        NoseShape::Haack => Some(rng.gen_range(0.0..0.5)),
        _ => None,
    };
    let wall = rng.gen_bool(0.7).then(|| radius * rng.gen_range(0.02..0.2));
    let shoulder = rng.gen_bool(0.5).then(|| Shoulder {
        length_m: rng.gen_range(0.02..0.1),
        wall_m: radius * 0.05,
        outer_radius_m: None,
        capped: rng.gen_bool(0.5),
    });
    rocket
        .add_component(Component {
            name: "nose".into(),
            kind: ComponentKind::Nose(Nose {
                profile: Profile::new(shape, parameter).unwrap(),
                length_m: radius * rng.gen_range(3.0..12.0),
                base_radius_m: None,
                wall_m: wall,
                shoulder,
                material: random_material(&mut rng),
                roughness_m: rng.gen_range(0.0..500e-6),
            }),
            parent: None,
            overrides: random_overrides(&mut rng),
        })
        .unwrap();
    let tube = rocket
        .add_component(Component {
            name: "main tube".into(),
            kind: ComponentKind::BodyTube(BodyTube {
                length_m: rng.gen_range(0.3..2.0),
                outer_radius_m: None,
                wall_m: radius * rng.gen_range(0.02..0.1),
                material: random_material(&mut rng),
                roughness_m: rng.gen_range(0.0..500e-6),
            }),
            parent: None,
            overrides: random_overrides(&mut rng),
        })
        .unwrap();
    let inner = radius * 0.9;
    let attach = |kind: ComponentKind, rng: &mut ChaCha8Rng| Component {
        name: String::new(),
        kind,
        parent: Some(tube),
        overrides: random_overrides(rng),
    };
    let planform = match rng.gen_range(0..3) {
        0 => Planform::Trapezoidal {
            root_chord_m: rng.gen_range(0.05..0.2),
            tip_chord_m: rng.gen_range(0.0..0.1),
            span_m: rng.gen_range(0.03..0.15),
            sweep_m: rng.gen_range(-0.02..0.1),
        },
        1 => Planform::Elliptical { root_chord_m: rng.gen_range(0.05..0.2), span_m: rng.gen_range(0.03..0.15) },
        _ => Planform::FreeForm {
            points_m: vec![
                [0.0, 0.0],
                [rng.gen_range(0.0..0.05), rng.gen_range(0.02..0.06)],
                [rng.gen_range(0.05..0.1), rng.gen_range(0.06..0.1)],
                [rng.gen_range(0.1..0.15), rng.gen_range(0.01..0.05)],
                [0.15, 0.0],
            ],
        },
    };
    let fins = FinSet {
        count: rng.gen_range(1..=9),
        planform,
        thickness_m: rng.gen_range(0.001..0.006),
        cross_section: [CrossSection::Square, CrossSection::Rounded, CrossSection::Airfoil][rng.gen_range(0..3)],
        cant_rad: rng.gen_range(-0.05..0.05),
        material: random_material(&mut rng),
        roughness_m: rng.gen_range(0.0..500e-6),
        placement: Placement { position: Position::Bottom, offset_m: 0.0 },
        lift_slope_2d_per_rad: rng.gen_bool(0.2).then(|| rng.gen_range(5.0..6.3)),
    };
    rocket.add_component(attach(ComponentKind::FinSet(fins), &mut rng)).unwrap();
    let mount = rocket
        .add_component(attach(
            ComponentKind::InnerTube(InnerTube {
                length_m: 0.2,
                outer_radius_m: 0.0155,
                inner_radius_m: 0.0148,
                material: random_material(&mut rng),
                placement: Placement { position: Position::Bottom, offset_m: 0.0 },
                motor_mount: Some(MotorMount {
                    overhang_m: rng.gen_range(0.0..0.02),
                    cluster_count: 1,
                    cluster_radius_m: 0.0,
                }),
            }),
            &mut rng,
        ))
        .unwrap();
    for _ in 0..rng.gen_range(0..3) {
        let ring = Ring {
            length_m: 0.005,
            outer_radius_m: rng.gen_bool(0.5).then_some(inner * 0.99),
            inner_radius_m: if rng.gen_bool(0.5) { 0.0 } else { 0.0155 },
            material: random_material(&mut rng),
            placement: random_placement(&mut rng),
            repeat: random_repeat(&mut rng),
        };
        rocket.add_component(attach(ComponentKind::Ring(ring), &mut rng)).unwrap();
    }
    if rng.gen_bool(0.5) {
        let lug = LaunchLug {
            length_m: 0.05,
            outer_radius_m: 0.004,
            inner_radius_m: 0.0035,
            material: random_material(&mut rng),
            placement: random_placement(&mut rng),
            repeat: random_repeat(&mut rng),
        };
        rocket.add_component(attach(ComponentKind::LaunchLug(lug), &mut rng)).unwrap();
    } else {
        for _ in 0..2 {
            let button = RailButton {
                outer_diameter_m: 0.01,
                height_m: 0.008,
                mass_kg: 0.005,
                placement: random_placement(&mut rng),
                repeat: random_repeat(&mut rng),
            };
            rocket.add_component(attach(ComponentKind::RailButton(button), &mut rng)).unwrap();
        }
    }
    for _ in 0..rng.gen_range(0..4) {
        let mass = MassPart {
            mass_kg: rng.gen_range(0.0..1.0),
            placement: random_placement(&mut rng),
            packed_length_m: if rng.gen_bool(0.5) { rng.gen_range(0.01..0.2) } else { 0.0 },
            packed_radius_m: rng.gen_range(0.0..inner),
            kind: [MassKind::Mass, MassKind::ShockCord, MassKind::Parachute, MassKind::Streamer][rng.gen_range(0..4)],
        };
        rocket.add_component(attach(ComponentKind::Mass(mass), &mut rng)).unwrap();
    }
    if rng.gen_bool(0.5) {
        rocket
            .add_component(Component {
                name: "boattail".into(),
                kind: ComponentKind::Transition(Transition {
                    profile: Profile::new(NoseShape::Ogive, None).unwrap(),
                    length_m: rng.gen_range(0.02..0.1),
                    fore_radius_m: None,
                    aft_radius_m: radius * rng.gen_range(0.6..1.0),
                    wall_m: rng.gen_bool(0.5).then_some(0.002),
                    material: random_material(&mut rng),
                    roughness_m: 60e-6,
                }),
                parent: None,
                overrides: random_overrides(&mut rng),
            })
            .unwrap();
    }
    let nozzle = rng.gen_bool(0.3).then(|| rocket.body_length_m());
    rocket.add_motor(mount, h54_motor(), nozzle).unwrap();
    if rng.gen_bool(0.5) {
        rocket
            .set_overrides(RocketOverrides {
                mass_kg: rng.gen_bool(0.5).then(|| rng.gen_range(0.5..3.0)),
                cg_m: rng.gen_bool(0.5).then(|| rng.gen_range(0.3..0.8)),
                inertia_axial_kg_m2: rng.gen_bool(0.5).then(|| rng.gen_range(0.001..0.01)),
                inertia_transverse_kg_m2: rng.gen_bool(0.5).then(|| rng.gen_range(0.05..0.5)),
            })
            .unwrap();
    }
    let options = if rng.gen_bool(0.5) {
        ParachuteOptions { cd_s_m2: Some(rng.gen_range(0.1..5.0)), ..Default::default() }
    } else {
        ParachuteOptions {
            diameter_m: Some(rng.gen_range(0.3..2.0)),
            canopy: Some("hemispherical".into()),
            trigger: "altitude".into(),
            altitude_m: Some(300.0),
            lag_s: 1.0,
            ..Default::default()
        }
    };
    rocket.add_parachute("main", options).unwrap();
    rocket.set_body_lift(rng.gen_bool(0.8));
    if rng.gen_bool(0.3) {
        rocket.add_note("read from a generated design");
        rocket.set_configuration(Some("default".into()));
    }
    rocket
}

fn assert_round_trips(rocket: &Rocket) {
    let text = rocket.design_json().unwrap();
    let read = Rocket::from_json(&text).unwrap();
    assert!(read == *rocket, "{} differs after reading back", rocket.name());
    assert_eq!(read.design_json().unwrap(), text, "{} writes differently the second time", rocket.name());
    // The same rocket answers the same, bit for bit.
    assert_eq!(read.mass_properties(1.0).unwrap(), rocket.mass_properties(1.0).unwrap());
    assert_eq!(read.margin(0.0, 0.4).unwrap(), rocket.margin(0.0, 0.4).unwrap());
    assert_eq!(read.cd0(0.4, false).unwrap().to_bits(), rocket.cd0(0.4, false).unwrap().to_bits());
}

#[test]
fn two_hundred_generated_designs_read_back_identical() {
    for seed in 0..200 {
        assert_round_trips(&random_rocket(seed));
    }
}

#[test]
fn the_pages_rockets_read_back_identical() {
    assert_round_trips(&first_rocket());
    assert_round_trips(&builders_example());
    let text = first_rocket().design_json().unwrap();
    assert!(text.contains("\"catalog_name\": \"H54\""), "the motor is named by its catalogue name");
    assert!(text.contains("\"model\": \"thrust_curve\""), "and carried as an embedded curve");
    assert!(text.contains("\"name\": \"kraft_phenolic\""), "materials keep their ids");
}

#[test]
fn a_design_json_that_is_not_one_is_refused() {
    let text = first_rocket().design_json().unwrap();
    let wrong_format = text.replacen("\"hpr-rocket\"", "\"hpr-flight\"", 1);
    assert_eq!(
        Rocket::from_json(&wrong_format).unwrap_err().to_string(),
        "a rocket's JSON has format `hpr-rocket`, got `hpr-flight`"
    );
    let wrong_version = text.replacen("\"version\": 1", "\"version\": 7", 1);
    assert_eq!(
        Rocket::from_json(&wrong_version).unwrap_err().to_string(),
        "a rocket's JSON is version 1, got version 7"
    );
    let unknown = text.replacen("\"body_lift\"", "\"wings\": 2, \"body_lift\"", 1);
    assert!(Rocket::from_json(&unknown).unwrap_err().to_string().contains("unknown field `wings`"));
    let bad = text.replacen("\"length_m\": 0.22", "\"length_m\": -0.22", 1);
    assert_eq!(
        Rocket::from_json(&bad).unwrap_err().to_string(),
        "the nose `nose`'s length must be a finite number above zero, got -0.22 m"
    );
    assert!(matches!(Rocket::from_json("{ not json").unwrap_err(), hpr_api::HprError::Parse { .. }));
}

#[test]
fn a_motor_named_only_by_its_catalogue_name_is_looked_up_by_the_resolver() {
    let rocket = first_rocket();
    let mut value: serde_json::Value = serde_json::from_str(&rocket.design_json().unwrap()).unwrap();
    value["motors"][0]["motor"].as_object_mut().unwrap().remove("model");
    let text = value.to_string();
    assert_eq!(
        Rocket::from_json(&text).unwrap_err().to_string(),
        "a motor named only by its catalogue name needs the catalogue to read it (hpr_formats), got `H54` without a thrust curve"
    );
    let resolve = |name: &str| -> hpr_api::Result<std::sync::Arc<dyn hpr_api::Motor>> {
        assert_eq!(name, "H54");
        Ok(std::sync::Arc::new(hpr_formats::catalog::find_motor(name)?))
    };
    let read = Rocket::from_json_resolving(&text, &resolve).unwrap();
    assert!(read == rocket);
}
