//! The example crate's own binary is the whole `hpr` command with its model: `hpr-ekman models`
//! lists `ekman`, and `hpr-ekman sim --wind ekman:...` and `--site` fly it.

#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

use std::process::Command;

fn hpr_ekman(arguments: &[&str]) -> String {
    let output = Command::new(env!("CARGO_BIN_EXE_hpr-ekman")).args(arguments).output().unwrap();
    assert!(output.status.success(), "{arguments:?}: {}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout).unwrap()
}

/// The landing's east and north, m, from `hpr sim --json`.
fn landing(arguments: &[&str]) -> (f64, f64) {
    let record: serde_json::Value =
        serde_json::from_str(&hpr_ekman(&[&["sim", "--json"], arguments].concat())).unwrap();
    let landing = &record["summary"]["landing"];
    (landing["east_m"].as_f64().unwrap(), landing["north_m"].as_f64().unwrap())
}

#[test]
fn its_models_list_holds_the_crates_own_wind_beside_hprs() {
    let listing = hpr_ekman(&["models"]);
    assert!(listing.contains("ekman"), "{listing}");
    assert!(listing.contains("Holton and Hakim"), "{listing}");
    assert!(listing.contains("power_law"), "{listing}");
}

#[test]
fn it_flies_its_own_wind_by_name_downwind_and_turned_left() {
    let calm = landing(&["--wind", "0"]);
    let (east_m, north_m) = landing(&["--wind", "ekman:geostrophic_speed_m_s=10,from_deg=270,depth_m=800"]);
    // A west wind aloft carries it east; the boundary layer's wind, backed toward the north,
    // carries it north as well.
    assert!(east_m > calm.0 + 50.0, "east {east_m} m, calm {calm:?}");
    assert!(north_m > calm.1 + 5.0, "north {north_m} m, calm {calm:?}");
    let summary = hpr_ekman(&["sim", "--wind", "ekman:geostrophic_speed_m_s=10,from_deg=270"]);
    assert!(summary.contains("wind ekman"), "{summary}");
}

#[test]
fn its_wind_is_checked_against_its_own_parameters() {
    let output =
        Command::new(env!("CARGO_BIN_EXE_hpr-ekman")).args(["sim", "--wind", "ekman:speed_m_s=10"]).output().unwrap();
    assert_eq!(
        String::from_utf8_lossy(&output.stderr),
        "error: the wind `ekman` has no parameter `speed_m_s`; its parameters are: geostrophic_speed_m_s, from_deg, depth_m\n"
    );
}
