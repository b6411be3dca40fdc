//! The pictures and map files `hpr sim` and `hpr mc` write beside what they print: a flight's
//! plots (`--plot DIR`), its path on a map (`--kml`, `--geojson`), and a run's landing map and
//! apogee histogram (`--plot DIR`) and landings with their ellipses (`--kml`, `--geojson`).
//! Each flag is its own here, flattened into the subcommand's arguments.

use std::path::{Path, PathBuf};

use hpr_api::{HprError, Result, Site};
use hpr_engine::flight::Flight;
use hpr_engine::monte_carlo::MonteCarlo;
use hpr_formats::{geojson, kml};
use hpr_pictures::flight_plots::{plot_flight, FlightPlot};
use hpr_pictures::monte_carlo_plots::{plot_monte_carlo, MonteCarloPlot};

/// `hpr sim`'s picture and map flags.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct FlightPictureArgs {
    /// Write the flight's plots into DIR: altitude_speed.svg, trajectory.svg, stability.svg
    /// and drag.svg (DIR is made if it isn't there).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Write the flight's path and events as KML (for Google Earth) to FILE.kml.
    #[arg(long, value_name = "FILE.kml")]
    pub kml: Option<PathBuf>,
    /// Write the flight's path and events as GeoJSON to FILE.geojson.
    #[arg(long, value_name = "FILE.geojson")]
    pub geojson: Option<PathBuf>,
}

/// `hpr mc`'s picture and map flags.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct RunPictureArgs {
    /// Write the run's pictures into DIR: landing.svg (the landings, their 1, 2 and 3 sigma
    /// ellipses, a scale bar and a north arrow) and apogee.svg (the apogee's histogram).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Write the landings and their ellipses as KML (for Google Earth) to FILE.kml.
    #[arg(long, value_name = "FILE.kml")]
    pub kml: Option<PathBuf>,
    /// Write the landings and their ellipses as GeoJSON to FILE.geojson.
    #[arg(long, value_name = "FILE.geojson")]
    pub geojson: Option<PathBuf>,
}

/// `path` if it ends in one of `extensions`, else an error naming the flag.
fn check_extension(flag: &str, path: &Option<PathBuf>, extensions: &[&str]) -> Result<()> {
    let Some(path) = path else { return Ok(()) };
    let extension = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_lowercase();
    if extensions.contains(&extension.as_str()) {
        return Ok(());
    }
    Err(HprError::invalid(format!("{flag} writes a .{} file, got {}", extensions.join(" or ."), path.display())))
}

fn write(path: &Path, text: &str) -> Result<PathBuf> {
    std::fs::write(path, text).map_err(|error| HprError::io(path, &error))?;
    Ok(path.to_path_buf())
}

/// The folder `--plot` names, made if it isn't there.
fn plot_folder(folder: &Path) -> Result<()> {
    std::fs::create_dir_all(folder).map_err(|error| HprError::io(folder, &error))
}

impl FlightPictureArgs {
    /// Checks the file names before the flight flies, so a typo costs no flight.
    pub fn check(&self) -> Result<()> {
        check_extension("--kml", &self.kml, &["kml"])?;
        check_extension("--geojson", &self.geojson, &["geojson", "json"])
    }

    /// Writes what the flags ask for; returns the files written.
    pub fn write(&self, flight: &Flight, name: &str) -> Result<Vec<PathBuf>> {
        let mut written = Vec::new();
        if let Some(folder) = &self.plot {
            plot_folder(folder)?;
            for kind in FlightPlot::ALL {
                written.push(write(&folder.join(format!("{}.svg", kind.name())), &plot_flight(flight, kind)?)?);
            }
        }
        if let Some(path) = &self.kml {
            written.push(write(path, &kml::flight_kml(flight, name))?);
        }
        if let Some(path) = &self.geojson {
            written.push(write(path, &geojson::flight_geojson(flight)?)?);
        }
        Ok(written)
    }
}

impl RunPictureArgs {
    /// Whether any picture or map is asked for (the run must then keep its flights).
    pub fn wanted(&self) -> bool {
        self.plot.is_some() || self.kml.is_some() || self.geojson.is_some()
    }

    /// Checks the file names before the run flies.
    pub fn check(&self) -> Result<()> {
        check_extension("--kml", &self.kml, &["kml"])?;
        check_extension("--geojson", &self.geojson, &["geojson", "json"])
    }

    /// Writes what the flags ask for; returns the files written.
    pub fn write(&self, run: &MonteCarlo, site: &Site, name: &str) -> Result<Vec<PathBuf>> {
        let mut written = Vec::new();
        if let Some(folder) = &self.plot {
            plot_folder(folder)?;
            for kind in MonteCarloPlot::ALL {
                written.push(write(&folder.join(format!("{}.svg", kind.name())), &plot_monte_carlo(run, kind)?)?);
            }
        }
        if let Some(path) = &self.kml {
            written.push(write(path, &kml::monte_carlo_kml(run, site, name))?);
        }
        if let Some(path) = &self.geojson {
            written.push(write(path, &geojson::monte_carlo_geojson(run, site)?)?);
        }
        Ok(written)
    }
}
