//! A suite rocket as an hpr design: the notebook's geometry in hpr's parts, the suite's
//! assumptions for what the notebook does not say (fin thickness and edges, finish, rail
//! buttons), the structure's mass properties as overrides and the team's motor.

use hpr_api::Result;
use hpr_engine::rocket::*;

use super::motor::motor;
use super::spec::{FinSpec, RocketSpec};

/// Fins' thickness where the rocket gives none, m.
pub const FIN_THICKNESS_M: f64 = 0.004;
/// A rail button's diameter and height, m (1010 size).
pub const RAIL_BUTTON_M: [f64; 2] = [0.0127, 0.0095];

fn massless() -> PartMaterial {
    PartMaterial { name: "massless (overridden)".into(), density_kg_m3: 0.0 }
}

fn at(x_m: f64) -> Placement {
    Placement { position: Position::FromNoseTip, offset_m: x_m }
}

fn attached(name: &str, parent: usize, kind: ComponentKind) -> Component {
    Component { name: name.into(), kind, parent: Some(parent), overrides: Overrides::default() }
}

fn body(name: &str, kind: ComponentKind) -> Component {
    Component { name: name.into(), kind, parent: None, overrides: Overrides::default() }
}

/// The 2-D lift slope of the notebook's airfoil, per radian: its first segment's.
fn airfoil_lift_slope_per_rad(fins: &FinSpec) -> Option<f64> {
    let points = fins.airfoil_cl_deg.as_ref()?;
    let (a, b) = (points.first()?, points.get(1)?);
    Some((b[1] - a[1]) / (b[0] - a[0]).to_radians())
}

/// What a design may be built with besides the suite's assumptions, to measure what each moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variant {
    /// Every surface's roughness, m (the suite assumes OpenRocket's regular paint).
    pub roughness_m: f64,
    /// The motor's nozzle exit from the notebook, so the thrust gains what the air's lower
    /// pressure adds ([`hpr_models::motor::ambient_pressure_thrust_n`]); the suite flies the
    /// curves as measured.
    pub nozzle_exit: bool,
    /// With its fins (without, its friction is the body's alone).
    pub fins: bool,
    /// The notebook's motor, where the suite flies another ([`super::spec::FlownMotorSpec`]).
    pub notebook_motor: bool,
    /// The base drag's model (the suite flies hpr's default, OpenRocket's).
    pub base_drag: hpr_engine::aero::drag::BaseDrag,
}

impl Default for Variant {
    /// The suite's design: regular paint, the thrust curve as measured, the fins on.
    fn default() -> Self {
        Self {
            roughness_m: REGULAR_PAINT_ROUGHNESS_M,
            nozzle_exit: false,
            fins: true,
            notebook_motor: false,
            base_drag: hpr_engine::aero::drag::BaseDrag::OpenRocket,
        }
    }
}

/// The rocket as hpr's design, its parts placed aft of the nose tip.
pub fn build(spec: &RocketSpec) -> Result<Rocket> {
    build_variant(spec, Variant::default())
}

/// The rocket as [`build`] makes it, with `variant`'s finish and nozzle.
pub fn build_variant(spec: &RocketSpec, variant: Variant) -> Result<Rocket> {
    let roughness_m = variant.roughness_m;
    let mut rocket = Rocket::new(&spec.name, 2.0 * spec.radius_m)?;
    let profile = match spec.nose.kind.as_str() {
        "tangent" => Profile::new(NoseShape::Ogive, Some(1.0))?,
        _ => Profile::new(NoseShape::Haack, Some(0.0))?,
    };
    rocket.add_component(body(
        "nose",
        ComponentKind::Nose(Nose {
            profile,
            length_m: spec.nose.length_m,
            base_radius_m: None,
            wall_m: None,
            shoulder: None,
            material: massless(),
            roughness_m,
        }),
    ))?;
    // Tubes between the transitions; each tube remembered with its extent for the parts on it.
    let mut tubes: Vec<(usize, f64, f64)> = Vec::new();
    let mut cursor = spec.nose.length_m;
    let mut radius = spec.radius_m;
    let add_tube =
        |rocket: &mut Rocket, from: f64, to: f64, radius: f64, tubes: &mut Vec<(usize, f64, f64)>| -> Result<()> {
            if to - from > 1e-9 {
                let outer = if (radius - spec.radius_m).abs() > 1e-12 { Some(radius) } else { None };
                let index = rocket.add_component(body(
                    &format!("body {}", tubes.len() + 1),
                    ComponentKind::BodyTube(BodyTube {
                        length_m: to - from,
                        outer_radius_m: outer,
                        wall_m: 0.002,
                        material: massless(),
                        roughness_m,
                    }),
                ))?;
                tubes.push((index, from, to));
            }
            Ok(())
        };
    for (n, t) in spec.transitions.iter().enumerate() {
        add_tube(&mut rocket, cursor, t.top_m, radius, &mut tubes)?;
        rocket.add_component(body(
            &format!("transition {}", n + 1),
            ComponentKind::Transition(Transition {
                profile: Profile::new(NoseShape::Conical, None)?,
                length_m: t.length_m,
                fore_radius_m: Some(t.top_radius_m),
                aft_radius_m: t.bottom_radius_m,
                wall_m: None,
                material: massless(),
                roughness_m,
            }),
        ))?;
        cursor = t.top_m + t.length_m;
        radius = t.bottom_radius_m;
    }
    add_tube(&mut rocket, cursor, spec.length_m, radius, &mut tubes)?;
    let tube_at = |x: f64| tubes.iter().find(|(_, from, to)| x >= *from && x < *to).or(tubes.last()).map_or(0, |t| t.0);
    let fins = &spec.fins;
    let cross_section = match fins.cross_section.as_deref() {
        Some("airfoil") => CrossSection::Airfoil,
        _ => CrossSection::Rounded,
    };
    let fin_set = attached(
        "fins",
        tube_at(fins.leading_edge_m),
        ComponentKind::FinSet(FinSet {
            count: fins.count,
            planform: Planform::Trapezoidal {
                root_chord_m: fins.root_chord_m,
                tip_chord_m: fins.tip_chord_m,
                span_m: fins.span_m,
                sweep_m: fins.sweep_m,
            },
            thickness_m: fins.thickness_m.unwrap_or(if cross_section == CrossSection::Airfoil {
                0.005
            } else {
                FIN_THICKNESS_M
            }),
            cross_section,
            cant_rad: 0.0,
            material: massless(),
            roughness_m,
            placement: at(fins.leading_edge_m),
            lift_slope_2d_per_rad: airfoil_lift_slope_per_rad(fins),
        }),
    );
    if variant.fins {
        rocket.add_component(fin_set)?;
    }
    for (name, centre_m) in ["upper rail button", "lower rail button"].into_iter().zip(spec.rail_buttons_m) {
        let [diameter, height] = RAIL_BUTTON_M;
        rocket.add_component(attached(
            name,
            tube_at(centre_m),
            ComponentKind::RailButton(RailButton {
                outer_diameter_m: diameter,
                height_m: height,
                mass_kg: 0.0,
                placement: at(centre_m - 0.5 * diameter),
                repeat: None,
            }),
        ))?;
    }
    let (motor, nozzle_m) = motor(spec, variant.notebook_motor, variant.nozzle_exit)?;
    let motor_radius = 0.5 * motor.diameter_m();
    let mount_length = motor.length_m().min(nozzle_m - spec.nose.length_m);
    let aft_tube = tube_at(nozzle_m - 1e-6);
    let mount = rocket.add_component(attached(
        "motor tube",
        aft_tube,
        ComponentKind::InnerTube(InnerTube {
            length_m: mount_length,
            outer_radius_m: motor_radius + 0.001,
            inner_radius_m: motor_radius,
            material: massless(),
            placement: at(nozzle_m - mount_length),
            motor_mount: Some(MotorMount::default()),
        }),
    ))?;
    let s = &spec.structure;
    rocket.set_overrides(RocketOverrides {
        mass_kg: Some(s.mass_kg),
        cg_m: Some(s.cg_m),
        inertia_axial_kg_m2: Some(s.inertia_axial_kg_m2),
        inertia_transverse_kg_m2: Some(s.inertia_transverse_kg_m2),
    })?;
    rocket.add_motor(mount, motor, Some(nozzle_m))?;
    rocket.set_base_drag(variant.base_drag)?;
    Ok(rocket)
}
