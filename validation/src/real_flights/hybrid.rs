//! A notebook's RocketPy `HybridMotor` as hpr's own hybrid motor (`hpr_models::motor::HybridMotor`):
//! the thrust curve, the dry mass with its centre and inertia, the oxidizer tank drained at the
//! notebook's flow and the fuel grains, each where the notebook puts it, so the motor's centre
//! of mass moves as the tank drains.

use std::sync::Arc;

use hpr_api::Result;
use hpr_engine::motor::Motor;
use hpr_models::motor::{GrainSpec, HybridMotor, HybridSpec, TankSpec};
use serde_json::Value;

fn number(value: &Value, key: &str) -> f64 {
    value[key].as_f64().unwrap_or(0.0)
}

/// The motor from the notebook's `definition` (its class `HybridMotor`) and the thrust
/// `points` already read and cut as RocketPy flies them; `from_nozzle` turns a position in the
/// motor's coordinates into metres forward of its nozzle.
pub fn hybrid_motor(
    definition: &Value,
    points: Vec<[f64; 2]>,
    from_nozzle: impl Fn(f64) -> f64,
    identity: [String; 3],
    diameter_m: f64,
    nozzle_exit_diameter_m: Option<f64>,
) -> Result<Motor> {
    let [manufacturer, designation, source] = identity;
    let tank = &definition["tank"];
    let liquid_kg = number(tank, "initial_liquid_mass");
    let flux_s = number(tank, "flux_time");
    let tank = TankSpec {
        name: "oxidizer".into(),
        centre_m: from_nozzle(number(tank, "position")),
        radius_m: number(tank, "radius"),
        height_m: number(tank, "height"),
        liquid_density_kg_m3: number(tank, "liquid_density"),
        liquid_mass_kg: liquid_kg,
        // The notebook's tank gives its load out at a steady flow over its flux time.
        mass_flow_points: vec![[0.0, liquid_kg / flux_s], [flux_s, liquid_kg / flux_s]],
    };
    let count = number(definition, "grain_number").max(1.0) as usize;
    let height_m = number(definition, "grain_initial_height");
    let pitch_m = height_m + number(definition, "grain_separation");
    let centre_m = from_nozzle(number(definition, "grains_center_of_mass_position"));
    let grains: Vec<GrainSpec> = (0..count)
        .map(|i| GrainSpec {
            centre_m: centre_m + (i as f64 - 0.5 * (count as f64 - 1.0)) * pitch_m,
            outer_radius_m: number(definition, "grain_outer_radius"),
            inner_radius_m: number(definition, "grain_initial_inner_radius"),
            height_m,
            density_kg_m3: number(definition, "grain_density"),
        })
        .collect();
    // RocketPy's dry inertia is (I11, I22, I33) about the dry mass's centre, I33 the axial.
    let inertia = |i: usize| definition["dry_inertia"][i].as_f64().unwrap_or(0.0);
    let dry_cg_m = from_nozzle(number(definition, "center_of_dry_mass_position"));
    // The motor reaches from its nozzle to its farthest part forward.
    let length_m = grains
        .iter()
        .map(|g| g.centre_m + 0.5 * g.height_m)
        .chain([tank.centre_m + 0.5 * tank.height_m, dry_cg_m])
        .fold(0.0, f64::max);
    let model = HybridMotor::new(HybridSpec {
        manufacturer,
        designation,
        diameter_m,
        length_m,
        delays_s: Vec::new(),
        points,
        dry_mass_kg: number(definition, "dry_mass"),
        dry_cg_m,
        dry_inertia_axial_kg_m2: inertia(2),
        dry_inertia_transverse_kg_m2: inertia(0),
        tanks: vec![tank],
        grains,
        source: Some(source),
        nozzle_exit_diameter_m,
    })?;
    Motor::new(Arc::new(model), None)
}
