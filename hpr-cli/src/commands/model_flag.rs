//! A model chosen by name on the command line: `NAME` or `NAME:KEY=VALUE,KEY=VALUE`, each key
//! one of the parameters `hpr models` lists for it, each value JSON (`4`, `"ground"`, `true`)
//! or else taken as text. Tables (a `layers` wind's rows) go in a `--site` file.

use hpr_api::{find_model, HprError, ModelKind, Result};
use serde_json::{Map, Value};

/// A model's registry name and its parameters as the JSON object its constructor takes.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelChoice {
    /// The registry name.
    pub name: String,
    /// Its parameters, checked against the registry's descriptors.
    pub parameters: Value,
}

/// Reads `NAME[:KEY=VALUE,...]` as a model of `kind`, checking the name is registered and every
/// key is one of its parameters.
pub fn parse_model_flag(kind: ModelKind, text: &str) -> Result<ModelChoice> {
    let (name, rest) = match text.split_once(':') {
        Some((name, rest)) => (name.trim(), Some(rest)),
        None => (text.trim(), None),
    };
    let name = name.to_lowercase().replace([' ', '-'], "_");
    let mut parameters = Map::new();
    if let Some(rest) = rest {
        for pair in rest.split(',').filter(|pair| !pair.trim().is_empty()) {
            let (key, value) = pair.split_once('=').ok_or_else(|| {
                HprError::invalid(format!(
                    "the {kind} `{name}`: expected KEY=VALUE after the colon, found `{}`",
                    pair.trim()
                ))
            })?;
            let value = value.trim();
            let parsed = serde_json::from_str(value).unwrap_or_else(|_| Value::String(value.to_string()));
            parameters.insert(key.trim().to_string(), parsed);
        }
    }
    let parameters = Value::Object(parameters);
    check_parameters(kind, &name, &parameters)?;
    Ok(ModelChoice { name, parameters })
}

/// Checks `parameters` (a JSON object) names only parameters the registered model `name` of
/// `kind` has, and gives every one it requires.
pub fn check_parameters(kind: ModelKind, name: &str, parameters: &Value) -> Result<()> {
    let descriptor = find_model(kind, name)?;
    let Some(fields) = parameters.as_object() else {
        return Err(HprError::invalid(format!(
            "the {kind} `{name}`: expected its parameters as a table of names and values, found {parameters}"
        )));
    };
    let known: Vec<&str> = descriptor.parameters.iter().map(|p| p.name).collect();
    for key in fields.keys() {
        if !known.contains(&key.as_str()) {
            let list = if known.is_empty() { "none".to_string() } else { known.join(", ") };
            return Err(HprError::invalid(format!(
                "the {kind} `{name}` has no parameter `{key}`; its parameters are: {list}"
            )));
        }
    }
    for parameter in descriptor.parameters {
        if parameter.default.is_none() && !fields.contains_key(parameter.name) {
            return Err(HprError::invalid(format!(
                "the {kind} `{name}` needs its parameter `{}` ({}, {})",
                parameter.name, parameter.summary, parameter.unit
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_name_and_its_parameters_are_read_and_checked() {
        hpr_models::link();
        let choice =
            parse_model_flag(ModelKind::Wind, "power_law:reference_speed_m_s=4,reference_height_m=10,from_deg=270")
                .unwrap();
        assert_eq!(choice.name, "power_law");
        assert_eq!(choice.parameters["reference_speed_m_s"], 4);
        let gravity = parse_model_flag(ModelKind::Gravity, "Constant:g_m_s2=9.81").unwrap();
        assert_eq!(gravity.parameters, serde_json::json!({"g_m_s2": 9.81}));
        assert_eq!(parse_model_flag(ModelKind::Gravity, "vertical-taylor").unwrap().name, "vertical_taylor");
    }

    #[test]
    fn unknown_names_and_keys_are_refused_with_what_there_is() {
        hpr_models::link();
        let message = |kind, text: &str| parse_model_flag(kind, text).unwrap_err().to_string();
        assert_eq!(
            message(ModelKind::Gravity, "constant:g=9.81"),
            "the gravity `constant` has no parameter `g`; its parameters are: g_m_s2"
        );
        assert!(message(ModelKind::Wind, "gusty").starts_with("no wind model named `gusty`; the wind models are: "));
        assert_eq!(
            message(ModelKind::Wind, "constant:speed_m_s=3"),
            "the wind `constant` needs its parameter `from_deg` (where the wind blows from, clockwise from north, deg)"
        );
        assert_eq!(
            message(ModelKind::Wind, "constant:speed_m_s"),
            "the wind `constant`: expected KEY=VALUE after the colon, found `speed_m_s`"
        );
    }
}
