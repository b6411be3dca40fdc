//! A table of winds at heights, interpolated, `layers`.

use hpr_api::{require_finite, require_non_negative, HprError, Parameter, Result, Vector3, Wind, WindContext};
use serde::{Deserialize, Serialize};

use super::air_velocity_enu_m_s;
use crate::bracket::{bracket, Bracket};

/// What a [`LayersWind`]'s heights are measured from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HeightReference {
    /// Heights above sea level, as a radiosonde sounding or a forecast model gives them (and as
    /// a Python wind function is asked).
    #[default]
    SeaLevel,
    /// Heights above the launch site's ground, as a pilot report or a tower gives them.
    Ground,
}

/// One row of a [`LayersWind`]: the wind at one height.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindLayer {
    /// Height, m, above sea level or ground as the table says.
    pub height_m: f64,
    /// Wind speed, m/s, zero or more.
    pub speed_m_s: f64,
    /// Where it blows from, degrees clockwise from north.
    pub from_deg: f64,
}

/// The wind from a table of heights, each with a speed and a from-direction: a sounding, a
/// forecast or a set of pilot-balloon readings. Between rows the east and north components of
/// the air's velocity are interpolated linearly in height (so a wind that backs through 180°
/// passes through calm rather than spinning the long way round, and speeds between rows never
/// exceed their ends); below the lowest row and above the highest the end row's wind holds.
/// `heights` says whether the rows are above sea level (the default) or above the ground.
///
/// Source: linear interpolation of measured profiles, as RocketPy's `Environment` does with
/// its wind `Function`s of height. Range: the table's. Units: m, m/s, degrees clockwise from
/// north.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "LayersWindConfig", into = "LayersWindConfig")]
pub struct LayersWind {
    heights: HeightReference,
    layers: Vec<WindLayer>,
    heights_m: Vec<f64>,
    velocities_enu_m_s: Vec<Vector3>,
}

/// The serde form of a [`LayersWind`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LayersWindConfig {
    /// What the heights are measured from (`sea_level` when absent).
    #[serde(default)]
    pub heights: HeightReference,
    /// The rows, heights strictly increasing, at least one.
    pub layers: Vec<WindLayer>,
}

hpr_api::register_model! {
    Wind, LayersWind,
    name: "layers",
    summary: "a table of heights with wind speed and direction, east/north interpolated linearly, held beyond the ends",
    source: "measured or forecast profiles (soundings), linear interpolation in height",
    parameters: [
        Parameter { name: "heights", unit: "-", default: Some("\"sea_level\""), summary: "what heights are measured from: sea_level or ground" },
        Parameter { name: "layers", unit: "-", default: None, summary: "rows of {height_m, speed_m_s, from_deg}, heights strictly increasing" },
    ],
    example: LayersWind::new(HeightReference::Ground, vec![
        WindLayer { height_m: 0.0, speed_m_s: 2.0, from_deg: 250.0 },
        WindLayer { height_m: 500.0, speed_m_s: 6.0, from_deg: 270.0 },
        WindLayer { height_m: 3_000.0, speed_m_s: 15.0, from_deg: 290.0 },
    ])
    .expect("the example table is valid"),
}

impl LayersWind {
    /// The table of `layers`, heights measured from `heights`, checked.
    pub fn new(heights: HeightReference, layers: Vec<WindLayer>) -> Result<Self> {
        Self::try_from(LayersWindConfig { heights, layers })
    }

    /// The air's velocity at `table_height_m` (in the table's own reference), m/s ENU.
    pub fn velocity_at_table_height_enu_m_s(&self, table_height_m: f64) -> Vector3 {
        let velocities = &self.velocities_enu_m_s;
        match bracket(&self.heights_m, table_height_m) {
            Bracket::First => velocities[0],
            Bracket::Last => velocities[velocities.len() - 1],
            Bracket::Inside(row) => {
                let (h0, h1) = (self.heights_m[row], self.heights_m[row + 1]);
                let fraction = (table_height_m - h0) / (h1 - h0);
                velocities[row] * (1.0 - fraction) + velocities[row + 1] * fraction
            }
        }
    }

    /// The rows, as given.
    pub fn layers(&self) -> &[WindLayer] {
        &self.layers
    }

    /// A table from the text of a CSV file of `height_m,speed_m_s,from_deg` rows, one a line,
    /// heights measured from `heights`. Blank lines and `#` comment lines are skipped, fields may
    /// carry spaces, and one header line of names is allowed before the first row. Errors are
    /// [`HprError::Parse`] naming `file_name` and the 1-based line.
    pub fn from_csv(text: &str, file_name: &str, heights: HeightReference) -> Result<Self> {
        let error = |line: usize, message: String| HprError::Parse { file: file_name.to_string(), line, message };
        let mut layers: Vec<(usize, WindLayer)> = Vec::new();
        for (index, raw) in text.lines().enumerate() {
            let line_number = index + 1;
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            let numbers: Vec<Option<f64>> = fields.iter().map(|field| field.parse::<f64>().ok()).collect();
            if layers.is_empty() && numbers.iter().all(Option::is_none) && line.chars().any(char::is_alphabetic) {
                continue;
            }
            if fields.len() != 3 {
                return Err(error(
                    line_number,
                    format!(
                        "expected three comma-separated columns (height_m, speed_m_s, from_deg), found {}: `{line}`",
                        fields.len()
                    ),
                ));
            }
            let mut values = [0.0; 3];
            for (slot, (number, field)) in values.iter_mut().zip(numbers.iter().zip(&fields)) {
                *slot = number.ok_or_else(|| error(line_number, format!("expected a number, found `{field}`")))?;
            }
            layers.push((line_number, WindLayer { height_m: values[0], speed_m_s: values[1], from_deg: values[2] }));
        }
        if layers.is_empty() {
            return Err(error(0, "expected at least one `height_m,speed_m_s,from_deg` row, found none".to_string()));
        }
        // Check row by row, so a bad row's error names its line.
        for (position, (line_number, layer)) in layers.iter().enumerate() {
            if !(layer.height_m.is_finite() && layer.speed_m_s.is_finite() && layer.from_deg.is_finite()) {
                return Err(error(*line_number, "expected finite numbers".to_string()));
            }
            if layer.speed_m_s < 0.0 {
                return Err(error(
                    *line_number,
                    format!("speed_m_s must be zero or more, got {} m/s", layer.speed_m_s),
                ));
            }
            if let Some((_, previous)) = position.checked_sub(1).map(|before| layers[before]) {
                if layer.height_m <= previous.height_m {
                    return Err(error(
                        *line_number,
                        format!(
                            "heights must increase from row to row, got {} m after {} m",
                            layer.height_m, previous.height_m
                        ),
                    ));
                }
            }
        }
        Self::new(heights, layers.into_iter().map(|(_, layer)| layer).collect())
    }
}

impl TryFrom<LayersWindConfig> for LayersWind {
    type Error = HprError;

    fn try_from(config: LayersWindConfig) -> Result<Self> {
        if config.layers.is_empty() {
            return Err(HprError::invalid("the layers wind needs at least one layer, got none"));
        }
        for (index, layer) in config.layers.iter().enumerate() {
            let name = format!("layer {index}'s");
            require_finite(&format!("the layers wind's {name} height_m"), layer.height_m, "m")?;
            require_non_negative(&format!("the layers wind's {name} speed_m_s"), layer.speed_m_s, "m/s")?;
            require_finite(&format!("the layers wind's {name} from_deg"), layer.from_deg, "deg")?;
            if index > 0 && layer.height_m <= config.layers[index - 1].height_m {
                return Err(HprError::invalid(format!(
                    "the layers wind's heights must increase from layer to layer, got {} m after {} m at layer {index}",
                    layer.height_m,
                    config.layers[index - 1].height_m
                )));
            }
        }
        Ok(Self {
            heights: config.heights,
            heights_m: config.layers.iter().map(|layer| layer.height_m).collect(),
            velocities_enu_m_s: config.layers.iter().map(|l| air_velocity_enu_m_s(l.speed_m_s, l.from_deg)).collect(),
            layers: config.layers,
        })
    }
}

impl From<LayersWind> for LayersWindConfig {
    fn from(model: LayersWind) -> Self {
        Self { heights: model.heights, layers: model.layers }
    }
}

#[typetag::serde(name = "layers")]
impl Wind for LayersWind {
    fn velocity_enu_m_s(&self, context: &WindContext) -> Result<Vector3> {
        let table_height_m = match self.heights {
            HeightReference::SeaLevel => context.height_m,
            HeightReference::Ground => context.height_m - context.ground_elevation_m,
        };
        if !table_height_m.is_finite() {
            return Err(HprError::Model(format!(
                "the layers wind needs finite heights, got {} m above sea level over ground at {} m",
                context.height_m, context.ground_elevation_m
            )));
        }
        Ok(self.velocity_at_table_height_enu_m_s(table_height_m))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layer(height_m: f64, speed_m_s: f64, from_deg: f64) -> WindLayer {
        WindLayer { height_m, speed_m_s, from_deg }
    }

    fn context(height_m: f64) -> WindContext {
        WindContext { time_s: 0.0, height_m, ground_elevation_m: 1_000.0 }
    }

    #[test]
    fn components_are_interpolated_and_held_beyond_the_ends() {
        // West wind 4 m/s at 1 000 m, south wind 4 m/s at 2 000 m above sea level.
        let wind =
            LayersWind::new(HeightReference::SeaLevel, vec![layer(1_000.0, 4.0, 270.0), layer(2_000.0, 4.0, 180.0)])
                .unwrap();
        let middle = wind.velocity_enu_m_s(&context(1_500.0)).unwrap();
        assert!((middle.x - 2.0).abs() < 1e-12 && (middle.y - 2.0).abs() < 1e-12, "{middle:?}");
        let below = wind.velocity_enu_m_s(&context(500.0)).unwrap();
        assert!((below.x - 4.0).abs() < 1e-12 && below.y.abs() < 1e-12);
        let above = wind.velocity_enu_m_s(&context(9_000.0)).unwrap();
        assert!(above.x.abs() < 1e-12 && (above.y - 4.0).abs() < 1e-12);
    }

    #[test]
    fn heights_above_ground_shift_by_the_site_elevation() {
        let wind =
            LayersWind::new(HeightReference::Ground, vec![layer(0.0, 0.0, 0.0), layer(100.0, 10.0, 0.0)]).unwrap();
        // 1 050 m above sea level is 50 m above the 1 000 m site: 5 m/s from the north.
        let velocity = wind.velocity_enu_m_s(&context(1_050.0)).unwrap();
        assert!(velocity.x.abs() < 1e-12 && (velocity.y + 5.0).abs() < 1e-12, "{velocity:?}");
        let json = serde_json::to_string(&(Box::new(wind) as Box<dyn Wind>)).unwrap();
        assert!(json.starts_with(r#"{"model":"layers","heights":"ground","layers":[{"height_m":0.0"#), "{json}");
    }

    #[test]
    fn a_csv_sounding_reads_into_the_same_table() {
        let text = "# a balloon at noon\nheight_m, speed_m_s, from_deg\n1000, 4, 270\n\n2000,4,180\n";
        let wind = LayersWind::from_csv(text, "sounding.csv", HeightReference::SeaLevel).unwrap();
        let expected =
            LayersWind::new(HeightReference::SeaLevel, vec![layer(1_000.0, 4.0, 270.0), layer(2_000.0, 4.0, 180.0)])
                .unwrap();
        assert_eq!(wind, expected);
        let message =
            |text: &str| LayersWind::from_csv(text, "s.csv", HeightReference::Ground).unwrap_err().to_string();
        assert_eq!(message(""), "s.csv: expected at least one `height_m,speed_m_s,from_deg` row, found none");
        assert_eq!(
            message("0,1,2\n5,1\n"),
            "s.csv line 2: expected three comma-separated columns (height_m, speed_m_s, from_deg), found 2: `5,1`"
        );
        assert_eq!(message("0,1,x\n"), "s.csv line 1: expected a number, found `x`");
        assert_eq!(
            message("0,1,2\n\n100,3,4\n50,3,4\n"),
            "s.csv line 4: heights must increase from row to row, got 50 m after 100 m"
        );
        assert_eq!(message("0,-1,2\n"), "s.csv line 1: speed_m_s must be zero or more, got -1 m/s");
        assert_eq!(message("0,1,inf\n"), "s.csv line 1: expected finite numbers");
    }

    #[test]
    fn bad_tables_are_refused() {
        let message =
            |layers: Vec<WindLayer>| LayersWind::new(HeightReference::SeaLevel, layers).unwrap_err().to_string();
        assert_eq!(message(vec![]), "the layers wind needs at least one layer, got none");
        assert_eq!(
            message(vec![layer(0.0, 1.0, 0.0), layer(0.0, 2.0, 0.0)]),
            "the layers wind's heights must increase from layer to layer, got 0 m after 0 m at layer 1"
        );
        assert_eq!(
            message(vec![layer(0.0, -1.0, 0.0)]),
            "the layers wind's layer 0's speed_m_s must be a finite number, zero or more, got -1 m/s"
        );
        assert_eq!(
            message(vec![layer(0.0, 1.0, f64::INFINITY)]),
            "the layers wind's layer 0's from_deg must be a finite number, got inf deg"
        );
        let unknown = r#"{"model":"layers","heights":"moon","layers":[{"height_m":0,"speed_m_s":1,"from_deg":0}]}"#;
        assert!(serde_json::from_str::<Box<dyn Wind>>(unknown).is_err());
    }
}
