//! The stack hpr flies: the active stages' body parts nose to tail, their "auto" radii
//! resolved, each with its shoulders and the parts it holds, and the stages' overrides.

use hpr_api::{HprError, Result};
use hpr_engine::rocket::{self as r, ComponentKind as RKind, NoseShape, PartMaterial, Profile};

use super::placement::{at, tubes_among};
use super::{material, roughness, where_, Builder, Frame, OPENROCKET_DEFAULT_WALL_M};
use crate::ork::configuration::NumberedStage;
use crate::ork::document::{AutoLength, ComponentKind as K, Dimensions, OrkComponent, Shoulder, Wall};

/// A body part of the stack and its end radii, m, once resolved.
pub(super) struct BodyEntry<'a> {
    ork: &'a OrkComponent,
    fore_radius_m: Option<f64>,
    aft_radius_m: Option<f64>,
}

impl<'a> BodyEntry<'a> {
    /// A body part whose radii are still to be resolved.
    pub(super) fn new(ork: &'a OrkComponent) -> Self {
        Self { ork, fore_radius_m: None, aft_radius_m: None }
    }

    /// Its larger end radius once resolved, m (0 when unknown).
    pub(super) fn largest_radius_m(&self) -> f64 {
        self.fore_radius_m.unwrap_or(0.0).max(self.aft_radius_m.unwrap_or(0.0))
    }
}

/// The stack as it is built nose to tail: where the next body part starts, m, the last body
/// part (its index and the room inside it, m), and the aft shoulders waiting for the part they
/// slide into.
struct Stack {
    cursor_m: f64,
    previous_body: Option<(usize, f64)>,
    pending_shoulders: Vec<(String, RKind)>,
}

/// The active axial stages of this configuration, the number of the bottom one and, for more
/// than one, each stage's name and separation (its first part set by [`build_stack`]); the
/// stages left out are noted, a separation hpr does not fly refused.
pub(super) fn active_stages<'s, 'a>(
    stages: &'s [NumberedStage<'a>],
    config_id: Option<&str>,
    notes: &mut Vec<String>,
    context: &dyn Fn(String) -> String,
) -> Result<(Vec<&'s NumberedStage<'a>>, u32, Vec<r::Stage>)> {
    let active_axial: Vec<_> = stages.iter().filter(|s| s.stage.kind == K::Stage && s.active).collect();
    if active_axial.is_empty() {
        return Err(HprError::invalid(context("expected at least one active stage, found none".into())));
    }
    let bottom_stage = active_axial.iter().map(|s| s.number).max().unwrap_or(0);
    for stage in stages {
        if !stage.active {
            notes.push(format!("stage `{}` is off in this configuration and is left out", stage.stage.name));
        }
    }

    // Several active stages fly as a stack that splits at each separation (the top one's is
    // never: nothing is above it); each stage's first part is set as the stack is built.
    let top_active = active_axial.iter().map(|s| s.number).min().unwrap_or(0);
    let mut stage_plan: Vec<r::Stage> = Vec::new();
    if active_axial.len() > 1 {
        for stage in &active_axial {
            let separation = if stage.number == top_active {
                r::Separation { event: r::SeparationEvent::Never, delay_s: 0.0 }
            } else {
                crate::ork::stages::separation(stage.stage, config_id).map_err(|error| match error {
                    HprError::Unsupported(message) => HprError::Unsupported(context(message)),
                    other => other,
                })?
            };
            stage_plan.push(r::Stage { name: stage.stage.name.clone(), first_component: 0, separation, beside: None });
        }
    }
    Ok((active_axial, bottom_stage, stage_plan))
}

/// The body parts of the active axial stages, nose to tail, with their radii resolved, and the
/// largest radius among them, m.
pub(super) fn body_entries<'a>(
    active_axial: &[&NumberedStage<'a>],
    context: &dyn Fn(String) -> String,
) -> Result<(Vec<BodyEntry<'a>>, f64)> {
    // The body parts of the active axial stages, nose to tail.
    let mut entries: Vec<BodyEntry<'_>> = Vec::new();
    for stage in active_axial {
        for child in &stage.stage.children {
            if child.kind.is_body_part() {
                entries.push(BodyEntry::new(child));
            } else {
                return Err(HprError::Unsupported(context(format!(
                    "{}: only nose cones, body tubes and transitions may sit directly in a stage, found this",
                    where_(child)
                ))));
            }
        }
    }
    if entries.is_empty() {
        return Err(HprError::invalid(context("expected body parts in the active stages, found none".into())));
    }
    resolve_body_radii(&mut entries);
    let max_radius_m = entries.iter().flat_map(|e| [e.fore_radius_m, e.aft_radius_m]).flatten().fold(0.0, f64::max);
    if max_radius_m <= 0.0 {
        return Err(HprError::invalid(context(
            "expected a body wider than zero, found no radius in any body part".into(),
        )));
    }
    Ok((entries, max_radius_m))
}

/// Every body part of the stack with its shoulders and the parts it holds, stage by stage;
/// returns the whole rocket's drag coefficient a stage's override sets.
pub(super) fn build_stack<'a>(
    builder: &mut Builder<'a>,
    active_axial: &[&NumberedStage<'a>],
    entries: &[BodyEntry<'a>],
    stage_plan: &mut Vec<r::Stage>,
    context: &dyn Fn(String) -> String,
) -> Result<Option<f64>> {
    let mut stack = Stack { cursor_m: 0.0, previous_body: None, pending_shoulders: Vec::new() };
    let mut cd_override = None;
    let mut index_in_entries = 0;
    // The axial stages in order, each followed by the stages flown beside it.
    let axial = std::mem::take(stage_plan);
    for (stage_index, stage) in active_axial.iter().enumerate() {
        builder.stage_number = stage.number;
        let mut planned = axial.get(stage_index).cloned().unwrap_or_else(|| r::Stage {
            name: stage.stage.name.clone(),
            first_component: 0,
            separation: r::Separation { event: r::SeparationEvent::Never, delay_s: 0.0 },
            beside: None,
        });
        planned.first_component = builder.design.components.len();
        stage_plan.push(planned);
        builder.stage_keys.push(stage.number);
        let stage_front_m = stack.cursor_m;
        for child in &stage.stage.children {
            let entry = &entries[index_in_entries];
            index_in_entries += 1;
            stack_body_part(builder, &mut stack, stage.number, child, entry, context)?;
        }
        // A shoulder aft of the last body part has nothing to slide into: it stays on that part.
        if stage_index + 1 == active_axial.len() {
            if let Some((host, room)) = stack.previous_body {
                for (name, kind) in std::mem::take(&mut stack.pending_shoulders) {
                    builder.push(&name, fit_inside(kind, room), Some(host), r::Overrides::default());
                }
            }
        }
        if let Some(cd) = stage_overrides(builder, stage, active_axial.len(), stage_front_m) {
            cd_override = Some(cd);
        }
        builder.add_side_groups(stage_plan, context)?;
    }
    // One stage and nothing beside it: a rocket of one stage.
    if stage_plan.len() == 1 {
        stage_plan.clear();
        builder.stage_keys.clear();
    }
    Ok(cd_override)
}

/// The body parts of a set flown beside the stack, from its front aft, each with its
/// shoulders and the parts it holds, as the stack's are.
pub(super) fn stack_beside_parts<'a>(
    builder: &mut Builder<'a>,
    stage_number: u32,
    children: &'a [OrkComponent],
    entries: &[BodyEntry<'a>],
    front_m: f64,
    context: &dyn Fn(String) -> String,
) -> Result<()> {
    let mut stack = Stack { cursor_m: front_m, previous_body: None, pending_shoulders: Vec::new() };
    for (child, entry) in children.iter().zip(entries) {
        stack_body_part(builder, &mut stack, stage_number, child, entry, context)?;
    }
    if let Some((host, room)) = stack.previous_body {
        for (name, kind) in std::mem::take(&mut stack.pending_shoulders) {
            builder.push(&name, fit_inside(kind, room), Some(host), r::Overrides::default());
        }
    }
    Ok(())
}

/// One body part on the stack: the part, the shoulders waiting for it, its own shoulders, the
/// parts it holds and, for a tube that is its own motor mount, the tube that holds its motor.
fn stack_body_part<'a>(
    builder: &mut Builder<'a>,
    stack: &mut Stack,
    stage_number: u32,
    child: &'a OrkComponent,
    entry: &BodyEntry<'a>,
    context: &dyn Fn(String) -> String,
) -> Result<()> {
    let fore = entry.fore_radius_m.unwrap_or(0.0);
    let aft = entry.aft_radius_m.unwrap_or(0.0);
    let overrides = builder.part_overrides(child, true);
    let (kind, length_m, inner_radius_m) = body_kind(builder, child, fore, aft)?;
    let body_index = builder.push(&child.name, kind, None, overrides);
    let filled_aft_inner_m = match &child.dimensions {
        Dimensions::Symmetric { wall: Wall::Filled, flipped: false, .. } => {
            Some((aft - OPENROCKET_DEFAULT_WALL_M).max(0.0))
        }
        _ => None,
    };
    let frame = Frame { body_index, room_m: inner_radius_m, radius_m: 0.5 * (fore + aft), filled_aft_inner_m };
    builder.solid_host = matches!(&child.dimensions, Dimensions::BodyTube { thickness_m, .. } if *thickness_m >= fore);
    // The aft shoulders of the part before slide into this one.
    for (name, kind) in std::mem::take(&mut stack.pending_shoulders) {
        builder.push(&name, fit_inside(kind, inner_radius_m), Some(body_index), r::Overrides::default());
    }
    if let Dimensions::Symmetric { fore_shoulder, aft_shoulder, flipped, .. } = &child.dimensions {
        let shoulders = [
            (fore_shoulder, stack.cursor_m - fore_shoulder.map_or(0.0, |s| s.length_m), true),
            (aft_shoulder, stack.cursor_m + length_m, false),
        ];
        for (shoulder, shoulder_front, is_fore) in shoulders {
            let Some(shoulder) = shoulder.filter(|s| s.thickness_m > 0.0 && s.radius_m > 0.0) else { continue };
            // A nose's own shoulder is part of the rocket's nose; a transition's (and a
            // flipped nose's) become tubes inside the body part it slides into, and a cap
            // a disc.
            if child.kind == K::NoseCone && !flipped {
                continue;
            }
            let parts = shoulder_parts(child, &shoulder, shoulder_front, is_fore);
            match (is_fore, stack.previous_body) {
                (true, Some((host, room))) => {
                    for (name, kind) in parts {
                        builder.push(&name, fit_inside(kind, room), Some(host), r::Overrides::default());
                    }
                }
                (true, None) => {
                    for (name, kind) in parts {
                        builder.push(
                            &name,
                            fit_inside(kind, inner_radius_m),
                            Some(body_index),
                            r::Overrides::default(),
                        );
                    }
                }
                (false, _) => stack.pending_shoulders.extend(parts),
            }
        }
    }
    let mut previous_end = stack.cursor_m;
    builder.sibling_tubes = tubes_among(&child.children, stack.cursor_m, length_m);
    for part in &child.children {
        previous_end =
            builder.attach(part, frame, stack.cursor_m, length_m, previous_end, inner_radius_m).map_err(|error| {
                match error {
                    HprError::Unsupported(message) => HprError::Unsupported(context(message)),
                    HprError::InvalidInput(message) => HprError::InvalidInput(context(message)),
                    other => other,
                }
            })?;
    }
    if let Some(mount) = &child.motor_mount {
        // A body tube that is its own motor mount: a massless tube inside it holds the motor.
        let tube = r::InnerTube {
            length_m,
            outer_radius_m: inner_radius_m.max(1e-6),
            inner_radius_m: inner_radius_m.max(1e-6) * 0.999,
            material: PartMaterial { name: "motor mount (the body tube itself)".into(), density_kg_m3: 0.0 },
            placement: at(stack.cursor_m),
            motor_mount: Some(r::MotorMount { overhang_m: mount.overhang_m, cluster_count: 1, cluster_radius_m: 0.0 }),
        };
        let index = builder.push(&child.name, RKind::InnerTube(tube), Some(body_index), r::Overrides::default());
        builder.mounts.push((index, child, stage_number));
    }
    stack.cursor_m += length_m;
    stack.previous_body = Some((body_index, inner_radius_m));
    Ok(())
}

/// A stage's mass, CG and drag overrides: applied to the whole rocket when it is the only
/// active stage, else noted; returns the drag coefficient it sets.
fn stage_overrides(
    builder: &mut Builder<'_>,
    stage: &NumberedStage<'_>,
    active_stage_count: usize,
    stage_front_m: f64,
) -> Option<f64> {
    let o = stage.stage.overrides;
    if o.mass_kg.is_some() || o.cg_m.is_some() {
        if active_stage_count == 1 {
            builder.design.overrides.mass_kg = o.mass_kg;
            builder.design.overrides.cg_m = o.cg_m.map(|cg| stage_front_m + cg);
            if !(o.mass_covers_subcomponents || o.cg_covers_subcomponents) {
                builder.note(format!(
                    "stage `{}`: its mass or CG override is for the stage alone, which has no mass of its own; hpr applies it to the whole rocket without motors",
                    stage.stage.name
                ));
            }
        } else {
            builder.note(format!(
                "stage `{}`: its mass or CG override is not applied (hpr applies stage overrides only to a rocket of one active stage)",
                stage.stage.name
            ));
        }
    }
    let cd = o.cd?;
    if active_stage_count == 1 {
        builder.note(format!("stage `{}` sets the whole rocket's drag coefficient to {cd}", stage.stage.name));
        Some(cd)
    } else {
        builder.note(format!("stage `{}`: its drag override is not applied", stage.stage.name));
        None
    }
}

/// A shoulder of `child` as the parts hpr flies: its tube, and its cap as a disc.
fn shoulder_parts(
    child: &OrkComponent,
    shoulder: &Shoulder,
    shoulder_front: f64,
    is_fore: bool,
) -> Vec<(String, RKind)> {
    let material = material(child);
    let mut parts = vec![(
        format!("{} shoulder", child.name),
        RKind::InnerTube(r::InnerTube {
            length_m: shoulder.length_m,
            outer_radius_m: shoulder.radius_m,
            inner_radius_m: (shoulder.radius_m - shoulder.thickness_m).max(0.0),
            material: material.clone(),
            placement: at(shoulder_front),
            motor_mount: None,
        }),
    )];
    if shoulder.capped {
        let cap_front =
            if is_fore { shoulder_front } else { shoulder_front + shoulder.length_m - shoulder.thickness_m };
        parts.push((
            format!("{} shoulder cap", child.name),
            RKind::Ring(r::Ring {
                length_m: shoulder.thickness_m,
                outer_radius_m: Some((shoulder.radius_m - shoulder.thickness_m).max(1e-6)),
                inner_radius_m: 0.0,
                material,
                placement: at(cap_front),
                repeat: None,
            }),
        ));
    }
    parts
}

/// A shoulder's tube or cap narrowed, if need be, to the room inside the part it slides into
/// (OpenRocket does not check that it fits; hpr's mass model does).
fn fit_inside(kind: RKind, room_m: f64) -> RKind {
    if room_m <= 0.0 {
        return kind;
    }
    match kind {
        RKind::InnerTube(mut tube) if tube.outer_radius_m > room_m => {
            let wall = tube.outer_radius_m - tube.inner_radius_m;
            tube.outer_radius_m = room_m;
            tube.inner_radius_m = (room_m - wall).max(0.0);
            RKind::InnerTube(tube)
        }
        RKind::Ring(mut ring) if ring.outer_radius_m.is_some_and(|r| r > room_m) => {
            ring.outer_radius_m = Some(room_m);
            RKind::Ring(ring)
        }
        other => other,
    }
}

/// Resolves OpenRocket's "auto" radii of the body parts from their neighbours, as OpenRocket
/// does (a tube takes the radius of the part before it, else after it). The value a file caches
/// after `auto` is used only where no neighbour gives one: some files (OpenRocket 22.02 betas)
/// cache a wrong one.
pub(super) fn resolve_body_radii(entries: &mut [BodyEntry<'_>]) {
    let given = |length: &AutoLength| match length {
        AutoLength::Value { length_m } => Some(*length_m),
        AutoLength::Auto { .. } => None,
    };
    let ends = |entry: &BodyEntry<'_>, value: &dyn Fn(&AutoLength) -> Option<f64>| match &entry.ork.dimensions {
        Dimensions::Symmetric { fore_radius, aft_radius, flipped, .. } => {
            let aft = value(aft_radius);
            match fore_radius {
                Some(fore) => (value(fore), aft),
                // A nose starts at a point; a flipped nose ends at one.
                None if *flipped => (aft, Some(0.0)),
                None => (Some(0.0), aft),
            }
        }
        Dimensions::BodyTube { radius, .. } => (value(radius), value(radius)),
        _ => (None, None),
    };
    for entry in entries.iter_mut() {
        (entry.fore_radius_m, entry.aft_radius_m) = ends(entry, &given);
    }
    // Fill unknown ends from the neighbours, a few times so a value can travel along auto parts.
    for _ in 0..4 {
        for i in 0..entries.len() {
            if entries[i].fore_radius_m.is_none() && i > 0 {
                entries[i].fore_radius_m = entries[i - 1].aft_radius_m;
            }
            if entries[i].aft_radius_m.is_none() && i + 1 < entries.len() {
                entries[i].aft_radius_m = entries[i + 1].fore_radius_m;
            }
            if matches!(entries[i].ork.dimensions, Dimensions::BodyTube { .. }) {
                let known = entries[i].fore_radius_m.or(entries[i].aft_radius_m);
                entries[i].fore_radius_m = known;
                entries[i].aft_radius_m = known;
            }
        }
    }
    for entry in entries.iter_mut() {
        let (fore, aft) = ends(entry, &|length: &AutoLength| length.known_m());
        entry.fore_radius_m = entry.fore_radius_m.or(fore);
        entry.aft_radius_m = entry.aft_radius_m.or(aft);
    }
}

/// The rocket body kind of a body part, its length and the room inside it.
fn body_kind(builder: &mut Builder<'_>, child: &OrkComponent, fore: f64, aft: f64) -> Result<(RKind, f64, f64)> {
    Ok(match &child.dimensions {
        Dimensions::Symmetric { length_m, wall, shape, shape_parameter, aft_shoulder, flipped, clipped, .. } => {
            let profile = profile(shape, *shape_parameter, child)?;
            if !clipped && matches!(shape.as_str(), "ogive" | "power" | "parabolic" | "haack") {
                builder.note(format!("{}: an unclipped {shape} is flown as the clipped shape", where_(child)));
            }
            let wall_m = match wall {
                // A wall as thick as the part's radius leaves no hollow: the part is solid.
                Wall::Shell { thickness_m } if *thickness_m >= fore.max(aft) => {
                    builder.note(format!(
                        "{}: its wall of {thickness_m} m is as thick as its radius; flown solid",
                        where_(child)
                    ));
                    None
                }
                // A shell of no wall weighs nothing; hpr needs a wall, so a micron.
                Wall::Shell { thickness_m } => Some(thickness_m.max(1e-6)),
                Wall::Filled => None,
            };
            let inner = wall_m.map_or(0.0, |w| (fore.min(aft) - w).max(0.0));
            if child.kind == K::NoseCone && !flipped {
                let nose = r::Nose {
                    profile,
                    length_m: *length_m,
                    base_radius_m: Some(aft),
                    wall_m,
                    // A shoulder with no wall weighs nothing; one as thick as its radius is solid.
                    shoulder: aft_shoulder.filter(|s| s.thickness_m > 0.0 && s.radius_m > 0.0).map(|s| r::Shoulder {
                        length_m: s.length_m,
                        wall_m: s.thickness_m.min(s.radius_m * (1.0 - 1e-9)),
                        outer_radius_m: Some(s.radius_m),
                        capped: s.capped,
                    }),
                    material: material(child),
                    roughness_m: roughness(child),
                };
                (RKind::Nose(nose), *length_m, aft - wall_m.unwrap_or(aft))
            } else {
                let transition = r::Transition {
                    profile,
                    length_m: *length_m,
                    fore_radius_m: Some(fore),
                    aft_radius_m: aft,
                    wall_m,
                    material: material(child),
                    roughness_m: roughness(child),
                };
                (RKind::Transition(transition), *length_m, inner)
            }
        }
        Dimensions::BodyTube { length_m, thickness_m, .. } => {
            // A solid ("filled") tube: hpr needs a bore, so a wall a hair thinner than the radius.
            let wall_m = thickness_m.max(1e-6).min(fore * (1.0 - 1e-9));
            let tube = r::BodyTube {
                length_m: *length_m,
                outer_radius_m: Some(fore),
                wall_m,
                material: material(child),
                roughness_m: roughness(child),
            };
            // The room inside is the one hpr's tube has (a tube of no wall keeps a micron), so
            // parts fitted to it fit; a solid tube has none.
            let room_m = if *thickness_m >= fore { 0.0 } else { (fore - wall_m).max(0.0) };
            (RKind::BodyTube(tube), *length_m, room_m)
        }
        _ => {
            return Err(HprError::Unsupported(format!("{}: not a body part", where_(child))));
        }
    })
}

pub(crate) fn profile(shape: &str, parameter: Option<f64>, component: &OrkComponent) -> Result<Profile> {
    let family = match shape {
        "conical" => NoseShape::Conical,
        "ogive" => NoseShape::Ogive,
        "ellipsoid" => NoseShape::Elliptical,
        "power" => NoseShape::PowerSeries,
        "parabolic" => NoseShape::ParabolicSeries,
        "haack" => NoseShape::Haack,
        other => {
            return Err(HprError::Unsupported(format!(
                "{}: expected a shape conical, ogive, ellipsoid, power, parabolic or haack, found `{other}`",
                where_(component)
            )))
        }
    };
    let parameter = match family {
        NoseShape::Conical | NoseShape::Elliptical => None,
        _ => parameter,
    };
    match Profile::new(family, parameter) {
        Ok(profile) => Ok(profile),
        // OpenRocket accepts the ends of its sliders: an ogive of parameter 0 is a cone, a power
        // series of exponent 0 is a cylinder (flown with the smallest exponent hpr takes).
        Err(_) if family == NoseShape::Ogive && parameter.is_some_and(|p| p <= 0.0) => {
            Profile::new(NoseShape::Conical, None)
        }
        Err(_) if family == NoseShape::PowerSeries && parameter.is_some_and(|p| p <= 0.0) => {
            Profile::new(NoseShape::PowerSeries, Some(1e-3))
        }
        Err(error) => Err(HprError::invalid(format!("{}: {error}", where_(component)))),
    }
}
