//! A flight's outcomes as a run's columns hold them, read straight off its summary.
//!
//! The run names its outcome columns once, from the nominal flight's summary as JSON (every
//! number of it, the landing's prefixed `landing_`, in JSON's order); a dispersed flight's
//! values are then taken from its summary's fields by position, not through JSON again (that
//! was a twentieth of a dispersed flight). A test holds the two ways to the same bits.

use crate::flight::Summary;

/// The names of a summary's numbers, in the order [`summary_numbers`] gives them.
pub const SUMMARY_NAMES: [&str; 28] = [
    "apogee_m",
    "apogee_time_s",
    "apogee_altitude_m",
    "apogee_east_m",
    "apogee_north_m",
    "max_speed_m_s",
    "max_speed_time_s",
    "max_mach",
    "max_acceleration_m_s2",
    "max_acceleration_power_on_m_s2",
    "max_dynamic_pressure_pa",
    "rail_exit_time_s",
    "rail_exit_speed_m_s",
    "burnout_time_s",
    "burnout_height_m",
    "burnout_speed_m_s",
    "static_margin_off_rail_cal",
    "min_static_margin_under_power_cal",
    "flight_time_s",
    "landing_time_s",
    "landing_latitude_deg",
    "landing_longitude_deg",
    "landing_east_m",
    "landing_north_m",
    "landing_distance_m",
    "landing_ground_hit_speed_m_s",
    "landing_descent_rate_m_s",
    "landing_body",
];

/// Every number of a summary, named by [`SUMMARY_NAMES`], as JSON gives them: a value that is
/// not finite is NaN (JSON's null), and the landing's `body`, a name, is NaN too.
pub fn summary_numbers(summary: &Summary) -> [f64; 28] {
    let s = summary;
    let l = &summary.landing;
    [
        s.apogee_m,
        s.apogee_time_s,
        s.apogee_altitude_m,
        s.apogee_east_m,
        s.apogee_north_m,
        s.max_speed_m_s,
        s.max_speed_time_s,
        s.max_mach,
        s.max_acceleration_m_s2,
        s.max_acceleration_power_on_m_s2,
        s.max_dynamic_pressure_pa,
        s.rail_exit_time_s,
        s.rail_exit_speed_m_s,
        s.burnout_time_s,
        s.burnout_height_m,
        s.burnout_speed_m_s,
        s.static_margin_off_rail_cal,
        s.min_static_margin_under_power_cal,
        s.flight_time_s,
        l.time_s,
        l.latitude_deg,
        l.longitude_deg,
        l.east_m,
        l.north_m,
        l.distance_m,
        l.ground_hit_speed_m_s,
        l.descent_rate_m_s,
        f64::NAN,
    ]
    .map(|value| if value.is_finite() { value } else { f64::NAN })
}

/// The landing numbers a staged run keeps of each body, in columns `{body}.{field}` (the
/// body's name, a dot, the field's name among [`SUMMARY_NAMES`]).
pub const BODY_LANDING_FIELDS: [&str; 5] =
    ["landing_latitude_deg", "landing_longitude_deg", "landing_east_m", "landing_north_m", "landing_distance_m"];

/// The body landing columns of `bodies`, body by body.
pub fn body_landing_columns(bodies: &[&str]) -> Vec<String> {
    bodies.iter().flat_map(|body| BODY_LANDING_FIELDS.iter().map(move |field| format!("{body}.{field}"))).collect()
}

/// A body landing column's body and field (split at its last dot: a field has none).
pub fn split_body_landing_column(column: &str) -> Option<(&str, &str)> {
    let (body, field) = column.rsplit_once('.')?;
    BODY_LANDING_FIELDS.contains(&field).then_some((body, field))
}

/// Where a run's outcome column's value comes from.
#[derive(Debug, Clone)]
enum Slot {
    /// The flight's own summary's number at this index of [`SUMMARY_NAMES`].
    Own(usize),
    /// The number at this index of the summary of the body of this name.
    Body(String, usize),
    /// Nowhere: NaN.
    Missing,
}

/// Where each of a run's outcome columns is among [`SUMMARY_NAMES`] (`Missing`: not there, NaN),
/// a body landing column's in that body's summary.
#[derive(Debug, Clone)]
pub struct OutcomeSlots(Vec<Slot>);

impl OutcomeSlots {
    /// The slots of `columns`.
    pub fn new(columns: &[String]) -> Self {
        let index = |name: &str| SUMMARY_NAMES.iter().position(|n| *n == name);
        Self(
            columns
                .iter()
                .map(|column| match (index(column), split_body_landing_column(column)) {
                    (Some(i), _) => Slot::Own(i),
                    (None, Some((body, field))) => index(field).map_or(Slot::Missing, |i| Slot::Body(body.into(), i)),
                    (None, None) => Slot::Missing,
                })
                .collect(),
        )
    }

    /// How many columns.
    pub fn count(&self) -> usize {
        self.0.len()
    }

    /// The values of a flight whose bodies' summaries are `summaries`, its own first (as
    /// [`crate::flight::fly_body_summaries`] gives them), in the columns' order; a body the
    /// flight has not (by its landing's name) gives NaN.
    pub fn values_of(&self, summaries: &[Summary]) -> Vec<f64> {
        let numbers: Vec<[f64; 28]> = summaries.iter().map(summary_numbers).collect();
        let of_body = |body: &str, i: usize| {
            summaries.iter().position(|s| s.landing.body.as_deref() == Some(body)).map_or(f64::NAN, |k| numbers[k][i])
        };
        self.0
            .iter()
            .map(|slot| match slot {
                Slot::Own(i) => numbers.first().map_or(f64::NAN, |own| own[*i]),
                Slot::Body(body, i) => of_body(body, *i),
                Slot::Missing => f64::NAN,
            })
            .collect()
    }
}
