//! Issue 12, case 12: the builder refuses an argument its part would not use (an `altitude_m`
//! beside an apogee trigger, a shape parameter on a cone) instead of ignoring it, and a
//! `released_by` that can never name another parachute when it is added, not at the flight.

use hpr_engine::airframe::Airframe;
use hpr_engine::rocket::{NoseOptions, NoseShape, ParachuteOptions, Rocket, TransitionOptions, TubeOptions};

fn drag_area(trigger: &str) -> ParachuteOptions {
    ParachuteOptions { cd_s_m2: Some(1.0), trigger: trigger.into(), ..Default::default() }
}

fn refusal(result: hpr_api::Result<usize>) -> String {
    result.expect_err("the builder refuses it").to_string()
}

#[test]
fn a_parachute_argument_its_trigger_does_not_use_is_refused() {
    let mut rocket = Rocket::new("r", 0.05).unwrap();
    let cases = [
        (
            ParachuteOptions { altitude_m: Some(300.0), ..drag_area("apogee") },
            "parachute `main`'s altitude_m goes with trigger `altitude`, got altitude_m 300 with trigger `apogee`",
        ),
        (
            ParachuteOptions { time_s: Some(4.0), altitude_m: Some(300.0), ..drag_area("altitude") },
            "parachute `main`'s time_s goes with trigger `time`, got time_s 4 with trigger `altitude`",
        ),
        (
            ParachuteOptions { motor: 1, time_s: Some(4.0), ..drag_area("time") },
            "parachute `main`'s motor goes with trigger `motor_delay`, got motor 1 with trigger `time`",
        ),
    ];
    for (options, expected) in cases {
        let error = refusal(rocket.add_parachute("main", options));
        assert!(error.contains(expected), "{error}");
    }
    assert!(rocket.parachutes().is_empty(), "a refused parachute leaves the rocket as it was");
    let with_its_own = ParachuteOptions { altitude_m: Some(300.0), ..drag_area("altitude") };
    assert_eq!(rocket.add_parachute("main", with_its_own).unwrap(), 0);
}

#[test]
fn a_shape_parameter_on_a_shape_without_one_is_refused() {
    let mut rocket = Rocket::new("r", 0.05).unwrap();
    let conical = NoseOptions { parameter: Some(0.5), ..Default::default() };
    let error = rocket.add_nose(NoseShape::Conical, 0.2, "abs", conical).unwrap_err().to_string();
    assert!(
        error.contains("a nose of conical shape takes no parameter (the shape has none), got parameter 0.5"),
        "{error}"
    );
    rocket.add_nose(NoseShape::Ogive, 0.2, "abs", NoseOptions { parameter: Some(0.5), ..Default::default() }).unwrap();
    rocket.add_tube(0.5, 0.001, "kraft_phenolic", TubeOptions::default()).unwrap();
    let elliptical =
        TransitionOptions { shape: Some(NoseShape::Elliptical), parameter: Some(0.0), ..Default::default() };
    let error = rocket.add_transition(0.1, 0.04, 0.001, "abs", elliptical).unwrap_err().to_string();
    assert!(error.contains("a transition of elliptical shape takes no parameter"), "{error}");
}

#[test]
fn a_released_by_that_can_name_no_other_parachute_is_refused_when_added() {
    let mut rocket = Rocket::new("r", 0.05).unwrap();
    rocket.add_parachute("drogue", ParachuteOptions { released_by: Some(1), ..drag_area("apogee") }).unwrap();
    rocket.add_parachute("main", drag_area("apogee")).unwrap();
    let error =
        refusal(rocket.add_parachute("spare", ParachuteOptions { released_by: Some(7), ..drag_area("apogee") }));
    assert!(
        error.contains("parachute `spare` (number 2) is released by parachute 7, but that must be one added already (0 to 1 are added) or the next one to be added (3)"),
        "{error}"
    );
    assert_eq!(rocket.parachutes().len(), 2);
}
