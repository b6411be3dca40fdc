//! The `.ork` design as read: hpr's own tree of plain structs, one field per value OpenRocket
//! stores, in SI units (metres, kilograms, seconds), angles in degrees as the file has them
//! (`_deg`) except the wind direction, which OpenRocket stores in radians (`_rad`).
//!
//! Nothing here is interpreted yet: an `auto` radius stays [`AutoLength::Auto`], an event stays
//! the event the file names. The mapping to a flyable rocket is in `ork::to_rocket`.

use serde::{Deserialize, Serialize};

use super::container::Container;

/// A whole `.ork` file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrkDocument {
    /// The file's name as given to the reader (for messages).
    pub file_name: String,
    /// How the XML was stored.
    pub container: Container,
    /// The format version from `<openrocket version="X.Y">`.
    pub format_version: FormatVersion,
    /// The `creator` attribute, such as "OpenRocket 24.12".
    pub creator: Option<String>,
    /// The design.
    pub rocket: OrkRocket,
    /// The stored simulations, in file order.
    pub simulations: Vec<OrkSimulation>,
    /// The container's other entries (decals, preview image).
    pub attachments: Vec<String>,
    /// What the reader passed over or interpreted, one line each.
    pub notes: Vec<String>,
}

/// A format version `major.minor`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct FormatVersion {
    /// The part before the dot (always 1 so far).
    pub major: u32,
    /// The part after the dot (0 to 11).
    pub minor: u32,
}

impl FormatVersion {
    /// The oldest version read.
    pub const OLDEST: FormatVersion = FormatVersion { major: 1, minor: 0 };
    /// The newest version read.
    pub const NEWEST: FormatVersion = FormatVersion { major: 1, minor: 11 };
}

impl std::fmt::Display for FormatVersion {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(formatter, "{}.{}", self.major, self.minor)
    }
}

/// How the reference diameter is chosen (`<referencetype>`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ReferenceType {
    /// The largest body diameter (OpenRocket's default).
    Maximum,
    /// The nose cone's base diameter.
    NoseCone,
    /// A length the user gave (`<customreference>`), m.
    Custom {
        /// The reference length (diameter), m.
        length_m: f64,
    },
}

/// The `<rocket>` element.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrkRocket {
    /// The design's name.
    pub name: String,
    /// The designer, if given.
    pub designer: Option<String>,
    /// How the reference diameter is chosen.
    pub reference: ReferenceType,
    /// The flight configurations, in file order.
    pub configurations: Vec<FlightConfiguration>,
    /// The stages (and, inside them, everything else), top stage first.
    pub stages: Vec<OrkComponent>,
}

/// One flight configuration (`<motorconfiguration configid=…>`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlightConfiguration {
    /// Its UUID.
    pub id: String,
    /// Its name, which may hold OpenRocket placeholders such as `{motors}`.
    pub name: Option<String>,
    /// Whether the file marks it as the default.
    pub is_default: bool,
    /// `(stage number, active)` pairs (format 1.8 and later); empty means every stage is active.
    pub stage_active: Vec<(u32, bool)>,
}

/// The kind of a component, by the XML element OpenRocket writes for it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ComponentKind {
    /// `<stage>`: an axial stage.
    Stage,
    /// `<parallelstage>`: strap-on boosters.
    ParallelStage,
    /// `<podset>`: pods, not a stage.
    PodSet,
    /// `<nosecone>`.
    NoseCone,
    /// `<bodytube>`.
    BodyTube,
    /// `<transition>`.
    Transition,
    /// `<trapezoidfinset>`.
    TrapezoidFinSet,
    /// `<ellipticalfinset>`.
    EllipticalFinSet,
    /// `<freeformfinset>`.
    FreeformFinSet,
    /// `<tubefinset>`.
    TubeFinSet,
    /// `<innertube>`.
    InnerTube,
    /// `<tubecoupler>`.
    TubeCoupler,
    /// `<centeringring>`.
    CenteringRing,
    /// `<bulkhead>`.
    Bulkhead,
    /// `<engineblock>`.
    EngineBlock,
    /// `<launchlug>`.
    LaunchLug,
    /// `<railbutton>`.
    RailButton,
    /// `<masscomponent>`.
    MassComponent,
    /// `<shockcord>`.
    ShockCord,
    /// `<parachute>`.
    Parachute,
    /// `<streamer>`.
    Streamer,
}

impl ComponentKind {
    /// Every kind, with its XML element name.
    pub const ALL: [(ComponentKind, &'static str); 21] = [
        (ComponentKind::Stage, "stage"),
        (ComponentKind::ParallelStage, "parallelstage"),
        (ComponentKind::PodSet, "podset"),
        (ComponentKind::NoseCone, "nosecone"),
        (ComponentKind::BodyTube, "bodytube"),
        (ComponentKind::Transition, "transition"),
        (ComponentKind::TrapezoidFinSet, "trapezoidfinset"),
        (ComponentKind::EllipticalFinSet, "ellipticalfinset"),
        (ComponentKind::FreeformFinSet, "freeformfinset"),
        (ComponentKind::TubeFinSet, "tubefinset"),
        (ComponentKind::InnerTube, "innertube"),
        (ComponentKind::TubeCoupler, "tubecoupler"),
        (ComponentKind::CenteringRing, "centeringring"),
        (ComponentKind::Bulkhead, "bulkhead"),
        (ComponentKind::EngineBlock, "engineblock"),
        (ComponentKind::LaunchLug, "launchlug"),
        (ComponentKind::RailButton, "railbutton"),
        (ComponentKind::MassComponent, "masscomponent"),
        (ComponentKind::ShockCord, "shockcord"),
        (ComponentKind::Parachute, "parachute"),
        (ComponentKind::Streamer, "streamer"),
    ];

    /// The kind written as this XML element, if it is a component.
    pub fn from_element(name: &str) -> Option<ComponentKind> {
        Self::ALL.iter().find(|(_, element)| *element == name).map(|(kind, _)| *kind)
    }

    /// The XML element name.
    pub fn element_name(self) -> &'static str {
        Self::ALL.iter().find(|(kind, _)| *kind == self).map(|(_, element)| *element).unwrap_or("component")
    }

    /// True for the body parts stacked nose to tail (nose cones, body tubes, transitions).
    pub fn is_body_part(self) -> bool {
        matches!(self, ComponentKind::NoseCone | ComponentKind::BodyTube | ComponentKind::Transition)
    }
}

/// Where a component sits along its parent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AxialMethod {
    /// Right after the previous sibling (body parts; also when nothing is written).
    After,
    /// Its front `offset` aft of the parent's front.
    Top,
    /// Its middle `offset` aft of the parent's middle.
    Middle,
    /// Its aft end `offset` aft of the parent's aft end.
    Bottom,
    /// Its front `offset` aft of the nose tip.
    Absolute,
}

/// A component's axial placement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AxialPlacement {
    /// The reference the offset is measured from.
    pub method: AxialMethod,
    /// The offset, m (positive aft).
    pub offset_m: f64,
}

/// A length that may be OpenRocket's "auto" (match the neighbour).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum AutoLength {
    /// A length given in the file, m.
    Value {
        /// The length, m.
        length_m: f64,
    },
    /// "auto", with the value OpenRocket last computed when the file has it (1.1 and later).
    Auto {
        /// OpenRocket's resolved value, m.
        cached_m: Option<f64>,
    },
}

impl AutoLength {
    /// The given or cached length, if there is one.
    pub fn known_m(self) -> Option<f64> {
        match self {
            AutoLength::Value { length_m } => Some(length_m),
            AutoLength::Auto { cached_m } => cached_m,
        }
    }
}

/// A material: OpenRocket's label and the density the file stores.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrkMaterial {
    /// bulk (kg/m³), surface (kg/m²) or line (kg/m).
    pub kind: MaterialKind,
    /// The label in the file (free text; not used to look anything up).
    pub name: String,
    /// The stored density, in the unit of `kind`.
    pub density: f64,
}

/// The three kinds of material density.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MaterialKind {
    /// kg/m³.
    Bulk,
    /// kg/m².
    Surface,
    /// kg/m.
    Line,
}

/// A surface finish, with OpenRocket's roughness (OpenRocket reference §2.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Finish {
    /// 500 µm.
    Rough,
    /// 250 µm.
    RoughUnfinished,
    /// 150 µm.
    Unfinished,
    /// Regular paint, 60 µm.
    Normal,
    /// Smooth paint, 20 µm.
    Smooth,
    /// Optimum paint, 5 µm.
    Optimum,
    /// Aircraft sheet metal, 2 µm.
    Polished,
    /// Finished/polished, 0.5 µm.
    FinishPolished,
    /// Mirror, 0 µm.
    Mirror,
}

impl Finish {
    /// The finish written as this XML value.
    pub fn from_xml(value: &str) -> Option<Finish> {
        Some(match value {
            "rough" => Finish::Rough,
            "roughunfinished" => Finish::RoughUnfinished,
            "unfinished" => Finish::Unfinished,
            "normal" => Finish::Normal,
            "smooth" => Finish::Smooth,
            "optimum" => Finish::Optimum,
            "polished" => Finish::Polished,
            "finishpolished" => Finish::FinishPolished,
            "mirror" => Finish::Mirror,
            _ => return None,
        })
    }

    /// OpenRocket's surface roughness for this finish, m (`ExternalComponent.Finish`).
    pub fn roughness_m(self) -> f64 {
        match self {
            Finish::Rough => 500e-6,
            Finish::RoughUnfinished => 250e-6,
            Finish::Unfinished => 150e-6,
            Finish::Normal => 60e-6,
            Finish::Smooth => 20e-6,
            Finish::Optimum => 5e-6,
            Finish::Polished => 2e-6,
            Finish::FinishPolished => 0.5e-6,
            Finish::Mirror => 0.0,
        }
    }
}

/// Mass, CG and drag overrides, each with its "overrides subcomponents" flag.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Overrides {
    /// The component's mass, kg.
    pub mass_kg: Option<f64>,
    /// The mass replaces the whole subtree's.
    pub mass_covers_subcomponents: bool,
    /// The CG, m from the component's own front.
    pub cg_m: Option<f64>,
    /// The CG stands for the whole subtree's.
    pub cg_covers_subcomponents: bool,
    /// The drag coefficient.
    pub cd: Option<f64>,
    /// The CD stands for the whole subtree's.
    pub cd_covers_subcomponents: bool,
}

/// A nose cone or transition's shoulder.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Shoulder {
    /// Its outer radius, m.
    pub radius_m: f64,
    /// Its length, m.
    pub length_m: f64,
    /// Its wall, m.
    pub thickness_m: f64,
    /// Closed by a disc at its end.
    pub capped: bool,
}

/// The wall of a nose cone or transition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Wall {
    /// A shell of this thickness, m.
    Shell {
        /// Wall thickness, m.
        thickness_m: f64,
    },
    /// Solid (`filled`).
    Filled,
}

/// A fin set's cross-section.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CrossSection {
    /// Square edges.
    Square,
    /// Rounded edges.
    Rounded,
    /// An airfoil.
    Airfoil,
}

/// A fin tab.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FinTab {
    /// Height below the root, m.
    pub height_m: f64,
    /// Length, m.
    pub length_m: f64,
    /// Position of the tab relative to `relative_to`, m.
    pub position_m: f64,
    /// front, center or end of the root chord.
    pub relative_to: String,
}

/// A fin planform.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Planform {
    /// Trapezoidal.
    Trapezoid {
        /// Root chord, m.
        root_chord_m: f64,
        /// Tip chord, m.
        tip_chord_m: f64,
        /// Leading-edge sweep length, m.
        sweep_m: f64,
        /// Span (height), m.
        height_m: f64,
    },
    /// Elliptical.
    Elliptical {
        /// Root chord, m.
        root_chord_m: f64,
        /// Span (height), m.
        height_m: f64,
    },
    /// A polygon, `(x, y)` in metres from the root leading edge (x aft, y out).
    FreeForm {
        /// The points, in order.
        points_m: Vec<(f64, f64)>,
    },
}

/// A planar fin set's values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FinSet {
    /// Number of fins.
    pub count: u32,
    /// Rotation of the first fin, degrees.
    pub angle_offset_deg: f64,
    /// Cant angle, degrees.
    pub cant_deg: f64,
    /// Thickness, m.
    pub thickness_m: f64,
    /// Cross-section.
    pub cross_section: CrossSection,
    /// Root fillet radius, m.
    pub fillet_radius_m: f64,
    /// The fillet's material.
    pub fillet_material: Option<OrkMaterial>,
    /// The fin tab, when it has a height and a length.
    pub tab: Option<FinTab>,
    /// The outline.
    pub planform: Planform,
}

/// What an inner tube's motors are clustered as.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cluster {
    /// OpenRocket's name for the layout (`single`, `4-ring`, `3-star`, …).
    pub layout: String,
    /// Number of tubes in the layout.
    pub count: u32,
    /// The layout's spacing scale (1 = tubes touching).
    pub scale: f64,
    /// The layout's rotation, degrees.
    pub rotation_deg: f64,
}

/// The values that set a component's shape and mass, by kind.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Dimensions {
    /// Stages and pod sets: no shape of their own.
    Assembly,
    /// Nose cones and transitions.
    Symmetric {
        /// Length, m.
        length_m: f64,
        /// Wall or solid.
        wall: Wall,
        /// conical, ogive, ellipsoid, power, parabolic or haack.
        shape: String,
        /// The shape's parameter (ogive, power, parabolic, haack families).
        shape_parameter: Option<f64>,
        /// Whether the shape is clipped.
        clipped: bool,
        /// Fore radius (transitions; `None` for nose cones).
        fore_radius: Option<AutoLength>,
        /// Aft radius.
        aft_radius: AutoLength,
        /// Fore shoulder (transitions).
        fore_shoulder: Option<Shoulder>,
        /// Aft shoulder.
        aft_shoulder: Option<Shoulder>,
        /// Flipped nose cone (a tail cone), 1.8 and later.
        flipped: bool,
    },
    /// Body tubes.
    BodyTube {
        /// Length, m.
        length_m: f64,
        /// Outer radius.
        radius: AutoLength,
        /// Wall, m.
        thickness_m: f64,
    },
    /// Planar fin sets.
    Fins(FinSet),
    /// Tube fins.
    TubeFins {
        /// Number of tubes.
        count: u32,
        /// Length, m.
        length_m: f64,
        /// Outer radius.
        radius: AutoLength,
        /// Wall, m.
        thickness_m: f64,
        /// Rotation of the first tube, degrees.
        angle_offset_deg: f64,
    },
    /// Inner tubes.
    InnerTube {
        /// Length, m.
        length_m: f64,
        /// Outer radius, m.
        outer_radius_m: f64,
        /// Wall, m.
        thickness_m: f64,
        /// The cluster layout.
        cluster: Cluster,
    },
    /// Couplers, centering rings, bulkheads and engine blocks.
    Ring {
        /// Length, m.
        length_m: f64,
        /// Outer radius (auto: the parent tube's inner radius).
        outer_radius: AutoLength,
        /// Inner radius (auto: the inner tube's outer radius), or none for a solid part.
        inner_radius: Option<AutoLength>,
        /// Wall, m, for couplers and engine blocks.
        thickness_m: Option<f64>,
    },
    /// Launch lugs.
    LaunchLug {
        /// Outer radius, m.
        radius_m: f64,
        /// Wall, m.
        thickness_m: f64,
        /// Length, m.
        length_m: f64,
    },
    /// Rail buttons.
    RailButton {
        /// Outer diameter, m.
        outer_diameter_m: f64,
        /// Inner (waist) diameter, m.
        inner_diameter_m: f64,
        /// Total height, m.
        height_m: f64,
        /// Base height, m.
        base_height_m: f64,
        /// Flange height, m.
        flange_height_m: f64,
        /// Screw height, m.
        screw_height_m: f64,
    },
    /// Mass components.
    Mass {
        /// Mass, kg.
        mass_kg: f64,
        /// Packed length, m.
        packed_length_m: f64,
        /// Packed radius, m.
        packed_radius_m: f64,
        /// OpenRocket's type label (altimeter, battery, …).
        mass_type: Option<String>,
    },
    /// Shock cords.
    ShockCord {
        /// Cord length, m.
        cord_length_m: f64,
        /// Packed length, m.
        packed_length_m: f64,
        /// Packed radius, m.
        packed_radius_m: f64,
    },
    /// Parachutes.
    Parachute {
        /// Canopy diameter, m.
        diameter_m: f64,
        /// Drag coefficient, or none for `auto` (OpenRocket then uses 0.8).
        cd: Option<f64>,
        /// Shroud line count.
        line_count: u32,
        /// Shroud line length, m.
        line_length_m: f64,
        /// Shroud line material.
        line_material: Option<OrkMaterial>,
        /// Packed length, m.
        packed_length_m: f64,
        /// Packed radius, m.
        packed_radius_m: f64,
    },
    /// Streamers.
    Streamer {
        /// Strip length, m.
        strip_length_m: f64,
        /// Strip width, m.
        strip_width_m: f64,
        /// Drag coefficient, or none for `auto`.
        cd: Option<f64>,
        /// Packed length, m.
        packed_length_m: f64,
        /// Packed radius, m.
        packed_radius_m: f64,
    },
}

/// A motor reference (`<motor configid=…>`): OpenRocket stores no curve, only these.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrkMotor {
    /// The configuration it flies in.
    pub configuration_id: String,
    /// single, reload or hybrid.
    pub motor_type: Option<String>,
    /// The manufacturer as written.
    pub manufacturer: String,
    /// The designation as written (without the delay).
    pub designation: String,
    /// OpenRocket's MD5 digest of the curve (1.2 and later).
    pub digest: Option<String>,
    /// Diameter, m.
    pub diameter_m: Option<f64>,
    /// Length, m.
    pub length_m: Option<f64>,
    /// Ejection delay, s; none when plugged (`none`).
    pub delay_s: Option<f64>,
}

/// An ignition event (`<ignitionevent>`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IgnitionEvent {
    /// Launch for the bottom stage and boosters, else the ejection charge of the stage below.
    Automatic,
    /// At launch.
    Launch,
    /// The ejection charge of the stage below.
    EjectionCharge,
    /// The burnout of the stage below.
    Burnout,
    /// Never.
    Never,
    /// A value hpr does not know.
    Other(String),
}

impl IgnitionEvent {
    pub(crate) fn from_xml(value: &str) -> IgnitionEvent {
        match value {
            "automatic" => IgnitionEvent::Automatic,
            "launch" => IgnitionEvent::Launch,
            "ejectioncharge" => IgnitionEvent::EjectionCharge,
            "burnout" => IgnitionEvent::Burnout,
            "never" => IgnitionEvent::Never,
            other => IgnitionEvent::Other(other.to_string()),
        }
    }
}

/// An ignition setting: an event plus a delay.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ignition {
    /// The event.
    pub event: IgnitionEvent,
    /// Added on top, s.
    pub delay_s: f64,
}

/// A motor mount (`<motormount>` on a body tube or inner tube).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MotorMount {
    /// The mount's default ignition.
    pub ignition: Ignition,
    /// How far the motor sticks out aft, m.
    pub overhang_m: f64,
    /// The motor of each configuration that has one.
    pub motors: Vec<OrkMotor>,
    /// Per-configuration ignition settings, `(configuration id, ignition)`.
    pub ignitions: Vec<(String, Ignition)>,
}

impl MotorMount {
    /// The motor this mount flies in a configuration.
    pub fn motor(&self, configuration_id: &str) -> Option<&OrkMotor> {
        self.motors.iter().find(|motor| motor.configuration_id == configuration_id)
    }

    /// The ignition in a configuration: its own block, else the mount's default.
    pub fn ignition_for(&self, configuration_id: &str) -> &Ignition {
        self.ignitions
            .iter()
            .find(|(id, _)| id == configuration_id)
            .map(|(_, ignition)| ignition)
            .unwrap_or(&self.ignition)
    }
}

/// A recovery device's deployment event (`<deployevent>`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DeployEvent {
    /// At launch (plus the delay).
    Launch,
    /// The ejection charge of a motor in the same stage.
    Ejection,
    /// At apogee.
    Apogee,
    /// Descending through the deployment altitude.
    Altitude,
    /// When the stage below separates.
    LowerStageSeparation,
    /// Never.
    Never,
    /// A value hpr does not know.
    Other(String),
}

impl DeployEvent {
    pub(crate) fn from_xml(value: &str) -> DeployEvent {
        match value {
            "launch" => DeployEvent::Launch,
            "ejection" => DeployEvent::Ejection,
            "apogee" => DeployEvent::Apogee,
            "altitude" => DeployEvent::Altitude,
            "lowerstageseparation" => DeployEvent::LowerStageSeparation,
            "never" => DeployEvent::Never,
            other => DeployEvent::Other(other.to_string()),
        }
    }
}

/// A deployment setting.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Deployment {
    /// The event.
    pub event: DeployEvent,
    /// The altitude for [`DeployEvent::Altitude`], m above the pad.
    pub altitude_m: f64,
    /// Added on top, s.
    pub delay_s: f64,
}

/// A recovery device's deployment: the default and per-configuration settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DeploymentSettings {
    /// The default.
    pub default: Deployment,
    /// `(configuration id, deployment)` where a configuration differs.
    pub per_configuration: Vec<(String, Deployment)>,
}

impl DeploymentSettings {
    /// The deployment in a configuration.
    pub fn for_configuration(&self, configuration_id: &str) -> &Deployment {
        self.per_configuration.iter().find(|(id, _)| id == configuration_id).map(|(_, d)| d).unwrap_or(&self.default)
    }
}

/// A stage's separation setting.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Separation {
    /// The event as written: launch, ignition, burnout, ejection, upperignition,
    /// altitudeascending, apogee, altitudedescending or never.
    pub event: String,
    /// Altitude for the altitude events, m.
    pub altitude_m: f64,
    /// Added on top, s.
    pub delay_s: f64,
}

/// A stage's separation: default and per configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeparationSettings {
    /// The default.
    pub default: Separation,
    /// `(configuration id, separation)` where a configuration differs.
    pub per_configuration: Vec<(String, Separation)>,
}

impl SeparationSettings {
    /// The separation in a configuration.
    pub fn for_configuration(&self, configuration_id: &str) -> &Separation {
        self.per_configuration.iter().find(|(id, _)| id == configuration_id).map(|(_, s)| s).unwrap_or(&self.default)
    }
}

/// Radial placement of inner parts, pods and boosters.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RadialPlacement {
    /// Distance of the part's axis from the parent's, m (`radialposition`/`radiusoffset`).
    pub radius_m: f64,
    /// Direction, degrees (`radialdirection`/`angleoffset`).
    pub angle_deg: f64,
    /// How `radiusoffset` is measured (its `method`): `surface` puts the part on its parent's
    /// surface, `relative` that far beyond it, `free` (and every other part's radial position)
    /// from the parent's axis.
    #[serde(default)]
    pub method: RadiusMethod,
}

/// OpenRocket's radius methods for pods and boosters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum RadiusMethod {
    /// From the parent's axis.
    #[default]
    Free,
    /// On the parent's surface: the part's outside touches it (the value is not read).
    Surface,
    /// The value beyond the parent's surface.
    Relative,
}

impl RadialPlacement {
    /// The distance of the part's axis from its parent's, m, for a part `own_radius_m` wide on a
    /// parent `parent_radius_m` wide.
    pub fn axis_distance_m(&self, parent_radius_m: f64, own_radius_m: f64) -> f64 {
        match self.method {
            RadiusMethod::Free => self.radius_m,
            RadiusMethod::Surface => parent_radius_m + own_radius_m,
            RadiusMethod::Relative => parent_radius_m + own_radius_m + self.radius_m,
        }
    }
}

/// One component and its subtree.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrkComponent {
    /// What it is.
    pub kind: ComponentKind,
    /// Its name.
    pub name: String,
    /// Its UUID (1.9 and later).
    pub id: Option<String>,
    /// Where it sits along its parent.
    pub axial: AxialPlacement,
    /// Where it sits around its parent's axis.
    pub radial: RadialPlacement,
    /// Instances (rings, lugs, buttons, pods, boosters), 1 when not written.
    pub instance_count: u32,
    /// Spacing of the instances, m.
    pub instance_separation_m: f64,
    /// The material, when it has one.
    pub material: Option<OrkMaterial>,
    /// The finish of external parts.
    pub finish: Option<Finish>,
    /// Mass, CG and CD overrides.
    pub overrides: Overrides,
    /// Shape and mass values.
    pub dimensions: Dimensions,
    /// The motor mount, for body and inner tubes that carry one.
    pub motor_mount: Option<MotorMount>,
    /// Deployment, for parachutes and streamers.
    pub deployment: Option<DeploymentSettings>,
    /// Separation, for stages and parallel stages.
    pub separation: Option<SeparationSettings>,
    /// The children, in file order.
    pub children: Vec<OrkComponent>,
    /// The 1-based line of its element in the XML.
    pub line: usize,
}

impl OrkComponent {
    /// This component and its whole subtree, depth first, parents before children.
    pub fn walk(&self) -> Vec<&OrkComponent> {
        let mut out = vec![self];
        for child in &self.children {
            out.extend(child.walk());
        }
        out
    }
}

/// A stored simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrkSimulation {
    /// Its name.
    pub name: String,
    /// uptodate, loaded, outdated, external, notsimulated, cantrun or aborted.
    pub status: String,
    /// The simulator class (RK4Simulator).
    pub simulator: Option<String>,
    /// The aerodynamic calculator class (BarrowmanCalculator).
    pub calculator: Option<String>,
    /// Its launch conditions.
    pub conditions: SimulationConditions,
    /// The simulation extensions (or listener classes in old files) it runs, by id or class.
    pub extensions: Vec<String>,
    /// What OpenRocket computed, when stored.
    pub flight_data: Option<FlightData>,
}

/// A simulation's `<conditions>`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct SimulationConditions {
    /// The configuration flown (empty or missing means the default).
    pub configuration_id: Option<String>,
    /// Rail or rod length, m.
    pub rod_length_m: Option<f64>,
    /// Whether the rod is tilted into the wind.
    pub launch_into_wind: Option<bool>,
    /// Rod angle from vertical, degrees.
    pub rod_angle_deg: Option<f64>,
    /// Rod azimuth clockwise from north, degrees.
    pub rod_direction_deg: Option<f64>,
    /// Mean wind speed, m/s.
    pub wind_speed_m_s: Option<f64>,
    /// Turbulence intensity (σ over the mean).
    pub wind_turbulence: Option<f64>,
    /// The direction the wind blows from, rad (OpenRocket stores radians).
    pub wind_from_rad: Option<f64>,
    /// Average or MultiLevel (1.10 and later).
    pub wind_model: Option<String>,
    /// Multi-level wind: `(altitude m, speed m/s, from rad)`.
    pub wind_levels: Vec<(f64, f64, f64)>,
    /// Site altitude above sea level, m.
    pub launch_altitude_m: Option<f64>,
    /// Site latitude, degrees.
    pub latitude_deg: Option<f64>,
    /// Site longitude, degrees.
    pub longitude_deg: Option<f64>,
    /// flat, spherical or wgs84.
    pub geodetic_method: Option<String>,
    /// Site temperature, K, for the extended ISA.
    pub base_temperature_k: Option<f64>,
    /// Site pressure, Pa, for the extended ISA.
    pub base_pressure_pa: Option<f64>,
    /// Time step, s.
    pub time_step_s: Option<f64>,
    /// Maximum time, s.
    pub max_time_s: Option<f64>,
}

/// A simulation's stored results.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FlightData {
    /// Apogee above the pad, m.
    pub max_altitude_m: Option<f64>,
    /// Top speed, m/s.
    pub max_velocity_m_s: Option<f64>,
    /// Top acceleration, m/s².
    pub max_acceleration_m_s2: Option<f64>,
    /// Top Mach number.
    pub max_mach: Option<f64>,
    /// Time to apogee, s.
    pub time_to_apogee_s: Option<f64>,
    /// Flight time, s.
    pub flight_time_s: Option<f64>,
    /// Ground-hit speed, m/s.
    pub ground_hit_velocity_m_s: Option<f64>,
    /// Speed leaving the rod, m/s.
    pub launch_rod_velocity_m_s: Option<f64>,
    /// Speed at deployment, m/s.
    pub deployment_velocity_m_s: Option<f64>,
    /// Burnout-to-apogee time, s.
    pub optimum_delay_s: Option<f64>,
    /// Stored warnings, as text.
    pub warnings: Vec<String>,
    /// The time series, one branch per flying body.
    pub branches: Vec<DataBranch>,
}

/// One body's stored time series.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct DataBranch {
    /// The branch's name (the stage).
    pub name: String,
    /// The column names (OpenRocket's display names, in its user's language; see `stored_column`).
    pub columns: Vec<String>,
    /// `(time s, event type)` pairs.
    pub events: Vec<(f64, String)>,
    /// The rows; a value OpenRocket left empty is NaN.
    pub rows: Vec<Vec<f64>>,
}

impl DataBranch {
    /// The index of a column by name.
    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|column| column == name)
    }

    /// A column's value in the first row, if the column and row exist.
    pub fn first_value(&self, name: &str) -> Option<f64> {
        let index = self.column_index(name)?;
        self.rows.first().and_then(|row| row.get(index)).copied()
    }
}

impl OrkDocument {
    /// Every component, depth first.
    pub fn components(&self) -> Vec<&OrkComponent> {
        self.rocket.stages.iter().flat_map(|stage| stage.walk()).collect()
    }

    /// A configuration by id.
    pub fn configuration(&self, id: &str) -> Option<&FlightConfiguration> {
        self.rocket.configurations.iter().find(|configuration| configuration.id == id)
    }
}
