//! Fin sets: their planform, cross-section and cant, and the tabs and root fillets OpenRocket
//! weighs with them.

use hpr_engine::rocket::{self as r, ComponentKind as RKind, MassKind, MassPart, PartMaterial};

use super::placement::at;
use super::{material, roughness, where_, Builder, Frame, Placed};
use crate::ork::document::{AutoLength, FinSet, OrkComponent, Planform};
use crate::ork::odd_geometry;

impl<'a> Builder<'a> {
    /// A fin set on the body part in `part`'s frame, with its tabs and fillets unless its mass
    /// is overridden.
    pub(super) fn attach_fins(&mut self, part: Placed<'a>, fins: &FinSet) {
        let Placed { component, frame, front, overrides } = part;
        let name = component.name.as_str();
        let parent = Some(frame.body_index);
        let mut fin_front_shift_m = 0.0;
        let planform = match &fins.planform {
            Planform::Trapezoid { root_chord_m, tip_chord_m, sweep_m, height_m } => r::Planform::Trapezoidal {
                root_chord_m: *root_chord_m,
                tip_chord_m: *tip_chord_m,
                span_m: *height_m,
                sweep_m: *sweep_m,
            },
            Planform::Elliptical { root_chord_m, height_m } => {
                r::Planform::Elliptical { root_chord_m: *root_chord_m, span_m: *height_m }
            }
            Planform::FreeForm { points_m } => {
                let outline = odd_geometry::free_form_outline(points_m);
                if outline.raised {
                    self.note(format!("{}: fin points below the root were raised to the root", where_(component)));
                }
                if let Some((from, to)) = outline.rerooted {
                    self.note(format!(
                        "{}: its outline does not run forward to aft along the root (a fin of no length in OpenRocket); flown as the same outline closed on a root from x = {from} m to x = {to} m of its points",
                        where_(component)
                    ));
                }
                fin_front_shift_m = outline.front_shift_m;
                r::Planform::FreeForm { points_m: outline.points_m }
            }
        };
        let cross_section = match fins.cross_section {
            crate::ork::document::CrossSection::Square => r::CrossSection::Square,
            crate::ork::document::CrossSection::Rounded => r::CrossSection::Rounded,
            crate::ork::document::CrossSection::Airfoil => r::CrossSection::Airfoil,
        };
        let fin_material = material(component);
        let front = front + fin_front_shift_m;
        let root_chord_m = match &planform {
            r::Planform::Trapezoidal { root_chord_m, .. } | r::Planform::Elliptical { root_chord_m, .. } => {
                *root_chord_m
            }
            r::Planform::FreeForm { points_m } => odd_geometry::outline_root_chord_m(points_m),
        };
        if let Some(note) = odd_geometry::thick_fin_note(&where_(component), fins.thickness_m, root_chord_m) {
            self.note(note);
        }
        let set = r::FinSet {
            count: fins.count,
            planform,
            thickness_m: fins.thickness_m,
            cross_section,
            cant_rad: fins.cant_deg.to_radians(),
            material: fin_material.clone(),
            roughness_m: roughness(component),
            placement: at(front),
            lift_slope_2d_per_rad: None,
        };
        self.push(name, RKind::FinSet(set), parent, overrides);
        if component.overrides.mass_kg.is_none() {
            self.fin_extras(component, fins, front, root_chord_m, &fin_material, frame);
        }
    }

    /// Fin tabs and root fillets: mass OpenRocket adds to a fin set (its `FinSet` mass model
    /// includes the tab's plate and the fillets on both sides of the root, along the root chord,
    /// their cross-section the one between fin, body and arc: `fillets::fillet_pair_area_m2`).
    fn fin_extras(
        &mut self,
        component: &OrkComponent,
        fins: &FinSet,
        front: f64,
        root_chord_m: f64,
        fin_material: &PartMaterial,
        frame: Frame,
    ) {
        let count = f64::from(fins.count);
        if let Some(tab) = &fins.tab {
            let tab_front = match tab.relative_to.as_str() {
                "center" => front + 0.5 * root_chord_m - 0.5 * tab.length_m + tab.position_m,
                "end" => front + root_chord_m - tab.length_m + tab.position_m,
                _ => front + tab.position_m,
            };
            let mass = count * tab.length_m * tab.height_m * fins.thickness_m * fin_material.density_kg_m3;
            let part = MassPart {
                mass_kg: mass,
                placement: at(tab_front),
                packed_length_m: tab.length_m,
                packed_radius_m: 0.0,
                kind: MassKind::Mass,
            };
            self.push(
                &format!("{} tabs", component.name),
                RKind::Mass(part),
                Some(frame.body_index),
                r::Overrides::default(),
            );
        }
        if fins.fillet_radius_m > 0.0 {
            let density = fins.fillet_material.as_ref().map_or(fin_material.density_kg_m3, |m| m.density);
            let area = crate::ork::fillets::fillet_pair_area_m2(fins.fillet_radius_m, frame.radius_m);
            let mass = count * area * root_chord_m * density;
            let part = MassPart {
                mass_kg: mass,
                placement: at(front),
                packed_length_m: root_chord_m,
                packed_radius_m: 0.0,
                kind: MassKind::Mass,
            };
            self.push(
                &format!("{} fillets", component.name),
                RKind::Mass(part),
                Some(frame.body_index),
                r::Overrides::default(),
            );
        }
    }

    /// A tube fin set: its tubes round the body part it is on, an "auto" radius the one
    /// OpenRocket gives (the body's, or for three tubes or more the one at which neighbours
    /// touch: r = R sin(π/N) / (1 − sin(π/N))).
    pub(super) fn attach_tube_fins(
        &mut self,
        part: Placed<'a>,
        (count, length_m, radius, thickness_m): (u32, f64, &AutoLength, f64),
    ) {
        let Placed { component, frame, front, overrides } = part;
        let body_radius_m = frame.radius_m;
        let outer_radius_m = match radius {
            AutoLength::Value { length_m } => *length_m,
            AutoLength::Auto { cached_m: Some(cached) } => *cached,
            AutoLength::Auto { cached_m: None } if count > 2 => {
                let s = (std::f64::consts::PI / f64::from(count)).sin();
                body_radius_m * s / (1.0 - s)
            }
            AutoLength::Auto { cached_m: None } => body_radius_m,
        };
        let tubes = r::TubeFinSet {
            count,
            length_m,
            outer_radius_m,
            wall_m: thickness_m.min(outer_radius_m * (1.0 - 1e-9)).max(1e-6),
            material: material(component),
            roughness_m: roughness(component),
            placement: at(front),
        };
        self.push(&component.name, RKind::TubeFinSet(tubes), Some(frame.body_index), overrides);
    }
}
