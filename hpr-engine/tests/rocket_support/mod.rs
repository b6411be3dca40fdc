//! Rockets the tests build: the book's Python chapter's first rocket and the builder's example, flying the
//! Cesaroni H54 whose thrust curve is copied here so the tests need no catalogue.

#![allow(dead_code)]

pub mod calisto;

use std::sync::Arc;

use hpr_engine::motor::Motor;
use hpr_engine::rocket::{
    CrossSection, FinOptions, MassOptions, MotorTubeOptions, NoseOptions, NoseShape, ParachuteOptions, Position,
    Rocket, TubeOptions,
};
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

/// How the page's rocket's recovery bay and nose differ between the page's first rocket and the
/// builder's example.
#[derive(Debug, Clone, Copy)]
pub struct Variant {
    /// Pack the 200 g bay into a 15 cm cylinder.
    pub packed_bay: bool,
    /// Give the nose a capped shoulder.
    pub capped_shoulder: bool,
}

/// The builder's example's shoulder: 5 cm long, its wall the nose's, capped.
pub const SHOULDER_LENGTH_M: f64 = 0.05;

/// The page's 54 mm rocket, built exactly as "A first flight" builds it, with the variant's
/// changes.
pub fn page_rocket(variant: Variant) -> Rocket {
    let mut rocket = Rocket::new("My 54 mm rocket", 0.0563).unwrap();
    let mut nose = NoseOptions { wall_m: Some(0.0015), ..Default::default() };
    if variant.capped_shoulder {
        nose.shoulder_length_m = Some(SHOULDER_LENGTH_M);
        nose.capped_shoulder = true;
    }
    rocket.add_nose(NoseShape::Ogive, 0.22, "abs", nose).unwrap();
    rocket.add_tube(0.9, 0.00115, "kraft_phenolic", TubeOptions::default()).unwrap();
    rocket
        .add_motor_tube(
            0.2,
            0.029,
            0.001,
            "kraft_phenolic",
            MotorTubeOptions { overhang_m: 0.005, ..Default::default() },
        )
        .unwrap();
    rocket
        .add_fins(
            3,
            FinOptions {
                cross_section: CrossSection::Rounded,
                ..FinOptions::trapezoidal(0.1, 0.04, 0.045, 0.05, 0.003175, "birch_plywood")
            },
        )
        .unwrap();
    let mut bay = MassOptions {
        position: Position::Top,
        offset_m: 0.07,
        name: Some("recovery bay".into()),
        ..Default::default()
    };
    if variant.packed_bay {
        bay.packed_length_m = Some(0.15);
    }
    rocket.add_mass(0.2, bay).unwrap();
    rocket.set_motor(h54_motor()).unwrap();
    rocket
        .add_parachute(
            "parachute",
            ParachuteOptions { diameter_m: Some(0.9), trigger: "motor_delay".into(), ..Default::default() },
        )
        .unwrap();
    rocket
}

/// The page's first rocket.
pub fn first_rocket() -> Rocket {
    page_rocket(Variant { packed_bay: false, capped_shoulder: false })
}

/// The builder's example.
pub fn builders_example() -> Rocket {
    page_rocket(Variant { packed_bay: true, capped_shoulder: true })
}
