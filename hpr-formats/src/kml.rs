//! KML for Google Earth (OGC KML 2.2): a flight's path with its events as placemarks, and a
//! Monte Carlo run's landings with each body's 1, 2 and 3 sigma ellipses as polygons on the
//! ground. Coordinates are longitude, latitude (degrees, WGS 84) and altitude above sea level
//! (m, `absolute`), to 1e-9 degree (0.1 mm).

use std::fmt::Write as _;

use hpr_api::Site;
use hpr_engine::flight::Flight;
use hpr_engine::monte_carlo::statistics::landings_by_body;
use hpr_engine::monte_carlo::MonteCarlo;

use crate::geodetic_track::{body_tracks, ellipse_ring, event_name, event_points, landing_points, GeoPoint};

/// Points round each ellipse's ring.
pub const ELLIPSE_POINTS: usize = 72;

/// `text` safe inside a KML element.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn coordinates(points: &[GeoPoint]) -> String {
    let mut text = String::new();
    for point in points {
        let _ = write!(text, "{:.9},{:.9},{:.3} ", point.longitude_deg, point.latitude_deg, point.altitude_m);
    }
    text.trim_end().to_owned()
}

fn document(name: &str, body: &str) -> String {
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>{}</name>\n{body}</Document>\n</kml>\n",
        escape(name)
    )
}

fn point_placemark(name: &str, description: &str, point: &GeoPoint, altitude_mode: &str) -> String {
    format!(
        "<Placemark><name>{}</name><description>{}</description><Point><altitudeMode>{altitude_mode}</altitudeMode><coordinates>{}</coordinates></Point></Placemark>\n",
        escape(name),
        escape(description),
        coordinates(std::slice::from_ref(point))
    )
}

/// A flight's KML: its path (one line a body) and a placemark at each event.
pub fn flight_kml(flight: &Flight, name: &str) -> String {
    let mut body = String::new();
    for (name, track) in body_tracks(flight) {
        let _ = writeln!(
            body,
            "<Placemark><name>{}</name><description>the centre of mass's path</description><LineString><altitudeMode>absolute</altitudeMode><coordinates>{}</coordinates></LineString></Placemark>",
            escape(&name),
            coordinates(&track)
        );
    }
    body.push_str("<Folder><name>events</name>\n");
    let pad_m = flight.site().elevation_m;
    for (event, point) in event_points(flight) {
        let description = format!("at {:.3} s, {:.1} m above the pad", event.time_s, point.altitude_m - pad_m);
        body.push_str(&point_placemark(&event_name(&event), &description, &point, "absolute"));
    }
    body.push_str("</Folder>\n");
    document(name, &body)
}

/// A Monte Carlo run's KML: each flight's landing, and each body's sigma ellipses as polygons
/// on the ground round the pad at `site`.
pub fn monte_carlo_kml(run: &MonteCarlo, site: &Site, name: &str) -> String {
    let mut body = String::from("<Folder><name>landings</name>\n");
    for landing in landing_points(run, site) {
        body.push_str(&point_placemark(&landing.name, "landing", &landing.point, "clampToGround"));
    }
    body.push_str("</Folder>\n<Folder><name>ellipses</name>\n");
    for landings in landings_by_body(run) {
        for (k, ellipse) in landings.sigma_ellipses.iter().flatten().enumerate() {
            let ring = ellipse_ring(ellipse, site, ELLIPSE_POINTS);
            let _ = writeln!(
                body,
                "<Placemark><name>{} {} sigma</name><description>holds {:.1}% of landings scattered as a bivariate normal</description><Polygon><altitudeMode>clampToGround</altitudeMode><outerBoundaryIs><LinearRing><coordinates>{}</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>",
                escape(&landings.body),
                k + 1,
                100.0 * ellipse.probability,
                coordinates(&ring)
            );
        }
    }
    body.push_str("</Folder>\n");
    document(name, &body)
}
