//! The ".ork design files" chapter's example: hpr's level 1 rocket read from its `.ork`, in its
//! default configuration, with its parachute, flown from a 1.5 m vertical rail in calm air.
//! `cargo run -p hpr-formats --example ork_level_1`

use std::fmt::Write as _;

use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_formats::from_file::{rocket_from_file, FromFileOptions};

/// What the example prints.
pub fn report() -> hpr_api::Result<String> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/fixtures/ork/guides/level-1.ork");
    let design = rocket_from_file(path, &FromFileOptions { recovery: true, ..FromFileOptions::default() })?;
    let rocket = &design.rocket;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} ({}), configuration {}",
        rocket.name(),
        design.source.file,
        design.source.configuration.as_deref().unwrap_or("-")
    );
    let _ = writeln!(
        out,
        "{} parts, {} motor, {} recovery device",
        rocket.components().len(),
        rocket.motors().len(),
        rocket.parachute_devices().len()
    );
    let margin = rocket.margin(0.0, 0.3)?;
    let mass = rocket.mass_properties(0.0)?;
    let _ = writeln!(
        out,
        "at launch: {:.3} kg, CG {:.3} m, CP {:.3} m, margin {:.2} cal (Mach 0.3)",
        mass.mass_kg, mass.cg_m, margin.cp_m, margin.margin_cal
    );
    let site = Environment::new(32.99, -106.97, 1400.0)?;
    let flight = Flight::new(rocket, &site, 1.5, FlightOptions::default())?;
    let _ = writeln!(
        out,
        "apogee {:.1} m at {:.2} s, top speed {:.1} m/s, landing at {:.2} m/s",
        flight.apogee_m(),
        flight.apogee_time_s(),
        flight.max_speed_m_s(),
        flight.landing().descent_rate_m_s
    );
    let _ = writeln!(out, "notes:{}", if rocket.notes().is_empty() { " none" } else { "" });
    for note in rocket.notes() {
        let _ = writeln!(out, "  - {note}");
    }
    Ok(out)
}

fn main() {
    hpr_models::link();
    match report() {
        Ok(text) => print!("{text}"),
        Err(error) => {
            eprintln!("error: {error}");
            std::process::exit(1);
        }
    }
}
