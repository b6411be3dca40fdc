//! Radiosonde soundings as the University of Wyoming's archive gives them, "Text: List"
//! (weather.uwyo.edu/upperair/sounding.html): a page of one or more soundings, each a table of
//! fixed-width columns of seven characters under a header of names and a line of units,
//!
//! ```text
//!    PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV
//!     hPa     m      C      C      %    g/kg    deg   knot     K      K      K
//! ```
//!
//! followed by the station's block with its `Observation time: YYMMDD/HHMM`. The heights are
//! geopotential (converted to geometric, [`geometric_height_m`]); the mixing ratio w becomes the
//! specific humidity q = w/(1 + w). A value missing at a level (a blank field) is interpolated
//! linearly in height from the levels around it that have it, which is what the profile does
//! between those levels anyway; a level below the first or above the last that has its
//! temperature and wind is dropped (the levels under the ground a sounding lists at standard
//! pressures have neither), and above the last level with a mixing ratio the air is dry.

use hpr_api::{HprError, Result};
use hpr_models::atmosphere::{geometric_height_m, ProfileAtmosphere, ProfileLevel};

use super::table::{CELSIUS_ZERO_K, KNOT_M_S};
use super::time::{format_utc, parse_iso8601_utc};

/// The width of every column of the list, characters.
const COLUMN_WIDTH: usize = 7;

/// The columns read, with the unit each must have.
const REQUIRED: [(&str, &str); 5] = [("PRES", "hPa"), ("HGHT", "m"), ("TEMP", "C"), ("DRCT", "deg"), ("SKNT", "knot")];
const MIXING_RATIO: (&str, &str) = ("MIXR", "g/kg");

/// One sounding of a page.
#[derive(Debug, Clone)]
pub struct Sounding {
    /// The station and time, from the page's title (`72469 DNR Denver Observations at 12Z 20 Dec 2026`).
    pub title: String,
    /// The observation time, s since 1970 UTC, when the page says it.
    pub time_s: Option<f64>,
    /// The profile of its levels.
    pub profile: ProfileAtmosphere,
}

/// Whether `text` looks like a Wyoming list: a header line of PRES, HGHT and TEMP.
pub fn looks_like(text: &str) -> bool {
    text.lines().any(is_header)
}

fn is_header(line: &str) -> bool {
    let words: Vec<&str> = line.split_whitespace().collect();
    words.first() == Some(&"PRES") && words.contains(&"HGHT") && words.contains(&"TEMP")
}

/// Every sounding of the page `text` of the file `file_name`, in the page's order.
pub fn read(text: &str, file_name: &str) -> Result<Vec<Sounding>> {
    let lines: Vec<&str> = text.lines().collect();
    let refuse = |line: usize, message: String| HprError::Parse { file: file_name.to_string(), line, message };
    let headers: Vec<usize> = (0..lines.len()).filter(|&i| is_header(lines[i])).collect();
    if headers.is_empty() {
        return Err(refuse(
            0,
            "expected a University of Wyoming sounding list, found no header line of PRES HGHT TEMP ...".into(),
        ));
    }
    let mut soundings = Vec::new();
    for (n, &header) in headers.iter().enumerate() {
        let next = headers.get(n + 1).copied().unwrap_or(lines.len());
        let title = lines[..header]
            .iter()
            .rev()
            .find_map(|line| between_tags(line, "<H2>", "</H2>"))
            .unwrap_or_else(|| file_name.to_string());
        let time_s = observation_time(&lines[header..next], file_name, header)?;
        let source = match time_s {
            Some(time_s) => format!("{file_name}: {title} ({})", format_utc(time_s)),
            None => format!("{file_name}: {title}"),
        };
        let profile = sounding_profile(&lines, header, next, file_name, source)?;
        soundings.push(Sounding { title, time_s, profile });
    }
    Ok(soundings)
}

/// The sounding of a page at `time` (ISO 8601 in UTC), or its only one when no time is given.
pub fn pick(soundings: Vec<Sounding>, time: Option<&str>, file_name: &str) -> Result<ProfileAtmosphere> {
    let times = || {
        soundings.iter().map(|s| s.time_s.map_or_else(|| s.title.clone(), format_utc)).collect::<Vec<_>>().join(", ")
    };
    let refuse = |message: String| HprError::Parse { file: file_name.to_string(), line: 0, message };
    match time {
        None if soundings.len() == 1 => Ok(soundings.into_iter().next().map(|s| s.profile).expect("one sounding")),
        None => Err(refuse(format!(
            "the page holds {} soundings ({}): give the launch time of one",
            soundings.len(),
            times()
        ))),
        Some(time) => {
            let wanted_s = parse_iso8601_utc(time)?;
            let listed = times();
            soundings.into_iter().find(|s| s.time_s == Some(wanted_s)).map(|s| s.profile).ok_or_else(|| {
                refuse(format!("no sounding of {} in the page: it holds {listed}", format_utc(wanted_s)))
            })
        }
    }
}

fn between_tags(line: &str, open: &str, close: &str) -> Option<String> {
    let start = line.find(open)? + open.len();
    let end = line[start..].find(close)? + start;
    Some(line[start..end].trim().to_string())
}

/// The `Observation time: YYMMDD/HHMM` of a sounding's block, s since 1970 UTC.
fn observation_time(block: &[&str], file_name: &str, first_line: usize) -> Result<Option<f64>> {
    for (i, line) in block.iter().enumerate() {
        let Some((_, value)) = line.split_once("Observation time:") else { continue };
        let value = value.trim();
        let bad = || HprError::Parse {
            file: file_name.to_string(),
            line: first_line + i + 1,
            message: format!("expected an observation time YYMMDD/HHMM, found `{value}`"),
        };
        let (date, hour) = value.split_once('/').ok_or_else(bad)?;
        if date.len() != 6 || hour.len() != 4 || !value.chars().all(|c| c.is_ascii_digit() || c == '/') {
            return Err(bad());
        }
        let iso = format!("20{}-{}-{}T{}:{}Z", &date[0..2], &date[2..4], &date[4..6], &hour[0..2], &hour[2..4]);
        return parse_iso8601_utc(&iso).map(Some).map_err(|_| bad());
    }
    Ok(None)
}

/// One level as read: height (geometric, m), pressure (Pa) and what may be missing.
struct Row {
    line: usize,
    height_m: f64,
    pressure_pa: f64,
    temperature_k: Option<f64>,
    wind: Option<(f64, f64)>,
    specific_humidity: Option<f64>,
}

fn sounding_profile(
    lines: &[&str],
    header: usize,
    next: usize,
    file_name: &str,
    source: String,
) -> Result<ProfileAtmosphere> {
    let refuse = |line: usize, message: String| HprError::Parse { file: file_name.to_string(), line, message };
    let header_line = lines[header];
    let units_line = lines.get(header + 1).copied().unwrap_or("");
    // Each column ends where its name ends; its values are right-aligned in the seven before.
    let mut columns: Vec<(&str, usize)> = Vec::new();
    let mut rest = header_line;
    let mut offset = 0;
    while let Some(start) = rest.find(|c: char| !c.is_whitespace()) {
        let word_len = rest[start..].find(char::is_whitespace).unwrap_or(rest.len() - start);
        let end = offset + start + word_len;
        columns.push((&header_line[offset + start..end], end));
        offset = end;
        rest = &header_line[end..];
    }
    let field = |line: &str, end: usize| -> String {
        let start = end.saturating_sub(COLUMN_WIDTH);
        line.get(start.min(line.len())..end.min(line.len())).unwrap_or("").trim().to_string()
    };
    let mut wanted = Vec::new();
    for (name, unit) in REQUIRED.iter().chain(std::iter::once(&MIXING_RATIO)) {
        let Some((_, end)) = columns.iter().find(|(c, _)| c == name) else {
            if *name == MIXING_RATIO.0 {
                wanted.push(None);
                continue;
            }
            return Err(refuse(
                header + 1,
                format!(
                    "expected a column {name} ({unit}) in the sounding's header, found {}",
                    columns.iter().map(|c| c.0).collect::<Vec<_>>().join(" ")
                ),
            ));
        };
        let found_unit = field(units_line, *end);
        if found_unit != *unit {
            return Err(refuse(header + 2, format!("expected column {name} in {unit}, found `{found_unit}`")));
        }
        wanted.push(Some(*end));
    }
    let mut rows: Vec<Row> = Vec::new();
    for (i, line) in lines.iter().enumerate().take(next).skip(header + 2) {
        let trimmed = line.trim();
        if trimmed.starts_with('-') && trimmed.chars().all(|c| c == '-') {
            if rows.is_empty() {
                continue;
            }
            break;
        }
        if trimmed.is_empty() || trimmed.starts_with('<') {
            if rows.is_empty() {
                continue;
            }
            break;
        }
        let line_number = i + 1;
        let value = |k: usize| -> Result<Option<f64>> {
            let Some(end) = wanted[k] else { return Ok(None) };
            let text = field(line, end);
            if text.is_empty() {
                return Ok(None);
            }
            text.parse::<f64>().map(Some).map_err(|_| {
                refuse(
                    line_number,
                    format!(
                        "expected a number in column {}, found `{text}`",
                        REQUIRED.get(k).map_or(MIXING_RATIO.0, |c| c.0)
                    ),
                )
            })
        };
        let (Some(pressure_hpa), Some(height_gpm)) = (value(0)?, value(1)?) else {
            return Err(refuse(
                line_number,
                "expected a level's pressure (PRES) and height (HGHT), found a blank".into(),
            ));
        };
        let wind = match (value(3)?, value(4)?) {
            (Some(from_deg), Some(speed_kt)) => {
                let speed_m_s = speed_kt * KNOT_M_S;
                Some((-speed_m_s * from_deg.to_radians().sin(), -speed_m_s * from_deg.to_radians().cos()))
            }
            _ => None,
        };
        let row = Row {
            line: line_number,
            height_m: geometric_height_m(height_gpm),
            pressure_pa: pressure_hpa * 100.0,
            temperature_k: value(2)?.map(|c| c + CELSIUS_ZERO_K),
            wind,
            specific_humidity: value(5)?.map(|g_kg| (g_kg / 1000.0) / (1.0 + g_kg / 1000.0)),
        };
        if let Some(before) = rows.last() {
            if row.height_m <= before.height_m || row.pressure_pa >= before.pressure_pa {
                return Err(refuse(
                    line_number,
                    format!("levels go from the ground up: expected a level above line {}'s ({} hPa, {height_gpm} m), found {pressure_hpa} hPa", before.line, before.pressure_pa / 100.0),
                ));
            }
        }
        rows.push(row);
    }
    let levels = filled_levels(&rows);
    if levels.len() < 2 {
        return Err(refuse(
            header + 1,
            format!("expected at least two levels with a temperature and a wind, found {}", levels.len()),
        ));
    }
    ProfileAtmosphere::new(source, levels).map_err(|error| refuse(header + 1, error.to_string()))
}

/// The rows as levels: a value missing between two rows that have it interpolated linearly in
/// height, rows beyond the first and last with a temperature and a wind dropped.
fn filled_levels(rows: &[Row]) -> Vec<ProfileLevel> {
    let heights: Vec<f64> = rows.iter().map(|r| r.height_m).collect();
    let temperature = fill(&heights, &rows.iter().map(|r| r.temperature_k).collect::<Vec<_>>());
    let east = fill(&heights, &rows.iter().map(|r| r.wind.map(|w| w.0)).collect::<Vec<_>>());
    let north = fill(&heights, &rows.iter().map(|r| r.wind.map(|w| w.1)).collect::<Vec<_>>());
    let humidity = fill(&heights, &rows.iter().map(|r| r.specific_humidity).collect::<Vec<_>>());
    (0..rows.len())
        .filter_map(|k| {
            Some(ProfileLevel {
                height_m: rows[k].height_m,
                pressure_pa: rows[k].pressure_pa,
                temperature_k: temperature[k]?,
                wind_east_m_s: east[k]?,
                wind_north_m_s: north[k]?,
                specific_humidity: humidity[k],
            })
        })
        .collect()
}

/// `values` with each gap between two known values filled linearly in `heights`; the ends'
/// gaps stay empty.
fn fill(heights: &[f64], values: &[Option<f64>]) -> Vec<Option<f64>> {
    let known: Vec<usize> = (0..values.len()).filter(|&k| values[k].is_some()).collect();
    let mut filled = values.to_vec();
    for pair in known.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let (va, vb) = (values[a].unwrap_or_default(), values[b].unwrap_or_default());
        for k in a + 1..b {
            let fraction = (heights[k] - heights[a]) / (heights[b] - heights[a]);
            filled[k] = Some(va + (vb - va) * fraction);
        }
    }
    filled
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gaps_are_filled_between_known_values_and_the_ends_stay_empty() {
        let heights = [0.0, 100.0, 300.0, 400.0, 500.0];
        let values = [None, Some(10.0), None, Some(16.0), None];
        assert_eq!(fill(&heights, &values), [None, Some(10.0), Some(14.0), Some(16.0), None]);
    }
}
