//! A table of levels with its units in its column names (`height_m`, `pressure_hpa`,
//! `temperature_c`, `wind_speed_kt`, ...), as the CSV and JSON profile formats hold it, made into
//! a [`ProfileAtmosphere`]. The columns are those of the book's Weather chapter
//! (`docs/src/weather.md`, "A profile of your own").

use hpr_api::{HprError, Result};
use hpr_models::atmosphere::hypsometric::{heights_from_pressures_m, pressures_from_heights_pa};
use hpr_models::atmosphere::{geometric_height_m, ProfileAtmosphere, ProfileLevel};

/// One knot, m/s (the international nautical mile, 1852 m, an hour).
pub(super) const KNOT_M_S: f64 = 1852.0 / 3600.0;
/// One foot, m.
const FOOT_M: f64 = 0.3048;
/// 0 °C, K.
pub(super) const CELSIUS_ZERO_K: f64 = 273.15;

/// Each column a table may hold, its quantity and how it converts to SI.
const COLUMNS: [(&str, Quantity, f64, f64); 13] = [
    ("height_m", Quantity::Height, 1.0, 0.0),
    ("height_ft", Quantity::Height, FOOT_M, 0.0),
    ("geopotential_height_m", Quantity::GeopotentialHeight, 1.0, 0.0),
    ("pressure_pa", Quantity::Pressure, 1.0, 0.0),
    ("pressure_hpa", Quantity::Pressure, 100.0, 0.0),
    ("temperature_k", Quantity::Temperature, 1.0, 0.0),
    ("temperature_c", Quantity::Temperature, 1.0, CELSIUS_ZERO_K),
    ("wind_speed_m_s", Quantity::WindSpeed, 1.0, 0.0),
    ("wind_speed_kt", Quantity::WindSpeed, KNOT_M_S, 0.0),
    ("wind_from_deg", Quantity::WindFrom, 1.0, 0.0),
    ("wind_east_m_s", Quantity::WindEast, 1.0, 0.0),
    ("wind_north_m_s", Quantity::WindNorth, 1.0, 0.0),
    ("specific_humidity_kg_kg", Quantity::Humidity, 1.0, 0.0),
];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Quantity {
    Height,
    GeopotentialHeight,
    Pressure,
    Temperature,
    WindSpeed,
    WindFrom,
    WindEast,
    WindNorth,
    Humidity,
}

/// The names a table's columns may have, in the order the book lists them.
pub(super) fn column_names() -> Vec<&'static str> {
    COLUMNS.iter().map(|(name, ..)| *name).collect()
}

/// Where a row came from, for its errors: a line of a file, or a level of a JSON list.
#[derive(Debug, Clone, Copy)]
pub(super) enum RowPlace {
    Line(usize),
    Level(usize),
}

/// A table read from a file: its column names and its rows (a value per column).
pub(super) struct Table {
    pub file: String,
    pub names: Vec<String>,
    pub rows: Vec<(RowPlace, Vec<f64>)>,
}

impl Table {
    fn refuse(&self, place: Option<RowPlace>, message: String) -> HprError {
        match place {
            Some(RowPlace::Line(line)) => HprError::Parse { file: self.file.clone(), line, message },
            Some(RowPlace::Level(level)) => {
                HprError::Parse { file: self.file.clone(), line: 0, message: format!("level {level}: {message}") }
            }
            None => HprError::Parse { file: self.file.clone(), line: 0, message },
        }
    }

    /// The profile the table's levels make, from the ground up: heights rising (pressures falling).
    pub fn profile(&self, source: String) -> Result<ProfileAtmosphere> {
        let mut found: Vec<(Quantity, usize, f64, f64)> = Vec::new();
        for (i, name) in self.names.iter().enumerate() {
            let Some((_, quantity, scale, offset)) = COLUMNS.iter().find(|(known, ..)| known == name) else {
                return Err(self
                    .refuse(None, format!("unknown column `{name}`: the columns are {}", column_names().join(", "))));
            };
            if let Some((_, other, ..)) = found.iter().find(|(q, ..)| q == quantity) {
                return Err(
                    self.refuse(None, format!("columns `{}` and `{name}` give the same quantity", self.names[*other]))
                );
            }
            found.push((*quantity, i, *scale, *offset));
        }
        let column = |quantity: Quantity| -> Option<Vec<f64>> {
            let (_, i, scale, offset) = found.iter().find(|(q, ..)| *q == quantity)?;
            Some(self.rows.iter().map(|(_, values)| values[*i] * scale + offset).collect())
        };
        if self.rows.len() < 2 {
            return Err(self.refuse(None, format!("expected at least two levels, found {}", self.rows.len())));
        }
        let temperatures_k = column(Quantity::Temperature).ok_or_else(|| {
            self.refuse(None, "expected a temperature column (temperature_k or temperature_c)".into())
        })?;
        let height_m = match (column(Quantity::Height), column(Quantity::GeopotentialHeight)) {
            (Some(_), Some(_)) => {
                return Err(self.refuse(
                    None,
                    "give heights once: geometric (height_m, height_ft) or geopotential (geopotential_height_m)".into(),
                ))
            }
            (Some(heights), None) => Some(heights),
            (None, Some(geopotential)) => Some(geopotential.into_iter().map(geometric_height_m).collect()),
            (None, None) => None,
        };
        let pressure_pa = column(Quantity::Pressure);
        self.check_order(height_m.as_deref(), pressure_pa.as_deref(), &temperatures_k)?;
        let (heights_m, pressures_pa) = match (height_m, pressure_pa) {
            (Some(heights), Some(pressures)) => (heights, pressures),
            (Some(heights), None) => {
                let pressures = pressures_from_heights_pa(&heights, &temperatures_k)?;
                (heights, pressures)
            }
            (None, Some(pressures)) => {
                let heights = heights_from_pressures_m(&pressures, &temperatures_k)
                    .map_err(|error| self.refuse(None, error.to_string()))?;
                (heights, pressures)
            }
            (None, None) => {
                return Err(self.refuse(
                    None,
                    "expected a height column (height_m, height_ft, geopotential_height_m) or a pressure column (pressure_pa, pressure_hpa), found neither".into(),
                ))
            }
        };
        let (east, north) = self.winds(&column)?;
        let humidity = column(Quantity::Humidity);
        let levels = (0..self.rows.len())
            .map(|k| ProfileLevel {
                height_m: heights_m[k],
                pressure_pa: pressures_pa[k],
                temperature_k: temperatures_k[k],
                wind_east_m_s: east[k],
                wind_north_m_s: north[k],
                specific_humidity: humidity.as_ref().map(|q| q[k]),
            })
            .collect();
        ProfileAtmosphere::new(source, levels).map_err(|error| self.refuse(None, error.to_string()))
    }

    /// The east and north wind of every row, from speed and direction or from components.
    fn winds(&self, column: &dyn Fn(Quantity) -> Option<Vec<f64>>) -> Result<(Vec<f64>, Vec<f64>)> {
        let polar = (column(Quantity::WindSpeed), column(Quantity::WindFrom));
        let components = (column(Quantity::WindEast), column(Quantity::WindNorth));
        match (polar, components) {
            ((Some(speeds), Some(froms)), (None, None)) => {
                for (k, speed) in speeds.iter().enumerate() {
                    if *speed < 0.0 {
                        return Err(self.refuse(Some(self.rows[k].0), format!("expected a wind speed of zero or more, found {speed} m/s")));
                    }
                }
                // A wind from the west (270°) blows toward the east: east = −v sin θ, north = −v cos θ.
                let east = speeds.iter().zip(&froms).map(|(v, from)| -v * from.to_radians().sin()).collect();
                let north = speeds.iter().zip(&froms).map(|(v, from)| -v * from.to_radians().cos()).collect();
                Ok((east, north))
            }
            ((None, None), (Some(east), Some(north))) => Ok((east, north)),
            _ => Err(self.refuse(
                None,
                "expected the wind as wind_speed_m_s (or wind_speed_kt) with wind_from_deg, or as wind_east_m_s with wind_north_m_s".into(),
            )),
        }
    }

    /// Refuses a level not above the one before it, naming the row.
    fn check_order(
        &self,
        heights_m: Option<&[f64]>,
        pressures_pa: Option<&[f64]>,
        temperatures_k: &[f64],
    ) -> Result<()> {
        for k in 0..self.rows.len() {
            let place = Some(self.rows[k].0);
            if let Some((_, values)) = self.rows.get(k) {
                if let Some(i) = values.iter().position(|v| !v.is_finite()) {
                    return Err(self.refuse(
                        place,
                        format!("expected a number in column `{}`, found {}", self.names[i], values[i]),
                    ));
                }
            }
            if temperatures_k[k] <= 0.0 {
                return Err(self.refuse(
                    place,
                    format!("expected a temperature above absolute zero, found {} K", temperatures_k[k]),
                ));
            }
            if k == 0 {
                continue;
            }
            if let Some(h) = heights_m {
                if h[k] <= h[k - 1] {
                    return Err(self.refuse(
                        place,
                        format!(
                            "levels go from the ground up: expected a height above the level before's {} m, found {} m",
                            h[k - 1],
                            h[k]
                        ),
                    ));
                }
            }
            if let Some(p) = pressures_pa {
                if p[k] >= p[k - 1] {
                    return Err(self.refuse(
                        place,
                        format!("levels go from the ground up: expected a pressure below the level before's {} Pa, found {} Pa", p[k - 1], p[k]),
                    ));
                }
            }
        }
        Ok(())
    }
}
