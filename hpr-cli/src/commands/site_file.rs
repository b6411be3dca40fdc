//! A site file (`--site FILE`): the launch's conditions kept in one place, JSON or TOML (by its
//! extension, `.toml`, else JSON). Every table is optional:
//!
//! - `site`: `latitude_deg`, `longitude_deg`, `elevation_m`;
//! - `rail`: `length_m`, `inclination_deg`, `heading_deg`;
//! - `atmosphere`, `wind`, `gravity`: a registered model, `model = "NAME"` beside its
//!   parameters, as `hpr models` lists them (a `layers` wind's rows included);
//! - `weather`: `file` (relative to the site file), `time`, `ensemble_member`.
//!
//! Each key is checked: one the file's table does not have, or a parameter its model does not
//! take, is refused with the file, the table and what it takes.

use std::path::{Path, PathBuf};

use hpr_api::{HprError, ModelKind, Result};
use hpr_formats::size_limit::{read_text_file, InputKind};
use serde_json::{Map, Value};

use super::model_flag::{check_parameters, ModelChoice};

/// What a site file gives; `None` where it is silent.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SiteFile {
    /// The site's latitude, degrees north.
    pub latitude_deg: Option<f64>,
    /// The site's longitude, degrees east.
    pub longitude_deg: Option<f64>,
    /// The pad's elevation above sea level, m.
    pub elevation_m: Option<f64>,
    /// The rail's length, m.
    pub rail_length_m: Option<f64>,
    /// The rail's angle above the horizon, degrees.
    pub inclination_deg: Option<f64>,
    /// The rail's heading, degrees clockwise from north.
    pub heading_deg: Option<f64>,
    /// The atmosphere model and its parameters.
    pub atmosphere: Option<ModelChoice>,
    /// The wind model and its parameters.
    pub wind: Option<ModelChoice>,
    /// The gravity model and its parameters.
    pub gravity: Option<ModelChoice>,
    /// A weather file, its path as the site file's folder resolves it.
    pub weather: Option<PathBuf>,
    /// The launch time in the weather file, ISO 8601.
    pub time: Option<String>,
    /// The weather file's ensemble member.
    pub ensemble_member: Option<usize>,
}

const TABLES: [&str; 6] = ["site", "rail", "atmosphere", "wind", "gravity", "weather"];
const SITE_KEYS: [&str; 3] = ["latitude_deg", "longitude_deg", "elevation_m"];
const RAIL_KEYS: [&str; 3] = ["length_m", "inclination_deg", "heading_deg"];
const WEATHER_KEYS: [&str; 3] = ["file", "time", "ensemble_member"];

/// Reads the site file at `path`.
pub fn read_site_file(path: &Path) -> Result<SiteFile> {
    let text = read_text_file(path, InputKind::Site)?;
    let name = path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
    let is_toml = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml"));
    let value = if is_toml { toml_to_json(&text, &name)? } else { json(&text, &name)? };
    let folder = path.parent().unwrap_or(Path::new(""));
    site_from_value(&value, &name, folder)
}

fn json(text: &str, name: &str) -> Result<Value> {
    serde_json::from_str(text.trim_start_matches('\u{feff}'))
        .map_err(|error| HprError::invalid(format!("{name}: expected a site file's JSON, {error}")))
}

/// A TOML document as the JSON value of the same tables, arrays and values (a date-time as
/// its text).
fn toml_to_json(text: &str, name: &str) -> Result<Value> {
    let document: toml_edit::DocumentMut = text
        .parse()
        .map_err(|error| HprError::invalid(format!("{name}: expected a site file's TOML, {}", one_line(&error))))?;
    Ok(table_json(document.as_table()))
}

fn one_line(error: &toml_edit::TomlError) -> String {
    error.to_string().lines().map(str::trim).filter(|line| !line.is_empty()).collect::<Vec<_>>().join(" ")
}

fn table_json(table: &toml_edit::Table) -> Value {
    Value::Object(table.iter().filter_map(|(key, item)| Some((key.to_string(), item_json(item)?))).collect())
}

fn item_json(item: &toml_edit::Item) -> Option<Value> {
    match item {
        toml_edit::Item::None => None,
        toml_edit::Item::Value(value) => Some(value_json(value)),
        toml_edit::Item::Table(table) => Some(table_json(table)),
        toml_edit::Item::ArrayOfTables(tables) => Some(Value::Array(tables.iter().map(table_json).collect())),
    }
}

fn value_json(value: &toml_edit::Value) -> Value {
    use toml_edit::Value as T;
    match value {
        T::String(text) => Value::String(text.value().clone()),
        T::Integer(number) => Value::from(*number.value()),
        // A NaN or infinity has no JSON form; as null it is refused where a number is expected.
        T::Float(number) => serde_json::Number::from_f64(*number.value()).map_or(Value::Null, Value::Number),
        T::Boolean(flag) => Value::Bool(*flag.value()),
        T::Datetime(time) => Value::String(time.value().to_string()),
        T::Array(items) => Value::Array(items.iter().map(value_json).collect()),
        T::InlineTable(table) => {
            Value::Object(table.iter().map(|(key, value)| (key.to_string(), value_json(value))).collect())
        }
    }
}

/// The site file's tables, checked key by key.
fn site_from_value(value: &Value, name: &str, folder: &Path) -> Result<SiteFile> {
    let top = object(value, name, "the file")?;
    only_keys(top, &TABLES, name, "the file")?;
    let mut site = SiteFile::default();
    if let Some(table) = top.get("site") {
        let table = object(table, name, "[site]")?;
        only_keys(table, &SITE_KEYS, name, "[site]")?;
        site.latitude_deg = number(table, "latitude_deg", name, "[site]")?;
        site.longitude_deg = number(table, "longitude_deg", name, "[site]")?;
        site.elevation_m = number(table, "elevation_m", name, "[site]")?;
    }
    if let Some(table) = top.get("rail") {
        let table = object(table, name, "[rail]")?;
        only_keys(table, &RAIL_KEYS, name, "[rail]")?;
        site.rail_length_m = number(table, "length_m", name, "[rail]")?;
        site.inclination_deg = number(table, "inclination_deg", name, "[rail]")?;
        site.heading_deg = number(table, "heading_deg", name, "[rail]")?;
    }
    site.atmosphere = model(top, ModelKind::Atmosphere, "atmosphere", name)?;
    site.wind = model(top, ModelKind::Wind, "wind", name)?;
    site.gravity = model(top, ModelKind::Gravity, "gravity", name)?;
    if let Some(table) = top.get("weather") {
        let table = object(table, name, "[weather]")?;
        only_keys(table, &WEATHER_KEYS, name, "[weather]")?;
        site.weather = text(table, "file", name, "[weather]")?.map(|file| folder.join(file));
        site.time = text(table, "time", name, "[weather]")?;
        site.ensemble_member = match table.get("ensemble_member") {
            None => None,
            Some(member) => Some(member.as_u64().and_then(|m| usize::try_from(m).ok()).ok_or_else(|| {
                HprError::invalid(format!(
                    "{name}: [weather] ensemble_member: expected a whole number 0 or more, found {member}"
                ))
            })?),
        };
        if site.weather.is_none() && (site.time.is_some() || site.ensemble_member.is_some()) {
            return Err(HprError::invalid(format!(
                "{name}: [weather] time and ensemble_member pick from its file, and it gives no file"
            )));
        }
    }
    Ok(site)
}

/// The table `key` as a model: its `model` name, the rest its parameters, checked against the
/// registry's descriptors.
fn model(top: &Map<String, Value>, kind: ModelKind, key: &str, name: &str) -> Result<Option<ModelChoice>> {
    let Some(table) = top.get(key) else { return Ok(None) };
    let here = format!("[{key}]");
    let table = object(table, name, &here)?;
    let model_name = text(table, "model", name, &here)?.ok_or_else(|| {
        HprError::invalid(format!("{name}: {here} needs `model`, the {kind} model's name (`hpr models` lists them)"))
    })?;
    let model_name = hpr_models::normalise_choice(&model_name);
    let parameters: Map<String, Value> =
        table.iter().filter(|(k, _)| k.as_str() != "model").map(|(k, v)| (k.clone(), v.clone())).collect();
    let parameters = Value::Object(parameters);
    check_parameters(kind, &model_name, &parameters).map_err(|error| in_file(name, &here, error))?;
    Ok(Some(ModelChoice { name: model_name, parameters }))
}

fn in_file(name: &str, here: &str, error: HprError) -> HprError {
    match error {
        HprError::InvalidInput(message) => HprError::InvalidInput(format!("{name}: {here} {message}")),
        HprError::NotFound(message) => HprError::NotFound(format!("{name}: {here} {message}")),
        other => other,
    }
}

fn object<'a>(value: &'a Value, name: &str, here: &str) -> Result<&'a Map<String, Value>> {
    value.as_object().ok_or_else(|| {
        HprError::invalid(format!("{name}: expected {here} to be a table of names and values, found {value}"))
    })
}

fn only_keys(table: &Map<String, Value>, known: &[&str], name: &str, here: &str) -> Result<()> {
    match table.keys().find(|key| !known.contains(&key.as_str())) {
        None => Ok(()),
        Some(key) => {
            Err(HprError::invalid(format!("{name}: {here} has no key `{key}`; it takes: {}", known.join(", "))))
        }
    }
}

fn number(table: &Map<String, Value>, key: &str, name: &str, here: &str) -> Result<Option<f64>> {
    match table.get(key) {
        None => Ok(None),
        Some(value) => value
            .as_f64()
            .map(Some)
            .ok_or_else(|| HprError::invalid(format!("{name}: {here} {key}: expected a number, found {value}"))),
    }
}

fn text(table: &Map<String, Value>, key: &str, name: &str, here: &str) -> Result<Option<String>> {
    match table.get(key) {
        None => Ok(None),
        Some(Value::String(text)) => Ok(Some(text.clone())),
        Some(value) => Err(HprError::invalid(format!("{name}: {here} {key}: expected text, found {value}"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toml(text: &str) -> Result<SiteFile> {
        hpr_models::link();
        site_from_value(&toml_to_json(text, "day.toml")?, "day.toml", Path::new("/launches"))
    }

    fn json_site(text: &str) -> Result<SiteFile> {
        hpr_models::link();
        site_from_value(&json(text, "day.json")?, "day.json", Path::new("/launches"))
    }

    #[test]
    fn a_toml_site_file_gives_the_site_rail_models_and_weather() {
        let site = toml(
            r#"
            [site]
            latitude_deg = 32.99
            longitude_deg = -106.97
            elevation_m = 1400

            [rail]
            length_m = 5.2
            inclination_deg = 85

            [gravity]
            model = "constant"
            g_m_s2 = 9.81

            [wind]
            model = "layers"
            [[wind.layers]]
            height_m = 0
            speed_m_s = 2
            from_deg = 270
            [[wind.layers]]
            height_m = 1000
            speed_m_s = 8
            from_deg = 250

            [weather]
            file = "day.nc"
            time = 2020-02-22T13:00:00Z
            "#,
        )
        .unwrap();
        assert_eq!(site.latitude_deg, Some(32.99));
        assert_eq!(site.elevation_m, Some(1400.0));
        assert_eq!((site.rail_length_m, site.inclination_deg, site.heading_deg), (Some(5.2), Some(85.0), None));
        let gravity = site.gravity.unwrap();
        assert_eq!((gravity.name.as_str(), gravity.parameters), ("constant", serde_json::json!({"g_m_s2": 9.81})));
        let wind = site.wind.unwrap();
        assert_eq!(wind.name, "layers");
        assert_eq!(
            wind.parameters["layers"][1],
            serde_json::json!({"height_m": 1000, "speed_m_s": 8, "from_deg": 250})
        );
        assert_eq!(site.weather, Some(PathBuf::from("/launches/day.nc")));
        assert_eq!(site.time.as_deref(), Some("2020-02-22T13:00:00Z"));
        assert_eq!(site.atmosphere, None);
    }

    #[test]
    fn a_json_site_file_reads_the_same_tables() {
        let site = json_site(
            r#"{"site": {"latitude_deg": 47.2}, "wind": {"model": "power_law", "reference_speed_m_s": 4, "from_deg": 270}}"#,
        )
        .unwrap();
        assert_eq!(site.latitude_deg, Some(47.2));
        assert_eq!(site.wind.unwrap().name, "power_law");
        assert_eq!(json_site("{}").unwrap(), SiteFile::default());
    }

    #[test]
    fn unknown_keys_and_parameters_are_refused_with_what_is_taken() {
        let message = |text: &str| toml(text).unwrap_err().to_string();
        assert_eq!(
            message("[launch]\nlatitude_deg = 3"),
            "day.toml: the file has no key `launch`; it takes: site, rail, atmosphere, wind, gravity, weather"
        );
        assert_eq!(
            message("[site]\nlatitude = 3"),
            "day.toml: [site] has no key `latitude`; it takes: latitude_deg, longitude_deg, elevation_m"
        );
        assert_eq!(
            message("[gravity]\nmodel = \"constant\"\ng = 9.81"),
            "day.toml: [gravity] the gravity `constant` has no parameter `g`; its parameters are: g_m_s2"
        );
        assert_eq!(
            message("[wind]\nmodel = \"constant\"\nspeed_m_s = 3"),
            "day.toml: [wind] the wind `constant` needs its parameter `from_deg` (where the wind blows from, clockwise from north, deg)"
        );
        assert!(message("[wind]\nmodel = \"gusty\"").starts_with("day.toml: [wind] no wind model named `gusty`"));
        assert_eq!(
            message("[wind]\nspeed_m_s = 3"),
            "day.toml: [wind] needs `model`, the wind model's name (`hpr models` lists them)"
        );
        assert_eq!(
            message("[rail]\nlength_m = \"long\""),
            "day.toml: [rail] length_m: expected a number, found \"long\""
        );
        assert_eq!(
            message("[weather]\ntime = \"2020-02-22T13:00Z\""),
            "day.toml: [weather] time and ensemble_member pick from its file, and it gives no file"
        );
        assert!(message("[site\n").starts_with("day.toml: expected a site file's TOML, "), "{}", message("[site\n"));
        assert!(json_site("[1]").unwrap_err().to_string().starts_with("day.json: expected the file to be a table"));
    }
}
