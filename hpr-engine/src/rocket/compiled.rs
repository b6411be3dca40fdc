//! The rocket made ready to fly: positions resolved, geometry integrated, the structure's mass
//! summed, once each time the design changes, so the flight's many questions are cheap.

use std::f64::consts::PI;

use hpr_api::{HprError, Result};

use super::component::ComponentKind;
use super::design::{Design, MountedMotor};
use super::layout::{attached_length, label, Layout, Piece};
use super::structure::structure_mass;
use crate::aero::body::{BodyIntegrals, BodySection};
use crate::aero::cross_flow::CrossFlowDamping;
use crate::aero::drag::{BodyDrag, BodyPressure, DragBuildUp, FinDrag, ProtrusionDrag, RoughFrictions};
use crate::aero::fin_geometry::FinGeometry;
use crate::aero::fins::FinSetAero;
use crate::aero::nose_pressure::NosePressure;
use crate::aero::tube_fins::TubeFinAero;
use crate::airframe::RailGuides;
use crate::mass::MassElement;
use crate::motor::Motor;

/// One body part, placed.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CompiledBody {
    pub component: usize,
    pub section: BodySection,
    pub integrals: BodyIntegrals,
    /// Barrowman's slope on the reference area, per rad, and centre of pressure, m.
    pub cn_alpha_per_rad: f64,
    pub cp_m: f64,
}

/// A motor (or a cluster of them), placed.
#[derive(Debug, Clone)]
pub(crate) struct CompiledMotor {
    pub motor: Motor,
    pub count: u32,
    pub cluster_radius_m: f64,
    pub forward_end_m: f64,
    pub nozzle_m: f64,
    /// When it lights, s since launch (its own clock is this much behind the flight's).
    pub ignition_s: f64,
}

/// Everything the flight asks, made once.
#[derive(Debug, Clone)]
pub(crate) struct Compiled {
    pub reference_diameter_m: f64,
    pub reference_area_m2: f64,
    pub length_m: f64,
    /// Each component's forward and aft ends aft of the nose tip, m.
    pub extents_m: Vec<(f64, f64)>,
    /// Each attached part's placement (see [`super::Repeat::instance_m`]).
    pub anchors_m: Vec<(f64, f64)>,
    pub bodies: Vec<CompiledBody>,
    /// The body parts of the stages flown beside the stack, every copy's lift and areas summed
    /// (see [`super::stages::Beside`]).
    pub side_bodies: Vec<CompiledBody>,
    pub fins: Vec<FinSetAero>,
    pub tube_fins: Vec<TubeFinAero>,
    /// The structure without motors, after every override.
    pub structure: MassElement,
    pub motors: Vec<CompiledMotor>,
    pub drag: DragBuildUp,
    /// The drag build-up's roughness-limited friction per roughness, worked out once.
    pub rough_frictions: RoughFrictions,
    pub rail_guides: RailGuides,
    /// The body's cross-flow pitch damping: flown for a stage that dropped away (empty for
    /// any other piece).
    pub cross_flow: CrossFlowDamping,
}

impl Compiled {
    /// Resolves and checks a design, flown as `piece` (a stage flown on its own after it has
    /// dropped away need not begin with a nose).
    pub fn new(design: &Design, piece: Piece) -> Result<Self> {
        let layout = Layout::new(design, piece)?;
        let reference_diameter_m = 2.0 * layout.max_radius_m;
        let reference_area_m2 = PI * layout.max_radius_m.powi(2);
        let mut bodies = Vec::new();
        for (index, section) in &layout.sections {
            let integrals = section.integrals();
            bodies.push(CompiledBody {
                component: *index,
                cn_alpha_per_rad: section.cn_alpha_per_rad(reference_area_m2),
                cp_m: section.cp_m(integrals.volume_m3),
                section: section.clone(),
                integrals,
            });
        }
        // A stage flown alone after it dropped away faces the flow with its open front, which
        // lifts as a nose of no length would.
        if let (Piece::Dropped, Some(first)) = (piece, bodies.first_mut()) {
            if first.section.r_fore_m > 0.0 {
                let (cn, cp) = first.section.blunt_front_lift(first.integrals.volume_m3, reference_area_m2);
                first.cn_alpha_per_rad = cn;
                first.cp_m = cp;
            }
        }
        let side_bodies: Vec<CompiledBody> = layout
            .side_sections
            .iter()
            .map(|(index, section)| {
                let copies = layout.beside[*index].map_or(1.0, |b| f64::from(b.count));
                let integrals = section.integrals();
                CompiledBody {
                    component: *index,
                    cn_alpha_per_rad: copies * section.cn_alpha_per_rad(reference_area_m2),
                    cp_m: section.cp_m(integrals.volume_m3),
                    section: section.clone(),
                    integrals: BodyIntegrals {
                        volume_m3: copies * integrals.volume_m3,
                        plan_area_m2: copies * integrals.plan_area_m2,
                        plan_centroid_m: integrals.plan_centroid_m,
                        wetted_area_m2: copies * integrals.wetted_area_m2,
                    },
                }
            })
            .collect();
        let fins = fin_sets(design, &layout)?;
        let tube_fins = tube_fin_sets(design, &layout)?;
        let structure = structure_mass(design, &layout, &fins)?;
        let motors = place_motors(design, &layout)?;
        let mut drag = drag_build_up(design, &layout, &bodies, &fins, &motors, reference_area_m2);
        add_side_drag(&mut drag, design, &layout, &side_bodies);
        let rough_frictions = drag.rough_frictions();
        let rail_guides = rail_guides(design, &layout);
        // A dropped stage turns over fast where its fins are small: its own cross-flow drag is
        // what slows that (crate::aero::cross_flow). The other pieces fly as before.
        let cross_flow = if piece == Piece::Dropped {
            CrossFlowDamping::new(bodies.iter().map(|b| (&b.section, 1.0)).chain(
                layout.side_sections.iter().map(|(i, s)| (s, layout.beside[*i].map_or(1.0, |b| f64::from(b.count)))),
            ))
        } else {
            CrossFlowDamping::default()
        };
        Ok(Self {
            reference_diameter_m,
            reference_area_m2,
            length_m: layout.length_m,
            extents_m: layout.extents_m,
            anchors_m: layout.anchors_m,
            bodies,
            side_bodies,
            fins,
            tube_fins,
            structure,
            motors,
            drag,
            rough_frictions,
            rail_guides,
            cross_flow,
        })
    }

    /// The motors' mass, mass flow and total thrust at `time_s` since launch (the thrust summed
    /// as [`crate::airframe::Airframe::thrust_n`] sums it).
    pub fn motors_mass(&self, time_s: f64) -> Result<(MassElement, f64, f64)> {
        let mut total = MassElement::ZERO;
        let mut flow = 0.0;
        let mut thrust_n = 0.0;
        for m in &self.motors {
            let state = m.motor.state(time_s - m.ignition_s)?;
            let n = f64::from(m.count);
            let offset2 = m.cluster_radius_m * m.cluster_radius_m;
            let motor = MassElement {
                mass_kg: n * state.mass_kg,
                cg_m: m.forward_end_m + state.cg_from_forward_end_m,
                inertia_axial_kg_m2: n * (state.inertia_axial_kg_m2 + state.mass_kg * offset2),
                inertia_transverse_kg_m2: n * (state.inertia_transverse_kg_m2 + 0.5 * state.mass_kg * offset2),
            };
            total = MassElement::sum([total, motor]);
            flow += n * state.mass_flow_kg_s;
            thrust_n += n * state.thrust_n;
        }
        Ok((total, flow, thrust_n))
    }
}

fn fin_sets(design: &Design, layout: &Layout) -> Result<Vec<FinSetAero>> {
    let mut out = Vec::new();
    for (i, c) in design.components.iter().enumerate() {
        let ComponentKind::FinSet(f) = &c.kind else { continue };
        let name = label(c, i);
        if f.count == 0 {
            return Err(HprError::invalid(format!("the {name} needs at least one fin, got 0")));
        }
        hpr_api::require_positive(&format!("the {name}'s thickness"), f.thickness_m, "m")?;
        hpr_api::require_finite(&format!("the {name}'s cant"), f.cant_rad, "rad")?;
        // A fin thicker than its root chord is a block, which flies (OpenRocket flies such
        // airbrake blocks with a warning): the builder refuses one for hand-built rockets, a
        // design read from a file may hold one.
        let geometry = FinGeometry::new(&f.planform)?;
        // A beside stage's fins fly on each of its copies.
        let copies = layout.beside[i].map_or(1, |b| b.count.max(1));
        out.push(FinSetAero::new(
            geometry,
            f.count * copies,
            layout.body_radius_m[i],
            layout.extents_m[i].0,
            f.cant_rad,
            f.lift_slope_2d_per_rad.unwrap_or(2.0 * PI),
        ));
    }
    Ok(out)
}

fn tube_fin_sets(design: &Design, layout: &Layout) -> Result<Vec<TubeFinAero>> {
    let mut out = Vec::new();
    for (i, c) in design.components.iter().enumerate() {
        let ComponentKind::TubeFinSet(t) = &c.kind else { continue };
        let name = label(c, i);
        if t.count == 0 {
            return Err(HprError::invalid(format!("the {name} needs at least one tube, got 0")));
        }
        hpr_api::require_positive(&format!("the {name}'s length"), t.length_m, "m")?;
        hpr_api::require_positive(&format!("the {name}'s radius"), t.outer_radius_m, "m")?;
        if !(t.wall_m > 0.0 && t.wall_m < t.outer_radius_m) {
            return Err(HprError::invalid(format!(
                "the {name}'s wall must be above zero and thinner than its radius of {} m, got {} m",
                t.outer_radius_m, t.wall_m
            )));
        }
        let copies = layout.beside[i].map_or(1, |b| b.count.max(1));
        out.push(TubeFinAero {
            count: t.count * copies,
            outer_radius_m: t.outer_radius_m,
            length_m: t.length_m,
            x_fore_m: layout.extents_m[i].0,
        });
    }
    Ok(out)
}

fn place_motors(design: &Design, layout: &Layout) -> Result<Vec<CompiledMotor>> {
    // A motor whose ignition waits on a stage not added yet lights at launch until the stage is
    // there: the flight works the times out again and refuses what it cannot fly.
    let ignitions_s = super::staging::ignition_times_s(design).unwrap_or_else(|_| vec![0.0; design.motors.len()]);
    design
        .motors
        .iter()
        .enumerate()
        .map(|(k, MountedMotor { mount, motor, nozzle_m, .. })| {
            let Some(mount_part) = design.components.get(*mount) else {
                return Err(HprError::invalid(format!(
                    "motor {k} must be in a motor tube, got component {mount}, which does not exist (the rocket has {} components, 0 to {})",
                    design.components.len(),
                    design.components.len().saturating_sub(1)
                )));
            };
            let ComponentKind::InnerTube(tube) = &mount_part.kind else {
                return Err(HprError::invalid(format!(
                    "motor {k} must be in a motor tube, got component {mount}, which is not an inner tube"
                )));
            };
            // A mount flies its cluster_count of one motor: a second motor named for it would
            // fly beside the first in a bore that holds one.
            let sharing = design.motors.iter().filter(|other| other.mount == *mount).count();
            if sharing > 1 {
                return Err(HprError::invalid(format!(
                    "motor {k} must have its motor tube to itself (a cluster is one motor with the mount's cluster_count), got {sharing} motors in component {mount}"
                )));
            }
            if let Some(delay_s) = motor.delay_s() {
                hpr_api::require_non_negative(&format!("motor {k}'s ejection delay"), delay_s, "s")?;
            }
            let Some(mm) = tube.motor_mount else {
                return Err(HprError::invalid(format!(
                    "motor {k} must be in a motor tube, got an inner tube that is not a motor mount"
                )));
            };
            // A motor wider than its bore is let through only from a file whose program flies it
            // (the design's `unchecked.motor_fit`), and never one wider than the rocket.
            if design.unchecked.motor_fit && motor.diameter_m() / 2.0 > layout.max_radius_m + 1e-4 {
                return Err(HprError::invalid(format!(
                    "motor {k} ({}) must be no wider than the rocket's widest body of {} m, got a diameter of {} m",
                    motor.designation(),
                    2.0 * layout.max_radius_m,
                    motor.diameter_m()
                )));
            }
            if !design.unchecked.motor_fit && motor.diameter_m() / 2.0 > tube.inner_radius_m + 1e-4 {
                return Err(HprError::invalid(format!(
                    "motor {k} ({}) must fit its motor tube's bore of {} m, got a diameter of {} m",
                    motor.designation(),
                    2.0 * tube.inner_radius_m,
                    motor.diameter_m()
                )));
            }
            let nozzle = match nozzle_m {
                Some(x) => hpr_api::require_finite(&format!("motor {k}'s nozzle position"), *x, "m")?,
                None => layout.extents_m[*mount].1 + mm.overhang_m,
            };
            // A motor of a beside stage flies in each copy, on the copy's axis (a cluster there
            // spread round it: its radius and the copy's added in quadrature, as the mean of the
            // parallel-axis terms over the roll angle has them).
            let beside = layout.beside[*mount];
            let copies = beside.map_or(1, |b| b.count.max(1));
            let cluster_radius_m = beside.map_or(mm.cluster_radius_m, |b| b.radial_m.hypot(mm.cluster_radius_m));
            Ok(CompiledMotor {
                motor: motor.clone(),
                count: mm.cluster_count * copies,
                cluster_radius_m,
                forward_end_m: nozzle - motor.length_m(),
                nozzle_m: nozzle,
                ignition_s: ignitions_s[k],
            })
        })
        .collect()
}

fn drag_build_up(
    design: &Design,
    layout: &Layout,
    bodies: &[CompiledBody],
    fins: &[FinSetAero],
    motors: &[CompiledMotor],
    reference_area_m2: f64,
) -> DragBuildUp {
    let mut out = DragBuildUp {
        reference_area_m2,
        length_m: layout.length_m,
        max_radius_m: layout.max_radius_m,
        base_model: design.base_drag,
        ..Default::default()
    };
    // A body part that overrides its subcomponents' drag takes theirs too.
    let covered = |k: usize| {
        design.components[k].parent.is_some_and(|p| {
            let o = &design.components[p].overrides;
            o.overrides_subcomponents && o.cd.is_some()
        })
    };
    // A stage flown alone after it dropped may begin with a tube: its open front faces the
    // flow as a forward step (a nose's front is a point, and adds none).
    if let Some(first) = bodies.first() {
        let front = PI * first.section.r_fore_m.powi(2);
        if front > 1e-12 {
            out.steps_m2.push(front);
        }
    }
    for (n, body) in bodies.iter().enumerate() {
        let c = &design.components[body.component];
        let s = &body.section;
        let (a_fore, a_aft) = (PI * s.r_fore_m.powi(2), PI * s.r_aft_m.powi(2));
        let pressure = if s.profile.is_none() || (a_aft - a_fore).abs() < 1e-15 {
            BodyPressure::None
        } else if let (ComponentKind::Nose(_), Some(profile)) = (&c.kind, s.profile) {
            let model = NosePressure::new(profile, s.length_m, s.r_aft_m, s.aft_slope_rad().abs());
            BodyPressure::Nose { model, area_m2: a_aft - a_fore }
        } else if let (true, Some(profile)) = (a_aft > a_fore, s.profile) {
            // A shoulder's pressure drag is a nose's on the area it adds (Niskanen 2013, §3.4.3),
            // its cone the one rising from the fore to the aft radius over its length.
            let model = NosePressure::new(profile, s.length_m, s.r_aft_m - s.r_fore_m, s.aft_slope_rad().abs());
            BodyPressure::Nose { model, area_m2: a_aft - a_fore }
        } else {
            let drop = 2.0 * (s.r_fore_m - s.r_aft_m);
            BodyPressure::Boattail { area_m2: a_fore - a_aft, length_over_height: s.length_m / drop }
        };
        let roughness_m = match &c.kind {
            ComponentKind::Nose(x) => x.roughness_m,
            ComponentKind::BodyTube(x) => x.roughness_m,
            ComponentKind::Transition(x) => x.roughness_m,
            _ => super::component::REGULAR_PAINT_ROUGHNESS_M,
        };
        out.bodies.push(BodyDrag {
            wetted_area_m2: body.integrals.wetted_area_m2,
            roughness_m,
            pressure,
            cd_override: c.overrides.cd,
        });
        if let Some(next) = bodies.get(n + 1) {
            let step = PI * (next.section.r_fore_m.powi(2) - s.r_aft_m.powi(2));
            if step.abs() > 1e-12 {
                out.steps_m2.push(step);
            }
        } else {
            out.base_area_m2 = a_aft;
        }
    }
    let mut fin_index = 0;
    for (i, c) in design.components.iter().enumerate() {
        let override_cd = if covered(i) { Some(0.0) } else { c.overrides.cd };
        match &c.kind {
            ComponentKind::FinSet(f) => {
                let aero = &fins[fin_index];
                fin_index += 1;
                let g = &aero.geometry;
                let n = f64::from(aero.count);
                out.fins.push(FinDrag {
                    wetted_area_m2: 2.0 * n * g.area_m2,
                    roughness_m: f.roughness_m,
                    thickness_over_chord: f.thickness_m / g.mac_length_m,
                    leading_edge_sweep_rad: g.leading_edge_sweep_rad,
                    frontal_area_m2: n * f.thickness_m * g.span_m,
                    cross_section: f.cross_section,
                    cd_override: override_cd,
                });
            }
            ComponentKind::TubeFinSet(t) => {
                // Each tube's wall: friction inside and out, its edges as a square fin's.
                let copies = layout.beside[i].map_or(1.0, |b| f64::from(b.count));
                let n = copies * f64::from(t.count);
                let (outer, inner) = (t.outer_radius_m, t.outer_radius_m - t.wall_m);
                out.fins.push(FinDrag {
                    wetted_area_m2: n * 2.0 * PI * (outer + inner) * t.length_m,
                    roughness_m: t.roughness_m,
                    thickness_over_chord: t.wall_m / t.length_m,
                    leading_edge_sweep_rad: 0.0,
                    frontal_area_m2: n * PI * (outer * outer - inner * inner),
                    cross_section: super::component::CrossSection::Square,
                    cd_override: override_cd,
                });
            }
            ComponentKind::LaunchLug(l) => out.protrusions.push(ProtrusionDrag {
                outer_radius_m: l.outer_radius_m,
                inner_radius_m: l.inner_radius_m,
                length_m: l.length_m,
                roughness_m: super::component::REGULAR_PAINT_ROUGHNESS_M,
                cd_override: override_cd,
                count: c.kind.repeat().count,
            }),
            ComponentKind::RailButton(b) => out.protrusions.push(ProtrusionDrag {
                outer_radius_m: 0.5 * b.outer_diameter_m,
                inner_radius_m: 0.0,
                length_m: b.outer_diameter_m,
                roughness_m: super::component::REGULAR_PAINT_ROUGHNESS_M,
                cd_override: override_cd,
                count: c.kind.repeat().count,
            }),
            _ => {}
        }
    }
    out.motor_area_m2 = motors.iter().map(|m| f64::from(m.count) * PI * (0.5 * m.motor.diameter_m()).powi(2)).sum();
    out
}

/// The drag of the beside stages' bodies, every copy's: each body part's friction and nose or
/// shoulder pressure as the stack's parts have them (on the stack's Reynolds length and form
/// factor), a forward-facing front where a copy begins with a tube, and each copy's aft end
/// added to the base (its motors' area taken off it while they burn, as the stack's are).
fn add_side_drag(out: &mut DragBuildUp, design: &Design, layout: &Layout, side_bodies: &[CompiledBody]) {
    for (n, body) in side_bodies.iter().enumerate() {
        let c = &design.components[body.component];
        let copies = layout.beside[body.component].map_or(1.0, |b| f64::from(b.count));
        let s = &body.section;
        let (a_fore, a_aft) = (PI * s.r_fore_m.powi(2), PI * s.r_aft_m.powi(2));
        let first = n == 0 || layout.beside[side_bodies[n - 1].component] != layout.beside[body.component];
        let last =
            side_bodies.get(n + 1).is_none_or(|next| layout.beside[next.component] != layout.beside[body.component]);
        if first && a_fore > 1e-12 {
            out.steps_m2.push(copies * a_fore);
        }
        let pressure = match (&c.kind, s.profile) {
            (_, Some(profile)) if a_aft > a_fore + 1e-15 => {
                let height_m =
                    if matches!(c.kind, ComponentKind::Nose(_)) { s.r_aft_m } else { s.r_aft_m - s.r_fore_m };
                let model = NosePressure::new(profile, s.length_m, height_m, s.aft_slope_rad().abs());
                BodyPressure::Nose { model, area_m2: copies * (a_aft - a_fore) }
            }
            (_, Some(_)) if a_fore > a_aft + 1e-15 => {
                let drop = 2.0 * (s.r_fore_m - s.r_aft_m);
                BodyPressure::Boattail { area_m2: copies * (a_fore - a_aft), length_over_height: s.length_m / drop }
            }
            _ => BodyPressure::None,
        };
        let roughness_m = match &c.kind {
            ComponentKind::Nose(x) => x.roughness_m,
            ComponentKind::BodyTube(x) => x.roughness_m,
            ComponentKind::Transition(x) => x.roughness_m,
            _ => super::component::REGULAR_PAINT_ROUGHNESS_M,
        };
        out.bodies.push(BodyDrag {
            wetted_area_m2: body.integrals.wetted_area_m2,
            roughness_m,
            pressure,
            cd_override: c.overrides.cd.map(|cd| copies * cd),
        });
        if last {
            out.base_area_m2 += copies * a_aft;
        } else if let Some(next) = side_bodies.get(n + 1) {
            let step = copies * PI * (next.section.r_fore_m.powi(2) - s.r_aft_m.powi(2));
            if step.abs() > 1e-12 {
                out.steps_m2.push(step);
            }
        }
    }
}

fn rail_guides(design: &Design, layout: &Layout) -> RailGuides {
    // A repeat's first and last instances are its guides furthest forward and aft.
    let centres: Vec<f64> = design
        .components
        .iter()
        .enumerate()
        .filter(|(_, c)| matches!(c.kind, ComponentKind::LaunchLug(_) | ComponentKind::RailButton(_)))
        .flat_map(|(i, c)| {
            let repeat = c.kind.repeat();
            let ends = if repeat.count > 1 {
                repeat.ends_m(layout.anchors_m[i], attached_length(&c.kind, None))
            } else {
                [layout.extents_m[i]; 2]
            };
            ends.map(|(fore, aft)| 0.5 * (fore + aft))
        })
        .collect();
    RailGuides { forward_m: centres.iter().copied().reduce(f64::min), aft_m: centres.iter().copied().reduce(f64::max) }
}
