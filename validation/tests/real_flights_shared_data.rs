//! The real-flights report and the suite's design files are what the code makes now, and the
//! same-inputs comparison with RocketPy holds its bounds. Needs RocketPy's data files
//! (`../shared/data/rocketpy/data`); skips with a message without them.

#![allow(clippy::unwrap_used)]

use hpr_validation::real_flights::report::{markdown, rows, SAME_INPUTS_APOGEE_BOUND, SAME_INPUTS_MARGIN_BOUND_CAL};
use hpr_validation::real_flights::{design_file, rocketpy_reference, spec::rocketpy_data_dir, spec::suite_dir};

/// Rockets RocketPy's record may lack: Halcyon's hybrid motor, whose tank RocketPy 1.13 works
/// out at every step, had not finished flying on the shared machine when the record was made.
const RECORD_MISSING_AT_MOST: usize = 1;

fn shared_data_present() -> bool {
    let present = rocketpy_data_dir().is_dir();
    if !present {
        hpr_testing::skip(&format!("RocketPy's data files are not at {}", rocketpy_data_dir().display()));
    }
    present
}

#[test]
fn shared_data_the_report_and_the_designs_are_what_the_code_makes() {
    if !shared_data_present() {
        return;
    }
    let (suite, rows) = rows().unwrap();
    let report = markdown(&suite, &rows);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/reports/real-flights.md");
    if hpr_testing::bless() {
        std::fs::write(path, &report).unwrap();
    }
    let committed = std::fs::read_to_string(path).unwrap();
    assert!(
        committed == report,
        "reports/real-flights.md differs from what the code makes now: run `cargo run -p hpr-validation --bin real-flights`"
    );
    let readme = std::fs::read_to_string(suite_dir().join("README.md")).unwrap();
    assert!(
        readme == hpr_validation::real_flights::report::readme(&suite),
        "real-flights/README.md differs from flights.json"
    );
    for spec in &suite.rockets {
        let file = suite_dir().join(format!("{}.hpr", spec.file));
        let text = std::fs::read_to_string(&file).unwrap();
        assert_eq!(text, design_file(spec).unwrap() + "\n", "{} differs from the rocket built", file.display());
        // It reads back as a design hpr flies.
        hpr_formats::from_file::rocket_from_file(&file, &hpr_formats::from_file::FromFileOptions::default()).unwrap();
    }
}

#[test]
fn shared_data_same_inputs_as_rocketpy_hold_their_bounds() {
    if !shared_data_present() {
        return;
    }
    let (_, rows) = rows().unwrap();
    let reference = rocketpy_reference().unwrap();
    assert!(reference["rocketpy_version"] == "1.13.0", "the reference is RocketPy 1.13.0's");
    let missing: Vec<&str> = rows.iter().filter(|r| r.rocketpy_m.is_none()).map(|r| r.name.as_str()).collect();
    println!("RocketPy's record has no flight of {missing:?}");
    assert!(missing.len() <= RECORD_MISSING_AT_MOST, "RocketPy's record has no flight of {missing:?}");
    for row in &rows {
        let (Some(theirs), Some(margin)) = (row.rocketpy_m, row.rocketpy_margin_cal) else {
            continue;
        };
        let apogee = (row.same_inputs_m - theirs) / theirs;
        println!("{}: apogee {:+.3}%, margin {:+.4} cal", row.name, 100.0 * apogee, row.margin_cal - margin);
        assert!(
            apogee.abs() <= SAME_INPUTS_APOGEE_BOUND,
            "{}: apogee {:+.3}% from RocketPy's",
            row.name,
            100.0 * apogee
        );
        assert!((row.margin_cal - margin).abs() <= SAME_INPUTS_MARGIN_BOUND_CAL, "{}: margin", row.name);
    }
}
