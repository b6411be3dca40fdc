//! Rockets the tests fly: the book's Python chapter's first rocket and the builder's example (the
//! bundled example of `hpr_formats::example`), and the Cesaroni H54's thrust curve copied here for
//! the tests that build their own rockets without the catalogue.

#![allow(dead_code)]

pub mod calisto;

use std::sync::Arc;

use hpr_engine::motor::Motor;
use hpr_engine::rocket::Rocket;
pub use hpr_formats::example::BuilderChanges;
use hpr_models::motor::{ThrustCurveMotor, ThrustCurveSpec};

/// Cesaroni 168-H54-WH_LB-10A (Pro29 3G White Long Burn): 29 mm × 187 mm, 96.6 g of propellant,
/// 209 g loaded. Points from ThrustCurve.org's RASP file `Cesaroni_H54.eng`
/// (/work/shared/data/motors/), as the bundled catalogue carries it.
pub fn h54() -> ThrustCurveMotor {
    let points = [
        [0.017, 103.061],
        [0.047, 83.272],
        [0.088, 91.821],
        [0.155, 97.836],
        [0.199, 89.288],
        [0.271, 80.264],
        [0.406, 76.623],
        [0.599, 73.773],
        [0.898, 69.024],
        [1.182, 66.016],
        [1.475, 60.475],
        [1.785, 53.826],
        [2.099, 44.802],
        [2.296, 38.945],
        [2.577, 27.546],
        [2.845, 16.148],
        [3.097, 6.491],
        [3.199, 2.058],
        [3.298, 1.108],
        [3.5, 0.0],
    ];
    ThrustCurveMotor::new(ThrustCurveSpec {
        manufacturer: "Cesaroni".into(),
        designation: "H54".into(),
        diameter_m: 0.029,
        length_m: 0.187,
        delays_s: vec![3.0, 5.0, 7.0, 8.0, 9.0],
        propellant_mass_kg: 0.0966,
        total_mass_kg: 0.209,
        points: points.to_vec(),
        source: Some("ThrustCurve.org Cesaroni_H54.eng".into()),
        nozzle_exit_diameter_m: None,
    })
    .unwrap()
}

/// The H54 with the page's 10 s delay.
pub fn h54_motor() -> Motor {
    Motor::new(Arc::new(h54()), Some(10.0)).unwrap().with_catalog_name("H54")
}

/// The page's 54 mm rocket, the bundled example as "A first flight" builds it, with the builder
/// chapter's `changes`.
pub fn page_rocket(changes: BuilderChanges) -> Rocket {
    hpr_formats::example::rocket_with(changes).unwrap()
}

/// The page's first rocket.
pub fn first_rocket() -> Rocket {
    page_rocket(BuilderChanges::default())
}

/// The builder's example.
pub fn builders_example() -> Rocket {
    hpr_formats::example::builders_rocket().unwrap()
}
