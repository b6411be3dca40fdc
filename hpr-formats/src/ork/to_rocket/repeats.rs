//! How many parts a design's repeats make: a lug, button or ring of N instances is N parts of
//! the rocket hpr builds, and a set of N pods (or boosters) repeats everything it holds N times,
//! so counts nested in pods multiply (1000 pods of 1000 lugs each would be a million parts).
//! The design is refused before any part is built when the product passes [`MAX_PARTS`].

use hpr_api::{HprError, Result};

use super::where_;
use crate::ork::document::{ComponentKind as K, OrkComponent};

/// The most parts a design's repeats may make: above every design of the `.ork` corpus hpr is
/// checked against (all of them read under it), and far below the million parts that took
/// seconds and hundreds of megabytes to build.
pub const MAX_PARTS: u64 = 20_000;

/// The parts `component` makes, with everything it holds, each repeat counted (saturating).
fn parts(component: &OrkComponent) -> u64 {
    let repeats = match component.kind {
        K::LaunchLug
        | K::RailButton
        | K::CenteringRing
        | K::Bulkhead
        | K::EngineBlock
        | K::TubeCoupler
        | K::PodSet
        | K::ParallelStage => u64::from(component.instance_count.max(1)),
        _ => 1,
    };
    let held = component.children.iter().map(parts).fold(0_u64, u64::saturating_add);
    repeats.saturating_mul(held.saturating_add(1))
}

/// Refuses `stages` when their repeats make more than [`MAX_PARTS`] parts, naming the repeat
/// that makes the most.
pub(super) fn check(stages: &[OrkComponent]) -> Result<()> {
    let total = stages.iter().map(parts).fold(0_u64, u64::saturating_add);
    if total <= MAX_PARTS {
        return Ok(());
    }
    let mut worst: Option<(&OrkComponent, u64)> = None;
    let mut stack: Vec<&OrkComponent> = stages.iter().collect();
    while let Some(component) = stack.pop() {
        let made = parts(component);
        if component.instance_count > 1 && worst.is_none_or(|(_, most)| made > most) {
            worst = Some((component, made));
        }
        stack.extend(&component.children);
    }
    let culprit = worst.map_or_else(String::new, |(component, made)| {
        format!("; {} repeats {} times, making {made}", where_(component), component.instance_count)
    });
    Err(HprError::invalid(format!(
        "expected a design of at most {MAX_PARTS} parts counting each instance and what pods repeat, found {}{culprit}",
        if total == u64::MAX { "over 1.8e19".to_owned() } else { total.to_string() }
    )))
}
