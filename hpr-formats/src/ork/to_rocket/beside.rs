//! Parts flown beside the stack: OpenRocket's parallel stages (strap-on boosters) and the pod
//! sets whose pods carry motors or are bodies of their own (`has_pod_bodies`). Each is a stage of hpr's flown beside the stage it sits on
//! ([`r::Beside`]): its body parts a little stack of their own from the set's front, each copy's
//! axis at OpenRocket's radial distance (`radiusoffset` and its method) and angle, its parts
//! read as the stack's are. A parallel stage separates at its own event; a pod set never does,
//! and goes with the stage it sits on.

use hpr_api::{HprError, Result};
use hpr_engine::rocket as r;

use super::placement::attached_length_m;
use super::stack::{stack_beside_parts, BodyEntry};
use super::{where_, Builder, Frame};
use crate::ork::document::{ComponentKind as K, OrkComponent};

/// A set met while attaching a stage's parts, flown once that stage's parts are all in.
#[derive(Clone, Copy)]
pub(super) struct SideGroup<'a> {
    pub component: &'a OrkComponent,
    /// Its front aft of the nose tip, m.
    pub front_m: f64,
    /// The outer radius of the body part it sits on, m.
    pub host_radius_m: f64,
    /// The OpenRocket stage number its mounts and devices count as (a parallel stage's own, a
    /// pod set's host's).
    pub stage_number: u32,
}

impl<'a> Builder<'a> {
    /// True when one of the pod set's mounts holds a motor in this configuration.
    pub(super) fn carries_motors(&self, pods: &OrkComponent) -> bool {
        let Some(id) = self.configuration.map(|c| c.id.as_str()) else { return false };
        pods.walk().iter().any(|c| c.motor_mount.as_ref().is_some_and(|m| m.motor(id).is_some()))
    }

    /// Keeps a parallel stage or a pod set for [`Builder::add_side_groups`]; a parallel
    /// stage that is off in this configuration is left out. Returns its aft end.
    pub(super) fn defer_beside(&mut self, group: &'a OrkComponent, frame: Frame, front_m: f64) -> Result<f64> {
        let end_m = front_m + attached_length_m(group);
        let stage_number = if group.kind == K::ParallelStage {
            let Some(&(number, _, active)) =
                self.parallel_stages.iter().find(|(_, component, _)| std::ptr::eq(*component, group))
            else {
                return Err(HprError::invalid(format!(
                    "{}: a parallel stage OpenRocket does not number",
                    where_(group)
                )));
            };
            if !active {
                self.note(format!("{}: off in this configuration and left out", where_(group)));
                return Ok(end_m);
            }
            number
        } else {
            self.stage_number
        };
        self.side_groups.push(SideGroup { component: group, front_m, host_radius_m: frame.radius_m, stage_number });
        Ok(end_m)
    }

    /// Adds every set kept while attaching the last stage's parts (and the sets on those sets),
    /// each a stage beside the stack with its parts after it in the design's list.
    pub(super) fn add_side_groups(
        &mut self,
        plan: &mut Vec<r::Stage>,
        context: &dyn Fn(String) -> String,
    ) -> Result<()> {
        while !self.side_groups.is_empty() {
            let group = self.side_groups.remove(0);
            let component = group.component;
            let mut entries = Vec::new();
            for child in &component.children {
                if !child.kind.is_body_part() {
                    return Err(HprError::Unsupported(context(format!(
                        "{}: only nose cones, body tubes and transitions may sit directly in {}, found this",
                        where_(child),
                        where_(component)
                    ))));
                }
                entries.push(BodyEntry::new(child));
            }
            if entries.is_empty() {
                return Err(HprError::invalid(context(format!(
                    "{}: expected body parts in it, found none",
                    where_(component)
                ))));
            }
            super::stack::resolve_body_radii(&mut entries);
            let own_radius_m = entries.iter().map(BodyEntry::largest_radius_m).fold(0.0, f64::max);
            let separation = if component.kind == K::ParallelStage {
                let config_id = self.configuration.map(|c| c.id.as_str());
                crate::ork::stages::separation(component, config_id).map_err(|error| match error {
                    HprError::Unsupported(message) => HprError::Unsupported(context(message)),
                    other => other,
                })?
            } else {
                r::Separation { event: r::SeparationEvent::Never, delay_s: 0.0 }
            };
            // Boosters with no motor in this configuration wait for an event of their own motors
            // that never comes: OpenRocket keeps them on, and so does hpr (noted).
            let own_event = matches!(
                separation.event,
                r::SeparationEvent::Ignition | r::SeparationEvent::Burnout | r::SeparationEvent::Ejection
            );
            let separation = if own_event && !self.carries_motors(component) {
                self.note(format!(
                    "{}: separates at its own motors' {}, but it carries none in this configuration; it stays on to the ground",
                    where_(component),
                    separation.event.name()
                ));
                r::Separation { event: r::SeparationEvent::Never, delay_s: 0.0 }
            } else {
                separation
            };
            let beside = r::Beside {
                count: component.instance_count.max(1),
                radial_m: component.radial.axis_distance_m(group.host_radius_m, own_radius_m),
                angle_rad: component.radial.angle_deg.to_radians(),
                forward_end_m: group.front_m,
            };
            plan.push(r::Stage {
                name: component.name.clone(),
                first_component: self.design.components.len(),
                separation,
                beside: Some(beside),
            });
            // A pod set's devices and mounts count as its host stage's; give its stage a key no
            // OpenRocket stage has.
            let key =
                if component.kind == K::ParallelStage { group.stage_number } else { u32::MAX - plan.len() as u32 };
            self.stage_keys.push(key);
            self.beside_stages += 1;
            if component.kind == K::PodSet {
                let what = if self.carries_motors(component) {
                    "pods with motors flown beside the stack"
                } else {
                    "pods flown beside the stack with their own lift and drag"
                };
                let thrust = if self.carries_motors(component) { "; their thrust along the stack's axis" } else { "" };
                self.note(format!(
                    "{}: {} {what}, each {:.4} m off the axis{thrust}",
                    where_(component),
                    beside.count,
                    beside.radial_m
                ));
            }
            let saved = self.stage_number;
            self.stage_number = group.stage_number;
            stack_beside_parts(self, group.stage_number, &component.children, &entries, group.front_m, context)?;
            self.stage_number = saved;
        }
        Ok(())
    }
}
