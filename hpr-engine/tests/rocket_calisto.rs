//! RocketPy's Calisto: hpr's stability and mass properties against RocketPy's record, and the
//! validation design file kept equal to the rocket built here.

#![allow(clippy::unwrap_used)]

mod rocket_support;

use hpr_engine::airframe::Airframe;
use rocket_support::calisto::{calisto, NOSE_TIP_Z_M};

const REFERENCE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/rocketpy/reference/calisto-static.json");
const DESIGN: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/designs/rocketpy-calisto-tests-motor-at-minus-1.373.json");

fn reference() -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(REFERENCE).unwrap()).unwrap()
}

fn number(value: &serde_json::Value, path: &[&str]) -> f64 {
    path.iter().fold(value, |v, key| &v[*key]).as_f64().unwrap_or_else(|| panic!("{path:?} is not a number"))
}

fn relative(ours: f64, theirs: f64) -> f64 {
    (ours - theirs).abs() / theirs.abs()
}

#[test]
fn calistos_stability_is_rocketpys_within_two_percent() {
    let rocket = calisto();
    let reference = reference();
    let tol_fraction = 0.02;
    for (mach, key) in [(0.0, "mach_0"), (0.3, "mach_0_3")] {
        let margin = rocket.margin(0.0, mach).unwrap();
        let cn = number(&reference, &["summary", &format!("cn_alpha_per_rad_{key}")]);
        let cp = number(&reference, &["summary", &format!("cp_from_nose_tip_m_{key}")]);
        let static_margin = number(&reference, &["summary", &format!("static_margin_cal_t0_{key}")]);
        println!(
            "Mach {mach}: CNα {:.5} vs {cn:.5}, CP {:.5} vs {cp:.5} m, margin {:.4} vs {static_margin:.4} cal",
            margin.cn_alpha_per_rad, margin.cp_m, margin.margin_cal
        );
        assert!(relative(margin.cn_alpha_per_rad, cn) < tol_fraction, "CNα at Mach {mach}");
        assert!(relative(margin.cp_m, cp) < tol_fraction, "CP at Mach {mach}");
        assert!(relative(margin.margin_cal, static_margin) < tol_fraction, "margin at Mach {mach}");
    }
}

#[test]
fn calistos_mass_and_inertia_are_the_overrides() {
    let rocket = calisto();
    let structure = rocket.structure_mass();
    assert_eq!(structure.mass_kg, 14.426);
    assert_eq!(structure.cg_m, NOSE_TIP_Z_M);
    assert_eq!(structure.inertia_transverse_kg_m2, 6.321);
    assert_eq!(structure.inertia_axial_kg_m2, 0.034);
    // With the motor at ignition, RocketPy's totals (its motor's inertia model differs a little).
    let reference = reference();
    let at_ignition = rocket.mass_properties(0.0).unwrap();
    let tol_kg = 1e-9;
    assert!((at_ignition.mass_kg - number(&reference, &["summary", "mass_at_ignition_kg"])).abs() < tol_kg);
    let tol_m = 1e-6;
    assert!((at_ignition.cg_m - number(&reference, &["summary", "cg_at_ignition_from_nose_tip_m"])).abs() < tol_m);
    let inertia = reference["summary"]["inertia_at_ignition_about_cg_kg_m2"][0].as_f64().unwrap();
    assert!(relative(at_ignition.inertia_transverse_kg_m2, inertia) < 0.01, "{}", at_ignition.inertia_transverse_kg_m2);
    // The dry centre of mass: 5.5 mm forward of RocketPy's (the casing's centre, see calisto.rs).
    let dry_tol_m = 0.006;
    assert!((rocket.dry_cg_m() - number(&reference, &["summary", "dry_cg_from_nose_tip_m"])).abs() < dry_tol_m);
}

/// RocketPy's power-off drag curve for Calisto (its `powerOffDragCurve.csv`, as the reference
/// record carries it), linearly interpolated.
fn rocketpy_power_off_cd(mach: f64) -> f64 {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/rocketpy/reference/calisto-calm.json");
    let record: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let points: Vec<(f64, f64)> = record["inputs"]["rocket"]["drag"]["power_off_mach_cd"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect();
    let i = points.partition_point(|p| p.0 < mach).clamp(1, points.len() - 1);
    let ((m0, c0), (m1, c1)) = (points[i - 1], points[i]);
    c0 + (c1 - c0) * (mach - m0) / (m1 - m0)
}

/// The table "How a flight is simulated" shows: hpr's own C_D0 for Calisto against RocketPy's
/// curve, in sea-level standard air.
pub fn calisto_drag_table() -> String {
    let rocket = calisto();
    let mut table = String::from("| Mach | RocketPy's C_D (power off) | hpr's C_D0 coasting | hpr's C_D0 burning | hpr − RocketPy, coasting |\n|---|---|---|---|---|\n");
    for mach in [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2] {
        let theirs = rocketpy_power_off_cd(mach);
        let coasting = rocket.cd0(mach, false).unwrap();
        let burning = rocket.cd0(mach, true).unwrap();
        table += &format!(
            "| {mach:.1} | {theirs:.3} | {coasting:.3} | {burning:.3} | {:+.0}% |\n",
            100.0 * (coasting - theirs) / theirs
        );
    }
    table
}

#[test]
fn the_book_shows_calistos_drag_against_rocketpys() {
    let table = calisto_drag_table();
    let chapter =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/src/how-a-flight-is-simulated.md"))
            .unwrap();
    assert!(chapter.contains(&table), "the chapter's Calisto table differs from what the code computes now:\n{table}");
    // Subsonic, hpr's build-up is above RocketPy's curve; past Mach 1 it falls below.
    assert!(rocket_cd_gap(0.3) > 0.0 && rocket_cd_gap(1.2) < 0.0);
}

fn rocket_cd_gap(mach: f64) -> f64 {
    calisto().cd0(mach, false).unwrap() - rocketpy_power_off_cd(mach)
}

/// The committed design file is this rocket; `HPR_BLESS=1 cargo test -p hpr-engine
/// --test rocket_calisto` rewrites it after a deliberate change.
#[test]
fn the_validation_design_file_is_this_calisto() {
    let rocket = calisto();
    if hpr_testing::bless() {
        std::fs::create_dir_all(std::path::Path::new(DESIGN).parent().unwrap()).unwrap();
        std::fs::write(DESIGN, rocket.design_json().unwrap() + "\n").unwrap();
    }
    let text = std::fs::read_to_string(DESIGN).unwrap();
    let read = hpr_engine::rocket::Rocket::from_json(&text).unwrap();
    assert!(read == rocket, "the design file differs from the rocket built here");
}
