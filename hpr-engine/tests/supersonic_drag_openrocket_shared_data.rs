//! hpr's drag build-up term by term against the columns OpenRocket stored for three supersonic
//! designs of the corpus (10 km class, von Kármán noses, Mach 1.6 to 2.0 at burnout): at every
//! stored coasting row of the ascent from Mach 0.8 up, at that row's Mach and Reynolds numbers,
//! the friction, pressure and base coefficients and their sum. Both codes follow the same
//! build-up (Niskanen 2013, §3.4 and Appendix B), so this checks hpr's terms, the von Kármán
//! nose's measured wave drag above all, against OpenRocket's working of them, not against flight.
//! Rows under thrust are left out: OpenRocket keeps the whole base drag while a motor burns,
//! where hpr takes the motor's area off the base as the thesis says (§3.4.5).
//! Needs `/work/shared/data`; skips with a message without it.

#![allow(clippy::unwrap_used)]

use hpr_api::AirState;
use hpr_formats::ork::{read_ork_file, rocket_from_ork, OrkFlightOptions};

const CASES: &str = "ork-corpus/Advanced-Propulsion-Association__Rocket-Hazard-Zone-Analysis/test-cases";

/// Files whose launch lugs and buttons are none or negligible, so OpenRocket's pressure column
/// holds the nose and fins alone (hpr's button model is not OpenRocket's newer one).
const FILES: [&str; 3] = ["218_ORK_PR2.ork", "401_ORK_PR2.ork", "407_ORK_PR2.ork"];

#[test]
fn supersonic_drag_terms_are_openrockets_shared_data() {
    let Some(cases) = hpr_testing::shared_data(CASES) else { return };
    hpr_models::link();
    for file in FILES {
        let document = read_ork_file(cases.join(file)).unwrap();
        let simulation = &document.simulations[0];
        let options = OrkFlightOptions {
            configuration: simulation.conditions.configuration_id.clone(),
            recovery: true,
            motor_override: None,
        };
        let rocket = rocket_from_ork(&document, &options).unwrap().rocket;
        let branch = &simulation.flight_data.as_ref().unwrap().branches[0];
        let column = |name: &str| branch.column_index(name).unwrap();
        let [mach_i, reynolds_i, thrust_i, climb_i, total_i, friction_i, pressure_i, base_i] = [
            "Mach number",
            "Reynolds number",
            "Thrust",
            "Vertical velocity",
            "Drag coefficient",
            "Friction drag coefficient",
            "Pressure drag coefficient",
            "Base drag coefficient",
        ]
        .map(column);
        // Reynolds numbers as OpenRocket had them: unit density and viscosity, the speed that
        // gives the stored number on hpr's length.
        let unit_air = AirState { density_kg_m3: 1.0, viscosity_pa_s: 1.0, ..AirState::sea_level_standard() };
        let mut rows = 0;
        let mut top_mach: f64 = 0.0;
        for row in &branch.rows {
            let mach = row[mach_i];
            if !(mach >= 0.8 && row[thrust_i] == 0.0 && row[climb_i] > 0.0) {
                continue;
            }
            let speed = row[reynolds_i] / rocket.body_length_m();
            let hpr = rocket.drag_breakdown_in(mach, speed, &unit_air, false).unwrap();
            let pressure = hpr.body_pressure + hpr.fin_pressure + hpr.protrusions;
            let at = format!("{file} at Mach {mach:.3}");
            assert!((hpr.friction - row[friction_i]).abs() < 0.01 * row[friction_i], "{at}: friction {}", hpr.friction);
            assert!((hpr.base - row[base_i]).abs() < 0.01 * row[base_i], "{at}: base {}", hpr.base);
            // Without the nose's wave drag hpr's pressure term was 0.03 to 0.045 low here.
            assert!(
                (pressure - row[pressure_i]).abs() < 0.005,
                "{at}: pressure {pressure} against {}",
                row[pressure_i]
            );
            assert!((hpr.total - row[total_i]).abs() < 0.015 * row[total_i], "{at}: C_D0 {}", hpr.total);
            rows += 1;
            top_mach = top_mach.max(mach);
        }
        println!("{file}: {rows} coasting rows from Mach 0.8 to {top_mach:.2} within the bounds");
        assert!(rows > 10 && top_mach > 1.5, "{file}: {rows} rows to Mach {top_mach}");
    }
}
