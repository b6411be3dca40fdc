//! The rocket's parts as data: the general component list every design (the builder's
//! `add_*` calls, an OpenRocket `.ork` file, the rocket's JSON) is written in.
//!
//! A rocket is an ordered list of [`Component`]s. The *body* parts ([`Nose`], [`BodyTube`],
//! [`Transition`]) follow each other from the nose tip aft, each starting where the one before
//! ends. Every other part is *attached* to one body part, its `parent` (the component's index in
//! the list), and placed along it by a [`Placement`]. Attached parts either sit outside the body
//! ([`FinSet`], [`LaunchLug`], [`RailButton`]: they add drag, and fins add lift) or inside it
//! ([`InnerTube`], [`Ring`], [`MassPart`]: mass and inertia only). An [`InnerTube`] with a
//! [`MotorMount`] holds motors, several of them side by side in a cluster.
//!
//! Lengths are metres, positions are measured aft, radii from the body axis. Angles are radians.
//!
//! How OpenRocket's components map onto these (for the `.ork` reader):
//!
//! | OpenRocket | here |
//! |---|---|
//! | nose cone (shape, parameter, thickness, filled, aft shoulder) | [`Nose`] with a [`Shoulder`]; the ogive's shape parameter means the same |
//! | body tube | [`BodyTube`] |
//! | transition (its shoulders) | [`Transition`] (shoulders as [`InnerTube`]s attached to it or its neighbour) |
//! | trapezoidal, elliptical, free-form fin set | [`FinSet`] with [`Planform::Trapezoidal`] (OpenRocket's height is the span), [`Planform::Elliptical`], [`Planform::FreeForm`] (its points, root on `y = 0`) |
//! | tube fin set | [`TubeFinSet`] (its automatic radius worked out by the reader) |
//! | inner tube, coupler, motor mount with cluster | [`InnerTube`] with a [`MotorMount`] (`cluster_count` and one `cluster_radius_m` standing for the layout) |
//! | centering ring, bulkhead, engine block | [`Ring`] (a bulkhead has inner radius 0) |
//! | launch lug, rail button | [`LaunchLug`], [`RailButton`] |
//! | instance count and separation (lugs, buttons, rings) | one part with a [`Repeat`] |
//! | mass component, shock cord, parachute, streamer (as mass) | [`MassPart`] with its [`MassKind`] and packed length and radius |
//! | `overridemass`, `overridecg`, `overridesubcomponents`, `overridecd` | [`Overrides`] (the CG aft of the part's own forward end) |
//! | finish | each outside part's `roughness_m` (OpenRocket's table, OpenRocket reference §2.2) |
//!
//! Positions: an attached part may give its forward end aft of the nose tip directly with
//! [`Position::FromNoseTip`], which spares a reader OpenRocket's nested relative positions.

use serde::{Deserialize, Serialize};

use super::shape::Profile;

/// The roughness OpenRocket calls "regular paint", 60 µm (its `ExternalComponent.Finish`
/// `normal`; OpenRocket reference §2.2): the default finish of every outside part.
pub const REGULAR_PAINT_ROUGHNESS_M: f64 = 60e-6;

/// A material by its name and bulk density.
///
/// The builder resolves a material id (`abs`, `kraft_phenolic`) from `hpr_models::material`;
/// a design file gives its own name and density. The density is stored, so a design reads back
/// the same even if the built-in list changes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartMaterial {
    /// The material's id or name.
    pub name: String,
    /// Bulk density, kg/m³.
    pub density_kg_m3: f64,
}

/// Where an attached part sits along its parent body part.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Position {
    /// The part's forward end at the parent's forward end, plus the offset.
    #[default]
    Top,
    /// The part's middle at the parent's middle, plus the offset.
    Middle,
    /// The part's aft end at the parent's aft end, plus the offset.
    Bottom,
    /// The part's forward end at the parent's aft end, plus the offset.
    After,
    /// The part's forward end at the offset aft of the nose tip (for design files that give
    /// absolute positions).
    FromNoseTip,
}

impl Position {
    /// The positions a user may name, with their `snake_case` names.
    pub const NAMED: [(Position, &'static str); 5] = [
        (Position::Top, "top"),
        (Position::Middle, "middle"),
        (Position::Bottom, "bottom"),
        (Position::After, "after"),
        (Position::FromNoseTip, "from_nose_tip"),
    ];
}

impl std::str::FromStr for Position {
    type Err = hpr_api::HprError;

    fn from_str(text: &str) -> hpr_api::Result<Self> {
        let wanted = hpr_models::normalise_choice(text);
        Self::NAMED.iter().find(|(_, name)| *name == wanted).map(|(p, _)| *p).ok_or_else(|| {
            hpr_api::HprError::invalid(format!(
                "a position must be one of top, middle, bottom, after, from_nose_tip, got `{text}`"
            ))
        })
    }
}

/// An attached part's position: which end lines up with what, and how far aft of it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Placement {
    /// What lines up.
    pub position: Position,
    /// How far aft of that, m (negative is forward).
    #[serde(default)]
    pub offset_m: f64,
}

/// A component's overrides of what hpr computes, as OpenRocket and RocketPy designs carry them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Overrides {
    /// The part's mass, kg, in place of its shape times its density. Its inertia is scaled by
    /// the ratio of the masses.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// The part's centre of mass aft of its own forward end, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cg_m: Option<f64>,
    /// When true (a body part only), the mass and centre stand for the part *and everything
    /// attached to it*, as OpenRocket's "overrides subcomponents".
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub overrides_subcomponents: bool,
    /// The part's zero-lift drag coefficient on the rocket's reference area, in place of its
    /// friction, pressure and base drag (OpenRocket's `overridecd`). For a body part with
    /// `overrides_subcomponents` it stands for the parts attached to it too.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cd: Option<f64>,
}

impl Overrides {
    /// True when nothing is overridden.
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }
}

/// A nose's or transition's shoulder: a thin tube that slides into the next body part.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shoulder {
    /// Length, m.
    pub length_m: f64,
    /// Wall thickness, m.
    pub wall_m: f64,
    /// Outer radius, m; by default the inner radius of the body part it slides into (or the
    /// base radius less the wall when none follows).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outer_radius_m: Option<f64>,
    /// True when its aft end is closed by a disc of the wall's thickness.
    #[serde(default)]
    pub capped: bool,
}

/// The nose cone, the first component.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Nose {
    /// The curve it follows.
    pub profile: Profile,
    /// Length from tip to base, m (without the shoulder).
    pub length_m: f64,
    /// Base radius, m; by default the rocket's radius.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base_radius_m: Option<f64>,
    /// Wall thickness, m, of a hollow nose; `None` for a solid one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wall_m: Option<f64>,
    /// Its shoulder, if it has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shoulder: Option<Shoulder>,
    /// What it is made of.
    pub material: PartMaterial,
    /// Surface roughness, m (skin friction's roughness limit).
    pub roughness_m: f64,
}

/// A body tube.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyTube {
    /// Length, m.
    pub length_m: f64,
    /// Outer radius, m; by default the aft radius of the body part before it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outer_radius_m: Option<f64>,
    /// Wall thickness, m.
    pub wall_m: f64,
    /// What it is made of.
    pub material: PartMaterial,
    /// Surface roughness, m.
    pub roughness_m: f64,
}

/// A transition between two diameters: a shoulder (growing) or a boattail (shrinking).
///
/// Its profile runs from the small end to the large one, so a boattail with an ogive profile
/// is tangent to the body ahead of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Transition {
    /// The curve it follows.
    pub profile: Profile,
    /// Length, m.
    pub length_m: f64,
    /// Forward radius, m; by default the aft radius of the body part before it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fore_radius_m: Option<f64>,
    /// Aft radius, m.
    pub aft_radius_m: f64,
    /// Wall thickness, m, of a hollow transition; `None` for a solid one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wall_m: Option<f64>,
    /// What it is made of.
    pub material: PartMaterial,
    /// Surface roughness, m.
    pub roughness_m: f64,
}

/// A fin's outline, in the fin's own plane: `x` aft of the root's leading edge, `y` out from
/// the body surface (the root chord lies on `y = 0`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Planform {
    /// A trapezoid: root chord on the body, tip chord parallel to it at the span, the tip's
    /// leading edge `sweep_m` aft of the root's.
    Trapezoidal {
        /// Root chord, m.
        root_chord_m: f64,
        /// Tip chord, m (0 for a delta).
        tip_chord_m: f64,
        /// Span, from the body surface to the tip, m.
        span_m: f64,
        /// How far aft of the root's leading edge the tip's is, m.
        sweep_m: f64,
    },
    /// Half an ellipse on the root chord, symmetric about the root's middle (OpenRocket's
    /// elliptical fins).
    Elliptical {
        /// Root chord, m.
        root_chord_m: f64,
        /// Span, m.
        span_m: f64,
    },
    /// Any outline, as OpenRocket's free-form fins: the points from the root's leading edge
    /// `(0, 0)` round the outline to the root's trailing edge `(c, 0)`; the root chord closes
    /// it. Every `y` must be zero or more.
    FreeForm {
        /// The outline's points `[x, y]`, m.
        points_m: Vec<[f64; 2]>,
    },
}

/// A fin's cross-section, which sets its leading and trailing edge drag (Physics reference §5.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum CrossSection {
    /// Flat, square edges.
    #[default]
    Square,
    /// Rounded edges.
    Rounded,
    /// An airfoil: rounded leading, tapered trailing edge.
    Airfoil,
}

impl CrossSection {
    /// Every cross-section with its name.
    pub const NAMED: [(CrossSection, &'static str); 3] =
        [(CrossSection::Square, "square"), (CrossSection::Rounded, "rounded"), (CrossSection::Airfoil, "airfoil")];

    /// The fraction of the plate's volume the section fills: 1.00, 0.99, 0.85 (OpenRocket's
    /// `FinSet.CrossSection`, OpenRocket reference §2.2).
    pub fn volume_factor(self) -> f64 {
        match self {
            Self::Square => 1.0,
            Self::Rounded => 0.99,
            Self::Airfoil => 0.85,
        }
    }
}

impl std::str::FromStr for CrossSection {
    type Err = hpr_api::HprError;

    fn from_str(text: &str) -> hpr_api::Result<Self> {
        let wanted = hpr_models::normalise_choice(text);
        Self::NAMED.iter().find(|(_, name)| *name == wanted).map(|(c, _)| *c).ok_or_else(|| {
            hpr_api::HprError::invalid(format!("a cross-section must be one of square, rounded, airfoil, got `{text}`"))
        })
    }
}

/// A set of identical fins spaced evenly round a body tube.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FinSet {
    /// How many fins, 1 to 8 or more.
    pub count: u32,
    /// Each fin's outline.
    pub planform: Planform,
    /// Thickness, m.
    pub thickness_m: f64,
    /// Cross-section.
    pub cross_section: CrossSection,
    /// Cant angle, rad (positive rolls the rocket one way, negative the other).
    pub cant_rad: f64,
    /// What the fins are made of.
    pub material: PartMaterial,
    /// Surface roughness, m.
    pub roughness_m: f64,
    /// Where the root chord sits along the parent; the part's length is the root chord.
    pub placement: Placement,
    /// Each fin's 2-D lift-curve slope, per rad, in place of thin-airfoil theory's 2π (an
    /// airfoil's measured slope, as RocketPy's `airfoil` argument gives one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lift_slope_2d_per_rad: Option<f64>,
}

/// A set of tube fins: short open tubes spaced evenly round a body tube, touching it, their
/// axes along the rocket's (the model: `crate::aero::tube_fins`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TubeFinSet {
    /// How many tubes.
    pub count: u32,
    /// Each tube's length, m.
    pub length_m: f64,
    /// Each tube's outer radius, m.
    pub outer_radius_m: f64,
    /// Each tube's wall, m.
    pub wall_m: f64,
    /// What the tubes are made of.
    pub material: PartMaterial,
    /// Surface roughness, m.
    pub roughness_m: f64,
    /// Where the tubes' leading edge sits along the parent.
    pub placement: Placement,
}

/// Clustered motors held by an inner tube.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorMount {
    /// How far the motor's aft end sits aft of the tube's aft end, m.
    pub overhang_m: f64,
    /// Motors in the cluster (1 for a single motor).
    pub cluster_count: u32,
    /// Each motor's distance from the rocket's axis, m (0 for a single, centred motor).
    pub cluster_radius_m: f64,
}

impl Default for MotorMount {
    fn default() -> Self {
        Self { overhang_m: 0.0, cluster_count: 1, cluster_radius_m: 0.0 }
    }
}

/// A tube inside the body: a motor tube, a coupler, an inner tube (mass and inertia only).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InnerTube {
    /// Length, m.
    pub length_m: f64,
    /// Outer radius, m.
    pub outer_radius_m: f64,
    /// Inner radius, m.
    pub inner_radius_m: f64,
    /// What it is made of.
    pub material: PartMaterial,
    /// Where it sits along the parent.
    pub placement: Placement,
    /// Set when it holds motors.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motor_mount: Option<MotorMount>,
}

/// A part repeated along the body: `count` of the same shape, each `spacing_m` aft of the one
/// before (OpenRocket's instance count and separation), kept as one part with a count so that
/// nothing is built or stored per instance. The part's placement places the first; its
/// overrides apply to each, as they would to each of `count` parts placed one by one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Repeat {
    /// How many, 1 to [`Repeat::MAX_COUNT`].
    pub count: u32,
    /// How far each one's forward end is aft of the one before's, m (zero or more).
    #[serde(default)]
    pub spacing_m: f64,
}

impl Repeat {
    /// The most instances a repeat may have: each is weighed once whenever the rocket is built,
    /// and OpenRocket's designs use a few (two rail buttons, three centering rings).
    pub const MAX_COUNT: u32 = 10_000;

    /// One of it: a part that is not repeated.
    pub const ONCE: Repeat = Repeat { count: 1, spacing_m: 0.0 };

    /// Instance `k`'s forward and aft ends, m (`k` from 0), each `length_m` long. `anchor_m` is
    /// the part's placement: its offset and the point on its parent the offset is taken from,
    /// m. Instance `k` is placed as a part whose offset is `k` spacings further aft, in the same
    /// sums, so a repeat lies where its instances added one by one would, to the last bit.
    pub fn instance_m(self, k: u32, anchor_m: (f64, f64), length_m: f64) -> (f64, f64) {
        let (offset_m, from_m) = anchor_m;
        let fore = (offset_m + f64::from(k) * self.spacing_m) + from_m;
        (fore, fore + length_m)
    }

    /// Every instance's forward and aft ends, m, first to last (see [`Repeat::instance_m`]).
    pub fn extents_m(self, anchor_m: (f64, f64), length_m: f64) -> impl Iterator<Item = (f64, f64)> {
        (0..self.count).map(move |k| self.instance_m(k, anchor_m, length_m))
    }

    /// The first and the last instance's ends, m.
    pub fn ends_m(self, anchor_m: (f64, f64), length_m: f64) -> [(f64, f64); 2] {
        let last = self.count.max(1) - 1;
        [self.instance_m(0, anchor_m, length_m), self.instance_m(last, anchor_m, length_m)]
    }
}

/// A ring or disc inside the body: a centering ring, a bulkhead (inner radius 0), an engine
/// block (mass and inertia only).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ring {
    /// Thickness along the axis, m.
    pub length_m: f64,
    /// Outer radius, m; by default the parent's inner radius.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outer_radius_m: Option<f64>,
    /// Inner radius, m (0 for a bulkhead).
    pub inner_radius_m: f64,
    /// What it is made of.
    pub material: PartMaterial,
    /// Where it sits along the parent.
    pub placement: Placement,
    /// Repeated along the body, when it is (one part with a count: [`Repeat`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub repeat: Option<Repeat>,
}

/// A launch lug: a short tube on the outside of the body (drag, mass, a rail guide).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LaunchLug {
    /// Length, m.
    pub length_m: f64,
    /// Outer radius, m.
    pub outer_radius_m: f64,
    /// Inner radius, m.
    pub inner_radius_m: f64,
    /// What it is made of.
    pub material: PartMaterial,
    /// Where it sits along the parent.
    pub placement: Placement,
    /// Repeated along the body, when it is (one part with a count: [`Repeat`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub repeat: Option<Repeat>,
}

/// A rail button (drag, mass, a rail guide).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RailButton {
    /// Outer diameter, m.
    pub outer_diameter_m: f64,
    /// Height above the body surface, m.
    pub height_m: f64,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Where it sits along the parent (its length along the body is its diameter).
    pub placement: Placement,
    /// Repeated along the body, when it is (one part with a count: [`Repeat`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub repeat: Option<Repeat>,
}

/// What a [`MassPart`] stands for (it changes nothing in the physics; design files keep it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum MassKind {
    /// A mass: payload, electronics, ballast, a recovery bay.
    #[default]
    Mass,
    /// A shock cord.
    ShockCord,
    /// A packed parachute.
    Parachute,
    /// A packed streamer.
    Streamer,
}

/// A mass inside the body: at a point, or spread evenly through a cylinder packed from its
/// position aft.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassPart {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Where its forward end (or the point) sits along the parent.
    pub placement: Placement,
    /// Length of the cylinder it fills, m (0 for a point mass).
    #[serde(default)]
    pub packed_length_m: f64,
    /// Radius of the cylinder it fills, m (0 for a point or a line).
    #[serde(default)]
    pub packed_radius_m: f64,
    /// What it stands for.
    #[serde(default)]
    pub kind: MassKind,
}

/// What a component is, with its geometry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ComponentKind {
    /// The nose cone (body).
    Nose(Nose),
    /// A body tube (body).
    BodyTube(BodyTube),
    /// A transition (body).
    Transition(Transition),
    /// A fin set (attached, outside).
    FinSet(FinSet),
    /// A tube fin set (attached, outside).
    TubeFinSet(TubeFinSet),
    /// An inner tube or motor tube (attached, inside).
    InnerTube(InnerTube),
    /// A centering ring, bulkhead or engine block (attached, inside).
    Ring(Ring),
    /// A launch lug (attached, outside).
    LaunchLug(LaunchLug),
    /// A rail button (attached, outside).
    RailButton(RailButton),
    /// A mass (attached, inside).
    Mass(MassPart),
}

impl ComponentKind {
    /// True for the nose, tubes and transitions, which make up the body's outline.
    pub fn is_body(&self) -> bool {
        matches!(self, Self::Nose(_) | Self::BodyTube(_) | Self::Transition(_))
    }

    /// The part's repeat along the body, for the kinds that may have one (lugs, buttons and
    /// rings); [`Repeat::ONCE`] for every other part.
    pub fn repeat(&self) -> Repeat {
        let repeat = match self {
            Self::Ring(r) => r.repeat,
            Self::LaunchLug(l) => l.repeat,
            Self::RailButton(b) => b.repeat,
            _ => None,
        };
        repeat.unwrap_or(Repeat::ONCE)
    }

    /// A short name of the kind, for messages (`nose`, `fin set`).
    pub fn label(&self) -> &'static str {
        match self {
            Self::Nose(_) => "nose",
            Self::BodyTube(_) => "tube",
            Self::Transition(_) => "transition",
            Self::FinSet(_) => "fin set",
            Self::TubeFinSet(_) => "tube fin set",
            Self::InnerTube(_) => "inner tube",
            Self::Ring(_) => "ring",
            Self::LaunchLug(_) => "launch lug",
            Self::RailButton(_) => "rail button",
            Self::Mass(_) => "mass",
        }
    }
}

/// One part of the rocket.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Component {
    /// Its name, shown in messages and reports.
    pub name: String,
    /// What it is.
    pub kind: ComponentKind,
    /// For an attached part, the index of the body part it is on or in; `None` for body parts.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parent: Option<usize>,
    /// Its overrides.
    #[serde(default, skip_serializing_if = "Overrides::is_empty")]
    pub overrides: Overrides,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn choices_parse_in_any_case_and_say_what_they_expect() {
        assert_eq!("Bottom".parse::<Position>().unwrap(), Position::Bottom);
        assert_eq!("from nose-tip".parse::<Position>().unwrap(), Position::FromNoseTip);
        assert_eq!(
            "aft".parse::<Position>().unwrap_err().to_string(),
            "a position must be one of top, middle, bottom, after, from_nose_tip, got `aft`"
        );
        assert_eq!("AIRFOIL".parse::<CrossSection>().unwrap(), CrossSection::Airfoil);
        assert_eq!(
            "wedge".parse::<CrossSection>().unwrap_err().to_string(),
            "a cross-section must be one of square, rounded, airfoil, got `wedge`"
        );
    }

    #[test]
    fn an_empty_override_is_left_out_of_the_json() {
        let component = Component {
            name: "m".into(),
            kind: ComponentKind::Mass(MassPart {
                mass_kg: 0.1,
                placement: Placement::default(),
                packed_length_m: 0.0,
                packed_radius_m: 0.0,
                kind: MassKind::Mass,
            }),
            parent: Some(1),
            overrides: Overrides::default(),
        };
        let json = serde_json::to_string(&component).unwrap();
        assert!(!json.contains("overrides"), "{json}");
        let back: Component = serde_json::from_str(&json).unwrap();
        assert_eq!(back, component);
    }
}
