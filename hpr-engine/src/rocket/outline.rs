//! Where the compiled rocket's parts are, as a drawing needs them: each body part's outline and
//! each motor's place (the rest a drawing reads from the design and its extents).

use super::Rocket;
use crate::aero::body::BodySection;

/// A motor (or a cluster of them) where the rocket carries it.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedMotor {
    /// Its designation.
    pub designation: String,
    /// Its forward end, aft of the nose tip, m.
    pub forward_end_m: f64,
    /// Its nozzle, aft of the nose tip, m.
    pub nozzle_m: f64,
    /// Its casing's diameter, m.
    pub diameter_m: f64,
    /// How many side by side.
    pub count: u32,
    /// How far each of a cluster sits from the axis, m.
    pub cluster_radius_m: f64,
}

impl Rocket {
    /// The body's parts (nose, tubes, transitions) placed on the axis, nose first, each with its
    /// index in [`Rocket::components`].
    pub fn body_sections(&self) -> Vec<(usize, BodySection)> {
        self.compiled.bodies.iter().map(|body| (body.component, body.section.clone())).collect()
    }

    /// The body's outer radius at `x_m` aft of the nose tip, m (0 off the body).
    pub fn body_radius_at_m(&self, x_m: f64) -> f64 {
        self.compiled
            .bodies
            .iter()
            .map(|body| &body.section)
            .find(|s| x_m >= s.x_fore_m && x_m <= s.x_fore_m + s.length_m)
            .map_or(0.0, |s| s.radius_at(x_m - s.x_fore_m))
    }

    /// Every motor where it sits, in the order of [`Rocket::motors`].
    pub fn placed_motors(&self) -> Vec<PlacedMotor> {
        self.compiled
            .motors
            .iter()
            .map(|placed| PlacedMotor {
                designation: placed.motor.designation().to_owned(),
                forward_end_m: placed.forward_end_m,
                nozzle_m: placed.nozzle_m,
                diameter_m: placed.motor.diameter_m(),
                count: placed.count,
                cluster_radius_m: placed.cluster_radius_m,
            })
            .collect()
    }
}
