//! `hpr motors [QUERY] [--json]` lists or searches the bundled catalogue;
//! `hpr motors show NAME [--json]` shows one motor with its thrust curve.

use clap::{Args, Subcommand};
use hpr_api::{HprError, Result};
use hpr_formats::catalog::{self, CatalogEntry};
use serde_json::{json, Value};

use super::motor_table::{curve_plot, motor_details, motor_rows};

/// Arguments of `hpr motors`.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct MotorsArgs {
    #[command(subcommand)]
    pub show: Option<MotorsCommand>,
    /// A manufacturer (`cesaroni`), an impulse class (`H`) or part of a name (`H54`); all
    /// motors when left out.
    pub query: Option<String>,
    /// Print JSON instead of text.
    #[arg(long, global = true)]
    pub json: bool,
}

/// What `hpr motors` can do besides listing.
#[derive(Debug, Subcommand)]
pub enum MotorsCommand {
    /// Show one motor: its delays, masses, sources and thrust curve.
    Show {
        /// The motor: `H54`, `168H54-10A`, `Cesaroni H54` or a source file's name.
        name: String,
    },
}

/// Runs `hpr motors`.
pub fn run(args: &MotorsArgs) -> Result<String> {
    match &args.show {
        Some(MotorsCommand::Show { name }) => show(name, args.json),
        None => list(args.query.as_deref().unwrap_or(""), args.json),
    }
}

fn list(query: &str, as_json: bool) -> Result<String> {
    let mut found = catalog::search(query);
    if found.is_empty() {
        // Nothing holds the text: the look-up's error names the nearest motors (and a source
        // file's name still finds its motor).
        found = vec![catalog::find_entry(query)?];
    }
    if as_json {
        let list: Vec<Value> = found.iter().map(|entry| summary_json(entry)).collect();
        return to_json(&Value::Array(list));
    }
    let mut out = motor_rows(&found);
    out.push_str(&format!("{} of {} bundled motors\n", found.len(), catalog::motors().len()));
    Ok(out)
}

fn show(name: &str, as_json: bool) -> Result<String> {
    // A name of several motors is refused (the error lists them); one of several curves of
    // one motor shows the curve taken and lists every curve the name fits.
    let entry = catalog::find_entry(name)?;
    let matches = catalog::catalog_matches(name)?;
    if as_json {
        let mut value = summary_json(entry);
        let motor = entry.motor();
        let info = entry.info();
        if let Value::Object(map) = &mut value {
            map.insert("delays_s".into(), json!(info.delays_s));
            map.insert("propellant_mass_kg".into(), json!(info.propellant_mass_kg));
            map.insert("total_mass_kg".into(), json!(info.total_mass_kg));
            map.insert("peak_thrust_n".into(), json!(motor.peak_thrust_n()));
            map.insert("manufacturer_in_file".into(), json!(entry.manufacturer_in_file));
            map.insert("other_names".into(), json!(entry.other_names));
            map.insert("flown_in_openrocket_examples".into(), json!(entry.flown_in_openrocket_examples));
            map.insert("openrocket_digest".into(), json!(entry.openrocket_digest()));
            map.insert("points".into(), json!(motor.points()));
            map.insert("matches".into(), Value::Array(matches.iter().map(|m| match_json(m)).collect()));
        }
        return to_json(&value);
    }
    let mut out = motor_details(entry);
    out.push('\n');
    out.push_str(&curve_plot(entry.motor(), 60, 12));
    if matches.len() > 1 {
        out.push_str(&format!("\n`{}` fits {} curves (the first is shown and flown):\n", name.trim(), matches.len()));
        for found in &matches {
            out.push_str(&format!(
                "  {:<40} {:>9.1} N s  {:<44} digest {}\n",
                found.display_name(),
                found.info().total_impulse_ns,
                found.sources.first().map_or("", String::as_str),
                found.openrocket_digest()
            ));
        }
    }
    Ok(out)
}

/// One curve a name fits, as `hpr motors show --json` lists them: what names it exactly.
fn match_json(entry: &CatalogEntry) -> Value {
    json!({
        "manufacturer": entry.manufacturer,
        "designation": entry.designation,
        "total_impulse_ns": entry.info().total_impulse_ns,
        "sources": entry.sources,
        "openrocket_digest": entry.openrocket_digest(),
    })
}

/// A motor as `hpr motors --json` lists it.
fn summary_json(entry: &CatalogEntry) -> Value {
    let motor = entry.motor();
    json!({
        "manufacturer": entry.manufacturer,
        "designation": entry.designation,
        "common_name": entry.common_name,
        "impulse_class": motor.impulse_class(),
        "total_impulse_ns": motor.total_impulse_ns(),
        "average_thrust_n": motor.average_thrust_n(),
        "burn_time_s": motor.burn_time_s(),
        "diameter_m": entry.info().diameter_m,
        "length_m": entry.info().length_m,
        "sources": entry.sources,
    })
}

fn to_json(value: &Value) -> Result<String> {
    serde_json::to_string_pretty(value)
        .map(|text| text + "\n")
        .map_err(|error| HprError::invalid(format!("the motor list would not serialize: {error}")))
}
