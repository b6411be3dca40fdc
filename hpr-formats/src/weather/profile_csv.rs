//! A profile as CSV: a header of column names with their units (`height_m,pressure_hpa,
//! temperature_c,wind_speed_m_s,wind_from_deg`), then a row a level from the ground up. Lines
//! starting with `#` are comments. The columns are those of [`super::table`], as the book's
//! Weather chapter lists them.

use hpr_api::{HprError, Result};
use hpr_models::atmosphere::ProfileAtmosphere;

use super::table::{RowPlace, Table};

/// The profile of the CSV `text` of the file `file_name`.
pub fn read(text: &str, file_name: &str) -> Result<ProfileAtmosphere> {
    let refuse = |line: usize, message: String| HprError::Parse { file: file_name.to_string(), line, message };
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, line)| (i + 1, line.trim()))
        .filter(|(_, line)| !line.is_empty() && !line.starts_with('#'));
    let (_, header) =
        lines.next().ok_or_else(|| refuse(0, "expected a header of column names, found no line".into()))?;
    let names: Vec<String> = header.split(',').map(|name| name.trim().to_string()).collect();
    let mut rows = Vec::new();
    for (line, row) in lines {
        let fields: Vec<&str> = row.split(',').map(str::trim).collect();
        if fields.len() != names.len() {
            return Err(refuse(
                line,
                format!("expected {} values ({}), found {}", names.len(), names.join(", "), fields.len()),
            ));
        }
        let values = fields
            .iter()
            .zip(&names)
            .map(|(field, name)| {
                field
                    .parse::<f64>()
                    .map_err(|_| refuse(line, format!("expected a number in column `{name}`, found `{field}`")))
            })
            .collect::<Result<Vec<f64>>>()?;
        rows.push((RowPlace::Line(line), values));
    }
    let table = Table { file: file_name.to_string(), names, rows };
    table.profile(file_name.to_string())
}
