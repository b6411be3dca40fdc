//! The rocket builder end to end: the book's Python chapter's rockets, misuse messages, the general
//! component list, mass properties through the burn.

// Test helpers unwrap: a fixture that fails to build is a failed test.
#![allow(clippy::unwrap_used)]

mod rocket_support;

use hpr_engine::airframe::{AeroQuery, Airframe};
use hpr_engine::rocket::*;
use rocket_support::*;

/// The page prints 2.12 calibres for its first rocket at ignition and Mach 0.3. Ours lands
/// within 0.15 of it: both take Barrowman's CP (nose, and the three fins with body
/// interference at Mach 0.3) against the centre of gravity of the parts' own masses and the
/// loaded H54.
#[test]
fn the_first_rockets_margin_is_the_pages() {
    let margin = first_rocket().static_margin_cal(0.0, 0.3).unwrap();
    let tol_cal = 0.15;
    assert!((margin - 2.12).abs() < tol_cal, "{margin}");
}

/// Packing the 200 g bay into 15 cm moves the margin about 0.4 calibres down; the capped
/// shoulder about 0.2 up (the page's paragraph after "A first flight").
#[test]
fn the_margin_moves_as_the_python_page_says() {
    let margin = |packed_bay, capped_shoulder| {
        page_rocket(BuilderChanges { packed_bay, capped_shoulder }).static_margin_cal(0.0, 0.3).unwrap()
    };
    let first = margin(false, false);
    let packed = margin(true, false);
    let example = margin(true, true);
    let tol_cal = 0.1;
    assert!((packed - first + 0.4).abs() < tol_cal, "packing moved it {}", packed - first);
    assert!((example - packed - 0.2).abs() < tol_cal, "the shoulder moved it {}", example - packed);
}

#[test]
fn mass_falls_through_the_burn_and_the_centre_moves_forward() {
    let rocket = first_rocket();
    let full = rocket.mass_properties(0.0).unwrap();
    let half = rocket.mass_properties(1.5).unwrap();
    let empty = rocket.mass_properties(4.0).unwrap();
    let structure = rocket.structure_mass();
    let tol_kg = 1e-9;
    assert!((full.mass_kg - structure.mass_kg - 0.209).abs() < tol_kg);
    assert!((empty.mass_kg - structure.mass_kg - (0.209 - 0.0966)).abs() < tol_kg);
    assert!(full.mass_kg > half.mass_kg && half.mass_kg > empty.mass_kg);
    assert!(half.mass_flow_kg_s > 0.0 && empty.mass_flow_kg_s == 0.0);
    // The motor is aft of the rocket's centre, so burning its propellant moves the centre forward.
    assert!(empty.cg_m < full.cg_m);
    let dry = rocket.dry_mass_properties().unwrap();
    assert!((dry.mass_kg - empty.mass_kg).abs() < tol_kg);
    assert!((rocket.dry_cg_m() - empty.cg_m).abs() < 1e-12);
}

#[test]
fn the_flight_sees_the_same_rocket() {
    let rocket = first_rocket();
    let query = AeroQuery {
        mach: 0.3,
        airspeed_m_s: 102.0,
        air: hpr_api::AirState::sea_level_standard(),
        alpha_rad: 0.0,
        thrusting: true,
        time_s: 0.5,
    };
    let mut surfaces = Vec::new();
    let coefficients = rocket.aerodynamics(&query, &mut surfaces).unwrap();
    let margin = rocket.margin(0.0, 0.3).unwrap();
    let cn: f64 = surfaces.iter().map(|s| s.cn_alpha_per_rad).sum();
    assert!((cn - margin.cn_alpha_per_rad).abs() < 1e-12);
    // Under thrust the base loses the motor's area, so C_D0 is below the coasting value.
    let own_drag = rocket.own_drag();
    let context = hpr_api::DragContext {
        mach: query.mach,
        thrusting: query.thrusting,
        airspeed_m_s: query.airspeed_m_s,
        air: query.air,
        time_s: query.time_s,
    };
    assert!(own_drag.cd0(&context).unwrap() < rocket.cd0(0.3, false).unwrap());
    assert_eq!(coefficients.roll_forcing, 0.0);
    assert!(coefficients.roll_damping < 0.0);
    assert!(
        (rocket.thrust_n(0.5).unwrap() - (76.623 + (73.773 - 76.623) * (0.5 - 0.406) / (0.599 - 0.406))).abs() < 1e-9
    );
    assert_eq!(rocket.burnout_time_s(), 3.5);
    assert_eq!(rocket.ejection_time_s(0), Some(13.5));
    assert_eq!(rocket.ejection_time_s(1), None);
    let (nozzle_m, _) = rocket.nozzle();
    assert!((nozzle_m - 1.125).abs() < 1e-12, "the motor sticks out 5 mm past the 1.12 m tube: {nozzle_m}");
    assert_eq!(rocket.parachutes().len(), 1);
    // At angle of attack, body lift adds slope and moves the CP forward (Physics reference §4.4).
    let mut at_alpha = Vec::new();
    rocket.aerodynamics(&AeroQuery { alpha_rad: 5f64.to_radians(), ..query }, &mut at_alpha).unwrap();
    let cn_alpha: f64 = at_alpha.iter().map(|s| s.cn_alpha_per_rad).sum();
    let cp_alpha = at_alpha.iter().map(|s| s.cn_alpha_per_rad * s.cp_m).sum::<f64>() / cn_alpha;
    assert!(cn_alpha > cn && cp_alpha < margin.cp_m);
    assert!((rocket.axial_drag_coefficient(0.5, 10f64.to_radians()) - 0.5 * 1.18929).abs() < 1e-5);
}

/// The mistakes a user makes most, and what they are told.
#[test]
fn misuse_is_refused_with_what_was_expected_and_given() {
    let error = |result: hpr_api::Result<usize>| result.unwrap_err().to_string();
    let mut rocket = Rocket::new("r", 0.0563).unwrap();
    assert_eq!(
        error(rocket.add_tube(0.9, 0.001, "kraft_phenolic", TubeOptions::default())),
        "a rocket is built from the nose back: add the nose first, got a tube before it"
    );
    assert_eq!(
        error(rocket.add_fins(3, FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003, "birch_plywood"))),
        "fins go on or in a body part; add the nose and a tube first, got no body part"
    );
    assert_eq!(
        error(rocket.add_nose(NoseShape::Ogive, -0.2, "abs", NoseOptions::default())),
        "a nose's length must be a finite number above zero, got -0.2 m"
    );
    assert_eq!(
        error(rocket.add_nose(NoseShape::Ogive, 0.2, "unobtainium", NoseOptions::default())),
        hpr_models::material::find_material("unobtainium").unwrap_err().to_string()
    );
    assert_eq!(
        error(rocket.add_nose(NoseShape::Ogive, 0.2, "abs", NoseOptions { wall_m: Some(0.03), ..Default::default() })),
        "the nose `nose`'s wall must be above zero and thinner than its radius of 0.02815 m, got 0.03 m"
    );
    assert_eq!(
        "bullet".parse::<NoseShape>().unwrap_err().to_string(),
        "a shape must be one of conical, ogive, elliptical, power_series, parabolic_series, haack, got `bullet`"
    );
    rocket.add_nose(NoseShape::Ogive, 0.2, "abs", NoseOptions::default()).unwrap();
    assert_eq!(
        error(rocket.add_fins(3, FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003, "birch_plywood"))),
        "fins go on a body tube or a transition, got them after the nose `nose`; add a tube first"
    );
    assert_eq!(
        error(rocket.add_nose(NoseShape::Conical, 0.2, "abs", NoseOptions::default())),
        "a rocket has one nose, added first, got a second nose"
    );
    assert_eq!(
        error(rocket.add_tube(0.0, 0.001, "kraft_phenolic", TubeOptions::default())),
        "a tube's length must be a finite number above zero, got 0 m"
    );
    rocket.add_tube(0.9, 0.001, "kraft_phenolic", TubeOptions::default()).unwrap();
    assert_eq!(
        error(rocket.add_motor_tube(0.2, 0.06, 0.001, "kraft_phenolic", MotorTubeOptions::default())),
        "the inner tube `motor tube` must fit inside its body part's inner radius of 0.02715 m, got an outer radius of 0.031 m"
    );
    assert_eq!(
        error(rocket.add_fins(3, FinOptions::trapezoidal(0.1, 0.04, 0.0, 0.05, 0.003, "birch_plywood"))),
        "a fin's span must be a finite number above zero, got 0 m"
    );
    assert_eq!(
        error(rocket.add_fins(3, FinOptions::trapezoidal(0.002, 0.001, 0.04, 0.0, 0.003, "birch_plywood"))),
        "the fin set `fins`'s thickness must be less than its root chord of 0.002 m, got 0.003 m"
    );
    let before = rocket.components().len();
    assert!(rocket.add_mass(-1.0, MassOptions::default()).is_err());
    assert_eq!(rocket.components().len(), before, "a refused part leaves the rocket as it was");
    assert_eq!(
        rocket.set_motor(h54_motor()).unwrap_err().to_string(),
        "a motor goes in a motor tube; add one with add_motor_tube first, got none"
    );
    assert_eq!(
        error(rocket.add_parachute(
            "main",
            ParachuteOptions { cd_s_m2: Some(1.0), diameter_m: Some(1.0), ..Default::default() }
        )),
        "parachute `main` takes a canopy diameter_m or a cd_s_m2, got both"
    );
    assert_eq!(
        error(rocket.add_parachute(
            "main",
            ParachuteOptions { diameter_m: Some(1.0), trigger: "motor_delay".into(), ..Default::default() }
        )),
        "parachute `main` opens at motor 0's ejection charge; set a motor first, got 0 motors"
    );
    assert_eq!(
        error(rocket.add_parachute(
            "main",
            ParachuteOptions { diameter_m: Some(1.0), trigger: "sunset".into(), ..Default::default() }
        )),
        "a parachute's trigger must be one of apogee, altitude, time, motor_delay, lower_stage_separation, got `sunset`"
    );
}

fn material(name: &str, density_kg_m3: f64) -> PartMaterial {
    PartMaterial { name: name.into(), density_kg_m3 }
}

fn attached(name: &str, parent: usize, kind: ComponentKind) -> Component {
    Component { name: name.into(), kind, parent: Some(parent), overrides: Overrides::default() }
}

/// A rocket from the general list: a free-form fin set equal to a trapezoid flies as the
/// trapezoid does; a cluster's motors and a subcomponent override add up.
#[test]
fn the_component_list_expresses_what_design_files_need() {
    let build = |planform: Planform| {
        let mut r = first_rocket();
        let tube = 1;
        r.add_component(attached(
            "canards",
            tube,
            ComponentKind::FinSet(FinSet {
                count: 4,
                planform,
                thickness_m: 0.002,
                cross_section: CrossSection::Airfoil,
                cant_rad: 1f64.to_radians(),
                material: material("g10", 1850.0),
                roughness_m: 20e-6,
                placement: Placement { position: Position::Top, offset_m: 0.05 },
                lift_slope_2d_per_rad: None,
            }),
        ))
        .unwrap();
        r
    };
    let trapezoid = build(Planform::Trapezoidal { root_chord_m: 0.04, tip_chord_m: 0.02, span_m: 0.02, sweep_m: 0.01 });
    let free = build(Planform::FreeForm { points_m: vec![[0.0, 0.0], [0.01, 0.02], [0.03, 0.02], [0.04, 0.0]] });
    let (a, b) = (trapezoid.margin(0.0, 0.5).unwrap(), free.margin(0.0, 0.5).unwrap());
    assert!((a.cp_m - b.cp_m).abs() < 1e-12 && (a.cn_alpha_per_rad - b.cn_alpha_per_rad).abs() < 1e-12);
    assert!((trapezoid.cd0(0.5, false).unwrap() - free.cd0(0.5, false).unwrap()).abs() < 1e-12);
    // Canted canards force roll.
    assert!(trapezoid.roll_coefficients(0.3).0 > 0.0);
    // Canards ahead of the CG pull the CP forward.
    assert!(a.cp_m < first_rocket().margin(0.0, 0.5).unwrap().cp_m);
    // Half an ellipse on the same root and span has more area (π/4 · 0.04 · 0.02 against 0.0006 m²)
    // and the same unswept mid-chord, so more lift.
    let ellipse = build(Planform::Elliptical { root_chord_m: 0.04, span_m: 0.02 });
    assert!(ellipse.margin(0.0, 0.5).unwrap().cn_alpha_per_rad > a.cn_alpha_per_rad);

    // A body tube whose mass overrides its subcomponents: tube + fins + motor tube + bay.
    let mut overridden = first_rocket();
    overridden
        .update(|design| {
            design.components[1].overrides =
                Overrides { mass_kg: Some(0.5), cg_m: Some(0.45), overrides_subcomponents: true, cd: None };
            Ok(())
        })
        .unwrap();
    let nose_mass = {
        let mut nose_only = Rocket::new("n", 0.0563).unwrap();
        nose_only
            .add_nose(NoseShape::Ogive, 0.22, "abs", NoseOptions { wall_m: Some(0.0015), ..Default::default() })
            .unwrap();
        nose_only.structure_mass()
    };
    let structure = overridden.structure_mass();
    assert!((structure.mass_kg - nose_mass.mass_kg - 0.5).abs() < 1e-12);
    let expected_cg = (nose_mass.mass_kg * nose_mass.cg_m + 0.5 * (0.22 + 0.45)) / (nose_mass.mass_kg + 0.5);
    assert!((structure.cg_m - expected_cg).abs() < 1e-12);
}

#[test]
fn a_cluster_counts_every_motor() {
    let single = first_rocket();
    let mut cluster = first_rocket();
    cluster
        .update(|design| {
            if let ComponentKind::InnerTube(tube) = &mut design.components[2].kind {
                tube.outer_radius_m = 0.0152;
                tube.motor_mount = Some(MotorMount { overhang_m: 0.005, cluster_count: 3, cluster_radius_m: 0.0 });
            }
            Ok(())
        })
        .unwrap();
    assert!((cluster.thrust_n(1.0).unwrap() - 3.0 * single.thrust_n(1.0).unwrap()).abs() < 1e-9);
    let motors = cluster.mass_properties(0.0).unwrap().mass_kg - cluster.structure_mass().mass_kg;
    assert!((motors - 3.0 * 0.209).abs() < 1e-9);
}

#[test]
fn drag_is_positive_grows_with_roughness_and_falls_under_thrust() {
    let rocket = first_rocket();
    let mut rough = first_rocket();
    rough
        .update(|design| {
            for c in &mut design.components {
                match &mut c.kind {
                    ComponentKind::Nose(n) => n.roughness_m = 500e-6,
                    ComponentKind::BodyTube(t) => t.roughness_m = 500e-6,
                    ComponentKind::FinSet(f) => f.roughness_m = 500e-6,
                    _ => {}
                }
            }
            Ok(())
        })
        .unwrap();
    for mach in [0.05, 0.3, 0.6, 0.8] {
        let coasting = rocket.cd0(mach, false).unwrap();
        assert!(coasting > 0.2 && coasting < 1.0, "{mach}: {coasting}");
        assert!(rough.cd0(mach, false).unwrap() > coasting);
        assert!(rocket.cd0(mach, true).unwrap() < coasting);
    }
    assert!(Rocket::validated_mach_limit() > 0.5 && Rocket::validated_mach_limit() < 1.0);
    assert_eq!(rocket.validated_mach_limit(), Rocket::validated_mach_limit());
}

/// A nose and a 0.9 m tube of the page's 54 mm rocket, a 12 cm boattail to 40 mm when
/// `boattail`, then the fins `fins` adds on the last of them.
fn finned(boattail: bool, fins: impl FnOnce(&mut Rocket) -> hpr_api::Result<usize>) -> hpr_api::Result<Rocket> {
    let mut rocket = Rocket::new("finned", 0.0563)?;
    rocket.add_nose(NoseShape::Ogive, 0.22, "abs", NoseOptions::default())?;
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic", TubeOptions::default())?;
    if boattail {
        rocket.add_transition(0.12, 0.04, 0.0015, "kraft_phenolic", TransitionOptions::default())?;
    }
    fins(&mut rocket)?;
    Ok(rocket)
}

#[test]
fn free_form_fins_from_a_trapezoids_corners_are_the_trapezoid() {
    let trapezoid = FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003, "birch_plywood");
    let points = vec![[0.0, 0.0], [0.05, 0.045], [0.09, 0.045], [0.1, 0.0]];
    let a = finned(false, |r| r.add_fins(3, trapezoid.clone())).unwrap();
    let b = finned(false, |r| r.add_free_form_fins(3, points, trapezoid.clone())).unwrap();
    let (ma, mb) = (a.static_margin_cal(0.0, 0.3).unwrap(), b.static_margin_cal(0.0, 0.3).unwrap());
    assert!((ma - mb).abs() < 1e-9, "{ma} against {mb}");
    assert!((a.structure_mass().mass_kg - b.structure_mass().mass_kg).abs() < 1e-12);
    let error = finned(false, |r| r.add_free_form_fins(3, vec![[0.0, 0.0], [0.1, 0.0]], trapezoid)).unwrap_err();
    assert_eq!(error.to_string(), "a free-form fin needs at least 3 points, got 2");
}

#[test]
fn fins_on_a_boattail_go_on_it_and_steady_the_rocket() {
    let options = FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003, "birch_plywood");
    let finned_boattail = finned(true, |r| r.add_fins(3, options.clone())).unwrap();
    assert_eq!(finned_boattail.components().last().unwrap().parent, Some(2), "the fins are the boattail's");
    let bare_boattail = finned(true, |r| r.add_mass(0.0, MassOptions::default())).unwrap();
    let (with, without) =
        (finned_boattail.static_margin_cal(0.0, 0.3).unwrap(), bare_boattail.static_margin_cal(0.0, 0.3).unwrap());
    // Without fins the boattail's negative lift leaves the body unstable; the fins steady it.
    assert!(without < 0.0 && with > 3.0, "{with} with the fins against {without} without");
}
