//! The rocket drawn to scale from the side: the body's outline (nose, tubes, transitions), each
//! fin of each set projected at its roll angle (in plan where it stands up or down, edge-on
//! where it points at the viewer), inner tubes, rings, shoulders and motors dashed inside,
//! launch lugs and rail buttons on top, masses marked where they sit (a packed one as its
//! cylinder, a point mass as a diamond), the centre of gravity and centre of pressure at
//! launch with their usual symbols, a staged rocket's joints between stages with each stage's
//! name, and a caption with the length, diameter, static margin, parachutes and stages.
//!
//! Every part is an SVG element whose `class` names its kind (`nose`, `tube`, `transition`,
//! `fin-plan`, `fin-edge-on`, `inner-tube`, `ring`, `shoulder`, `launch-lug`, `rail-button`,
//! `mass`, `motor`, `cg`, `cp`, `stage-joint`, `stage-name`, `caption`), so a test or a stylesheet finds it. The drawing is
//! [`RocketDrawing::px_per_m`] pixels a metre, the nose tip at [`RocketDrawing::nose_tip_px`].

use std::f64::consts::PI;
use std::fmt::Write as _;

use hpr_api::Result;
use hpr_engine::aero::fin_geometry::FinGeometry;
use hpr_engine::rocket::{Component, ComponentKind, MassKind, Rocket};

use crate::svg::{escape, polygon, px, rectangle, text};

/// The drawing's width, px.
const WIDTH_PX: f64 = 1100.0;
/// The space left and right of the rocket, and above and below it, px.
const MARGIN_PX: f64 = 50.0;
/// The caption's height, px.
const CAPTION_PX: f64 = 56.0;
/// The Mach number the static margin is given at, as `hpr sim` gives it.
const MARGIN_MACH: f64 = 0.3;

const BODY_STYLE: &str = "fill:#e8e8e8;stroke:#000;stroke-width:1.5";
const FIN_STYLE: &str = "fill:#c9d6e8;stroke:#000;stroke-width:1.2";
const INSIDE_STYLE: &str = "fill:none;stroke:#555;stroke-width:1;stroke-dasharray:5,3";
const MOTOR_STYLE: &str = "fill:none;stroke:#c00;stroke-width:1.5;stroke-dasharray:6,3";
const OUTSIDE_STYLE: &str = "fill:#999;stroke:#000;stroke-width:1";
const MASS_STYLE: &str = "fill:#f3d9a4;fill-opacity:0.5;stroke:#a06000;stroke-width:1;stroke-dasharray:2,2";

/// A rocket's drawing and where its scale puts things.
#[derive(Debug, Clone, PartialEq)]
pub struct RocketDrawing {
    /// The SVG text.
    pub svg: String,
    /// Pixels a metre.
    pub px_per_m: f64,
    /// Where the nose tip is, px from the top left corner: the axis runs right from it.
    pub nose_tip_px: (f64, f64),
    /// The drawing's width and height, px.
    pub size_px: (f64, f64),
}

impl RocketDrawing {
    /// Where the point `x_m` aft of the nose tip and `up_m` above the axis is, px.
    pub fn to_px(&self, x_m: f64, up_m: f64) -> (f64, f64) {
        (self.nose_tip_px.0 + x_m * self.px_per_m, self.nose_tip_px.1 - up_m * self.px_per_m)
    }
}

/// The rocket drawn (see the module's documentation).
pub fn draw_rocket(rocket: &Rocket) -> Result<RocketDrawing> {
    let length_m = rocket.body_length_m();
    let px_per_m = (WIDTH_PX - 2.0 * MARGIN_PX) / length_m;
    let half_height_m = half_height_m(rocket)?;
    let height_px = (2.0 * (half_height_m * px_per_m + MARGIN_PX) + CAPTION_PX).ceil();
    let mut drawing = RocketDrawing {
        svg: String::new(),
        px_per_m,
        nose_tip_px: (MARGIN_PX, MARGIN_PX + half_height_m * px_per_m),
        size_px: (WIDTH_PX, height_px),
    };
    let mut body = String::new();
    for (index, section) in rocket.body_sections() {
        let steps = if section.profile.is_some() { 64 } else { 1 };
        let top: Vec<(f64, f64)> = (0..=steps)
            .map(|i| {
                let x_local = section.length_m * i as f64 / steps as f64;
                drawing.to_px(section.x_fore_m + x_local, section.radius_at(x_local))
            })
            .collect();
        let bottom: Vec<(f64, f64)> = top.iter().rev().map(|&(x, y)| (x, 2.0 * drawing.nose_tip_px.1 - y)).collect();
        let outline: Vec<(f64, f64)> = top.into_iter().chain(bottom).collect();
        body.push_str(&polygon(body_class(&rocket.components()[index].kind), &outline, BODY_STYLE));
    }
    let mut outside = String::new();
    let mut inside = String::new();
    for (index, component) in rocket.components().iter().enumerate() {
        // A repeated lug, button or ring is drawn at each of its instances.
        for extent in rocket.instance_extents_m(index) {
            draw_attached(rocket, &drawing, component, index, extent, &mut outside, &mut inside)?;
        }
    }
    for motor in rocket.placed_motors() {
        let offsets: Vec<f64> =
            if motor.count > 1 { vec![motor.cluster_radius_m, -motor.cluster_radius_m] } else { vec![0.0] };
        for offset in offsets {
            let r = motor.diameter_m / 2.0;
            inside.push_str(&rectangle(
                "motor",
                drawing.to_px(motor.forward_end_m, offset + r),
                drawing.to_px(motor.nozzle_m, offset - r),
                MOTOR_STYLE,
            ));
        }
    }
    let stages = stage_joints(rocket, &drawing, half_height_m);
    let margin = rocket.margin(0.0, MARGIN_MACH)?;
    let marks = stages + &cg_symbol(drawing.to_px(margin.cg_m, 0.0)) + &cp_symbol(drawing.to_px(margin.cp_m, 0.0));
    let caption = caption(rocket, &margin, (MARGIN_PX, height_px - CAPTION_PX + 18.0))?;
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">",
        w = px(WIDTH_PX),
        h = px(height_px)
    );
    let _ = writeln!(svg, "<title>{}</title>", escape(rocket.name()));
    let _ = writeln!(svg, "<rect class=\"background\" width=\"100%\" height=\"100%\" fill=\"#fff\"/>");
    // Outside parts first so the body covers their roots; inside parts over the body, dashed.
    for layer in [&outside, &body, &inside, &marks, &caption] {
        svg.push_str(layer);
    }
    svg.push_str("</svg>\n");
    drawing.svg = svg;
    Ok(drawing)
}

/// A staged rocket's stages: a dashed line across the body where each stage below the top one
/// joins the stack above it, and each stage's name over its fore end.
fn stage_joints(rocket: &Rocket, drawing: &RocketDrawing, half_height_m: f64) -> String {
    let mut joints = String::new();
    for (index, stage) in rocket.stages().iter().enumerate() {
        let x_m = rocket.component_extents_m().get(stage.first_component).map_or(0.0, |extent| extent.0);
        if index > 0 {
            let (top, bottom) = (drawing.to_px(x_m, half_height_m), drawing.to_px(x_m, -half_height_m));
            let _ = writeln!(
                joints,
                "<line class=\"stage-joint\" x1=\"{x}\" y1=\"{y1}\" x2=\"{x}\" y2=\"{y2}\" stroke=\"#06c\" stroke-width=\"1.5\" stroke-dasharray=\"8,4\"/>",
                x = px(top.0),
                y1 = px(top.1),
                y2 = px(bottom.1)
            );
        }
        let (x, y) = drawing.to_px(x_m, half_height_m);
        joints.push_str(&text("stage-name", (x + 4.0, y - 8.0), 13.0, "start", &stage.name));
    }
    joints
}

fn body_class(kind: &ComponentKind) -> &'static str {
    match kind {
        ComponentKind::Nose(_) => "nose",
        ComponentKind::Transition(_) => "transition",
        _ => "tube",
    }
}

/// How far above the axis the drawing reaches: the body, fin tips, lugs and buttons, m.
fn half_height_m(rocket: &Rocket) -> Result<f64> {
    let mut half = rocket.reference_diameter_m() / 2.0;
    for (index, component) in rocket.components().iter().enumerate() {
        for (x_fore, _) in rocket.instance_extents_m(index) {
            let top = match &component.kind {
                ComponentKind::FinSet(fins) => {
                    rocket.body_radius_at_m(x_fore) + FinGeometry::new(&fins.planform)?.span_m
                }
                ComponentKind::LaunchLug(lug) => rocket.body_radius_at_m(x_fore) + 2.0 * lug.outer_radius_m,
                ComponentKind::TubeFinSet(tubes) => rocket.body_radius_at_m(x_fore) + 2.0 * tubes.outer_radius_m,
                ComponentKind::RailButton(button) => rocket.body_radius_at_m(x_fore) + button.height_m,
                _ => 0.0,
            };
            half = half.max(top);
        }
    }
    Ok(half)
}

/// The inside radius of the body part a part is attached to, m (its outer radius less its wall;
/// the body's radius there for a solid part).
fn parent_inner_radius_m(rocket: &Rocket, component: &Component, x_m: f64) -> f64 {
    let outer = rocket.body_radius_at_m(x_m);
    let wall = match component.parent.and_then(|p| rocket.components().get(p)).map(|c| &c.kind) {
        Some(ComponentKind::BodyTube(tube)) => tube.wall_m,
        Some(ComponentKind::Nose(nose)) => nose.wall_m.unwrap_or(0.0),
        Some(ComponentKind::Transition(transition)) => transition.wall_m.unwrap_or(0.0),
        _ => 0.0,
    };
    (outer - wall).max(0.0)
}

/// The parts that are not the body's outline, each into the layer it belongs to.
fn draw_attached(
    rocket: &Rocket,
    drawing: &RocketDrawing,
    component: &Component,
    index: usize,
    (x_fore, x_aft): (f64, f64),
    outside: &mut String,
    inside: &mut String,
) -> Result<()> {
    let body_r = rocket.body_radius_at_m(x_fore);
    match &component.kind {
        ComponentKind::Nose(nose) => {
            if let Some(shoulder) = nose.shoulder {
                let next = rocket.components().get(index + 1);
                let inner = match next.map(|c| &c.kind) {
                    Some(ComponentKind::BodyTube(tube)) => rocket.body_radius_at_m(x_aft + 1e-9) - tube.wall_m,
                    _ => rocket.body_radius_at_m(x_aft) - shoulder.wall_m,
                };
                let r = shoulder.outer_radius_m.unwrap_or(inner);
                let (a, b) = (drawing.to_px(x_aft, r), drawing.to_px(x_aft + shoulder.length_m, -r));
                inside.push_str(&rectangle("shoulder", a, b, INSIDE_STYLE));
            }
        }
        ComponentKind::FinSet(fins) => {
            let geometry = FinGeometry::new(&fins.planform)?;
            for fin in 0..fins.count {
                // Fin 0 stands straight up; the rest follow round the body.
                let roll = 2.0 * PI * f64::from(fin) / f64::from(fins.count);
                let (up, toward_viewer) = (roll.cos(), roll.sin());
                if up.abs() < 0.05 && toward_viewer.abs() > 0.99 {
                    let t = fins.thickness_m / 2.0;
                    let (a, b) = (drawing.to_px(x_fore, t), drawing.to_px(x_fore + geometry.root_chord_m, -t));
                    inside.push_str(&rectangle("fin-edge-on", a, b, FIN_STYLE));
                } else {
                    let points: Vec<(f64, f64)> =
                        geometry.polygon_m.iter().map(|[x, y]| drawing.to_px(x_fore + x, (body_r + y) * up)).collect();
                    outside.push_str(&polygon("fin-plan", &points, FIN_STYLE));
                }
            }
        }
        ComponentKind::InnerTube(tube) => {
            let class = if tube.motor_mount.is_some() { "inner-tube motor-mount" } else { "inner-tube" };
            let (a, b) = (drawing.to_px(x_fore, tube.outer_radius_m), drawing.to_px(x_aft, -tube.outer_radius_m));
            inside.push_str(&rectangle(class, a, b, INSIDE_STYLE));
        }
        ComponentKind::Ring(ring) => {
            let r = ring.outer_radius_m.unwrap_or_else(|| parent_inner_radius_m(rocket, component, x_fore));
            let (a, b) = (drawing.to_px(x_fore, r), drawing.to_px(x_aft.max(x_fore + ring.length_m), -r));
            inside.push_str(&rectangle("ring", a, b, INSIDE_STYLE));
        }
        ComponentKind::LaunchLug(lug) => {
            let (a, b) = (drawing.to_px(x_fore, body_r), drawing.to_px(x_aft, body_r + 2.0 * lug.outer_radius_m));
            outside.push_str(&rectangle("launch-lug", a, b, OUTSIDE_STYLE));
        }
        ComponentKind::TubeFinSet(tubes) => {
            // A tube above the body and one below it, as the side view shows them.
            let d = 2.0 * tubes.outer_radius_m;
            for (near, far) in [(body_r, body_r + d), (-body_r, -body_r - d)] {
                let (a, b) = (drawing.to_px(x_fore, near), drawing.to_px(x_aft, far));
                outside.push_str(&rectangle("tube-fins", a, b, OUTSIDE_STYLE));
            }
        }
        ComponentKind::RailButton(button) => {
            let (a, b) = (drawing.to_px(x_fore, body_r), drawing.to_px(x_aft, body_r + button.height_m));
            outside.push_str(&rectangle("rail-button", a, b, OUTSIDE_STYLE));
        }
        ComponentKind::Mass(mass) => {
            let class = format!("mass mass-{}", mass_kind_name(mass.kind));
            if mass.packed_length_m > 0.0 {
                let r = if mass.packed_radius_m > 0.0 {
                    mass.packed_radius_m
                } else {
                    parent_inner_radius_m(rocket, component, x_fore)
                };
                let (a, b) = (drawing.to_px(x_fore, r), drawing.to_px(x_fore + mass.packed_length_m, -r));
                inside.push_str(&rectangle(&class, a, b, MASS_STYLE));
            } else {
                let (x, y) = drawing.to_px(x_fore, 0.0);
                let diamond = [(x, y - 6.0), (x + 6.0, y), (x, y + 6.0), (x - 6.0, y)];
                inside.push_str(&polygon(&class, &diamond, "fill:#a06000;stroke:none"));
            }
        }
        ComponentKind::BodyTube(_) | ComponentKind::Transition(_) => {}
    }
    Ok(())
}

fn mass_kind_name(kind: MassKind) -> &'static str {
    match kind {
        MassKind::Mass => "mass",
        MassKind::ShockCord => "shock-cord",
        MassKind::Parachute => "parachute",
        MassKind::Streamer => "streamer",
    }
}

/// The centre-of-gravity symbol: a circle quartered, two opposite quarters black.
fn cg_symbol((x, y): (f64, f64)) -> String {
    let r = 9.0;
    format!(
        "<g class=\"cg\"><circle cx=\"{cx}\" cy=\"{cy}\" r=\"{r}\" fill=\"#fff\" stroke=\"#000\" stroke-width=\"1.5\"/>\
<path d=\"M{cx},{cy} L{cx},{top} A{r},{r} 0 0,1 {right},{cy} Z M{cx},{cy} L{cx},{bottom} A{r},{r} 0 0,1 {left},{cy} Z\" fill=\"#000\"/></g>\n",
        cx = px(x),
        cy = px(y),
        top = px(y - r),
        bottom = px(y + r),
        left = px(x - r),
        right = px(x + r),
    )
}

/// The centre-of-pressure symbol: a red ring with a dot.
fn cp_symbol((x, y): (f64, f64)) -> String {
    format!(
        "<g class=\"cp\"><circle cx=\"{cx}\" cy=\"{cy}\" r=\"9\" fill=\"#fff\" stroke=\"#c00\" stroke-width=\"2\"/>\
<circle cx=\"{cx}\" cy=\"{cy}\" r=\"3\" fill=\"#c00\"/></g>\n",
        cx = px(x),
        cy = px(y)
    )
}

/// The caption's two lines: what the rocket measures and what it flies with.
fn caption(rocket: &Rocket, margin: &hpr_engine::rocket::Margin, (x, y): (f64, f64)) -> Result<String> {
    let first = format!(
        "{}: length {:.3} m, diameter {:.1} mm, static margin {:.2} cal at launch (Mach {MARGIN_MACH})",
        rocket.name(),
        rocket.body_length_m(),
        1000.0 * rocket.reference_diameter_m(),
        margin.margin_cal
    );
    let motors: Vec<String> = rocket.placed_motors().into_iter().map(|m| m.designation).collect();
    let chutes: Vec<&str> = rocket.parachute_devices().iter().map(|p| p.name.as_str()).collect();
    let mut second = format!(
        "CG {:.3} m and CP {:.3} m aft of the nose tip; motor {}; parachutes {}",
        margin.cg_m,
        margin.cp_m,
        if motors.is_empty() { "none".to_owned() } else { motors.join(", ") },
        if chutes.is_empty() { "none".to_owned() } else { chutes.join(", ") }
    );
    if !rocket.stages().is_empty() {
        let names: Vec<&str> = rocket.stages().iter().map(|stage| stage.name.as_str()).collect();
        let _ = write!(second, "; stages {}", names.join(", "));
    }
    Ok(format!(
        "<g class=\"caption\">{}{}</g>\n",
        text("caption-line", (x, y), 15.0, "start", &first),
        text("caption-line", (x, y + 20.0), 13.0, "start", &second)
    ))
}
