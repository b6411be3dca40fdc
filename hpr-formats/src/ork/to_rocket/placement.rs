//! Where an attached part sits: OpenRocket's axial rules (top, middle, bottom, absolute, after)
//! against the length a part takes along its parent.

use hpr_engine::rocket::{Placement, Position, Repeat};

use crate::ork::document::{AxialMethod, Dimensions, OrkComponent, Planform};

/// A part's placement at `front_m` aft of the nose tip.
pub(super) fn at(front_m: f64) -> Placement {
    Placement { position: Position::FromNoseTip, offset_m: front_m }
}

/// Where a part of OpenRocket's instance count and separation sits: the first instance's
/// placement at `front_m` aft of the nose tip, and the repeat, if there is more than one. A
/// negative separation (each instance forward of the one before) is the same instances counted
/// from the last.
pub(super) fn repeated_at(component: &OrkComponent, front_m: f64) -> (Placement, Option<Repeat>) {
    let count = component.instance_count.max(1);
    if count == 1 {
        return (at(front_m), None);
    }
    let spacing_m = component.instance_separation_m;
    let first_m = if spacing_m < 0.0 { front_m + f64::from(count - 1) * spacing_m } else { front_m };
    (at(first_m), Some(Repeat { count, spacing_m: spacing_m.abs() }))
}

/// The length a part takes along its parent, for OpenRocket's middle and bottom rules.
pub(super) fn attached_length_m(component: &OrkComponent) -> f64 {
    match &component.dimensions {
        Dimensions::Fins(fins) => match &fins.planform {
            Planform::Trapezoid { root_chord_m, .. } | Planform::Elliptical { root_chord_m, .. } => *root_chord_m,
            // OpenRocket's length of a free-form fin: its last point's x less its first's, the
            // root (`FreeformFinSet.update`), even where a swept tip reaches further aft.
            Planform::FreeForm { points_m } => match (points_m.first(), points_m.last()) {
                (Some(first), Some(last)) => (last.0 - first.0).max(0.0),
                _ => 0.0,
            },
        },
        Dimensions::TubeFins { length_m, .. }
        | Dimensions::InnerTube { length_m, .. }
        | Dimensions::Ring { length_m, .. }
        | Dimensions::LaunchLug { length_m, .. } => *length_m,
        Dimensions::RailButton { outer_diameter_m, .. } => *outer_diameter_m,
        // A pod set is as long as the body parts of one pod.
        Dimensions::Assembly => component
            .children
            .iter()
            .map(|child| match &child.dimensions {
                Dimensions::Symmetric { length_m, .. } | Dimensions::BodyTube { length_m, .. } => *length_m,
                _ => 0.0,
            })
            .sum(),
        Dimensions::Mass { packed_length_m, .. }
        | Dimensions::ShockCord { packed_length_m, .. }
        | Dimensions::Parachute { packed_length_m, .. }
        | Dimensions::Streamer { packed_length_m, .. } => *packed_length_m,
        _ => 0.0,
    }
}

/// OpenRocket's axial rule: where a part's front sits, aft of the nose tip.
pub(super) fn front_m(component: &OrkComponent, parent_front_m: f64, parent_length_m: f64, previous_end_m: f64) -> f64 {
    let length = attached_length_m(component);
    let offset = component.axial.offset_m;
    match component.axial.method {
        AxialMethod::Top => parent_front_m + offset,
        AxialMethod::Middle => parent_front_m + 0.5 * (parent_length_m - length) + offset,
        AxialMethod::Bottom => parent_front_m + parent_length_m - length + offset,
        AxialMethod::Absolute => offset,
        AxialMethod::After => previous_end_m + offset,
    }
}

/// The inner tubes among `children` of a part at `parent_front_m` of `parent_length_m`: their
/// extents and outer radii.
pub(super) fn tubes_among(
    children: &[OrkComponent],
    parent_front_m: f64,
    parent_length_m: f64,
) -> Vec<(f64, f64, f64)> {
    children
        .iter()
        .filter_map(|child| match &child.dimensions {
            Dimensions::InnerTube { length_m, outer_radius_m, .. } => {
                let tube_front = front_m(child, parent_front_m, parent_length_m, parent_front_m);
                Some((tube_front, tube_front + length_m, *outer_radius_m))
            }
            _ => None,
        })
        .collect()
}
