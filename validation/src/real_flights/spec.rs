//! The suite's inputs: `real-flights/flights.json`, the eight rockets' figures as RocketPy's
//! notebooks give them (positions aft of the nose tip), read as they are.

use std::path::{Path, PathBuf};

use hpr_api::{HprError, Result};
use serde::Deserialize;
use serde_json::Value;

/// The whole file.
#[derive(Debug, Clone, Deserialize)]
pub struct Suite {
    /// What the file is.
    pub about: String,
    /// Assumptions every rocket shares.
    pub common_assumptions: Vec<String>,
    /// The rockets, in the report's order.
    pub rockets: Vec<RocketSpec>,
}

/// A nose cone.
#[derive(Debug, Clone, Deserialize)]
pub struct NoseSpec {
    /// `tangent` (a tangent ogive) or `von_karman`.
    pub kind: String,
    /// Its length, m.
    pub length_m: f64,
}

/// A conical transition (a boattail or a step down).
#[derive(Debug, Clone, Deserialize)]
pub struct TransitionSpec {
    /// Its forward end aft of the nose tip, m.
    pub top_m: f64,
    /// Its length, m.
    pub length_m: f64,
    /// Forward radius, m.
    pub top_radius_m: f64,
    /// Aft radius, m.
    pub bottom_radius_m: f64,
}

/// A trapezoidal fin set.
#[derive(Debug, Clone, Deserialize)]
pub struct FinSpec {
    /// How many fins.
    pub count: u32,
    /// Root chord, m.
    pub root_chord_m: f64,
    /// Tip chord, m.
    pub tip_chord_m: f64,
    /// Span, m.
    pub span_m: f64,
    /// The tip's leading edge aft of the root's, m.
    pub sweep_m: f64,
    /// The root's leading edge aft of the nose tip, m.
    pub leading_edge_m: f64,
    /// Thickness, m, when the rocket gives its own (else the suite's 4 mm).
    #[serde(default)]
    pub thickness_m: Option<f64>,
    /// `airfoil` when the notebook gives an airfoil (else rounded edges).
    #[serde(default)]
    pub cross_section: Option<String>,
    /// The airfoil's lift coefficient against angle of attack in degrees, when given.
    #[serde(default)]
    pub airfoil_cl_deg: Option<Vec<[f64; 2]>>,
}

/// The structure's mass properties without the motor.
#[derive(Debug, Clone, Deserialize)]
pub struct StructureSpec {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Centre of mass aft of the nose tip, m.
    pub cg_m: f64,
    /// Transverse inertia about the centre of mass, kg·m².
    pub inertia_transverse_kg_m2: f64,
    /// Axial inertia, kg·m².
    pub inertia_axial_kg_m2: f64,
}

/// One drag curve: a file under RocketPy's data folder, rows, or a constant.
#[derive(Debug, Clone, Deserialize)]
pub struct CurveSpec {
    /// A two-column `mach,cd` file under RocketPy's data folder.
    #[serde(default)]
    pub file: Option<String>,
    /// Rows of `[mach, cd]`.
    #[serde(default)]
    pub points: Option<Vec<[f64; 2]>>,
    /// One C_D at every Mach number.
    #[serde(default)]
    pub constant: Option<f64>,
}

/// The team's drag.
#[derive(Debug, Clone, Deserialize)]
pub struct DragSpec {
    /// Motor off.
    pub power_off: CurveSpec,
    /// Motor burning, when it differs.
    pub power_on: Option<CurveSpec>,
    /// `[mach, cd]`: the notebook scales both curves so the power-off one passes through it.
    #[serde(default)]
    pub scale_to_cd_at_mach: Option<[f64; 2]>,
    /// The power-on curve is the power-off one times this.
    #[serde(default)]
    pub power_on_factor: Option<f64>,
    /// Where the curve came from.
    pub source: String,
}

/// Site, rail and time.
#[derive(Debug, Clone, Deserialize)]
pub struct LaunchSpec {
    /// Degrees north.
    pub latitude_deg: f64,
    /// Degrees east.
    pub longitude_deg: f64,
    /// The pad above sea level, m.
    pub elevation_m: f64,
    /// The launch time, UTC.
    pub date_utc: String,
    /// Rail length, m.
    pub rail_length_m: f64,
    /// Rail angle above the horizon, degrees.
    pub inclination_deg: f64,
    /// Rail heading, degrees clockwise from north.
    pub heading_deg: f64,
}

/// The measured apogee.
#[derive(Debug, Clone, Deserialize)]
pub struct MeasuredSpec {
    /// Above the pad, m.
    pub apogee_agl_m: f64,
    /// Where the number comes from.
    pub source: String,
    /// `barometric` (an altimeter's pressure turned into height with the standard
    /// atmosphere, compared with hpr's apogee as such an altimeter would read it) or
    /// `geometric` (a satellite's or a surveyed height, compared with hpr's as it is).
    pub kind: String,
    /// The instrument that measured it, and why the suite takes it to be of that kind.
    pub instrument: String,
}

impl MeasuredSpec {
    /// True for an altimeter's reading ([`Self::kind`] `barometric`); an unknown kind is refused.
    pub fn barometric(&self) -> Result<bool> {
        match self.kind.as_str() {
            "barometric" => Ok(true),
            "geometric" => Ok(false),
            other => Err(HprError::invalid(format!(
                "a measured apogee's kind is `barometric` or `geometric`, got `{other}`"
            ))),
        }
    }
}

/// A flight log: a CSV file with a time and an altitude column.
#[derive(Debug, Clone, Deserialize)]
pub struct LogSpec {
    /// The file under RocketPy's data folder.
    pub file: String,
    /// The time column's header, s.
    pub time_column: String,
    /// The altitude-above-the-pad column's header.
    pub altitude_column: String,
    /// `m` or `ft`.
    pub altitude_unit: String,
    /// What the log is.
    pub what: String,
    /// Its vertical speed column, m/s, when it has one.
    #[serde(default)]
    pub vertical_speed_column: Option<String>,
    /// A satellite (GNSS) altitude recorded beside the barometric one, when there is one.
    #[serde(default)]
    pub satellite: Option<SatelliteSpec>,
    /// The columns the coast's drag is measured from, when the log has an accelerometer.
    #[serde(default)]
    pub coast: Option<CoastSpec>,
    /// The log's accelerometer, integrated from the pad for the boost's top speed, when it has one.
    #[serde(default)]
    pub accelerometer: Option<AccelerometerSpec>,
}

/// An accelerometer's column, read from the pad through the boost.
#[derive(Debug, Clone, Deserialize)]
pub struct AccelerometerSpec {
    /// Its time column's header, s (a Raven export times its accelerometer apart).
    pub time_column: String,
    /// The acceleration column's header.
    pub column: String,
    /// `g` (standard gravities) or `m/s2`.
    pub unit: String,
    /// `axial` (along the rocket: its integral is the speed along the axis) or `vertical` (a
    /// flight computer's vertical acceleration: its integral is the vertical speed).
    pub axis: String,
    /// What it is.
    pub what: String,
}

/// A satellite altitude above sea level against time.
#[derive(Debug, Clone, Deserialize)]
pub struct SatelliteSpec {
    /// The file under RocketPy's data folder.
    pub file: String,
    /// The time column's header, s.
    pub time_column: String,
    /// The altitude column's header.
    pub altitude_column: String,
    /// Which column of that header (1 for the first).
    pub occurrence: usize,
    /// `m` or `ft`.
    pub altitude_unit: String,
    /// What it is.
    pub what: String,
}

/// A log's accelerometer, speed and static pressure, read on the coast.
#[derive(Debug, Clone, Deserialize)]
pub struct CoastSpec {
    /// The acceleration column, m/s²: along the rocket's axis less the accelerometer's reading
    /// on the pad, or (with `axis` `vertical`) a flight computer's vertical acceleration.
    pub acceleration_column: String,
    /// `axial` (the default) or `vertical`.
    #[serde(default)]
    pub axis: Option<String>,
    /// The vertical speed column, m/s; without one, the speed from the altitude (a local fit).
    #[serde(default)]
    pub speed_column: Option<String>,
    /// Static pressure, Pa; without one, the day's air's pressure at the log's height.
    #[serde(default)]
    pub pressure_column: Option<String>,
    /// What the columns are.
    pub what: String,
}

/// The motor hpr's own flights fly in place of the notebook's.
#[derive(Debug, Clone, Deserialize)]
pub struct FlownMotorSpec {
    /// Keys of [`RocketSpec::rocketpy_motor`] replaced (a `null` removes one).
    pub replace: serde_json::Map<String, Value>,
    /// Why, with the figures that say so.
    pub why: String,
}

impl RocketSpec {
    /// The motor definition hpr flies: the notebook's, or with `notebook` false its
    /// [`FlownMotorSpec`] replacements applied.
    pub fn motor_definition(&self, notebook: bool) -> Value {
        let mut definition = self.rocketpy_motor.clone();
        if let (false, Some(flown), Some(object)) = (notebook, &self.flown_motor, definition.as_object_mut()) {
            for (key, value) in &flown.replace {
                if value.is_null() {
                    object.remove(key);
                } else {
                    object.insert(key.clone(), value.clone());
                }
            }
        }
        definition
    }
}

/// One rocket.
#[derive(Debug, Clone, Deserialize)]
pub struct RocketSpec {
    /// Its name.
    pub name: String,
    /// Its design file's stem in `real-flights/`.
    pub file: String,
    /// Who flew it.
    pub team: String,
    /// Where and when.
    pub event: String,
    /// RocketPy's notebook it comes from.
    pub notebook: String,
    /// The reference radius, m.
    pub radius_m: f64,
    /// Nose tip to aft end, m.
    pub length_m: f64,
    /// The nose.
    pub nose: NoseSpec,
    /// Transitions, forward first.
    pub transitions: Vec<TransitionSpec>,
    /// The fins.
    pub fins: FinSpec,
    /// The rail buttons' positions, m.
    pub rail_buttons_m: [f64; 2],
    /// Their angle round the body, degrees.
    pub rail_button_angle_deg: f64,
    /// The structure without its motor.
    pub structure: StructureSpec,
    /// The motor's coordinate origin aft of the nose tip, m.
    pub motor_origin_m: f64,
    /// The motor's casing diameter, m.
    pub motor_diameter_m: f64,
    /// RocketPy's motor as the notebook makes it.
    pub rocketpy_motor: Value,
    /// Where the notebook's motor is not the one the log shows flew: what hpr's own flights
    /// change in it, and why (RocketPy's flights and the same-inputs comparison keep the
    /// notebook's).
    #[serde(default)]
    pub flown_motor: Option<FlownMotorSpec>,
    /// The team's drag.
    pub drag: DragSpec,
    /// Site and rail.
    pub launch: LaunchSpec,
    /// The apogee the team measured.
    pub measured: MeasuredSpec,
    /// The flight log, when there is one.
    pub log: Option<LogSpec>,
    /// What the notebook does not say and the suite chose.
    pub assumptions: Vec<String>,
}

/// `validation/real-flights/`.
pub fn suite_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("real-flights")
}

/// RocketPy's data folder: `../shared/data/rocketpy/data` beside the repository, or
/// `$HPR_SHARED_DATA/rocketpy/data`.
pub fn rocketpy_data_dir() -> PathBuf {
    let root = std::env::var_os("HPR_SHARED_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/data"));
    root.join("rocketpy/data")
}

/// Reads a file as text, naming it in the error.
pub fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|error| HprError::io(path, &error))
}

impl Suite {
    /// Reads `real-flights/flights.json`.
    pub fn load() -> Result<Self> {
        let path = suite_dir().join("flights.json");
        let text = read_text(&path)?;
        serde_json::from_str(&text).map_err(|error| HprError::Parse {
            file: path.display().to_string(),
            line: error.line(),
            message: error.to_string(),
        })
    }
}
