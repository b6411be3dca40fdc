//! The component tree: one [`OrkComponent`] per component element, read with the legacy
//! element names as fallbacks (OpenRocket reference §4.2).

use hpr_api::Result;

use super::document::{
    Cluster, ComponentKind, CrossSection, DeployEvent, Deployment, DeploymentSettings, Dimensions, FinSet, FinTab,
    Finish, Ignition, IgnitionEvent, MotorMount, OrkComponent, OrkMotor, Overrides, Planform, RadialPlacement,
    RadiusMethod, Separation, SeparationSettings, Shoulder, Wall,
};
use super::values::{shorten, ReadContext};
use super::xml_tree::XmlElement;

/// Elements inside a component that carry no physics: read past without a note.
const DISPLAY_ONLY: [&str; 7] = ["appearance", "insideappearance", "color", "linestyle", "preset", "decal", "comment"];

/// OpenRocket's cluster layouts and the number of tubes in each (`ClusterConfiguration`).
const CLUSTER_LAYOUTS: [(&str, u32); 14] = [
    ("single", 1),
    ("double", 2),
    ("3-row", 3),
    ("4-row", 4),
    ("3-ring", 3),
    ("4-ring", 4),
    ("5-ring", 5),
    ("6-ring", 6),
    ("3-star", 4),
    ("4-star", 5),
    ("5-star", 6),
    ("6-star", 7),
    ("9-grid", 9),
    ("9-star", 9),
];

/// Reads the children inside a `<subcomponents>` element.
pub(crate) fn read_children(context: &mut ReadContext, parent: &XmlElement, path: &str) -> Result<Vec<OrkComponent>> {
    let Some(list) = parent.child("subcomponents") else { return Ok(Vec::new()) };
    let mut out = Vec::new();
    for element in &list.children {
        match ComponentKind::from_element(&element.name) {
            Some(kind) => out.push(read_component(context, element, kind, path)?),
            None => context.note(format!(
                "{path}: passed over <{}> at line {}, a component hpr does not know",
                element.name, element.line
            )),
        }
    }
    Ok(out)
}

fn read_component(
    context: &mut ReadContext,
    element: &XmlElement,
    kind: ComponentKind,
    path: &str,
) -> Result<OrkComponent> {
    let name = element.child_text("name").unwrap_or("").to_string();
    let label = if name.is_empty() { kind.element_name().to_string() } else { name.clone() };
    let here = format!("{path}/{label}");
    let finish = match element.child("finish") {
        None => None,
        Some(child) => match Finish::from_xml(child.text.trim()) {
            Some(finish) => Some(finish),
            None => {
                context.note(format!("{here}: finish \"{}\" unknown, taken as normal paint", shorten(&child.text)));
                Some(Finish::Normal)
            }
        },
    };
    let radial = RadialPlacement {
        radius_m: match context.number(element, "radiusoffset")? {
            Some(value) => value,
            None => context.number(element, "radialposition")?.unwrap_or(0.0),
        },
        angle_deg: match context.number(element, "angleoffset")? {
            Some(value) => value,
            None => match context.number(element, "radialdirection")? {
                Some(value) => value,
                None => context.number(element, "rotation")?.unwrap_or(0.0),
            },
        },
        method: match element.child("radiusoffset").and_then(|offset| offset.attribute("method")) {
            Some("surface") => RadiusMethod::Surface,
            Some("relative") => RadiusMethod::Relative,
            _ => RadiusMethod::Free,
        },
    };
    let dimensions = read_dimensions(context, element, kind, &here)?;
    let motor_mount = match element.child("motormount") {
        Some(mount) => Some(read_motor_mount(context, mount, &here)?),
        None => None,
    };
    let deployment = if matches!(kind, ComponentKind::Parachute | ComponentKind::Streamer) {
        Some(read_deployment(context, element)?)
    } else {
        None
    };
    let separation = if matches!(kind, ComponentKind::Stage | ComponentKind::ParallelStage) {
        read_separation(context, element)?
    } else {
        None
    };
    let instance_count = match context.count(element, "instancecount")? {
        Some(count) => count,
        None => context.count(element, "fincount")?.unwrap_or(1),
    };
    let children = read_children(context, element, &here)?;
    for child in &element.children {
        let known = KNOWN_ELEMENTS.contains(&child.name.as_str()) || DISPLAY_ONLY.contains(&child.name.as_str());
        if !known {
            context.note(format!("{here}: passed over <{}> at line {}", child.name, child.line));
        }
    }
    Ok(OrkComponent {
        kind,
        name,
        id: element.child_text("id").map(str::to_string),
        axial: context.axial(element)?,
        radial,
        instance_count,
        instance_separation_m: context.number(element, "instanceseparation")?.unwrap_or(0.0),
        material: context.material(element, "material")?,
        finish,
        overrides: read_overrides(context, element)?,
        dimensions,
        motor_mount,
        deployment,
        separation,
        children,
        line: element.line,
    })
}

/// Every element name the reader takes a value from, on any component.
const KNOWN_ELEMENTS: &[&str] = &[
    "name",
    "id",
    "axialoffset",
    "position",
    "radiusoffset",
    "radialposition",
    "angleoffset",
    "radialdirection",
    "rotation",
    "instancecount",
    "instanceseparation",
    "fincount",
    "material",
    "finish",
    "overridemass",
    "overridecg",
    "overridecd",
    "overridesubcomponents",
    "overridesubcomponentsmass",
    "overridesubcomponentscg",
    "overridesubcomponentscd",
    "subcomponents",
    "motormount",
    "length",
    "thickness",
    "shape",
    "shapeclipped",
    "shapeparameter",
    "foreradius",
    "aftradius",
    "foreshoulderradius",
    "foreshoulderlength",
    "foreshoulderthickness",
    "foreshouldercapped",
    "aftshoulderradius",
    "aftshoulderlength",
    "aftshoulderthickness",
    "aftshouldercapped",
    "isflipped",
    "radius",
    "cant",
    "crosssection",
    "filletradius",
    "filletmaterial",
    "tabheight",
    "tablength",
    "tabposition",
    "rootchord",
    "tipchord",
    "sweeplength",
    "height",
    "finpoints",
    "outerradius",
    "innerradius",
    "clusterconfiguration",
    "clusterscale",
    "clusterrotation",
    "outerdiameter",
    "innerdiameter",
    "baseheight",
    "flangeheight",
    "screwheight",
    "mass",
    "masscomponenttype",
    "packedlength",
    "packedradius",
    "cordlength",
    "cd",
    "diameter",
    "linecount",
    "linelength",
    "linematerial",
    "striplength",
    "stripwidth",
    "deployevent",
    "deployaltitude",
    "deploydelay",
    "deploymentconfiguration",
    "separationevent",
    "separationaltitude",
    "separationdelay",
    "separationconfiguration",
];

fn read_overrides(context: &ReadContext, element: &XmlElement) -> Result<Overrides> {
    // Before 1.8 a single flag covered all three overrides.
    let legacy = context.boolean(element, "overridesubcomponents")?;
    let flag = |name: &str| -> Result<bool> { Ok(context.boolean(element, name)?.or(legacy).unwrap_or(false)) };
    Ok(Overrides {
        mass_kg: context.number(element, "overridemass")?,
        mass_covers_subcomponents: flag("overridesubcomponentsmass")?,
        cg_m: context.number(element, "overridecg")?,
        cg_covers_subcomponents: flag("overridesubcomponentscg")?,
        cd: context.number(element, "overridecd")?,
        cd_covers_subcomponents: flag("overridesubcomponentscd")?,
    })
}

fn shoulder(context: &mut ReadContext, element: &XmlElement, prefix: &str, here: &str) -> Result<Option<Shoulder>> {
    let radius = context.number(element, &format!("{prefix}shoulderradius"))?;
    let length = context.number(element, &format!("{prefix}shoulderlength"))?;
    match (radius, length) {
        (Some(radius_m), Some(length_m)) if length_m > 0.0 => Ok(Some(Shoulder {
            radius_m,
            length_m,
            thickness_m: context.number_or(element, &format!("{prefix}shoulderthickness"), 0.0, here)?,
            capped: context.boolean(element, &format!("{prefix}shouldercapped"))?.unwrap_or(false),
        })),
        _ => Ok(None),
    }
}

fn read_dimensions(
    context: &mut ReadContext,
    element: &XmlElement,
    kind: ComponentKind,
    here: &str,
) -> Result<Dimensions> {
    use ComponentKind as K;
    let auto_zero = super::document::AutoLength::Auto { cached_m: None };
    Ok(match kind {
        K::Stage | K::ParallelStage | K::PodSet => Dimensions::Assembly,
        K::NoseCone | K::Transition => {
            let wall = match element.child("thickness") {
                Some(child) if child.text.trim() == "filled" => Wall::Filled,
                _ => Wall::Shell { thickness_m: context.number_or(element, "thickness", 0.002, here)? },
            };
            Dimensions::Symmetric {
                length_m: context.number_or(element, "length", 0.0, here)?,
                wall,
                shape: element.child_text("shape").unwrap_or("ogive").to_string(),
                shape_parameter: context.number(element, "shapeparameter")?,
                clipped: context.boolean(element, "shapeclipped")?.unwrap_or(true),
                fore_radius: if kind == K::Transition {
                    Some(context.auto_length(element, "foreradius")?.unwrap_or(auto_zero))
                } else {
                    None
                },
                aft_radius: context.auto_length(element, "aftradius")?.unwrap_or(auto_zero),
                fore_shoulder: if kind == K::Transition { shoulder(context, element, "fore", here)? } else { None },
                aft_shoulder: shoulder(context, element, "aft", here)?,
                flipped: context.boolean(element, "isflipped")?.unwrap_or(false),
            }
        }
        K::BodyTube => {
            let radius = context.auto_length(element, "radius")?.unwrap_or(auto_zero);
            // A solid tube ("filled") has a wall as thick as its radius.
            let thickness_m = match element.child_text("thickness") {
                Some("filled") => radius.known_m().unwrap_or(0.0),
                _ => context.number_or(element, "thickness", 0.0, here)?,
            };
            Dimensions::BodyTube { length_m: context.number_or(element, "length", 0.0, here)?, radius, thickness_m }
        }
        K::TrapezoidFinSet | K::EllipticalFinSet | K::FreeformFinSet => {
            Dimensions::Fins(read_fin_set(context, element, kind, here)?)
        }
        K::TubeFinSet => Dimensions::TubeFins {
            count: match context.count(element, "instancecount")? {
                Some(count) => count,
                None => context.count(element, "fincount")?.unwrap_or(6),
            },
            length_m: context.number_or(element, "length", 0.0, here)?,
            radius: context.auto_length(element, "radius")?.unwrap_or(auto_zero),
            thickness_m: context.number_or(element, "thickness", 0.0, here)?,
            angle_offset_deg: match context.number(element, "angleoffset")? {
                Some(value) => value,
                None => context.number(element, "rotation")?.unwrap_or(0.0),
            },
        },
        K::InnerTube => {
            let layout = element.child_text("clusterconfiguration").unwrap_or("single").to_string();
            let count = match CLUSTER_LAYOUTS.iter().find(|(name, _)| *name == layout) {
                Some((_, count)) => *count,
                None => {
                    context.note(format!(
                        "{here}: cluster layout \"{}\" unknown, flown as a single tube",
                        shorten(&layout)
                    ));
                    1
                }
            };
            Dimensions::InnerTube {
                length_m: context.number_or(element, "length", 0.0, here)?,
                outer_radius_m: context.number_or(element, "outerradius", 0.0, here)?,
                thickness_m: context.number_or(element, "thickness", 0.0, here)?,
                cluster: Cluster {
                    layout,
                    count,
                    scale: context.number(element, "clusterscale")?.unwrap_or(1.0),
                    rotation_deg: context.number(element, "clusterrotation")?.unwrap_or(0.0),
                },
            }
        }
        K::TubeCoupler | K::CenteringRing | K::Bulkhead | K::EngineBlock => Dimensions::Ring {
            length_m: context.number_or(element, "length", 0.0, here)?,
            outer_radius: context.auto_length(element, "outerradius")?.unwrap_or(auto_zero),
            inner_radius: context.auto_length(element, "innerradius")?,
            thickness_m: context.number(element, "thickness")?,
        },
        K::LaunchLug => Dimensions::LaunchLug {
            radius_m: context.number_or(element, "radius", 0.0, here)?,
            thickness_m: context.number_or(element, "thickness", 0.0, here)?,
            length_m: context.number_or(element, "length", 0.0, here)?,
        },
        K::RailButton => Dimensions::RailButton {
            outer_diameter_m: context.number_or(element, "outerdiameter", 0.0, here)?,
            inner_diameter_m: context.number_or(element, "innerdiameter", 0.0, here)?,
            height_m: context.number_or(element, "height", 0.0, here)?,
            base_height_m: context.number(element, "baseheight")?.unwrap_or(0.0),
            flange_height_m: context.number(element, "flangeheight")?.unwrap_or(0.0),
            screw_height_m: context.number(element, "screwheight")?.unwrap_or(0.0),
        },
        K::MassComponent => Dimensions::Mass {
            mass_kg: context.number_or(element, "mass", 0.0, here)?,
            packed_length_m: packed(context, element, "packedlength")?,
            packed_radius_m: packed(context, element, "packedradius")?,
            mass_type: element.child_text("masscomponenttype").map(str::to_string),
        },
        K::ShockCord => Dimensions::ShockCord {
            cord_length_m: context.number_or(element, "cordlength", 0.0, here)?,
            packed_length_m: packed(context, element, "packedlength")?,
            packed_radius_m: packed(context, element, "packedradius")?,
        },
        K::Parachute => Dimensions::Parachute {
            diameter_m: context.number_or(element, "diameter", 0.0, here)?,
            cd: recovery_cd(context, element)?,
            line_count: context.count(element, "linecount")?.unwrap_or(0),
            line_length_m: context.number(element, "linelength")?.unwrap_or(0.0),
            line_material: context.material(element, "linematerial")?,
            packed_length_m: packed(context, element, "packedlength")?,
            packed_radius_m: packed(context, element, "packedradius")?,
        },
        K::Streamer => Dimensions::Streamer {
            strip_length_m: context.number_or(element, "striplength", 0.0, here)?,
            strip_width_m: context.number_or(element, "stripwidth", 0.0, here)?,
            cd: recovery_cd(context, element)?,
            packed_length_m: packed(context, element, "packedlength")?,
            packed_radius_m: packed(context, element, "packedradius")?,
        },
    })
}

/// A packed size, which 1.9 and later may write as `auto <value>`.
fn packed(context: &ReadContext, element: &XmlElement, name: &str) -> Result<f64> {
    Ok(context.auto_length(element, name)?.and_then(|length| length.known_m()).unwrap_or(0.0))
}

fn recovery_cd(context: &ReadContext, element: &XmlElement) -> Result<Option<f64>> {
    match element.child("cd") {
        None => Ok(None),
        Some(child) if child.text.trim().starts_with("auto") => Ok(None),
        Some(_) => context.number(element, "cd"),
    }
}

fn read_fin_set(context: &mut ReadContext, element: &XmlElement, kind: ComponentKind, here: &str) -> Result<FinSet> {
    let cross_section = match element.child_text("crosssection").unwrap_or("square") {
        "square" => CrossSection::Square,
        "rounded" => CrossSection::Rounded,
        "airfoil" => CrossSection::Airfoil,
        other => {
            context.note(format!("{here}: fin cross-section \"{}\" unknown, taken as square", shorten(other)));
            CrossSection::Square
        }
    };
    let planform = match kind {
        ComponentKind::TrapezoidFinSet => Planform::Trapezoid {
            root_chord_m: context.number_or(element, "rootchord", 0.0, here)?,
            tip_chord_m: context.number_or(element, "tipchord", 0.0, here)?,
            sweep_m: context.number_or(element, "sweeplength", 0.0, here)?,
            height_m: context.number_or(element, "height", 0.0, here)?,
        },
        ComponentKind::EllipticalFinSet => Planform::Elliptical {
            root_chord_m: context.number_or(element, "rootchord", 0.0, here)?,
            height_m: context.number_or(element, "height", 0.0, here)?,
        },
        _ => {
            let mut points_m = Vec::new();
            if let Some(list) = element.child("finpoints") {
                for point in list.children_named("point") {
                    let x = context.number_attribute(point, "x")?;
                    let y = context.number_attribute(point, "y")?;
                    match (x, y) {
                        (Some(x), Some(y)) => points_m.push((x, y)),
                        _ => {
                            return Err(context
                                .error(point.line, "expected x and y on a fin <point>, found one or none missing"))
                        }
                    }
                }
            }
            Planform::FreeForm { points_m }
        }
    };
    let tab = match (context.number(element, "tabheight")?, context.number(element, "tablength")?) {
        (Some(height_m), Some(length_m)) if height_m > 0.0 && length_m > 0.0 => {
            // 1.1+ writes the position twice: relative to front/center/end and (legacy) top/middle/bottom.
            let position = element
                .children_named("tabposition")
                .find(|p| matches!(p.attribute("relativeto"), Some("front" | "center" | "end")))
                .or_else(|| element.child("tabposition"));
            let (position_m, relative_to) = match position {
                Some(p) => (
                    context.parse_number(&p.text, "tabposition", p.line)?,
                    p.attribute("relativeto").unwrap_or("front").to_string(),
                ),
                None => (0.0, "front".to_string()),
            };
            Some(FinTab { height_m, length_m, position_m, relative_to })
        }
        _ => None,
    };
    Ok(FinSet {
        count: match context.count(element, "instancecount")? {
            Some(count) => count,
            None => context.count(element, "fincount")?.unwrap_or(3),
        },
        angle_offset_deg: match context.number(element, "angleoffset")? {
            Some(value) => value,
            None => context.number(element, "rotation")?.unwrap_or(0.0),
        },
        cant_deg: context.number(element, "cant")?.unwrap_or(0.0),
        thickness_m: context.number_or(element, "thickness", 0.0, here)?,
        cross_section,
        fillet_radius_m: context.number(element, "filletradius")?.unwrap_or(0.0),
        fillet_material: context.material(element, "filletmaterial")?,
        tab,
        planform,
    })
}

fn read_ignition(context: &ReadContext, element: &XmlElement) -> Result<Ignition> {
    Ok(Ignition {
        event: IgnitionEvent::from_xml(element.child_text("ignitionevent").unwrap_or("automatic")),
        delay_s: context.number(element, "ignitiondelay")?.unwrap_or(0.0),
    })
}

fn read_motor_mount(context: &mut ReadContext, mount: &XmlElement, here: &str) -> Result<MotorMount> {
    let mut motors = Vec::new();
    for motor in mount.children_named("motor") {
        let Some(configuration_id) = motor.attribute("configid") else {
            context.note(format!("{here}: a <motor> at line {} has no configid and was passed over", motor.line));
            continue;
        };
        let delay_s = match motor.child_text("delay").map(str::trim) {
            None | Some("none") | Some("") => None,
            Some(text) => Some(context.parse_number(text, "delay", motor.line)?),
        };
        motors.push(OrkMotor {
            configuration_id: configuration_id.to_string(),
            motor_type: motor.child_text("type").map(str::to_string),
            manufacturer: motor.child_text("manufacturer").unwrap_or("").to_string(),
            designation: motor.child_text("designation").unwrap_or("").to_string(),
            digest: motor.child_text("digest").map(str::to_string),
            diameter_m: context.number(motor, "diameter")?,
            length_m: context.number(motor, "length")?,
            delay_s,
        });
    }
    let mut ignitions = Vec::new();
    for block in mount.children_named("ignitionconfiguration") {
        if let Some(id) = block.attribute("configid") {
            ignitions.push((id.to_string(), read_ignition(context, block)?));
        }
    }
    Ok(MotorMount {
        ignition: read_ignition(context, mount)?,
        overhang_m: context.number(mount, "overhang")?.unwrap_or(0.0),
        motors,
        ignitions,
    })
}

fn read_one_deployment(context: &ReadContext, element: &XmlElement) -> Result<Deployment> {
    Ok(Deployment {
        event: DeployEvent::from_xml(element.child_text("deployevent").unwrap_or("ejection")),
        altitude_m: context.number(element, "deployaltitude")?.unwrap_or(200.0),
        delay_s: context.number(element, "deploydelay")?.unwrap_or(0.0),
    })
}

fn read_deployment(context: &ReadContext, element: &XmlElement) -> Result<DeploymentSettings> {
    let mut per_configuration = Vec::new();
    for block in element.children_named("deploymentconfiguration") {
        if let Some(id) = block.attribute("configid") {
            per_configuration.push((id.to_string(), read_one_deployment(context, block)?));
        }
    }
    Ok(DeploymentSettings { default: read_one_deployment(context, element)?, per_configuration })
}

fn read_one_separation(context: &ReadContext, element: &XmlElement) -> Result<Separation> {
    Ok(Separation {
        // OpenRocket's default separation is the stage's ejection charge.
        event: element.child_text("separationevent").unwrap_or("ejection").to_string(),
        altitude_m: context.number(element, "separationaltitude")?.unwrap_or(0.0),
        delay_s: context.number(element, "separationdelay")?.unwrap_or(0.0),
    })
}

fn read_separation(context: &ReadContext, element: &XmlElement) -> Result<Option<SeparationSettings>> {
    let mut per_configuration = Vec::new();
    for block in element.children_named("separationconfiguration") {
        if let Some(id) = block.attribute("configid") {
            per_configuration.push((id.to_string(), read_one_separation(context, block)?));
        }
    }
    Ok(Some(SeparationSettings { default: read_one_separation(context, element)?, per_configuration }))
}
