//! The recording: one row of 30 named columns at each accepted step (or each `interval_s`) and
//! one at each event.

use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

/// How many columns a row has.
pub const COLUMN_COUNT: usize = 30;

/// One column: its name (which carries its unit) and what it holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Column {
    /// The column's name, with its unit as the suffix (`time_s`); a pure number has none (`mach`).
    pub name: &'static str,
    /// The unit alone (`s`, `m/s`, `1` for a pure number).
    pub unit: &'static str,
    /// What it holds, in one line.
    pub description: &'static str,
}

const fn column(name: &'static str, unit: &'static str, description: &'static str) -> Column {
    Column { name, unit, description }
}

/// The columns, in their order in every row.
pub const COLUMNS: [Column; COLUMN_COUNT] = [
    column("time_s", "s", "time since ignition"),
    column("position_east_m", "m", "centre of mass east of the pad"),
    column("position_north_m", "m", "centre of mass north of the pad"),
    column("position_up_m", "m", "centre of mass above the pad in the flat launch frame"),
    column("velocity_east_m_s", "m/s", "velocity east, over the ground"),
    column("velocity_north_m_s", "m/s", "velocity north, over the ground"),
    column("velocity_up_m_s", "m/s", "velocity up"),
    column("attitude_e0", "1", "attitude quaternion body to launch frame, scalar part"),
    column("attitude_e1", "1", "attitude quaternion, first vector part"),
    column("attitude_e2", "1", "attitude quaternion, second vector part"),
    column("attitude_e3", "1", "attitude quaternion, third vector part"),
    column("roll_rate_rad_s", "rad/s", "body rate about the body axis, ω₃"),
    column("pitch_rate_rad_s", "rad/s", "body rate about the first lateral axis, ω₁"),
    column("yaw_rate_rad_s", "rad/s", "body rate about the second lateral axis, ω₂"),
    column("pitch_deg", "deg", "body axis above the horizon"),
    column("heading_deg", "deg", "body axis clockwise from north"),
    column("height_above_ground_m", "m", "centre of mass above the pad"),
    column("altitude_m", "m", "centre of mass above sea level"),
    column("speed_m_s", "m/s", "speed over the ground"),
    column("airspeed_m_s", "m/s", "speed through the air"),
    column("mach", "1", "Mach number of the airspeed"),
    column("angle_of_attack_rad", "rad", "total angle between the body axis and the airflow"),
    column("dynamic_pressure_pa", "Pa", "½ρv² of the airspeed"),
    column("thrust_n", "N", "thrust along the body axis"),
    column("mass_kg", "kg", "the whole rocket's mass"),
    column("cg_m", "m", "centre of mass aft of the nose tip"),
    column("static_margin_cal", "cal", "centre of pressure aft of the centre of mass, in reference diameters"),
    column("acceleration_m_s2", "m/s²", "magnitude of the acceleration over the ground, gravity included"),
    column("axial_drag_coefficient", "1", "axial-force coefficient on the reference area"),
    column("air_density_kg_m3", "kg/m³", "density of the air"),
];

/// The index of the column named `name`.
pub fn column_index(name: &str) -> Option<usize> {
    COLUMNS.iter().position(|c| c.name == name)
}

/// The index of the column named `name`, worked out when the program is compiled (a name
/// that is no column fails the build), so the metrics read rows without comparing names.
pub(crate) const fn column_at(name: &str) -> usize {
    let mut index = 0;
    while index < COLUMN_COUNT {
        if same_text(COLUMNS[index].name, name) {
            return index;
        }
        index += 1;
    }
    panic!("no recording column has that name")
}

const fn same_text(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// One row: a value for each of [`COLUMNS`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample(pub [f64; COLUMN_COUNT]);

impl Sample {
    /// The value of the column named `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        column_index(name).map(|i| self.0[i])
    }

    /// The value in column `index` of [`COLUMNS`].
    pub fn value(&self, index: usize) -> f64 {
        self.0[index]
    }
}

/// A sample serializes as a map from column name to value (a value that is not finite as null).
impl Serialize for Sample {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(COLUMN_COUNT))?;
        for (column, value) in COLUMNS.iter().zip(self.0.iter()) {
            map.serialize_entry(column.name, &finite_or_none(*value))?;
        }
        map.end()
    }
}

/// JSON has no NaN: a value that is not finite is written as null.
pub(crate) fn finite_or_none(value: f64) -> Option<f64> {
    value.is_finite().then_some(value)
}

/// The rows of a flight, in time order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    rows: Vec<Sample>,
}

/// The rows a recording makes room for at the start: a flight of the book's Python chapter's first
/// rocket or RocketPy's Calisto, rail to ground, records 400-500 rows, and a room that grows
/// by doubling from a few rows copies the rows it holds at every doubling.
const ROWS_RESERVED: usize = 512;

impl Recording {
    /// An empty recording with room for a whole flight's rows at the step rate.
    pub(crate) fn for_a_flight() -> Self {
        Self { rows: Vec::with_capacity(ROWS_RESERVED) }
    }

    pub(crate) fn push(&mut self, sample: Sample) {
        self.rows.push(sample);
    }

    /// The rows of `other` after these (a body's flight after the stack's it left).
    pub(crate) fn extend(&mut self, other: &Recording) {
        self.rows.extend_from_slice(&other.rows);
    }

    /// The rows.
    pub fn rows(&self) -> &[Sample] {
        &self.rows
    }

    /// How many rows there are.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// True when there are no rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Column `index`'s values, one per row.
    pub fn column_values(&self, index: usize) -> Vec<f64> {
        self.rows.iter().map(|row| row.0[index]).collect()
    }

    /// The value of column `index` at `time_s`, interpolated linearly between the rows around it
    /// (`None` outside the recording).
    pub fn value_at(&self, index: usize, time_s: f64) -> Option<f64> {
        let after = self.rows.iter().position(|row| row.0[0] >= time_s)?;
        let upper = &self.rows[after];
        if after == 0 || upper.0[0] == time_s {
            return (upper.0[0] == time_s).then_some(upper.0[index]);
        }
        let lower = &self.rows[after - 1];
        let fraction = (time_s - lower.0[0]) / (upper.0[0] - lower.0[0]);
        Some(lower.0[index] + fraction * (upper.0[index] - lower.0[index]))
    }
}

/// The recording serializes as its column names, their units, and the rows as arrays.
impl Serialize for Recording {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let names: Vec<&str> = COLUMNS.iter().map(|c| c.name).collect();
        let units: Vec<&str> = COLUMNS.iter().map(|c| c.unit).collect();
        let rows: Vec<Vec<Option<f64>>> =
            self.rows.iter().map(|row| row.0.iter().map(|v| finite_or_none(*v)).collect()).collect();
        let mut map = serializer.serialize_map(Some(3))?;
        map.serialize_entry("columns", &names)?;
        map.serialize_entry("units", &units)?;
        map.serialize_entry("rows", &rows)?;
        map.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_column_name_is_unique_and_carries_its_unit() {
        for (i, column) in COLUMNS.iter().enumerate() {
            assert_eq!(column_index(column.name), Some(i), "{} is not unique", column.name);
            let suffix = match column.unit {
                "1" => None,
                "s" => Some("_s"),
                "m" => Some("_m"),
                "m/s" => Some("_m_s"),
                "m/s²" => Some("_m_s2"),
                "rad" => Some("_rad"),
                "rad/s" => Some("_rad_s"),
                "deg" => Some("_deg"),
                "Pa" => Some("_pa"),
                "N" => Some("_n"),
                "kg" => Some("_kg"),
                "kg/m³" => Some("_kg_m3"),
                "cal" => Some("_cal"),
                other => panic!("unit {other} of {} has no suffix rule", column.name),
            };
            if let Some(suffix) = suffix {
                assert!(column.name.ends_with(suffix), "{} should end with {suffix}", column.name);
            }
        }
    }

    #[test]
    fn the_compiled_indices_are_the_named_columns() {
        for (i, c) in COLUMNS.iter().enumerate() {
            assert_eq!(column_at(c.name), i);
        }
        const MACH: usize = column_at("mach");
        assert_eq!(Some(MACH), column_index("mach"));
    }

    #[test]
    fn values_between_rows_are_interpolated() {
        let mut recording = Recording::default();
        let mut a = [0.0; COLUMN_COUNT];
        let mut b = [0.0; COLUMN_COUNT];
        a[0] = 1.0;
        a[16] = 10.0;
        b[0] = 3.0;
        b[16] = 30.0;
        recording.push(Sample(a));
        recording.push(Sample(b));
        assert_eq!(recording.value_at(16, 2.0), Some(20.0));
        assert_eq!(recording.value_at(16, 1.0), Some(10.0));
        assert_eq!(recording.value_at(16, 0.5), None);
        assert_eq!(recording.value_at(16, 3.5), None);
    }
}
