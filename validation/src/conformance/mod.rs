//! The conformance report: every `.ork` in some folders read, each up-to-date stored simulation
//! flown by hpr under that simulation's own conditions, and hpr's numbers set against the ones
//! OpenRocket stored in the file.
//!
//! `cargo run -p hpr-validation --release --bin conformance [FOLDER...]` writes
//! `validation/reports/conformance.md`.

mod bodies;
mod fly;
mod report;

use std::path::{Path, PathBuf};

pub use bodies::{compare_bodies, BodyComparison, BodyValues};
pub use fly::{fly_stored_simulation, Comparison, Values};
pub use report::{summary, write_markdown, ApogeeStatistics, Summary};

use hpr_formats::ork::{all_motors_lit_at_launch, read_ork_file, OrkDocument};

/// What became of one stored simulation.
#[derive(Debug, Clone)]
pub enum Outcome {
    /// Flown and compared.
    Compared(Box<Comparison>),
    /// Not flown, and why (hpr's error).
    NotFlown(String),
    /// Not compared: the simulation is not up to date, or stores no results.
    Skipped(String),
}

/// One stored simulation of one file.
#[derive(Debug, Clone)]
pub struct SimulationRow {
    /// The simulation's name.
    pub simulation: String,
    /// The configuration it flies, as people read it.
    pub configuration: String,
    /// Every motor of the configuration lights at launch (the configurations hpr must fly).
    pub lit_at_launch: bool,
    /// The simulation uses a simulation extension (its stored results may not be a plain flight).
    pub has_extension: bool,
    /// What became of it.
    pub outcome: Outcome,
}

/// One file.
#[derive(Debug, Clone)]
pub struct FileResult {
    /// The file, relative to its folder.
    pub path: String,
    /// The reader's error, if it did not parse.
    pub parse_error: Option<String>,
    /// Number of flight configurations in the file.
    pub configurations: usize,
    /// Its stored simulations.
    pub rows: Vec<SimulationRow>,
}

/// Every `.ork` under the folders, in sorted order, with the folder it was found in.
pub fn find_ork_files(folders: &[PathBuf]) -> Vec<(PathBuf, PathBuf)> {
    let mut out = Vec::new();
    for folder in folders {
        let files = if folder.is_file() { vec![folder.clone()] } else { hpr_formats::ork::ork_files_under(folder) };
        out.extend(files.into_iter().map(|file| (folder.clone(), file)));
    }
    out
}

/// Reads and flies one file.
pub fn check_file(folder: &Path, file: &Path) -> FileResult {
    let path =
        file.strip_prefix(folder).map(|p| p.display().to_string()).unwrap_or_else(|_| file.display().to_string());
    let document = match std::panic::catch_unwind(|| read_ork_file(file)) {
        Ok(Ok(document)) => document,
        Ok(Err(error)) => {
            return FileResult { path, parse_error: Some(error.to_string()), configurations: 0, rows: Vec::new() }
        }
        Err(_) => {
            return FileResult {
                path,
                parse_error: Some("the reader panicked (a bug)".into()),
                configurations: 0,
                rows: Vec::new(),
            }
        }
    };
    let rows = document.simulations.iter().map(|simulation| check_simulation(&document, simulation)).collect();
    FileResult { path, parse_error: None, configurations: document.rocket.configurations.len(), rows }
}

/// How the report says a stored run stopped on an error (counted in the summary).
pub const STOPPED_ON_ERROR: &str = "OpenRocket's stored run ended in an exception";

/// When OpenRocket's stored run of `simulation` stopped on an error (an `exception` event in
/// its first branch, as a rocket that breaks apart in the air leaves), the time it stopped.
fn stored_exception_s(simulation: &hpr_formats::ork::OrkSimulation) -> Option<f64> {
    let branch = simulation.flight_data.as_ref()?.branches.first()?;
    branch.events.iter().find(|(_, kind)| kind == "exception").map(|(time_s, _)| *time_s)
}

fn check_simulation(document: &OrkDocument, simulation: &hpr_formats::ork::OrkSimulation) -> SimulationRow {
    let configuration = simulation
        .conditions
        .configuration_id
        .as_deref()
        .and_then(|id| document.configuration(id))
        .or_else(|| document.rocket.configurations.iter().find(|c| c.is_default));
    let label =
        configuration.map(|c| hpr_formats::ork::configuration_label(document, c)).unwrap_or_else(|| "none".into());
    let lit_at_launch = configuration.is_some_and(|c| all_motors_lit_at_launch(document, c));
    let has_extension = !simulation.extensions.is_empty();
    let outcome = if simulation.status != "uptodate" {
        Outcome::Skipped(format!("stored simulation is `{}`, not up to date", simulation.status))
    } else if simulation.flight_data.as_ref().and_then(|d| d.max_altitude_m).is_none() {
        Outcome::Skipped("no stored results".into())
    } else if let Some(time_s) = stored_exception_s(simulation) {
        Outcome::Skipped(format!("{STOPPED_ON_ERROR} at {time_s} s, so its results are not a whole flight's"))
    } else {
        match std::panic::catch_unwind(|| fly_stored_simulation(document, simulation)) {
            Ok(Ok(comparison)) => Outcome::Compared(Box::new(comparison)),
            Ok(Err(error)) => Outcome::NotFlown(error.to_string()),
            Err(_) => Outcome::NotFlown("hpr panicked (a bug)".into()),
        }
    };
    SimulationRow { simulation: simulation.name.clone(), configuration: label, lit_at_launch, has_extension, outcome }
}

#[cfg(test)]
mod tests {
    use hpr_formats::ork::{DataBranch, FlightData, OrkSimulation, SimulationConditions};

    fn simulation(events: &[(f64, &str)]) -> OrkSimulation {
        let branch = DataBranch {
            name: "Sustainer".into(),
            columns: vec!["Time".into()],
            events: events.iter().map(|(time_s, kind)| (*time_s, kind.to_string())).collect(),
            rows: vec![vec![0.0]],
        };
        OrkSimulation {
            name: "s".into(),
            status: "uptodate".into(),
            simulator: None,
            calculator: None,
            conditions: SimulationConditions::default(),
            extensions: Vec::new(),
            flight_data: Some(FlightData {
                max_altitude_m: Some(10.0),
                branches: vec![branch],
                ..FlightData::default()
            }),
        }
    }

    #[test]
    fn a_stored_run_that_stopped_on_an_error_is_found() {
        assert_eq!(super::stored_exception_s(&simulation(&[(0.0, "launch"), (4.3, "exception")])), Some(4.3));
        assert_eq!(super::stored_exception_s(&simulation(&[(0.0, "launch"), (9.0, "apogee")])), None);
    }
}
