//! Where a flight went and where a run landed, in latitude, longitude and altitude: what the
//! KML and GeoJSON writers put on a map. Each point of a flight is its recording's row moved
//! from the pad along the launch frame's axes onto the WGS 84 ellipsoid
//! ([`offset_to_geodetic`], the same conversion that gives the landing's latitude and
//! longitude); the altitude is the row's `altitude_m`, the centre of mass above sea level.

use hpr_api::Site;
use hpr_engine::flight::{column_index, offset_to_geodetic, Event, Flight, Recording, Sample};
use hpr_engine::monte_carlo::statistics::landings_by_body;
use hpr_engine::monte_carlo::{Ellipse, MonteCarlo};

/// A point on the map: degrees north and east, and metres above sea level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeoPoint {
    /// Geodetic latitude, degrees north.
    pub latitude_deg: f64,
    /// Longitude, degrees east.
    pub longitude_deg: f64,
    /// Height above sea level, m.
    pub altitude_m: f64,
}

/// The point of a recording's row, or `None` for a row whose position is not finite.
pub fn sample_point(site: &Site, sample: &Sample) -> Option<GeoPoint> {
    let value = |name: &str| column_index(name).map_or(f64::NAN, |i| sample.value(i));
    let (east, north, up) = (value("position_east_m"), value("position_north_m"), value("position_up_m"));
    let altitude_m = value("altitude_m");
    if !(east.is_finite() && north.is_finite() && up.is_finite() && altitude_m.is_finite()) {
        return None;
    }
    let (latitude_deg, longitude_deg, _) =
        offset_to_geodetic(site.latitude_deg, site.longitude_deg, site.elevation_m, east, north, up);
    Some(GeoPoint { latitude_deg, longitude_deg, altitude_m })
}

/// Every row of a flight as a point, in time order (rows whose position is not finite left out).
pub fn flight_track(flight: &Flight) -> Vec<GeoPoint> {
    recording_track(&flight.site(), flight.recording())
}

/// Every row of a recording as a point, in time order (rows whose position is not finite left out).
fn recording_track(site: &Site, recording: &Recording) -> Vec<GeoPoint> {
    recording.rows().iter().filter_map(|row| sample_point(site, row)).collect()
}

/// Each body's name and track: the whole rocket's for a flight of one stage, and for a staged
/// flight each of its bodies' (the stack's top first, whose track is [`flight_track`]).
pub fn body_tracks(flight: &Flight) -> Vec<(String, Vec<GeoPoint>)> {
    let site = flight.site();
    if flight.bodies().is_empty() {
        return vec![("rocket".to_owned(), flight_track(flight))];
    }
    flight.bodies().iter().map(|body| (body.name.clone(), recording_track(&site, &body.recording))).collect()
}

/// A flight's events with their points.
pub fn event_points(flight: &Flight) -> Vec<(Event, GeoPoint)> {
    let site = flight.site();
    flight.events().iter().filter_map(|event| Some((*event, sample_point(&site, &event.sample)?))).collect()
}

/// The name an event goes by on a map: its kind, and its parachute or motor.
pub fn event_name(event: &Event) -> String {
    match event.index {
        Some(index) => format!("{} {index}", event.kind.name()),
        None => event.kind.name().to_owned(),
    }
}

/// One landing on the map.
#[derive(Debug, Clone, PartialEq)]
pub struct LandingPoint {
    /// Its flight's index in the run.
    pub flight: usize,
    /// Its body's name (`rocket` for a run whose rockets don't come apart).
    pub body: String,
    /// What a map calls it: `flight 7`, or a staged run's `flight 7 booster`.
    pub name: String,
    /// Where, on the ground at the pad's elevation.
    pub point: GeoPoint,
}

/// Each landing on the ground, body by body (each body's of a staged run); a failed flight has
/// none.
pub fn landing_points(run: &MonteCarlo, site: &Site) -> Vec<LandingPoint> {
    let bodies = landings_by_body(run);
    let staged = bodies.len() > 1;
    let mut points = Vec::new();
    for body in &bodies {
        for (k, &flight) in body.flights.iter().enumerate() {
            let (latitude_deg, longitude_deg) = (body.latitude_deg[k], body.longitude_deg[k]);
            if latitude_deg.is_finite() && longitude_deg.is_finite() {
                points.push(LandingPoint {
                    flight,
                    body: body.body.clone(),
                    name: if staged { format!("flight {flight} {}", body.body) } else { format!("flight {flight}") },
                    point: GeoPoint { latitude_deg, longitude_deg, altitude_m: site.elevation_m },
                });
            }
        }
    }
    points
}

/// An ellipse on the ground round the pad as a closed ring of points (the first repeated last).
pub fn ellipse_ring(ellipse: &Ellipse, site: &Site, points: usize) -> Vec<GeoPoint> {
    ellipse
        .outline_m(points)
        .into_iter()
        .map(|(east, north)| {
            let (latitude_deg, longitude_deg, _) =
                offset_to_geodetic(site.latitude_deg, site.longitude_deg, site.elevation_m, east, north, 0.0);
            GeoPoint { latitude_deg, longitude_deg, altitude_m: site.elevation_m }
        })
        .collect()
}
