//! `hpr solve`: the ballast or design dimension that puts the nominal flight's apogee (or any
//! summary number: a margin, a rail exit speed) on a chosen value, by a bracketed root finder.

use std::fmt::Write as _;

use hpr_api::{HprError, Result};
use hpr_engine::solve::{default_bracket, default_tolerance, solve, SolveOptions, Vary};

use super::setup::SetupArgs;

/// `hpr solve`'s arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct SolveArgs {
    /// The design and its launch.
    #[command(flatten)]
    pub setup: SetupArgs,
    /// The outcome to hit, by its `hpr mc --export` column name: apogee_m,
    /// static_margin_off_rail_cal, rail_exit_speed_m_s, ...
    #[arg(long, default_value = "apogee_m")]
    pub target: String,
    /// The value it should take, in its unit (m for apogee_m).
    #[arg(long, allow_negative_numbers = true)]
    pub value: f64,
    /// What to change: ballast_kg (a point mass on the axis), or a number of the design by its
    /// path, PART/FIELD/... as the design's JSON names them (fins/planform/span_m), or a JSON
    /// pointer into the design (/overrides/mass_kg).
    #[arg(long, default_value = "ballast_kg")]
    pub vary: String,
    /// Where the ballast goes, m aft of the nose tip; half the nose's length by default.
    #[arg(long = "ballast-at")]
    pub ballast_at: Option<f64>,
    /// The bracket's low end; none (ballast) or half the value now (a dimension) by default.
    #[arg(long, allow_negative_numbers = true)]
    pub low: Option<f64>,
    /// The bracket's high end; the rocket's own mass (ballast) or twice the value now.
    #[arg(long, allow_negative_numbers = true)]
    pub high: Option<f64>,
    /// How close is close enough, in the target's unit; 0.01% of the value by default.
    #[arg(long)]
    pub tolerance: Option<f64>,
    /// The most flights the search may take.
    #[arg(long = "max-flights", default_value_t = 40)]
    pub max_flights: usize,
    /// Print the solution as JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs `hpr solve` and returns what it prints.
pub fn run(args: &SolveArgs) -> Result<String> {
    let setup = args.setup.setup()?;
    let vary = match (args.vary.as_str(), args.ballast_at) {
        ("ballast_kg", Some(position_m)) => Vary::BallastKg { position_m },
        ("ballast_kg", None) => Vary::nose_ballast(&setup.rocket),
        (_, Some(_)) => {
            return Err(HprError::invalid(format!("--ballast-at needs --vary ballast_kg, got --vary {}", args.vary)))
        }
        (path, None) => Vary::Parameter { path: path.to_string() },
    };
    let (default_low, default_high) = match (args.low, args.high) {
        (Some(low), Some(high)) => (low, high),
        _ => default_bracket(&setup.rocket, &vary)?,
    };
    let options = SolveOptions {
        target: args.target.clone(),
        value: args.value,
        vary,
        bracket: (args.low.unwrap_or(default_low), args.high.unwrap_or(default_high)),
        tolerance: args.tolerance.unwrap_or_else(|| default_tolerance(args.value)),
        max_flights: args.max_flights,
    };
    let solution = solve(&setup.rocket, &setup.environment, setup.rail_length_m, &setup.options, &options)?;
    if args.json {
        return serde_json::to_string_pretty(&solution)
            .map(|text| text + "\n")
            .map_err(|error| HprError::invalid(format!("the solution would not serialize: {error}")));
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} = {} puts {} at {}",
        setup.rocket.name(),
        solution.vary,
        solution.varied,
        solution.target,
        solution.achieved
    );
    let _ = writeln!(
        out,
        "asked {} ± {}, searched [{}, {}] in {} flights",
        options.value,
        significant(options.tolerance),
        options.bracket.0,
        options.bracket.1,
        solution.flights.len()
    );
    let (w1, w2) = (solution.vary.len().max(12) + 2, solution.target.len().max(12) + 2);
    let _ = writeln!(out, "\n{:>6}{:>w1$}{:>w2$}", "flight", solution.vary, solution.target);
    for (k, trial) in solution.flights.iter().enumerate() {
        let _ = writeln!(out, "{:>6}{:>w1$.6}{:>w2$.4}", k + 1, trial.varied, trial.outcome);
    }
    let s = &solution.summary;
    let _ = writeln!(
        out,
        "\nthat flight: apogee {:.1} m, top speed {:.1} m/s, off the rail at {:.1} m/s with {:.2} cal of margin",
        s.apogee_m, s.max_speed_m_s, s.rail_exit_speed_m_s, s.static_margin_off_rail_cal
    );
    for note in &setup.notes {
        let _ = writeln!(out, "note: {note}");
    }
    Ok(out)
}

/// A positive number to four significant digits (0.3048, 0.00015).
fn significant(x: f64) -> String {
    let decimals = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}
