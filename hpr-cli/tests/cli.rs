//! The `hpr` binary as a user runs it: `hpr models`, `hpr motors`, `hpr motors show`.

use std::process::{Command, Output};

use serde_json::Value;

fn hpr(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hpr")).args(args).output().expect("the hpr binary runs")
}

fn json_of(args: &[&str]) -> Value {
    let output = hpr(args);
    assert!(output.status.success(), "hpr {args:?}: {}", String::from_utf8_lossy(&output.stderr));
    serde_json::from_slice(&output.stdout).expect("hpr prints JSON")
}

#[test]
fn models_json_names_the_built_in_models() {
    let models = json_of(&["models", "--json"]);
    let names: Vec<(String, String)> = models
        .as_array()
        .unwrap()
        .iter()
        .map(|m| (m["kind"].as_str().unwrap().to_owned(), m["name"].as_str().unwrap().to_owned()))
        .collect();
    for (kind, name) in [
        ("atmosphere", "ussa1976"),
        ("atmosphere", "profile"),
        ("gravity", "constant"),
        ("gravity", "ellipsoidal"),
        ("gravity", "vertical"),
        ("gravity", "vertical_taylor"),
        ("wind", "constant"),
        ("wind", "power_law"),
        ("wind", "log_law"),
        ("wind", "layers"),
        ("wind", "profile"),
        ("drag", "build_up"),
        ("motor", "thrust_curve"),
    ] {
        assert!(names.contains(&(kind.to_owned(), name.to_owned())), "no {kind} `{name}` in {names:?}");
    }
    let motor = models.as_array().unwrap().iter().find(|m| m["name"] == "thrust_curve").unwrap();
    let diameter = motor["parameters"].as_array().unwrap().iter().find(|p| p["name"] == "diameter_m").unwrap();
    assert_eq!(diameter["unit"], "m");
    assert_eq!(diameter["required"], true);
}

#[test]
fn models_text_lists_each_with_its_source() {
    let output = hpr(&["models"]);
    assert!(output.status.success());
    let text = String::from_utf8(output.stdout).unwrap();
    assert!(text.contains("  thrust_curve: "), "{text}");
    assert!(text.contains("      source: "), "{text}");
}

#[test]
fn motors_json_lists_at_least_500() {
    let motors = json_of(&["motors", "--json"]);
    let list = motors.as_array().unwrap();
    assert!(list.len() >= 500, "only {}", list.len());
    for motor in list {
        assert!(motor["total_impulse_ns"].as_f64().unwrap() > 0.0);
        assert!(!motor["sources"].as_array().unwrap().is_empty());
    }
}

#[test]
fn motors_query_selects() {
    let cesaroni = json_of(&["motors", "cesaroni", "--json"]);
    assert!(cesaroni.as_array().unwrap().iter().all(|m| m["manufacturer"] == "Cesaroni Technology"));
    let output = hpr(&["motors", "H54"]);
    let text = String::from_utf8(output.stdout).unwrap();
    assert!(text.contains("168-H54-WH_LB-10A"), "{text}");
    assert!(text.lines().next().unwrap().starts_with("manufacturer"), "{text}");
}

#[test]
fn motors_show_h54_json_has_the_files_impulse() {
    let motor = json_of(&["motors", "show", "H54", "--json"]);
    // Cesaroni_H54.rse states Itot="168.197" N·s.
    let impulse_ns = motor["total_impulse_ns"].as_f64().unwrap();
    assert!((impulse_ns - 168.197).abs() < 0.01 * 168.197, "{impulse_ns}");
    assert_eq!(motor["delays_s"], serde_json::json!([3.0, 5.0, 7.0, 8.0, 9.0]));
    assert!(motor["points"].as_array().unwrap().len() > 10);
    assert_eq!(motor["sources"][0], "Cesaroni_H54.eng");
    assert_eq!(motor["openrocket_digest"].as_str().unwrap().len(), 32);
}

#[test]
fn motors_show_h54_matches_the_eng_file_shared_data() {
    let Some(path) = hpr_testing::shared_data("motors/Cesaroni_H54.eng") else { return };
    let file_ns = hpr_formats::motor_file::read_motor_file(path).unwrap()[0].total_impulse_ns();
    let motor = json_of(&["motors", "show", "H54", "--json"]);
    let shown_ns = motor["total_impulse_ns"].as_f64().unwrap();
    assert!((shown_ns - file_ns).abs() < 0.01 * file_ns, "shown {shown_ns}, file {file_ns}");
}

#[test]
fn motors_show_text_plots_the_curve() {
    let output = hpr(&["motors", "show", "Cesaroni H54"]);
    assert!(output.status.success());
    let text = String::from_utf8(output.stdout).unwrap();
    assert!(text.starts_with("Cesaroni Technology 168-H54-WH_LB-10A (H54)\n"), "{text}");
    assert!(text.contains("  delays            3, 5, 7, 8, 9 s"), "{text}");
    assert!(text.contains("thrust N\n") && text.contains('#'), "{text}");
}

#[test]
fn an_unknown_motor_fails_with_the_librarys_message() {
    let output = hpr(&["motors", "show", "Z9000"]);
    assert!(!output.status.success());
    let error = String::from_utf8(output.stderr).unwrap();
    assert!(error.starts_with("error: no motor with a bundled thrust curve matches `Z9000`; nearest: "), "{error}");
}

fn shared_weather_file(name: &str) -> Option<String> {
    hpr_testing::shared_data(&format!("rocketpy/data/weather/{name}")).map(|path| path.display().to_string())
}

#[test]
fn sim_flies_a_day_of_an_era5_file_and_prints_its_air_shared_data() {
    let Some(file) = shared_weather_file("bella_lui_weather_data_ERA5.nc") else { return };
    let args = [
        "sim",
        "--weather",
        &file,
        "--time",
        "2020-02-22T13:00Z",
        "--latitude",
        "47.213476",
        "--longitude",
        "9.003336",
        "--elevation",
        "407",
    ];
    let output = hpr(&args);
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(
        text.contains("air profile (bella_lui_weather_data_ERA5.nc at 2020-02-22T13:00Z, 47.213476° N 9.003336° E: 14 levels from 241 m to 4378 m, ussa1976 beyond)"),
        "{text}"
    );
    assert!(text.contains("wind profile (14 levels of the same file)"), "{text}");
    let outside =
        hpr(&["sim", "--weather", &file, "--time", "2020-02-23T13:00Z", "--latitude", "47.2", "--longitude", "9.0"]);
    assert!(!outside.status.success());
    assert_eq!(
        String::from_utf8_lossy(&outside.stderr),
        "error: bella_lui_weather_data_ERA5.nc: the time 2020-02-23T13:00Z is outside the file's, from 2020-02-22T00:00Z to 2020-02-22T18:00Z\n"
    );
}

#[test]
fn sim_flies_every_registered_wind_and_gravity_by_name() {
    for (flag, value) in [
        ("--wind", "power_law:reference_speed_m_s=4,from_deg=270"),
        ("--wind", "log_law:reference_speed_m_s=4,from_deg=270"),
        ("--wind", "constant:speed_m_s=3,from_deg=90"),
        ("--gravity", "constant:g_m_s2=9.81"),
        ("--gravity", "vertical_taylor"),
        ("--atmosphere", "ussa1976"),
    ] {
        let output = hpr(&["sim", flag, value]);
        assert!(output.status.success(), "{flag} {value}: {}", String::from_utf8_lossy(&output.stderr));
        let text = String::from_utf8_lossy(&output.stdout);
        let name = value.split(':').next().unwrap();
        assert!(text.contains(name), "{flag} {value}: {text}");
    }
    let unknown = hpr(&["sim", "--gravity", "constant:g=9.81"]);
    assert_eq!(
        String::from_utf8_lossy(&unknown.stderr),
        "error: the gravity `constant` has no parameter `g`; its parameters are: g_m_s2\n"
    );
}

#[test]
fn a_wind_speed_flag_replaces_a_weather_files_wind_and_keeps_its_air() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/../hpr-formats/tests/fixtures/weather/era5_like_netcdf4.nc");
    let day = ["sim", "--weather", file, "--time", "2020-02-22T06:00Z", "--latitude", "47.5", "--longitude", "9"];
    let text = |extra: &[&str]| {
        let output = hpr(&[&day[..], extra].concat());
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        String::from_utf8(output.stdout).unwrap()
    };
    let files_wind = text(&[]);
    assert!(files_wind.contains("; wind profile (4 levels of the same file);"), "{files_wind}");
    let calm = text(&["--wind", "0"]);
    assert!(calm.contains("; wind 0 m/s from 270°;"), "{calm}");
    assert!(calm.contains("air profile (era5_like_netcdf4.nc at 2020-02-22T06:00Z"), "{calm}");
}

#[test]
fn sim_flies_a_wyoming_sounding_picked_by_its_time_and_a_csv_profile() {
    let folder = concat!(env!("CARGO_MANIFEST_DIR"), "/../hpr-formats/tests/fixtures/weather/");
    let page = format!("{folder}wyoming_two_soundings.html");
    let output = hpr(&["sim", "--weather", &page, "--time", "2020-02-22T12:00Z", "--elevation", "400"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = String::from_utf8(output.stdout).unwrap();
    assert!(
        text.contains("air profile (wyoming_two_soundings.html: 99999 HPR Testfield Observations at 12Z 22 Feb 2020 (2020-02-22T12:00Z): 7 levels from 1190 m to 5625 m, ussa1976 beyond)"),
        "{text}"
    );
    let csv = format!("{folder}profile.csv");
    let output = hpr(&["sim", "--weather", &csv, "--elevation", "400"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(String::from_utf8(output.stdout)
        .unwrap()
        .contains("air profile (profile.csv: 5 levels from 1190 m to 5620 m"));
    let output = hpr(&["sim", "--weather", &page, "--elevation", "400"]);
    assert_eq!(
        String::from_utf8_lossy(&output.stderr),
        "error: wyoming_two_soundings.html: the page holds 2 soundings (2020-02-22T00:00Z, 2020-02-22T12:00Z): give the launch time of one\n"
    );
}
