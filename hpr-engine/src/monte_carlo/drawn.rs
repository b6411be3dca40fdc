//! A flight's drawn inputs: their columns' names, how they are drawn from the flight's own
//! stream (see [`super::draws`]) or read back from their columns, and the rocket, environment and
//! flight options they make.

use std::sync::Arc;

use hpr_api::{HprError, Result};

use super::draws::FlightRng;
use super::run::MonteCarloOptions;
use super::scaled_models::{DispersedWind, ScaledDrag};
use crate::airframe::Airframe;
use crate::environment::Environment;
use crate::flight::FlightOptions;
use crate::motor::Motor;
use crate::rocket::{DispersedParts, Rocket};

/// The drawn inputs' names, in the order they are drawn: the rocket's and the rail's, then
/// `ensemble_member` where the environment holds an ensemble.
pub(super) fn input_columns(rocket: &Rocket, environment: &Environment) -> Vec<String> {
    let mut columns = rocket_input_columns(rocket);
    if environment.ensemble().is_some() {
        columns.push(ENSEMBLE_MEMBER.into());
    }
    columns
}

/// The input column of the ensemble member a flight flew (a label, 0, 1, ..., not a quantity).
pub const ENSEMBLE_MEMBER: &str = "ensemble_member";

/// The inputs every run of `rocket` draws, in the order they are drawn.
pub(super) fn rocket_input_columns(rocket: &Rocket) -> Vec<String> {
    let mut columns: Vec<String> = ["mass_scale", "cg_shift_m", "drag_scale"].map(String::from).into();
    for k in 1..=rocket.motors().len() {
        columns.extend([
            format!("motor_{k}_impulse_scale"),
            format!("motor_{k}_burn_time_scale"),
            format!("motor_{k}_delay_s"),
        ]);
    }
    columns.extend(["wind_speed_scale", "wind_from_shift_deg", "inclination_deg", "heading_deg"].map(String::from));
    for p in 1..=rocket.parachute_devices().len() {
        columns.push(format!("parachute_{p}_lag_s"));
    }
    for k in lit_after_launch(rocket) {
        columns.push(format!("motor_{}_ignition_delay_s", k + 1));
    }
    columns
}

/// The motors lit after launch (an upper stage's, an air start's), by index: each has its
/// ignition delay drawn.
pub(super) fn lit_after_launch(rocket: &Rocket) -> impl Iterator<Item = usize> + '_ {
    rocket.motors().iter().enumerate().filter(|(_, m)| !m.ignition.is_at_launch()).map(|(k, _)| k)
}

/// The inputs one flight drew.
pub(super) struct Drawn {
    pub(super) columns: Vec<f64>,
    pub(super) mass_scale: f64,
    pub(super) cg_shift_m: f64,
    pub(super) drag_scale: f64,
    pub(super) motors: Vec<(f64, f64, Option<f64>)>,
    pub(super) wind_speed_scale: f64,
    pub(super) wind_from_shift_deg: f64,
    pub(super) inclination_deg: f64,
    pub(super) heading_deg: f64,
    pub(super) lags_s: Vec<f64>,
    /// The ignition delay of each motor lit after launch, s, in the motors' order.
    pub(super) ignition_delays_s: Vec<f64>,
    /// The ensemble member flown, in an ensemble's environment.
    pub(super) ensemble_member: Option<usize>,
}

/// Draws every input of flight `index`, in a fixed order, whether or not it is scattered, so
/// turning one input's scatter on or off leaves the others' draws as they were. Of an ensemble
/// of `members`, the member is drawn last (uniform over them), so the other inputs are drawn as
/// in a run without an ensemble; the ignition delays of the motors lit after launch come after
/// it, so a run drew every other input as it did before they were scattered.
pub(super) fn draw(rocket: &Rocket, options: &MonteCarloOptions, members: Option<usize>, index: usize) -> Drawn {
    let d = &options.dispersion;
    let mut rng = FlightRng::new(options.seed, index as u64);
    let mass_scale = 1.0 + d.mass_sd_fraction * rng.standard_normal();
    let cg_shift_m = d.cg_sd_m * rng.standard_normal();
    let drag_scale = 1.0 + d.drag_sd_fraction * rng.standard_normal();
    let motors: Vec<_> = rocket
        .motors()
        .iter()
        .map(|mounted| {
            let impulse = 1.0 + d.impulse_sd_fraction * rng.standard_normal();
            let burn_time = 1.0 + d.burn_time_sd_fraction * rng.standard_normal();
            let delay_z = rng.standard_normal();
            (impulse, burn_time, mounted.motor.delay_s().map(|delay| delay + d.delay_sd_s * delay_z))
        })
        .collect();
    let wind_speed_scale = 1.0 + d.wind_sd_fraction * rng.standard_normal();
    let wind_from_shift_deg = d.wind_from_sd_deg * rng.standard_normal();
    let inclination_deg = options.flight.inclination_deg + d.inclination_sd_deg * rng.standard_normal();
    let heading_deg = options.flight.heading_deg + d.heading_sd_deg * rng.standard_normal();
    let lags_s: Vec<f64> =
        rocket.parachute_devices().iter().map(|p| p.lag_s + d.deployment_lag_sd_s * rng.standard_normal()).collect();
    let ensemble_member = members.map(|count| rng.below(count));
    let ignition_delays_s = lit_after_launch(rocket)
        .map(|k| rocket.motors()[k].ignition.delay_s + d.ignition_delay_sd_s * rng.standard_normal())
        .collect();
    drawn_with_columns(
        [mass_scale, cg_shift_m, drag_scale],
        motors,
        [wind_speed_scale, wind_from_shift_deg, inclination_deg, heading_deg],
        lags_s,
        ignition_delays_s,
        ensemble_member,
    )
}

/// The draws that `columns` (in the order of [`input_columns`]) hold, the last the member of an
/// ensemble of `members` when there is one.
pub(super) fn drawn_from_columns(rocket: &Rocket, members: Option<usize>, mut columns: Vec<f64>) -> Result<Drawn> {
    let ensemble_member = match members {
        None => None,
        Some(count) => {
            let member = columns.pop().unwrap_or(f64::NAN);
            if !(member >= 0.0 && member < count as f64 && member.fract() == 0.0) {
                return Err(HprError::invalid(format!(
                    "the ensemble member must be a whole number from 0 to {}, got {member}",
                    count - 1
                )));
            }
            Some(member as usize)
        }
    };
    let motor_count = rocket.motors().len();
    let motors = rocket
        .motors()
        .iter()
        .enumerate()
        .map(|(k, mounted)| {
            let at = 3 + 3 * k;
            (columns[at], columns[at + 1], mounted.motor.delay_s().map(|_| columns[at + 2]))
        })
        .collect();
    let wind_at = 3 + 3 * motor_count;
    let wind_and_rail = [columns[wind_at], columns[wind_at + 1], columns[wind_at + 2], columns[wind_at + 3]];
    let lags_at = wind_at + 4;
    let ignitions_at = lags_at + rocket.parachute_devices().len();
    let lags_s = columns[lags_at..ignitions_at].to_vec();
    let ignition_delays_s = columns[ignitions_at..].to_vec();
    Ok(drawn_with_columns(
        [columns[0], columns[1], columns[2]],
        motors,
        wind_and_rail,
        lags_s,
        ignition_delays_s,
        ensemble_member,
    ))
}

/// The draws with their columns, in the order of [`input_columns`].
pub(super) fn drawn_with_columns(
    [mass_scale, cg_shift_m, drag_scale]: [f64; 3],
    motors: Vec<(f64, f64, Option<f64>)>,
    [wind_speed_scale, wind_from_shift_deg, inclination_deg, heading_deg]: [f64; 4],
    lags_s: Vec<f64>,
    ignition_delays_s: Vec<f64>,
    ensemble_member: Option<usize>,
) -> Drawn {
    let mut columns = vec![mass_scale, cg_shift_m, drag_scale];
    for (impulse, burn_time, delay) in &motors {
        columns.extend([*impulse, *burn_time, delay.unwrap_or(f64::NAN)]);
    }
    columns.extend([wind_speed_scale, wind_from_shift_deg, inclination_deg, heading_deg]);
    columns.extend(&lags_s);
    columns.extend(&ignition_delays_s);
    columns.extend(ensemble_member.map(|member| member as f64));
    Drawn {
        columns,
        mass_scale,
        cg_shift_m,
        drag_scale,
        motors,
        wind_speed_scale,
        wind_from_shift_deg,
        inclination_deg,
        heading_deg,
        lags_s,
        ignition_delays_s,
        ensemble_member,
    }
}

/// The rocket, environment and flight options of one flight's draws.
pub(super) fn dispersed_inputs(
    rocket: &Rocket,
    environment: &Environment,
    options: &MonteCarloOptions,
    drawn: &Drawn,
) -> Result<(Rocket, Environment, FlightOptions)> {
    let d = &options.dispersion;
    let structure = rocket.structure_mass();
    // Reasons carry no drawn numbers (the drawn columns hold them), so failures group.
    if drawn.mass_scale <= 0.0 {
        return Err(HprError::invalid("the drawn mass without motors is zero or below"));
    }
    let structure = (d.mass_sd_fraction > 0.0 || d.cg_sd_m > 0.0)
        .then_some((structure.mass_kg * drawn.mass_scale, structure.cg_m + drawn.cg_shift_m));
    let mut motors = Vec::with_capacity(drawn.motors.len());
    for (mounted, (impulse, burn_time, delay)) in rocket.motors().iter().zip(&drawn.motors) {
        if *impulse <= 0.0 || *burn_time <= 0.0 {
            return Err(HprError::invalid(format!(
                "motor `{}` drew an impulse or burn time scale of zero or below",
                mounted.motor.designation()
            )));
        }
        // A charge can't fire before the burn ends: a delay drawn below zero fires at
        // burnout (the drawn column keeps the number drawn).
        let delay = delay.map(|delay| delay.max(0.0));
        let model = if d.impulse_sd_fraction > 0.0 || d.burn_time_sd_fraction > 0.0 {
            mounted.motor.model().scaled(*impulse, *burn_time)?
        } else {
            mounted.motor.model().clone()
        };
        motors.push(Motor::new(model, delay)?);
    }
    // A canopy can't open before its charge fires: a lag drawn below zero opens at the
    // trigger (the drawn column keeps the number drawn).
    let lags_s = drawn.lags_s.iter().map(|lag_s| lag_s.max(0.0)).collect();
    // A motor can't light before its event: a delay drawn below zero lights at it (the drawn
    // column keeps the number drawn). Unscattered, the nominal delays stand.
    let ignition_delays_s = if d.ignition_delay_sd_s > 0.0 {
        lit_after_launch(rocket).zip(&drawn.ignition_delays_s).map(|(k, delay_s)| (k, delay_s.max(0.0))).collect()
    } else {
        Vec::new()
    };
    // The nominal rocket's compiled form with these parts changed (not compiled again).
    let dispersed = rocket.with_dispersed_parts(DispersedParts { structure, motors, lags_s, ignition_delays_s })?;

    // The member's air and wind, before the wind is scattered.
    let mut environment = match drawn.ensemble_member {
        Some(member) => environment.clone().with_ensemble_member(member)?,
        None => environment.clone(),
    };
    if d.wind_sd_fraction > 0.0 || d.wind_from_sd_deg > 0.0 {
        if drawn.wind_speed_scale < 0.0 {
            return Err(HprError::invalid("the drawn wind speed is below zero"));
        }
        let wind = DispersedWind::new(environment.wind().clone(), drawn.wind_speed_scale, drawn.wind_from_shift_deg);
        environment = environment.with_wind_model(Arc::new(wind));
    }

    let mut flight = options.flight.clone();
    // A rail tipped past the vertical leans the other way: toward the opposite heading.
    let (inclination_deg, heading_deg) = if drawn.inclination_deg > 90.0 {
        (180.0 - drawn.inclination_deg, drawn.heading_deg + 180.0)
    } else {
        (drawn.inclination_deg, drawn.heading_deg)
    };
    if inclination_deg <= 0.0 {
        return Err(HprError::invalid("the drawn rail inclination is not above the horizon"));
    }
    flight.inclination_deg = inclination_deg;
    flight.heading_deg = heading_deg.rem_euclid(360.0);
    if d.drag_sd_fraction > 0.0 {
        // The drag the flight is given, or the rocket's own build-up, scaled.
        let inner = flight.drag.take().unwrap_or_else(|| dispersed.own_drag());
        flight.drag = Some(Arc::new(ScaledDrag { inner, scale: drawn.drag_scale }));
    }
    Ok((dispersed, environment, flight))
}
