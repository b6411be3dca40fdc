//! A run's sensitivity table checked against finite differences of single flights: the slope the
//! regression finds over a dispersed run is the slope of one flight's outcome in that input.

use hpr_engine::flight::Summary;
use hpr_engine::monte_carlo::{Dispersion, MonteCarlo, MonteCarloOptions, SENSITIVITY_OUTCOMES};
use hpr_formats::example;

fn scattered() -> Dispersion {
    Dispersion {
        mass_sd_fraction: 0.02,
        drag_sd_fraction: 0.05,
        impulse_sd_fraction: 0.03,
        wind_sd_fraction: 0.2,
        wind_from_sd_deg: 10.0,
        inclination_sd_deg: 1.0,
        ..Dispersion::default()
    }
}

/// An outcome of a summary by its run column's name (`landing_east_m` is the landing's `east_m`).
fn outcome(summary: &Summary, name: &str) -> f64 {
    let json = serde_json::to_value(summary).expect("a summary is JSON");
    let value = match name.strip_prefix("landing_") {
        Some(inner) => &json["landing"][inner],
        None => &json[name],
    };
    value.as_f64().unwrap_or_else(|| panic!("{name} is not a number: {value}"))
}

#[test]
fn each_slope_is_the_finite_difference_of_single_flights() {
    let rocket = example::rocket().unwrap();
    let site = example::environment().unwrap();
    let options = MonteCarloOptions { runs: 200, seed: 17, dispersion: scattered(), flight: example::flight_options() };
    let run = MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, &options).unwrap();
    let table = run.sensitivity();
    assert_eq!(table.flights, 200);
    let scattered_inputs = [
        "mass_scale",
        "drag_scale",
        "motor_1_impulse_scale",
        "wind_speed_scale",
        "wind_from_shift_deg",
        "inclination_deg",
    ];
    assert_eq!(table.inputs, scattered_inputs);
    assert_eq!(table.outcomes.iter().map(|o| o.outcome.as_str()).collect::<Vec<_>>(), SENSITIVITY_OUTCOMES);
    let columns = MonteCarlo::input_column_names(&rocket);
    let unscattered = MonteCarloOptions { dispersion: Dispersion::default(), ..options.clone() };
    let nominal_inputs = MonteCarlo::drawn_inputs(&rocket, &unscattered, 0);
    for effect_table in &table.outcomes {
        let name = effect_table.outcome.as_str();
        for effect in &effect_table.inputs {
            let j = columns.iter().position(|c| c == &effect.input).unwrap();
            // Half a standard deviation each way: wide enough for the integrator's tolerance
            // not to show, narrow enough for the outcome to be close to straight.
            let h = 0.5 * effect.input_sd;
            let fly = |x: f64| {
                let mut inputs = nominal_inputs.clone();
                inputs[j] = x;
                let summary = MonteCarlo::fly_inputs(&rocket, &site, example::RAIL_LENGTH_M, &options, &inputs);
                outcome(&summary.unwrap(), name)
            };
            let finite_difference = (fly(nominal_inputs[j] + h) - fly(nominal_inputs[j] - h)) / (2.0 * h);
            println!(
                "{name:<20} {:<22} regression {:>10.4} ± {:>8.4} (share {:.3})  finite difference {:>10.4}",
                effect.input, effect.coefficient, effect.ci95, effect.variance_share, finite_difference
            );
            // The regression's slope is the average over the run's spread, the difference's
            // the slope at the planned inputs: they differ by the sampling error (two of the
            // 95% half-widths) and by the outcome's curvature and the inputs' interactions over
            // the spread, which the table's unexplained share bounds and which stay within 5%.
            let allowed = 2.0 * effect.ci95 + 0.05 * finite_difference.abs();
            assert!(
                (effect.coefficient - finite_difference).abs() <= allowed,
                "{name} in {}: regression {} ± {}, finite difference {finite_difference}",
                effect.input,
                effect.coefficient,
                effect.ci95
            );
        }
        let shares: f64 = effect_table.inputs.iter().map(|e| e.variance_share).sum();
        // The inputs are drawn independent, so their shares and what is left add to about 1
        // (sampling leaves the drawn inputs correlated by about 1/sqrt(200) each).
        assert!((shares + effect_table.unexplained_share - 1.0).abs() < 0.15, "{name}: shares {shares}");
        assert!(effect_table.unexplained_share < 0.05, "{name}: {}", effect_table.unexplained_share);
    }
    // The biggest driver of each outcome is the one a rocketeer expects.
    let top = |name: &str| table.outcomes.iter().find(|o| o.outcome == name).unwrap().inputs[0].input.clone();
    assert_eq!(top("rail_exit_speed_m_s"), "motor_1_impulse_scale");
    assert_eq!(top("landing_distance_m"), "wind_speed_scale");
    assert_eq!(top("landing_north_m"), "wind_from_shift_deg");
}

#[test]
fn a_flight_at_its_own_drawn_inputs_is_that_flight_of_the_run() {
    let rocket = example::rocket().unwrap();
    let site = example::environment().unwrap();
    let options = MonteCarloOptions { runs: 3, seed: 5, dispersion: scattered(), flight: example::flight_options() };
    let run = MonteCarlo::run(&rocket, &site, example::RAIL_LENGTH_M, &options).unwrap();
    let flight = &run.flights[2];
    let summary = MonteCarlo::fly_inputs(&rocket, &site, example::RAIL_LENGTH_M, &options, &flight.inputs).unwrap();
    let apogee = run.outcome_columns.iter().position(|c| c == "apogee_m").unwrap();
    assert_eq!(summary.apogee_m.to_bits(), flight.outcomes[apogee].to_bits());
    let wrong = MonteCarlo::fly_inputs(&rocket, &site, example::RAIL_LENGTH_M, &options, &[1.0]).unwrap_err();
    assert!(wrong.to_string().starts_with("a flight of this rocket takes 11 inputs (mass_scale, "), "{wrong}");
}
