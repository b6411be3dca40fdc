//! A hybrid motor's tanks and grains given from Python as dictionaries, each key checked, for
//! `hpr.Motor.hybrid`.

use hpr_api::HprError;
use hpr_models::motor::{GrainSpec, TankSpec};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::IntoPyResult;

const TANK_KEYS: [&str; 7] =
    ["name", "centre_m", "radius_m", "height_m", "liquid_density_kg_m3", "liquid_mass_kg", "mass_flow_points"];
const GRAIN_KEYS: [&str; 5] = ["centre_m", "outer_radius_m", "inner_radius_m", "height_m", "density_kg_m3"];

/// Refuses a key the part does not take, naming what it takes.
fn known_keys(what: &str, part: &Bound<'_, PyDict>, keys: &[&str]) -> PyResult<()> {
    for key in part.keys() {
        let key: String = key.extract()?;
        if !keys.contains(&key.as_str()) {
            return Err(HprError::invalid(format!("{what} takes {}, got `{key}`", keys.join(", ")))).py();
        }
    }
    Ok(())
}

/// The value of `key`, which must be there.
fn required<'py, T: FromPyObject<'py>>(what: &str, part: &Bound<'py, PyDict>, key: &str) -> PyResult<T> {
    match part.get_item(key)? {
        Some(value) => value.extract(),
        None => Err(HprError::invalid(format!("{what} needs `{key}`, got none"))).py(),
    }
}

/// The tanks, each a dictionary of `TankSpec`'s fields (`name` optional; a steady flow may be
/// given as `mass_flow_kg_s` over `flow_time_s` in place of `mass_flow_points`).
pub fn tanks(tanks: Vec<Bound<'_, PyDict>>) -> PyResult<Vec<TankSpec>> {
    let mut keys: Vec<&str> = TANK_KEYS.to_vec();
    keys.extend(["mass_flow_kg_s", "flow_time_s"]);
    tanks
        .iter()
        .enumerate()
        .map(|(index, tank)| {
            let what = format!("tank {}", index + 1);
            known_keys(&what, tank, &keys)?;
            let points = match (tank.get_item("mass_flow_points")?, tank.get_item("mass_flow_kg_s")?) {
                (Some(points), None) => points.extract::<Vec<[f64; 2]>>()?,
                (None, Some(flow)) => {
                    let (flow, time): (f64, f64) = (flow.extract()?, required(&what, tank, "flow_time_s")?);
                    vec![[0.0, flow], [time, flow]]
                }
                _ => {
                    return Err(HprError::invalid(format!(
                        "{what} needs its flow as `mass_flow_points` or as `mass_flow_kg_s` with `flow_time_s`, one of them"
                    )))
                    .py()
                }
            };
            Ok(TankSpec {
                name: tank.get_item("name")?.map(|n| n.extract()).transpose()?.unwrap_or_else(|| what.clone()),
                centre_m: required(&what, tank, "centre_m")?,
                radius_m: required(&what, tank, "radius_m")?,
                height_m: required(&what, tank, "height_m")?,
                liquid_density_kg_m3: required(&what, tank, "liquid_density_kg_m3")?,
                liquid_mass_kg: required(&what, tank, "liquid_mass_kg")?,
                mass_flow_points: points,
            })
        })
        .collect()
}

/// The grains, each a dictionary of `GrainSpec`'s fields.
pub fn grains(grains: Vec<Bound<'_, PyDict>>) -> PyResult<Vec<GrainSpec>> {
    grains
        .iter()
        .enumerate()
        .map(|(index, grain)| {
            let what = format!("grain {}", index + 1);
            known_keys(&what, grain, &GRAIN_KEYS)?;
            Ok(GrainSpec {
                centre_m: required(&what, grain, "centre_m")?,
                outer_radius_m: required(&what, grain, "outer_radius_m")?,
                inner_radius_m: required(&what, grain, "inner_radius_m")?,
                height_m: required(&what, grain, "height_m")?,
                density_kg_m3: required(&what, grain, "density_kg_m3")?,
            })
        })
        .collect()
}
