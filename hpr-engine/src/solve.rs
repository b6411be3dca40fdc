//! A target solved for: the ballast or design dimension that puts a flight's outcome (its
//! apogee, its static margin off the rail, ...) on a chosen value, as TARC, IREC and Spaceport
//! America Cup teams tune a rocket.
//!
//! The nominal flight is flown at both ends of a bracket; if the outcome does not cross the
//! target between them the answer is an error naming both ends' outcomes. Otherwise Brent's
//! method (Brent 1973, *Algorithms for Minimization without Derivatives*, ch. 4: bisection,
//! secant and inverse quadratic steps, never leaving the bracket) narrows it until the outcome
//! is within the tolerance of the target. Every flight it took is kept, in the order flown.
//! The root finder is argmin's `BrentRoot`.

use std::cell::RefCell;

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::brent::BrentRoot;
use hpr_api::{HprError, Result};
use serde::Serialize;

use crate::environment::Environment;
use crate::flight::{fly_summary, FlightOptions, Summary};
use crate::mass::MassElement;
use crate::monte_carlo::outcomes::{summary_numbers, SUMMARY_NAMES};
use crate::rocket::component::{ComponentKind, MassKind, MassPart, Placement, Position};
use crate::rocket::{Component, Rocket};

/// What a solve changes.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Vary {
    /// A point mass added on the axis `position_m` aft of the nose tip, kg.
    BallastKg {
        /// Where, m aft of the nose tip.
        position_m: f64,
    },
    /// A number of the design, by its path: `COMPONENT/FIELD/...` (a part by its name, then
    /// fields within its kind, as the design's JSON names them: `fins/planform/span_m`), or a
    /// JSON pointer into the whole design starting with `/` (`/overrides/mass_kg`).
    Parameter {
        /// The path.
        path: String,
    },
}

impl Vary {
    /// Ballast in the nose: half the nose's length aft of its tip.
    pub fn nose_ballast(rocket: &Rocket) -> Self {
        let (front_m, back_m) = rocket.component_extents_m().first().copied().unwrap_or((0.0, 0.0));
        Self::BallastKg { position_m: 0.5 * (front_m + back_m) }
    }

    /// Its name in messages: `ballast_kg` or the path.
    pub fn name(&self) -> String {
        match self {
            Self::BallastKg { .. } => "ballast_kg".into(),
            Self::Parameter { path } => path.clone(),
        }
    }
}

/// The range searched when none is given: for ballast, none up to the rocket's own mass
/// without motors; for a dimension, half to twice its value now.
pub fn default_bracket(rocket: &Rocket, vary: &Vary) -> Result<(f64, f64)> {
    match vary {
        Vary::BallastKg { .. } => Ok((0.0, rocket.structure_mass().mass_kg)),
        Vary::Parameter { path } => {
            let now = parameter(rocket, path)?;
            if now > 0.0 {
                Ok((0.5 * now, 2.0 * now))
            } else {
                Err(HprError::invalid(format!(
                    "`{path}` is {now} now, so it gives no default bracket (half to twice it): give one"
                )))
            }
        }
    }
}

/// How close is close enough when no tolerance is given: 0.01% of the value, or 0.001 for a
/// value of zero (0.3 m on a 3,048 m apogee, 0.0002 cal on a 2 cal margin).
pub fn default_tolerance(value: f64) -> f64 {
    if value == 0.0 {
        1e-3
    } else {
        1e-4 * value.abs()
    }
}

/// What to solve for.
#[derive(Debug, Clone)]
pub struct SolveOptions {
    /// The outcome, by its Monte Carlo column name (`apogee_m`, `static_margin_off_rail_cal`, ...).
    pub target: String,
    /// The value it should take, in its unit.
    pub value: f64,
    /// What changes.
    pub vary: Vary,
    /// The range searched, `(low, high)` in the varied quantity's unit.
    pub bracket: (f64, f64),
    /// How close to `value` is close enough, in the outcome's unit.
    pub tolerance: f64,
    /// The most flights the search may take (the two ends included).
    pub max_flights: usize,
}

/// One flight the search flew.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Trial {
    /// The varied quantity.
    pub varied: f64,
    /// The outcome it gave.
    pub outcome: f64,
}

/// What a solve found.
#[derive(Debug, Clone, Serialize)]
pub struct Solution {
    /// The varied quantity's name.
    pub vary: String,
    /// The value found.
    pub varied: f64,
    /// The target's name.
    pub target: String,
    /// The value asked for.
    pub value: f64,
    /// The outcome at the value found.
    pub achieved: f64,
    /// Every flight flown, in order.
    pub flights: Vec<Trial>,
    /// The flight at the value found.
    pub summary: Summary,
    /// The rocket at the value found.
    #[serde(skip)]
    pub rocket: Rocket,
}

/// Flies `rocket` with `options.vary` changed until `options.target` is within
/// `options.tolerance` of `options.value`.
pub fn solve(
    rocket: &Rocket,
    environment: &Environment,
    rail_length_m: f64,
    flight: &FlightOptions,
    options: &SolveOptions,
) -> Result<Solution> {
    let slot = SUMMARY_NAMES.iter().position(|n| *n == options.target && *n != "landing_body").ok_or_else(|| {
        let names: Vec<&str> = SUMMARY_NAMES.iter().copied().filter(|n| *n != "landing_body").collect();
        HprError::invalid(format!("a solve's target is one of {}, got `{}`", names.join(", "), options.target))
    })?;
    hpr_api::require_finite("a solve's target value", options.value, "")?;
    hpr_api::require_positive("a solve's tolerance", options.tolerance, "")?;
    let (low, high) = options.bracket;
    if !(low.is_finite() && high.is_finite() && low < high) {
        return Err(HprError::invalid(format!(
            "a solve's bracket is two finite numbers, low below high, got ({low}, {high})"
        )));
    }
    if options.max_flights < 3 {
        return Err(HprError::invalid(format!("a solve takes 3 flights or more, got {}", options.max_flights)));
    }
    // Fails early, before any flight, for a path or position that doesn't exist.
    varied_rocket(rocket, &options.vary, low)?;
    let search = Search { rocket, environment, rail_length_m, flight, options, slot, trials: RefCell::new(Vec::new()) };
    let (f_low, f_high) = (search.miss(low)?, search.miss(high)?);
    if f_low.signum() == f_high.signum() && f_low != 0.0 && f_high != 0.0 {
        let trials = search.trials.borrow();
        return Err(HprError::invalid(format!(
            "no {} in [{low}, {high}] puts {} at {}: it is {} at {low} and {} at {high}",
            options.vary.name(),
            options.target,
            options.value,
            trials[0].outcome,
            trials[1].outcome
        )));
    }
    // The x tolerance is far below any useful one: the search stops on the outcome's tolerance
    // (a miss within it counts as zero, where Brent's method stops).
    let x_tolerance = 1e-12 * (high - low).max(high.abs());
    let solver = BrentRoot::new(low, high, x_tolerance);
    let result = Executor::new(Misses(&search), solver)
        .configure(|state| state.max_iters(options.max_flights.saturating_sub(2) as u64))
        .run()
        .map_err(|error| match error.downcast::<HprError>() {
            Ok(flight_error) => flight_error,
            Err(other) => HprError::invalid(format!("the root finder stopped: {other}")),
        })?;
    let best = *result.state().get_best_param().unwrap_or(&low);
    let trials = search.trials.into_inner();
    let closest = trials
        .iter()
        .min_by(|a, b| (a.outcome - options.value).abs().total_cmp(&(b.outcome - options.value).abs()))
        .copied()
        .unwrap_or(Trial { varied: best, outcome: f64::NAN });
    if (closest.outcome - options.value).abs() > options.tolerance {
        return Err(HprError::invalid(format!(
            "{} flights did not bring {} within {} of {}: the closest was {} at {} = {}",
            trials.len(),
            options.target,
            options.tolerance,
            options.value,
            closest.outcome,
            options.vary.name(),
            closest.varied
        )));
    }
    let solved = varied_rocket(rocket, &options.vary, closest.varied)?;
    let summary = fly_summary(&solved, environment, rail_length_m, flight)?;
    Ok(Solution {
        vary: options.vary.name(),
        varied: closest.varied,
        target: options.target.clone(),
        value: options.value,
        achieved: closest.outcome,
        flights: trials,
        summary,
        rocket: solved,
    })
}

/// The search's flights: the outcome's miss at a varied value, each flight recorded.
struct Search<'a> {
    rocket: &'a Rocket,
    environment: &'a Environment,
    rail_length_m: f64,
    flight: &'a FlightOptions,
    options: &'a SolveOptions,
    slot: usize,
    trials: RefCell<Vec<Trial>>,
}

impl Search<'_> {
    /// The outcome less the target at `varied` (0 within the tolerance); a flight flown once
    /// per value.
    fn miss(&self, varied: f64) -> Result<f64> {
        let known = self.trials.borrow().iter().find(|t| t.varied.to_bits() == varied.to_bits()).copied();
        let outcome = match known {
            Some(trial) => trial.outcome,
            None => {
                let flown = varied_rocket(self.rocket, &self.options.vary, varied)?;
                let summary = fly_summary(&flown, self.environment, self.rail_length_m, self.flight).map_err(|e| {
                    HprError::invalid(format!("the flight at {} = {varied} failed: {e}", self.options.vary.name()))
                })?;
                let outcome = summary_numbers(&summary)[self.slot];
                self.trials.borrow_mut().push(Trial { varied, outcome });
                if !outcome.is_finite() {
                    return Err(HprError::invalid(format!(
                        "the flight at {} = {varied} has no {}",
                        self.options.vary.name(),
                        self.options.target
                    )));
                }
                outcome
            }
        };
        let miss = outcome - self.options.value;
        Ok(if miss.abs() <= self.options.tolerance { 0.0 } else { miss })
    }
}

/// The search as argmin's cost function (argmin takes the problem by value; the search keeps
/// its flights).
struct Misses<'s, 'a>(&'s Search<'a>);

impl CostFunction for Misses<'_, '_> {
    type Param = f64;
    type Output = f64;

    fn cost(&self, varied: &f64) -> std::result::Result<f64, argmin::core::Error> {
        self.0.miss(*varied).map_err(argmin::core::Error::new)
    }
}

/// `rocket` with the varied quantity at `value`.
pub fn varied_rocket(rocket: &Rocket, vary: &Vary, value: f64) -> Result<Rocket> {
    match vary {
        Vary::BallastKg { position_m } => with_ballast(rocket, value, *position_m),
        Vary::Parameter { path } => with_parameter(rocket, path, value),
    }
}

/// `rocket` with a point mass of `mass_kg` on its axis `position_m` aft of the nose tip: a mass
/// part in the body part there, or, for a design that overrides its mass properties (whose
/// parts' masses are not counted), those overrides with the mass added (the parallel-axis
/// theorem for the transverse inertia).
fn with_ballast(rocket: &Rocket, mass_kg: f64, position_m: f64) -> Result<Rocket> {
    hpr_api::require_non_negative("ballast", mass_kg, "kg")?;
    let parent = rocket
        .components()
        .iter()
        .zip(rocket.component_extents_m())
        .position(|(c, (front, back))| c.parent.is_none() && *front <= position_m && position_m <= *back)
        .ok_or_else(|| {
            HprError::invalid(format!(
                "ballast goes inside the body, 0 to {:.3} m aft of the nose tip, got {position_m} m",
                rocket.body_length_m()
            ))
        })?;
    let mut design = rocket.design().clone();
    let o = design.overrides;
    if o.mass_kg.is_some()
        || o.cg_m.is_some()
        || o.inertia_axial_kg_m2.is_some()
        || o.inertia_transverse_kg_m2.is_some()
    {
        let with = MassElement::sum([rocket.structure_mass(), MassElement::point(mass_kg, position_m)]);
        design.overrides.mass_kg = Some(with.mass_kg);
        design.overrides.cg_m = Some(with.cg_m);
        design.overrides.inertia_axial_kg_m2 = Some(with.inertia_axial_kg_m2);
        design.overrides.inertia_transverse_kg_m2 = Some(with.inertia_transverse_kg_m2);
    } else {
        design.components.push(Component {
            name: "ballast".into(),
            kind: ComponentKind::Mass(MassPart {
                mass_kg,
                placement: Placement { position: Position::FromNoseTip, offset_m: position_m },
                packed_length_m: 0.0,
                packed_radius_m: 0.0,
                kind: MassKind::Mass,
            }),
            parent: Some(parent),
            overrides: Default::default(),
        });
    }
    Rocket::from_design(design)
}

/// The design's number at `path` now.
pub fn parameter(rocket: &Rocket, path: &str) -> Result<f64> {
    let design = design_value(rocket)?;
    let pointer = pointer(rocket, path)?;
    design.pointer(&pointer).and_then(|v| v.as_f64()).ok_or_else(|| no_number(path, &pointer))
}

fn design_value(rocket: &Rocket) -> Result<serde_json::Value> {
    serde_json::to_value(rocket.design())
        .map_err(|e| HprError::Model(format!("a rocket's design would not serialize: {e}")))
}

fn no_number(path: &str, pointer: &str) -> HprError {
    HprError::invalid(format!("the design has no number at `{path}` ({pointer})"))
}

/// `rocket` with the design's number at `path` set to `value`.
fn with_parameter(rocket: &Rocket, path: &str, value: f64) -> Result<Rocket> {
    let mut design = design_value(rocket)?;
    let pointer = pointer(rocket, path)?;
    let number = design.pointer_mut(&pointer).filter(|v| v.is_number()).ok_or_else(|| no_number(path, &pointer))?;
    *number = serde_json::json!(value);
    let design = serde_json::from_value(design)
        .map_err(|e| HprError::invalid(format!("the design with `{path}` = {value} would not read back: {e}")))?;
    Rocket::from_design(design)
}

/// A parameter's path as a JSON pointer into the design.
fn pointer(rocket: &Rocket, path: &str) -> Result<String> {
    Ok(if path.starts_with('/') {
        path.to_string()
    } else {
        let (part, fields) = path.split_once('/').unwrap_or((path, ""));
        let index = rocket.components().iter().position(|c| c.name == part).ok_or_else(|| {
            let names: Vec<&str> = rocket.components().iter().map(|c| c.name.as_str()).collect();
            HprError::invalid(format!(
                "a parameter's path starts with a part's name ({}), got `{part}`",
                names.join(", ")
            ))
        })?;
        format!("/components/{index}/kind/{fields}")
    })
}
