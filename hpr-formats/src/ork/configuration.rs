//! Choosing a flight configuration and reading what it means: which stages are on, which
//! motors light at launch, which stages would separate (OpenRocket reference §1, §4.3).

use hpr_api::{HprError, Result};

use super::document::{ComponentKind, FlightConfiguration, IgnitionEvent, OrkComponent, OrkDocument};

/// A stage with its number in OpenRocket's pre-order walk of `<stage>` and `<parallelstage>`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct NumberedStage<'a> {
    pub number: u32,
    pub stage: &'a OrkComponent,
    pub active: bool,
}

/// OpenRocket numbers stages top first, walking `<stage>` and `<parallelstage>` in pre-order.
pub(crate) fn numbered_stages<'a>(
    document: &'a OrkDocument,
    configuration: Option<&FlightConfiguration>,
) -> Vec<NumberedStage<'a>> {
    fn walk<'a>(component: &'a OrkComponent, out: &mut Vec<&'a OrkComponent>) {
        if matches!(component.kind, ComponentKind::Stage | ComponentKind::ParallelStage) {
            out.push(component);
        }
        for child in &component.children {
            walk(child, out);
        }
    }
    let mut stages = Vec::new();
    for stage in &document.rocket.stages {
        walk(stage, &mut stages);
    }
    stages
        .into_iter()
        .enumerate()
        .map(|(index, stage)| {
            let number = u32::try_from(index).unwrap_or(u32::MAX);
            // Files before 1.8 list no stage activity: every stage is on.
            let active = configuration
                .and_then(|c| c.stage_active.iter().find(|(n, _)| *n == number).map(|(_, active)| *active))
                .unwrap_or(true);
            NumberedStage { number, stage, active }
        })
        .collect()
}

/// A configuration's name as people read it: its own name, else its motors, OpenRocket style.
pub fn configuration_label(document: &OrkDocument, configuration: &FlightConfiguration) -> String {
    let motors: Vec<String> = document
        .components()
        .iter()
        .filter_map(|component| component.motor_mount.as_ref()?.motor(&configuration.id))
        .map(|motor| match motor.delay_s {
            Some(delay) => format!("{}-{}", motor.designation, trim_number(delay)),
            None => format!("{}-P", motor.designation),
        })
        .collect();
    let motors = format!("[{}]", motors.join("; "));
    match &configuration.name {
        Some(name) => name.replace("{motors}", &motors),
        None => motors,
    }
}

fn trim_number(value: f64) -> String {
    if value.fract() == 0.0 && value.abs() < 1e9 {
        format!("{value:.0}")
    } else {
        format!("{value}")
    }
}

/// The configuration to fly: the one named (by id, name, label or 1-based number), else the
/// file's default, else its only one. `None` when the file has no configurations.
pub fn choose_configuration<'a>(
    document: &'a OrkDocument,
    wanted: Option<&str>,
) -> Result<Option<&'a FlightConfiguration>> {
    let all = &document.rocket.configurations;
    let listing = || {
        all.iter()
            .enumerate()
            .map(|(i, c)| format!("{} `{}` ({})", i + 1, configuration_label(document, c), c.id))
            .collect::<Vec<_>>()
            .join(", ")
    };
    match wanted.map(str::trim) {
        Some(wanted) => {
            let lower = wanted.to_lowercase();
            let found = all
                .iter()
                .find(|c| c.id == wanted)
                .or_else(|| {
                    all.iter().find(|c| c.name.as_deref().map(str::to_lowercase).as_deref() == Some(lower.as_str()))
                })
                .or_else(|| all.iter().find(|c| configuration_label(document, c).to_lowercase() == lower))
                .or_else(|| wanted.parse::<usize>().ok().filter(|n| *n >= 1).and_then(|n| all.get(n - 1)));
            match found {
                Some(configuration) => Ok(Some(configuration)),
                None if all.is_empty() => Err(HprError::NotFound(format!(
                    "{}: expected a flight configuration named `{wanted}`, found a file with no configurations",
                    document.file_name
                ))),
                None => Err(HprError::NotFound(format!(
                    "{}: expected a flight configuration named `{wanted}` (an id, a name or a number), found only {}",
                    document.file_name,
                    listing()
                ))),
            }
        }
        None => {
            if let Some(default) = all.iter().find(|c| c.is_default) {
                Ok(Some(default))
            } else if all.len() <= 1 {
                Ok(all.first())
            } else {
                Err(HprError::invalid(format!(
                    "{}: expected a configuration to be named (the file has {} and no default), found none named; choose one of {}",
                    document.file_name,
                    all.len(),
                    listing()
                )))
            }
        }
    }
}

/// How a motor's ignition in a configuration reads for hpr.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum IgnitionVerdict {
    /// Lit at launch.
    AtLaunch,
    /// Never lit in this configuration.
    Never,
    /// Lit later: the event and delay, for the message.
    Later(String),
}

/// OpenRocket's rule: `automatic` means launch for the bottom-most active axial stage and for
/// boosters, the ejection charge of the stage below otherwise; a delay makes it an air start.
pub(crate) fn ignition_verdict(event: &IgnitionEvent, delay_s: f64, launches_with_automatic: bool) -> IgnitionVerdict {
    let name = match event {
        IgnitionEvent::Launch => "launch",
        IgnitionEvent::Automatic => "automatic",
        IgnitionEvent::EjectionCharge => "the ejection charge of the stage below",
        IgnitionEvent::Burnout => "the burnout of the stage below",
        IgnitionEvent::Never => return IgnitionVerdict::Never,
        IgnitionEvent::Other(other) => other.as_str(),
    };
    let at_launch = matches!(event, IgnitionEvent::Launch)
        || (matches!(event, IgnitionEvent::Automatic) && launches_with_automatic);
    if at_launch && delay_s == 0.0 {
        IgnitionVerdict::AtLaunch
    } else if at_launch {
        IgnitionVerdict::Later(format!("launch plus {delay_s} s (an air start)"))
    } else {
        let event =
            if matches!(event, IgnitionEvent::Automatic) { "the ejection charge of the stage below" } else { name };
        if delay_s == 0.0 {
            IgnitionVerdict::Later(event.to_string())
        } else {
            IgnitionVerdict::Later(format!("{event} plus {delay_s} s"))
        }
    }
}

/// The motor mounts of one stage, leaving out those inside a nested parallel stage (which has a
/// number of its own).
fn stage_mounts<'a>(stage: &'a OrkComponent, out: &mut Vec<&'a OrkComponent>) {
    for child in &stage.children {
        if child.kind == ComponentKind::ParallelStage {
            continue;
        }
        if child.motor_mount.is_some() {
            out.push(child);
        }
        stage_mounts(child, out);
    }
}

/// True when the configuration flies at least one motor and every motor it flies lights at
/// launch, by OpenRocket's rule (OpenRocket reference §1).
pub fn all_motors_lit_at_launch(document: &OrkDocument, configuration: &FlightConfiguration) -> bool {
    let stages = numbered_stages(document, Some(configuration));
    let bottom = stages.iter().filter(|s| s.active && s.stage.kind == ComponentKind::Stage).map(|s| s.number).max();
    let mut flown = 0;
    for stage in stages.iter().filter(|s| s.active) {
        let mut mounts = Vec::new();
        stage_mounts(stage.stage, &mut mounts);
        let launches = stage.stage.kind == ComponentKind::ParallelStage || Some(stage.number) == bottom;
        for mount_component in mounts {
            let Some(mount) = &mount_component.motor_mount else { continue };
            if mount.motor(&configuration.id).is_none() {
                continue;
            }
            let ignition = mount.ignition_for(&configuration.id);
            match ignition_verdict(&ignition.event, ignition.delay_s, launches) {
                IgnitionVerdict::AtLaunch => flown += 1,
                IgnitionVerdict::Never => {}
                IgnitionVerdict::Later(_) => return false,
            }
        }
    }
    flown > 0
}
