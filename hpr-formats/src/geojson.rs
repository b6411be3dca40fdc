//! GeoJSON (RFC 7946) of a flight and of a Monte Carlo run, for web maps and GIS: a flight's
//! path as a LineString with its events as Points, and a run's landings as Points with each
//! body's 1, 2 and 3 sigma ellipses as Polygons (counter-clockwise rings). Coordinates are
//! `[longitude, latitude, altitude]`, degrees (WGS 84) and metres above sea level, at full
//! precision.

use hpr_api::{HprError, Result, Site};
use hpr_engine::flight::Flight;
use hpr_engine::monte_carlo::statistics::landings_by_body;
use hpr_engine::monte_carlo::MonteCarlo;
use serde_json::{json, Value};

use crate::geodetic_track::{body_tracks, ellipse_ring, event_name, event_points, landing_points, GeoPoint};
use crate::kml::ELLIPSE_POINTS;

fn position(point: &GeoPoint) -> Value {
    json!([point.longitude_deg, point.latitude_deg, point.altitude_m])
}

fn collection(features: Vec<Value>) -> Result<String> {
    serde_json::to_string_pretty(&json!({ "type": "FeatureCollection", "features": features }))
        .map_err(|error| HprError::Model(format!("the GeoJSON would not serialize: {error}")))
}

/// A flight's GeoJSON: its path (a LineString a body) and a Point at each event.
pub fn flight_geojson(flight: &Flight) -> Result<String> {
    let mut features: Vec<Value> = body_tracks(flight)
        .into_iter()
        .map(|(body, track)| {
            let track: Vec<Value> = track.iter().map(position).collect();
            json!({
                "type": "Feature",
                "geometry": { "type": "LineString", "coordinates": track },
                "properties": { "name": body, "body": body },
            })
        })
        .collect();
    for (event, point) in event_points(flight) {
        features.push(json!({
            "type": "Feature",
            "geometry": { "type": "Point", "coordinates": position(&point) },
            "properties": {
                "name": event_name(&event),
                "kind": event.kind.name(),
                "index": event.index,
                "time_s": event.time_s,
                "height_above_ground_m": point.altitude_m - flight.site().elevation_m,
            },
        }));
    }
    collection(features)
}

/// A Monte Carlo run's GeoJSON: each landing a Point, each body's sigma ellipses Polygons.
pub fn monte_carlo_geojson(run: &MonteCarlo, site: &Site) -> Result<String> {
    let mut features = Vec::new();
    for landing in landing_points(run, site) {
        features.push(json!({
            "type": "Feature",
            "geometry": { "type": "Point", "coordinates": position(&landing.point) },
            "properties": { "name": landing.name, "flight": landing.flight, "body": landing.body },
        }));
    }
    for landings in landings_by_body(run) {
        for (k, ellipse) in landings.sigma_ellipses.iter().flatten().enumerate() {
            // RFC 7946's exterior rings run counter-clockwise; the outline runs clockwise.
            let ring: Vec<Value> = ellipse_ring(ellipse, site, ELLIPSE_POINTS).iter().rev().map(position).collect();
            features.push(json!({
                "type": "Feature",
                "geometry": { "type": "Polygon", "coordinates": [ring] },
                "properties": {
                    "name": format!("{} {} sigma", landings.body, k + 1),
                    "body": landings.body,
                    "sigma": k + 1,
                    "probability": ellipse.probability,
                    "center_east_m": ellipse.center_east_m,
                    "center_north_m": ellipse.center_north_m,
                    "semi_major_m": ellipse.semi_major_m,
                    "semi_minor_m": ellipse.semi_minor_m,
                    "major_axis_bearing_deg": ellipse.major_axis_bearing_deg,
                },
            }));
        }
    }
    collection(features)
}
