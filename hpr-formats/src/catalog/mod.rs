//! The bundled motor catalogue: every distinct motor of the ThrustCurve.org files OpenRocket
//! kept and of RASAero's bundle (`shared/data/motors`), and of the motor files of RocketPy and
//! of the design repositories (`shared/data/motor-corpus`, looked up last), compiled into the
//! library.
//!
//! The catalogue is `hpr-formats/data/catalog.jsonl` (format: [`record`]), made by
//! [`generate`] (`scripts/generate-catalog.sh`) and read once, the first time it is asked for.
//! Each entry names its source files. Look-ups ([`find_motor`]) take a common name (`H54`), a
//! full designation (`168H54-10A`, `168-H54-WH_LB-10A`), or a manufacturer and designation
//! (`Cesaroni H54`), in any case, with spaces and hyphens ignored (the rules are in
//! [`find_entry`]'s module, `lookup.rs`).
//!
//! - [`motors`]: every entry; [`search`]: the ones a listing query selects.
//! - [`find_motor`] / [`find_entry`]: one motor by a user's name (or a source file's, or a
//!   curve's digest), or an error listing the candidates or the nearest names;
//!   [`catalog_matches`]: every curve a name fits; [`choice_note`]: which of a motor's curves
//!   a name took.
//! - [`find_by_manufacturer_and_designation`], [`candidates_by_manufacturer_and_designation`],
//!   [`find_by_digest`] and [`find_for_design`]: for design files, which name a motor by
//!   manufacturer and designation and may store OpenRocket's digest of its curve ([`digest`]).
//! - [`canonical_manufacturer`]: a manufacturer's full name from any of its codes.
//!
//! ```
//! let motor = hpr_formats::catalog::find_motor("H54").unwrap();
//! assert_eq!(motor.impulse_class(), "H");
//! let error = hpr_formats::catalog::find_motor("Z9000").unwrap_err().to_string();
//! assert!(error.starts_with("no motor with a bundled thrust curve matches `Z9000`; nearest: "));
//! ```

pub mod digest;
pub mod generate;
mod lookup;
mod manufacturer;
pub mod names;
pub mod record;

use std::sync::OnceLock;

use hpr_api::{MotorInfo, Result};
use hpr_models::motor::{ThrustCurveMotor, ThrustCurveSpec};

pub use lookup::{
    candidates_by_manufacturer_and_designation, catalog_matches, choice_note, find_by_digest,
    find_by_manufacturer_and_designation, find_entry, find_entry_for_design, find_for_design, find_motor, other_curves,
    search,
};
pub use manufacturer::{canonical_manufacturer, known_manufacturers};

/// The catalogue file, as committed.
const CATALOG_JSONL: &str = include_str!("../../data/catalog.jsonl");

/// One motor of the catalogue.
#[derive(Debug, Clone)]
pub struct CatalogEntry {
    /// The manufacturer's canonical name (`Cesaroni Technology`).
    pub manufacturer: String,
    /// The manufacturer as its preferred source file writes it (`CTI`).
    pub manufacturer_in_file: String,
    /// Its designation (`168-H54-WH_LB-10A`).
    pub designation: String,
    /// Class and average thrust (`H54`).
    pub common_name: String,
    /// Other designations its sources give it.
    pub other_names: Vec<String>,
    /// True when OpenRocket's example designs flew this very curve.
    pub flown_in_openrocket_examples: bool,
    /// The files holding its curve, the preferred first (`Cesaroni_H54.eng`,
    /// `bundles/RASAero_Motors.eng line 15378`).
    pub sources: Vec<String>,
    motor: ThrustCurveMotor,
    keys: lookup::Keys,
}

impl CatalogEntry {
    /// The motor, ready to fly.
    pub fn motor(&self) -> &ThrustCurveMotor {
        &self.motor
    }

    /// What the motor is: dimensions, masses, delays, impulse, burn time.
    pub fn info(&self) -> &MotorInfo {
        self.motor.info()
    }

    /// OpenRocket's digest of its curve (see [`digest`]).
    pub fn openrocket_digest(&self) -> &str {
        &self.keys.digest
    }

    /// `Manufacturer designation`, as lists and errors show it.
    pub fn display_name(&self) -> String {
        format!("{} {}", self.manufacturer, self.designation)
    }

    fn from_record(record: record::CatalogRecord) -> Result<Self> {
        let spec = ThrustCurveSpec {
            manufacturer: record.manufacturer.clone(),
            designation: record.designation.clone(),
            diameter_m: record.diameter_m,
            length_m: record.length_m,
            delays_s: record.delays_s,
            propellant_mass_kg: record.propellant_mass_kg,
            total_mass_kg: record.total_mass_kg,
            points: record.points,
            source: record.sources.first().cloned(),
            nozzle_exit_diameter_m: None,
        };
        let motor = ThrustCurveMotor::new(spec)?;
        let keys = lookup::Keys::new(
            &record.manufacturer,
            &record.designation,
            &record.other_names,
            &record.common_name,
            &motor,
            &record.sources,
            record.flown_in_openrocket_examples,
        );
        Ok(Self {
            manufacturer: record.manufacturer,
            manufacturer_in_file: record.manufacturer_in_file,
            designation: record.designation,
            common_name: record.common_name,
            other_names: record.other_names,
            sources: record.sources,
            flown_in_openrocket_examples: record.flown_in_openrocket_examples,
            motor,
            keys,
        })
    }
}

/// Reads a catalogue's text into its entries (the bundled one is [`motors`]).
pub fn parse_catalog(text: &str, file: &str) -> Result<Vec<CatalogEntry>> {
    record::read_catalog(text, file)?
        .into_iter()
        .enumerate()
        .map(|(index, record)| {
            CatalogEntry::from_record(record).map_err(|error| hpr_api::HprError::Parse {
                file: file.to_owned(),
                // The header is line 1, the first motor line 2.
                line: index + 2,
                message: error.to_string(),
            })
        })
        .collect()
}

/// Every motor of the bundled catalogue, in catalogue order (manufacturer, class, thrust).
pub fn motors() -> &'static [CatalogEntry] {
    static CATALOG: OnceLock<Vec<CatalogEntry>> = OnceLock::new();
    CATALOG.get_or_init(|| {
        // The committed file is checked by the crate's tests (it parses, and it is what the
        // generator writes), so a failure here is a build of a broken tree, not bad input.
        parse_catalog(CATALOG_JSONL, "catalog.jsonl").expect("the bundled motor catalogue parses")
    })
}
