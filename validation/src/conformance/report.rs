//! The report's numbers and its Markdown.

use std::fmt::Write as _;

use super::{FileResult, Outcome, Values};

/// The summary lines.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Summary {
    /// Files read.
    pub files: usize,
    /// Files that parsed.
    pub parsed: usize,
    /// Flight configurations in the files that parsed.
    pub configurations: usize,
    /// Up-to-date stored simulations with results.
    pub simulations: usize,
    /// Up-to-date stored simulations whose run OpenRocket stopped on an error (left out).
    pub stopped_on_error: usize,
    /// Of those, the ones whose configuration lights every motor at launch.
    pub lit_at_launch: usize,
    /// Of those, the ones hpr flew.
    pub lit_at_launch_flown: usize,
    /// Of those flown, the ones whose motors all came from hpr's catalogue.
    pub lit_at_launch_flown_catalogue: usize,
    /// Of those flown, the ones with a motor rebuilt from a stored simulation's thrust.
    pub lit_at_launch_flown_stored_thrust: usize,
    /// Of those lit at launch, the ones refused because a motor is neither in hpr's catalogue
    /// nor recoverable from a stored simulation of the file.
    pub lit_at_launch_missing_motor: usize,
    /// Simulations flown and compared (any configuration).
    pub compared: usize,
    /// Compared simulations whose mass is within 1% of OpenRocket's (catalogue motors only).
    pub mass_within_1pc: usize,
    /// Compared simulations whose CG is within 1% of OpenRocket's (catalogue motors only).
    pub cg_within_1pc: usize,
    /// Compared simulations with a stored mass and CG, flown with catalogue motors only (a
    /// motor rebuilt from a stored simulation carries OpenRocket's mass, so it would say
    /// nothing of hpr's).
    pub with_mass_and_cg: usize,
    /// Median absolute apogee difference, %, over every flight in the apogee statistics.
    pub apogee_median_abs_pc: Option<f64>,
    /// 90th-percentile absolute apogee difference, %, over the same.
    pub apogee_p90_abs_pc: Option<f64>,
    /// Simulations in the apogee statistics (compared, every motor lit at launch, no extension).
    pub apogee_compared: usize,
    /// The same statistics over the flights whose motors all came from the catalogue.
    pub apogee_catalogue: ApogeeStatistics,
}

/// The absolute apogee differences of a set of flights.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ApogeeStatistics {
    /// How many flights.
    pub count: usize,
    /// Median, %.
    pub median_abs_pc: Option<f64>,
    /// 90th percentile, %.
    pub p90_abs_pc: Option<f64>,
}

impl ApogeeStatistics {
    fn of(differences_pc: &[f64]) -> Self {
        Self {
            count: differences_pc.len(),
            median_abs_pc: quantile(differences_pc, 0.5),
            p90_abs_pc: quantile(differences_pc, 0.9),
        }
    }
}

/// What the `.ork` mapping says when a motor is not in the catalogue (and, since hpr rebuilds
/// such a motor from a stored simulation's thrust, when the file stores none it can use).
pub use hpr_formats::ork::MISSING_MOTOR;

/// Percentage difference of hpr from OpenRocket.
pub fn difference_pc(hpr: Option<f64>, openrocket: Option<f64>) -> Option<f64> {
    match (hpr, openrocket) {
        (Some(h), Some(o)) if o.abs() > 1e-12 && h.is_finite() && o.is_finite() => Some(100.0 * (h - o) / o),
        _ => None,
    }
}

/// The value at fraction `q` of sorted `values`, interpolated between neighbours.
pub fn quantile(values: &[f64], q: f64) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let position = q.clamp(0.0, 1.0) * (sorted.len() - 1) as f64;
    let below = position.floor() as usize;
    let above = position.ceil() as usize;
    let fraction = position - below as f64;
    Some(sorted[below] + fraction * (sorted[above] - sorted[below]))
}

/// The summary of a run.
pub fn summary(results: &[FileResult]) -> Summary {
    let mut s = Summary { files: results.len(), ..Summary::default() };
    let mut apogee = Vec::new();
    let mut apogee_catalogue = Vec::new();
    for file in results {
        if file.parse_error.is_some() {
            continue;
        }
        s.parsed += 1;
        s.configurations += file.configurations;
        for row in &file.rows {
            if let Outcome::Skipped(why) = &row.outcome {
                if why.starts_with(super::STOPPED_ON_ERROR) {
                    s.stopped_on_error += 1;
                }
                continue;
            }
            s.simulations += 1;
            if row.lit_at_launch {
                s.lit_at_launch += 1;
                if let Outcome::NotFlown(why) = &row.outcome {
                    if why.contains(MISSING_MOTOR) {
                        s.lit_at_launch_missing_motor += 1;
                    }
                }
            }
            let Outcome::Compared(comparison) = &row.outcome else { continue };
            s.compared += 1;
            let catalogue = comparison.catalogue_motors_only();
            if row.lit_at_launch {
                s.lit_at_launch_flown += 1;
                if catalogue {
                    s.lit_at_launch_flown_catalogue += 1;
                } else {
                    s.lit_at_launch_flown_stored_thrust += 1;
                }
            }
            let (h, o) = (&comparison.hpr, &comparison.openrocket);
            if catalogue && o.mass_kg.is_some() && o.cg_m.is_some() {
                s.with_mass_and_cg += 1;
                if difference_pc(h.mass_kg, o.mass_kg).is_some_and(|d| d.abs() <= 1.0) {
                    s.mass_within_1pc += 1;
                }
                if difference_pc(h.cg_m, o.cg_m).is_some_and(|d| d.abs() <= 1.0) {
                    s.cg_within_1pc += 1;
                }
            }
            if row.lit_at_launch && !row.has_extension {
                if let Some(d) = difference_pc(h.apogee_m, o.apogee_m) {
                    apogee.push(d.abs());
                    if catalogue {
                        apogee_catalogue.push(d.abs());
                    }
                }
            }
        }
    }
    s.apogee_compared = apogee.len();
    s.apogee_median_abs_pc = quantile(&apogee, 0.5);
    s.apogee_p90_abs_pc = quantile(&apogee, 0.9);
    s.apogee_catalogue = ApogeeStatistics::of(&apogee_catalogue);
    s
}

fn share(part: usize, whole: usize) -> String {
    if whole == 0 {
        "n/a".into()
    } else {
        format!("{part} of {whole} ({:.1}%)", 100.0 * part as f64 / whole as f64)
    }
}

fn cell(value: Option<f64>, decimals: usize) -> String {
    value.map_or("—".into(), |v| format!("{v:.decimals$}"))
}

fn pair(h: Option<f64>, o: Option<f64>, decimals: usize) -> String {
    let diff = difference_pc(h, o).map_or(String::new(), |d| format!(" ({d:+.1}%)"));
    format!("{} / {}{}", cell(h, decimals), cell(o, decimals), diff)
}

fn escape(text: &str) -> String {
    text.replace('|', "\\|").replace('\n', " ")
}

/// The whole report as Markdown.
pub fn write_markdown(results: &[FileResult], folders: &[String], command: &str) -> String {
    let s = summary(results);
    let mut out = String::new();
    let _ = writeln!(out, "# Conformance with OpenRocket's stored simulations\n");
    let _ =
        writeln!(out, "Written by `{command}` (hpr {}). Folders: {}.\n", env!("CARGO_PKG_VERSION"), folders.join(", "));
    let _ = writeln!(
        out,
        "Each up-to-date stored simulation is flown by hpr in its own configuration, from its own rail, rail angle and \
         direction, at its own site, in its mean wind without turbulence, with the file's recovery devices. The values are \
         **hpr / OpenRocket (hpr's difference)**; mass, CG, CP and stability are at launch (OpenRocket's from the first \
         stored row of its time series, hpr's CP and margin at Mach 0.3). A motor hpr's catalogue lacks is rebuilt from \
         the thrust and masses a stored simulation of the same configuration recorded (\"flown with the file's stored \
         thrust\"); those flights are counted apart, left out of the mass and CG statistics (their motor's mass is \
         OpenRocket's) and given apogee statistics of their own.\n"
    );
    let _ = writeln!(out, "## Summary\n");
    let _ = writeln!(out, "- files parsed: {}", share(s.parsed, s.files));
    let _ = writeln!(out, "- flight configurations in the parsed files: {}", s.configurations);
    let _ = writeln!(
        out,
        "- up-to-date stored simulations with results: {} (and {} whose run OpenRocket stopped on an error, left out)",
        s.simulations, s.stopped_on_error
    );
    let _ = writeln!(out, "- simulations flown (any configuration): {}", share(s.compared, s.simulations));
    let _ = writeln!(
        out,
        "- simulations whose configuration lights every motor at launch, flown: {}",
        share(s.lit_at_launch_flown, s.lit_at_launch)
    );
    let _ = writeln!(
        out,
        "- of those flown: with the catalogue's motors {}, with the file's stored thrust (a motor not in hpr's catalogue, rebuilt from a stored simulation's thrust and masses) {}",
        s.lit_at_launch_flown_catalogue, s.lit_at_launch_flown_stored_thrust
    );
    let _ = writeln!(
        out,
        "- refused because a motor is not in hpr's catalogue and no stored simulation gives its thrust: {}; flown of the rest: {}",
        s.lit_at_launch_missing_motor,
        share(s.lit_at_launch_flown, s.lit_at_launch - s.lit_at_launch_missing_motor)
    );
    let _ = writeln!(
        out,
        "- mass within 1% of OpenRocket's (catalogue motors only: a stored-thrust motor's mass is OpenRocket's): {}",
        share(s.mass_within_1pc, s.with_mass_and_cg)
    );
    let _ = writeln!(
        out,
        "- CG within 1% of OpenRocket's (catalogue motors only): {}",
        share(s.cg_within_1pc, s.with_mass_and_cg)
    );
    let _ = writeln!(
        out,
        "- apogee, absolute difference over {} simulations (every motor lit at launch, no simulation extension): median {}%, 90th percentile {}%",
        s.apogee_compared,
        cell(s.apogee_median_abs_pc, 2),
        cell(s.apogee_p90_abs_pc, 2)
    );
    let _ = writeln!(
        out,
        "- apogee, the same over the {} of them flown with the catalogue's motors only: median {}%, 90th percentile {}%\n",
        s.apogee_catalogue.count,
        cell(s.apogee_catalogue.median_abs_pc, 2),
        cell(s.apogee_catalogue.p90_abs_pc, 2)
    );
    write_bodies(&mut out, results);
    let _ = writeln!(out, "{}", include_str!("findings.md"));
    let _ = writeln!(out, "## Files\n");
    let _ = writeln!(out, "| file | simulation | configuration | lit at launch | result | mass kg | CG m | CP m | stability cal | apogee m | max speed m/s | time to apogee s | ground hit m/s | CD at top speed |");
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for file in results {
        if let Some(error) = &file.parse_error {
            let _ = writeln!(out, "| {} | | | | not parsed: {} | | | | | | | | | |", escape(&file.path), escape(error));
            continue;
        }
        if file.rows.is_empty() {
            let _ =
                writeln!(out, "| {} | (no stored simulations) | | | parsed | | | | | | | | | |", escape(&file.path));
        }
        for row in &file.rows {
            let lit = if row.lit_at_launch { "yes" } else { "no" };
            let ext = if row.has_extension { " (extension)" } else { "" };
            let prefix = format!(
                "| {} | {}{} | {} | {} |",
                escape(&file.path),
                escape(&row.simulation),
                ext,
                escape(&row.configuration),
                lit
            );
            match &row.outcome {
                Outcome::Compared(c) => {
                    let (h, o): (&Values, &Values) = (&c.hpr, &c.openrocket);
                    let how = if c.catalogue_motors_only() {
                        "flown".to_string()
                    } else {
                        format!("flown with the file's stored thrust ({})", escape(&c.stored_thrust_motors.join(", ")))
                    };
                    let _ = writeln!(
                        out,
                        "{prefix} {how} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                        pair(h.mass_kg, o.mass_kg, 3),
                        pair(h.cg_m, o.cg_m, 3),
                        pair(h.cp_m, o.cp_m, 3),
                        pair(h.stability_cal, o.stability_cal, 2),
                        pair(h.apogee_m, o.apogee_m, 1),
                        pair(h.max_speed_m_s, o.max_speed_m_s, 1),
                        pair(h.apogee_time_s, o.apogee_time_s, 2),
                        pair(h.ground_hit_speed_m_s, o.ground_hit_speed_m_s, 2),
                        pair(h.cd_at_max_speed, o.cd_at_max_speed, 3),
                    );
                }
                Outcome::NotFlown(why) => {
                    let _ = writeln!(out, "{prefix} not flown: {} | | | | | | | | | |", escape(why));
                }
                Outcome::Skipped(why) => {
                    let _ = writeln!(out, "{prefix} not compared: {} | | | | | | | | | |", escape(why));
                }
            }
        }
    }
    out
}

/// The staged flights' bodies, each against the branch OpenRocket stored for it, and how many
/// sustainers (the bodies that carry the nose) reach an apogee within 5% of OpenRocket's.
fn write_bodies(out: &mut String, results: &[FileResult]) {
    let mut lines = Vec::new();
    let (mut sustainers, mut within_5pc) = (0, 0);
    // The dropped bodies' apogee differences, in percent.
    let mut dropped = Vec::new();
    for file in results {
        for row in &file.rows {
            let Outcome::Compared(c) = &row.outcome else { continue };
            for (n, body) in c.bodies.iter().enumerate() {
                let o = body.openrocket.unwrap_or_default();
                let h = body.hpr;
                if let Some(pc) = difference_pc(h.apogee_m, o.apogee_m) {
                    if n == 0 {
                        sustainers += 1;
                        within_5pc += usize::from(pc.abs() <= 5.0);
                    } else {
                        dropped.push(pc);
                    }
                }
                let stored = if body.openrocket.is_some() { "" } else { " (no branch stored)" };
                lines.push(format!(
                    "| {} | {} | {}{stored} | {} | {} | {} | {} | {} |",
                    escape(&file.path),
                    escape(&row.simulation),
                    escape(&body.name),
                    pair(h.apogee_m, o.apogee_m, 1),
                    pair(h.max_speed_m_s, o.max_speed_m_s, 1),
                    pair(h.apogee_time_s, o.apogee_time_s, 2),
                    pair(h.flight_time_s, o.flight_time_s, 1),
                    pair(h.ground_hit_speed_m_s, o.ground_hit_speed_m_s, 2),
                ));
            }
        }
    }
    if lines.is_empty() {
        return;
    }
    let _ = writeln!(out, "## Staged flights, body by body\n");
    let _ = writeln!(
        out,
        "Each body of a staged flight (the stack's top first, then the stages below it, top down) against the \
         branch OpenRocket stored for it, read from the branch's rows: the highest altitude and its time, the top \
         speed, the last row's time and speed. A dropped stage flies in hpr in 6-DOF with its own aerodynamics (its \
         open front lifting as a nose of no length); one unstable at its separation tumbles once its angle of attack \
         passes 17°, then falls under OpenRocket's tumbling drag area until its own recovery opens (the book's Stages \
         chapter).\n"
    );
    let _ = writeln!(
        out,
        "- sustainers (the body with the nose) whose apogee is within 5% of OpenRocket's: {}",
        share(within_5pc, sustainers)
    );
    let mean_abs = dropped.iter().map(|pc: &f64| pc.abs()).sum::<f64>() / dropped.len().max(1) as f64;
    let _ = writeln!(
        out,
        "- dropped bodies with a stored branch: {}, their apogee's absolute difference a mean {mean_abs:.1}% ({} within 5%)\n",
        dropped.len(),
        dropped.iter().filter(|pc| pc.abs() <= 5.0).count()
    );
    let _ = writeln!(
        out,
        "| file | simulation | body | apogee m | max speed m/s | time to apogee s | flight time s | ground hit m/s |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|");
    for line in lines {
        let _ = writeln!(out, "{line}");
    }
    let _ = writeln!(out);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::conformance::{Comparison, SimulationRow};

    #[test]
    fn quantiles_interpolate_between_neighbours() {
        assert_eq!(quantile(&[3.0, 1.0, 2.0], 0.5), Some(2.0));
        assert_eq!(quantile(&[0.0, 10.0], 0.9), Some(9.0));
        assert_eq!(quantile(&[], 0.5), None);
    }

    fn row(lit_at_launch: bool, outcome: Outcome) -> SimulationRow {
        SimulationRow {
            simulation: "s".into(),
            configuration: "c".into(),
            lit_at_launch,
            has_extension: false,
            outcome,
        }
    }

    fn flown(mass_kg: f64, apogee_m: f64, stored_thrust_motors: Vec<String>) -> Outcome {
        let openrocket = Values { mass_kg: Some(1.0), cg_m: Some(1.0), apogee_m: Some(100.0), ..Values::default() };
        let hpr = Values { mass_kg: Some(mass_kg), cg_m: Some(1.0), apogee_m: Some(apogee_m), ..Values::default() };
        Outcome::Compared(Box::new(Comparison {
            openrocket,
            hpr,
            notes: Vec::new(),
            stored_thrust_motors,
            bodies: Vec::new(),
        }))
    }

    #[test]
    fn stored_thrust_flights_are_counted_apart_and_kept_out_of_the_mass_statistics() {
        let rows = vec![
            row(true, flown(1.0, 102.0, Vec::new())),
            row(true, flown(1.0, 104.0, Vec::new())),
            // Its mass is 10% off, but the motor's mass is OpenRocket's: not counted either way.
            row(true, flown(1.1, 120.0, vec!["Team X1".into()])),
            row(true, Outcome::NotFlown(format!("f.ork: {MISSING_MOTOR}, found 1 not there: Team Y"))),
            row(false, Outcome::NotFlown("an air start".into())),
            // A stored run that stopped on an error is left out of every count but its own.
            row(true, Outcome::Skipped(format!("{} at 4.3 s", crate::conformance::STOPPED_ON_ERROR))),
        ];
        let file = FileResult { path: "f.ork".into(), parse_error: None, configurations: 3, rows };
        let s = summary(&[file]);
        assert_eq!((s.lit_at_launch, s.lit_at_launch_flown), (4, 3));
        assert_eq!((s.lit_at_launch_flown_catalogue, s.lit_at_launch_flown_stored_thrust), (2, 1));
        assert_eq!(s.lit_at_launch_missing_motor, 1);
        assert_eq!((s.simulations, s.stopped_on_error), (5, 1));
        assert_eq!((s.with_mass_and_cg, s.mass_within_1pc), (2, 2));
        // Over all three flights the median is 4%; over the catalogue's two, 3%.
        assert_eq!((s.apogee_compared, s.apogee_median_abs_pc), (3, Some(4.0)));
        assert_eq!(s.apogee_catalogue.count, 2);
        assert!((s.apogee_catalogue.median_abs_pc.unwrap() - 3.0).abs() < 1e-9);
        let markdown = write_markdown(
            &[FileResult {
                path: "f.ork".into(),
                parse_error: None,
                configurations: 3,
                rows: vec![row(true, flown(1.1, 120.0, vec!["Team X1".into()]))],
            }],
            &[],
            "c",
        );
        assert!(markdown.contains("| flown with the file's stored thrust (Team X1) |"), "{markdown}");
    }

    #[test]
    fn differences_are_relative_to_openrocket() {
        assert_eq!(difference_pc(Some(110.0), Some(100.0)), Some(10.0));
        assert_eq!(difference_pc(Some(1.0), None), None);
    }
}
