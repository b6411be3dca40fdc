//! Launch lugs and rail buttons: the rail guides, outside the body.

use std::f64::consts::PI;

use hpr_engine::rocket::{self as r, ComponentKind as RKind};

use super::placement::repeated_at;
use super::{material, Builder, Placed};

impl<'a> Builder<'a> {
    /// A launch lug: one part, repeated as many times as it has instances.
    pub(super) fn attach_launch_lug(
        &mut self,
        part: Placed<'a>,
        (radius_m, thickness_m, length_m): (&f64, &f64, &f64),
    ) {
        let Placed { component, frame, front, overrides } = part;
        let (placement, repeat) = repeated_at(component, front);
        let lug = r::LaunchLug {
            length_m: *length_m,
            outer_radius_m: *radius_m,
            inner_radius_m: (radius_m - thickness_m).max(0.0),
            material: material(component),
            placement,
            repeat,
        };
        self.push(component.name.as_str(), RKind::LaunchLug(lug), Some(frame.body_index), overrides);
    }

    /// A rail button weighed as OpenRocket weighs it: one part, repeated as many times as it has
    /// instances.
    pub(super) fn attach_rail_button(
        &mut self,
        part: Placed<'a>,
        (outer_diameter_m, inner_diameter_m, height_m, base_height_m, flange_height_m): (&f64, &f64, &f64, &f64, &f64),
    ) {
        let Placed { component, frame, front, mut overrides } = part;
        let count = component.instance_count.max(1);
        // A button is two discs (base and flange) joined by a waist: its volume times the
        // density, as OpenRocket's RailButton computes it from the same dimensions.
        let waist_m = (height_m - base_height_m - flange_height_m).max(0.0);
        let volume_m3 = PI / 4.0
            * (outer_diameter_m.powi(2) * (base_height_m + flange_height_m) + inner_diameter_m.powi(2) * waist_m);
        let each_kg = match component.overrides.mass_kg {
            Some(total) => total / f64::from(count),
            None => volume_m3 * material(component).density_kg_m3,
        };
        overrides.mass_kg = None;
        let (placement, repeat) = repeated_at(component, front);
        let button = r::RailButton {
            outer_diameter_m: *outer_diameter_m,
            height_m: *height_m,
            mass_kg: each_kg,
            placement,
            repeat,
        };
        self.push(component.name.as_str(), RKind::RailButton(button), Some(frame.body_index), overrides);
    }
}
