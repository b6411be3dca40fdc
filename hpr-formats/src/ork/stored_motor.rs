//! A motor hpr's catalogue lacks, rebuilt from what the design file itself stores.
//!
//! An `.ork` names its motor only by manufacturer, designation, digest and size (OpenRocket
//! reference §3.1): a team's own motor, or a commercial one without a public curve, has no thrust curve
//! hpr could look up. But a stored simulation of the configuration keeps OpenRocket's time
//! series (OpenRocket reference §4.4, `<databranch>`): its `Thrust` column is the motors' thrust as
//! OpenRocket interpolated it from the curve it flew, at its own time steps, and its mass
//! columns say how heavy the motors were. That is input the file carries, so the motor is
//! rebuilt from it:
//!
//! - the thrust curve: the `(Time, Thrust)` rows from ignition to the `burnout` event, rows of
//!   no thrust, repeated times and unreadable values dropped, closed by a point of zero thrust
//!   at burnout (the motor then gets the `(0 s, 0 N)` point in front that a curve not starting
//!   at 0 s implies, `ThrustCurveSpec`);
//! - the masses, from the first column the file has of: `Motor mass` (OpenRocket 23.09 and
//!   later: the loaded mass at the first row, the case's at burnout); `Propellant mass` (older
//!   files: the propellant what that column loses from the first row to burnout, the case the
//!   stored `Mass` at the first row less the propellant and less hpr's own rocket without
//!   motors); `Mass` alone (the propellant is what the rocket loses over the burn, the case as
//!   before);
//! - the diameter and length from the file's `<motor>` element (a motor wider than its mount's
//!   bore, which OpenRocket flies without a check, flies at the bore).
//!
//! Validity: the curve is OpenRocket's interpolation of the real one, sampled at its steps
//! (about 0.01 s in the burn) and rounded to about 4 significant figures (OpenRocket reference §4.4),
//! so a short spike between two steps is cut down and the impulse is that of the samples; the
//! masses are OpenRocket's. Where several motors fly, the stored columns are their sum: the
//! catalogue's motors among them are taken off (`stored_sum`), and the rest is split evenly, so
//! only the same missing motor in every mount (a cluster, or several mounts of one motor) can be
//! recovered.

use std::sync::Arc;

use hpr_api::{HprError, Result};
use hpr_engine::motor::Motor;
use hpr_engine::rocket::{ComponentKind, Design, Rocket};
use hpr_models::motor::{ThrustCurveMotor, ThrustCurveSpec};

use super::document::{DataBranch, OrkComponent, OrkDocument, OrkMotor, OrkSimulation};
pub(crate) use super::stored_sum::CatalogueShare;
use super::stored_sum::Shares;

/// What a refusal of a motor missing from the catalogue starts with (the conformance report
/// counts these).
pub const MISSING_MOTOR: &str = "expected every motor in hpr's catalogue";

/// The motor of the mounts `unresolved` (design index, the file's mount, its motor) rebuilt from
/// a stored simulation of `configuration_id`, for `design` as built so far (its motors are the
/// catalogue's; its mounts say how many motors each holds). See [`motor_from_stored_simulation`].
pub(crate) fn for_design(
    design: &Design,
    document: &OrkDocument,
    configuration_id: Option<&str>,
    unresolved: &[(usize, &OrkComponent, &OrkMotor)],
    others: &Others<'_>,
) -> Result<Option<StoredThrustMotor>> {
    let Some(configuration_id) = configuration_id else { return Ok(None) };
    let missing: Vec<MissingMotor<'_>> = unresolved
        .iter()
        .map(|(index, _, ork_motor)| {
            let count = match design.components.get(*index).map(|component| &component.kind) {
                Some(ComponentKind::InnerTube(tube)) => tube.motor_mount.as_ref().map_or(1, |m| m.cluster_count),
                _ => 1,
            };
            MissingMotor { ork_motor, count }
        })
        .collect();
    let narrowest_bore_m = unresolved
        .iter()
        .filter_map(|(index, _, _)| match design.components.get(*index).map(|component| &component.kind) {
            Some(ComponentKind::InnerTube(tube)) => Some(2.0 * tube.inner_radius_m),
            _ => None,
        })
        .reduce(f64::min);
    // hpr's rocket without motors: the design as built, before its motors go in.
    let structure_mass_kg = || Rocket::from_design(design.clone()).map(|rocket| rocket.structure_mass().mass_kg);
    motor_from_stored_simulation(document, configuration_id, &missing, others, narrowest_bore_m, &structure_mass_kg)
}

/// The catalogue's motors flying beside the missing one, for splitting a stored sum
/// ([`super::stored_sum`]).
pub(crate) struct Others<'a> {
    /// The catalogue's motors of the configuration.
    pub catalogue: &'a [CatalogueShare],
    /// The missing motor's ignition after launch if it lights at launch (`None`: later).
    pub missing_launch_ignition_s: Option<f64>,
    /// The stack's stages.
    pub stages: usize,
    /// Why the sum cannot be split whatever the file stores (motors beside the stack, the
    /// missing motor lit at different events), if it cannot.
    pub unsplittable: Option<String>,
}

/// The fall to zero thrust given to a stored curve that is cut off at burnout, s.
const CUT_OFF_FALL_S: f64 = 1e-3;

/// The case given to a motor whose stored mass falls to zero at burnout (a motor file with no
/// case mass, which OpenRocket flies as such; hpr's motor needs a case), kg.
const NO_CASE_KG: f64 = 1e-6;

/// A motor the catalogue lacks in one mount: the file's motor and how many fly there.
#[derive(Debug, Clone, Copy)]
pub(crate) struct MissingMotor<'a> {
    pub ork_motor: &'a OrkMotor,
    pub count: u32,
}

/// A motor rebuilt from a stored simulation: one motor (each mount flies it with its own
/// delay) and the note that says where it came from.
#[derive(Debug, Clone)]
pub(crate) struct StoredThrustMotor {
    pub motor: Motor,
    pub note: String,
    /// The motor as people read it (`Quest C12`).
    pub name: String,
}

/// A stored motor's masses, kg, for all the motors that fly together.
struct StoredMasses {
    propellant_kg: f64,
    case_kg: f64,
    how: String,
}

fn display_name(motor: &OrkMotor) -> String {
    format!("{} {}", motor.manufacturer.trim(), motor.designation.trim())
}

/// The first stored simulation of the configuration whose first branch has `Time` and `Thrust`
/// columns and some rows: an up-to-date whole run before an up-to-date one that stopped on an
/// error, and either before any other.
fn simulation_with_thrust<'d>(
    document: &'d OrkDocument,
    configuration_id: &str,
) -> Option<(&'d OrkSimulation, &'d DataBranch)> {
    let is_default = document.configuration(configuration_id).is_some_and(|configuration| configuration.is_default);
    let flies_this = |simulation: &&OrkSimulation| match simulation.conditions.configuration_id.as_deref() {
        Some(id) => id == configuration_id,
        None => is_default,
    };
    let with_thrust = |simulation: &'d OrkSimulation| {
        let branch = simulation.flight_data.as_ref()?.branches.first()?;
        let usable =
            branch.stored_column(TIME).is_some() && branch.stored_column(THRUST).is_some() && branch.rows.len() >= 2;
        usable.then_some((simulation, branch))
    };
    // A run OpenRocket stopped on an error (an `exception` event) still recorded the burn, but a
    // whole run is taken first.
    let whole = |simulation: &&OrkSimulation| {
        simulation
            .flight_data
            .as_ref()
            .and_then(|data| data.branches.first())
            .is_none_or(|branch| !branch.events.iter().any(|(_, kind)| kind == "exception"))
    };
    let candidates = || document.simulations.iter().filter(flies_this);
    let up_to_date = |simulation: &&OrkSimulation| simulation.status == "uptodate";
    candidates()
        .filter(up_to_date)
        .filter(whole)
        .find_map(with_thrust)
        .or_else(|| candidates().filter(up_to_date).find_map(with_thrust))
        .or_else(|| candidates().find_map(with_thrust))
}

/// The stored columns read, by their English names (`DataBranch::stored_column` finds them in
/// the other languages hpr knows).
const TIME: &str = "Time";
const THRUST: &str = "Thrust";
const MASS: &str = "Mass";
const MOTOR_MASS: &str = "Motor mass";
const PROPELLANT_MASS: &str = "Propellant mass";

/// The missing motors by name, each once, in the order met.
fn distinct_names(missing: &[MissingMotor<'_>]) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for name in missing.iter().map(|m| display_name(m.ork_motor)) {
        if !names.contains(&name) {
            names.push(name);
        }
    }
    names
}

/// A stored simulation of the configuration with a time series but no thrust column hpr reads
/// (its columns in a language hpr does not know), by name.
fn unreadable_thrust<'d>(document: &'d OrkDocument, configuration_id: &str) -> Option<&'d str> {
    document
        .simulations
        .iter()
        .filter(|simulation| simulation.conditions.configuration_id.as_deref() == Some(configuration_id))
        .find(|simulation| {
            let branch = simulation.flight_data.as_ref().and_then(|data| data.branches.first());
            branch.is_some_and(|b| b.rows.len() >= 2 && b.stored_column(THRUST).is_none())
        })
        .map(|simulation| simulation.name.as_str())
}

fn value(branch: &DataBranch, row: usize, column: usize) -> Option<f64> {
    branch.rows.get(row).and_then(|values| values.get(column)).copied().filter(|v| v.is_finite())
}

/// The thrust curve of all the motors together, and the row at (or just after) burnout.
fn stored_thrust_curve(branch: &DataBranch, simulation: &str) -> Result<(Vec<[f64; 2]>, usize)> {
    let (Some(time), Some(thrust)) = (branch.stored_column(TIME), branch.stored_column(THRUST)) else {
        return Err(HprError::invalid(format!("stored simulation `{simulation}`: expected Time and Thrust columns")));
    };
    // The burnout event ends the curve; without one, the last row of thrust does.
    let burnout_event_s = branch
        .events
        .iter()
        .find(|(time_s, kind)| kind == "burnout" && time_s.is_finite() && *time_s > 0.0)
        .map(|(time_s, _)| *time_s);
    let last_thrust_s = (0..branch.rows.len())
        .filter(|&row| value(branch, row, thrust).is_some_and(|t| t > 0.0))
        .filter_map(|row| value(branch, row, time))
        .fold(f64::NAN, f64::max);
    let burnout_s = burnout_event_s.unwrap_or(last_thrust_s);
    if !burnout_s.is_finite() {
        return Err(HprError::invalid(format!(
            "stored simulation `{simulation}`: expected rows of thrust above zero, found none"
        )));
    }
    let mut points: Vec<[f64; 2]> = Vec::new();
    for row in 0..branch.rows.len() {
        let Some(t) = value(branch, row, time) else { continue };
        if t > burnout_s + 1e-9 {
            break;
        }
        let Some(f) = value(branch, row, thrust) else { continue };
        // A repeated time (OpenRocket writes one row per event at the same instant) keeps the
        // first; rows of no thrust are left to the zeros at either end.
        if t < 0.0 || f <= 0.0 || points.last().is_some_and(|p| t <= p[0]) {
            continue;
        }
        points.push([t, f]);
    }
    let Some(&[last_s, _]) = points.last() else {
        return Err(HprError::invalid(format!(
            "stored simulation `{simulation}`: expected rows of thrust above zero before burnout at {burnout_s} s, found none"
        )));
    };
    // The curve falls to zero at burnout. Where the burnout row itself still has thrust (a
    // curve cut off there), OpenRocket's thrust stops at burnout: a millisecond's fall stands
    // for that drop.
    let end_s = if burnout_s > last_s + 1e-9 { burnout_s } else { last_s + CUT_OFF_FALL_S };
    points.push([end_s, 0.0]);
    if points.len() < 3 {
        return Err(HprError::invalid(format!(
            "stored simulation `{simulation}`: expected at least 2 rows of thrust above zero, found {}",
            points.len() - 1
        )));
    }
    let burnout_row = (0..branch.rows.len())
        .find(|&row| value(branch, row, time).is_some_and(|t| t >= end_s - 1e-9))
        .unwrap_or(branch.rows.len() - 1);
    Ok((points, burnout_row))
}

/// The motors' propellant and case masses from the stored columns (see the module).
fn stored_masses(
    branch: &DataBranch,
    burnout_row: usize,
    simulation: &str,
    structure_mass_kg: &dyn Fn() -> Result<f64>,
) -> Result<StoredMasses> {
    let first = |index: usize| (0..branch.rows.len()).find_map(|row| value(branch, row, index));
    if let Some(motor_mass) = branch.stored_column(MOTOR_MASS) {
        if let (Some(loaded_kg), Some(case_kg)) = (first(motor_mass), value(branch, burnout_row, motor_mass)) {
            return Ok(StoredMasses {
                propellant_kg: loaded_kg - case_kg,
                case_kg,
                how: "its `Motor mass` column at launch and at burnout".into(),
            });
        }
    }
    let Some(mass) = branch.stored_column(MASS) else {
        return Err(HprError::invalid(format!(
            "stored simulation `{simulation}`: expected a Motor mass, Propellant mass or Mass column to weigh the motor, found none"
        )));
    };
    let (Some(launch_kg), Some(burnout_kg)) = (first(mass), value(branch, burnout_row, mass)) else {
        return Err(HprError::invalid(format!(
            "stored simulation `{simulation}`: expected the stored mass at launch and at burnout, found none"
        )));
    };
    // The propellant burnt: what the propellant column loses over the burn, else what the whole
    // rocket loses. The loss is right whether the column holds the propellant (older files) or
    // the whole motor: OpenRocket 24.12's Portuguese names its motor mass column "Massa do
    // propelente" (it is where English files of the same format have `Motor mass`).
    let propellant = branch
        .stored_column(PROPELLANT_MASS)
        .and_then(|index| Some(first(index)? - value(branch, burnout_row, index).unwrap_or(0.0)));
    let (propellant_kg, how) = match propellant {
        Some(propellant_kg) => (propellant_kg, "what its `Propellant mass` column loses over the burn"),
        None => (launch_kg - burnout_kg, "the `Mass` it loses over the burn"),
    };
    let structure_kg = structure_mass_kg()?;
    let case_kg = launch_kg - propellant_kg - structure_kg;
    if case_kg.is_nan() || case_kg <= 0.0 {
        return Err(HprError::invalid(format!(
            "stored simulation `{simulation}`: expected the motor's case to weigh something, found {case_kg:.4} kg \
             (the stored {launch_kg} kg at launch less {propellant_kg} kg of propellant and hpr's {structure_kg:.4} kg \
             of rocket without motors)"
        )));
    }
    Ok(StoredMasses {
        propellant_kg,
        case_kg,
        how: format!(
            "{how}, the case the stored mass at launch less the propellant and hpr's rocket without motors ({structure_kg:.4} kg)"
        ),
    })
}

/// The missing motor's curve and masses where the stored columns sum it with the catalogue's
/// motors in `shares` ([`super::stored_sum`]).
fn split_sum(
    branch: &DataBranch,
    shares: &Shares,
    simulation: &str,
    catalogue_motors: usize,
) -> Result<(Vec<[f64; 2]>, StoredMasses)> {
    let (Some(time), Some(thrust)) = (branch.stored_column(TIME), branch.stored_column(THRUST)) else {
        return Err(HprError::invalid(format!("stored simulation `{simulation}`: expected Time and Thrust columns")));
    };
    let points = shares.curve(branch, time, thrust);
    if points.len() < 3 {
        return Err(HprError::invalid(format!(
            "stored simulation `{simulation}`: expected at least 2 rows of thrust above the catalogue motors' between {} and {} s, found {}",
            shares.missing_ignition_s,
            shares.missing_burnout_s,
            points.len() - 1
        )));
    }
    let masses = branch
        .stored_column(MOTOR_MASS)
        .and_then(|motor_mass| shares.masses(branch, time, motor_mass, &points))
        .ok_or_else(|| {
            HprError::invalid(format!(
                "stored simulation `{simulation}`: expected a `Motor mass` column to take the catalogue motors' masses from, found none"
            ))
        })?;
    let how = format!(
        "its `Motor mass` column less the {catalogue_motors} catalogue motors' (the thrust less theirs too, its burn from {:.3} to {:.3} s after launch)",
        shares.missing_ignition_s, shares.missing_burnout_s
    );
    Ok((points, StoredMasses { propellant_kg: masses.0, case_kg: masses.1, how }))
}

/// The motor of `missing` rebuilt from a stored simulation of configuration `configuration_id`.
///
/// `Ok(None)` when the file stores no simulation of the configuration with a thrust column (the
/// caller refuses the motor by name). Motors of the catalogue in the same configuration are
/// taken off the stored sum where [`super::stored_sum`] can tell them apart. Refused: different
/// missing motors, since the stored thrust is their sum, and a sum that cannot be split; rows that
/// give no curve; a propellant mass not above zero, a case mass below zero (a case of nothing,
/// as some motor files have, is given [`NO_CASE_KG`]). A motor wider than `narrowest_bore_m`,
/// its mounts' narrowest bore, flies at that bore. `structure_mass_kg` is hpr's rocket without
/// motors, asked only when the file stores no motor mass.
pub(crate) fn motor_from_stored_simulation(
    document: &OrkDocument,
    configuration_id: &str,
    missing: &[MissingMotor<'_>],
    others: &Others<'_>,
    narrowest_bore_m: Option<f64>,
    structure_mass_kg: &dyn Fn() -> Result<f64>,
) -> Result<Option<StoredThrustMotor>> {
    let Some(first) = missing.first() else { return Ok(None) };
    let Some((simulation, branch)) = simulation_with_thrust(document, configuration_id) else {
        return match unreadable_thrust(document, configuration_id) {
            Some(name) => Err(HprError::NotFound(format!(
                "{MISSING_MOTOR}, found {} not there; stored simulation `{name}` of this configuration has no column hpr reads as its thrust (OpenRocket names the columns in its user's language; hpr reads English and Portuguese); fly another with --motor",
                distinct_names(missing).join(", ")
            ))),
            None => Ok(None),
        };
    };
    let names = distinct_names(missing);
    let listed = names.join(", ");
    let catalogue_motors = others.catalogue.len();
    let refuse = |why: String, detail: Option<String>| {
        let detail = detail.map_or(String::new(), |d| format!(" ({d})"));
        HprError::NotFound(format!(
            "{MISSING_MOTOR}, found {listed} not there; stored simulation `{}` holds the thrust of {why} summed, which hpr cannot split{detail}; fly another with --motor",
            simulation.name
        ))
    };
    if names.len() > 1 {
        return Err(refuse(format!("{} different motors", names.len()), None));
    }
    let with_catalogue = format!("it and {catalogue_motors} motors of the catalogue");
    if catalogue_motors > 0 {
        if let Some(why) = &others.unsplittable {
            return Err(refuse(with_catalogue, Some(why.clone())));
        }
    }
    let shares = if catalogue_motors == 0 {
        None
    } else {
        let shares = Shares::new(branch, others.catalogue, others.missing_launch_ignition_s, others.stages)
            .map_err(|why| refuse(with_catalogue.clone(), Some(why)))?;
        Some(shares)
    };
    let count: u32 = missing.iter().map(|m| m.count.max(1)).sum();
    let n = f64::from(count);
    let (all_points, mut masses) = match &shares {
        None => {
            let (all_points, burnout_row) = stored_thrust_curve(branch, &simulation.name)?;
            (all_points, stored_masses(branch, burnout_row, &simulation.name, structure_mass_kg)?)
        }
        Some(shares) => split_sum(branch, shares, &simulation.name, catalogue_motors)?,
    };
    let valid = |mass_kg: f64| mass_kg.is_finite() && mass_kg >= 0.0;
    if !(valid(masses.propellant_kg) && masses.propellant_kg > 0.0 && valid(masses.case_kg)) {
        return Err(HprError::invalid(format!(
            "stored simulation `{}`: expected the motor's propellant to weigh something and its case not less than nothing, found {} kg and {} kg",
            simulation.name, masses.propellant_kg, masses.case_kg
        )));
    }
    let mut remarks = Vec::new();
    if masses.case_kg < NO_CASE_KG * n {
        masses.case_kg = NO_CASE_KG * n;
        remarks.push(format!(
            "its stored mass falls to nothing at burnout (no case), so it is given a case of {} mg",
            NO_CASE_KG * 1e6
        ));
    }
    let motor = first.ork_motor;
    let size = |value: Option<f64>, what: &str| {
        value.filter(|v| v.is_finite() && *v > 0.0).ok_or_else(|| {
            HprError::invalid(format!(
                "motor {}: expected its {what} in the file's <motor> element, found {}",
                display_name(motor),
                value.map_or("none".to_string(), |v| format!("{v} m"))
            ))
        })
    };
    // OpenRocket flies a motor wider than its mount; hpr would widen the mount, which may then
    // not fit its body. The diameter enters only the motor's inertia and the area of its
    // exhaust, so a motor wider than the narrowest bore it sits in flies at that bore.
    let mut diameter_m = size(motor.diameter_m, "diameter")?;
    if let Some(bore_m) = narrowest_bore_m.filter(|bore| *bore > 0.0 && diameter_m > *bore) {
        remarks.push(format!(
            "its {diameter_m} m diameter is wider than its mount's {bore_m:.5} m bore, so it flies at the bore"
        ));
        diameter_m = bore_m;
    }
    let spec = ThrustCurveSpec {
        manufacturer: motor.manufacturer.trim().to_string(),
        designation: motor.designation.trim().to_string(),
        diameter_m,
        length_m: size(motor.length_m, "length")?,
        delays_s: motor.delay_s.into_iter().collect(),
        propellant_mass_kg: masses.propellant_kg / n,
        total_mass_kg: (masses.propellant_kg + masses.case_kg) / n,
        points: all_points.iter().map(|&[t, f]| [t, f / n]).collect(),
        source: Some(format!("{}, stored simulation `{}`", document.file_name, simulation.name)),
        nozzle_exit_diameter_m: None,
    };
    let rows = spec.points.len();
    let model = ThrustCurveMotor::new(spec).map_err(|error| {
        HprError::invalid(format!("stored simulation `{}`: the motor it gives is not valid: {error}", simulation.name))
    })?;
    let info = model.info().clone();
    let name = display_name(motor);
    let each = if count > 1 { format!(" each of {count}") } else { String::new() };
    let status = if simulation.status == "uptodate" {
        String::new()
    } else {
        format!(" (a simulation marked `{}`)", simulation.status)
    };
    let note = format!(
        "the motor {name} is not in hpr's catalogue: flown from the thrust stored simulation `{}`{status} recorded \
         ({rows} points to burnout at {:.3} s, {:.1} N·s{each}), with {:.4} kg of propellant and {:.4} kg loaded{each}, \
         from {}",
        simulation.name, info.burn_time_s, info.total_impulse_ns, info.propellant_mass_kg, info.total_mass_kg, masses.how
    );
    let note = if remarks.is_empty() { note } else { format!("{note}; {}", remarks.join("; ")) };
    let motor = Motor::new(Arc::new(model), motor.delay_s)?;
    Ok(Some(StoredThrustMotor { motor, note, name }))
}
