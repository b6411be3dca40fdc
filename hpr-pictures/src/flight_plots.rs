//! A flight's plots, one figure per kind ([`FlightPlot`]): altitude and speed against time, the
//! trajectory in plan and elevation, the static margin, angle of attack and Mach number against
//! time, and the axial drag coefficient against Mach number as flown. The events are marked on
//! every plot against time.
//!
//! Each plot draws every body a flight follows ([`tracks`]): the whole rocket for a flight of one
//! stage, and for a staged flight each body's own line (the stack's top and each stage that
//! dropped away, every one from the pad, so their lines part at its separation).

use hpr_api::{HprError, Result};
use hpr_engine::flight::{column_index, Event, Flight, Recording};

use crate::chart::{figure, Marker, Panel, Series};

/// The kinds of flight plot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FlightPlot {
    /// Height above the pad and speed against time, the events marked.
    AltitudeSpeed,
    /// The path seen from above (east, north) and from the south and the east (up).
    Trajectory,
    /// Static margin, angle of attack and Mach number against time, the events marked.
    Stability,
    /// The axial drag coefficient against Mach number, on the way up, burning and coasting.
    Drag,
}

impl FlightPlot {
    /// Every kind, in the order `hpr sim --plot` writes them.
    pub const ALL: [FlightPlot; 4] = [Self::AltitudeSpeed, Self::Trajectory, Self::Stability, Self::Drag];

    /// The kind's name, which is also its file's stem (`altitude_speed.svg`).
    pub fn name(self) -> &'static str {
        match self {
            Self::AltitudeSpeed => "altitude_speed",
            Self::Trajectory => "trajectory",
            Self::Stability => "stability",
            Self::Drag => "drag",
        }
    }
}

impl std::str::FromStr for FlightPlot {
    type Err = HprError;

    fn from_str(text: &str) -> Result<Self> {
        let wanted = hpr_engine::rocket::normalise_choice(text);
        Self::ALL.into_iter().find(|kind| kind.name() == wanted).ok_or_else(|| {
            let names: Vec<&str> = Self::ALL.iter().map(|kind| kind.name()).collect();
            HprError::invalid(format!("a flight plot is one of {}, got `{text}`", names.join(", ")))
        })
    }
}

/// One body's path through a flight: its name and its recording.
#[derive(Debug, Clone, Copy)]
pub struct Track<'a> {
    /// The body's name (`rocket` for a flight that doesn't come apart).
    pub body: &'a str,
    /// Its rows.
    pub recording: &'a Recording,
}

/// The bodies a flight follows, each with its recording: the whole rocket for a flight of one
/// stage, each of [`Flight::bodies`] for a staged one.
pub fn tracks(flight: &Flight) -> Vec<Track<'_>> {
    if flight.bodies().is_empty() {
        return vec![Track { body: "rocket", recording: flight.recording() }];
    }
    flight.bodies().iter().map(|body| Track { body: &body.name, recording: &body.recording }).collect()
}

/// The SVG of one kind of plot of `flight`.
pub fn plot_flight(flight: &Flight, kind: FlightPlot) -> Result<String> {
    plot_tracks(&tracks(flight), flight.events(), kind)
}

/// The SVG of one kind of plot of the bodies `tracks`, with `events` marked.
pub fn plot_tracks(tracks: &[Track<'_>], events: &[Event], kind: FlightPlot) -> Result<String> {
    let markers = event_markers(events);
    let time = "time, s";
    let against_time = |title: &str, label: &str, columns: &[(&str, &str)], scale: f64| -> Result<Panel> {
        let mut series = Vec::new();
        for track in tracks {
            for (column, name) in columns {
                let y = values(track.recording, column)?.into_iter().map(|v| v * scale).collect();
                series.push(Series::new(series_label(tracks, track, name), values(track.recording, "time_s")?, y));
            }
        }
        Ok(Panel::new(title, time, label, series).with_markers(markers.clone()))
    };
    let panels = match kind {
        FlightPlot::AltitudeSpeed => vec![
            against_time("Height above the pad", "height, m", &[("height_above_ground_m", "height")], 1.0)?,
            against_time(
                "Speed",
                "speed, m/s",
                &[("speed_m_s", "over the ground"), ("airspeed_m_s", "through the air")],
                1.0,
            )?,
        ],
        FlightPlot::Trajectory => vec![
            path_panel(
                tracks,
                "Plan, seen from above",
                "east of the pad, m",
                "north of the pad, m",
                ("position_east_m", "position_north_m"),
            )?,
            path_panel(
                tracks,
                "Elevation, seen from the south",
                "east of the pad, m",
                "up, m",
                ("position_east_m", "height_above_ground_m"),
            )?,
            path_panel(
                tracks,
                "Elevation, seen from the east",
                "north of the pad, m",
                "up, m",
                ("position_north_m", "height_above_ground_m"),
            )?,
        ],
        FlightPlot::Stability => vec![
            against_time("Static margin", "margin, calibres", &[("static_margin_cal", "static margin")], 1.0)?,
            against_time(
                "Angle of attack",
                "angle of attack, deg",
                &[("angle_of_attack_rad", "angle of attack")],
                180.0 / std::f64::consts::PI,
            )?,
            against_time("Mach number", "Mach", &[("mach", "Mach")], 1.0)?,
        ],
        FlightPlot::Drag => vec![drag_panel(tracks, events)?],
    };
    figure(&panels)
}

/// A body's line's label: the series' name, with the body's when there are several.
fn series_label(tracks: &[Track<'_>], track: &Track<'_>, name: &str) -> String {
    if tracks.len() > 1 {
        format!("{}: {name}", track.body)
    } else {
        name.to_owned()
    }
}

/// A column of a recording by name.
fn values(recording: &Recording, column: &str) -> Result<Vec<f64>> {
    let index = column_index(column)
        .ok_or_else(|| HprError::NotFound(format!("a flight's recording has no column `{column}`")))?;
    Ok(recording.column_values(index))
}

/// One marker per event at its time, named by its kind (and its parachute or motor).
fn event_markers(events: &[Event]) -> Vec<Marker> {
    events
        .iter()
        .map(|event| Marker {
            label: match event.index {
                Some(index) => format!("{} {index}", event.kind.name()),
                None => event.kind.name().to_owned(),
            },
            x: event.time_s,
        })
        .collect()
}

/// Each body's path as one column against another.
fn path_panel(tracks: &[Track<'_>], title: &str, x_label: &str, y_label: &str, columns: (&str, &str)) -> Result<Panel> {
    let series = tracks
        .iter()
        .map(|track| {
            Ok(Series::new(track.body, values(track.recording, columns.0)?, values(track.recording, columns.1)?))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Panel::new(title, x_label, y_label, series))
}

/// The axial drag coefficient against Mach number from launch to apogee (under canopy it is the
/// body's alone, and means little), the burning rows apart from the coasting ones.
fn drag_panel(tracks: &[Track<'_>], events: &[Event]) -> Result<Panel> {
    let apogee_s = events
        .iter()
        .find(|event| event.kind == hpr_engine::flight::EventKind::Apogee)
        .map_or(f64::INFINITY, |event| event.time_s);
    let mut series = Vec::new();
    for track in tracks {
        let (time, mach) = (values(track.recording, "time_s")?, values(track.recording, "mach")?);
        let (cd, thrust) = (values(track.recording, "axial_drag_coefficient")?, values(track.recording, "thrust_n")?);
        for (name, burning) in [("motor burning", true), ("coasting", false)] {
            // Rows of the other phase break the line (NaN), so each phase draws its own stretch.
            let keep = |i: usize| time[i] <= apogee_s && (thrust[i] > 0.0) == burning;
            let y = (0..time.len()).map(|i| if keep(i) { cd[i] } else { f64::NAN }).collect();
            series.push(Series::new(series_label(tracks, track, name), mach.clone(), y));
        }
    }
    Ok(Panel::new("Axial drag coefficient as flown, launch to apogee", "Mach", "C_A", series))
}
