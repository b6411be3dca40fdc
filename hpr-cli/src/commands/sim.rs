//! `hpr sim`: fly one rocket and say what happened.
//!
//! With no file it flies the bundled example (the book's Python chapter's first flight); with a design
//! file (`.ork`, `.hpr`/`.hprz`, a rocket's JSON) it flies that (the flags are `setup`'s,
//! shared with `hpr mc`). A summary for people by default, the whole record
//! as JSON with `--json`, the recording to a file with `--export`, and with `--repeat N` the
//! time a flight takes (for the speed-ratio script against RocketPy).

use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use hpr_api::{HprError, Result};
use hpr_engine::airframe::Airframe;
use hpr_engine::environment::Environment;
use hpr_engine::flight::{EventKind, Flight, FlightOptions, COLUMNS};
use hpr_engine::known_issues::KNOWN_ISSUES;
use hpr_engine::rocket::Rocket;

use super::parquet_export::{write_parquet, Values};
use super::pictures::FlightPictureArgs;
use super::setup::{Setup, SetupArgs};

/// `hpr sim`'s arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct SimArgs {
    /// The design, the site, the rail, the wind, gravity and a drag table.
    #[command(flatten)]
    pub setup: SetupArgs,
    /// A recording row every this many seconds (at least 0.001) instead of at every step.
    #[arg(long)]
    pub interval: Option<f64>,
    /// Print the whole record (summary, events, flags, recording) as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write the recording to FILE.csv or FILE.parquet (a staged flight's every body, a column
    /// `body` naming each row's), or the whole record to FILE.json.
    #[arg(long, value_name = "FILE")]
    pub export: Option<std::path::PathBuf>,
    /// Plots and maps of the flight.
    #[command(flatten)]
    pub pictures: FlightPictureArgs,
    /// Fly it N times and print the time one flight takes (median and mean), nothing else.
    #[arg(long, value_name = "N")]
    pub repeat: Option<usize>,
}

/// Runs `hpr sim` and returns what it prints.
pub fn run(args: &SimArgs) -> Result<String> {
    args.pictures.check()?;
    let Setup { rocket, environment, rail_length_m, mut options, notes, .. } = args.setup.setup()?;
    if let Some(members) = environment.ensemble() {
        return Err(HprError::invalid(format!(
            "the weather file holds {} ensemble members: a flight flies one, chosen by --ensemble-member (0 to {}); `hpr mc` draws one per flight",
            members.len(),
            members.len() - 1
        )));
    }
    options.interval_s = args.interval;
    if let Some(runs) = args.repeat {
        return timing(&rocket, &environment, rail_length_m, &options, runs, args.json);
    }
    let flight = Flight::new(&rocket, &environment, rail_length_m, options.clone())?;
    let mut out = String::new();
    if let Some(path) = &args.export {
        export(&flight, path)?;
    }
    let pictures = args.pictures.write(&flight, rocket.name())?;
    if args.json {
        out.push_str(&flight.to_json()?);
        out.push('\n');
    } else {
        out.push_str(&summary_text(&rocket, &environment, rail_length_m, &options, &flight));
        for note in &notes {
            let _ = writeln!(out, "note: {note}");
        }
        if let Some(path) = &args.export {
            let _ = writeln!(out, "\nwrote {}", path.display());
        }
        for path in &pictures {
            let _ = writeln!(out, "wrote {}", path.display());
        }
    }
    Ok(out)
}

/// The most flights `--repeat` flies, as many as a Monte Carlo run.
const MAX_REPEAT: usize = 100_000;

fn timing(
    rocket: &Rocket,
    environment: &Environment,
    rail_length_m: f64,
    options: &FlightOptions,
    runs: usize,
    json: bool,
) -> Result<String> {
    // Bounded as a Monte Carlo run is: each flight's time is kept for the median.
    if runs == 0 || runs > MAX_REPEAT {
        return Err(HprError::invalid(format!("--repeat must be 1 to {MAX_REPEAT} flights, got {runs}")));
    }
    let mut seconds = Vec::with_capacity(runs);
    for _ in 0..runs {
        let start = Instant::now();
        let flight = Flight::new(rocket, environment, rail_length_m, options.clone())?;
        seconds.push(start.elapsed().as_secs_f64());
        std::hint::black_box(flight);
    }
    let mean_ms = 1e3 * seconds.iter().sum::<f64>() / runs as f64;
    seconds.sort_by(f64::total_cmp);
    let median_ms =
        1e3 * if runs % 2 == 1 { seconds[runs / 2] } else { 0.5 * (seconds[runs / 2 - 1] + seconds[runs / 2]) };
    Ok(if json {
        format!(
            "{}\n",
            serde_json::json!({ "flights": runs, "mean_per_flight_ms": mean_ms, "median_per_flight_ms": median_ms })
        )
    } else {
        format!("{runs} flights: {median_ms:.4} ms per flight (median), {mean_ms:.4} ms mean\n")
    })
}

/// The recording as CSV: a comment line with hpr's version, the column names, then the rows; a
/// staged flight's every body, a first column `body` naming whose row it is.
pub fn recording_csv(flight: &Flight) -> String {
    let bodies = flight.body_recordings();
    let staged = bodies[0].0.is_some();
    let mut text = format!("# hpr {} flight recording\n", env!("CARGO_PKG_VERSION"));
    let names: Vec<&str> = staged.then_some("body").into_iter().chain(COLUMNS.iter().map(|c| c.name)).collect();
    text.push_str(&names.join(","));
    text.push('\n');
    for (body, recording) in bodies {
        for row in recording.rows() {
            let cells: Vec<String> = body
                .map(str::to_owned)
                .into_iter()
                .chain(row.0.iter().map(|v| if v.is_finite() { format!("{v}") } else { String::new() }))
                .collect();
            text.push_str(&cells.join(","));
            text.push('\n');
        }
    }
    text
}

/// The recording's columns, as the CSV names them (a staged flight's every body, as the CSV
/// has them), for a Parquet file.
fn recording_columns(flight: &Flight) -> Vec<(String, Values)> {
    let bodies = flight.recorded_row_bodies().map(|names| names.into_iter().map(str::to_owned).collect());
    let body = bodies.map(|names| ("body".to_owned(), Values::Texts(names)));
    let numbers =
        COLUMNS.iter().enumerate().map(|(i, c)| (c.name.to_owned(), Values::Numbers(flight.recorded_column(i))));
    body.into_iter().chain(numbers).collect()
}

fn export(flight: &Flight, path: &Path) -> Result<()> {
    let extension = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_lowercase();
    let text = match extension.as_str() {
        "csv" => recording_csv(flight),
        "json" => flight.to_json()?,
        "parquet" => return write_parquet(path, &recording_columns(flight)),
        other => {
            return Err(HprError::invalid(format!(
                "--export writes a .csv or .parquet recording or a .json record, got a `.{other}` file name: {}",
                path.display()
            )))
        }
    };
    std::fs::write(path, text).map_err(|error| HprError::io(path, &error))
}

/// `value` to `decimals` places, or `none` when the flight has no such number (a burnout
/// after the ground hit, a margin never worked out), so no NaN reaches the printed summary.
fn fixed(value: f64, decimals: usize) -> String {
    if value.is_finite() {
        format!("{value:.decimals$}")
    } else {
        "none".to_string()
    }
}

fn summary_text(
    rocket: &Rocket,
    environment: &Environment,
    rail_length_m: f64,
    options: &FlightOptions,
    flight: &Flight,
) -> String {
    let s = flight.summary();
    let site = environment.site();
    let mut out = String::new();
    let _ = writeln!(out, "{}", rocket.name());
    let _ = writeln!(
        out,
        "site {:.4}°, {:.4}°, {:.0} m; wind {}; gravity {}",
        site.latitude_deg,
        site.longitude_deg,
        site.elevation_m,
        environment.wind_description(),
        environment.gravity_name()
    );
    let _ = writeln!(out, "air {}", environment.atmosphere_description());
    let _ = writeln!(
        out,
        "rail {rail_length_m} m at {}° toward {}°{}",
        options.inclination_deg,
        options.heading_deg,
        if options.drag.is_some() { "; drag from the table given" } else { "" }
    );
    let _ = writeln!(out);
    let _ = writeln!(out, "apogee            {:>8} m      at {} s", fixed(s.apogee_m, 1), fixed(s.apogee_time_s, 2));
    let _ = writeln!(out, "top speed         {:>8} m/s    Mach {}", fixed(s.max_speed_m_s, 1), fixed(s.max_mach, 2));
    let _ = writeln!(
        out,
        "rail exit         {:>8} m/s    at {} s",
        fixed(s.rail_exit_speed_m_s, 1),
        fixed(s.rail_exit_time_s, 3)
    );
    if s.burnout_time_s.is_finite() {
        let _ = writeln!(
            out,
            "burnout           {:>8} m      {} m/s at {} s",
            fixed(s.burnout_height_m, 1),
            fixed(s.burnout_speed_m_s, 1),
            fixed(s.burnout_time_s, 2)
        );
    } else {
        let _ = writeln!(out, "burnout               none      the motor still burned at the ground hit");
    }
    let _ = writeln!(out, "max acceleration  {:>8} m/s²", fixed(s.max_acceleration_m_s2, 1));
    let _ = writeln!(out, "max dyn. pressure {:>8} kPa", fixed(s.max_dynamic_pressure_pa / 1000.0, 1));
    let _ = writeln!(
        out,
        "static margin     {:>8} cal    off the rail; {} cal least under power",
        fixed(s.static_margin_off_rail_cal, 2),
        fixed(s.min_static_margin_under_power_cal, 2)
    );
    let l = &s.landing;
    let _ = writeln!(
        out,
        "landing           {:>8} m      from the pad ({} m east, {} m north) at {} s",
        fixed(l.distance_m, 0),
        fixed(l.east_m, 0),
        fixed(l.north_m, 0),
        fixed(l.time_s, 1)
    );
    let _ = writeln!(
        out,
        "                  {:>8} m/s    descending ({} m/s with the drift), at {}°, {}°",
        fixed(l.descent_rate_m_s, 1),
        fixed(l.ground_hit_speed_m_s, 1),
        fixed(l.latitude_deg, 6),
        fixed(l.longitude_deg, 6)
    );
    let _ = writeln!(out, "\nevents");
    for event in flight.events() {
        let part = match (event.kind, event.index) {
            (EventKind::Ignition, Some(index)) => rocket
                .motors()
                .get(index)
                .map_or(String::new(), |m| format!(" ({})", m.motor.catalog_name().unwrap_or(m.motor.designation()))),
            (EventKind::Separation, Some(index)) => {
                rocket.stages().get(index).map_or(String::new(), |stage| format!(" ({})", stage.name))
            }
            (_, Some(index)) => rocket.parachutes().get(index).map_or(String::new(), |p| format!(" ({})", p.name)),
            _ => String::new(),
        };
        // Rounded first so a hair below the pad prints as 0.0, not -0.0.
        let height = (event.sample.get("height_above_ground_m").unwrap_or(f64::NAN) * 10.0).round() / 10.0 + 0.0;
        let _ = writeln!(out, "  {:<11} {:9.3} s  {:8.1} m{part}", event.kind.name(), event.time_s, height);
    }
    if !flight.bodies().is_empty() {
        let _ = writeln!(out, "\nbodies (each to its own landing)");
    }
    for body in flight.bodies() {
        let b = &body.summary;
        let separated = body.separation_time_s.map_or("stays on top".to_string(), |t| format!("drops at {t:.2} s"));
        let _ = writeln!(
            out,
            "  {:<14} {separated:<15} apogee {:7.1} m at {:6.2} s, top speed {:6.1} m/s, lands {:5.0} m from the pad at {:6.1} s, {:5.1} m/s descending",
            body.name, b.apogee_m, b.apogee_time_s, b.max_speed_m_s, b.landing.distance_m, b.landing.time_s, b.landing.descent_rate_m_s
        );
    }
    for flag in flight.envelope_flags() {
        let _ = writeln!(out, "\nflag {}: {} (at {:.2} s)", flag.flag, flag.message, flag.time_s);
    }
    // A line an issue; `hpr issues N` and `--json` have the whole text.
    let known: Vec<_> = flight
        .issue_warnings()
        .iter()
        .filter_map(|warning| KNOWN_ISSUES.iter().find(|issue| issue.number == warning.issue))
        .collect();
    if !known.is_empty() {
        let _ = writeln!(out);
        for issue in known {
            let _ = writeln!(out, "{}", super::issues::one_line(issue));
        }
    }
    for note in flight.notes() {
        let _ = writeln!(out, "\nnote: {note}");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;
    use hpr_formats::example;

    #[derive(Debug, Parser)]
    struct Cli {
        #[command(flatten)]
        sim: SimArgs,
    }

    fn args(line: &[&str]) -> SimArgs {
        Cli::parse_from(std::iter::once("sim").chain(line.iter().copied())).sim
    }

    fn execute(args: &SimArgs) -> Result<String> {
        run(args)
    }

    #[test]
    fn with_no_file_it_flies_the_example_and_prints_a_summary() {
        let text = execute(&args(&[])).unwrap();
        assert!(text.starts_with("My 54 mm rocket\n"), "{text}");
        for needle in
            ["apogee", "top speed", "rail exit", "static margin", "landing", "liftoff", "ground_hit", "(parachute)"]
        {
            assert!(text.contains(needle), "no `{needle}` in\n{text}");
        }
        let flight = example::fly().unwrap();
        assert!(
            text.contains(&format!("{:8.1} m      at {:.2} s", flight.apogee_m(), flight.apogee_time_s())),
            "{text}"
        );
    }

    #[test]
    fn json_is_the_whole_record() {
        let text = execute(&args(&["--json", "--interval", "0.5"])).unwrap();
        let record: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(record["summary"]["apogee_m"].as_f64(), Some(example::fly().unwrap().apogee_m()));
        let rows = record["recording"]["rows"].as_array().unwrap();
        assert!(rows.len() > 100);
    }

    #[test]
    fn the_export_is_a_csv_of_the_recording() {
        let path = std::env::temp_dir().join(format!("hpr-sim-export-{}.csv", std::process::id()));
        execute(&args(&["--export", path.to_str().unwrap()])).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        std::fs::remove_file(&path).unwrap();
        let mut lines = text.lines();
        assert!(lines.next().unwrap().starts_with("# hpr "));
        assert_eq!(lines.next().unwrap().split(',').count(), 30);
        assert_eq!(lines.count(), example::fly().unwrap().recording().len());
    }

    #[test]
    fn flags_change_the_flight() {
        let calm = execute(&args(&["--wind", "0", "--json"])).unwrap();
        let calm: serde_json::Value = serde_json::from_str(&calm).unwrap();
        let windy: serde_json::Value = serde_json::from_str(&execute(&args(&["--json"])).unwrap()).unwrap();
        assert_ne!(calm["summary"]["landing"]["east_m"], windy["summary"]["landing"]["east_m"]);
        let error = execute(&args(&["--gravity", "flat"])).unwrap_err();
        assert_eq!(
            error.to_string(),
            "no gravity model named `flat`; the gravity models are: constant, ellipsoidal, vertical, vertical_taylor"
        );
        let error = execute(&args(&["--export", "out.txt"])).unwrap_err();
        assert!(
            error
                .to_string()
                .starts_with("--export writes a .csv or .parquet recording or a .json record, got a `.txt` file name"),
            "{error}"
        );
    }

    #[test]
    fn the_example_prints_the_known_issues_it_meets_after_the_flags() {
        // Its own drag with a motor in a motor tube (issue 4), and off the rail across a 5 m/s
        // wind at an angle of attack where its margin falls (issue 8); subsonic, no buttons.
        let text = execute(&args(&[])).unwrap();
        let four = text.find("\nknown issue 4 (drag): hpr's C_D0 leans low under power");
        let eight = text.find("\nknown issue 8 (stability): hpr's printed static margin leans high");
        assert!(four.is_some() && eight.is_some() && four < eight, "{text}");
        assert!(text.contains("; see docs/src/known-issues.md#issue-8\n"), "{text}");
        assert_eq!(text.matches("known issue ").count(), 2, "{text}");
        let record: serde_json::Value = serde_json::from_str(&execute(&args(&["--json"])).unwrap()).unwrap();
        let warnings = record["issue_warnings"].as_array().unwrap();
        let numbers: Vec<_> = warnings.iter().map(|w| w["issue"].as_u64().unwrap()).collect();
        assert_eq!(numbers, vec![4, 8]);
        assert_eq!(warnings[1]["kind"], "stability");
        assert_eq!(warnings[1]["max_mach"].as_f64(), Some(record["summary"]["max_mach"].as_f64().unwrap()));
        assert_eq!(warnings[0]["parts"], serde_json::json!(["motor tube"]));
    }

    #[test]
    fn the_recording_interval_moves_no_printed_extreme() {
        // Issue 12, case 4: 185.1 and 159.8 m/s were printed with and without `--interval 10`.
        let lines = |extra: &[&str]| -> Vec<String> {
            let text = execute(&args(extra)).unwrap();
            let wanted = ["top speed", "max acceleration", "max dyn. pressure"];
            text.lines().filter(|line| wanted.iter().any(|w| line.starts_with(w))).map(str::to_string).collect()
        };
        let stepped = lines(&[]);
        assert_eq!(stepped.len(), 3, "{stepped:?}");
        assert_eq!(lines(&["--interval", "10"]), stepped);
        assert_eq!(lines(&["--interval", "0.05"]), stepped);
    }

    #[test]
    fn a_drag_table_in_calm_air_meets_no_known_issue() {
        let path = std::env::temp_dir().join(format!("hpr-sim-issues-{}.csv", std::process::id()));
        std::fs::write(&path, "0.0,0.5\n2.0,0.5\n").unwrap();
        let line = ["--wind", "0", "--drag-csv", path.to_str().unwrap()];
        let text = execute(&args(&line)).unwrap();
        let json = execute(&args(&[&line[..], &["--json"]].concat())).unwrap();
        std::fs::remove_file(&path).unwrap();
        assert!(!text.contains("known issue"), "{text}");
        let record: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(record["issue_warnings"], serde_json::json!([]));
    }

    #[test]
    fn openrockets_pods_and_rail_buttons_meet_their_issues_shared_data() {
        let Some(examples) = hpr_testing::shared_data("openrocket/examples") else { return };
        let examples = examples.display();
        let issues_of = |file: &str| -> serde_json::Value {
            let path = format!("{examples}/{file}");
            let record: serde_json::Value = serde_json::from_str(&execute(&args(&[&path, "--json"])).unwrap()).unwrap();
            record["issue_warnings"].clone()
        };
        let numbers = |warnings: &serde_json::Value| -> Vec<u64> {
            warnings.as_array().unwrap().iter().map(|w| w["issue"].as_u64().unwrap()).collect()
        };
        let pods = issues_of("Pods--airframes and winglets.ork");
        assert!(numbers(&pods).contains(&7), "{pods}");
        let pod = pods.as_array().unwrap().iter().find(|w| w["issue"] == 7).unwrap();
        assert!(pod["parts"].as_array().unwrap().iter().all(|p| p.as_str().unwrap().ends_with(" (pod)")), "{pod}");
        assert!(!numbers(&pods).contains(&5), "{pods}");
        let buttons = issues_of("Chute release.ork");
        assert!(numbers(&buttons).contains(&5) && !numbers(&buttons).contains(&7), "{buttons}");
    }

    #[test]
    fn repeat_prints_the_time_per_flight() {
        let text = execute(&args(&["--repeat", "2", "--json"])).unwrap();
        let timing: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(timing["flights"], 2);
        assert!(timing["median_per_flight_ms"].as_f64().unwrap() > 0.0);
    }
}
