//! the Physics reference's worked example rocket (§4.5-§5.4) built from components: the whole rocket's
//! normal-force slope, centre of pressure, margin, body lift and drag build-up as the sheet
//! tabulates them.

#![allow(clippy::unwrap_used)]

use hpr_engine::rocket::*;

fn plain(name: &str) -> PartMaterial {
    PartMaterial { name: name.into(), density_kg_m3: 1000.0 }
}

/// Tangent-ogive nose 0.30 m on d = 0.10 m, body tube 1.20 m, four fins (C_r 0.20, C_t 0.10,
/// s 0.10, X_t 0.10, t 3 mm) flush with the base; the CG put at 0.95 m by an override.
fn worked_example(cross_section: CrossSection, body_lift: bool) -> Rocket {
    let mut rocket = Rocket::new("Physics reference §4.5", 0.1).unwrap();
    rocket
        .add_component(Component {
            name: "nose".into(),
            kind: ComponentKind::Nose(Nose {
                profile: Profile::new(NoseShape::Ogive, None).unwrap(),
                length_m: 0.3,
                base_radius_m: None,
                wall_m: None,
                shoulder: None,
                material: plain("wood"),
                roughness_m: REGULAR_PAINT_ROUGHNESS_M,
            }),
            parent: None,
            overrides: Overrides::default(),
        })
        .unwrap();
    let tube = rocket
        .add_component(Component {
            name: "tube".into(),
            kind: ComponentKind::BodyTube(BodyTube {
                length_m: 1.2,
                outer_radius_m: None,
                wall_m: 0.002,
                material: plain("paper"),
                roughness_m: REGULAR_PAINT_ROUGHNESS_M,
            }),
            parent: None,
            overrides: Overrides::default(),
        })
        .unwrap();
    rocket
        .add_component(Component {
            name: "fins".into(),
            kind: ComponentKind::FinSet(FinSet {
                count: 4,
                planform: Planform::Trapezoidal { root_chord_m: 0.2, tip_chord_m: 0.1, span_m: 0.1, sweep_m: 0.1 },
                thickness_m: 0.003,
                cross_section,
                cant_rad: 0.0,
                material: plain("plywood"),
                roughness_m: REGULAR_PAINT_ROUGHNESS_M,
                placement: Placement { position: Position::Bottom, offset_m: 0.0 },
                lift_slope_2d_per_rad: None,
            }),
            parent: Some(tube),
            overrides: Overrides::default(),
        })
        .unwrap();
    rocket.set_overrides(RocketOverrides { cg_m: Some(0.95), ..Default::default() }).unwrap();
    rocket.set_body_lift(body_lift);
    rocket
}

#[test]
fn the_whole_rocket_has_the_sheets_slopes_centres_and_margins() {
    let rocket = worked_example(CrossSection::Square, true);
    // Physics reference §4.5: (M, C_Nα total, X_cp m, margin with CG at 0.95 m)
    for (mach, cn, cp, margin) in [
        (0.0, 11.49321, 1.16675, 2.17),
        (0.3, 11.57936, 1.16837, 2.18),
        (0.5, 11.74019, 1.17131, 2.21),
        (0.7, 12.00230, 1.17594, 2.26),
    ] {
        let m = rocket.margin(0.0, mach).unwrap();
        assert!((m.cn_alpha_per_rad - cn).abs() < 2e-4, "C_Nα at Mach {mach}: {}", m.cn_alpha_per_rad);
        // The sheet keeps the fins' centre of pressure at Barrowman's quarter chord at every Mach
        // number; hpr, as OpenRocket, moves it aft from Mach 0.5 toward the supersonic value, which
        // at Mach 0.7 puts the whole CP 1.2 mm aft of the sheet's (0.01 calibres).
        let (tol_cp_m, tol_cal) = if mach <= 0.5 { (1e-5, 0.005) } else { (1.5e-3, 0.02) };
        assert!((m.cp_m - cp).abs() < tol_cp_m, "X_cp at Mach {mach}: {}", m.cp_m);
        assert!((m.margin_cal - margin).abs() < tol_cal, "margin at Mach {mach}: {}", m.margin_cal);
    }
}

#[test]
fn body_lift_moves_the_cp_forward_as_the_sheet_tabulates() {
    let rocket = worked_example(CrossSection::Square, true);
    let mut surfaces = Vec::new();
    // Physics reference §4.5 at Mach 0.3: (α°, C_Nα total, X_cp m, C_N)
    for (deg, cn_alpha, cp, cn) in
        [(2.0, 12.26366, 1.14770, 0.42808), (5.0, 13.28494, 1.12090, 1.15933), (10.0, 14.95951, 1.08505, 2.61093)]
    {
        let alpha = f64::to_radians(deg);
        rocket.lifting_surfaces(0.3, alpha, &mut surfaces);
        let total: f64 = surfaces.iter().map(|s| s.cn_alpha_per_rad).sum();
        let x_cp = surfaces.iter().map(|s| s.cn_alpha_per_rad * s.cp_m).sum::<f64>() / total;
        assert!((total - cn_alpha).abs() < 2e-3, "C_Nα at {deg}°: {total}");
        assert!((x_cp - cp).abs() < 2e-4, "X_cp at {deg}°: {x_cp}");
        assert!((total * alpha - cn).abs() < 1e-3, "C_N at {deg}°: {}", total * alpha);
    }
    // Without body lift the CP stays put.
    let linear = worked_example(CrossSection::Square, false);
    linear.lifting_surfaces(0.3, 10f64.to_radians(), &mut surfaces);
    let total: f64 = surfaces.iter().map(|s| s.cn_alpha_per_rad).sum();
    let x_cp = surfaces.iter().map(|s| s.cn_alpha_per_rad * s.cp_m).sum::<f64>() / total;
    assert!((x_cp - 1.16837).abs() < 2e-3, "{x_cp}");
}

#[test]
fn the_drag_builds_up_as_the_sheet_says() {
    // Physics reference §5.4, sea level, Mach 0.3 (v = 102.088 m/s), regular paint: friction 0.30520 with
    // OpenRocket's code form factor, base 0.13170, fins 0.08653 / 0.01313 / 0.00306.
    let tol = 5e-5;
    for (section, fins) in
        [(CrossSection::Square, 0.08653), (CrossSection::Rounded, 0.01313), (CrossSection::Airfoil, 0.00306)]
    {
        let b = worked_example(section, true).drag_breakdown(0.3, false).unwrap();
        assert!((b.friction - 0.30520).abs() < tol, "friction {}", b.friction);
        assert!((b.base - 0.13170).abs() < tol, "base {}", b.base);
        assert!((b.fin_pressure - fins).abs() < tol, "fins {}", b.fin_pressure);
        assert!(
            b.body_pressure.abs() < 1e-5,
            "a tangent ogive at Mach 0.3 has almost no pressure drag: {}",
            b.body_pressure
        );
        assert!((b.total - (0.30520 + 0.13170 + fins)).abs() < 2.0 * tol, "total {}", b.total);
    }
}

#[test]
fn hoerners_base_drag_is_chosen_on_the_rocket_and_kept_in_its_design() {
    // The sheet's body friction is 0.2388 of its 0.30520 (the fins' 0.0664 apart): Hoerner's
    // base 0.029/√0.2388 at Mach 0 is 0.4945 of OpenRocket's 0.12, at every Mach number.
    let mut rocket = worked_example(CrossSection::Square, true);
    let openrocket = rocket.drag_breakdown(0.3, false).unwrap();
    rocket.set_base_drag(hpr_engine::aero::drag::BaseDrag::Hoerner).unwrap();
    let hoerner = rocket.drag_breakdown(0.3, false).unwrap();
    assert!((hoerner.base / openrocket.base - 0.4945).abs() < 1e-3, "{} of {}", hoerner.base, openrocket.base);
    assert_eq!(hoerner.friction, openrocket.friction);
    assert_eq!(hoerner.fin_pressure, openrocket.fin_pressure);
    // The choice is in the design's JSON, and OpenRocket's (the default) is not written.
    let json = serde_json::to_value(rocket.design()).unwrap();
    assert_eq!(json["base_drag"], "hoerner");
    let plain = serde_json::to_value(worked_example(CrossSection::Square, true).design()).unwrap();
    assert!(plain.get("base_drag").is_none());
}
