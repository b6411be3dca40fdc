//! OpenRocket's example designs, read by hpr's `.ork` reader and asked for their stability and
//! drag, against what OpenRocket stored in each file's default configuration's simulation: the
//! centre of pressure and drag coefficient at the first coasting row at an angle of attack below
//! 0.005 rad, and the mass and centre of gravity at ignition. Needs `/work/shared/data` (OpenRocket 24.12's examples); skips
//! with a message without it.

#![allow(clippy::unwrap_used)]

/// (file, time s, Mach, OpenRocket's CP m, its mass at ignition kg, its CG at ignition m), read
/// from the files' stored "flightdata" rows.
const STORED: [(&str, f64, f64, f64, f64, f64); 7] = [
    ("3D printable nose cone and fins.ork", 1.003, 0.135, 0.260, 0.076, 0.236),
    ("A simple model rocket.ork", 1.997, 0.265, 0.320, 0.071, 0.260),
    ("ARC payload rocket.ork", 1.572, 0.364, 0.787, 0.357, 0.637),
    ("Chute release.ork", 1.912, 0.298, 0.833, 1.039, 0.491),
    ("Clustered motors.ork", 1.991, 0.270, 0.522, 0.262, 0.464),
    ("Deployable payload.ork", 1.967, 0.220, 0.395, 0.088, 0.294),
    ("Dual parachute deployment.ork", 0.444, 0.548, 1.204, 1.692, 0.979),
];

#[test]
fn openrockets_examples_have_openrockets_centre_of_pressure_shared_data() {
    let Some(examples) = hpr_testing::shared_data("openrocket/examples") else { return };
    for (file, time_s, mach, cp_m, mass_kg, cg_m) in STORED {
        let loaded = hpr_formats::from_file::rocket_from_file(examples.join(file), &Default::default()).unwrap();
        let rocket = loaded.rocket;
        let margin = rocket.margin(time_s, mach).unwrap();
        let ignition = rocket.mass_properties(0.0).unwrap();
        println!(
            "{file}: CP {:.4} against {cp_m}, mass {:.4} against {mass_kg}, CG {:.4} against {cg_m}",
            margin.cp_m, ignition.mass_kg, ignition.cg_m
        );
        // The CP is geometry and Barrowman: to 0.5% (OpenRocket's is stored to the millimetre).
        assert!((margin.cp_m - cp_m).abs() / cp_m < 0.005, "{file}: CP {}", margin.cp_m);
        // Mass and CG also hold the motor, whose masses come from hpr's catalogue and not
        // OpenRocket's database (the file stores no motor masses). The 3D printable rocket is
        // 3.1 g (4%) lighter than OpenRocket's; its Estes B6 weighs 15.6 g in hpr's catalogue,
        // and a heavier B6 in OpenRocket's database would explain it: the structure's parts, as
        // the other examples show, come out as OpenRocket's.
        assert!((ignition.mass_kg - mass_kg).abs() / mass_kg < 0.05, "{file}: mass {}", ignition.mass_kg);
        assert!((ignition.cg_m - cg_m).abs() < 0.006, "{file}: CG {}", ignition.cg_m);
    }
}

/// (file, Mach, Reynolds number, OpenRocket's C_D, has rail buttons) at the same rows.
const STORED_DRAG: [(&str, f64, f64, f64, bool); 9] = [
    ("3D printable nose cone and fins.ork", 0.135, 1.099e6, 0.752, false),
    ("A simple model rocket.ork", 0.265, 2.570e6, 0.630, false),
    ("ARC payload rocket.ork", 0.364, 8.803e6, 0.669, false),
    ("Chute release.ork", 0.298, 7.482e6, 0.536, true),
    ("Clustered motors.ork", 0.270, 4.308e6, 0.620, false),
    ("Deployable payload.ork", 0.220, 2.515e6, 0.659, false),
    ("Dual parachute deployment.ork", 0.548, 18.52e6, 0.846, true),
    ("Simulation extensions.ork", 0.489, 26.30e6, 0.593, false),
    ("Simulation scripting.ork", 0.491, 26.44e6, 0.593, false),
];

#[test]
fn openrockets_examples_have_openrockets_drag_shared_data() {
    let Some(examples) = hpr_testing::shared_data("openrocket/examples") else { return };
    let air = hpr_api::AirState::sea_level_standard();
    for (file, mach, reynolds, cd, buttons) in STORED_DRAG {
        let rocket = hpr_formats::from_file::rocket_from_file(examples.join(file), &Default::default()).unwrap().rocket;
        // The airspeed that gives OpenRocket's Reynolds number on the body's length.
        let airspeed = reynolds * air.viscosity_pa_s / (air.density_kg_m3 * rocket.body_length_m());
        let ours = rocket.drag_breakdown_in(mach, airspeed, &air, false).unwrap().total;
        let gap = (ours - cd) / cd;
        println!("{file}: C_D0 {ours:.3} against {cd} ({:+.1}%)", 100.0 * gap);
        if buttons {
            // Rail buttons: hpr takes the Physics reference's stagnation drag on the button's disc, which
            // OpenRocket's newer model (a cylinder in the boundary layer) makes far smaller; that
            // puts these two 5 to 10% above. Held so a change shows.
            assert!(gap > 0.0 && gap < 0.12, "{file}: {ours}");
        } else {
            assert!(gap.abs() < 0.02, "{file}: {ours}");
        }
    }
}
