//! What a flight tells: the summary of its metrics, its landing and its envelope flags, all
//! measured on the recording and the events (see the book's Flight metrics).

use std::borrow::Cow;

use serde::{Deserialize, Serialize};

use super::json_read::f64_or_nan;

use super::events::{Event, EventKind};
use super::recording::{column_at, Recording, Sample};

/// Where and how the rocket came down.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Landing {
    /// When the centre of mass reached the pad's height, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub time_s: f64,
    /// Geodetic latitude there, degrees north.
    #[serde(deserialize_with = "f64_or_nan")]
    pub latitude_deg: f64,
    /// Longitude there, degrees east.
    #[serde(deserialize_with = "f64_or_nan")]
    pub longitude_deg: f64,
    /// East of the pad, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub east_m: f64,
    /// North of the pad, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub north_m: f64,
    /// Horizontal distance from the pad, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub distance_m: f64,
    /// Speed over the ground at the ground hit, m/s (descent and drift together).
    #[serde(deserialize_with = "f64_or_nan")]
    pub ground_hit_speed_m_s: f64,
    /// Vertical speed down at the ground hit, m/s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub descent_rate_m_s: f64,
    /// Which separated body landed (`None`: the rocket did not come apart).
    pub body: Option<String>,
}

impl Landing {
    /// No landing (a flight stopped in the air, at a separation).
    pub(crate) fn unreached() -> Self {
        let nan = f64::NAN;
        Self {
            time_s: nan,
            latitude_deg: nan,
            longitude_deg: nan,
            east_m: nan,
            north_m: nan,
            distance_m: nan,
            ground_hit_speed_m_s: nan,
            descent_rate_m_s: nan,
            body: None,
        }
    }
}

/// Every metric of a flight.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Highest height of the centre of mass above the pad, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub apogee_m: f64,
    /// When it was reached, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub apogee_time_s: f64,
    /// Apogee above sea level, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub apogee_altitude_m: f64,
    /// Apogee east of the pad, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub apogee_east_m: f64,
    /// Apogee north of the pad, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub apogee_north_m: f64,
    /// Highest speed over the ground, m/s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub max_speed_m_s: f64,
    /// When, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub max_speed_time_s: f64,
    /// Highest Mach number.
    #[serde(deserialize_with = "f64_or_nan")]
    pub max_mach: f64,
    /// Largest acceleration over the ground (gravity included), m/s².
    #[serde(deserialize_with = "f64_or_nan")]
    pub max_acceleration_m_s2: f64,
    /// Largest acceleration while a motor burns, m/s².
    #[serde(deserialize_with = "f64_or_nan")]
    pub max_acceleration_power_on_m_s2: f64,
    /// Largest dynamic pressure, Pa.
    #[serde(deserialize_with = "f64_or_nan")]
    pub max_dynamic_pressure_pa: f64,
    /// When the rail guide cleared the rail, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub rail_exit_time_s: f64,
    /// Speed then, m/s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub rail_exit_speed_m_s: f64,
    /// When the last motor burnt out, s (NaN if the flight ended first).
    #[serde(deserialize_with = "f64_or_nan")]
    pub burnout_time_s: f64,
    /// Height above the pad at burnout, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub burnout_height_m: f64,
    /// Speed at burnout, m/s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub burnout_speed_m_s: f64,
    /// Static margin as the rocket leaves the rail, calibres.
    #[serde(deserialize_with = "f64_or_nan")]
    pub static_margin_off_rail_cal: f64,
    /// Least static margin while a motor burns, calibres.
    #[serde(deserialize_with = "f64_or_nan")]
    pub min_static_margin_under_power_cal: f64,
    /// From ignition to the ground hit, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub flight_time_s: f64,
    /// The landing.
    pub landing: Landing,
}

/// A place where the flight went past what hpr's models are trusted for, or was unstable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnvelopeFlag {
    /// `beyond_validated_range`, `unstable_under_power` or `unstable_without_margin`.
    pub flag: Cow<'static, str>,
    /// The value that raised it: a Mach number, an angle of attack (rad), a margin (calibres)
    /// or a pitching-moment slope (per rad).
    #[serde(deserialize_with = "f64_or_nan")]
    pub value: f64,
    /// When it was at its worst, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub time_s: f64,
    /// The height above the pad then, m.
    #[serde(deserialize_with = "f64_or_nan")]
    pub height_above_ground_m: f64,
    /// What it means.
    pub message: String,
}

/// The first event of `kind`.
pub fn first_event(events: &[Event], kind: EventKind) -> Option<&Event> {
    events.iter().find(|e| e.kind == kind)
}

// The columns the metrics read, by index (see `recording::column_at`).
pub(super) const TIME_S: usize = column_at("time_s");
const POSITION_EAST_M: usize = column_at("position_east_m");
const POSITION_NORTH_M: usize = column_at("position_north_m");
const HEIGHT_M: usize = column_at("height_above_ground_m");
const ALTITUDE_M: usize = column_at("altitude_m");
pub(super) const SPEED_M_S: usize = column_at("speed_m_s");
pub(super) const MACH: usize = column_at("mach");
const ALPHA_RAD: usize = column_at("angle_of_attack_rad");
pub(super) const DYNAMIC_PRESSURE_PA: usize = column_at("dynamic_pressure_pa");
const THRUST_N: usize = column_at("thrust_n");
const STATIC_MARGIN_CAL: usize = column_at("static_margin_cal");
pub(super) const ACCELERATION_M_S2: usize = column_at("acceleration_m_s2");

fn value(sample: &Sample, index: usize) -> f64 {
    sample.0[index]
}

/// The row where `name` is largest among rows that `keep`, with its value.
fn max_row(recording: &Recording, index: usize, keep: impl Fn(&Sample) -> bool) -> Option<(&Sample, f64)> {
    recording.rows().iter().filter(|row| keep(row) && row.0[index].is_finite()).map(|row| (row, row.0[index])).fold(
        None,
        |best: Option<(&Sample, f64)>, (row, v)| match best {
            Some((_, b)) if b >= v => best,
            _ => Some((row, v)),
        },
    )
}

/// The summary's extremes over the flight's points, gathered a point at a time (see
/// `extremes::FlightExtremes`, which chooses the points).
#[derive(Debug, Clone, Copy)]
pub struct RowExtremes {
    /// The largest speed and its row's time.
    max_speed: Option<(f64, f64)>,
    /// The largest Mach number and its row's time.
    max_mach: Option<(f64, f64)>,
    max_acceleration: Option<f64>,
    max_acceleration_power_on: Option<f64>,
    max_dynamic_pressure: Option<f64>,
    min_margin_under_power: f64,
}

impl Default for RowExtremes {
    fn default() -> Self {
        Self {
            max_speed: None,
            max_mach: None,
            max_acceleration: None,
            max_acceleration_power_on: None,
            max_dynamic_pressure: None,
            min_margin_under_power: f64::INFINITY,
        }
    }
}

/// `best` raised to `value` when `value` is finite and above it (the first of equal maxima
/// stays).
fn raise(best: &mut Option<f64>, value: f64) -> bool {
    let higher = value.is_finite() && best.is_none_or(|b| b < value);
    if higher {
        *best = Some(value);
    }
    higher
}

impl RowExtremes {
    /// The largest value so far of column `index`, if it is one the summary gives.
    pub fn best(&self, index: usize) -> Option<f64> {
        match index {
            SPEED_M_S => self.max_speed.map(|(_, v)| v),
            MACH => self.max_mach.map(|(_, v)| v),
            ACCELERATION_M_S2 => self.max_acceleration,
            DYNAMIC_PRESSURE_PA => self.max_dynamic_pressure,
            _ => None,
        }
    }

    /// These extremes joined by `later`'s, gathered over a later part of the same flight (a
    /// body's own flight after the stack's): the first of equal maxima stays.
    pub fn join(&mut self, later: &RowExtremes) {
        for (best, value) in [(&mut self.max_speed, later.max_speed), (&mut self.max_mach, later.max_mach)] {
            if let Some((time_s, value)) = value {
                let mut best_value = best.map(|(_, v)| v);
                if raise(&mut best_value, value) {
                    *best = Some((time_s, value));
                }
            }
        }
        for (best, value) in [
            (&mut self.max_acceleration, later.max_acceleration),
            (&mut self.max_acceleration_power_on, later.max_acceleration_power_on),
            (&mut self.max_dynamic_pressure, later.max_dynamic_pressure),
        ] {
            if let Some(value) = value {
                raise(best, value);
            }
        }
        self.min_margin_under_power = self.min_margin_under_power.min(later.min_margin_under_power);
    }

    /// The largest Mach number and when, s (NaN for both before any row).
    pub fn max_mach_and_time_s(&self) -> (f64, f64) {
        self.max_mach.map_or((f64::NAN, f64::NAN), |(t, v)| (v, t))
    }

    /// Takes in the next row; `under_power` when its time is at or before the burnout's.
    pub fn add(&mut self, row: &Sample, under_power: bool) {
        let speed = value(row, SPEED_M_S);
        let mut best_speed = self.max_speed.map(|(_, v)| v);
        if raise(&mut best_speed, speed) {
            self.max_speed = Some((value(row, TIME_S), speed));
        }
        let mach = value(row, MACH);
        let mut best_mach = self.max_mach.map(|(_, v)| v);
        if raise(&mut best_mach, mach) {
            self.max_mach = Some((value(row, TIME_S), mach));
        }
        let acceleration = value(row, ACCELERATION_M_S2);
        raise(&mut self.max_acceleration, acceleration);
        if value(row, THRUST_N) > 0.0 {
            raise(&mut self.max_acceleration_power_on, acceleration);
        }
        raise(&mut self.max_dynamic_pressure, value(row, DYNAMIC_PRESSURE_PA));
        let margin = value(row, STATIC_MARGIN_CAL);
        if under_power && margin.is_finite() {
            self.min_margin_under_power = self.min_margin_under_power.min(margin);
        }
    }
}

/// The summary from the flight's extremes, the events and the landing.
pub fn summary_of(extremes: &RowExtremes, events: &[Event], landing: Landing) -> Summary {
    let nan = f64::NAN;
    let apogee = first_event(events, EventKind::Apogee).map(|e| e.sample);
    let rail_exit = first_event(events, EventKind::RailExit).map(|e| e.sample);
    let burnout = first_event(events, EventKind::Burnout).map(|e| e.sample);
    let get = |sample: Option<Sample>, index: usize| sample.map_or(nan, |s| value(&s, index));
    let min_margin = extremes.min_margin_under_power;
    Summary {
        apogee_m: get(apogee, HEIGHT_M),
        apogee_time_s: get(apogee, TIME_S),
        apogee_altitude_m: get(apogee, ALTITUDE_M),
        apogee_east_m: get(apogee, POSITION_EAST_M),
        apogee_north_m: get(apogee, POSITION_NORTH_M),
        max_speed_m_s: extremes.max_speed.map_or(nan, |(_, v)| v),
        max_speed_time_s: extremes.max_speed.map_or(nan, |(t, _)| t),
        max_mach: extremes.max_mach.map_or(nan, |(_, v)| v),
        max_acceleration_m_s2: extremes.max_acceleration.unwrap_or(nan),
        max_acceleration_power_on_m_s2: extremes.max_acceleration_power_on.unwrap_or(nan),
        max_dynamic_pressure_pa: extremes.max_dynamic_pressure.unwrap_or(nan),
        rail_exit_time_s: get(rail_exit, TIME_S),
        rail_exit_speed_m_s: get(rail_exit, SPEED_M_S),
        burnout_time_s: get(burnout, TIME_S),
        burnout_height_m: get(burnout, HEIGHT_M),
        burnout_speed_m_s: get(burnout, SPEED_M_S),
        static_margin_off_rail_cal: get(rail_exit, STATIC_MARGIN_CAL),
        min_static_margin_under_power_cal: if min_margin.is_finite() { min_margin } else { nan },
        flight_time_s: landing.time_s,
        landing,
    }
}

/// The lowest airspeed at which the angle of attack is held to the model's range: below it the
/// air's forces are too weak to matter (the rocket turning over at apogee is not a fault).
pub const ALPHA_WATCH_MIN_MACH: f64 = 0.1;

/// The envelope flags: the highest Mach number past the airframe's trusted bound, the largest
/// angle of attack past its bound between the rail and apogee above Mach 0.1, and a negative
/// static margin while a motor burns. (`unstable_without_margin` is raised by the flight
/// itself, which sees the pitching-moment slope.)
pub fn envelope_flags(
    recording: &Recording,
    events: &[Event],
    mach_limit: f64,
    alpha_limit_rad: f64,
) -> Vec<EnvelopeFlag> {
    let mut flags = Vec::new();
    let at = |row: &Sample| (row.0[0], value(row, HEIGHT_M));
    if let Some((row, mach)) = max_row(recording, MACH, |_| true) {
        if mach > mach_limit {
            let (time_s, height) = at(row);
            flags.push(EnvelopeFlag {
                flag: Cow::Borrowed("beyond_validated_range"),
                value: mach,
                time_s,
                height_above_ground_m: height,
                message: format!("the flight reaches Mach {mach:.2}, past Mach {mach_limit:.2}, the highest the rocket's aerodynamics are checked to"),
            });
        }
    }
    let rail_exit_s = first_event(events, EventKind::RailExit).map_or(f64::INFINITY, |e| e.time_s);
    let apogee_s = first_event(events, EventKind::Apogee).map_or(f64::INFINITY, |e| e.time_s);
    let first_open_s = first_event(events, EventKind::Deployment).map_or(f64::INFINITY, |e| e.time_s);
    let watched = |row: &Sample| {
        row.0[0] >= rail_exit_s && row.0[0] <= apogee_s.min(first_open_s) && value(row, MACH) >= ALPHA_WATCH_MIN_MACH
    };
    if let Some((row, alpha)) = max_row(recording, ALPHA_RAD, watched) {
        if alpha > alpha_limit_rad {
            let (time_s, height) = at(row);
            flags.push(EnvelopeFlag {
                flag: Cow::Borrowed("beyond_validated_range"),
                value: alpha,
                time_s,
                height_above_ground_m: height,
                message: format!(
                    "the angle of attack reaches {:.1}°, past {:.1}°, where the linear normal-force model stops being trusted",
                    alpha.to_degrees(),
                    alpha_limit_rad.to_degrees()
                ),
            });
        }
    }
    let burnout_s = first_event(events, EventKind::Burnout).map_or(f64::INFINITY, |e| e.time_s);
    let under_power = |row: &Sample| row.0[0] <= burnout_s && value(row, THRUST_N) > 0.0;
    let unstable = |row: &Sample| under_power(row) && value(row, STATIC_MARGIN_CAL) < 0.0;
    // The least margin is the largest of its negatives.
    let worst =
        recording.rows().iter().filter(|row| unstable(row)).fold(None, |best: Option<&Sample>, row| match best {
            Some(b) if value(b, STATIC_MARGIN_CAL) <= value(row, STATIC_MARGIN_CAL) => best,
            _ => Some(row),
        });
    if let Some(row) = worst {
        let negative = value(row, STATIC_MARGIN_CAL);
        let (time_s, height) = at(row);
        flags.push(EnvelopeFlag {
            flag: Cow::Borrowed("unstable_under_power"),
            value: negative,
            time_s,
            height_above_ground_m: height,
            message: format!("the static margin falls to {negative:.2} calibres while the motor burns: the centre of pressure is ahead of the centre of mass"),
        });
    }
    flags
}
