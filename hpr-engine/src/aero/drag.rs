//! hpr's own zero-lift drag: the build-up of OpenRocket's technical documentation (Niskanen
//! 2013, §3.4 and Appendix B) as Physics reference §5 states it.
//!
//! C_D0 = friction + body pressure + base + fin pressure + protrusions, each on the reference
//! area. Trusted subsonic, up to [`super::VALIDATED_MACH_LIMIT`]: checked against the worked
//! example of Physics reference §5.4 and compared with OpenRocket's stored drag (the book's
//! "How a flight is simulated"). Above it the terms keep their transonic and supersonic forms
//! (base 0.25/M, the stagnation coefficient's supersonic branch, the fins' leading-edge
//! branches, the noses' and shoulders' wave drag of [`super::nose_pressure`]); coasting, they
//! match OpenRocket's stored friction, pressure and base columns to Mach 2 on the corpus's
//! 10 km designs (hpr-engine/tests/supersonic_drag_openrocket_shared_data.rs). A boattail keeps
//! eq. 3.88's base-drag share at every Mach number: the thesis has no supersonic boattail data.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use super::nose_pressure::NosePressure;
use crate::rocket::component::CrossSection;

/// The pressure drag a body part adds besides its friction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BodyPressure {
    /// A straight tube: none.
    None,
    /// A nose on its base area, or a shoulder on the area it adds, m², with its pressure drag
    /// against Mach number ([`NosePressure`]).
    Nose {
        /// The model.
        model: NosePressure,
        /// The base area, m².
        area_m2: f64,
    },
    /// A transition growing aft (a shoulder), on the area it adds, m²: low-subsonic
    /// `0.8 sin²φ` with φ its joint angle with the part aft of it (Niskanen eq. 3.86).
    Forebody {
        /// The joint angle, rad.
        joint_angle_rad: f64,
        /// The frontal area it adds, m².
        area_m2: f64,
    },
    /// A boattail: `C_D,base` on its frontal area times 1 below a length-to-height ratio of 1,
    /// 0 above 3 and linear between (Niskanen eq. 3.88).
    Boattail {
        /// The frontal area it removes, m².
        area_m2: f64,
        /// Its length over its drop in diameter.
        length_over_height: f64,
    },
}

/// A body part's drag terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyDrag {
    /// Wetted area, m².
    pub wetted_area_m2: f64,
    /// Surface roughness, m.
    pub roughness_m: f64,
    /// Its pressure drag.
    pub pressure: BodyPressure,
    /// Its coefficient in place of friction and pressure, when overridden.
    pub cd_override: Option<f64>,
}

/// A fin set's drag terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FinDrag {
    /// Both sides of every fin, m².
    pub wetted_area_m2: f64,
    /// Surface roughness, m.
    pub roughness_m: f64,
    /// Thickness over the MAC, t/c̄.
    pub thickness_over_chord: f64,
    /// Leading-edge sweep, rad.
    pub leading_edge_sweep_rad: f64,
    /// The edges' frontal area N·t·s, m².
    pub frontal_area_m2: f64,
    /// The cross-section.
    pub cross_section: CrossSection,
    /// Its coefficient in place of friction and pressure, when overridden.
    pub cd_override: Option<f64>,
}

/// A launch lug or rail button: a bluff body on the outside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProtrusionDrag {
    /// Outer radius, m.
    pub outer_radius_m: f64,
    /// Inner radius (the bore), m; 0 for a button.
    pub inner_radius_m: f64,
    /// Length along the flow, m.
    pub length_m: f64,
    /// The bore's roughness, m (a lug's finish).
    pub roughness_m: f64,
    /// Its coefficient in place of the model's, when overridden (each instance's).
    pub cd_override: Option<f64>,
    /// How many of it there are, one behind another (a repeated lug or button).
    pub count: u32,
}

/// How the aft end's base drag is worked out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BaseDrag {
    /// [`base_cd`] on the base's area whatever the body ahead of it (Niskanen eq. 3.94,
    /// OpenRocket's): the default, so hpr's own drag is OpenRocket's.
    #[default]
    OpenRocket,
    /// Hoerner's: the base pressure follows the boundary layer that reaches the base, thicker
    /// behind a longer and rougher body, so the base drags less ([`hoerner_base_factor`]).
    Hoerner,
}

/// Hoerner's base drag over Niskanen's at the same Mach number, at most 1.
///
/// Hoerner's subsonic base drag of a body of revolution on its frontal area is
/// `0.029 (d_b/d)³ / √C_Df`, with `C_Df` the forebody's friction drag on that area (S. F.
/// Hoerner, *Fluid-Dynamic Drag*, 1965, ch. 3, "base drag" of bodies of revolution): on the
/// base's own area `0.029 (d_b/d) / √C_Df`. It is incompressible; its growth with Mach number
/// is taken as [`base_cd`]'s over that formula's own incompressible 0.12, so the factor is the
/// ratio of the two at Mach 0, kept at every Mach number. At most 1: a forebody's friction
/// below 0.058 (a very short body) would give more than a base with no boundary layer, and
/// there eq. 3.94 holds.
pub fn hoerner_base_factor(base_over_body_diameter: f64, forebody_friction_cd: f64) -> f64 {
    if forebody_friction_cd <= 0.0 {
        return 1.0;
    }
    (0.029 * base_over_body_diameter / forebody_friction_cd.sqrt() / base_cd(0.0)).min(1.0)
}

/// Everything the build-up needs of a rocket, made once when the rocket changes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DragBuildUp {
    /// The reference area, m².
    pub reference_area_m2: f64,
    /// The body's length (the Reynolds number's length), m.
    pub length_m: f64,
    /// The body's largest radius, m.
    pub max_radius_m: f64,
    /// The body parts.
    pub bodies: Vec<BodyDrag>,
    /// The fin sets.
    pub fins: Vec<FinDrag>,
    /// Area steps between body parts, m²: positive where the body widens aft (facing forward),
    /// negative where it narrows (facing aft).
    pub steps_m2: Vec<f64>,
    /// The aft end's area, m².
    pub base_area_m2: f64,
    /// The motors' area at the aft end, m², taken off the base while they burn.
    pub motor_area_m2: f64,
    /// Lugs and buttons.
    pub protrusions: Vec<ProtrusionDrag>,
    /// How the aft end's base drag is worked out.
    pub base_model: BaseDrag,
}

/// C_D0 split by where it comes from, each on the reference area.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct DragBreakdown {
    /// Skin friction of the body and fins.
    pub friction: f64,
    /// Nose, shoulder and boattail pressure drag, and forward-facing steps.
    pub body_pressure: f64,
    /// Fin leading- and trailing-edge pressure drag.
    pub fin_pressure: f64,
    /// Base drag: the aft end and aft-facing steps.
    pub base: f64,
    /// Launch lugs and rail buttons.
    pub protrusions: f64,
    /// Parts whose drag is overridden.
    pub overridden: f64,
    /// The sum, C_D0.
    pub total: f64,
}

/// Turbulent flat-plate skin friction with the roughness limit and compressibility
/// (Physics reference §5.1; Niskanen eqs. 3.76-3.80 and OpenRocket's blend over Mach 0.9-1.1).
///
/// `C_f = 1/(1.50 ln R − 5.6)²` (0.0148 below R = 10⁴) and the roughness-limited
/// `C_f,r = 0.032 (ε/L)^0.2`, each corrected for compressibility, the larger taken.
pub fn skin_friction(reynolds: f64, mach: f64, roughness_m: f64, length_m: f64) -> f64 {
    SkinFriction::new(reynolds, mach).coefficient(rough_friction(roughness_m, length_m))
}

/// The roughness-limited friction before its compressibility correction, `0.032 (ε/L)^0.2`
/// (0 for a perfectly smooth surface).
fn rough_friction(roughness_m: f64, length_m: f64) -> f64 {
    if roughness_m > 0.0 {
        0.032 * (roughness_m / length_m).powf(0.2)
    } else {
        0.0
    }
}

/// The parts of [`skin_friction`] that depend on the flow alone, worked out once for all the
/// rocket's parts (they share the Reynolds number's length): the turbulent coefficient and the
/// two compressibility factors.
#[derive(Debug, Clone, Copy)]
struct SkinFriction {
    turbulent: f64,
    rough_factor: f64,
}

impl SkinFriction {
    fn new(reynolds: f64, mach: f64) -> Self {
        let turbulent = if reynolds < 1e4 { 1.48e-2 } else { 1.0 / (1.50 * reynolds.ln() - 5.6).powi(2) };
        // OpenRocket's blend between the subsonic and supersonic factors over Mach 0.9-1.1; the
        // supersonic one is only worked out where it is used.
        let blend = |sub: f64, sup: &dyn Fn() -> f64| {
            if mach < 0.9 {
                sub
            } else if mach > 1.1 {
                sup()
            } else {
                sub + (sup() - sub) * (mach - 0.9) / 0.2
            }
        };
        let sub = 1.0 - 0.1 * mach.min(0.9) * mach.min(0.9);
        let turbulent_factor = blend(sub, &|| (1.0 + 0.15 * mach.max(1.1).powi(2)).powf(-0.58));
        let rough_factor = blend(sub, &|| 1.0 / (1.0 + 0.18 * mach.max(1.1).powi(2)));
        Self { turbulent: turbulent * turbulent_factor, rough_factor }
    }

    /// The friction coefficient of a surface whose [`rough_friction`] is `rough`.
    fn coefficient(&self, rough: f64) -> f64 {
        self.turbulent.max(rough * self.rough_factor)
    }
}

/// [`rough_friction`] of each distinct roughness of a build-up's parts, and cos² of each
/// distinct fin leading-edge sweep: they depend on the rocket alone, and their power and
/// cosine are the costly parts of the friction and the fins' pressure drag, so a compiled
/// rocket works them out once ([`DragBuildUp::rough_frictions`]) for
/// [`DragBuildUp::breakdown_with`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RoughFrictions {
    length_m: f64,
    known: Vec<(f64, f64)>,
    /// (sweep, rad; cos² of it).
    sweeps: Vec<(f64, f64)>,
}

impl RoughFrictions {
    /// [`rough_friction`] of `roughness_m`, remembered or worked out.
    fn of(&self, roughness_m: f64) -> f64 {
        match self.known.iter().find(|(r, _)| *r == roughness_m) {
            Some(&(_, rough)) => rough,
            None => rough_friction(roughness_m, self.length_m),
        }
    }

    /// cos² of the sweep `sweep_rad`, remembered or worked out.
    fn sweep_cos2(&self, sweep_rad: f64) -> f64 {
        match self.sweeps.iter().find(|(s, _)| *s == sweep_rad) {
            Some(&(_, cos2)) => cos2,
            None => sweep_rad.cos().powi(2),
        }
    }
}

/// The stagnation-pressure coefficient of a bluff forward-facing surface,
/// `0.85·q_stag/q` (Physics reference §5.2, Niskanen eq. 3.81).
pub fn stagnation_cd(mach: f64) -> f64 {
    let m2 = mach * mach;
    let ratio = if mach <= 1.0 {
        1.0 + m2 / 4.0 + m2 * m2 / 40.0
    } else {
        1.84 - 0.76 / m2 + 0.166 / (m2 * m2) + 0.035 / (m2 * m2 * m2)
    };
    0.85 * ratio
}

/// Base drag, `0.12 + 0.13M²` below Mach 1 and `0.25/M` above (Physics reference §5.3, Niskanen
/// eq. 3.94).
pub fn base_cd(mach: f64) -> f64 {
    if mach < 1.0 {
        0.12 + 0.13 * mach * mach
    } else {
        0.25 / mach
    }
}

/// A rounded fin leading edge's pressure coefficient on the edge's frontal area (Physics reference
/// §5.2, Niskanen eq. 3.89).
fn rounded_leading_edge_cd(mach: f64) -> f64 {
    if mach < 0.9 {
        (1.0 - mach * mach).powf(-0.417) - 1.0
    } else if mach <= 1.0 {
        1.0 - 1.785 * (mach - 0.9)
    } else {
        1.214 - 0.502 / (mach * mach) + 0.1095 / mach.powi(4)
    }
}

/// A launch lug's drag area C_D·A, m², as OpenRocket's `TubeCalc` models an open tube in the
/// flow (Physics reference §5.3): the frontal annulus as a bluff ring, `0.7 (C_stag + C_base)`,
/// plus the pressure drop of the air driven through the bore, taken at the free-stream speed,
/// `Δp/q = f l/d` (Darcy–Weisbach) on the bore's area, with the friction factor `f = 64/Re`
/// when laminar (Re < 2300) and Swamee–Jain's explicit fit to Colebrook's equation,
/// `f = 0.25 / log₁₀(ε/(3.7 d) + 5.74/Re^0.9)²`, above (P. K. Swamee & A. K. Jain, J. Hydraul.
/// Div. ASCE 102 (1976) 657). Replaces the thesis's older lug formula (Niskanen eq. 3.92), which
/// counts a long lug's bore as blocked and so doubles a model rocket's lug drag.
fn tube_cd(p: &ProtrusionDrag, mach: f64, bore_reynolds: f64) -> f64 {
    let annulus = PI * (p.outer_radius_m.powi(2) - p.inner_radius_m.powi(2));
    let bluff = 0.7 * (stagnation_cd(mach) + base_cd(mach)) * annulus;
    let d = 2.0 * p.inner_radius_m;
    let friction = if bore_reynolds < 1.0 {
        0.0
    } else if bore_reynolds < 2300.0 {
        64.0 / bore_reynolds
    } else {
        0.25 / (p.roughness_m / (3.7 * d) + 5.74 / bore_reynolds.powf(0.9)).log10().powi(2)
    };
    bluff + friction * p.length_m / d * PI * p.inner_radius_m.powi(2)
}

impl DragBuildUp {
    /// The aft end's base drag over [`base_cd`]'s, given the body parts' friction on the
    /// reference area: 1, or [`hoerner_base_factor`] on the largest section's area.
    fn base_factor(&self, bodies_friction: f64) -> f64 {
        let frontal_m2 = PI * self.max_radius_m.powi(2);
        match self.base_model {
            BaseDrag::OpenRocket => 1.0,
            BaseDrag::Hoerner if frontal_m2 > 0.0 => hoerner_base_factor(
                (self.base_area_m2 / frontal_m2).sqrt(),
                bodies_friction * self.reference_area_m2 / frontal_m2,
            ),
            BaseDrag::Hoerner => 1.0,
        }
    }

    /// C_D0 and its parts at `mach` for the Reynolds number `reynolds` (on [`Self::length_m`]);
    /// `thrusting` takes the motors' area off the base.
    pub fn breakdown(&self, mach: f64, reynolds: f64, thrusting: bool) -> DragBreakdown {
        self.breakdown_with(mach, reynolds, thrusting, &RoughFrictions::default())
    }

    /// The roughness-limited friction of each distinct roughness of the parts, for
    /// [`Self::breakdown_with`]; made again whenever the build-up changes.
    pub fn rough_frictions(&self) -> RoughFrictions {
        let mut known: Vec<(f64, f64)> = Vec::new();
        let roughnesses = self.bodies.iter().map(|b| b.roughness_m).chain(self.fins.iter().map(|f| f.roughness_m));
        for roughness_m in roughnesses {
            if !known.iter().any(|(r, _)| *r == roughness_m) {
                known.push((roughness_m, rough_friction(roughness_m, self.length_m)));
            }
        }
        let mut sweeps: Vec<(f64, f64)> = Vec::new();
        for fin in &self.fins {
            let sweep_rad = fin.leading_edge_sweep_rad;
            if !sweeps.iter().any(|(s, _)| *s == sweep_rad) {
                sweeps.push((sweep_rad, sweep_rad.cos().powi(2)));
            }
        }
        RoughFrictions { length_m: self.length_m, known, sweeps }
    }

    /// [`Self::breakdown`] with the parts' roughness-limited friction taken from `rough` where
    /// it is there (made by [`Self::rough_frictions`] of this build-up), worked out otherwise:
    /// the same numbers, without a power per part per call.
    pub fn breakdown_with(&self, mach: f64, reynolds: f64, thrusting: bool, rough: &RoughFrictions) -> DragBreakdown {
        // Made for another length, its numbers are not this build-up's.
        let fallback;
        let rough = if rough.length_m == self.length_m {
            rough
        } else {
            fallback = RoughFrictions { length_m: self.length_m, known: Vec::new(), sweeps: Vec::new() };
            &fallback
        };
        let mut out = DragBreakdown::default();
        let a_ref = self.reference_area_m2;
        let mach = mach.max(0.0);
        let c_base = base_cd(mach);
        let c_stag = stagnation_cd(mach);
        // Body friction's form factor 1 + 1/(2 f_B), f_B = L/R as OpenRocket's code takes it
        // (the thesis writes L/d; Physics reference §5.1).
        let fineness = if self.max_radius_m > 0.0 { self.length_m / self.max_radius_m } else { f64::INFINITY };
        let body_form = 1.0 + 1.0 / (2.0 * fineness);
        let friction = SkinFriction::new(reynolds, mach);
        for body in &self.bodies {
            if let Some(cd) = body.cd_override {
                out.overridden += cd;
                continue;
            }
            let cf = friction.coefficient(rough.of(body.roughness_m));
            out.friction += cf * body.wetted_area_m2 * body_form / a_ref;
            out.body_pressure += match body.pressure {
                BodyPressure::None => 0.0,
                BodyPressure::Nose { model, area_m2 } => model.cd(mach) * area_m2 / a_ref,
                BodyPressure::Forebody { joint_angle_rad, area_m2 } => {
                    0.8 * joint_angle_rad.sin().powi(2) * area_m2 / a_ref
                }
                BodyPressure::Boattail { area_m2, length_over_height } => {
                    let factor = ((3.0 - length_over_height) / 2.0).clamp(0.0, 1.0);
                    c_base * factor * area_m2 / a_ref
                }
            };
        }
        // The forebody's friction for Hoerner's base: the body parts' alone, without the fins.
        let bodies_friction = out.friction;
        for fin in &self.fins {
            if let Some(cd) = fin.cd_override {
                out.overridden += cd;
                continue;
            }
            let cf = friction.coefficient(rough.of(fin.roughness_m));
            out.friction += cf * (1.0 + 2.0 * fin.thickness_over_chord) * fin.wetted_area_m2 / a_ref;
            let (leading, trailing) = match fin.cross_section {
                CrossSection::Square => (c_stag, c_base),
                CrossSection::Rounded => (rounded_leading_edge_cd(mach), 0.5 * c_base),
                CrossSection::Airfoil => (rounded_leading_edge_cd(mach), 0.0),
            };
            let cos2 = rough.sweep_cos2(fin.leading_edge_sweep_rad);
            out.fin_pressure += (leading * cos2 + trailing) * fin.frontal_area_m2 / a_ref;
        }
        for step in &self.steps_m2 {
            if *step > 0.0 {
                out.body_pressure += c_stag * step / a_ref;
            } else {
                out.base += c_base * (-step) / a_ref;
            }
        }
        let base_area = if thrusting { (self.base_area_m2 - self.motor_area_m2).max(0.0) } else { self.base_area_m2 };
        out.base += self.base_factor(bodies_friction) * c_base * base_area / a_ref;
        for p in &self.protrusions {
            // Each instance of a repeat meets the same flow, so they add up to count times one.
            let count = f64::from(p.count);
            if let Some(cd) = p.cd_override {
                out.overridden += count * cd;
                continue;
            }
            out.protrusions += count
                * if p.inner_radius_m > 0.0 {
                    let bore_reynolds = reynolds * 2.0 * p.inner_radius_m / self.length_m;
                    tube_cd(p, mach, bore_reynolds) / a_ref
                } else {
                    // Physics reference §5.3 (Niskanen eq. 3.92) with l = d, on the button's disc.
                    c_stag * PI * p.outer_radius_m.powi(2) / a_ref
                };
        }
        out.total = out.friction + out.body_pressure + out.fin_pressure + out.base + out.protrusions + out.overridden;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const A_REF: f64 = 7.8539816e-3;

    /// The rocket of Physics reference §4.5 with the given fin section.
    fn worked_example(cross_section: CrossSection) -> DragBuildUp {
        DragBuildUp {
            reference_area_m2: A_REF,
            length_m: 1.5,
            max_radius_m: 0.05,
            bodies: vec![
                BodyDrag {
                    wetted_area_m2: 0.06387,
                    roughness_m: 60e-6,
                    pressure: BodyPressure::Forebody { joint_angle_rad: 0.0, area_m2: A_REF },
                    cd_override: None,
                },
                BodyDrag {
                    wetted_area_m2: 0.37699,
                    roughness_m: 60e-6,
                    pressure: BodyPressure::None,
                    cd_override: None,
                },
            ],
            fins: vec![FinDrag {
                wetted_area_m2: 0.12,
                roughness_m: 60e-6,
                thickness_over_chord: 0.003 / 0.155556,
                leading_edge_sweep_rad: 45f64.to_radians(),
                frontal_area_m2: 4.0 * 0.003 * 0.1,
                cross_section,
                cd_override: None,
            }],
            steps_m2: vec![],
            base_area_m2: A_REF,
            motor_area_m2: 0.0,
            protrusions: vec![],
            base_model: BaseDrag::OpenRocket,
        }
    }

    #[test]
    fn the_remembered_frictions_and_sweeps_give_the_same_numbers_bit_for_bit() {
        let mut build_up = worked_example(CrossSection::Rounded);
        // A second fin set of another sweep, so each fin finds its own cos².
        let mut other = build_up.fins[0];
        other.leading_edge_sweep_rad = 30f64.to_radians();
        other.roughness_m = 20e-6;
        build_up.fins.push(other);
        let remembered = build_up.rough_frictions();
        assert_eq!(remembered.sweeps.len(), 2);
        for mach in [0.05, 0.3, 0.85, 0.95, 1.05, 1.6, 2.4] {
            for thrusting in [false, true] {
                let worked = build_up.breakdown(mach, 1e7, thrusting);
                let kept = build_up.breakdown_with(mach, 1e7, thrusting, &remembered);
                assert_eq!(format!("{worked:?}"), format!("{kept:?}"), "Mach {mach}");
                assert_eq!(worked.total.to_bits(), kept.total.to_bits(), "Mach {mach}");
            }
        }
    }

    #[test]
    fn friction_has_the_sheets_numbers() {
        // Physics reference §5.4: R = 1.0483e7, turbulent 2.87566e-3, rough 4.22243e-3 → ×0.991.
        let reynolds: f64 = 102.088 * 1.5 / 1.46072e-5;
        assert!((reynolds - 1.0483e7).abs() < 1e3);
        let turbulent = 1.0 / (1.50 * reynolds.ln() - 5.6f64).powi(2);
        assert!((turbulent - 2.87566e-3).abs() < 1e-8);
        assert!((skin_friction(reynolds, 0.3, 60e-6, 1.5) - 4.18442e-3).abs() < 1e-8);
        // A mirror finish leaves the turbulent value.
        assert!((skin_friction(reynolds, 0.3, 0.0, 1.5) - turbulent * 0.991).abs() < 1e-9);
    }

    #[test]
    fn the_worked_example_builds_up_as_the_sheet_says() {
        let reynolds: f64 = 102.088 * 1.5 / 1.46072e-5;
        let tol = 2e-5;
        let square = worked_example(CrossSection::Square).breakdown(0.3, reynolds, false);
        // Friction with OpenRocket's code form factor (f_B = L/R = 30).
        assert!((square.friction - 0.30520).abs() < tol, "{}", square.friction);
        assert!((square.base - 0.13170).abs() < tol);
        assert!((square.fin_pressure - 0.08653).abs() < tol);
        assert!(square.body_pressure.abs() < 1e-12);
        let rounded = worked_example(CrossSection::Rounded).breakdown(0.3, reynolds, false);
        assert!((rounded.fin_pressure - 0.01313).abs() < tol);
        let airfoil = worked_example(CrossSection::Airfoil).breakdown(0.3, reynolds, false);
        assert!((airfoil.fin_pressure - 0.00306).abs() < tol);
        // The sheet's totals use the thesis's form factor (friction 0.30911): the difference
        // of the two friction values is all that separates ours from them.
        for (ours, sheet) in [(square.total, 0.52734), (rounded.total, 0.45394), (airfoil.total, 0.44387)] {
            assert!((ours - (sheet - 0.30911 + 0.30520)).abs() < 3e-5, "{ours} vs {sheet}");
        }
    }

    #[test]
    fn a_rail_button_adds_the_sheets_drag() {
        let mut rocket = worked_example(CrossSection::Square);
        let reynolds = 1e7;
        let without = rocket.breakdown(0.3, reynolds, false).total;
        rocket.protrusions.push(ProtrusionDrag {
            outer_radius_m: 0.005,
            inner_radius_m: 0.0,
            length_m: 0.01,
            roughness_m: 60e-6,
            cd_override: None,
            count: 1,
        });
        let with = rocket.breakdown(0.3, reynolds, false).total;
        assert!((with - without - 0.00869).abs() < 1e-5);
        assert!((stagnation_cd(0.3) - 0.86930).abs() < 1e-5);
    }

    #[test]
    fn a_lug_is_a_ring_and_a_pipe() {
        // A 35 mm lug, 7 mm across with a 5 mm bore, at Mach 0.2: the annulus as a bluff ring
        // 0.7 (C_stag + C_base) plus the bore's pipe friction, f l/d on the bore's area.
        let lug = ProtrusionDrag {
            outer_radius_m: 0.0035,
            inner_radius_m: 0.0025,
            length_m: 0.035,
            roughness_m: 60e-6,
            cd_override: None,
            count: 1,
        };
        let laminar = tube_cd(&lug, 0.2, 1000.0);
        let annulus = PI * (0.0035f64.powi(2) - 0.0025f64.powi(2));
        let ring = 0.7 * (stagnation_cd(0.2) + base_cd(0.2)) * annulus;
        let pipe = 64.0 / 1000.0 * 0.035 / 0.005 * PI * 0.0025f64.powi(2);
        assert!((laminar - ring - pipe).abs() < 1e-15);
        // Turbulent: Swamee–Jain at Re 10⁵ and ε/d = 0.012 gives f ≈ 0.0405 (Moody chart).
        let turbulent = tube_cd(&lug, 0.2, 1e5) - ring;
        let f = turbulent / (0.035 / 0.005 * PI * 0.0025f64.powi(2));
        assert!((f - 0.0405).abs() < 0.001, "{f}");
    }

    #[test]
    fn hoerners_base_follows_the_forebodys_friction() {
        // The worked example's body friction is 0.2388 on its frontal area (the reference
        // area; 0.3052 less the fins' 0.0664): 0.029 / √0.2388 = 0.0593, 0.4945 of Niskanen's 0.12.
        let mut rocket = worked_example(CrossSection::Square);
        let reynolds: f64 = 102.088 * 1.5 / 1.46072e-5;
        let niskanen = rocket.breakdown(0.3, reynolds, false);
        rocket.base_model = BaseDrag::Hoerner;
        let hoerner = rocket.breakdown(0.3, reynolds, false);
        let fins_friction = worked_example(CrossSection::Square).fins[0];
        let body_cf = niskanen.friction
            - skin_friction(reynolds, 0.3, fins_friction.roughness_m, 1.5)
                * (1.0 + 2.0 * fins_friction.thickness_over_chord)
                * fins_friction.wetted_area_m2
                / A_REF;
        let factor = 0.029 / body_cf.sqrt() / 0.12;
        assert!((body_cf - 0.2388).abs() < 5e-4, "body friction {body_cf}");
        assert!((factor - 0.4945).abs() < 5e-4, "{factor}");
        assert!((hoerner.base - factor * niskanen.base).abs() < 1e-12);
        // Nothing else moves.
        assert!(((hoerner.total - hoerner.base) - (niskanen.total - niskanen.base)).abs() < 1e-12);
        assert_eq!(hoerner.friction, niskanen.friction);
        // A rougher, longer forebody leaves a thicker boundary layer at the base: less base drag.
        assert!(hoerner_base_factor(1.0, 0.4) < hoerner_base_factor(1.0, 0.2));
        // A smaller base drags less on its own area; a body with next to no friction is capped
        // at Niskanen's.
        assert!(hoerner_base_factor(0.6, 0.25) < hoerner_base_factor(1.0, 0.25));
        assert_eq!(hoerner_base_factor(1.0, 0.01), 1.0);
        assert_eq!(hoerner_base_factor(1.0, 0.0), 1.0);
    }

    #[test]
    fn thrust_takes_the_motor_off_the_base() {
        let mut rocket = worked_example(CrossSection::Square);
        rocket.motor_area_m2 = 0.5 * A_REF;
        let coasting = rocket.breakdown(0.3, 1e7, false).base;
        let burning = rocket.breakdown(0.3, 1e7, true).base;
        assert!((burning - 0.5 * coasting).abs() < 1e-12);
    }
}
