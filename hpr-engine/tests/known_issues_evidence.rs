//! The figures the known issues quote from the conformance report, worked out again from the
//! report's table (`validation/reports/conformance.md`) and held to the issues' messages (the
//! data file `hpr-engine/src/known_issues.json`), which the book chapter
//! (`docs/src/known-issues.md`) quotes whole. A change to the report that moves one fails here
//! with the figure it now gives; `HPR_BLESS=1 cargo test -p hpr-engine --test
//! known_issues_evidence` writes the new figures into the data and the chapter (read the diff). `HPR_KNOWN_ISSUES_REPORT=FILE` checks against another
//! copy of the report (an older revision's, from `git show`).

#![allow(clippy::unwrap_used)] // tests may unwrap

use hpr_engine::known_issues::KNOWN_ISSUES;

const REPORT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/reports/conformance.md");
const CHAPTER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/src/known-issues.md");
const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src/known_issues.json");

/// One value of the table: hpr's, OpenRocket's (None for `—`) and the difference, % (None when
/// not given).
#[derive(Debug, Clone, Copy)]
struct Pair {
    hpr: f64,
    openrocket: Option<f64>,
    difference_pct: Option<f64>,
}

/// A flown row of the report's table.
#[derive(Debug, Clone)]
struct Row {
    file: String,
    simulation: String,
    cp_m: Option<Pair>,
    stability_cal: Option<Pair>,
    apogee_m: Option<Pair>,
    max_speed_m_s: Option<Pair>,
    cd_at_top_speed: Option<Pair>,
}

/// `1.09 / 0.56 (+95.4%)`, `4337.7 / —`, `— / —` or empty.
fn pair(cell: &str) -> Option<Pair> {
    let (hpr, rest) = cell.split_once(" / ")?;
    let hpr = hpr.trim().parse().ok()?;
    let (openrocket, difference) = match rest.split_once(" (") {
        Some((or, d)) => (or, Some(d.trim_end_matches(')').trim_end_matches('%'))),
        None => (rest, None),
    };
    Some(Pair {
        hpr,
        openrocket: openrocket.trim().parse().ok(),
        difference_pct: difference.and_then(|d| d.trim_start_matches('+').parse().ok()),
    })
}

fn report_path() -> String {
    std::env::var("HPR_KNOWN_ISSUES_REPORT").unwrap_or_else(|_| REPORT.to_string())
}

fn flown_rows() -> Vec<Row> {
    let report = std::fs::read_to_string(report_path()).unwrap();
    report
        .lines()
        .filter(|line| line.starts_with("| "))
        .map(|line| line.trim().trim_matches('|').split(" | ").map(str::trim).collect::<Vec<_>>())
        .filter(|cells| cells.len() == 14 && cells[4].starts_with("flown"))
        .map(|c| Row {
            file: c[0].to_string(),
            simulation: c[1].to_string(),
            cp_m: pair(c[7]),
            stability_cal: pair(c[8]),
            apogee_m: pair(c[9]),
            max_speed_m_s: pair(c[10]),
            cd_at_top_speed: pair(c[13]),
        })
        .collect()
}

/// The (file, simulation) of every staged flight, from the report's "Staged flights, body by
/// body" table: their C_D at top speed is the whole design's against the body OpenRocket flew
/// then, so the drag figures leave them out.
fn staged_simulations() -> Vec<(String, String)> {
    let report = std::fs::read_to_string(report_path()).unwrap();
    report
        .lines()
        .skip_while(|line| !line.starts_with("## Staged flights"))
        .take_while(|line| !line.starts_with("## ") || line.starts_with("## Staged flights"))
        .filter(|line| line.starts_with("| "))
        .map(|line| line.trim().trim_matches('|').split(" | ").map(str::trim).collect::<Vec<_>>())
        .filter(|cells| cells.len() == 8 && cells[0] != "file" && !cells[0].starts_with("---"))
        .map(|cells| (cells[0].to_string(), cells[1].to_string()))
        .collect()
}

fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The 10th and 90th percentiles by nearest rank (the values at n/10 and 9n/10, sorted).
fn deciles(values: &[f64]) -> (f64, f64) {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    (v[v.len() / 10], v[9 * v.len() / 10])
}

/// A signed whole percentage as the book writes it, without its `%`: `−10`, `+5`.
fn signed_pct(value: f64) -> String {
    let rounded = value.round() + 0.0;
    if rounded < 0.0 {
        format!("−{}", -rounded)
    } else {
        format!("+{rounded}")
    }
}

/// `template` with each `{}` filled by `values`.
fn filled(template: &str, values: &[String]) -> String {
    let mut out = String::new();
    for (index, piece) in template.split("{}").enumerate() {
        if index > 0 {
            out.push_str(&values[index - 1]);
        }
        out.push_str(piece);
    }
    out
}

/// `text` with the figures of `template`'s first occurrence replaced by `values`: each `{}`
/// stands for what lies between its neighbouring pieces (a figure, so short and on one line).
fn refilled(text: &str, template: &str, values: &[String]) -> Option<String> {
    let pieces: Vec<&str> = template.split("{}").collect();
    text.match_indices(pieces[0]).find_map(|(start, _)| refilled_at(text, start + pieces[0].len(), &pieces, values))
}

/// [`refilled`] at the occurrence whose first piece ends at `start`.
fn refilled_at(text: &str, start: usize, pieces: &[&str], values: &[String]) -> Option<String> {
    let mut out = text[..start].to_string();
    let mut at = start;
    for (value, piece) in values.iter().zip(&pieces[1..]) {
        let gap = if piece.is_empty() {
            text[at..].find(|c: char| !(c.is_ascii_digit() || ".−-+".contains(c)))?
        } else {
            text[at..].find(piece)?
        };
        if gap > 16 || text[at..at + gap].contains('\n') {
            return None;
        }
        out.push_str(value);
        out.push_str(piece);
        at += gap + piece.len();
    }
    out.push_str(&text[at..]);
    Some(out)
}

/// A message as the data file writes it: a JSON string, quotes and escapes included.
fn as_json(message: &str) -> String {
    serde_json::to_string(message).unwrap()
}

/// Held while `HPR_BLESS` writes the data and the chapter.
static WRITING: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Issue `number`'s message as the data file holds it now (earlier figures of this run may be
/// written already).
fn written_message(number: u32) -> String {
    let data: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(DATA).unwrap()).unwrap();
    let issue = data.as_array().unwrap().iter().find(|issue| issue["number"] == number).unwrap();
    issue["message"].as_str().unwrap().to_string()
}

/// Issue `number`'s message must say `template` filled with `values`; with `HPR_BLESS` set, the
/// data and the chapter's quote of the message are written again with them.
fn quoted(number: u32, template: &str, values: &[String]) {
    let phrase = filled(template, values);
    let issue = KNOWN_ISSUES.iter().find(|i| i.number == number).unwrap();
    let message = &issue.text().message;
    if message.contains(&phrase) {
        return;
    }
    if !hpr_testing::bless() {
        panic!(
            "the conformance report ({}) now gives issue {number} `{phrase}`; its message says: {message}\nrun `HPR_BLESS=1 cargo test -p hpr-engine --test known_issues_evidence` and read the diff",
            report_path(),
        );
    }
    // The tests run side by side: one writes the files at a time, and each works on the files as
    // they are.
    let _writing = WRITING.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    let old = written_message(number);
    let new = refilled(&old, template, values)
        .unwrap_or_else(|| panic!("issue {number}'s message has no `{template}` to write `{phrase}` into"));
    for (path, old, new) in [(DATA, as_json(&old), as_json(&new)), (CHAPTER, format!("> {old}"), format!("> {new}"))] {
        let text = std::fs::read_to_string(path).unwrap();
        assert!(text.contains(&old), "{path} does not hold issue {number}'s message as the data has it");
        std::fs::write(path, text.replacen(&old, &new, 1)).unwrap();
    }
    println!("issue {number}: wrote `{phrase}` into {DATA} and {CHAPTER}");
}

fn whole(value: f64) -> String {
    format!("{:.0}", value + 0.0)
}

fn cd_difference(row: &Row) -> Option<f64> {
    row.cd_at_top_speed.filter(|p| p.openrocket.is_some()).and_then(|p| p.difference_pct)
}

fn apogee_difference(row: &Row) -> Option<f64> {
    row.apogee_m.and_then(|p| p.difference_pct)
}

fn lowest(values: &[f64]) -> f64 {
    values.iter().copied().fold(f64::INFINITY, f64::min)
}

fn highest(values: &[f64]) -> f64 {
    values.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn issue_3_supersonic_drag_is_the_reports() {
    // A staged flight's drag at top speed is of whichever stack flies then, as in issue 4.
    let staged = staged_simulations();
    let rows: Vec<Row> = flown_rows()
        .into_iter()
        .filter(|r| r.max_speed_m_s.is_some_and(|s| s.hpr > 400.0) && cd_difference(r).is_some())
        .filter(|r| !staged.iter().any(|(file, simulation)| *file == r.file && *simulation == r.simulation))
        .collect();
    let cd: Vec<f64> = rows.iter().filter_map(cd_difference).collect();
    let apogee: Vec<f64> = rows.iter().filter_map(apogee_difference).collect();
    quoted(3, "the {} designs of the conformance corpus whose top speed is above 400 m/s", &[rows.len().to_string()]);
    quoted(
        3,
        "a median {}% below OpenRocket's ({} to {}%)",
        &[whole(-median(&cd)), whole(-highest(&cd)), whole(-lowest(&cd))],
    );
    quoted(3, "apogee up to {}% above", &[whole(highest(&apogee))]);
}

#[test]
fn issue_4_drag_under_power_is_the_reports() {
    let staged = staged_simulations();
    let rows: Vec<Row> = flown_rows()
        .into_iter()
        .filter(|r| r.max_speed_m_s.is_some_and(|s| s.hpr < 270.0) && cd_difference(r).is_some())
        .filter(|r| !staged.iter().any(|(file, simulation)| *file == r.file && *simulation == r.simulation))
        .collect();
    assert!(!staged.is_empty(), "the report lists its staged flights");
    let cd: Vec<f64> = rows.iter().filter_map(cd_difference).collect();
    let apogee: Vec<f64> = rows.iter().filter_map(apogee_difference).collect();
    let (p10, p90) = deciles(&cd);
    quoted(
        4,
        "a median {}% below the C_D OpenRocket stored at top speed over {} simulations whose top speed is below 270 m/s",
        &[whole(-median(&cd)), rows.len().to_string()],
    );
    quoted(4, "10th to 90th percentile {}% to {}%", &[signed_pct(p10), signed_pct(p90)]);
    quoted(4, "apogee a median {}% above", &[format!("{:.1}", median(&apogee))]);
}

/// The lowest and highest size of a difference over one file's rows, whole percents.
fn range_of(file: &str, value: impl Fn(&Row) -> Option<f64>) -> [String; 2] {
    let values: Vec<f64> = flown_rows().iter().filter(|r| r.file == file).filter_map(value).map(f64::abs).collect();
    assert!(!values.is_empty(), "no flown row of `{file}` in {}", report_path());
    [whole(lowest(&values)), whole(highest(&values))]
}

#[test]
fn issues_6_and_7_one_designs_figures_are_the_reports() {
    let hack = "Base drag hack (short-wide).ork";
    quoted(6, "C_D at top speed is {} to {}% above OpenRocket's", &range_of(hack, cd_difference));
    quoted(6, "apogee {} to {}% below", &range_of(hack, apogee_difference));
    quoted(
        7,
        "apogee is {} to {}% above OpenRocket's",
        &range_of("Pods--airframes and winglets.ork", apogee_difference),
    );
}

/// The mean wind of the report row's stored simulation, m/s, from its `.ork` file (a multi-level
/// wind's strongest level), or `None` when the file or the simulation is not found.
fn stored_wind_m_s(row: &Row) -> Option<f64> {
    let path = ["openrocket/examples", "ork-corpus"]
        .iter()
        .map(|folder| hpr_testing::shared_data_dir().join(folder).join(&row.file))
        .find(|p| p.is_file())?;
    let document = hpr_formats::ork::read_ork_file(&path).ok()?;
    let simulation = document.simulations.iter().find(|s| s.name == row.simulation)?;
    let conditions = &simulation.conditions;
    conditions.wind_speed_m_s.or_else(|| conditions.wind_levels.iter().map(|l| l.1).reduce(f64::max))
}

#[test]
fn issue_8_the_margin_in_calm_air_and_in_a_wind_is_the_reports_shared_data() {
    // The stored simulations' winds are read from their .ork files.
    if hpr_testing::shared_data("").is_none() {
        return;
    }
    let (mut calm, mut windy) = (Vec::new(), Vec::new());
    for row in flown_rows() {
        let (Some(stability), Some(cp)) = (row.stability_cal, row.cp_m) else { continue };
        let (Some(openrocket), Some(_)) = (stability.openrocket, cp.openrocket) else { continue };
        // The table's own rounded values, as a reader of the report would subtract them.
        let difference_cal = ((stability.hpr - openrocket) * 100.0).round() / 100.0;
        match stored_wind_m_s(&row) {
            Some(wind) if wind < 0.01 => calm.push(difference_cal),
            Some(_) => windy.push(difference_cal),
            None => {}
        }
    }
    quoted(
        8,
        "a median {} calibres higher over {} stored simulations in a wind (up to {})",
        &[format!("{:.2}", median(&windy)), windy.len().to_string(), format!("{:.1}", highest(&windy))],
    );
    quoted(8, "and {} lower over {} in calm air", &[format!("{:.2}", -median(&calm)), calm.len().to_string()]);
}
