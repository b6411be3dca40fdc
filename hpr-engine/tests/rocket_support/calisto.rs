//! RocketPy's Calisto as RocketPy's own tests build it (motor at −1.373), in hpr's parts.
//!
//! Geometry, masses and positions from the RocketPy reference record
//! `validation/rocketpy/reference/calisto-static.json` (RocketPy 1.13.0; RocketPy's
//! "tail_to_nose" coordinate z is `1.160 − x` with x aft of the nose tip): von Kármán nose
//! 0.55829 m, body to the tail's top at 2.473 m, conical tail 0.0635 → 0.0435 m over 0.06 m,
//! four trapezoidal fins (root 0.12, tip 0.04, span 0.10, sweep 0.08 m) with the root's leading
//! edge at 2.328 m, rail buttons at 1.078 and 1.778 m, the Cesaroni M1670's nozzle at 2.533 m.
//! The structure's mass, centre and inertia are RocketPy's overrides: 14.426 kg at 1.160 m,
//! (6.321, 6.321, 0.034) kg·m².
//!
//! What RocketPy's design does not say, and hpr chose (it matters only to hpr's own drag): the
//! fins are 5 mm thick with rounded edges, the rail buttons 10 mm across and 8 mm high, every
//! surface regular paint (60 µm). Materials are massless: the overrides carry the mass.
//!
//! The motor is the M1670's thrust curve (RocketPy's `Cesaroni_M1670.eng`) with RocketPy's
//! masses (2.95591 kg of propellant, 4.77091 kg loaded: its grains, not the file's header). hpr's
//! thrust-curve motor keeps its centre at mid-length, so its length is set to 0.73317 m, twice the
//! distance from the nozzle to RocketPy's centre of the loaded motor (0.36658 m: casing 1.815 kg
//! at 0.317 m, grains 2.95591 kg at 0.397 m). That puts the centre of mass at ignition where
//! RocketPy's is; at burnout hpr's casing sits 0.050 m further forward than RocketPy's, which moves
//! the dry centre of mass 5.5 mm forward.

use std::sync::Arc;

use hpr_engine::motor::Motor;
use hpr_engine::rocket::*;
use hpr_models::motor::{ThrustCurveMotor, ThrustCurveSpec};

/// The nose tip's distance forward of RocketPy's origin, m.
pub const NOSE_TIP_Z_M: f64 = 1.160;

fn massless() -> PartMaterial {
    PartMaterial { name: "massless (overridden)".into(), density_kg_m3: 0.0 }
}

/// The Cesaroni M1670 with RocketPy's masses (see the module's doc).
pub fn m1670() -> ThrustCurveMotor {
    let points = [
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
    ];
    let propellant_kg = 2.955911961392022;
    let casing_kg = 1.815;
    // The loaded motor's centre aft of... forward of the nozzle: casing at 0.317, grains at 0.397.
    let centre_from_nozzle_m = (casing_kg * 0.317 + propellant_kg * 0.397) / (casing_kg + propellant_kg);
    ThrustCurveMotor::new(ThrustCurveSpec {
        manufacturer: "Cesaroni".into(),
        designation: "M1670".into(),
        diameter_m: 0.075,
        length_m: 2.0 * centre_from_nozzle_m,
        delays_s: vec![],
        propellant_mass_kg: propellant_kg,
        total_mass_kg: casing_kg + propellant_kg,
        points: points.to_vec(),
        source: Some(
            "RocketPy data/motors/cesaroni/Cesaroni_M1670.eng thrust; RocketPy's tests' SolidMotor masses; length set to place the centre of mass as RocketPy's"
                .into(),
        ),
        nozzle_exit_diameter_m: None,
    })
    .unwrap()
}

fn on_tube(name: &str, parent: usize, kind: ComponentKind) -> Component {
    Component { name: name.into(), kind, parent: Some(parent), overrides: Overrides::default() }
}

fn at(x_from_nose_tip_m: f64) -> Placement {
    Placement { position: Position::FromNoseTip, offset_m: x_from_nose_tip_m }
}

/// Calisto as a design: parts, motor, RocketPy's overrides, no parachutes.
pub fn calisto() -> Rocket {
    let radius = 0.0635;
    let mut rocket = Rocket::new("Calisto", 2.0 * radius).unwrap();
    rocket.set_configuration(Some("example".into()));
    rocket
        .add_component(Component {
            name: "nose".into(),
            kind: ComponentKind::Nose(Nose {
                profile: Profile::new(NoseShape::Haack, Some(0.0)).unwrap(),
                length_m: 0.55829,
                base_radius_m: None,
                wall_m: None,
                shoulder: None,
                material: massless(),
                roughness_m: REGULAR_PAINT_ROUGHNESS_M,
            }),
            parent: None,
            overrides: Overrides::default(),
        })
        .unwrap();
    let tube = rocket
        .add_component(Component {
            name: "body".into(),
            kind: ComponentKind::BodyTube(BodyTube {
                length_m: 2.473 - 0.55829,
                outer_radius_m: None,
                wall_m: 0.002,
                material: massless(),
                roughness_m: REGULAR_PAINT_ROUGHNESS_M,
            }),
            parent: None,
            overrides: Overrides::default(),
        })
        .unwrap();
    let mount = rocket
        .add_component(on_tube(
            "motor tube",
            tube,
            ComponentKind::InnerTube(InnerTube {
                length_m: 0.7,
                outer_radius_m: 0.0385,
                inner_radius_m: 0.0375,
                material: massless(),
                placement: Placement { position: Position::Bottom, offset_m: 0.0 },
                motor_mount: Some(MotorMount::default()),
            }),
        ))
        .unwrap();
    rocket
        .add_component(on_tube(
            "fins",
            tube,
            ComponentKind::FinSet(FinSet {
                count: 4,
                planform: Planform::Trapezoidal { root_chord_m: 0.12, tip_chord_m: 0.04, span_m: 0.1, sweep_m: 0.08 },
                thickness_m: 0.005,
                cross_section: CrossSection::Rounded,
                cant_rad: 0.0,
                material: massless(),
                roughness_m: REGULAR_PAINT_ROUGHNESS_M,
                placement: at(2.328),
                lift_slope_2d_per_rad: None,
            }),
        ))
        .unwrap();
    for (name, centre_m) in [("upper rail button", NOSE_TIP_Z_M - 0.082), ("lower rail button", NOSE_TIP_Z_M + 0.618)] {
        let diameter = 0.01;
        rocket
            .add_component(on_tube(
                name,
                tube,
                ComponentKind::RailButton(RailButton {
                    outer_diameter_m: diameter,
                    height_m: 0.008,
                    mass_kg: 0.0,
                    placement: at(centre_m - 0.5 * diameter),
                    repeat: None,
                }),
            ))
            .unwrap();
    }
    rocket
        .add_component(Component {
            name: "tail".into(),
            kind: ComponentKind::Transition(Transition {
                profile: Profile::new(NoseShape::Conical, None).unwrap(),
                length_m: 0.06,
                fore_radius_m: None,
                aft_radius_m: 0.0435,
                wall_m: None,
                material: massless(),
                roughness_m: REGULAR_PAINT_ROUGHNESS_M,
            }),
            parent: None,
            overrides: Overrides::default(),
        })
        .unwrap();
    rocket
        .set_overrides(RocketOverrides {
            mass_kg: Some(14.426),
            cg_m: Some(NOSE_TIP_Z_M),
            inertia_axial_kg_m2: Some(0.034),
            inertia_transverse_kg_m2: Some(6.321),
        })
        .unwrap();
    let motor = Motor::new(Arc::new(m1670()), None).unwrap();
    rocket.add_motor(mount, motor, Some(NOSE_TIP_Z_M + 1.373)).unwrap();
    // RocketPy's aerodynamics have no body lift; the validation design mirrors them.
    rocket.set_body_lift(false);
    rocket
}
