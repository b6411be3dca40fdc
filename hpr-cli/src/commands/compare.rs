//! `hpr compare DESIGN LOG`: fly a design and hold it against a flight log (an altimeter's or
//! flight computer's CSV export): the apogee's error, the altitude RMS over the ascent and the
//! time offset, and with `--fit` the drag scale that best matches the log, with its uncertainty;
//! with `--fit-mach` a correction that changes with the Mach number.

use std::fmt::Write as _;
use std::path::PathBuf;

use hpr_api::{HprError, Result};
use hpr_engine::flight::Flight;
use hpr_formats::flight_log::{compare, fit_drag, FlightLog, LogColumns};
use hpr_formats::mach_drag_fit::fit_drag_mach;

use super::setup::{Setup, SetupArgs};

/// `hpr compare`'s arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct CompareArgs {
    /// The design (first), the site, the rail, the wind, gravity and a drag table.
    #[command(flatten)]
    pub setup: SetupArgs,
    /// The log: a CSV file whose first line names its columns (after the design).
    #[arg(value_name = "LOG")]
    pub log: Option<PathBuf>,
    /// The log's time column (seconds).
    #[arg(long, default_value = "time")]
    pub time_column: String,
    /// The log's altitude-above-the-pad column.
    #[arg(long, default_value = "altitude")]
    pub altitude_column: String,
    /// The altitude's unit: `m` or `ft`.
    #[arg(long, default_value = "m")]
    pub altitude_unit: String,
    /// Also find the factor on the drag that best matches the log.
    #[arg(long)]
    pub fit: bool,
    /// Also find a correction on the drag that changes with the Mach number, `scale + slope·(M −
    /// M_ref)`, `M_ref` the ascent's mean Mach number.
    #[arg(long)]
    pub fit_mach: bool,
}

/// Runs `hpr compare` and returns what it prints.
pub fn run(args: &CompareArgs) -> Result<String> {
    let (Some(_), Some(log_path)) = (&args.setup.file, &args.log) else {
        return Err(HprError::invalid("hpr compare needs a design file and a log: `hpr compare DESIGN LOG`"));
    };
    let columns = LogColumns {
        time: args.time_column.clone(),
        altitude: args.altitude_column.clone(),
        altitude_unit: args.altitude_unit.clone(),
    };
    let log = FlightLog::from_csv(log_path, &columns)?;
    let Setup { rocket, environment, rail_length_m, mut options, notes, .. } = args.setup.setup()?;
    options.interval_s = Some(0.05);
    let flight = Flight::new(&rocket, &environment, rail_length_m, options.clone())?;
    let c = compare(&log, &flight)?;
    let [_, log_apogee_m] = log.apogee();
    let mut out = String::new();
    let _ =
        writeln!(out, "log: {} ({} samples, {} glitches dropped)", log_path.display(), log.samples.len(), log.glitches);
    let _ = writeln!(
        out,
        "apogee: flight {:.1} m, log {log_apogee_m:.1} m, error {:+.1} m ({:+.2}%)",
        log_apogee_m + c.apogee_error_m,
        c.apogee_error_m,
        100.0 * c.apogee_error_fraction
    );
    let _ = writeln!(
        out,
        "time to apogee: flight {:.2} s, log {:.2} s (the log's ignition at its {:.2} s)",
        flight.apogee_time_s(),
        c.log_apogee_time_s,
        c.time_offset_s
    );
    let _ = writeln!(out, "altitude RMS over the ascent: {:.1} m ({} log samples)", c.altitude_rms_m, c.samples);
    if args.fit {
        let fit = fit_drag(&rocket, &environment, rail_length_m, &options, &log)?;
        let which = if options.drag.is_some() { "the drag table's" } else { "hpr's own" };
        let _ = writeln!(
            out,
            "drag fitted to the log: {:.3} ± {:.3} × {which} C_D0 (altitude RMS {:.1} m, apogee error {:+.2}%; {} flights)",
            fit.scale,
            fit.scale_sd,
            fit.comparison.altitude_rms_m,
            100.0 * fit.comparison.apogee_error_fraction,
            fit.flights
        );
    }
    if args.fit_mach {
        let fit = fit_drag_mach(&rocket, &environment, rail_length_m, &options, &log)?;
        let which = if options.drag.is_some() { "the drag table's" } else { "hpr's own" };
        let _ = writeln!(
            out,
            "drag fitted to the log with Mach: ({:.3} ± {:.3} {:+.3} ± {:.3} × (Mach − {:.3})) × {which} C_D0, correlation {:+.2}, over Mach {:.2} to {:.2} (altitude RMS {:.1} m, apogee error {:+.2}%; {} flights)",
            fit.scale,
            fit.scale_sd,
            fit.slope_per_mach,
            fit.slope_sd,
            fit.reference_mach,
            fit.correlation,
            fit.mach_range[0],
            fit.mach_range[1],
            fit.comparison.altitude_rms_m,
            100.0 * fit.comparison.apogee_error_fraction,
            fit.flights
        );
    }
    for note in &notes {
        let _ = writeln!(out, "note: {note}");
    }
    Ok(out)
}
