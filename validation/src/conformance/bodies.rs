//! Each body of a staged flight against the branch OpenRocket stored for it
//! (`<databranch name="Sustainer">`, `"Booster"`, ...): apogee, top speed, time to apogee,
//! flight time and ground-hit speed, OpenRocket's read from the branch's rows.

use hpr_engine::flight::Flight;
use hpr_formats::ork::{DataBranch, FlightData};

/// One body's numbers, from one code.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BodyValues {
    /// Highest altitude above the pad, m.
    pub apogee_m: Option<f64>,
    /// Top speed, m/s.
    pub max_speed_m_s: Option<f64>,
    /// Time to apogee, s.
    pub apogee_time_s: Option<f64>,
    /// Launch to ground hit, s.
    pub flight_time_s: Option<f64>,
    /// Speed at the ground hit, m/s.
    pub ground_hit_speed_m_s: Option<f64>,
}

/// hpr's body against OpenRocket's branch of the same name.
#[derive(Debug, Clone)]
pub struct BodyComparison {
    /// The body's (the stage's) name.
    pub name: String,
    /// hpr's.
    pub hpr: BodyValues,
    /// OpenRocket's, when it stored a branch for the body.
    pub openrocket: Option<BodyValues>,
}

/// A branch's numbers from its rows: the highest altitude and its time, the top speed, the
/// last row's time and speed.
fn branch_values(branch: &DataBranch) -> Option<BodyValues> {
    let time = branch.stored_column("Time")?;
    let altitude = branch.stored_column("Altitude")?;
    let speed = branch.stored_column("Total velocity")?;
    let finite = |row: &Vec<f64>, i: usize| row.get(i).copied().filter(|v| v.is_finite());
    let top = branch
        .rows
        .iter()
        .filter_map(|row| Some((finite(row, time)?, finite(row, altitude)?)))
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    let max_speed = branch.rows.iter().filter_map(|row| finite(row, speed)).reduce(f64::max);
    let last = branch.rows.iter().rev().find(|row| finite(row, time).is_some())?;
    Some(BodyValues {
        apogee_m: Some(top.1),
        max_speed_m_s: max_speed,
        apogee_time_s: Some(top.0),
        flight_time_s: finite(last, time),
        ground_hit_speed_m_s: finite(last, speed),
    })
}

/// Every body of a staged `flight` against OpenRocket's branches; the n-th body of a name, by
/// stage from the top as OpenRocket orders its branches, meets the n-th branch of that name (two
/// stages may share one). Empty for a flight of one body.
pub fn compare_bodies(flight: &Flight, data: &FlightData) -> Vec<BodyComparison> {
    let mut used = vec![false; data.branches.len()];
    let mut bodies: Vec<_> = flight.bodies().iter().collect();
    bodies.sort_by_key(|body| body.stage);
    bodies
        .into_iter()
        .map(|body| {
            let found = data
                .branches
                .iter()
                .enumerate()
                .find(|(i, branch)| !used[*i] && branch.name.trim().eq_ignore_ascii_case(body.name.trim()));
            let openrocket = found.and_then(|(i, branch)| {
                used[i] = true;
                branch_values(branch)
            });
            let s = &body.summary;
            BodyComparison {
                name: body.name.clone(),
                hpr: BodyValues {
                    apogee_m: Some(s.apogee_m),
                    max_speed_m_s: Some(s.max_speed_m_s),
                    apogee_time_s: Some(s.apogee_time_s),
                    flight_time_s: Some(s.flight_time_s),
                    ground_hit_speed_m_s: Some(s.landing.ground_hit_speed_m_s),
                },
                openrocket,
            }
        })
        .collect()
}
