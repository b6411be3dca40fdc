//! The builder's `add_*` calls: the book's Python chapter's arguments and defaults, each a thin layer over
//! [`Rocket::add_component`] that looks the material up by id and places the part on the body
//! part before it.

use std::sync::Arc;

use hpr_api::{HprError, Recovery, Result};

use super::component::*;
use super::shape::{NoseShape, Profile};
use super::Rocket;
use crate::airframe::{Parachute, Trigger};
use hpr_models::normalise_choice;

/// A built-in material by id, as a part's material.
pub fn material(id: &str) -> Result<PartMaterial> {
    let found = hpr_models::material::find_material(id)?;
    let density = found.bulk_density_kg_m3().map_err(|_| {
        HprError::invalid(format!(
            "a part's material must be a bulk material (density in kg/m³), got `{id}`, a {} material",
            found.kind.name()
        ))
    })?;
    Ok(PartMaterial { name: found.id.to_string(), density_kg_m3: density })
}

/// [`Rocket::add_nose`]'s optional arguments.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NoseOptions {
    /// Wall thickness, m, of a hollow nose; solid without.
    pub wall_m: Option<f64>,
    /// The shape's parameter (see [`NoseShape`]).
    pub parameter: Option<f64>,
    /// A shoulder's length, m; none without.
    pub shoulder_length_m: Option<f64>,
    /// The shoulder's wall, m; the nose's wall (or 2 mm for a solid nose) by default.
    pub shoulder_wall_m: Option<f64>,
    /// True to close the shoulder's aft end with a disc.
    pub capped_shoulder: bool,
    /// The part's name; `nose` by default.
    pub name: Option<String>,
}

/// [`Rocket::add_tube`]'s optional arguments.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TubeOptions {
    /// Outside diameter, m; the part before it's aft diameter by default.
    pub diameter_m: Option<f64>,
    /// The part's name; `tube` by default.
    pub name: Option<String>,
}

/// [`Rocket::add_transition`]'s optional arguments.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TransitionOptions {
    /// Its shape, conical by default.
    pub shape: Option<NoseShape>,
    /// The shape's parameter.
    pub parameter: Option<f64>,
    /// True for a solid transition (the wall is then ignored).
    pub solid: bool,
    /// The part's name; `transition` by default.
    pub name: Option<String>,
}

/// [`Rocket::add_fins`]'s arguments: the lengths have no default (0 is refused), the rest do.
#[derive(Debug, Clone, PartialEq)]
pub struct FinOptions {
    /// Root chord, m.
    pub root_chord_m: f64,
    /// Tip chord, m.
    pub tip_chord_m: f64,
    /// Span, m.
    pub span_m: f64,
    /// How far aft of the root's leading edge the tip's is, m.
    pub sweep_m: f64,
    /// Thickness, m.
    pub thickness_m: f64,
    /// Material id; `birch_plywood` by default.
    pub material: String,
    /// Cross-section; square by default.
    pub cross_section: CrossSection,
    /// Cant, degrees; 0 by default.
    pub cant_deg: f64,
    /// Where the root sits on the tube; flush with its aft end by default.
    pub position: Position,
    /// Offset from the position, m.
    pub offset_m: f64,
    /// The part's name; `fins` by default.
    pub name: Option<String>,
}

impl Default for FinOptions {
    fn default() -> Self {
        Self {
            root_chord_m: 0.0,
            tip_chord_m: 0.0,
            span_m: 0.0,
            sweep_m: 0.0,
            thickness_m: 0.0,
            material: "birch_plywood".into(),
            cross_section: CrossSection::Square,
            cant_deg: 0.0,
            position: Position::Bottom,
            offset_m: 0.0,
            name: None,
        }
    }
}

impl FinOptions {
    /// Trapezoidal fins' lengths and material, the rest by default.
    pub fn trapezoidal(
        root_chord_m: f64,
        tip_chord_m: f64,
        span_m: f64,
        sweep_m: f64,
        thickness_m: f64,
        material: &str,
    ) -> Self {
        Self { root_chord_m, tip_chord_m, span_m, sweep_m, thickness_m, material: material.into(), ..Self::default() }
    }
}

/// [`Rocket::add_motor_tube`]'s optional arguments.
#[derive(Debug, Clone, PartialEq)]
pub struct MotorTubeOptions {
    /// How far the motor sticks out of the tube's aft end, m; 0 by default.
    pub overhang_m: f64,
    /// Where it sits in the body tube; flush with its aft end by default.
    pub position: Position,
    /// Offset from the position, m.
    pub offset_m: f64,
    /// The part's name; `motor tube` by default.
    pub name: Option<String>,
}

impl Default for MotorTubeOptions {
    fn default() -> Self {
        Self { overhang_m: 0.0, position: Position::Bottom, offset_m: 0.0, name: None }
    }
}

/// [`Rocket::add_mass`]'s optional arguments.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MassOptions {
    /// Where its forward end sits in the part before it; the top by default.
    pub position: Position,
    /// Offset from the position, m.
    pub offset_m: f64,
    /// The length of the cylinder it is packed into, m; a point mass without.
    pub packed_length_m: Option<f64>,
    /// That cylinder's diameter, m; the body's inside by default when packed.
    pub packed_diameter_m: Option<f64>,
    /// The part's name; `mass` by default.
    pub name: Option<String>,
}

/// [`Rocket::add_parachute`]'s arguments besides the name.
#[derive(Debug, Clone, PartialEq)]
pub struct ParachuteOptions {
    /// A canopy type (`flat_circular` by default with a diameter).
    pub canopy: Option<String>,
    /// The canopy's nominal diameter, m.
    pub diameter_m: Option<f64>,
    /// A drag coefficient replacing the canopy type's.
    pub drag_coefficient: Option<f64>,
    /// A drag area C_D·S, m², instead of a canopy.
    pub cd_s_m2: Option<f64>,
    /// `apogee` (default), `altitude`, `time` or `motor_delay`.
    pub trigger: String,
    /// The trigger height above the pad, m, for `altitude`.
    pub altitude_m: Option<f64>,
    /// The trigger time after launch, s, for `time`.
    pub time_s: Option<f64>,
    /// The motor, for `motor_delay` (0, the first, by default).
    pub motor: usize,
    /// From the trigger to fully open, s.
    pub lag_s: f64,
    /// Cut away once this parachute (index) is fully open.
    pub released_by: Option<usize>,
}

impl Default for ParachuteOptions {
    fn default() -> Self {
        Self {
            canopy: None,
            diameter_m: None,
            drag_coefficient: None,
            cd_s_m2: None,
            trigger: "apogee".into(),
            altitude_m: None,
            time_s: None,
            motor: 0,
            lag_s: 0.0,
            released_by: None,
        }
    }
}

fn name_or(name: &Option<String>, default: &str) -> String {
    name.clone().unwrap_or_else(|| default.to_string())
}

impl Rocket {
    /// The last body part, which new attached parts go on or in.
    fn last_body(&self, what: &str) -> Result<usize> {
        self.components().iter().rposition(|c| c.kind.is_body()).ok_or_else(|| {
            HprError::invalid(format!(
                "{what} go on or in a body part; add the nose and a tube first, got no body part"
            ))
        })
    }

    /// The last body part, which must be a body tube, for fins and motor tubes.
    fn last_tube(&self, what: &str) -> Result<usize> {
        let index = self.last_body(what)?;
        let part = &self.components()[index];
        if !matches!(part.kind, ComponentKind::BodyTube(_)) {
            return Err(HprError::invalid(format!(
                "{what} go on a body tube, got them after the {} `{}`; add a tube first",
                part.kind.label(),
                part.name
            )));
        }
        Ok(index)
    }

    /// The last body part, which must be a body tube or a transition, for fins.
    fn last_tube_or_transition(&self, what: &str) -> Result<usize> {
        let index = self.last_body(what)?;
        let part = &self.components()[index];
        if !matches!(part.kind, ComponentKind::BodyTube(_) | ComponentKind::Transition(_)) {
            return Err(HprError::invalid(format!(
                "{what} go on a body tube or a transition, got them after the {} `{}`; add a tube first",
                part.kind.label(),
                part.name
            )));
        }
        Ok(index)
    }

    fn add_body(&mut self, name: String, kind: ComponentKind) -> Result<usize> {
        let is_nose = matches!(kind, ComponentKind::Nose(_));
        if self.components().is_empty() && !is_nose {
            return Err(HprError::invalid(format!(
                "a rocket is built from the nose back: add the nose first, got a {} before it",
                kind.label()
            )));
        }
        if is_nose && !self.components().is_empty() {
            return Err(HprError::invalid("a rocket has one nose, added first, got a second nose"));
        }
        self.add_component(Component { name, kind, parent: None, overrides: Overrides::default() })
    }

    fn add_attached(&mut self, name: String, parent: usize, kind: ComponentKind) -> Result<usize> {
        self.add_component(Component { name, kind, parent: Some(parent), overrides: Overrides::default() })
    }

    /// The nose: its shape, length (m) and material id; hollow with `wall_m`, solid without;
    /// an optional shoulder, capped or not. Its base is the rocket's diameter.
    pub fn add_nose(
        &mut self,
        shape: NoseShape,
        length_m: f64,
        material_id: &str,
        options: NoseOptions,
    ) -> Result<usize> {
        hpr_api::require_positive("a nose's length", length_m, "m")?;
        let profile = Profile::new(shape, used_parameter("a nose", shape, options.parameter)?)?;
        let material = material(material_id)?;
        let shoulder = match options.shoulder_length_m {
            None => {
                if options.capped_shoulder || options.shoulder_wall_m.is_some() {
                    return Err(HprError::invalid("a nose's shoulder wall or cap needs a shoulder_length_m, got none"));
                }
                None
            }
            Some(length) => Some(Shoulder {
                length_m: hpr_api::require_positive("a nose's shoulder length", length, "m")?,
                wall_m: options.shoulder_wall_m.or(options.wall_m).unwrap_or(0.002),
                outer_radius_m: None,
                capped: options.capped_shoulder,
            }),
        };
        let nose = Nose {
            profile,
            length_m,
            base_radius_m: None,
            wall_m: options.wall_m,
            shoulder,
            material,
            roughness_m: REGULAR_PAINT_ROUGHNESS_M,
        };
        self.add_body(name_or(&options.name, "nose"), ComponentKind::Nose(nose))
    }

    /// A body tube: length, wall (m) and material id.
    pub fn add_tube(&mut self, length_m: f64, wall_m: f64, material_id: &str, options: TubeOptions) -> Result<usize> {
        hpr_api::require_positive("a tube's length", length_m, "m")?;
        hpr_api::require_positive("a tube's wall", wall_m, "m")?;
        let outer_radius_m = match options.diameter_m {
            Some(d) => Some(hpr_api::require_positive("a tube's diameter", d, "m")? / 2.0),
            None => None,
        };
        let tube = BodyTube {
            length_m,
            outer_radius_m,
            wall_m,
            material: material(material_id)?,
            roughness_m: REGULAR_PAINT_ROUGHNESS_M,
        };
        self.add_body(name_or(&options.name, "tube"), ComponentKind::BodyTube(tube))
    }

    /// A transition (shoulder or boattail) from the part before it to `aft_diameter_m`.
    pub fn add_transition(
        &mut self,
        length_m: f64,
        aft_diameter_m: f64,
        wall_m: f64,
        material_id: &str,
        options: TransitionOptions,
    ) -> Result<usize> {
        hpr_api::require_positive("a transition's length", length_m, "m")?;
        hpr_api::require_non_negative("a transition's aft diameter", aft_diameter_m, "m")?;
        if !options.solid {
            hpr_api::require_positive("a transition's wall", wall_m, "m")?;
        }
        let shape = options.shape.unwrap_or(NoseShape::Conical);
        let profile = Profile::new(shape, used_parameter("a transition", shape, options.parameter)?)?;
        let transition = Transition {
            profile,
            length_m,
            fore_radius_m: None,
            aft_radius_m: aft_diameter_m / 2.0,
            wall_m: if options.solid { None } else { Some(wall_m) },
            material: material(material_id)?,
            roughness_m: REGULAR_PAINT_ROUGHNESS_M,
        };
        self.add_body(name_or(&options.name, "transition"), ComponentKind::Transition(transition))
    }

    /// A set of `count` trapezoidal fins on the tube (or transition) before them.
    pub fn add_fins(&mut self, count: u32, options: FinOptions) -> Result<usize> {
        let planform = Planform::Trapezoidal {
            root_chord_m: options.root_chord_m,
            tip_chord_m: options.tip_chord_m,
            span_m: options.span_m,
            sweep_m: options.sweep_m,
        };
        self.add_fins_of(count, planform, options)
    }

    /// A set of `count` free-form fins on the tube (or transition) before them: the outline's
    /// `[x, y]` points (m, `x` aft along the body, `y` out from it) from the root's leading
    /// edge round to its trailing edge, both on `y = 0` (see [`Planform::FreeForm`]).
    /// `options`' chords, span and sweep are not used.
    pub fn add_free_form_fins(&mut self, count: u32, points_m: Vec<[f64; 2]>, options: FinOptions) -> Result<usize> {
        self.add_fins_of(count, Planform::FreeForm { points_m }, options)
    }

    /// A fin set of this outline. Fins on a transition (a boattail) take its radius at their
    /// middle as the body's they stand on, their root taken as along a cylinder of it.
    fn add_fins_of(&mut self, count: u32, planform: Planform, options: FinOptions) -> Result<usize> {
        let parent = self.last_tube_or_transition("fins")?;
        if count == 0 {
            return Err(HprError::invalid("a fin set needs at least one fin, got 0"));
        }
        hpr_api::require_positive("a fin's thickness", options.thickness_m, "m")?;
        hpr_api::require_finite("a fin's cant", options.cant_deg, "deg")?;
        let root_chord_m = match &planform {
            Planform::Trapezoidal { root_chord_m, .. } | Planform::Elliptical { root_chord_m, .. } => *root_chord_m,
            Planform::FreeForm { points_m } => match (points_m.first(), points_m.last()) {
                (Some(first), Some(last)) => last[0] - first[0],
                _ => 0.0,
            },
        };
        // A hand-built fin is a plate: thinner than its root chord (a design file may hold a
        // thicker block, which the compiled rocket accepts).
        if root_chord_m.is_finite() && root_chord_m > 0.0 && options.thickness_m >= root_chord_m {
            let name = name_or(&options.name, "fins");
            return Err(HprError::invalid(format!(
                "the fin set `{name}`'s thickness must be less than its root chord of {root_chord_m} m, got {} m",
                options.thickness_m
            )));
        }
        let fins = FinSet {
            count,
            planform,
            thickness_m: options.thickness_m,
            cross_section: options.cross_section,
            cant_rad: options.cant_deg.to_radians(),
            material: material(&options.material)?,
            roughness_m: REGULAR_PAINT_ROUGHNESS_M,
            placement: Placement { position: options.position, offset_m: options.offset_m },
            lift_slope_2d_per_rad: None,
        };
        self.add_attached(name_or(&options.name, "fins"), parent, ComponentKind::FinSet(fins))
    }

    /// The motor tube inside the tube before it: length, bore (inner diameter), wall (m) and
    /// material id.
    pub fn add_motor_tube(
        &mut self,
        length_m: f64,
        inner_diameter_m: f64,
        wall_m: f64,
        material_id: &str,
        options: MotorTubeOptions,
    ) -> Result<usize> {
        let parent = self.last_tube("a motor tube")?;
        hpr_api::require_positive("a motor tube's length", length_m, "m")?;
        hpr_api::require_positive("a motor tube's bore", inner_diameter_m, "m")?;
        hpr_api::require_positive("a motor tube's wall", wall_m, "m")?;
        hpr_api::require_finite("a motor tube's overhang", options.overhang_m, "m")?;
        let tube = InnerTube {
            length_m,
            outer_radius_m: inner_diameter_m / 2.0 + wall_m,
            inner_radius_m: inner_diameter_m / 2.0,
            material: material(material_id)?,
            placement: Placement { position: options.position, offset_m: options.offset_m },
            motor_mount: Some(MotorMount { overhang_m: options.overhang_m, ..MotorMount::default() }),
        };
        self.add_attached(name_or(&options.name, "motor tube"), parent, ComponentKind::InnerTube(tube))
    }

    /// A mass (kg) in the part before it, at a point or packed into a cylinder from its
    /// position aft.
    pub fn add_mass(&mut self, mass_kg: f64, options: MassOptions) -> Result<usize> {
        let parent = self.last_body("masses")?;
        hpr_api::require_non_negative("a mass", mass_kg, "kg")?;
        let packed_length_m = match options.packed_length_m {
            Some(l) => hpr_api::require_positive("a mass's packed length", l, "m")?,
            None => {
                if options.packed_diameter_m.is_some() {
                    return Err(HprError::invalid("a mass's packed diameter needs a packed_length_m, got none"));
                }
                0.0
            }
        };
        let packed_radius_m = match options.packed_diameter_m {
            Some(d) => hpr_api::require_positive("a mass's packed diameter", d, "m")? / 2.0,
            None if packed_length_m > 0.0 => inner_radius_of(&self.components()[parent], self.diameter_m() / 2.0),
            None => 0.0,
        };
        let part = MassPart {
            mass_kg,
            placement: Placement { position: options.position, offset_m: options.offset_m },
            packed_length_m,
            packed_radius_m,
            kind: MassKind::Mass,
        };
        self.add_attached(name_or(&options.name, "mass"), parent, ComponentKind::Mass(part))
    }

    /// A launch lug on the tube before it: length, outer and inner diameter (m), material id.
    pub fn add_launch_lug(
        &mut self,
        length_m: f64,
        outer_diameter_m: f64,
        inner_diameter_m: f64,
        material_id: &str,
        placement: Placement,
    ) -> Result<usize> {
        let parent = self.last_tube("launch lugs")?;
        let lug = LaunchLug {
            length_m,
            outer_radius_m: outer_diameter_m / 2.0,
            inner_radius_m: inner_diameter_m / 2.0,
            material: material(material_id)?,
            placement,
            repeat: None,
        };
        self.add_attached("launch lug".into(), parent, ComponentKind::LaunchLug(lug))
    }

    /// A rail button on the tube before it: outer diameter and height (m), mass (kg).
    pub fn add_rail_button(
        &mut self,
        outer_diameter_m: f64,
        height_m: f64,
        mass_kg: f64,
        placement: Placement,
    ) -> Result<usize> {
        let parent = self.last_tube("rail buttons")?;
        let button = RailButton { outer_diameter_m, height_m, mass_kg, placement, repeat: None };
        self.add_attached("rail button".into(), parent, ComponentKind::RailButton(button))
    }

    /// A parachute: either a canopy `diameter_m` across (its type's drag coefficient, or
    /// `drag_coefficient`), or a drag area `cd_s_m2`; opened by its trigger after `lag_s`.
    pub fn add_parachute(&mut self, name: &str, options: ParachuteOptions) -> Result<usize> {
        let drag: Arc<dyn Recovery> = match (options.cd_s_m2, options.diameter_m) {
            (Some(_), Some(_)) => {
                return Err(HprError::invalid(format!(
                    "parachute `{name}` takes a canopy diameter_m or a cd_s_m2, got both"
                )))
            }
            (Some(cd_s), None) => {
                if options.canopy.is_some() || options.drag_coefficient.is_some() {
                    return Err(HprError::invalid(format!(
                        "parachute `{name}` with a cd_s_m2 takes no canopy or drag_coefficient, got one"
                    )));
                }
                Arc::new(hpr_models::recovery::DragAreaRecovery::new(cd_s)?)
            }
            (None, Some(diameter)) => {
                let canopy = match &options.canopy {
                    Some(text) => hpr_models::recovery::Canopy::from_name(text)?,
                    None => hpr_models::recovery::Canopy::default(),
                };
                Arc::new(hpr_models::recovery::CanopyRecovery::new(canopy, diameter, options.drag_coefficient)?)
            }
            (None, None) => {
                return Err(HprError::invalid(format!(
                    "parachute `{name}` needs a canopy diameter_m or a cd_s_m2, got neither"
                )))
            }
        };
        let trigger = match normalise_choice(&options.trigger).as_str() {
            "apogee" => Trigger::Apogee,
            "altitude" => Trigger::Altitude {
                altitude_m: options.altitude_m.ok_or_else(|| {
                    HprError::invalid(format!("parachute `{name}`'s altitude trigger needs an altitude_m, got none"))
                })?,
            },
            "time" => Trigger::Time {
                time_s: options.time_s.ok_or_else(|| {
                    HprError::invalid(format!("parachute `{name}`'s time trigger needs a time_s, got none"))
                })?,
            },
            "motor_delay" => Trigger::MotorDelay { motor: options.motor },
            "lower_stage_separation" => Trigger::LowerStageSeparation,
            _ => {
                return Err(HprError::invalid(format!(
                    "a parachute's trigger must be one of apogee, altitude, time, motor_delay, lower_stage_separation, got `{}`",
                    options.trigger
                )))
            }
        };
        check_parachute_arguments(name, &trigger, &options, self.design.parachutes.len())?;
        self.add_parachute_device(Parachute {
            name: name.to_string(),
            drag,
            trigger,
            lag_s: options.lag_s,
            released_by: options.released_by,
            stage: self.design.stages.len().saturating_sub(1),
        })
    }
}

/// The shape parameter a builder call gave, refused on a shape that has none (a cone, an
/// ellipse): a number the drawing and the flight would ignore is a mistake to point out. (The
/// `.ork` reader passes OpenRocket's stored parameter of every shape, used or not.)
fn used_parameter(part: &str, shape: NoseShape, parameter: Option<f64>) -> Result<Option<f64>> {
    match (shape, parameter) {
        (NoseShape::Conical | NoseShape::Elliptical, Some(value)) => Err(HprError::invalid(format!(
            "{part} of {shape} shape takes no parameter (the shape has none), got parameter {value}"
        ))),
        _ => Ok(parameter),
    }
}

/// A parachute's arguments that its trigger would not use are refused, not ignored, and so is
/// a `released_by` that can't come to name another parachute: the parachutes added already or
/// the next one to be added (a drogue cut away by the main added after it), `count` being how
/// many were added before this one. One naming the next that is never added is refused when
/// the rocket flies.
fn check_parachute_arguments(name: &str, trigger: &Trigger, options: &ParachuteOptions, count: usize) -> Result<()> {
    let unused = |argument: &str, value: String, wanted: &str| {
        Err(HprError::invalid(format!(
            "parachute `{name}`'s {argument} goes with trigger `{wanted}`, got {argument} {value} with trigger `{}`",
            options.trigger
        )))
    };
    if let (Some(altitude_m), false) = (options.altitude_m, matches!(trigger, Trigger::Altitude { .. })) {
        return unused("altitude_m", format!("{altitude_m}"), "altitude");
    }
    if let (Some(time_s), false) = (options.time_s, matches!(trigger, Trigger::Time { .. })) {
        return unused("time_s", format!("{time_s}"), "time");
    }
    if options.motor != 0 && !matches!(trigger, Trigger::MotorDelay { .. }) {
        return unused("motor", options.motor.to_string(), "motor_delay");
    }
    match options.released_by {
        Some(releaser) if releaser > count + 1 => {
            let added =
                if count == 0 { "none is added yet".to_string() } else { format!("0 to {} are added", count - 1) };
            Err(HprError::invalid(format!(
                "parachute `{name}` (number {count}) is released by parachute {releaser}, but that must be one added already ({added}) or the next one to be added ({})",
                count + 1
            )))
        }
        _ => Ok(()),
    }
}

/// A body part's inside radius, for a packed mass's default: a tube's bore (its own radius,
/// or the rocket's), a hollow nose's or transition's wall inside the rocket's radius.
fn inner_radius_of(component: &Component, rocket_radius_m: f64) -> f64 {
    match &component.kind {
        ComponentKind::BodyTube(t) => t.outer_radius_m.unwrap_or(rocket_radius_m) - t.wall_m,
        ComponentKind::Nose(n) => n.base_radius_m.unwrap_or(rocket_radius_m) - n.wall_m.unwrap_or(0.0),
        ComponentKind::Transition(t) => t.aft_radius_m.min(rocket_radius_m) - t.wall_m.unwrap_or(0.0),
        _ => 0.0,
    }
    .max(0.0)
}
