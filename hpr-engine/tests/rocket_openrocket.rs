//! hpr's drag against OpenRocket's on OpenRocket's example "A simple model rocket", built by
//! hand from the parts of its `.ork` file (OpenRocket 24.12 examples, `A simple model rocket.ork`),
//! and compared with the drag coefficients OpenRocket stored in that file's "Simulation 4"
//! (the default configuration, an Estes C6-5).

#![allow(clippy::unwrap_used)]

use hpr_api::AirState;
use hpr_engine::rocket::*;

fn cardboard() -> PartMaterial {
    PartMaterial { name: "Cardboard".into(), density_kg_m3: 680.0 }
}

fn on(parent: usize, name: &str, kind: ComponentKind) -> Component {
    Component { name: name.into(), kind, parent: Some(parent), overrides: Overrides::default() }
}

fn body(name: &str, kind: ComponentKind) -> Component {
    Component { name: name.into(), kind, parent: None, overrides: Overrides::default() }
}

/// The rocket's outside, as its `.ork` gives it (lengths m): a 0.1 m tangent ogive of
/// polystyrene (2 mm wall) with a 20 mm capped shoulder, a 0.3 m cardboard tube of radius
/// 0.0125 m, three 2 mm rounded cardboard fins (root and tip 0.0508, sweep 0.0254, span 0.03) at
/// the aft end, a 35 mm launch lug of radius 3.5 mm in the middle; all "regular paint".
/// Inside: the parachute, shock cord and wadding as packed masses, two centering rings, the
/// inner (motor) tube with a 3 mm overhang and its engine block.
pub fn simple_model_rocket() -> Rocket {
    let mut rocket = Rocket::new("A simple model rocket", 0.025).unwrap();
    rocket
        .add_component(body(
            "Nose cone",
            ComponentKind::Nose(Nose {
                profile: Profile::new(NoseShape::Ogive, Some(1.0)).unwrap(),
                length_m: 0.1,
                base_radius_m: Some(0.0125),
                wall_m: Some(0.002),
                shoulder: Some(Shoulder { length_m: 0.02, wall_m: 0.002, outer_radius_m: Some(0.0115), capped: true }),
                material: PartMaterial { name: "Polystyrene".into(), density_kg_m3: 1050.0 },
                roughness_m: REGULAR_PAINT_ROUGHNESS_M,
            }),
        ))
        .unwrap();
    let tube = rocket
        .add_component(body(
            "Body tube",
            ComponentKind::BodyTube(BodyTube {
                length_m: 0.3,
                outer_radius_m: Some(0.0125),
                wall_m: 0.001,
                material: cardboard(),
                roughness_m: REGULAR_PAINT_ROUGHNESS_M,
            }),
        ))
        .unwrap();
    let parts = [
        on(
            tube,
            "Parachute",
            ComponentKind::Mass(MassPart {
                // 0.3 m of ripstop at 0.067 kg/m² and six 0.3 m lines at 0.0018 kg/m.
                mass_kg: 0.067 * std::f64::consts::PI * 0.15 * 0.15 + 6.0 * 0.3 * 0.0018,
                placement: Placement { position: Position::Top, offset_m: 0.032 },
                packed_length_m: 0.042,
                packed_radius_m: 0.009,
                kind: MassKind::Parachute,
            }),
        ),
        on(
            tube,
            "Shock cord",
            ComponentKind::Mass(MassPart {
                mass_kg: 0.4 * 0.0018,
                placement: Placement { position: Position::Top, offset_m: 0.02 },
                packed_length_m: 0.052,
                packed_radius_m: 0.006,
                kind: MassKind::ShockCord,
            }),
        ),
        on(
            tube,
            "Wadding",
            ComponentKind::Mass(MassPart {
                mass_kg: 0.002,
                placement: Placement { position: Position::Top, offset_m: 0.08 },
                packed_length_m: 0.03,
                packed_radius_m: 0.0115,
                kind: MassKind::Mass,
            }),
        ),
        on(
            tube,
            "Launch lug",
            ComponentKind::LaunchLug(LaunchLug {
                length_m: 0.035,
                outer_radius_m: 0.0035,
                inner_radius_m: 0.0025,
                material: cardboard(),
                placement: Placement { position: Position::Middle, offset_m: 0.0 },
                repeat: None,
            }),
        ),
        on(
            tube,
            "Trapezoidal fin set",
            ComponentKind::FinSet(FinSet {
                count: 3,
                planform: Planform::Trapezoidal {
                    root_chord_m: 0.0508,
                    tip_chord_m: 0.0508,
                    span_m: 0.03,
                    sweep_m: 0.0254,
                },
                thickness_m: 0.002,
                cross_section: CrossSection::Rounded,
                cant_rad: 0.0,
                material: cardboard(),
                roughness_m: REGULAR_PAINT_ROUGHNESS_M,
                placement: Placement { position: Position::Bottom, offset_m: 0.0 },
                lift_slope_2d_per_rad: None,
            }),
        ),
        on(
            tube,
            "Centering ring",
            ComponentKind::Ring(Ring {
                length_m: 0.002,
                outer_radius_m: Some(0.0115),
                inner_radius_m: 0.0095,
                material: cardboard(),
                placement: Placement { position: Position::Bottom, offset_m: -0.045 },
                repeat: None,
            }),
        ),
        on(
            tube,
            "Centering ring",
            ComponentKind::Ring(Ring {
                length_m: 0.002,
                outer_radius_m: Some(0.0115),
                inner_radius_m: 0.0095,
                material: cardboard(),
                placement: Placement { position: Position::Bottom, offset_m: 0.0 },
                repeat: None,
            }),
        ),
        on(
            tube,
            "Inner Tube",
            ComponentKind::InnerTube(InnerTube {
                length_m: 0.075,
                outer_radius_m: 0.0095,
                inner_radius_m: 0.009,
                material: cardboard(),
                placement: Placement { position: Position::Bottom, offset_m: 0.005 },
                motor_mount: Some(MotorMount { overhang_m: 0.003, cluster_count: 1, cluster_radius_m: 0.0 }),
            }),
        ),
        on(
            tube,
            "Engine block",
            // In the inner tube, 2 mm below its top: the inner tube's top is 0.075 m above its aft
            // end, which sits 5 mm past the body's at 0.4 m.
            ComponentKind::Ring(Ring {
                length_m: 0.005,
                outer_radius_m: Some(0.009),
                inner_radius_m: 0.006,
                material: cardboard(),
                placement: Placement { position: Position::FromNoseTip, offset_m: 0.4 + 0.005 - 0.075 + 0.002 },
                repeat: None,
            }),
        ),
    ];
    for part in parts {
        rocket.add_component(part).unwrap();
    }
    rocket
}

/// One row of the `.ork`'s stored "Simulation 4", at near-zero angle of attack.
struct Stored {
    time_s: f64,
    mach: f64,
    cd: f64,
    friction: f64,
    pressure: f64,
    base: f64,
    reynolds: f64,
}

const OPENROCKET: [Stored; 8] = [
    Stored { time_s: 0.51, mach: 0.112, cd: 0.618, friction: 0.433, pressure: 0.063, base: 0.122, reynolds: 1.091e6 },
    Stored { time_s: 0.85, mach: 0.161, cd: 0.620, friction: 0.432, pressure: 0.065, base: 0.123, reynolds: 1.569e6 },
    Stored { time_s: 1.15, mach: 0.202, cd: 0.623, friction: 0.432, pressure: 0.066, base: 0.125, reynolds: 1.968e6 },
    Stored { time_s: 1.613, mach: 0.257, cd: 0.629, friction: 0.431, pressure: 0.070, base: 0.129, reynolds: 2.499e6 },
    Stored { time_s: 1.997, mach: 0.265, cd: 0.630, friction: 0.430, pressure: 0.070, base: 0.129, reynolds: 2.570e6 },
    Stored { time_s: 2.397, mach: 0.228, cd: 0.626, friction: 0.431, pressure: 0.068, base: 0.127, reynolds: 2.205e6 },
    Stored { time_s: 2.797, mach: 0.198, cd: 0.623, friction: 0.432, pressure: 0.066, base: 0.125, reynolds: 1.908e6 },
    Stored { time_s: 3.197, mach: 0.173, cd: 0.621, friction: 0.432, pressure: 0.065, base: 0.124, reynolds: 1.659e6 },
];

#[test]
fn the_simple_model_rockets_drag_against_openrockets() {
    let rocket = simple_model_rocket();
    let air = AirState::sea_level_standard();
    let mut table = String::from(
        "| time (s) | Mach | OpenRocket C_D | its friction, pressure, base | hpr's C_D0 | its friction, pressure and lug, base |\n|---|---|---|---|---|---|\n",
    );
    for Stored { time_s: time, mach, cd, friction, pressure, base, reynolds } in OPENROCKET {
        // The same Reynolds number on the same length (the body, 0.4 m).
        let airspeed = reynolds * air.viscosity_pa_s / (air.density_kg_m3 * rocket.body_length_m());
        // OpenRocket's stored base drag does not fall under thrust (rows under thrust show the
        // coasting value), so every row is compared coasting.
        let ours = rocket.drag_breakdown_in(mach, airspeed, &air, false).unwrap();
        table += &format!(
            "| {time:.3} | {mach:.3} | {cd:.3} | {friction:.3}, {pressure:.3}, {base:.3} | {:.3} | {:.3}, {:.3}, {:.3} |\n",
            ours.total,
            ours.friction,
            ours.body_pressure + ours.fin_pressure + ours.protrusions,
            ours.base,
        );
        // Friction: the same formulas on the same areas.
        let tol_friction = 0.02;
        assert!(
            (ours.friction - friction).abs() / friction < tol_friction,
            "friction at Mach {mach}: {}",
            ours.friction
        );
        // Base: the same 0.12 + 0.13 M² on the same area, to the stored three digits.
        assert!((ours.base - base).abs() < 0.0015, "base at Mach {mach}: {}", ours.base);
        // Total: our friction runs 1.2% above OpenRocket's (its wetted areas, integrated its own
        // way), the rest (fins' edges, the lug's tube flow, base) lands on its pressure and base
        // terms; 0.7% apart on the whole.
        let tol_total = 0.02;
        assert!((ours.total - cd).abs() / cd < tol_total, "total at Mach {mach}: {}", ours.total);
    }
    let chapter =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/src/how-a-flight-is-simulated.md"))
            .unwrap();
    assert!(chapter.contains(&table), "the chapter's table differs from what the code computes now:\n{table}");
}

/// The simple model rocket with the file's default motor, an Estes C6-5 from the catalogue.
fn with_c6() -> Rocket {
    let mut rocket = simple_model_rocket();
    let mount = rocket.components().iter().position(|c| c.name == "Inner Tube").unwrap();
    let c6 = hpr_formats::catalog::find_motor("Estes C6").unwrap();
    rocket.add_motor(mount, hpr_engine::motor::Motor::new(std::sync::Arc::new(c6), Some(5.0)).unwrap(), None).unwrap();
    rocket
}

/// Against the same stored rows: at ignition (OpenRocket: 0.071 kg, CG 0.26 m) and coasting at
/// 3.197 s, Mach 0.173, at an angle of attack of 10⁻⁴ rad (0.060 kg, CG 0.24 m, CP 0.319 m,
/// 3.194 calibres, longitudinal inertia 9.526e-4 kg·m²), to the digits OpenRocket stored.
#[test]
fn the_simple_model_rockets_mass_and_stability_against_openrockets() {
    let rocket = with_c6();
    let ignition = rocket.mass_properties(0.0).unwrap();
    assert!((ignition.mass_kg - 0.071).abs() < 0.0005, "{}", ignition.mass_kg);
    assert!((ignition.cg_m - 0.26).abs() < 0.005, "{}", ignition.cg_m);
    let coasting = rocket.mass_properties(3.197).unwrap();
    let margin = rocket.margin(3.197, 0.173).unwrap();
    assert!((coasting.mass_kg - 0.060).abs() < 0.0005, "{}", coasting.mass_kg);
    assert!((coasting.cg_m - 0.24).abs() < 0.005, "{}", coasting.cg_m);
    assert!((margin.cp_m - 0.319).abs() < 0.0015, "{}", margin.cp_m);
    // OpenRocket's margin is (CP − CG)/d with its unrounded CG and CP; ours within 0.05 calibres.
    assert!((margin.margin_cal - 3.194).abs() < 0.05, "{}", margin.margin_cal);
    assert!(
        (coasting.inertia_transverse_kg_m2 - 9.526e-4).abs() / 9.526e-4 < 0.02,
        "{}",
        coasting.inertia_transverse_kg_m2
    );
}
