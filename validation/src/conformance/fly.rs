//! Flying one stored simulation as OpenRocket set it up: its configuration, rail, rail angle
//! and direction, site and mean wind (no turbulence: hpr's winds here are steady).

use std::sync::Arc;

use hpr_api::{HprError, Result};
use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_formats::ork::{rocket_from_ork, OrkDocument, OrkFlightOptions, OrkSimulation};

/// The numbers compared, from one code.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Values {
    /// Mass at launch, kg.
    pub mass_kg: Option<f64>,
    /// Centre of mass at launch, m aft of the nose tip.
    pub cg_m: Option<f64>,
    /// Centre of pressure at launch, m aft of the nose tip.
    pub cp_m: Option<f64>,
    /// Static margin at launch, calibres.
    pub stability_cal: Option<f64>,
    /// Apogee above the pad, m.
    pub apogee_m: Option<f64>,
    /// Top speed, m/s.
    pub max_speed_m_s: Option<f64>,
    /// Time to apogee, s.
    pub apogee_time_s: Option<f64>,
    /// Speed at ground hit, m/s.
    pub ground_hit_speed_m_s: Option<f64>,
    /// Zero-lift drag coefficient at OpenRocket's top-speed row (its Mach number and thrust).
    pub cd_at_max_speed: Option<f64>,
}

/// hpr against OpenRocket for one simulation.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// OpenRocket's stored values.
    pub openrocket: Values,
    /// hpr's.
    pub hpr: Values,
    /// What hpr noted reading the design.
    pub notes: Vec<String>,
    /// The motors missing from hpr's catalogue that flew from the thrust and masses a stored
    /// simulation of the file recorded: such a flight's mass is OpenRocket's, not hpr's.
    pub stored_thrust_motors: Vec<String>,
    /// Each body of a staged flight against OpenRocket's branch for it (empty for one body).
    pub bodies: Vec<super::BodyComparison>,
}

impl Comparison {
    /// Every motor came from hpr's catalogue (none from a stored simulation's thrust).
    pub fn catalogue_motors_only(&self) -> bool {
        self.stored_thrust_motors.is_empty()
    }
}

/// The Mach number OpenRocket's first stored row uses for its CP: it evaluates the rocket at
/// rest with its "Mach 0.3 when stationary" default in the component analysis, but the stored
/// series computes at the flight's own speed, which is zero at launch. hpr's margin at Mach 0.3
/// differs from the low-speed one by well under 1% of the length for subsonic rockets.
const LAUNCH_MACH: f64 = 0.3;

/// The first value of a stored column whose value is finite (OpenRocket writes NaN for the CP
/// at zero speed).
fn first_finite(branch: &hpr_formats::ork::DataBranch, column: &str) -> Option<f64> {
    let index = branch.stored_column(column)?;
    branch.rows.iter().filter_map(|row| row.get(index).copied()).find(|value| value.is_finite())
}

/// Flies `simulation` of `document` and compares it with what OpenRocket stored.
pub fn fly_stored_simulation(document: &OrkDocument, simulation: &OrkSimulation) -> Result<Comparison> {
    let conditions = &simulation.conditions;
    let options =
        OrkFlightOptions { configuration: conditions.configuration_id.clone(), recovery: true, motor_override: None };
    let design = rocket_from_ork(document, &options)?;
    let rocket = &design.rocket;
    let data = simulation.flight_data.clone().unwrap_or_default();
    let branch = data.branches.first();
    // OpenRocket's drag coefficient where it was fastest, and the Mach number and thrust there.
    let top = branch.and_then(|b| {
        let speed = b.stored_column("Total velocity")?;
        let row = b
            .rows
            .iter()
            .filter(|row| row.get(speed).is_some_and(|v| v.is_finite()))
            .max_by(|a, c| a[speed].total_cmp(&c[speed]))?;
        let value = |name: &str| b.stored_column(name).and_then(|i| row.get(i).copied()).filter(|v| v.is_finite());
        Some((value("Drag coefficient"), value("Mach number")?, value("Thrust").unwrap_or(0.0) > 0.0))
    });
    let openrocket = Values {
        mass_kg: branch.and_then(|b| first_finite(b, "Mass")),
        cg_m: branch.and_then(|b| first_finite(b, "CG location")),
        cp_m: branch.and_then(|b| first_finite(b, "CP location")),
        stability_cal: branch.and_then(|b| first_finite(b, "Stability margin calibers")),
        apogee_m: data.max_altitude_m,
        max_speed_m_s: data.max_velocity_m_s,
        apogee_time_s: data.time_to_apogee_s,
        ground_hit_speed_m_s: data.ground_hit_velocity_m_s,
        cd_at_max_speed: top.and_then(|t| t.0),
    };
    let mass = rocket.mass_properties(0.0)?;
    let margin = rocket.margin(0.0, LAUNCH_MACH)?;

    let latitude = conditions.latitude_deg.unwrap_or(45.0);
    let longitude = conditions.longitude_deg.unwrap_or(0.0);
    let elevation = conditions.launch_altitude_m.unwrap_or(0.0);
    let wind_m_s = conditions.wind_speed_m_s.unwrap_or(0.0).max(0.0);
    let wind_from_deg = conditions.wind_from_rad.unwrap_or(0.0).to_degrees();
    let environment = Environment::new(latitude, longitude, elevation)?.with_constant_wind(wind_m_s, wind_from_deg)?;
    let rod_angle_deg = conditions.rod_angle_deg.unwrap_or(0.0);
    // OpenRocket tilts the rod into the wind when asked: towards where the wind comes from.
    let heading_deg = if conditions.launch_into_wind.unwrap_or(false) && rod_angle_deg != 0.0 {
        wind_from_deg
    } else {
        conditions.rod_direction_deg.unwrap_or(0.0)
    };
    let flight_options = FlightOptions {
        inclination_deg: (90.0 - rod_angle_deg.abs()).clamp(1.0, 90.0),
        heading_deg,
        drag: match design.cd_override {
            Some(cd) => Some(Arc::new(hpr_models::drag::ConstantDrag::new(cd)?) as Arc<dyn hpr_api::Drag>),
            None => None,
        },
        // OpenRocket's "flat" geodesy leaves out the Coriolis acceleration.
        coriolis: conditions.geodetic_method.as_deref() != Some("flat"),
        max_time_s: conditions.max_time_s.unwrap_or(1200.0).max(1.0),
        ..FlightOptions::default()
    };
    let rail_m = conditions.rod_length_m.unwrap_or(1.0);
    let flight = Flight::new(rocket, &environment, rail_m, flight_options)
        .map_err(|error| HprError::Integration(format!("the flight failed: {error}")))?;
    let hpr = Values {
        mass_kg: Some(mass.mass_kg),
        cg_m: Some(mass.cg_m),
        cp_m: Some(margin.cp_m),
        stability_cal: Some(margin.margin_cal),
        apogee_m: Some(flight.apogee_m()),
        max_speed_m_s: Some(flight.max_speed_m_s()),
        apogee_time_s: Some(flight.apogee_time_s()),
        ground_hit_speed_m_s: Some(flight.landing().ground_hit_speed_m_s),
        cd_at_max_speed: match (top, design.cd_override) {
            (_, Some(cd)) => Some(cd),
            (Some((_, mach, thrusting)), None) => rocket.cd0(mach, thrusting).ok(),
            (None, None) => None,
        },
    };
    Ok(Comparison {
        openrocket,
        hpr,
        notes: rocket.notes().to_vec(),
        stored_thrust_motors: design.motors_from_stored_thrust.clone(),
        bodies: super::compare_bodies(&flight, &data),
    })
}
