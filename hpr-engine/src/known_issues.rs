//! The known errors in hpr's drag and stability, as data, and which of them a flight meets.
//!
//! Each entry is what the project has measured against another code (OpenRocket's stored
//! simulations, `validation/reports/conformance.md`; RocketPy's Calisto curve, the book's How a
//! flight is simulated) or knows its models leave out (the wave drag of most noses). The book's
//! Known issues chapter (`docs/src/known-issues.md`) has one numbered entry per issue, with the
//! evidence; the numbers are stable, so a warning's `issue` and `url` keep pointing at the same
//! entry. Each issue's number, kind and condition are code ([`KNOWN_ISSUES`]); its text (title,
//! which way it leans, the chapter's entry and the warning's message) is data, the embedded
//! `known_issues.json` ([`IssueText`]), which the chapter's entries are written from
//! ([`chapter_entries`]; a test holds the chapter to it). `tests/known_issues_evidence.rs` holds
//! the messages' figures to the conformance report.
//!
//! A flight meets an issue when the rocket has a part of the shape the issue is about and the
//! flight reaches the issue's Mach range; the drag issues only when the flight flies hpr's own
//! drag (a drag table or function replaces it), and only for parts whose drag is not
//! overridden. The margin's issue is met when the rocket leaves the rail at an angle of attack
//! at which the margin is measurably below the zero-angle margin hpr prints; a stability issue
//! of a shape alone (a two-fin set) by any flight.

use std::sync::OnceLock;

use hpr_api::{AtmosphereContext, Result};
use serde::{Deserialize, Serialize};

use crate::aero::nose_pressure::NosePressure;
use crate::airframe::{AeroQuery, Airframe, LiftingSurface};
use crate::environment::Environment;
use crate::flight::{Event, EventKind, Sample};
use crate::rocket::{ComponentKind, Design, Profile};

/// The book's Known issues chapter, from the repository's root. Every warning's `url` is this
/// with the entry's anchor (`docs/src/known-issues.md#issue-4`): a link relative to the
/// repository, which the book's own pages resolve too.
pub const KNOWN_ISSUES_CHAPTER: &str = "docs/src/known-issues.md";

/// The issues' text, as data: what the book's entries say and what the warnings print.
const ISSUE_TEXTS_JSON: &str = include_str!("known_issues.json");

/// The suffix hpr's `.ork` reader gives the name of a pod's body part it flies as a mass
/// (`hpr-formats`' `attach_pods`): what marks a pod among the rocket's masses.
pub const POD_MASS_SUFFIX: &str = " (pod)";

/// The margin drop off the rail below which the stability issue is not raised, calibres: in
/// calm air hpr's margin and OpenRocket's differ by a few hundredths at the median and most by
/// less than this (the conformance report's calm-air simulations; docs/src/known-issues.md,
/// issue 8), so a smaller drop is within what the two codes already disagree by.
pub const MARGIN_DROP_THRESHOLD_CAL: f64 = 0.1;

/// Whether an issue is in the drag or in the stability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IssueKind {
    /// The zero-lift drag C_D0.
    Drag,
    /// The centre of pressure and the static margin.
    Stability,
}

impl IssueKind {
    /// Its name as the warnings give it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Drag => "drag",
            Self::Stability => "stability",
        }
    }
}

/// What of a part's shape the known issues look at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PartShape {
    /// A nose of this curve.
    Nose(Profile),
    /// A transition of this curve; `narrows_aft` for a boattail.
    Transition {
        /// Its curve.
        profile: Profile,
        /// True when its aft end is narrower than its forward end.
        narrows_aft: bool,
    },
    /// A body tube.
    BodyTube,
    /// A fin set of `count` fins.
    FinSet {
        /// How many fins.
        count: u32,
    },
    /// A tube that holds motors.
    MotorTube,
    /// A rail button.
    RailButton,
    /// A pod's body part flown as a mass (named with [`POD_MASS_SUFFIX`]).
    PodMass,
    /// Anything else (inner tubes, rings, masses, lugs): no known issue is about them.
    Other,
}

/// One part as the known issues see it.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapePart {
    /// The part's name.
    pub name: String,
    /// Its shape.
    pub shape: PartShape,
    /// True when its zero-lift drag is a given coefficient (its own override, or its parent
    /// body part's that stands for its subcomponents), so hpr's drag model is not used for it.
    pub drag_overridden: bool,
    /// True for the aft-most body part, whose aft end is the rocket's base.
    pub aft_end: bool,
}

impl ShapePart {
    fn is_body(&self) -> bool {
        matches!(self.shape, PartShape::Nose(_) | PartShape::Transition { .. } | PartShape::BodyTube)
    }
}

/// The parts of a design, nose first, as the known issues see them.
pub fn shape_parts(design: &Design) -> Vec<ShapePart> {
    let mut previous_radius_m = 0.5 * design.diameter_m;
    let covered = |parent: Option<usize>| {
        parent
            .and_then(|p| design.components.get(p))
            .is_some_and(|c| c.overrides.overrides_subcomponents && c.overrides.cd.is_some())
    };
    let mut parts = design
        .components
        .iter()
        .map(|component| {
            let shape = match &component.kind {
                ComponentKind::Nose(nose) => {
                    previous_radius_m = nose.base_radius_m.unwrap_or(0.5 * design.diameter_m);
                    PartShape::Nose(nose.profile)
                }
                ComponentKind::BodyTube(tube) => {
                    previous_radius_m = tube.outer_radius_m.unwrap_or(previous_radius_m);
                    PartShape::BodyTube
                }
                ComponentKind::Transition(transition) => {
                    let fore_m = transition.fore_radius_m.unwrap_or(previous_radius_m);
                    previous_radius_m = transition.aft_radius_m;
                    PartShape::Transition { profile: transition.profile, narrows_aft: transition.aft_radius_m < fore_m }
                }
                ComponentKind::FinSet(fins) => PartShape::FinSet { count: fins.count },
                ComponentKind::InnerTube(tube) if tube.motor_mount.is_some() => PartShape::MotorTube,
                ComponentKind::RailButton(_) => PartShape::RailButton,
                ComponentKind::Mass(_) if component.name.ends_with(POD_MASS_SUFFIX) => PartShape::PodMass,
                _ => PartShape::Other,
            };
            ShapePart {
                name: component.name.clone(),
                shape,
                drag_overridden: component.overrides.cd.is_some() || covered(component.parent),
                aft_end: false,
            }
        })
        .collect::<Vec<_>>();
    if let Some(last) = parts.iter_mut().rev().find(|p| p.is_body()) {
        last.aft_end = true;
    }
    parts
}

/// The margin as the rocket leaves the rail: at zero angle of attack (what hpr prints) and at
/// the rail exit's angle of attack, where body lift moves the centre of pressure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailExitMargin {
    /// When the rocket left the rail, s.
    pub time_s: f64,
    /// The angle of attack then, rad.
    pub alpha_rad: f64,
    /// The static margin at zero angle of attack then, calibres.
    pub zero_alpha_cal: f64,
    /// The margin at the rail exit's angle of attack, calibres.
    pub at_alpha_cal: f64,
}

/// What of a flight decides which issues it meets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightExposure {
    /// The highest Mach number.
    pub max_mach: f64,
    /// When it was reached, s.
    pub max_mach_time_s: f64,
    /// True when the flight flew the rocket's own C_D0 (no drag table or function).
    pub own_drag: bool,
    /// The margin off the rail, when the flight left it with a margin.
    pub rail_exit_margin: Option<RailExitMargin>,
}

/// Which parts an issue is about, and from what Mach number.
#[derive(Debug, Clone, Copy)]
pub enum Condition {
    /// A drag issue: met when the flight flies its own drag past `above_mach` and a part passes
    /// `part` whose drag is overridden exactly when `overridden_only` is.
    Drag {
        /// The flight's highest Mach number must be above this (0 for any flight).
        above_mach: f64,
        /// Which parts with hpr's own drag meet it.
        part: fn(&ShapePart) -> bool,
        /// True for the one issue that is about overridden parts themselves.
        overridden_only: bool,
    },
    /// The stability issue of the margin off the rail: met when the margin at the rail exit's
    /// angle of attack is at least [`MARGIN_DROP_THRESHOLD_CAL`] below the zero-angle one; the
    /// parts are the body's.
    MarginOffTheRail,
    /// A stability issue of a part's shape alone: met by any flight of a rocket with a part that
    /// passes `part`, whatever its drag and speed.
    Shape {
        /// Which parts meet it.
        part: fn(&ShapePart) -> bool,
    },
    /// Fixed: no flight meets it; the issue keeps its number and its entry, which says how it
    /// was fixed.
    Fixed,
}

/// A known error of hpr's: its number, kind and when a flight meets it; its words are its
/// [`IssueText`].
#[derive(Debug, Clone, Copy)]
pub struct KnownIssue {
    /// Its stable number, the book chapter's entry `#issue-N`.
    pub number: u32,
    /// Drag or stability.
    pub kind: IssueKind,
    /// When a flight meets it.
    pub condition: Condition,
    /// What the parts that meet it are, for the message ("boattails").
    pub parts_meeting: &'static str,
}

impl KnownIssue {
    /// The book entry's chapter and anchor, from the repository's root.
    pub fn url(&self) -> String {
        format!("{KNOWN_ISSUES_CHAPTER}#issue-{}", self.number)
    }

    /// Its words: title, which way it leans, the book's entry and the warning's message.
    pub fn text(&self) -> &'static IssueText {
        issue_text(self.number)
    }

    /// True when it is fixed and no flight meets it.
    pub fn is_fixed(&self) -> bool {
        matches!(self.condition, Condition::Fixed)
    }
}

/// What the book and the warnings say of one issue, as `known_issues.json` holds it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IssueText {
    /// The issue's number.
    pub number: u32,
    /// The chapter's heading.
    pub title: String,
    /// Which way hpr's numbers lean, in a line (what `hpr sim` prints).
    pub leans: String,
    /// The entry's first paragraph: its kind, when a flight meets it and which way it leans
    /// (Markdown).
    pub met: String,
    /// How it was fixed, for an issue no flight meets any more.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fixed: Option<String>,
    /// The entry's evidence, paragraph by paragraph (Markdown).
    pub evidence: Vec<Paragraph>,
    /// The warning's message after what the flight meets: which way hpr's numbers lean, by how
    /// much, and where that was measured.
    pub message: String,
}

/// A paragraph of an entry: text, or a list of items.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Paragraph {
    /// One paragraph.
    Text(String),
    /// A bulleted list, an item each.
    List(Vec<String>),
}

/// Every issue's text, in the list's order.
pub fn issue_texts() -> &'static [IssueText] {
    static TEXTS: OnceLock<Vec<IssueText>> = OnceLock::new();
    TEXTS.get_or_init(|| {
        serde_json::from_str(ISSUE_TEXTS_JSON).expect("known_issues.json, embedded, reads (a unit test reads it)")
    })
}

/// The text of issue `number`.
fn issue_text(number: u32) -> &'static IssueText {
    issue_texts()
        .iter()
        .find(|text| text.number == number)
        .expect("every issue of the list has its text (a unit test holds the two together)")
}

/// The book chapter's entries, every issue's, as `docs/src/known-issues.md` holds them after
/// its introduction: the anchor, the heading, the first paragraph, the fix, the evidence and
/// the warning's message quoted, paragraphs wrapped at 100 characters.
pub fn chapter_entries() -> String {
    let mut out = String::new();
    for text in issue_texts() {
        let n = text.number;
        out.push_str(&format!("<a id=\"issue-{n}\"></a>\n\n## {n}. {}\n\n", text.title));
        out.push_str(&wrapped(&text.met, "", ""));
        if let Some(fixed) = &text.fixed {
            out.push_str(&wrapped(&format!("**Fixed.** {fixed}"), "", ""));
        }
        for paragraph in &text.evidence {
            match paragraph {
                Paragraph::Text(words) => out.push_str(&wrapped(words, "", "")),
                Paragraph::List(items) => {
                    for item in items {
                        out.push_str(wrapped(item, "- ", "  ").trim_end_matches('\n'));
                        out.push('\n');
                    }
                    out.push('\n');
                }
            }
        }
        out.push_str("The warning's message, after what the flight meets:\n\n");
        out.push_str(&format!("> {}\n\n", text.message));
    }
    out.truncate(out.trim_end().len());
    out.push('\n');
    out
}

/// `words` wrapped at 100 characters, the first line after `first`, the others after `rest`,
/// and a blank line after.
fn wrapped(words: &str, first: &str, rest: &str) -> String {
    const WIDTH: usize = 100;
    let mut out = String::new();
    let mut line = first.to_string();
    let mut empty = true;
    for word in words.split_whitespace() {
        if !empty && line.chars().count() + 1 + word.chars().count() > WIDTH {
            out.push_str(&line);
            out.push('\n');
            line = rest.to_string();
            empty = true;
        }
        if !empty {
            line.push(' ');
        }
        line.push_str(word);
        empty = false;
    }
    out.push_str(&line);
    out.push_str("\n\n");
    out
}

fn is_body_or_fins(part: &ShapePart) -> bool {
    part.is_body() || matches!(part.shape, PartShape::FinSet { .. })
}

/// True when hpr's nose pressure drag ([`NosePressure`]) has a wave drag for a nose of
/// `profile`: asked of the model itself, a fineness-3 nose meeting its body tangentially, whose
/// pressure drag rises past its low-subsonic value by Mach 1.2 when the model has one. So a
/// shape's wave drag added to the model takes issue 1 away from it with no change here.
pub fn has_wave_drag(profile: Profile) -> bool {
    let nose = NosePressure::new(profile, 3.0, 0.5, 0.0);
    nose.cd(1.2) > nose.cd(0.0) + 1e-9
}

/// The list. Numbers are never reused: a fixed issue keeps its entry, marked fixed.
pub const KNOWN_ISSUES: [KnownIssue; 9] = [
    // Fixed by the measured wave drag (`aero::measured_nose_wave`): every nose has it now.
    KnownIssue {
        number: 1,
        kind: IssueKind::Drag,
        condition: Condition::Fixed,
        parts_meeting: "noses or shoulders hpr has no wave drag for",
    },
    KnownIssue {
        number: 2,
        kind: IssueKind::Drag,
        condition: Condition::Drag {
            above_mach: crate::aero::VALIDATED_MACH_LIMIT,
            part: |part| matches!(part.shape, PartShape::Transition { narrows_aft: true, .. }),
            overridden_only: false,
        },
        parts_meeting: "boattails",
    },
    KnownIssue {
        number: 3,
        kind: IssueKind::Drag,
        condition: Condition::Drag { above_mach: 1.0, part: is_body_or_fins, overridden_only: false },
        parts_meeting: "hpr's own drag on its body and fins",
    },
    KnownIssue {
        number: 4,
        kind: IssueKind::Drag,
        condition: Condition::Drag {
            above_mach: 0.0,
            part: |part| part.shape == PartShape::MotorTube,
            overridden_only: false,
        },
        parts_meeting: "motors burning into the base",
    },
    KnownIssue {
        number: 5,
        kind: IssueKind::Drag,
        condition: Condition::Drag {
            above_mach: 0.0,
            part: |part| part.shape == PartShape::RailButton,
            overridden_only: false,
        },
        parts_meeting: "rail buttons",
    },
    KnownIssue {
        number: 6,
        kind: IssueKind::Drag,
        condition: Condition::Drag {
            above_mach: 0.0,
            part: |part| part.aft_end && part.drag_overridden,
            overridden_only: true,
        },
        parts_meeting: "an aft end whose C_D is given",
    },
    KnownIssue {
        number: 7,
        kind: IssueKind::Drag,
        condition: Condition::Drag {
            above_mach: 0.0,
            part: |part| part.shape == PartShape::PodMass,
            overridden_only: false,
        },
        parts_meeting: "pods flown as masses",
    },
    KnownIssue {
        number: 8,
        kind: IssueKind::Stability,
        condition: Condition::MarginOffTheRail,
        parts_meeting: "body lift on",
    },
    KnownIssue {
        number: 9,
        kind: IssueKind::Stability,
        condition: Condition::Shape { part: |part| matches!(part.shape, PartShape::FinSet { count: 1 | 2 }) },
        parts_meeting: "fin sets of one or two fins",
    },
];

/// A known issue a flight meets.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IssueWarning {
    /// The issue's number.
    pub issue: u32,
    /// `drag` or `stability`.
    pub kind: IssueKind,
    /// The book entry that explains it.
    pub url: String,
    /// The flight's highest Mach number.
    #[serde(deserialize_with = "crate::flight::json_read::f64_or_nan")]
    pub max_mach: f64,
    /// When it was reached, s.
    #[serde(deserialize_with = "crate::flight::json_read::f64_or_nan")]
    pub time_s: f64,
    /// The parts whose shape meets it.
    pub parts: Vec<String>,
    /// What the flight meets and which way hpr's numbers lean.
    pub message: String,
}

/// The known issues a flight of a rocket with `parts` meets, in the list's order.
pub fn issue_warnings(parts: &[ShapePart], exposure: &FlightExposure) -> Vec<IssueWarning> {
    KNOWN_ISSUES.iter().filter_map(|issue| warning(issue, parts, exposure)).collect()
}

fn warning(issue: &KnownIssue, parts: &[ShapePart], exposure: &FlightExposure) -> Option<IssueWarning> {
    let names = |keep: &dyn Fn(&ShapePart) -> bool| -> Vec<String> {
        // Each name once: a design file's copies (two pods, two buttons) share one.
        let mut names: Vec<String> = Vec::new();
        for p in parts.iter().filter(|p| keep(p)) {
            if !names.contains(&p.name) {
                names.push(p.name.clone());
            }
        }
        names
    };
    let (meeting, what) = match issue.condition {
        Condition::Fixed => return None,
        Condition::Drag { above_mach, part, overridden_only } => {
            // A NaN Mach number (a flight with no recording) reaches no range.
            if !exposure.own_drag || !(exposure.max_mach > above_mach || above_mach == 0.0) {
                return None;
            }
            let meeting = names(&|p| part(p) && p.drag_overridden == overridden_only);
            let what = if above_mach > 0.0 {
                format!(
                    "the flight reaches Mach {:.2} with {} ({})",
                    exposure.max_mach,
                    issue.parts_meeting,
                    listed(&meeting)
                )
            } else {
                format!("the rocket has {} ({})", issue.parts_meeting, listed(&meeting))
            };
            (meeting, what)
        }
        Condition::Shape { part } => {
            let meeting = names(&|p| part(p));
            let what = format!("the rocket has {} ({})", issue.parts_meeting, listed(&meeting));
            (meeting, what)
        }
        Condition::MarginOffTheRail => {
            let margin = exposure.rail_exit_margin?;
            let drop_cal = margin.zero_alpha_cal - margin.at_alpha_cal;
            // A NaN drop (no margin) raises nothing either.
            if drop_cal.is_nan() || drop_cal < MARGIN_DROP_THRESHOLD_CAL {
                return None;
            }
            let meeting = names(&ShapePart::is_body);
            let what = format!(
                "the rocket leaves the rail at {:.1}° angle of attack, where its margin is {:.2} calibres, {:.2} below the {:.2} hpr prints ({} {})",
                margin.alpha_rad.to_degrees(),
                margin.at_alpha_cal,
                drop_cal,
                margin.zero_alpha_cal,
                issue.parts_meeting,
                listed(&meeting)
            );
            (meeting, what)
        }
    };
    if meeting.is_empty() {
        return None;
    }
    Some(IssueWarning {
        issue: issue.number,
        kind: issue.kind,
        url: issue.url(),
        max_mach: exposure.max_mach,
        time_s: exposure.max_mach_time_s,
        parts: meeting,
        message: format!("{what}: {}", issue.text().message),
    })
}

/// `a`, `a and b`, `a, b and c`, each in backquotes.
fn listed(names: &[String]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    match quoted.split_last() {
        None => String::new(),
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
    }
}

/// The known issues a flown flight of `airframe` meets: its [`Airframe::shape_parts`] against
/// its [`flight_exposure`]. An airframe with no parts (an idealised body) meets none, and is not
/// asked anything more.
pub fn for_flight(
    airframe: &dyn Airframe,
    environment: &Environment,
    own_drag: bool,
    max_mach_and_time_s: (f64, f64),
    events: &[Event],
) -> Result<Vec<IssueWarning>> {
    let parts = airframe.shape_parts();
    if parts.is_empty() {
        return Ok(Vec::new());
    }
    let exposure = flight_exposure(airframe, environment, own_drag, max_mach_and_time_s, events)?;
    Ok(issue_warnings(&parts, &exposure))
}

/// What of a flown flight decides its issues: its highest Mach number and when (the summary's,
/// `max_mach_and_time_s`), whether it flew its own drag, and its margin off
/// the rail at zero angle of attack and at the angle it left at.
pub fn flight_exposure(
    airframe: &dyn Airframe,
    environment: &Environment,
    own_drag: bool,
    (max_mach, max_mach_time_s): (f64, f64),
    events: &[Event],
) -> Result<FlightExposure> {
    let rail_exit_margin = match events.iter().find(|e| e.kind == EventKind::RailExit) {
        Some(event) => rail_exit_margin(airframe, environment, &event.sample)?,
        None => None,
    };
    Ok(FlightExposure { max_mach, max_mach_time_s, own_drag, rail_exit_margin })
}

/// The margin at the rail exit at zero angle of attack and at the angle it left at: the centre
/// of pressure Σ C_N,i x_i / Σ C_N,i of the airframe's lifting surfaces at that angle (for
/// hpr's rockets Barrowman's parts plus Galejs's body lift, OpenRocket technical documentation
/// §3.2.1, `aero::body::body_lift_cn_alpha`) against the centre of mass then; `None` when the
/// surfaces give no normal force. Linear normal-force theory, trusted to about 10° (the
/// airframe's `validated_alpha_limit_rad`).
fn rail_exit_margin(
    airframe: &dyn Airframe,
    environment: &Environment,
    sample: &Sample,
) -> Result<Option<RailExitMargin>> {
    let value = |name: &str| sample.get(name).unwrap_or(f64::NAN);
    let (time_s, alpha_rad, mach) = (value("time_s"), value("angle_of_attack_rad"), value("mach"));
    if !(time_s.is_finite() && alpha_rad.is_finite() && mach.is_finite()) {
        return Ok(None);
    }
    let air = environment.atmosphere().air(&AtmosphereContext { height_m: value("altitude_m") })?;
    let cg_m = airframe.mass_properties(time_s)?.cg_m;
    let diameter_m = airframe.reference_diameter_m();
    let mut surfaces: Vec<LiftingSurface> = Vec::new();
    let mut margin_at = |alpha: f64| -> Result<Option<f64>> {
        let query = AeroQuery {
            mach,
            airspeed_m_s: value("airspeed_m_s"),
            air,
            alpha_rad: alpha,
            thrusting: value("thrust_n") > 0.0,
            time_s,
        };
        airframe.lifting_surfaces_at(&query, &mut surfaces)?;
        let cn: f64 = surfaces.iter().map(|s| s.cn_alpha_per_rad).sum();
        let moment: f64 = surfaces.iter().map(|s| s.cn_alpha_per_rad * s.cp_m).sum();
        Ok((cn > 0.0).then(|| (moment / cn - cg_m) / diameter_m))
    };
    let (Some(zero_alpha_cal), Some(at_alpha_cal)) = (margin_at(0.0)?, margin_at(alpha_rad)?) else {
        return Ok(None);
    };
    Ok(Some(RailExitMargin { time_s, alpha_rad, zero_alpha_cal, at_alpha_cal }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rocket::{
        FinOptions, MassOptions, MotorTubeOptions, NoseOptions, NoseShape, Placement, Rocket, TransitionOptions,
        TubeOptions,
    };

    /// The curve `shape` with its default parameter (½ for the series that need one).
    fn curve(shape: NoseShape) -> Profile {
        Profile::new(shape, shape.default_parameter().or(Some(0.5))).unwrap()
    }

    fn part(name: &str, shape: PartShape) -> ShapePart {
        ShapePart { name: name.into(), shape, drag_overridden: false, aft_end: false }
    }

    /// A subsonic rocket with nothing any issue is about but its body and fins.
    fn plain() -> Vec<ShapePart> {
        vec![
            part("nose", PartShape::Nose(curve(NoseShape::Ogive))),
            part("body", PartShape::BodyTube),
            part("fins", PartShape::FinSet { count: 3 }),
        ]
    }

    fn with(extra: ShapePart) -> Vec<ShapePart> {
        let mut parts = plain();
        parts.push(extra);
        parts
    }

    fn flown(max_mach: f64) -> FlightExposure {
        FlightExposure { max_mach, max_mach_time_s: 3.5, own_drag: true, rail_exit_margin: None }
    }

    fn numbers(parts: &[ShapePart], exposure: &FlightExposure) -> Vec<u32> {
        issue_warnings(parts, exposure).iter().map(|w| w.issue).collect()
    }

    #[test]
    fn the_list_is_numbered_from_one_with_an_anchor_and_a_text_each() {
        let texts = issue_texts();
        assert_eq!(texts.len(), KNOWN_ISSUES.len());
        for (index, issue) in KNOWN_ISSUES.iter().enumerate() {
            assert_eq!(issue.number as usize, index + 1);
            assert_eq!(texts[index].number, issue.number);
            assert_eq!(issue.url(), format!("docs/src/known-issues.md#issue-{}", index + 1));
            let text = issue.text();
            assert!(!text.message.ends_with('.') && text.message.starts_with(char::is_lowercase), "{}", text.message);
            // `hpr sim`'s line: the words, the number, the kind and the anchor in 160 characters.
            assert!(text.leans.chars().count() <= 90, "{}", text.leans);
            assert!(text.met.starts_with(&format!("**{}**", issue.kind.name())), "{}", text.met);
            // A fixed issue, and only a fixed one, says how it was fixed.
            assert_eq!(text.fixed.is_some(), issue.is_fixed(), "issue {}", issue.number);
        }
    }

    /// The chapter's entries are written from the data: `HPR_BLESS=1` writes them again.
    #[test]
    fn the_book_chapter_is_written_from_the_data() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/src/known-issues.md");
        let chapter = std::fs::read_to_string(path).unwrap();
        let start = chapter.find("<a id=\"issue-1\"></a>").expect("the chapter's first entry");
        let entries = chapter_entries();
        if chapter[start..] != entries {
            if hpr_testing::bless() {
                std::fs::write(path, format!("{}{entries}", &chapter[..start])).unwrap();
            } else {
                panic!("{path}'s entries are not the data's (known_issues.json); run `HPR_BLESS=1 cargo test -p hpr-engine --lib known_issues` and read the diff");
            }
        }
        let summary = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/src/SUMMARY.md")).unwrap();
        assert!(summary.contains("(known-issues.md)"));
    }

    #[test]
    fn a_plain_rocket_on_a_drag_table_in_calm_air_meets_none() {
        let table = FlightExposure { own_drag: false, ..flown(0.5) };
        assert!(issue_warnings(&plain(), &table).is_empty());
        // Its own drag with no motor tube and no special part: still none.
        assert!(issue_warnings(&plain(), &flown(0.5)).is_empty());
    }

    #[test]
    fn cones_and_ogives_have_wave_drag() {
        assert!(has_wave_drag(curve(NoseShape::Conical)));
        assert!(has_wave_drag(curve(NoseShape::Ogive)));
        assert!(has_wave_drag(Profile::new(NoseShape::Ogive, Some(0.5)).unwrap()));
    }

    #[test]
    fn issue_1_is_fixed_every_nose_has_its_wave_drag_and_no_flight_meets_it() {
        for shape in NoseShape::ALL {
            assert!(has_wave_drag(curve(shape)), "{shape:?}");
            let shoulder = PartShape::Transition { profile: curve(shape), narrows_aft: false };
            let parts = with(part("shoulder", shoulder));
            assert!(!numbers(&parts, &flown(0.93)).contains(&1));
        }
        assert!(KNOWN_ISSUES[0].is_fixed());
    }

    #[test]
    fn issue_2_is_a_boattail_past_mach_0_8() {
        let parts = with(part("tail", PartShape::Transition { profile: curve(NoseShape::Conical), narrows_aft: true }));
        assert_eq!(numbers(&parts, &flown(0.85)), vec![2]);
        assert!(numbers(&parts, &flown(0.8)).is_empty());
        assert!(numbers(&plain(), &flown(0.85)).is_empty());
    }

    #[test]
    fn issue_3_is_any_rocket_past_mach_1() {
        let warnings = issue_warnings(&plain(), &flown(1.6));
        assert_eq!(warnings.iter().map(|w| w.issue).collect::<Vec<_>>(), vec![3]);
        assert_eq!(warnings[0].parts, vec!["nose".to_string(), "body".into(), "fins".into()]);
        assert_eq!((warnings[0].max_mach, warnings[0].time_s), (1.6, 3.5));
        assert!(numbers(&plain(), &flown(0.99)).is_empty());
        assert!(numbers(&plain(), &FlightExposure { own_drag: false, ..flown(1.6) }).is_empty());
    }

    #[test]
    fn issue_4_is_a_motor_burning_into_the_base() {
        let parts = with(part("motor tube", PartShape::MotorTube));
        assert_eq!(numbers(&parts, &flown(0.3)), vec![4]);
        assert!(numbers(&plain(), &flown(0.3)).is_empty());
    }

    #[test]
    fn issue_5_is_a_rail_button() {
        let parts = with(part("button", PartShape::RailButton));
        let warnings = issue_warnings(&parts, &flown(0.3));
        assert_eq!(warnings.iter().map(|w| w.issue).collect::<Vec<_>>(), vec![5]);
        assert!(warnings[0].message.starts_with("the rocket has rail buttons (`button`): hpr's C_D0 leans high"));
        assert!(numbers(&plain(), &flown(0.3)).is_empty());
    }

    #[test]
    fn issue_6_is_a_body_part_whose_drag_is_given() {
        let mut given = part("hack", PartShape::Transition { profile: curve(NoseShape::Conical), narrows_aft: true });
        given.drag_overridden = true;
        given.aft_end = true;
        let parts = with(given.clone());
        // Past Mach 0.8 the overridden boattail still meets 6 and not 2, which is about hpr's own drag.
        assert_eq!(numbers(&parts, &flown(0.9)), vec![6]);
        assert!(numbers(&plain(), &flown(0.9)).is_empty());
        // Ahead of the aft end a given C_D leaves no base behind it to keep.
        let ahead = with(ShapePart { aft_end: false, ..given });
        assert!(numbers(&ahead, &flown(0.3)).is_empty());
    }

    #[test]
    fn issue_7_is_a_pod() {
        let mut parts = with(part("Pod tube (pod)", PartShape::PodMass));
        parts.push(part("Pod tube (pod)", PartShape::PodMass));
        let warnings = issue_warnings(&parts, &flown(0.2));
        assert_eq!(warnings.iter().map(|w| w.issue).collect::<Vec<_>>(), vec![7]);
        // Two copies of one pod are named once.
        assert_eq!(warnings[0].parts, vec!["Pod tube (pod)".to_string()]);
        assert!(numbers(&plain(), &flown(0.2)).is_empty());
    }

    #[test]
    fn issue_8_is_a_margin_that_falls_at_the_rail_exits_angle() {
        let margin = |at_alpha_cal| RailExitMargin { time_s: 0.17, alpha_rad: 0.2, zero_alpha_cal: 2.2, at_alpha_cal };
        let windy = FlightExposure { own_drag: false, rail_exit_margin: Some(margin(1.0)), ..flown(0.5) };
        let warnings = issue_warnings(&plain(), &windy);
        assert_eq!(warnings.iter().map(|w| w.issue).collect::<Vec<_>>(), vec![8]);
        assert_eq!(warnings[0].kind, IssueKind::Stability);
        assert_eq!(warnings[0].parts, vec!["nose".to_string(), "body".into()]);
        assert!(
            warnings[0].message.starts_with(
                "the rocket leaves the rail at 11.5° angle of attack, where its margin is 1.00 calibres, 1.20 below the 2.20 hpr prints"
            ),
            "{}",
            warnings[0].message
        );
        let calm = FlightExposure { rail_exit_margin: Some(margin(2.15)), ..windy };
        assert!(issue_warnings(&plain(), &calm).is_empty());
        assert!(issue_warnings(&plain(), &FlightExposure { rail_exit_margin: None, ..windy }).is_empty());
    }

    #[test]
    fn issue_9_is_a_set_of_one_or_two_fins_at_any_speed_and_drag() {
        let canards = with(part("canards", PartShape::FinSet { count: 2 }));
        let table = FlightExposure { own_drag: false, ..flown(0.2) };
        let warnings = issue_warnings(&canards, &table);
        assert_eq!(warnings.iter().map(|w| w.issue).collect::<Vec<_>>(), vec![9]);
        assert_eq!((warnings[0].kind, warnings[0].parts.clone()), (IssueKind::Stability, vec!["canards".to_string()]));
        assert_eq!(numbers(&with(part("fin", PartShape::FinSet { count: 1 })), &table), vec![9]);
        assert!(numbers(&with(part("four", PartShape::FinSet { count: 4 })), &table).is_empty());
    }

    #[test]
    fn a_rockets_parts_are_seen_by_their_shapes() {
        let mut rocket = Rocket::new("parts", 0.1).unwrap();
        let haack = NoseOptions { wall_m: Some(0.002), ..Default::default() };
        rocket.add_nose(NoseShape::Haack, 0.3, "abs", haack).unwrap();
        rocket.add_tube(1.0, 0.002, "kraft_phenolic", TubeOptions::default()).unwrap();
        rocket.add_motor_tube(0.3, 0.054, 0.002, "kraft_phenolic", MotorTubeOptions::default()).unwrap();
        rocket.add_fins(3, FinOptions::trapezoidal(0.15, 0.05, 0.08, 0.08, 0.004, "birch_plywood")).unwrap();
        rocket.add_rail_button(0.01, 0.008, 0.005, Placement::default()).unwrap();
        let pod = MassOptions { name: Some(format!("side tube{POD_MASS_SUFFIX}")), ..Default::default() };
        rocket.add_mass(0.05, pod).unwrap();
        let tail = TransitionOptions { shape: Some(NoseShape::Ogive), ..Default::default() };
        rocket.add_transition(0.1, 0.07, 0.002, "kraft_phenolic", tail).unwrap();
        let shapes: Vec<PartShape> = shape_parts(rocket.design()).iter().map(|p| p.shape).collect();
        assert_eq!(
            shapes,
            vec![
                PartShape::Nose(curve(NoseShape::Haack)),
                PartShape::BodyTube,
                PartShape::MotorTube,
                PartShape::FinSet { count: 3 },
                PartShape::RailButton,
                PartShape::PodMass,
                PartShape::Transition { profile: curve(NoseShape::Ogive), narrows_aft: true },
            ]
        );
        let flare = TransitionOptions::default();
        rocket.add_transition(0.1, 0.12, 0.002, "kraft_phenolic", flare).unwrap();
        let parts = shape_parts(rocket.design());
        let last = parts.last().unwrap();
        assert_eq!(last.shape, PartShape::Transition { profile: curve(NoseShape::Conical), narrows_aft: false });
        assert!(!last.drag_overridden && last.aft_end);
        assert_eq!(parts.iter().filter(|p| p.aft_end).count(), 1);
    }

    /// A 40 mm rocket of `nose` with a boattail, on the example H motor times `impulse_scale`.
    fn flown_rocket(nose: NoseShape, impulse_scale: f64, boattail_cd: Option<f64>, wind_m_s: f64) -> Vec<u32> {
        use crate::environment::Environment;
        use crate::flight::{Flight, FlightOptions};
        use crate::motor::Motor;
        let mut rocket = Rocket::new("flown", 0.04).unwrap();
        let solid = NoseOptions { parameter: (nose == NoseShape::PowerSeries).then_some(0.5), ..Default::default() };
        rocket.add_nose(nose, 0.2, "abs", solid).unwrap();
        rocket.add_tube(0.6, 0.001, "kraft_phenolic", TubeOptions::default()).unwrap();
        rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", MotorTubeOptions::default()).unwrap();
        rocket.add_fins(3, FinOptions::trapezoidal(0.08, 0.03, 0.045, 0.04, 0.003, "birch_plywood")).unwrap();
        let tail = rocket.add_transition(0.04, 0.032, 0.001, "kraft_phenolic", TransitionOptions::default()).unwrap();
        rocket
            .update(|design| {
                design.components[tail].overrides.cd = boattail_cd;
                Ok(())
            })
            .unwrap();
        let model = hpr_models::motor::ThrustCurveMotor::example().scaled(impulse_scale, 1.0).unwrap();
        rocket.set_motor(Motor::new(std::sync::Arc::new(model), None).unwrap()).unwrap();
        let site = Environment::new(32.99, -106.97, 1400.0).unwrap().with_constant_wind(wind_m_s, 270.0).unwrap();
        let options = FlightOptions { inclination_deg: 88.0, heading_deg: 270.0, ..FlightOptions::default() };
        let flight = Flight::new(&rocket, &site, 1.5, options).unwrap();
        flight.issue_warnings().iter().map(|w| w.issue).collect()
    }

    #[test]
    fn flown_rockets_meet_the_issues_of_their_shapes_and_speeds() {
        // Past Mach 1 with a Haack nose and an overridden tail: no wave drag (1, while the nose
        // model has none for it), supersonic (3), the base under power (4), base drag behind the
        // given tail (6); not the tail's own (2).
        let haack = if has_wave_drag(curve(NoseShape::Haack)) { vec![3, 4, 6] } else { vec![1, 3, 4, 6] };
        assert_eq!(flown_rocket(NoseShape::Haack, 4.0, Some(0.0), 0.0), haack);
        // Slow, calm, ogive: only the base under power.
        assert_eq!(flown_rocket(NoseShape::Ogive, 0.5, None, 0.0), vec![4]);
        // The same in a crosswind: the margin off the rail too.
        assert_eq!(flown_rocket(NoseShape::Ogive, 0.5, None, 6.0), vec![4, 8]);
    }

    #[test]
    fn names_are_listed_as_a_sentence() {
        let names = |n: &[&str]| n.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        assert_eq!(listed(&names(&["a"])), "`a`");
        assert_eq!(listed(&names(&["a", "b"])), "`a` and `b`");
        assert_eq!(listed(&names(&["a", "b", "c"])), "`a`, `b` and `c`");
    }
}
