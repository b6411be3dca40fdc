//! `hpr compare DESIGN LOG`: a design flown against a log of its own flight matches it, and a
//! log of a draggier flight asks for more drag.

#![allow(clippy::unwrap_used)]

use std::process::Command;

fn hpr(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_hpr")).args(args).output().expect("the hpr binary runs")
}

/// A log made of hpr's own recording of the example rocket (`hpr sim --export`), its heights
/// multiplied by `scale`.
fn log_of_own_flight(dir: &std::path::Path, design: &std::path::Path, scale: f64) -> std::path::PathBuf {
    let recording = dir.join("recording.csv");
    let out = hpr(&["sim", design.to_str().unwrap(), "--interval", "0.05", "--export", recording.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&recording).unwrap();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let (t, h) = (
        header.iter().position(|c| *c == "time_s").unwrap(),
        header.iter().position(|c| *c == "height_above_ground_m").unwrap(),
    );
    let mut log = String::from("time,altitude\n");
    let mut start = None;
    for line in lines {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap_or(f64::NAN)).collect();
        let start = *start.get_or_insert(cells[h]);
        log += &format!("{},{}\n", cells[t], scale * (cells[h] - start) / 0.3048);
    }
    let path = dir.join(format!("log-{scale}.csv"));
    std::fs::write(&path, log).unwrap();
    path
}

#[test]
fn a_design_against_a_log_of_its_own_flight_has_no_error_and_a_lower_log_more_drag() {
    let dir = std::env::temp_dir().join(format!("hpr-compare-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The suite's Bella Lui (a design file of the repository's own).
    let design =
        std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/real-flights/bella-lui.hpr"));
    let same = log_of_own_flight(&dir, &design, 1.0);
    let args = |log: &std::path::Path| {
        let out = hpr(&["compare", design.to_str().unwrap(), log.to_str().unwrap(), "--altitude-unit", "ft", "--fit"]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap()
    };
    let text = args(&same);
    assert!(text.contains("error +0.0 m (+0.00%)"), "{text}");
    assert!(text.contains("drag fitted to the log: 1.00"), "{text}");
    let lower = args(&log_of_own_flight(&dir, &design, 0.95));
    let scale: f64 =
        lower.split("drag fitted to the log: ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!(scale > 1.05, "{lower}");
    let missing = hpr(&["compare", design.to_str().unwrap()]);
    assert!(!missing.status.success());
    assert!(String::from_utf8_lossy(&missing.stderr).contains("needs a design file and a log"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_log_of_its_own_flight_asks_for_no_mach_dependent_correction() {
    let dir = std::env::temp_dir().join(format!("hpr-compare-mach-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let design =
        std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/real-flights/bella-lui.hpr"));
    let same = log_of_own_flight(&dir, &design, 1.0);
    let out =
        hpr(&["compare", design.to_str().unwrap(), same.to_str().unwrap(), "--altitude-unit", "ft", "--fit-mach"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let fitted = text.split("drag fitted to the log with Mach: (").nth(1).unwrap();
    let numbers: Vec<f64> = fitted.split([' ', '×', '(', ')']).filter_map(|w| w.parse().ok()).collect();
    // scale ± sd, slope ± sd: the flight's own drag, uncorrected.
    assert!((numbers[0] - 1.0).abs() < 0.005 && numbers[2].abs() < 0.02, "{text}");
    assert!(text.contains("over Mach 0.0"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Bella Lui's own flight computer's log (RocketPy's data), compared and fitted as a user would:
/// hpr's own drag in the standard atmosphere is what the log wants, to a few percent, and a
/// flight reaching only Mach 0.25 pins the drag where it flew but hardly its Mach dependence.
#[test]
fn bella_luis_real_log_is_compared_and_fitted_shared_data() {
    let Some(log) = hpr_testing::shared_data("rocketpy/data/rockets/EPFL_Bella_Lui/bella_lui_flight_data_filtered.csv")
    else {
        return;
    };
    let design = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/real-flights/bella-lui.hpr");
    let columns = ["--time-column", "time aprox (s)", "--altitude-column", "z (m)", "--fit", "--fit-mach"];
    let mut args = vec!["compare", design, log.to_str().unwrap()];
    args.extend(columns);
    let out = hpr(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("log 459.0 m"), "{text}");
    let after = |label: &str| -> Vec<f64> {
        let rest = text.split(label).nth(1).unwrap();
        rest.split([' ', '×', '(', ')']).filter_map(|w| w.parse().ok()).take(5).collect()
    };
    let single = after("drag fitted to the log: ");
    assert!((single[0] - 1.0).abs() < 0.05 && single[1] < 0.05, "{text}");
    let with_mach = after("drag fitted to the log with Mach: (");
    // The scale where the log pins it agrees with the single one within their uncertainties;
    // the slope's uncertainty is many times the scale's.
    assert!((with_mach[0] - single[0]).abs() < 2.0 * single[1].max(with_mach[1]), "{text}");
    assert!(with_mach[3] > 10.0 * with_mach[1], "{text}");
}
