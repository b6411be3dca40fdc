//! The structure's mass: each part's own from its shape and material, then the overrides.

use hpr_api::{HprError, Result};

use super::component::{Component, ComponentKind};
use super::design::Design;
use super::layout::{attached_length, label, Layout};
use crate::aero::body::BodySection;
use crate::aero::fins::FinSetAero;
use crate::mass::{fin_set_element, MassElement, MassSum};

/// Slices a nose or transition is cut into for its mass.
const MASS_SLICES: usize = 400;

/// A nose's or transition's mass (see [`MassElement::body_section`]).
fn revolved_mass(section: &BodySection, wall_m: Option<f64>, density: f64) -> MassElement {
    MassElement::body_section(section, wall_m, density, MASS_SLICES)
}

/// Where one instance of a part lies: its forward and aft ends, m, and the radius of the body
/// part it is on at its middle, m.
#[derive(Debug, Clone, Copy)]
struct Instance {
    top_m: f64,
    bottom_m: f64,
    body_radius_m: f64,
}

/// Instance `k` of component `i` (a part that is not repeated has one, where the layout put it).
fn instance(design: &Design, layout: &Layout, i: usize, k: u32) -> Instance {
    let kind = &design.components[i].kind;
    let repeat = kind.repeat();
    if repeat.count <= 1 {
        let (top_m, bottom_m) = layout.extents_m[i];
        return Instance { top_m, bottom_m, body_radius_m: layout.body_radius_m[i] };
    }
    let length_m = attached_length(kind, None);
    let (top_m, bottom_m) = repeat.instance_m(k, layout.anchors_m[i], length_m);
    Instance { top_m, bottom_m, body_radius_m: layout.radius_at_instance_m(design, i, top_m, length_m) }
}

/// One instance's own mass element (before overrides).
fn own_mass(design: &Design, layout: &Layout, fins: &[FinSetAero], i: usize, at: Instance) -> Result<MassElement> {
    let c = &design.components[i];
    let name = label(c, i);
    let Instance { top_m: top, bottom_m: bottom, body_radius_m } = at;
    let section = || layout.sections.iter().chain(&layout.side_sections).find(|(k, _)| *k == i).map(|(_, s)| s.clone());
    let check_density =
        |density: f64| hpr_api::require_non_negative(&format!("the {name}'s material density"), density, "kg/m³");
    Ok(match &c.kind {
        ComponentKind::Nose(nose) => {
            check_density(nose.material.density_kg_m3)?;
            let section = section().ok_or_else(|| HprError::invalid(format!("the {name} has no outline")))?;
            let mut parts = vec![revolved_mass(&section, nose.wall_m, nose.material.density_kg_m3)];
            if let Some(shoulder) = nose.shoulder {
                hpr_api::require_positive(&format!("the {name}'s shoulder length"), shoulder.length_m, "m")?;
                // It slides into the next body part: its inside, or the base less the wall.
                let next_inner = design
                    .components
                    .iter()
                    .enumerate()
                    .skip(i + 1)
                    .find(|(_, c)| c.kind.is_body())
                    .map(|(k, _)| layout.inner_radius_m[k]);
                let outer = shoulder
                    .outer_radius_m
                    .or(next_inner.filter(|r| *r > 0.0))
                    .unwrap_or(section.r_aft_m - shoulder.wall_m);
                if !(shoulder.wall_m > 0.0 && shoulder.wall_m < outer) {
                    return Err(HprError::invalid(format!(
                        "the {name}'s shoulder wall must be above zero and thinner than its radius of {outer} m, got {} m",
                        shoulder.wall_m
                    )));
                }
                let density = nose.material.density_kg_m3;
                parts.push(MassElement::annular_cylinder(
                    bottom,
                    shoulder.length_m,
                    outer,
                    outer - shoulder.wall_m,
                    density,
                ));
                if shoulder.capped {
                    let x = bottom + shoulder.length_m - shoulder.wall_m;
                    parts.push(MassElement::annular_cylinder(
                        x,
                        shoulder.wall_m,
                        outer - shoulder.wall_m,
                        0.0,
                        density,
                    ));
                }
            }
            MassElement::sum(parts)
        }
        ComponentKind::BodyTube(tube) => {
            check_density(tube.material.density_kg_m3)?;
            let r = body_radius_m;
            MassElement::annular_cylinder(top, tube.length_m, r, r - tube.wall_m, tube.material.density_kg_m3)
        }
        ComponentKind::Transition(t) => {
            check_density(t.material.density_kg_m3)?;
            let section = section().ok_or_else(|| HprError::invalid(format!("the {name} has no outline")))?;
            revolved_mass(&section, t.wall_m, t.material.density_kg_m3)
        }
        ComponentKind::FinSet(f) => {
            check_density(f.material.density_kg_m3)?;
            let index = design.components[..i].iter().filter(|c| matches!(c.kind, ComponentKind::FinSet(_))).count();
            let aero = &fins[index];
            let density = f.material.density_kg_m3 * f.cross_section.volume_factor();
            fin_set_element(&aero.geometry, f.count, f.thickness_m, density, aero.body_radius_m, top)
        }
        ComponentKind::TubeFinSet(t) => {
            check_density(t.material.density_kg_m3)?;
            hpr_api::require_positive(&format!("the {name}'s length"), t.length_m, "m")?;
            check_annulus(&name, t.outer_radius_m, t.outer_radius_m - t.wall_m, f64::INFINITY)?;
            let one = MassElement::annular_cylinder(
                top,
                t.length_m,
                t.outer_radius_m,
                t.outer_radius_m - t.wall_m,
                t.material.density_kg_m3,
            );
            off_axis(one.times(f64::from(t.count)), body_radius_m + t.outer_radius_m)
        }
        ComponentKind::InnerTube(t) => {
            check_density(t.material.density_kg_m3)?;
            hpr_api::require_positive(&format!("the {name}'s length"), t.length_m, "m")?;
            check_annulus(&name, t.outer_radius_m, t.inner_radius_m, layout.inner_radius_m[i])?;
            if let Some(mount) = t.motor_mount {
                hpr_api::require_finite(&format!("the {name}'s overhang"), mount.overhang_m, "m")?;
                if mount.cluster_count == 0 {
                    return Err(HprError::invalid(format!("the {name}'s cluster needs at least one motor, got 0")));
                }
                hpr_api::require_non_negative(&format!("the {name}'s cluster radius"), mount.cluster_radius_m, "m")?;
            }
            let tube = MassElement::annular_cylinder(
                top,
                t.length_m,
                t.outer_radius_m,
                t.inner_radius_m,
                t.material.density_kg_m3,
            );
            // A clustered tube stands for `count` tubes at the cluster radius.
            match t.motor_mount {
                Some(mount) if mount.cluster_count > 1 => {
                    let n = f64::from(mount.cluster_count);
                    let d2 = mount.cluster_radius_m.powi(2);
                    MassElement {
                        mass_kg: n * tube.mass_kg,
                        cg_m: tube.cg_m,
                        inertia_axial_kg_m2: n * (tube.inertia_axial_kg_m2 + tube.mass_kg * d2),
                        inertia_transverse_kg_m2: n * (tube.inertia_transverse_kg_m2 + 0.5 * tube.mass_kg * d2),
                    }
                }
                _ => tube,
            }
        }
        ComponentKind::Ring(r) => {
            check_density(r.material.density_kg_m3)?;
            hpr_api::require_positive(&format!("the {name}'s thickness"), r.length_m, "m")?;
            let outer = r.outer_radius_m.unwrap_or(layout.inner_radius_m[i]);
            check_annulus(&name, outer, r.inner_radius_m, layout.inner_radius_m[i])?;
            MassElement::annular_cylinder(top, r.length_m, outer, r.inner_radius_m, r.material.density_kg_m3)
        }
        ComponentKind::LaunchLug(l) => {
            check_density(l.material.density_kg_m3)?;
            hpr_api::require_positive(&format!("the {name}'s length"), l.length_m, "m")?;
            check_annulus(&name, l.outer_radius_m, l.inner_radius_m, f64::INFINITY)?;
            let own = MassElement::annular_cylinder(
                top,
                l.length_m,
                l.outer_radius_m,
                l.inner_radius_m,
                l.material.density_kg_m3,
            );
            off_axis(own, body_radius_m + l.outer_radius_m)
        }
        ComponentKind::RailButton(b) => {
            hpr_api::require_positive(&format!("the {name}'s diameter"), b.outer_diameter_m, "m")?;
            hpr_api::require_positive(&format!("the {name}'s height"), b.height_m, "m")?;
            hpr_api::require_non_negative(&format!("the {name}'s mass"), b.mass_kg, "kg")?;
            off_axis(MassElement::point(b.mass_kg, 0.5 * (top + bottom)), body_radius_m + 0.5 * b.height_m)
        }
        ComponentKind::Mass(m) => {
            hpr_api::require_non_negative(&format!("the {name}'s mass"), m.mass_kg, "kg")?;
            hpr_api::require_non_negative(&format!("the {name}'s packed length"), m.packed_length_m, "m")?;
            hpr_api::require_non_negative(&format!("the {name}'s packed radius"), m.packed_radius_m, "m")?;
            MassElement::annular_cylinder_of_mass(m.mass_kg, top, m.packed_length_m, m.packed_radius_m, 0.0)
        }
    })
}

fn check_annulus(name: &str, outer_m: f64, inner_m: f64, room_m: f64) -> Result<()> {
    hpr_api::require_positive(&format!("the {name}'s outer radius"), outer_m, "m")?;
    if !(inner_m.is_finite() && inner_m >= 0.0 && inner_m < outer_m) {
        return Err(HprError::invalid(format!(
            "the {name}'s inner radius must be zero or more and less than its outer radius of {outer_m} m, got {inner_m} m"
        )));
    }
    if room_m > 0.0 && outer_m > room_m + 1e-9 {
        return Err(HprError::invalid(format!(
            "the {name} must fit inside its body part's inner radius of {room_m} m, got an outer radius of {outer_m} m"
        )));
    }
    Ok(())
}

/// A part centred `distance_m` off the axis on one side: the mean of its parallel-axis terms
/// over the roll angle (axial m d², transverse ½ m d²).
fn off_axis(element: MassElement, distance_m: f64) -> MassElement {
    let md2 = element.mass_kg * distance_m * distance_m;
    MassElement {
        inertia_axial_kg_m2: element.inertia_axial_kg_m2 + md2,
        inertia_transverse_kg_m2: element.inertia_transverse_kg_m2 + 0.5 * md2,
        ..element
    }
}

/// The structure's mass with each part's, each body part's (with its subcomponents) and the
/// rocket's overrides applied, in that order. A repeat's instances are weighed one by one as
/// they are added, so it weighs what its instances placed one by one would, bit for bit.
pub(crate) fn structure_mass(design: &Design, layout: &Layout, fins: &[FinSetAero]) -> Result<MassElement> {
    let n = design.components.len();
    // Instance `k` of part `i` with its own override, each beside copy's weight added.
    let weigh = |i: usize, k: u32| -> Result<MassElement> {
        let c = &design.components[i];
        let at = instance(design, layout, i, k);
        let mut e = own_mass(design, layout, fins, i, at)?;
        if !c.overrides.overrides_subcomponents {
            e = apply_override(e, c, i, at.top_m)?;
        }
        // A beside stage's parts weigh once in each copy, each copy's axis off the rocket's.
        if let Some(beside) = layout.beside[i] {
            e = off_axis(e.times(f64::from(beside.count)), beside.radial_m);
        }
        Ok(e)
    };
    // Every part's first instance, in order, so the first part at fault is the one named; a
    // repeat's checks do not depend on where its instance lies.
    let firsts = (0..n).map(|i| weigh(i, 0)).collect::<Result<Vec<_>>>()?;
    let add_part = |sum: &mut MassSum, i: usize| -> Result<()> {
        sum.add(firsts[i]);
        for k in 1..design.components[i].kind.repeat().count {
            sum.add(weigh(i, k)?);
        }
        Ok(())
    };
    // A body part that overrides its subcomponents stands for itself and all attached to it.
    let mut groups: Vec<MassElement> = Vec::new();
    let mut grouped = vec![false; n];
    for (i, c) in design.components.iter().enumerate() {
        if c.kind.is_body() && c.overrides.overrides_subcomponents {
            let mut sum = MassSum::default();
            for k in (0..n).filter(|&k| k == i || design.components[k].parent == Some(i)) {
                add_part(&mut sum, k)?;
                grouped[k] = true;
            }
            groups.push(apply_override(sum.total(), c, i, layout.extents_m[i].0)?);
        }
    }
    let mut sum = MassSum::default();
    for group in groups {
        sum.add(group);
    }
    for k in (0..n).filter(|&k| !grouped[k]) {
        add_part(&mut sum, k)?;
    }
    let mut total = sum.total();
    let o = &design.overrides;
    if let Some(mass) = o.mass_kg {
        hpr_api::require_positive("the rocket's mass override", mass, "kg")?;
        total = total.with_mass(mass);
    }
    if let Some(cg) = o.cg_m {
        hpr_api::require_finite("the rocket's centre of mass override", cg, "m")?;
        total = total.with_cg(cg);
    }
    if let Some(axial) = o.inertia_axial_kg_m2 {
        total.inertia_axial_kg_m2 = hpr_api::require_positive("the rocket's axial inertia override", axial, "kg·m²")?;
    }
    if let Some(transverse) = o.inertia_transverse_kg_m2 {
        total.inertia_transverse_kg_m2 =
            hpr_api::require_positive("the rocket's transverse inertia override", transverse, "kg·m²")?;
    }
    Ok(total)
}

/// `e` with the part's own overrides, its centre override measured aft of `top_m`, the forward
/// end of the part (or of the instance of it that `e` is).
fn apply_override(mut e: MassElement, c: &Component, i: usize, top_m: f64) -> Result<MassElement> {
    let name = label(c, i);
    if let Some(mass) = c.overrides.mass_kg {
        hpr_api::require_non_negative(&format!("the {name}'s mass override"), mass, "kg")?;
        e = e.with_mass(mass);
    }
    if let Some(cg) = c.overrides.cg_m {
        hpr_api::require_finite(&format!("the {name}'s centre of mass override"), cg, "m")?;
        e = e.with_cg(top_m + cg);
    }
    if let Some(cd) = c.overrides.cd {
        hpr_api::require_non_negative(&format!("the {name}'s drag coefficient override"), cd, "")?;
    }
    Ok(e)
}
