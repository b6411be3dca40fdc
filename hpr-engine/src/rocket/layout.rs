//! Where every part of a design is: body parts end to end from the nose tip, attached parts
//! placed along their parent; each part's checks of its own dimensions.

use hpr_api::{HprError, Result};

use super::component::{Component, ComponentKind, Position, Repeat};
use super::design::Design;
use super::stages::Beside;
use crate::aero::body::BodySection;
use crate::aero::fin_geometry::FinGeometry;

/// Where every part is.
pub(crate) struct Layout {
    pub extents_m: Vec<(f64, f64)>,
    /// Each attached part's placement, its offset and the point on its parent it is taken from,
    /// m (see [`super::Repeat::instance_m`]); zeros for a body part.
    pub anchors_m: Vec<(f64, f64)>,
    pub sections: Vec<(usize, BodySection)>,
    /// The body parts of the stages flown beside the stack (boosters, pods), each copy's own
    /// outline: not part of the stack's, whose drag and lift they add to.
    pub side_sections: Vec<(usize, BodySection)>,
    /// For each component, where the stage it belongs to sits beside the stack (`None` for the
    /// stack's own parts).
    pub beside: Vec<Option<Beside>>,
    /// For each component: the radius of the body part it is (or is on) at its position, and
    /// that body part's inner radius (0 for a solid part).
    pub body_radius_m: Vec<f64>,
    pub inner_radius_m: Vec<f64>,
    pub length_m: f64,
    pub max_radius_m: f64,
}

pub(crate) fn label(component: &Component, index: usize) -> String {
    if component.name.is_empty() {
        format!("{} {index}", component.kind.label())
    } else {
        format!("{} `{}`", component.kind.label(), component.name)
    }
}

/// The length an attached part takes along its parent.
pub(crate) fn attached_length(kind: &ComponentKind, geometry: Option<&FinGeometry>) -> f64 {
    match kind {
        ComponentKind::FinSet(_) => geometry.map_or(0.0, |g| g.root_chord_m),
        ComponentKind::TubeFinSet(t) => t.length_m,
        ComponentKind::InnerTube(t) => t.length_m,
        ComponentKind::Ring(r) => r.length_m,
        ComponentKind::LaunchLug(l) => l.length_m,
        ComponentKind::RailButton(b) => b.outer_diameter_m,
        ComponentKind::Mass(m) => m.packed_length_m,
        _ => 0.0,
    }
}

/// What a design is flown as: a whole rocket, or one of the bodies a staged flight splits it
/// into (checked as a whole already, whose parts may reach into the stage below or above).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Piece {
    /// A rocket as designed.
    Whole,
    /// The stack of a staged rocket's upper stages, flown on after a separation.
    Stack,
    /// A stage that dropped away, whose first part may be a body tube or a transition.
    Dropped,
}

impl Layout {
    /// Places every part of `design`, flown as `piece`, and checks each lies on the rocket.
    pub fn new(design: &Design, piece: Piece) -> Result<Self> {
        let layout = Self::placed(design, piece)?;
        let fraction = if design.unchecked.placement { UNCHECKED_OUTSIDE_FRACTION } else { OUTSIDE_FRACTION };
        if let Some(&(i, front_m, aft_m)) = layout.outside(design, piece, fraction).first() {
            return Err(HprError::invalid(format!(
                "the {} must be on the rocket, which runs {:.3} m from the nose tip, got it from {front_m:.3} to {aft_m:.3} m",
                label(&design.components[i], i),
                layout.length_m
            )));
        }
        Ok(layout)
    }

    /// The parts (index, front and aft end, m) lying `fraction` of the rocket's length or more
    /// ahead of its nose tip or behind its aft end. A part may overhang its body part or even lie
    /// just past the rocket's end (OpenRocket flies both, and real designs hold rings a few
    /// millimetres past the aft end), but one a tenth of the rocket's length or more outside is
    /// on no rocket. A staged flight's bodies are parts of a rocket checked whole, and a
    /// bulkhead of one stage may sit in the coupler of the next.
    fn outside(&self, design: &Design, piece: Piece, fraction: f64) -> Vec<(usize, f64, f64)> {
        if piece != Piece::Whole {
            return Vec::new();
        }
        let slack_m = fraction * self.length_m;
        design
            .components
            .iter()
            .enumerate()
            .filter(|(i, c)| self.beside[*i].is_none() && !c.kind.is_body())
            .flat_map(|(i, c)| {
                // Each instance of a repeat is a part on its own: its first lies furthest
                // forward, its last furthest aft.
                let repeat = c.kind.repeat();
                let ends = if repeat.count > 1 {
                    repeat.ends_m(self.anchors_m[i], attached_length(&c.kind, None))
                } else {
                    [self.extents_m[i]; 2]
                };
                ends.into_iter().map(move |(front_m, aft_m)| (i, front_m, aft_m))
            })
            .filter(|&(_, front_m, aft_m)| aft_m < -slack_m || front_m > self.length_m + slack_m)
            .collect()
    }

    /// Places every part of `design`, flown as `piece`.
    fn placed(design: &Design, piece: Piece) -> Result<Self> {
        let dropped = piece == Piece::Dropped;
        let radius = design.diameter_m / 2.0;
        let n = design.components.len();
        let mut extents = vec![(0.0, 0.0); n];
        let mut anchors = vec![(0.0, 0.0); n];
        let mut sections = Vec::new();
        let mut body_radius = vec![0.0; n];
        let mut inner_radius = vec![0.0; n];
        let mut cursor = 0.0;
        let mut previous_aft_radius = radius;
        let mut max_radius: f64 = 0.0;
        let beside = beside_of(design);
        let mut side_sections = Vec::new();
        // A beside stage's body parts run from its own forward end, one after another.
        let (mut side_cursor, mut side_previous_aft_radius) = (0.0, radius);
        match design.components.first() {
            Some(Component { kind: ComponentKind::Nose(_), .. }) => {}
            Some(other) if !(dropped && other.kind.is_body()) => {
                return Err(HprError::invalid(format!(
                    "a rocket's first part must be its nose, got the {}",
                    label(other, 0)
                )))
            }
            _ => {}
        }
        for (i, c) in design.components.iter().enumerate() {
            let name = label(c, i);
            let side = beside[i];
            let starts_side = side.is_some() && (i == 0 || beside[i - 1] != side || starts_stage(design, i));
            if c.kind.is_body() {
                if let (Some(b), true) = (side, starts_side) {
                    side_cursor = b.forward_end_m;
                    side_previous_aft_radius = radius;
                }
                let (cursor_here, previous_aft_here) = if side.is_some() {
                    (side_cursor, side_previous_aft_radius)
                } else {
                    (cursor, previous_aft_radius)
                };
                let roughness_m = match &c.kind {
                    ComponentKind::Nose(x) => x.roughness_m,
                    ComponentKind::BodyTube(x) => x.roughness_m,
                    ComponentKind::Transition(x) => x.roughness_m,
                    _ => 0.0,
                };
                hpr_api::require_non_negative(&format!("the {name}'s surface roughness"), roughness_m, "m")?;
                if c.parent.is_some() {
                    return Err(HprError::invalid(format!(
                        "the {name} is a body part and has no parent, got parent {}",
                        c.parent.map_or_else(|| "none".to_string(), |p| p.to_string())
                    )));
                }
                let (section, inner) = match &c.kind {
                    ComponentKind::Nose(nose) => {
                        if i != 0 && !starts_side {
                            return Err(HprError::invalid(format!(
                                "a rocket has one nose, at the front, got another: the {name}"
                            )));
                        }
                        nose.profile.check()?;
                        hpr_api::require_positive(&format!("the {name}'s length"), nose.length_m, "m")?;
                        let r = nose.base_radius_m.unwrap_or(radius);
                        hpr_api::require_positive(&format!("the {name}'s base radius"), r, "m")?;
                        check_wall(&name, nose.wall_m, r)?;
                        let section = BodySection {
                            x_fore_m: cursor_here,
                            length_m: nose.length_m,
                            r_fore_m: 0.0,
                            r_aft_m: r,
                            profile: Some(nose.profile),
                        };
                        (section, nose.wall_m.map_or(0.0, |w| r - w))
                    }
                    ComponentKind::BodyTube(tube) => {
                        hpr_api::require_positive(&format!("the {name}'s length"), tube.length_m, "m")?;
                        let r = tube.outer_radius_m.unwrap_or(previous_aft_here);
                        hpr_api::require_positive(&format!("the {name}'s radius"), r, "m")?;
                        check_wall(&name, Some(tube.wall_m), r)?;
                        let section = BodySection {
                            x_fore_m: cursor_here,
                            length_m: tube.length_m,
                            r_fore_m: r,
                            r_aft_m: r,
                            profile: None,
                        };
                        (section, r - tube.wall_m)
                    }
                    ComponentKind::Transition(t) => {
                        t.profile.check()?;
                        hpr_api::require_positive(&format!("the {name}'s length"), t.length_m, "m")?;
                        let fore = t.fore_radius_m.unwrap_or(previous_aft_here);
                        hpr_api::require_non_negative(&format!("the {name}'s fore radius"), fore, "m")?;
                        hpr_api::require_non_negative(&format!("the {name}'s aft radius"), t.aft_radius_m, "m")?;
                        if fore.max(t.aft_radius_m) <= 0.0 {
                            return Err(HprError::invalid(format!(
                                "the {name} needs one end wider than zero, got 0 m and 0 m"
                            )));
                        }
                        check_wall(&name, t.wall_m, fore.max(t.aft_radius_m))?;
                        let section = BodySection {
                            x_fore_m: cursor_here,
                            length_m: t.length_m,
                            r_fore_m: fore,
                            r_aft_m: t.aft_radius_m,
                            profile: Some(t.profile),
                        };
                        (section, t.wall_m.map_or(0.0, |w| (fore.min(t.aft_radius_m) - w).max(0.0)))
                    }
                    _ => unreachable!("is_body covers the three body kinds"),
                };
                extents[i] = (cursor_here, cursor_here + section.length_m);
                body_radius[i] = section.r_fore_m.max(section.r_aft_m);
                inner_radius[i] = inner;
                if side.is_some() {
                    side_cursor += section.length_m;
                    side_previous_aft_radius = section.r_aft_m;
                    side_sections.push((i, section));
                    continue;
                }
                max_radius = max_radius.max(body_radius[i]);
                cursor += section.length_m;
                previous_aft_radius = section.r_aft_m;
                sections.push((i, section));
            } else {
                let parent = match c.parent {
                    Some(p) if p < i && design.components[p].kind.is_body() => p,
                    Some(p) => {
                        return Err(HprError::invalid(format!(
                            "the {name} must be on or in a body part added before it, got parent {p}"
                        )))
                    }
                    None => {
                        return Err(HprError::invalid(format!(
                            "the {name} must be on or in a body part, got no parent"
                        )))
                    }
                };
                let geometry = match &c.kind {
                    ComponentKind::FinSet(f) => Some(FinGeometry::new(&f.planform)?),
                    _ => None,
                };
                let length = attached_length(&c.kind, geometry.as_ref());
                let (p_fore, p_aft) = extents[parent];
                let placement = match &c.kind {
                    ComponentKind::FinSet(f) => f.placement,
                    ComponentKind::TubeFinSet(t) => t.placement,
                    ComponentKind::InnerTube(t) => t.placement,
                    ComponentKind::Ring(r) => r.placement,
                    ComponentKind::LaunchLug(l) => l.placement,
                    ComponentKind::RailButton(b) => b.placement,
                    ComponentKind::Mass(m) => m.placement,
                    _ => unreachable!("body kinds are handled above"),
                };
                hpr_api::require_finite(&format!("the {name}'s offset"), placement.offset_m, "m")?;
                let from_m = match placement.position {
                    Position::Top => p_fore,
                    Position::Middle => 0.5 * (p_fore + p_aft) - 0.5 * length,
                    Position::Bottom => p_aft - length,
                    Position::After => p_aft,
                    Position::FromNoseTip => 0.0,
                };
                let top = placement.offset_m + from_m;
                anchors[i] = (placement.offset_m, from_m);
                // A repeat reaches from its first instance's forward end to its last's aft end.
                let repeat = c.kind.repeat();
                check_repeat(&name, repeat)?;
                extents[i] = (top, repeat.ends_m(anchors[i], length)[1].1);
                body_radius[i] = radius_along(&sections, &side_sections, (parent, p_fore, p_aft), top, length, radius);
                inner_radius[i] = inner_radius[parent];
            }
        }
        Ok(Self {
            extents_m: extents,
            anchors_m: anchors,
            sections,
            side_sections,
            beside,
            body_radius_m: body_radius,
            inner_radius_m: inner_radius,
            length_m: cursor,
            max_radius_m: max_radius,
        })
    }
}

impl Layout {
    /// The radius of the body part component `i` is on, at the middle of the instance of it
    /// whose forward end is at `fore_m` (an instance of a repeat may sit where the body narrows).
    pub fn radius_at_instance_m(&self, design: &Design, i: usize, fore_m: f64, length_m: f64) -> f64 {
        let radius = design.diameter_m / 2.0;
        match design.components[i].parent {
            Some(p) => {
                let (p_fore, p_aft) = self.extents_m[p];
                radius_along(&self.sections, &self.side_sections, (p, p_fore, p_aft), fore_m, length_m, radius)
            }
            None => self.body_radius_m[i],
        }
    }
}

/// The radius of body part `parent` (running from `p_fore` to `p_aft`) at the middle of a part
/// from `fore_m` of `length_m`, clamped to the body part; `radius` when it has no outline.
fn radius_along(
    sections: &[(usize, BodySection)],
    side_sections: &[(usize, BodySection)],
    (parent, p_fore, p_aft): (usize, f64, f64),
    fore_m: f64,
    length_m: f64,
    radius: f64,
) -> f64 {
    let section = sections.iter().chain(side_sections).find(|(k, _)| *k == parent).map(|(_, s)| s);
    let at = (fore_m + 0.5 * length_m - p_fore).clamp(0.0, p_aft - p_fore);
    section.map_or(radius, |s| s.radius_at(at))
}

/// Refuses a repeat of no instances, of more than [`Repeat::MAX_COUNT`], or whose spacing is
/// not a distance aft.
fn check_repeat(name: &str, repeat: Repeat) -> Result<()> {
    if repeat.count == 0 || repeat.count > Repeat::MAX_COUNT {
        return Err(HprError::invalid(format!(
            "the {name}'s repeat count must be 1 to {}, got {}",
            Repeat::MAX_COUNT,
            repeat.count
        )));
    }
    hpr_api::require_non_negative(&format!("the {name}'s repeat spacing"), repeat.spacing_m, "m")?;
    Ok(())
}

/// For each component, the placement of the beside stage it is in, if it is in one.
pub(crate) fn beside_of(design: &Design) -> Vec<Option<Beside>> {
    let n = design.components.len();
    let mut out = vec![None; n];
    for (s, stage) in design.stages.iter().enumerate() {
        let end = design.stages.get(s + 1).map_or(n, |next| next.first_component).min(n);
        for slot in out.iter_mut().take(end).skip(stage.first_component) {
            *slot = stage.beside;
        }
    }
    out
}

/// True when component `i` is the first of a stage.
fn starts_stage(design: &Design, i: usize) -> bool {
    design.stages.iter().any(|s| s.first_component == i)
}

/// How far outside the rocket a part may lie, as a fraction of the rocket's length.
const OUTSIDE_FRACTION: f64 = 0.1;

/// How far outside it a part may lie when the design file's program does not check
/// ([`crate::rocket::Unchecked::placement`]): a part a whole rocket's length away is not a
/// misplaced part of this rocket.
const UNCHECKED_OUTSIDE_FRACTION: f64 = 1.0;

/// The parts of `design` placed outside the rocket by more than hpr's own check allows, each as
/// its label and its place (what [`crate::rocket::Unchecked::placement`] lets a reader fly).
pub fn parts_off_the_rocket(design: &Design) -> Result<Vec<String>> {
    let layout = Layout::placed(design, Piece::Whole)?;
    Ok(layout
        .outside(design, Piece::Whole, OUTSIDE_FRACTION)
        .into_iter()
        .map(|(i, front_m, aft_m)| {
            format!(
                "the {} lies from {front_m:.3} to {aft_m:.3} m aft of the nose tip, on a rocket {:.3} m long",
                label(&design.components[i], i),
                layout.length_m
            )
        })
        .collect())
}

/// The parts outside the body (fins, tube fins, lugs, buttons) that reach more than a
/// millimetre past the body part they stand on, each as a sentence. OpenRocket draws such an
/// overhang and flies it (a fin root longer than its tube), and so does hpr, as placed; it is
/// seldom what was meant, so a reader notes it.
pub fn parts_past_their_body_part(design: &Design) -> Result<Vec<String>> {
    let layout = Layout::placed(design, Piece::Whole)?;
    let outside = |kind: &ComponentKind| {
        matches!(
            kind,
            ComponentKind::FinSet(_)
                | ComponentKind::TubeFinSet(_)
                | ComponentKind::LaunchLug(_)
                | ComponentKind::RailButton(_)
        )
    };
    Ok(design
        .components
        .iter()
        .enumerate()
        .filter(|(i, c)| layout.beside[*i].is_none() && outside(&c.kind))
        .filter_map(|(i, c)| {
            let parent = c.parent?;
            let ((fore_m, aft_m), (p_fore_m, p_aft_m)) = (layout.extents_m[i], layout.extents_m[parent]);
            let past_m = (p_fore_m - fore_m).max(aft_m - p_aft_m);
            (past_m > OVERHANG_NOTED_M).then(|| {
                format!(
                    "the {} reaches {past_m:.3} m past the {} it stands on: flown as placed, as OpenRocket flies it",
                    label(c, i),
                    label(&design.components[parent], parent)
                )
            })
        })
        .collect())
}

/// How far a part outside the body may reach past its body part before a reader notes it, m:
/// past a file's rounding, short of any overhang one would draw.
const OVERHANG_NOTED_M: f64 = 1e-3;

fn check_wall(name: &str, wall_m: Option<f64>, radius_m: f64) -> Result<()> {
    if let Some(wall) = wall_m {
        if !(wall.is_finite() && wall > 0.0 && wall < radius_m) {
            return Err(HprError::invalid(format!(
                "the {name}'s wall must be above zero and thinner than its radius of {radius_m} m, got {wall} m"
            )));
        }
    }
    Ok(())
}
