//! From an [`OrkDocument`] to a rocket hpr flies, in one flight configuration.
//!
//! hpr flies one stack: the body parts of the active stages, nose to tail, with every part
//! inside or on them attached to the body part that holds it, at the position OpenRocket
//! computes (its top, middle, bottom or absolute rule, OpenRocket reference §4.2).
//! Masses OpenRocket derives from a part's material (parachutes, shock cords, streamers, rail
//! buttons, fin tabs and fillets) are computed here the way its documentation states them (§7.3);
//! every other part's mass is computed by the rocket from its shape and the stored density.
//! What is not flown, or flown differently, goes into the rocket's notes; what cannot be flown
//! at all (a separation at an altitude or apogee, a part hpr has no model of) is an
//! [`HprError::Unsupported`] that names the part, its line and why.
//!
//! One file a concern: [`stack`] (the body parts nose to tail, their shoulders and the stages'
//! overrides), [`placement`] (OpenRocket's axial rules), [`fins`], [`tubes`] (inner tubes,
//! rings, couplers), [`guides`] (lugs and buttons), [`masses`] (masses, packed devices, pods),
//! [`motors`] and [`recovery_devices`]; this file holds the builder they share and the walk of
//! a body part's attached parts.

mod beside;
mod fins;
mod guides;
mod masses;
mod motors;
mod placement;
mod recovery_devices;
mod repeats;
mod stack;
mod tubes;

use std::f64::consts::PI;

use hpr_api::{HprError, Result};
use hpr_engine::motor::Motor;
use hpr_engine::rocket::{
    self as r, Component, ComponentKind as RKind, Design, MassKind, PartMaterial, Rocket, RocketOverrides,
    REGULAR_PAINT_ROUGHNESS_M,
};

use super::configuration::{choose_configuration, configuration_label, numbered_stages};
use super::document::{ComponentKind as K, Dimensions, FlightConfiguration, OrkComponent, OrkDocument};
use super::odd_geometry;
use placement::{attached_length_m, front_m, tubes_among};
pub(crate) use stack::profile;

/// How to read a design for flight.
#[derive(Debug, Clone, Default)]
pub struct OrkFlightOptions {
    /// The configuration to fly (an id, a name, a label such as `[H128W-P]` or a 1-based
    /// number); the file's default or only one when `None`.
    pub configuration: Option<String>,
    /// Fly the file's parachutes and streamers at their events.
    pub recovery: bool,
    /// A motor flown in place of the file's, in every mount that has one in the configuration
    /// (or in the first mount when the configuration has none).
    pub motor_override: Option<Motor>,
}

/// A rocket read from a `.ork` file, with the configuration it was read in.
#[derive(Debug, Clone)]
pub struct OrkFlightDesign {
    /// The rocket (its notes say what reading the file passed over or interpreted).
    pub rocket: Rocket,
    /// The configuration's id, if the file has configurations.
    pub configuration_id: Option<String>,
    /// The configuration as people read it (its name, or its motors).
    pub configuration_label: Option<String>,
    /// A whole-rocket drag coefficient the file sets (a stage's CD override that covers its
    /// subcomponents), for a flight to use in place of hpr's own drag.
    pub cd_override: Option<f64>,
    /// The motors not in hpr's catalogue that fly from the thrust and masses a stored
    /// simulation of the configuration recorded (see `stored_motor`), by name; their masses are
    /// OpenRocket's, so they say nothing of hpr's.
    pub motors_from_stored_thrust: Vec<String>,
}

/// OpenRocket's default parachute drag coefficient, used for `cd=auto` (OpenRocket
/// reference §5).
pub const OPENROCKET_PARACHUTE_CD: f64 = 0.8;

/// One body part's place: its component index, front, length and inner radius.
#[derive(Clone, Copy)]
struct Frame {
    body_index: usize,
    /// The room inside that body part (its inner radius, 0 for a solid part), m: what hpr's
    /// parts in it must fit, whatever inner part holds them in the file.
    room_m: f64,
    /// Its outer radius (the mean of its ends for a transition), m, for the fillets of fins on it.
    radius_m: f64,
    /// For a filled nose or transition, the inner radius OpenRocket still gives its aft end: the
    /// aft radius less the wall it keeps for a filled part (the file does not store it; its
    /// default, [`OPENROCKET_DEFAULT_WALL_M`]), m. An automatic ring radius there uses it.
    filled_aft_inner_m: Option<f64>,
}

/// The wall OpenRocket gives a nose or transition when none is stored (`SymmetricComponent`'s
/// default thickness, 2 mm); a filled part keeps it for the inner radius it reports, which sets
/// the automatic outer radius of a coupler at its aft end (`ThicknessRingComponent`).
const OPENROCKET_DEFAULT_WALL_M: f64 = 0.002;

struct Builder<'a> {
    configuration: Option<&'a FlightConfiguration>,
    design: Design,
    notes: Vec<String>,
    /// Motor mounts met: (component index in the design, the ork component, stage number, in a
    /// parallel stage).
    mounts: Vec<(usize, &'a OrkComponent, u32)>,
    /// Recovery devices met, with their stage.
    devices: Vec<(&'a OrkComponent, u32)>,
    stage_number: u32,
    /// The parallel stages: OpenRocket's number, the component, and whether it is on.
    parallel_stages: Vec<(u32, &'a OrkComponent, bool)>,
    /// Sets to fly beside the stack, met while attaching the current stage's parts.
    side_groups: Vec<beside::SideGroup<'a>>,
    /// For each of hpr's stages in order, the OpenRocket stage number its mounts and devices
    /// carry (empty for a rocket of one stage).
    stage_keys: Vec<u32>,
    /// How many of those stages fly beside the stack.
    beside_stages: usize,
    /// The inner tubes beside the parts being attached: (front m, aft end m, outer radius m),
    /// for a centering ring's automatic inner radius.
    sibling_tubes: Vec<(f64, f64, f64)>,
    /// The body part whose parts are being attached is a tube as thick as its radius: no part
    /// fits inside it, so its inner parts fly as masses (`odd_geometry::inner_part_mass`).
    solid_host: bool,
}

/// An attached part where it sits: the part, the body part that holds it, its front aft of the
/// nose tip, m, and its overrides.
#[derive(Clone, Copy)]
struct Placed<'a> {
    component: &'a OrkComponent,
    frame: Frame,
    front: f64,
    overrides: r::Overrides,
}

/// The part an attached part is placed against: its front, m, its length, m, and the room
/// inside it, m.
#[derive(Clone, Copy)]
struct Host {
    front_m: f64,
    length_m: f64,
    inner_radius_m: f64,
}

fn roughness(component: &OrkComponent) -> f64 {
    component.finish.map_or(REGULAR_PAINT_ROUGHNESS_M, |finish| finish.roughness_m())
}

fn material(component: &OrkComponent) -> PartMaterial {
    match &component.material {
        Some(material) => PartMaterial { name: material.name.clone(), density_kg_m3: material.density },
        None => PartMaterial { name: "none".into(), density_kg_m3: 0.0 },
    }
}

fn where_(component: &OrkComponent) -> String {
    format!("{} `{}` (line {})", component.kind.element_name(), component.name, component.line)
}

impl<'a> Builder<'a> {
    fn note(&mut self, note: impl Into<String>) {
        let note = note.into();
        if !self.notes.contains(&note) {
            self.notes.push(note);
        }
    }

    fn push(&mut self, name: &str, kind: RKind, parent: Option<usize>, overrides: r::Overrides) -> usize {
        self.design.components.push(Component { name: name.to_string(), kind, parent, overrides });
        self.design.components.len() - 1
    }

    fn part_overrides(&mut self, component: &OrkComponent, body: bool) -> r::Overrides {
        let o = component.overrides;
        let covers = o.mass_covers_subcomponents || o.cg_covers_subcomponents || o.cd_covers_subcomponents;
        if body && covers {
            let mixed = (o.mass_kg.is_some() && !o.mass_covers_subcomponents)
                || (o.cg_m.is_some() && !o.cg_covers_subcomponents)
                || (o.cd.is_some() && !o.cd_covers_subcomponents);
            if mixed {
                self.note(format!(
                    "{}: its overrides cover its subcomponents for some values and not others; hpr applies all of them to the part with its subcomponents",
                    where_(component)
                ));
            }
        }
        r::Overrides { mass_kg: o.mass_kg, cg_m: o.cg_m, overrides_subcomponents: body && covers, cd: o.cd }
    }

    /// Adds an attached part (and its subtree) held by the body part in `frame`.
    fn attach(
        &mut self,
        component: &'a OrkComponent,
        frame: Frame,
        host_front_m: f64,
        host_length_m: f64,
        previous_end_m: f64,
        host_inner_radius_m: f64,
    ) -> Result<f64> {
        let front = front_m(component, host_front_m, host_length_m, previous_end_m);
        let length = attached_length_m(component);
        // An attached part whose mass override covers its subcomponents stands for them: their
        // masses are not added again (recovery devices and motor mounts inside still count).
        let covers_children = component.overrides.mass_covers_subcomponents && component.overrides.mass_kg.is_some();
        let overrides = self.part_overrides(component, false);
        let mut own_inner_radius = host_inner_radius_m;
        if self.solid_host {
            if let Some(weighed) = odd_geometry::inner_part_mass(component, host_inner_radius_m) {
                return self.attach_as_mass(component, frame, front, weighed, overrides);
            }
        }
        let part = Placed { component, frame, front, overrides };
        let host = Host { front_m: host_front_m, length_m: host_length_m, inner_radius_m: host_inner_radius_m };
        match &component.dimensions {
            Dimensions::Fins(fins) => self.attach_fins(part, fins),
            Dimensions::TubeFins { count, length_m, radius, thickness_m, .. } => {
                self.attach_tube_fins(part, (*count, *length_m, radius, *thickness_m))
            }
            Dimensions::InnerTube { length_m, outer_radius_m, thickness_m, cluster } => {
                own_inner_radius = self.attach_inner_tube(part, (length_m, outer_radius_m, thickness_m, cluster));
            }
            Dimensions::Ring { length_m, outer_radius, inner_radius, thickness_m } => {
                own_inner_radius = self.attach_ring(part, host, (length_m, outer_radius, inner_radius, thickness_m));
            }
            Dimensions::LaunchLug { radius_m, thickness_m, length_m } => {
                self.attach_launch_lug(part, (radius_m, thickness_m, length_m))
            }
            Dimensions::RailButton {
                outer_diameter_m,
                inner_diameter_m,
                height_m,
                base_height_m,
                flange_height_m,
                ..
            } => self.attach_rail_button(
                part,
                (outer_diameter_m, inner_diameter_m, height_m, base_height_m, flange_height_m),
            ),
            Dimensions::Mass { mass_kg, packed_length_m, packed_radius_m, .. } => {
                self.push_mass(
                    component,
                    *mass_kg,
                    *packed_length_m,
                    *packed_radius_m,
                    MassKind::Mass,
                    front,
                    frame,
                    overrides,
                );
            }
            Dimensions::ShockCord { cord_length_m, packed_length_m, packed_radius_m } => {
                let density = component.material.as_ref().map_or(0.0, |m| m.density);
                let mass = cord_length_m * density;
                self.push_mass(
                    component,
                    mass,
                    *packed_length_m,
                    *packed_radius_m,
                    MassKind::ShockCord,
                    front,
                    frame,
                    overrides,
                );
            }
            Dimensions::Parachute {
                diameter_m,
                line_count,
                line_length_m,
                line_material,
                packed_length_m,
                packed_radius_m,
                ..
            } => {
                // Canopy area times its surface density plus the shroud lines (OpenRocket reference §5).
                let surface = component.material.as_ref().map_or(0.0, |m| m.density);
                let line = line_material.as_ref().map_or(0.0, |m| m.density);
                let mass = PI * (diameter_m / 2.0).powi(2) * surface + f64::from(*line_count) * line_length_m * line;
                self.push_mass(
                    component,
                    mass,
                    *packed_length_m,
                    *packed_radius_m,
                    MassKind::Parachute,
                    front,
                    frame,
                    overrides,
                );
                self.devices.push((component, self.stage_number));
            }
            Dimensions::Streamer { strip_length_m, strip_width_m, packed_length_m, packed_radius_m, .. } => {
                let surface = component.material.as_ref().map_or(0.0, |m| m.density);
                let mass = strip_length_m * strip_width_m * surface;
                self.push_mass(
                    component,
                    mass,
                    *packed_length_m,
                    *packed_radius_m,
                    MassKind::Streamer,
                    front,
                    frame,
                    overrides,
                );
                self.devices.push((component, self.stage_number));
            }
            Dimensions::Assembly
                if component.kind == K::PodSet
                    && !self.carries_motors(component)
                    && !has_pod_bodies_in_the_flow(component, frame.radius_m) =>
            {
                return self.attach_pods(component, frame, front)
            }
            Dimensions::Assembly => return self.defer_beside(component, frame, front),
            Dimensions::Symmetric { .. } | Dimensions::BodyTube { .. } => {
                return Err(HprError::Unsupported(format!(
                    "{}: a body part inside another part is not something hpr can fly",
                    where_(component)
                )))
            }
        }
        // Children sit on or in this part: placed against its extent.
        let saved_tubes = std::mem::replace(&mut self.sibling_tubes, tubes_among(&component.children, front, length));
        let mut previous_end = front;
        for child in &component.children {
            if covers_children && !matches!(child.kind, K::Parachute | K::Streamer) && child.motor_mount.is_none() {
                if !child.children.is_empty() {
                    self.skip_masses_keep_devices(child);
                }
                continue;
            }
            let before = self.design.components.len();
            previous_end = self.attach(child, frame, front, length, previous_end, own_inner_radius)?;
            if covers_children {
                // Only the device's drag flies; its mass is in the parent's override.
                for added in &mut self.design.components[before..] {
                    if let RKind::Mass(mass) = &mut added.kind {
                        mass.mass_kg = 0.0;
                    }
                }
            }
        }
        self.sibling_tubes = saved_tubes;
        Ok(front + length)
    }
}

/// True when every pod of the set is a little rocket of body parts of some length and width,
/// outside the body part it sits on (of outer radius `host_radius_m`), which fly beside the stack
/// with their own lift and drag ([`beside`]). A set that holds other parts directly, a body part
/// of no length or width (OpenRocket's "phantom" tube, which only holds fins off the axis), or
/// pods inside the body they sit on (vanes round a motor tube) fly as masses with their fins on
/// the main body ([`Builder::attach_pods`]).
fn has_pod_bodies_in_the_flow(pods: &OrkComponent, host_radius_m: f64) -> bool {
    let real = |part: &OrkComponent| match &part.dimensions {
        Dimensions::BodyTube { length_m, radius, .. } => *length_m > 0.0 && radius.known_m().is_none_or(|r| r > 0.0),
        Dimensions::Symmetric { length_m, .. } => *length_m > 0.0,
        _ => false,
    };
    if pods.children.is_empty() || !pods.children.iter().all(real) {
        return false;
    }
    let mut entries: Vec<stack::BodyEntry<'_>> = pods.children.iter().map(stack::BodyEntry::new).collect();
    stack::resolve_body_radii(&mut entries);
    let own_radius_m = entries.iter().map(stack::BodyEntry::largest_radius_m).fold(0.0, f64::max);
    pods.radial.axis_distance_m(host_radius_m, own_radius_m) + own_radius_m > host_radius_m
}

/// The rocket of one configuration of a `.ork` design.
pub fn rocket_from_ork(document: &OrkDocument, options: &OrkFlightOptions) -> Result<OrkFlightDesign> {
    let configuration = choose_configuration(document, options.configuration.as_deref())?;
    let config_id = configuration.map(|c| c.id.as_str());
    let label = configuration.map(|c| configuration_label(document, c));
    let stages = numbered_stages(document, configuration);
    let context = |message: String| {
        format!("{}, configuration `{}`: {message}", document.file_name, label.as_deref().unwrap_or("none"))
    };
    // Before any part is built: counts nested in pods multiply.
    repeats::check(&document.rocket.stages).map_err(|error| HprError::invalid(context(error.to_string())))?;

    let mut notes: Vec<String> = document.notes.clone();
    if document.format_version.minor < 10 {
        notes.push(format!(
            "written in format {} by {}, older than OpenRocket 24.12's 1.10",
            document.format_version,
            document.creator.as_deref().unwrap_or("an unknown program")
        ));
    }
    let (active_axial, bottom_stage, mut stage_plan) = stack::active_stages(&stages, config_id, &mut notes, &context)?;
    let (entries, max_radius_m) = stack::body_entries(&active_axial, &context)?;

    let mut builder = Builder {
        configuration,
        design: Design {
            name: document.rocket.name.clone(),
            diameter_m: 2.0 * max_radius_m,
            components: Vec::new(),
            motors: Vec::new(),
            parachutes: Vec::new(),
            overrides: RocketOverrides::default(),
            body_lift: true,
            base_drag: hpr_engine::aero::drag::BaseDrag::OpenRocket,
            configuration: label.clone(),
            notes: Vec::new(),
            stages: Vec::new(),
            unchecked: Default::default(),
        },
        notes,
        mounts: Vec::new(),
        devices: Vec::new(),
        stage_number: 0,
        parallel_stages: stages
            .iter()
            .filter(|s| s.stage.kind == K::ParallelStage)
            .map(|s| (s.number, s.stage, s.active))
            .collect(),
        side_groups: Vec::new(),
        stage_keys: Vec::new(),
        beside_stages: 0,
        sibling_tubes: Vec::new(),
        solid_host: false,
    };

    let cd_override = stack::build_stack(&mut builder, &active_axial, &entries, &mut stage_plan, &context)?;
    match document.rocket.reference {
        super::document::ReferenceType::Maximum => {}
        _ => builder.note("the file's reference diameter is not the largest; hpr's coefficients use the largest body diameter (the forces are the same)"),
    }

    let motors_from_stored_thrust =
        motors::add_motors(&mut builder, document, options, bottom_stage, config_id, &context)?;
    let stage_numbers = builder.stage_keys.clone();
    recovery_devices::add_recovery(&mut builder, options, &stage_numbers, &context)?;

    let mut design = builder.design;
    design.notes = builder.notes;
    design.stages = stage_plan;
    // OpenRocket sums a mass wherever the file puts it, even well past the rocket's end; hpr
    // flies it there too, noted (a design that cannot be laid out is refused just below).
    let off_the_rocket = r::parts_off_the_rocket(&design).unwrap_or_default();
    if !off_the_rocket.is_empty() {
        design.unchecked.placement = true;
        for part in off_the_rocket {
            design.notes.push(format!("{part}: flown there, as OpenRocket flies it without checking"));
        }
    }
    let rocket = Rocket::from_design(design).map_err(|error| match error {
        HprError::InvalidInput(message) => HprError::InvalidInput(context(message)),
        other => other,
    })?;
    Ok(OrkFlightDesign {
        rocket,
        configuration_id: config_id.map(str::to_string),
        configuration_label: label,
        cd_override,
        motors_from_stored_thrust,
    })
}
