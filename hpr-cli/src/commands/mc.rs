//! `hpr mc`: fly a design many times with its inputs scattered, and say how far the apogee and
//! the landing spread. `--export` writes every flight as CSV (the same text as Python's
//! `MonteCarlo.to_csv()`), `--json` the summaries for programs.

use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use hpr_api::{HprError, Result};
use hpr_engine::monte_carlo::{
    Dispersion, Ellipse, LandingEllipses, MonteCarlo, MonteCarloOptions, RunFigures, Sensitivity, Spread, StreamedRun,
};

use super::mc_progress::RunProgress;
use super::parquet_export::{write_parquet, Values};
use super::pictures::RunPictureArgs;
use super::setup::SetupArgs;

/// `hpr mc`'s arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct McArgs {
    /// The design and its launch.
    #[command(flatten)]
    pub setup: SetupArgs,
    /// How many flights: 1 to 100000, or to 10000000 with --export (written as they fly).
    #[arg(long, default_value_t = 100)]
    pub runs: usize,
    /// The run's seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// One standard deviation of the mass without motors, as a fraction of it.
    #[arg(long = "mass-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub mass_sd: f64,
    /// Of the centre of mass without motors along the axis, m.
    #[arg(long = "cg-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub cg_sd: f64,
    /// Of the zero-lift drag coefficient, as a fraction of it.
    #[arg(long = "drag-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub drag_sd: f64,
    /// Of each motor's total impulse, as a fraction of it.
    #[arg(long = "impulse-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub impulse_sd: f64,
    /// Of each motor's burn time at the same impulse, as a fraction of it.
    #[arg(long = "burn-time-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub burn_time_sd: f64,
    /// Of each motor's ejection delay, s.
    #[arg(long = "delay-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub delay_sd: f64,
    /// Of the wind's speed at every height, as a fraction of it.
    #[arg(long = "wind-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub wind_sd: f64,
    /// Of the wind's direction, degrees.
    #[arg(long = "wind-from-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub wind_from_sd: f64,
    /// Of the rail's angle above the horizon, degrees.
    #[arg(long = "inclination-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub inclination_sd: f64,
    /// Of the rail's heading, degrees.
    #[arg(long = "heading-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub heading_sd: f64,
    /// Of each parachute's lag after its trigger, s.
    #[arg(long = "deployment-lag-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub deployment_lag_sd: f64,
    /// Of the ignition delay of each motor lit after launch (an upper stage's, an air start's), s.
    #[arg(long = "ignition-delay-sd", default_value_t = 0.0, allow_negative_numbers = true)]
    pub ignition_delay_sd: f64,
    /// Write every flight, its drawn inputs and outcomes, to FILE.csv or FILE.parquet.
    #[arg(long, value_name = "FILE.csv")]
    pub export: Option<PathBuf>,
    /// Pictures and maps of the run.
    #[command(flatten)]
    pub pictures: RunPictureArgs,
    /// Print the run's summaries as JSON.
    #[arg(long)]
    pub json: bool,
    /// Also print each scattered input's effect on the apogee, top speed, rail exit speed and
    /// landing: its regression slope with its 95% interval, and its share of the variance.
    #[arg(long)]
    pub sensitivity: bool,
}

impl McArgs {
    fn dispersion(&self) -> Dispersion {
        Dispersion {
            mass_sd_fraction: self.mass_sd,
            cg_sd_m: self.cg_sd,
            drag_sd_fraction: self.drag_sd,
            impulse_sd_fraction: self.impulse_sd,
            burn_time_sd_fraction: self.burn_time_sd,
            delay_sd_s: self.delay_sd,
            wind_sd_fraction: self.wind_sd,
            wind_from_sd_deg: self.wind_from_sd,
            inclination_sd_deg: self.inclination_sd,
            heading_sd_deg: self.heading_sd,
            deployment_lag_sd_s: self.deployment_lag_sd,
            ignition_delay_sd_s: self.ignition_delay_sd,
        }
    }
}

/// Runs `hpr mc` and returns what it prints.
pub fn run(args: &McArgs) -> Result<String> {
    if let Some(path) = &args.export {
        if !path.extension().is_some_and(|e| e.eq_ignore_ascii_case("csv") || e.eq_ignore_ascii_case("parquet")) {
            return Err(HprError::invalid(format!("--export writes a .csv or .parquet file, got {}", path.display())));
        }
    }
    args.pictures.check()?;
    let setup = args.setup.setup()?;
    let options = MonteCarloOptions {
        runs: args.runs,
        seed: args.seed,
        dispersion: args.dispersion(),
        flight: setup.options.clone(),
    };
    let started = Instant::now();
    // With an export, the flights go to the file as they fly and only the summaries stay.
    // Pictures, maps and Parquet need every flight: the run keeps them and writes the file after.
    let keep_flights = args.pictures.wanted() || args.export.as_ref().is_some_and(|p| is_parquet(p));
    let streamed_file = args.export.clone().filter(|_| !keep_flights);
    let bar = RunProgress::new(args.runs, std::io::stderr().is_terminal() && !args.json, streamed_file);
    let progress = || bar.flight_flown();
    let streamed = match &args.export {
        Some(path) if !keep_flights => {
            // A bad deviation is refused before the file is made.
            options.dispersion.validate()?;
            let file = std::fs::File::create(path).map_err(|error| HprError::io(path, &error))?;
            let mut out = std::io::BufWriter::new(file);
            MonteCarlo::run_streamed(
                &setup.rocket,
                &setup.environment,
                setup.rail_length_m,
                &options,
                &mut out,
                &progress,
            )?
        }
        _ => {
            let run = MonteCarlo::run_with_progress(
                &setup.rocket,
                &setup.environment,
                setup.rail_length_m,
                &options,
                &progress,
            )?;
            if let Some(path) = &args.export {
                if is_parquet(path) {
                    write_parquet(path, &run_columns(&run))?;
                } else {
                    std::fs::write(path, run.to_csv()).map_err(|error| HprError::io(path, &error))?;
                }
            }
            StreamedRun { figures: run.figures(), run }
        }
    };
    bar.finish();
    let elapsed_s = started.elapsed().as_secs_f64();
    let (run, figures) = (&streamed.run, &streamed.figures);
    let pictures = args.pictures.write(run, &setup.environment.site(), setup.rocket.name())?;
    if args.json {
        let mut json = serde_json::json!({
            "hpr_version": run.hpr_version,
            "runs": run.runs,
            "seed": run.seed,
            "dispersion": run.dispersion,
            "flown": figures.flown(),
            "failed": figures.failed(),
            "failures": figures.failures(),
            "nominal": run.nominal,
            "apogee_spread": figures.apogee_spread(),
            "landing_distance_spread": figures.landing_distance_spread(),
            "landing_ellipses": figures.landing_ellipses(),
            "body_landing_ellipses": figures.body_landing_ellipses(),
        });
        if args.sensitivity {
            json["sensitivity"] = serde_json::to_value(figures.sensitivity())
                .map_err(|error| HprError::invalid(format!("the sensitivity would not serialize: {error}")))?;
        }
        return serde_json::to_string_pretty(&json)
            .map(|text| text + "\n")
            .map_err(|error| HprError::invalid(format!("the run would not serialize: {error}")));
    }
    let mut text = summary_text(setup.rocket.name(), run, figures, elapsed_s, args.export.as_ref());
    if args.sensitivity {
        text.push_str(&sensitivity_text(&figures.sensitivity()));
    }
    if setup.flies_weather {
        let _ = writeln!(text, "air {}", setup.environment.atmosphere_description());
    }
    for path in &pictures {
        let _ = writeln!(text, "wrote {}", path.display());
    }
    for note in &setup.notes {
        let _ = writeln!(text, "note: {note}");
    }
    Ok(text)
}

/// Whether `path` names a Parquet file.
fn is_parquet(path: &std::path::Path) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("parquet"))
}

/// The run's columns, as its CSV names them, for a Parquet file.
fn run_columns(run: &MonteCarlo) -> Vec<(String, Values)> {
    run.columns()
        .into_iter()
        .map(|name| {
            let values = match run.column(&name) {
                Some(numbers) => Values::Numbers(numbers),
                None => Values::Texts(run.text_column(&name).unwrap_or_default()),
            };
            (name, values)
        })
        .collect()
}

fn summary_text(
    name: &str,
    run: &MonteCarlo,
    figures: &RunFigures,
    elapsed_s: f64,
    export: Option<&PathBuf>,
) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{name}: {} flights, seed {}", run.runs, run.seed);
    let _ = writeln!(out, "{} flown, {} failed, in {elapsed_s:.2} s", figures.flown(), figures.failed());
    let scattered: Vec<String> =
        run.dispersion.named().iter().filter(|(_, v)| *v > 0.0).map(|(n, v)| format!("{n} {v}")).collect();
    let _ =
        writeln!(out, "scattered: {}", if scattered.is_empty() { "nothing".to_string() } else { scattered.join(", ") });
    let _ = writeln!(
        out,
        "\nnominal apogee {:.1} m, landing {:.0} m from the pad",
        run.nominal.apogee_m, run.nominal.landing.distance_m
    );
    let _ = writeln!(out, "\n{:<22}{:>10}{:>10}{:>10}{:>10}{:>10}", "", "mean", "sd", "5%", "50%", "95%");
    for (label, spread) in
        [("apogee, m", figures.apogee_spread()), ("landing distance, m", figures.landing_distance_spread())]
    {
        let _ = writeln!(out, "{}", spread_row(label, &spread));
    }
    if let Some(ellipses) = figures.landing_ellipses() {
        let _ = writeln!(out, "\nlanding ellipses (centre east, north; semi-axes; bearing of the long axis)");
        ellipse_rows(&mut out, &ellipses);
    }
    // A staged run: each body's own landings (the stack's top's are the run's, above).
    for body in figures.body_landing_ellipses() {
        match body.ellipses {
            Some(ellipses) => {
                let _ = writeln!(out, "\n{}'s landing ellipses", body.body);
                ellipse_rows(&mut out, &ellipses);
            }
            None => {
                let _ = writeln!(out, "\n{}: fewer than three landings, no ellipses", body.body);
            }
        }
    }
    for group in figures.failures() {
        let _ = writeln!(
            out,
            "failed at {}: {} flight(s), first #{}: {}",
            group.at.name(),
            group.count,
            group.first_index,
            group.reason
        );
    }
    if let Some(path) = export {
        let _ = writeln!(out, "\nwrote {}", path.display());
    }
    out
}

/// The sensitivity table: for each outcome, its scattered inputs largest share first.
fn sensitivity_text(table: &Sensitivity) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "\nsensitivity over {} flights (least-squares slopes; share of the variance)", table.flights);
    if table.outcomes.is_empty() {
        let _ = writeln!(
            out,
            "  too few flights for {} scattered inputs: a fit needs {} or more",
            table.inputs.len(),
            table.inputs.len() + 2
        );
        return out;
    }
    for outcome in &table.outcomes {
        let _ = writeln!(out, "\n{}: mean {:.2}, sd {:.2}", outcome.outcome, outcome.mean, outcome.sd);
        let _ = writeln!(out, "  {:<24}{:>14}{:>12}{:>14}{:>9}", "input", "slope", "± 95%", "1 sd moves", "share");
        for effect in &outcome.inputs {
            let _ = writeln!(
                out,
                "  {:<24}{:>14.4}{:>12.4}{:>14.3}{:>8.1}%",
                effect.input,
                effect.coefficient,
                effect.ci95,
                effect.effect_of_one_sd,
                100.0 * effect.variance_share
            );
        }
        let _ = writeln!(out, "  {:<24}{:>48.1}%", "not linear in these", 100.0 * outcome.unexplained_share);
    }
    out
}

fn spread_row(label: &str, s: &Spread) -> String {
    format!("{label:<22}{:>10.1}{:>10.1}{:>10.1}{:>10.1}{:>10.1}", s.mean, s.sd, s.p05, s.p50, s.p95)
}

/// The three ellipses' rows: 50% and 95% of the landings, 95% of the next flight's.
fn ellipse_rows(out: &mut String, ellipses: &LandingEllipses) {
    for (label, ellipse) in
        [("50%", ellipses.confidence_50), ("95%", ellipses.confidence_95), ("95% next flight", ellipses.prediction_95)]
    {
        let _ = writeln!(out, "{}", ellipse_row(label, &ellipse));
    }
}

fn ellipse_row(label: &str, e: &Ellipse) -> String {
    format!(
        "  {label:<16} {:>8.0} m E {:>8.0} m N   {:>7.0} x {:>6.0} m   {:>5.1}°",
        e.center_east_m, e.center_north_m, e.semi_major_m, e.semi_minor_m, e.major_axis_bearing_deg
    )
}
