//! Parts flown as masses: masses, shock cords, the packed parachutes and streamers, parts
//! inside a solid tube, and unpowered pods.

use hpr_api::Result;
use hpr_engine::rocket::{self as r, ComponentKind as RKind, MassKind, MassPart};

use super::placement::{at, tubes_among};
use super::{where_, Builder, Frame};
use crate::ork::document::{ComponentKind as K, OrkComponent};

impl<'a> Builder<'a> {
    /// Unpowered pods that are no bodies of their own (OpenRocket's zero-length "phantom" tubes
    /// that hold fins off the axis, or no body part at all): each pod's body parts become
    /// masses on the main body at their places along it, and what the pods hold (fins, masses,
    /// recovery) is attached to the main body part as if on its axis. The pods' own lift and
    /// drag are left out, and a note says so. (Pods with motors or bodies of their own fly
    /// beside the stack: [`super::beside`].)
    pub(super) fn attach_pods(&mut self, pods: &'a OrkComponent, frame: Frame, front: f64) -> Result<f64> {
        let copies = pods.instance_count.max(1);
        self.note(format!(
            "{}: {copies} pods flown as masses on the main body with their fins on it; the pods' own lift and drag are left out",
            where_(pods)
        ));
        let mut end = front;
        for _ in 0..copies {
            let mut cursor = front;
            for part in &pods.children {
                if !part.kind.is_body_part() {
                    end = end.max(self.attach(part, frame, front, 0.0, cursor, 0.0)?);
                    continue;
                }
                let Some(shell) = crate::ork::pod_mass::pod_body_mass(part) else {
                    self.note(format!("{}: a pod part hpr cannot weigh; left out", where_(part)));
                    continue;
                };
                let mass_kg = part.overrides.mass_kg.unwrap_or(shell.mass_kg);
                let cg_m = part.overrides.cg_m.unwrap_or(shell.cg_m);
                let point = MassPart {
                    mass_kg,
                    placement: at(cursor + cg_m),
                    packed_length_m: 0.0,
                    packed_radius_m: 0.0,
                    kind: MassKind::Mass,
                };
                // The suffix marks the part as a pod's, which the known issues look for.
                self.push(
                    &format!("{}{}", part.name, hpr_engine::known_issues::POD_MASS_SUFFIX),
                    RKind::Mass(point),
                    Some(frame.body_index),
                    r::Overrides::default(),
                );
                let saved =
                    std::mem::replace(&mut self.sibling_tubes, tubes_among(&part.children, cursor, shell.length_m));
                let mut previous = cursor;
                for child in &part.children {
                    previous = self.attach(child, frame, cursor, shell.length_m, previous, shell.inner_radius_m)?;
                }
                self.sibling_tubes = saved;
                cursor += shell.length_m;
            }
            end = end.max(cursor);
        }
        Ok(end)
    }

    /// A part inside a solid body tube, flown as a mass of its own weight over its length (its
    /// CG override kept), with what it holds attached as usual.
    pub(super) fn attach_as_mass(
        &mut self,
        component: &'a OrkComponent,
        frame: Frame,
        front: f64,
        (mass_kg, length_m, radius_m): (f64, f64, f64),
        overrides: r::Overrides,
    ) -> Result<f64> {
        self.note(format!(
            "{}: it sits inside a body tube as thick as its radius, where nothing fits; flown as a mass of {mass_kg:.4} kg over its length (OpenRocket adds its mass there without checking the fit)",
            where_(component)
        ));
        let part = MassPart {
            mass_kg,
            placement: at(front),
            packed_length_m: length_m,
            packed_radius_m: radius_m,
            kind: MassKind::Mass,
        };
        self.push(
            &component.name,
            RKind::Mass(part),
            Some(frame.body_index),
            r::Overrides { mass_kg: None, ..overrides },
        );
        let saved_tubes = std::mem::replace(&mut self.sibling_tubes, tubes_among(&component.children, front, length_m));
        let mut previous_end = front;
        for child in &component.children {
            previous_end = self.attach(child, frame, front, length_m, previous_end, 0.0)?;
        }
        self.sibling_tubes = saved_tubes;
        Ok(front + length_m)
    }

    pub(super) fn skip_masses_keep_devices(&mut self, component: &'a OrkComponent) {
        for child in &component.children {
            if matches!(child.kind, K::Parachute | K::Streamer) {
                self.devices.push((child, self.stage_number));
            }
            self.skip_masses_keep_devices(child);
        }
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn push_mass(
        &mut self,
        component: &OrkComponent,
        mass_kg: f64,
        packed_length_m: f64,
        packed_radius_m: f64,
        kind: MassKind,
        front: f64,
        frame: Frame,
        overrides: r::Overrides,
    ) {
        let part = MassPart { mass_kg, placement: at(front), packed_length_m, packed_radius_m, kind };
        self.push(&component.name, RKind::Mass(part), Some(frame.body_index), overrides);
    }
}
