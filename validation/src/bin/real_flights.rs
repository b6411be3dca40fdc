//! Writes `validation/reports/real-flights.md` (the eight flown rockets against their measured
//! apogees, their logs and RocketPy) the suite's design files `validation/real-flights/*.hpr` and its README.

use std::process::ExitCode;

use hpr_validation::real_flights::{design_file, report, spec::suite_dir};

fn main() -> ExitCode {
    match write() {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("real-flights: {error}");
            ExitCode::FAILURE
        }
    }
}

fn write() -> hpr_api::Result<String> {
    let io = |path: &std::path::Path, error: std::io::Error| hpr_api::HprError::io(path, &error);
    let (suite, rows) = report::rows()?;
    for spec in &suite.rockets {
        let path = suite_dir().join(format!("{}.hpr", spec.file));
        std::fs::write(&path, design_file(spec)? + "\n").map_err(|e| io(&path, e))?;
    }
    let readme = suite_dir().join("README.md");
    std::fs::write(&readme, report::readme(&suite)).map_err(|e| io(&readme, e))?;
    let text = report::markdown(&suite, &rows);
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("reports/real-flights.md");
    std::fs::write(&path, &text).map_err(|e| io(&path, e))?;
    Ok(text)
}
