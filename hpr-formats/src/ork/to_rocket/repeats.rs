//! How many parts a design's repeats make: a set of N pods (or boosters) repeats everything it
//! holds N times, so counts nested in pods multiply (1000 pods of 1000 pods would be a million
//! parts). A launch lug or rail button of N instances is one part with a count; a ring's N
//! instances are counted as N, as a ring of no length or width is flown as a mass per instance.
//! The design is refused before any part is built when the product passes [`MAX_PARTS`].

use hpr_api::{HprError, Result};

use super::where_;
use crate::ork::document::{ComponentKind as K, OrkComponent};

/// The most parts a design's repeats may make: above every design of the `.ork` corpus hpr is
/// checked against (all of them read under it), and far below the million parts that took
/// seconds and hundreds of megabytes to build.
pub const MAX_PARTS: u64 = 20_000;

/// How many times `component` and what it holds are built.
fn repeats(component: &OrkComponent) -> u64 {
    match component.kind {
        K::CenteringRing | K::Bulkhead | K::EngineBlock | K::TubeCoupler | K::PodSet | K::ParallelStage => {
            u64::from(component.instance_count.max(1))
        }
        _ => 1,
    }
}

/// The parts `component` makes, with everything it holds, each repeat counted (saturating).
fn parts(component: &OrkComponent) -> u64 {
    let held = component.children.iter().map(parts).fold(0_u64, u64::saturating_add);
    repeats(component).saturating_mul(held.saturating_add(1))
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
        if repeats(component) > 1 && worst.is_none_or(|(_, most)| made > most) {
            worst = Some((component, made));
        }
        stack.extend(&component.children);
    }
    let culprit = worst.map_or_else(String::new, |(component, made)| {
        format!("; {} repeats {} times, making {made}", where_(component), component.instance_count)
    });
    Err(HprError::invalid(format!(
        "expected a design of at most {MAX_PARTS} parts counting what pods and rings repeat, found {}{culprit}",
        if total == u64::MAX { "over 1.8e19".to_owned() } else { total.to_string() }
    )))
}
