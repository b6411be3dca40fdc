//! `hpr mc` run as a user runs it: the bundled rocket, a design file, exports and bad flags.

use std::process::Command;

fn hpr(arguments: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_hpr")).args(arguments).output().expect("the hpr binary runs")
}

const LEVEL_1: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/fixtures/ork/guides/level-1.ork");

#[test]
fn hpr_mc_with_no_design_flies_the_bundled_rocket_and_prints_its_spread() {
    let output = hpr(&["mc", "--runs", "6", "--seed", "3", "--impulse-sd", "0.03", "--wind-sd", "0.2"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = String::from_utf8(output.stdout).unwrap();
    assert!(text.starts_with("My 54 mm rocket: 6 flights, seed 3"), "{text}");
    assert!(text.contains("6 flown, 0 failed"));
    assert!(text.contains("apogee, m") && text.contains("95% next flight"));
}

#[test]
fn the_export_is_the_runs_csv_and_the_json_its_summaries() {
    let dir = std::env::temp_dir().join(format!("hpr-mc-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("run.csv");
    let csv_path = csv.to_str().unwrap();
    let common =
        ["mc", LEVEL_1, "--runs", "5", "--seed", "2026", "--wind", "4", "--wind-from", "270", "--mass-sd", "0.02"];
    let output = hpr(&[&common[..], &["--export", csv_path, "--json"]].concat());
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(json["runs"], 5);
    assert_eq!(json["seed"], 2026);
    assert_eq!(json["dispersion"]["mass_sd_fraction"], 0.02);
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("# hpr ") && lines[0].ends_with("monte carlo: seed 2026, runs 5"));
    assert!(lines[2].starts_with("flight,mass_scale,cg_shift_m,drag_scale,motor_1_impulse_scale"));
    assert_eq!(lines.len(), 3 + 5);
    // The same run again writes the same bytes.
    let again = dir.join("again.csv");
    assert!(hpr(&[&common[..], &["--export", again.to_str().unwrap()]].concat()).status.success());
    assert_eq!(std::fs::read(&again).unwrap(), text.as_bytes());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_flags_are_refused_with_what_was_given() {
    let output = hpr(&["mc", "--runs", "2", "--drag-sd", "-0.1"]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains("drag_sd_fraction must be a finite standard deviation, zero or more, got -0.1"),
        "{message}"
    );
    let output = hpr(&["mc", "--runs", "0"]);
    assert!(String::from_utf8_lossy(&output.stderr).contains("a run takes 1 to 100000 flights, got 0"));
    let output = hpr(&["mc", "--runs", "2", "--export", "run.txt"]);
    assert!(String::from_utf8_lossy(&output.stderr).contains("--export writes a .csv or .parquet file, got run.txt"));
}

#[test]
fn the_export_is_byte_identical_on_one_thread_and_on_two() {
    let dir = std::env::temp_dir().join(format!("hpr-mc-threads-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let export = |threads: &str| {
        let path = dir.join(format!("run-{threads}.csv"));
        let output = Command::new(env!("CARGO_BIN_EXE_hpr"))
            .env("RAYON_NUM_THREADS", threads)
            .args(["mc", "--runs", "8", "--seed", "11", "--impulse-sd", "0.04", "--wind-from-sd", "20"])
            .args(["--heading-sd", "5", "--deployment-lag-sd", "0.3", "--export", path.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        std::fs::read(&path).unwrap()
    };
    assert_eq!(export("1"), export("2"));
    std::fs::remove_dir_all(&dir).unwrap();
}

const CALISTO: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/designs/rocketpy-calisto-tests-motor-at-minus-1.373.json");

#[test]
fn the_sensitivity_table_names_each_scattered_input_on_the_bundled_rocket_and_calisto() {
    let scatter = ["--mass-sd", "0.02", "--drag-sd", "0.05", "--impulse-sd", "0.03", "--wind-sd", "0.2"];
    for design in [None, Some(CALISTO)] {
        let mut arguments = vec!["mc", "--runs", "30", "--seed", "4", "--wind", "5", "--sensitivity"];
        arguments.extend(design);
        arguments.extend(scatter);
        let output = hpr(&arguments);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let text = String::from_utf8(output.stdout).unwrap();
        assert!(text.contains("sensitivity over 30 flights"), "{text}");
        for outcome in ["apogee_m", "max_speed_m_s", "rail_exit_speed_m_s", "landing_east_m", "landing_distance_m"] {
            assert!(text.contains(&format!("\n{outcome}: mean ")), "{outcome} missing:\n{text}");
        }
        for input in ["mass_scale", "drag_scale", "motor_1_impulse_scale", "wind_speed_scale"] {
            assert!(text.contains(&format!("  {input} ")), "{input} missing:\n{text}");
        }
        // The apogee's biggest driver of these is the impulse or the drag, on both rockets.
        let apogee = text.split("\napogee_m: ").nth(1).unwrap();
        let first = apogee.lines().nth(2).unwrap().split_whitespace().next().unwrap();
        assert!(["motor_1_impulse_scale", "drag_scale"].contains(&first), "{apogee}");
    }
    let output = hpr(&["mc", "--runs", "30", "--impulse-sd", "0.03", "--sensitivity", "--json"]);
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(json["sensitivity"]["inputs"], serde_json::json!(["motor_1_impulse_scale"]));
    let share = json["sensitivity"]["outcomes"][0]["inputs"][0]["variance_share"].as_f64().unwrap();
    assert!(share > 0.9, "{share}");
}

#[test]
fn the_descent_flown_at_the_terminal_velocity_lands_where_the_integrated_one_does() {
    let landing = |descent: &str| {
        let output = hpr(&["sim", "--descent", descent, "--json"]);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
        let landing = &json["summary"]["landing"];
        (
            landing["east_m"].as_f64().unwrap(),
            landing["north_m"].as_f64().unwrap(),
            landing["distance_m"].as_f64().unwrap(),
        )
    };
    let (east, north, distance) = landing("integrated");
    let (east_t, north_t, _) = landing("terminal");
    let apart_m = (east - east_t).hypot(north - north_t);
    assert!(apart_m < 0.005 * distance, "{apart_m} m apart of a {distance} m drift");
    let output = hpr(&["mc", "--runs", "3", "--descent", "integrated", "--wind-sd", "0.2"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    // The terminal descent is the default.
    let default = hpr(&["sim", "--json"]);
    let terminal = hpr(&["sim", "--descent", "terminal", "--json"]);
    assert_eq!(default.stdout, terminal.stdout);
    let output = hpr(&["sim", "--descent", "fast"]);
    assert!(!output.status.success());
    let error = String::from_utf8_lossy(&output.stderr);
    assert!(error.contains("--descent must be `terminal` or `integrated`, got `fast`"), "{error}");
}

const ENSEMBLE: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/../hpr-formats/tests/fixtures/weather/ensemble_netcdf4.nc");

#[test]
fn an_ensemble_files_members_are_drawn_per_flight_the_same_on_one_thread_and_two() {
    let dir = std::env::temp_dir().join(format!("hpr-mc-ensemble-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let site = ["--weather", ENSEMBLE, "--time", "2020-02-22T06:00Z", "--latitude", "47.5", "--longitude", "9"];
    let export = |threads: &str| {
        let path = dir.join(format!("run-{threads}.csv"));
        let output = Command::new(env!("CARGO_BIN_EXE_hpr"))
            .env("RAYON_NUM_THREADS", threads)
            .args(["mc", "--runs", "8", "--seed", "5", "--impulse-sd", "0.03", "--elevation", "400"])
            .args(site)
            .args(["--export", path.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let text = String::from_utf8(output.stdout).unwrap();
        assert!(text.contains("air an ensemble of 2 members, one drawn per flight (ensemble_netcdf4.nc at"), "{text}");
        std::fs::read_to_string(&path).unwrap()
    };
    let one = export("1");
    assert_eq!(one, export("2"));
    let lines: Vec<&str> = one.lines().collect();
    let header: Vec<&str> = lines[2].split(',').collect();
    let at = header.iter().position(|c| *c == "ensemble_member").expect("an ensemble_member column");
    let members: Vec<&str> = lines[3..].iter().map(|line| line.split(',').nth(at).unwrap()).collect();
    assert!(members.contains(&"0") && members.contains(&"1"), "{members:?}");
    assert!(members.iter().all(|m| *m == "0" || *m == "1"), "{members:?}");
    std::fs::remove_dir_all(&dir).unwrap();

    // A member chosen flies that member alone: no column to draw.
    let output = hpr(&[&["mc", "--runs", "2", "--ensemble-member", "1", "--elevation", "400"][..], &site].concat());
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(String::from_utf8_lossy(&output.stdout).contains("ensemble member 1: 4 levels"));
    // A single flight needs its member.
    let output = hpr(&[&["sim", "--elevation", "400"][..], &site].concat());
    assert_eq!(
        String::from_utf8_lossy(&output.stderr),
        "error: the weather file holds 2 ensemble members: a flight flies one, chosen by --ensemble-member (0 to 1); `hpr mc` draws one per flight\n"
    );
}

#[test]
fn a_staged_runs_summary_and_json_give_each_bodys_landing_ellipses() {
    let design = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/designs/two-stage-rocket.json");
    let common = ["mc", design, "--runs", "6", "--seed", "5", "--mass-sd", "0.05", "--wind-sd", "0.3"];
    let output = hpr(&[&common[..], &["--json"]].concat());
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let bodies = json["body_landing_ellipses"].as_array().unwrap();
    let names: Vec<&str> = bodies.iter().map(|b| b["body"].as_str().unwrap()).collect();
    assert_eq!(names.len(), 2, "{names:?}");
    // The stack's top's landings are the run's own, to the bit.
    assert_eq!(bodies[0]["ellipses"], json["landing_ellipses"]);
    assert_ne!(bodies[1]["ellipses"], json["landing_ellipses"]);
    assert!(bodies[1]["ellipses"]["confidence_95"]["semi_major_m"].as_f64().unwrap() > 0.0);
    let output = hpr(&common);
    let text = String::from_utf8(output.stdout).unwrap();
    for name in names {
        assert!(text.contains(&format!("\n{name}'s landing ellipses\n  50%")), "{text}");
    }
    // A run of one body has no per-body ellipses.
    let single = hpr(&["mc", "--runs", "3", "--json"]);
    let json: serde_json::Value = serde_json::from_slice(&single.stdout).unwrap();
    assert_eq!(json["body_landing_ellipses"], serde_json::json!([]));
}
