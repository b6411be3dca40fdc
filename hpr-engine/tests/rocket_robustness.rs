//! Library code never panics on input: random, often absurd parts are refused or accepted, and an
//! accepted rocket answers every question without panicking.

#![allow(clippy::unwrap_used)]

use hpr_engine::airframe::{AeroQuery, Airframe};
use hpr_engine::rocket::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A number that is usually reasonable and sometimes zero, negative, huge or not a number.
fn wild(rng: &mut ChaCha8Rng, typical: f64) -> f64 {
    match rng.gen_range(0..12) {
        0 => 0.0,
        1 => -typical,
        2 => f64::NAN,
        3 => f64::INFINITY,
        4 => typical * 1e6,
        5 => typical * 1e-9,
        _ => typical * rng.gen_range(0.1..3.0),
    }
}

fn material(rng: &mut ChaCha8Rng) -> PartMaterial {
    PartMaterial { name: "m".into(), density_kg_m3: wild(rng, 1000.0) }
}

fn placement(rng: &mut ChaCha8Rng) -> Placement {
    let positions = [Position::Top, Position::Middle, Position::Bottom, Position::After, Position::FromNoseTip];
    Placement { position: positions[rng.gen_range(0..5)], offset_m: wild(rng, 0.05) }
}

/// Now and then a repeat, of a count that may be zero or past the most, spaced wildly.
fn repeat(rng: &mut ChaCha8Rng) -> Option<Repeat> {
    rng.gen_bool(0.3).then(|| Repeat {
        count: [0, 1, 2, 3, Repeat::MAX_COUNT, Repeat::MAX_COUNT + 1, u32::MAX][rng.gen_range(0..7)],
        spacing_m: wild(rng, 0.01),
    })
}

fn random_component(rng: &mut ChaCha8Rng, count: usize) -> Component {
    let r = 0.03;
    let kind = match rng.gen_range(0..9) {
        0 => ComponentKind::Nose(Nose {
            profile: Profile { shape: NoseShape::ALL[rng.gen_range(0..6)], parameter: wild(rng, 0.5) },
            length_m: wild(rng, 0.2),
            base_radius_m: rng.gen_bool(0.5).then(|| wild(rng, r)),
            wall_m: rng.gen_bool(0.5).then(|| wild(rng, 0.002)),
            shoulder: rng.gen_bool(0.3).then(|| Shoulder {
                length_m: wild(rng, 0.05),
                wall_m: wild(rng, 0.002),
                outer_radius_m: rng.gen_bool(0.5).then(|| wild(rng, r)),
                capped: rng.gen_bool(0.5),
            }),
            material: material(rng),
            roughness_m: wild(rng, 60e-6),
        }),
        1 => ComponentKind::BodyTube(BodyTube {
            length_m: wild(rng, 0.5),
            outer_radius_m: rng.gen_bool(0.5).then(|| wild(rng, r)),
            wall_m: wild(rng, 0.001),
            material: material(rng),
            roughness_m: wild(rng, 60e-6),
        }),
        2 => ComponentKind::Transition(Transition {
            profile: Profile { shape: NoseShape::ALL[rng.gen_range(0..6)], parameter: wild(rng, 0.5) },
            length_m: wild(rng, 0.05),
            fore_radius_m: rng.gen_bool(0.5).then(|| wild(rng, r)),
            aft_radius_m: wild(rng, r),
            wall_m: rng.gen_bool(0.5).then(|| wild(rng, 0.002)),
            material: material(rng),
            roughness_m: wild(rng, 60e-6),
        }),
        3 => ComponentKind::FinSet(FinSet {
            count: rng.gen_range(0..12),
            planform: match rng.gen_range(0..3) {
                0 => Planform::Trapezoidal {
                    root_chord_m: wild(rng, 0.1),
                    tip_chord_m: wild(rng, 0.05),
                    span_m: wild(rng, 0.05),
                    sweep_m: wild(rng, 0.03),
                },
                1 => Planform::Elliptical { root_chord_m: wild(rng, 0.1), span_m: wild(rng, 0.05) },
                _ => Planform::FreeForm {
                    points_m: (0..rng.gen_range(0..6)).map(|_| [wild(rng, 0.05), wild(rng, 0.05)]).collect(),
                },
            },
            thickness_m: wild(rng, 0.003),
            cross_section: CrossSection::Rounded,
            cant_rad: wild(rng, 0.01),
            material: material(rng),
            roughness_m: wild(rng, 60e-6),
            placement: placement(rng),
            lift_slope_2d_per_rad: rng.gen_bool(0.2).then(|| wild(rng, 6.0)),
        }),
        4 => ComponentKind::InnerTube(InnerTube {
            length_m: wild(rng, 0.2),
            outer_radius_m: wild(rng, 0.015),
            inner_radius_m: wild(rng, 0.014),
            material: material(rng),
            placement: placement(rng),
            motor_mount: rng.gen_bool(0.5).then(|| MotorMount {
                overhang_m: wild(rng, 0.01),
                cluster_count: rng.gen_range(0..4),
                cluster_radius_m: wild(rng, 0.01),
            }),
        }),
        5 => ComponentKind::Ring(Ring {
            length_m: wild(rng, 0.005),
            outer_radius_m: rng.gen_bool(0.5).then(|| wild(rng, 0.02)),
            inner_radius_m: wild(rng, 0.01),
            material: material(rng),
            placement: placement(rng),
            repeat: repeat(rng),
        }),
        6 => ComponentKind::LaunchLug(LaunchLug {
            length_m: wild(rng, 0.03),
            outer_radius_m: wild(rng, 0.004),
            inner_radius_m: wild(rng, 0.003),
            material: material(rng),
            placement: placement(rng),
            repeat: repeat(rng),
        }),
        7 => ComponentKind::RailButton(RailButton {
            outer_diameter_m: wild(rng, 0.01),
            height_m: wild(rng, 0.008),
            mass_kg: wild(rng, 0.005),
            placement: placement(rng),
            repeat: repeat(rng),
        }),
        _ => ComponentKind::Mass(MassPart {
            mass_kg: wild(rng, 0.1),
            placement: placement(rng),
            packed_length_m: wild(rng, 0.05),
            packed_radius_m: wild(rng, 0.01),
            kind: MassKind::Mass,
        }),
    };
    let parent = (!kind.is_body() || rng.gen_bool(0.05)).then(|| rng.gen_range(0..count.max(1) + 1));
    let overrides = if rng.gen_bool(0.2) {
        Overrides {
            mass_kg: Some(wild(rng, 0.1)),
            cg_m: Some(wild(rng, 0.05)),
            overrides_subcomponents: rng.gen_bool(0.5),
            cd: Some(wild(rng, 0.1)),
        }
    } else {
        Overrides::default()
    };
    Component { name: "part".into(), kind, parent, overrides }
}

#[test]
fn random_parts_never_panic() {
    let mut accepted = 0;
    for seed in 0..300 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut rocket = Rocket::new("wild", 0.06).unwrap();
        for _ in 0..rng.gen_range(1..24) {
            let mut part = random_component(&mut rng, rocket.components().len());
            // A rocket starts with its nose; try mostly noses until one is accepted.
            while rocket.components().is_empty() && !matches!(part.kind, ComponentKind::Nose(_)) && rng.gen_bool(0.9) {
                part = random_component(&mut rng, 0);
            }
            if rocket.add_component(part).is_ok() {
                accepted += 1;
            }
        }
        // Whatever was accepted answers without panicking (errors are fine).
        let _ = rocket.mass_properties(0.5);
        let _ = rocket.margin(0.0, wild(&mut rng, 0.5).abs());
        for mach in [0.0, 0.5, 0.95, 1.2, 3.0] {
            let _ = rocket.cd0(mach, rng.gen_bool(0.5));
            let query = AeroQuery {
                mach,
                airspeed_m_s: mach * 340.0,
                air: hpr_api::AirState::sea_level_standard(),
                alpha_rad: wild(&mut rng, 0.1),
                thrusting: false,
                time_s: 0.0,
            };
            let _ = rocket.aerodynamics(&query, &mut Vec::new());
        }
        let _ = rocket.design_json().map(|json| Rocket::from_json(&json));
    }
    assert!(accepted > 100, "the generator should make many valid parts too, made {accepted}");
}
