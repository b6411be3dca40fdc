//! Inner tubes (motor mounts among them, with their clusters), centering rings, bulkheads and
//! couplers: what sits inside a body part, fitted to the room there.

use std::f64::consts::PI;

use hpr_engine::rocket::{self as r, ComponentKind as RKind, MassKind, MassPart};

use super::placement::{at, repeated_at};
use super::{material, where_, Builder, Host, Placed};
use crate::ork::document::{AutoLength, Cluster, ComponentKind as K};

impl<'a> Builder<'a> {
    /// An inner tube (a motor mount if it holds motors or is a cluster); returns its inner
    /// radius, the room its own parts have.
    pub(super) fn attach_inner_tube(
        &mut self,
        part: Placed<'a>,
        (length_m, outer_radius_m, thickness_m, cluster): (&f64, &f64, &f64, &Cluster),
    ) -> f64 {
        let Placed { component, frame, front, overrides } = part;
        let name = component.name.as_str();
        let parent = Some(frame.body_index);
        // OpenRocket lets an inner tube be wider than the room inside its body part; hpr
        // flies it at the body part's inner radius. (A part held by an inner tube in
        // the file may be wider than that tube: a ring round it, as OpenRocket weighs it.)
        let room_m = frame.room_m;
        let outer_radius_m = &if room_m > 0.0 && *outer_radius_m > room_m + 1e-9 {
            self.note(format!(
                "{}: its outer radius {outer_radius_m} m is wider than the room inside its body part, {room_m} m; flown at the body part's inner radius",
                where_(component)
            ));
            room_m
        } else {
            *outer_radius_m
        };
        // A tube with no wall still holds its motors: a wall of a micron keeps it a tube.
        let inner = (outer_radius_m - thickness_m.max(1e-6)).max(0.0);
        let own_inner_radius = inner;
        let motor_mount = if cluster.count > 1 || component.motor_mount.is_some() {
            if cluster.count > 1
                && !matches!(cluster.layout.as_str(), "double" | "3-ring" | "4-ring" | "5-ring" | "6-ring")
            {
                self.note(format!(
                    "{}: the {} cluster is flown with one radius (its RMS spread), which sets only its inertia",
                    where_(component),
                    cluster.layout
                ));
            }
            Some(r::MotorMount {
                overhang_m: component.motor_mount.as_ref().map_or(0.0, |m| m.overhang_m),
                cluster_count: cluster.count,
                cluster_radius_m: cluster_rms_radius_m(&cluster.layout, 2.0 * outer_radius_m, cluster.scale),
            })
        } else {
            None
        };
        let tube = r::InnerTube {
            length_m: *length_m,
            outer_radius_m: *outer_radius_m,
            inner_radius_m: inner,
            material: material(component),
            placement: at(front),
            motor_mount,
        };
        if component.radial.radius_m != 0.0 && cluster.count <= 1 {
            self.note(format!("{}: flown on the axis, not {} m off it", where_(component), component.radial.radius_m));
        }
        let index = self.push(name, RKind::InnerTube(tube), parent, overrides);
        if component.motor_mount.is_some() {
            self.mounts.push((index, component, self.stage_number));
        }
        own_inner_radius
    }

    /// A centering ring, bulkhead or coupler, its automatic radii resolved as OpenRocket does;
    /// returns its inner radius, the room its own parts have.
    pub(super) fn attach_ring(
        &mut self,
        part: Placed<'a>,
        host: Host,
        (length_m, outer_radius, inner_radius, thickness_m): (&f64, &AutoLength, &Option<AutoLength>, &Option<f64>),
    ) -> f64 {
        let Placed { component, frame, front, mut overrides } = part;
        let Host { front_m: host_front_m, length_m: host_length_m, inner_radius_m: host_inner_radius_m } = host;
        let name = component.name.as_str();
        let parent = Some(frame.body_index);
        let count = component.instance_count.max(1);
        let length = *length_m;
        // OpenRocket's automatic outer radius: its parent's inner radius at the ring's ends,
        // clamped to the parent; at the aft end of a filled nose, the one it reports.
        let host_end_m = host_front_m + host_length_m;
        let auto_outer_m = match frame.filled_aft_inner_m {
            Some(filled) if host_inner_radius_m <= 0.0 && front >= host_end_m - 1e-9 => filled,
            _ => host_inner_radius_m,
        };
        let file_outer = match outer_radius {
            AutoLength::Value { length_m } => *length_m,
            AutoLength::Auto { cached_m } => cached_m.unwrap_or(auto_outer_m),
        };
        let outer = file_outer;
        let room_m = frame.room_m;
        let outer = if room_m > 0.0 && outer > room_m + 1e-9 {
            self.note(format!(
                "{}: its outer radius {outer} m is wider than the room inside its body part, {room_m} m; flown at the body part's inner radius",
                where_(component)
            ));
            room_m
        } else {
            outer
        };
        let inner = match (component.kind, inner_radius, thickness_m) {
            (K::Bulkhead, _, _) => 0.0,
            (_, Some(AutoLength::Value { length_m }), _) => *length_m,
            (_, Some(AutoLength::Auto { cached_m: Some(cached) }), _) => *cached,
            (_, Some(AutoLength::Auto { cached_m: None }), _) => {
                // OpenRocket's rule: the widest inner tube beside the ring that it overlaps.
                let end = front + length;
                let tube = self
                    .sibling_tubes
                    .iter()
                    .filter(|(tube_front, tube_end, _)| *tube_front < end + 1e-9 && *tube_end > front - 1e-9)
                    .map(|(_, _, radius)| *radius)
                    .fold(0.0, f64::max);
                if tube == 0.0 {
                    self.note(format!(
                        "{}: its automatic inner radius meets no inner tube; flown as a disc",
                        where_(component)
                    ));
                }
                tube
            }
            (_, None, Some(thickness)) => (outer - thickness).max(0.0),
            (_, None, None) => 0.0,
        };
        let own_inner_radius = inner;
        if outer < file_outer && overrides.mass_kg.is_none() && component.kind != K::Bulkhead {
            // Narrowed to fit: it still weighs what OpenRocket weighs, its own annulus.
            let file_inner = match (inner_radius, thickness_m) {
                (None, Some(thickness)) => (file_outer - thickness).max(0.0),
                _ => inner,
            };
            let density = material(component).density_kg_m3;
            let each_kg = PI * (file_outer.powi(2) - file_inner.min(file_outer).powi(2)) * length_m * density;
            // Per instance: a repeated part's override applies to each of its instances.
            overrides.mass_kg = Some(each_kg);
        }
        let no_shape = *length_m <= 0.0 || inner >= outer;
        if no_shape && overrides.mass_kg.is_some_and(|m| m > 0.0) {
            // The file gives its mass: that mass flies at its place, whatever its shape.
            self.note(format!(
                "{}: a part of no length or width, flown as the mass its override gives",
                where_(component)
            ));
            let part = MassPart {
                mass_kg: overrides.mass_kg.unwrap_or(0.0),
                placement: at(front),
                packed_length_m: length_m.max(0.0),
                packed_radius_m: outer.max(0.0),
                kind: MassKind::Mass,
            };
            for instance in 0..count {
                let mut part = part;
                part.placement = at(front + f64::from(instance) * component.instance_separation_m);
                self.push(name, RKind::Mass(part), parent, r::Overrides { mass_kg: None, ..overrides });
            }
        } else if *length_m <= 0.0 {
            self.note(format!("{}: a part of no length weighs nothing and is left out", where_(component)));
        } else if component.kind != K::TubeCoupler && inner >= outer {
            self.note(format!("{}: a ring with no width weighs nothing and is left out", where_(component)));
        } else if component.kind == K::TubeCoupler && inner >= outer {
            self.note(format!("{}: a coupler with no wall weighs nothing and is left out", where_(component)));
        } else if component.kind == K::TubeCoupler {
            let tube = r::InnerTube {
                length_m: *length_m,
                outer_radius_m: outer,
                inner_radius_m: inner,
                material: material(component),
                placement: at(front),
                motor_mount: None,
            };
            self.push(name, RKind::InnerTube(tube), parent, overrides);
        } else {
            let (placement, repeat) = repeated_at(component, front);
            let ring = r::Ring {
                length_m: *length_m,
                outer_radius_m: Some(outer),
                inner_radius_m: inner,
                material: material(component),
                placement,
                repeat,
            };
            self.push(name, RKind::Ring(ring), parent, overrides);
        }
        own_inner_radius
    }
}

/// The spread of a cluster: the root-mean-square distance of its tubes from the axis, for a
/// layout of touching tubes (spacing one tube diameter) scaled by OpenRocket's cluster scale.
/// hpr models a cluster with one radius, which enters only the inertia (parallel axes), so the
/// RMS radius gives the same inertia as the layout. Geometry worked out here for each of
/// OpenRocket's 14 layouts (OpenRocket reference §1 lists them and their counts).
pub(super) fn cluster_rms_radius_m(layout: &str, tube_diameter_m: f64, scale: f64) -> f64 {
    let ring = |n: f64| 1.0 / (2.0 * (PI / n).sin());
    let in_diameters: f64 = match layout {
        "double" => 0.5,
        "3-row" => (2.0f64 / 3.0).sqrt(),
        "4-row" => 1.25f64.sqrt(),
        "3-ring" => ring(3.0),
        "4-ring" => ring(4.0),
        "5-ring" => ring(5.0),
        "6-ring" => ring(6.0),
        "3-star" => (3.0f64 / 4.0).sqrt(),
        "4-star" => (4.0f64 / 5.0).sqrt(),
        "5-star" => (5.0f64 / 6.0).sqrt() * ring(5.0),
        "6-star" => (6.0f64 / 7.0).sqrt(),
        "9-grid" => (4.0f64 / 3.0).sqrt(),
        "9-star" => (8.0f64 / 9.0).sqrt() * ring(8.0),
        _ => 0.0,
    };
    in_diameters * tube_diameter_m * scale
}
