//! The builder's example: the book's Python chapter's 54 mm rocket with a shouldered, capped nose and its
//! 200 g recovery bay packed into a 15 cm cylinder, flying a Cesaroni H54 from the bundled
//! catalogue. Prints its mass, centre of gravity, centre of pressure and stability margin at
//! ignition and Mach 0.3.
//!
//! Run it with `cargo run -p hpr-engine --example builder`; `tests/rocket_example.rs` holds what it
//! prints to `examples/builder.out`, and the book shows that file.

use std::sync::Arc;

use hpr_api::Result;
use hpr_engine::motor::Motor;
use hpr_engine::rocket::{
    CrossSection, FinOptions, MassOptions, MotorTubeOptions, NoseOptions, NoseShape, ParachuteOptions, Position,
    Rocket, TubeOptions,
};

/// Builds the builder's example, part by part from the nose back.
pub fn builders_example() -> Result<Rocket> {
    let mut rocket = Rocket::new("The builder's example", 0.0563)?;
    let nose = NoseOptions {
        wall_m: Some(0.0015),
        shoulder_length_m: Some(0.05),
        capped_shoulder: true,
        ..Default::default()
    };
    rocket.add_nose(NoseShape::Ogive, 0.22, "abs", nose)?;
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic", TubeOptions::default())?;
    let motor_tube = MotorTubeOptions { overhang_m: 0.005, ..Default::default() };
    rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", motor_tube)?;
    let fins = FinOptions {
        cross_section: CrossSection::Rounded,
        ..FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003175, "birch_plywood")
    };
    rocket.add_fins(3, fins)?;
    let bay = MassOptions {
        position: Position::Top,
        offset_m: 0.07,
        packed_length_m: Some(0.15),
        name: Some("recovery bay".into()),
        ..Default::default()
    };
    rocket.add_mass(0.2, bay)?;
    let h54 = hpr_formats::catalog::find_motor("H54")?;
    rocket.set_motor(Motor::new(Arc::new(h54), Some(10.0))?.with_catalog_name("H54"))?;
    let chute = ParachuteOptions { diameter_m: Some(0.9), trigger: "motor_delay".into(), ..Default::default() };
    rocket.add_parachute("parachute", chute)?;
    Ok(rocket)
}

/// What the example prints.
pub fn report(rocket: &Rocket) -> Result<String> {
    let mass = rocket.mass_properties(0.0)?;
    let margin = rocket.margin(0.0, 0.3)?;
    Ok(format!(
        "{}\n\
         mass at ignition:   {:.3} kg\n\
         centre of gravity:  {:.3} m aft of the nose tip\n\
         centre of pressure: {:.3} m aft of the nose tip (Mach 0.3)\n\
         stability margin:   {:.2} calibres\n\
         zero-lift drag:     C_D0 {:.3} at Mach 0.3, coasting\n",
        rocket.name(),
        mass.mass_kg,
        margin.cg_m,
        margin.cp_m,
        margin.margin_cal,
        rocket.cd0(0.3, false)?,
    ))
}

#[allow(dead_code)]
fn main() -> Result<()> {
    hpr_models::link();
    print!("{}", report(&builders_example()?)?);
    Ok(())
}
