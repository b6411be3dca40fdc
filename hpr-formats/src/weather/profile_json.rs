//! A profile as JSON: `{"source": "...", "levels": [{"height_m": 100, "temperature_c": 12.5,
//! ...}, ...]}`, each level an object with the same keys, the columns of [`super::table`] (the
//! book's Weather chapter lists them), from the ground up. `source` is optional.

use std::collections::BTreeMap;

use hpr_api::{HprError, Result};
use hpr_models::atmosphere::ProfileAtmosphere;
use serde::Deserialize;

use super::table::{RowPlace, Table};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ProfileFile {
    #[serde(default)]
    source: Option<String>,
    levels: Vec<BTreeMap<String, f64>>,
}

/// The profile of the JSON `text` of the file `file_name`.
pub fn read(text: &str, file_name: &str) -> Result<ProfileAtmosphere> {
    let file: ProfileFile = serde_json::from_str(text).map_err(|error| HprError::Parse {
        file: file_name.to_string(),
        line: error.line(),
        message: format!("expected a profile {{\"source\": ..., \"levels\": [{{\"height_m\": ..., ...}}]}}: {error}"),
    })?;
    let names: Vec<String> = file.levels.first().map(|level| level.keys().cloned().collect()).unwrap_or_default();
    let mut rows = Vec::new();
    for (k, level) in file.levels.iter().enumerate() {
        let keys: Vec<String> = level.keys().cloned().collect();
        if keys != names {
            return Err(HprError::Parse {
                file: file_name.to_string(),
                line: 0,
                message: format!(
                    "level {k}: expected the keys of level 0 ({}), found {}",
                    names.join(", "),
                    keys.join(", ")
                ),
            });
        }
        rows.push((RowPlace::Level(k), level.values().copied().collect()));
    }
    let source = file.source.unwrap_or_else(|| file_name.to_string());
    Table { file: file_name.to_string(), names, rows }.profile(source)
}
