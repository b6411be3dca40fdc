//! A first flight: the book's Python chapter's 54 mm rocket on an H54, from a 1.8 m rail leaning 5° into a
//! 5 m/s west wind (the bundled example, `hpr_formats::example`). `cargo run -p hpr-engine
//! --example first_flight` prints what `first_flight.out` holds.

use std::fmt::Write as _;

use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_formats::example;

/// What the example prints.
pub fn report() -> hpr_api::Result<String> {
    hpr_models::link();
    let rocket = example::rocket()?;
    let environment = Environment::new(32.99, -106.97, 1400.0)?.with_constant_wind(5.0, 270.0)?;
    let options = FlightOptions { inclination_deg: 85.0, heading_deg: 270.0, ..FlightOptions::default() };
    let flight = Flight::new(&rocket, &environment, 1.8, options)?;

    let mut out = String::new();
    let _ = writeln!(out, "Stability at liftoff: {:.2} calibres", rocket.static_margin_cal(0.0, 0.3)?);
    let _ = writeln!(out, "Apogee:    {:.1} m at {:.2} s", flight.apogee_m(), flight.apogee_time_s());
    let _ = writeln!(out, "Top speed: {:.0} m/s (Mach {:.2})", flight.max_speed_m_s(), flight.max_mach());
    let landing = flight.landing();
    let _ = writeln!(
        out,
        "Landing:   {:.0} m from the pad, descending at {:.1} m/s",
        landing.distance_m, landing.descent_rate_m_s
    );
    for event in flight.events() {
        let _ = writeln!(out, "{:>11} at {:7.3} s", event.kind.name(), event.time_s);
    }
    Ok(out)
}

#[allow(dead_code)]
fn main() {
    match report() {
        Ok(text) => print!("{text}"),
        Err(error) => eprintln!("error: {error}"),
    }
}
