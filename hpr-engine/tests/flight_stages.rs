//! Staged flights: the stack splits at each separation, every body flies to its own landing;
//! the plans that cannot be flown are refused naming the stage.

#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

use hpr_api::HprError;
use hpr_engine::flight::{Body, EventKind, Flight};
use hpr_engine::rocket::{Beside, Ignition, IgnitionEvent, Rocket, Separation, SeparationEvent, TubeOptions};
use hpr_formats::example;

fn fly(rocket: &Rocket) -> hpr_api::Result<Flight> {
    hpr_models::link();
    Flight::new(rocket, &example::environment()?, example::RAIL_LENGTH_M, example::flight_options())
}

fn event(body: &Body, kind: EventKind) -> &hpr_engine::flight::Event {
    body.events.iter().find(|e| e.kind == kind).unwrap_or_else(|| panic!("{} has no {}", body.name, kind.name()))
}

#[test]
fn a_two_stage_rocket_flies_each_body_to_its_own_landing() {
    let rocket = example::two_stage_rocket().unwrap();
    let flight = fly(&rocket).unwrap();
    let [top, booster] = flight.bodies() else { panic!("two bodies, got {}", flight.bodies().len()) };
    assert_eq!((top.name.as_str(), booster.name.as_str()), ("sustainer", "booster"));
    // The booster's H54 burns out at 3.5 s; the sustainer's lights then and the booster drops.
    let burnout_s = rocket.motors()[1].motor.burn_time_s();
    assert_eq!(booster.separation_time_s, Some(burnout_s));
    assert_eq!(event(top, EventKind::Separation).time_s, burnout_s);
    assert_eq!(event(top, EventKind::Ignition).time_s, burnout_s);
    assert_eq!(event(booster, EventKind::Burnout).time_s, burnout_s);
    // Each body comes down on its own, named in its landing, and its last event is its ground hit.
    for body in [top, booster] {
        assert_eq!(body.events.last().map(|e| e.kind), Some(EventKind::GroundHit), "{}", body.name);
        assert_eq!(body.summary.landing.body.as_deref(), Some(body.name.as_str()));
        assert!(body.events.iter().any(|e| e.kind == EventKind::Deployment), "{}'s parachute opened", body.name);
    }
    assert_eq!(flight.landing().body.as_deref(), Some("sustainer"));
    assert_eq!(flight.apogee_m(), top.summary.apogee_m);
    // The booster coasts up a little after it drops, tumbling, and lands long before the sustainer.
    assert!(
        booster.summary.apogee_m > event(booster, EventKind::Separation).sample.get("height_above_ground_m").unwrap()
    );
    assert!(booster.summary.apogee_m < 0.5 * top.summary.apogee_m);
    assert!(booster.summary.landing.time_s < 0.5 * top.summary.landing.time_s);
    // On a booster the sustainer flies far higher than from the pad alone.
    let alone = example::fly().unwrap();
    assert!(top.summary.apogee_m > 1.4 * alone.apogee_m(), "{} vs {}", top.summary.apogee_m, alone.apogee_m());
    // The same flight bit for bit.
    assert_eq!(fly(&rocket).unwrap().to_json().unwrap(), flight.to_json().unwrap());
}

#[test]
fn the_split_keeps_the_stacks_mass_and_momentum() {
    let rocket = example::two_stage_rocket().unwrap();
    let flight = fly(&rocket).unwrap();
    let [top, booster] = flight.bodies() else { panic!() };
    let at = event(top, EventKind::Separation).time_s;
    // The stack's last row, just before the split, is the booster's too.
    let stack = top.recording.rows().iter().find(|row| row.0[0] == at).unwrap();
    let up = event(top, EventKind::Separation).sample;
    let down = event(booster, EventKind::Separation).sample;
    let mass = |row: &hpr_engine::flight::Sample| row.get("mass_kg").unwrap();
    assert!((mass(stack) - mass(&up) - mass(&down)).abs() < 1e-12 * mass(stack), "the masses add up");
    for axis in ["velocity_east_m_s", "velocity_north_m_s", "velocity_up_m_s"] {
        let momentum = |row: &hpr_engine::flight::Sample| mass(row) * row.get(axis).unwrap();
        let before = momentum(stack);
        let after = momentum(&up) + momentum(&down);
        assert!((before - after).abs() < 1e-9 * before.abs().max(1.0), "{axis}: {before} vs {after}");
    }
}

#[test]
fn a_rocket_of_one_stage_is_one_body_and_its_record_has_no_bodies() {
    let flight = example::fly().unwrap();
    assert!(flight.bodies().is_empty());
    assert!(!flight.to_json().unwrap().contains("\"bodies\""));
    assert_eq!(flight.landing().body, None);
}

#[test]
fn an_air_start_lights_its_motor_after_its_delay() {
    let mut rocket = example::rocket().unwrap();
    rocket.set_ignition(0, Ignition { event: IgnitionEvent::Launch, delay_s: 0.5 }).unwrap();
    let flight = fly(&rocket).unwrap();
    let [lit, liftoff] = &flight.events()[..2] else { panic!() };
    assert_eq!((lit.kind, lit.time_s, lit.index), (EventKind::Ignition, 0.5, Some(0)));
    assert_eq!(liftoff.kind, EventKind::Liftoff);
    assert!(liftoff.time_s > 0.5, "it lifts off once the motor lights, at {}", liftoff.time_s);
    assert!(flight.bodies().is_empty());
}

fn refused(rocket: &Rocket) -> String {
    match fly(rocket) {
        Err(HprError::InvalidInput(message)) => message,
        other => panic!("expected a refusal, got {other:?}"),
    }
}

#[test]
fn plans_that_cannot_fly_are_refused_naming_the_stage() {
    // A motor lit at the burnout of the stage below, with none below.
    let mut rocket = example::rocket().unwrap();
    rocket.set_ignition(0, Ignition { event: IgnitionEvent::BurnoutBelow, delay_s: 0.0 }).unwrap();
    assert_eq!(
        refused(&rocket),
        "motor 0 (H54) in the rocket lights at the burnout of the stage below, but the rocket is the bottom stage"
    );
    // A stage below with no motor to burn out.
    rocket.add_stage("booster").unwrap();
    rocket.add_tube(0.3, 0.00115, "kraft_phenolic", TubeOptions::default()).unwrap();
    assert_eq!(
        refused(&rocket),
        "motor 0 (H54) in stage `sustainer` lights at the burnout of the stage below, but stage `booster` has no motor"
    );
    // The top stage has nothing above it to separate from.
    let staged = example::two_stage_rocket().unwrap();
    let mut top = staged.clone();
    assert_eq!(
        top.separate("sustainer", Separation { event: SeparationEvent::Burnout, delay_s: 0.0 })
            .unwrap_err()
            .to_string(),
        "stage `sustainer` is the top stage, with nothing above it to separate from; separate a stage below it"
    );
    // A stage whose motor would light only after it has dropped away.
    let mut late = staged.clone();
    late.separate("booster", Separation { event: SeparationEvent::Launch, delay_s: 1.0 }).unwrap();
    late.set_ignition(1, Ignition { event: IgnitionEvent::Launch, delay_s: 2.0 }).unwrap();
    assert_eq!(
        refused(&late),
        "motor 1 (H54) in stage `booster` lights at 2.000 s, but the stage drops away at 1.000 s; a dropped stage's motors must light before it goes"
    );
    // A stage with no parts.
    let mut empty = example::rocket().unwrap();
    empty.add_stage("booster").unwrap();
    assert_eq!(
        empty.add_stage("second booster").unwrap_err().to_string(),
        "stage `booster` has no parts; add a body part to it before adding stage `second booster`"
    );
    assert_eq!(refused(&empty), "stage `booster` has no parts; add a body part to it");
    // A separation of a stage that never lets go flies as one stack to the ground.
    let mut never = staged;
    never.separate("booster", Separation { event: SeparationEvent::Never, delay_s: 0.0 }).unwrap();
    let flight = fly(&never).unwrap();
    assert_eq!(flight.bodies().len(), 1);
    assert!(flight.events().iter().all(|e| e.kind != EventKind::Separation));
}

#[test]
fn a_staged_design_reads_back_from_its_json_to_the_same_flight() {
    let rocket = example::two_stage_rocket().unwrap();
    let json = rocket.design_json().unwrap();
    assert!(json.contains("\"burnout_below\"") && json.contains("\"stages\""), "{json}");
    let back = Rocket::from_json(&json).unwrap();
    assert_eq!(back, rocket);
    assert_eq!(fly(&back).unwrap().to_json().unwrap(), fly(&rocket).unwrap().to_json().unwrap());
}

#[test]
fn a_monte_carlo_of_a_staged_rocket_flies_every_input_scattered() {
    use hpr_engine::monte_carlo::{MonteCarlo, MonteCarloOptions};
    hpr_models::link();
    let dispersion = example::every_input_dispersion();
    let options = MonteCarloOptions { runs: 6, seed: 14, dispersion, flight: example::flight_options() };
    let rocket = example::two_stage_rocket().unwrap();
    let run = MonteCarlo::run(&rocket, &example::environment().unwrap(), example::RAIL_LENGTH_M, &options).unwrap();
    assert_eq!((run.flown(), run.failed()), (6, 0), "{}", run.to_csv());
    // The sustainer's apogees scatter about the nominal staged flight's.
    let nominal = fly(&rocket).unwrap().apogee_m();
    let apogees = run.column("apogee_m").unwrap();
    assert!(apogees.iter().all(|a| (a / nominal - 1.0).abs() < 0.25), "{apogees:?} about {nominal}");
    assert!(apogees.windows(2).any(|w| w[0] != w[1]));
    // The sustainer's H54, lit at the booster's burnout, has its ignition delay drawn.
    let delays = run.column("motor_1_ignition_delay_s").unwrap();
    assert!(delays.iter().all(|d| d.abs() < 5.0 * 0.3) && delays.windows(2).any(|w| w[0] != w[1]), "{delays:?}");
    assert!(run.column("motor_2_ignition_delay_s").is_none(), "the booster's motor lights at launch");
}

#[test]
fn a_stage_dropped_while_its_motor_burns_is_pushed_along_its_airflow() {
    // The booster lets go at 1 s, its H54 burning to 3.5 s: it speeds on after it drops.
    let mut early = example::two_stage_rocket().unwrap();
    early.separate("booster", Separation { event: SeparationEvent::Launch, delay_s: 1.0 }).unwrap();
    let flight = fly(&early).unwrap();
    let [_, booster] = flight.bodies() else { panic!() };
    let speed = |row: &hpr_engine::flight::Sample| row.get("speed_m_s").unwrap();
    let at_drop = speed(&event(booster, EventKind::Separation).sample);
    assert!(booster.summary.max_speed_m_s > at_drop + 20.0, "{} vs {at_drop}", booster.summary.max_speed_m_s);
    assert!(booster.summary.max_speed_time_s > 1.0 && booster.summary.max_speed_time_s <= 3.6);
}

/// The example rocket with two 38 mm boosters beside its tube, each a 0.4 m tube with an H54
/// lit at launch, 0.5 m aft of the nose tip, `radial_m` off the axis.
fn with_boosters(radial_m: f64, count: u32) -> Rocket {
    let mut rocket = example::rocket().unwrap();
    let beside = Beside { count, radial_m, angle_rad: 0.0, forward_end_m: 0.6 };
    rocket.add_beside_stage("boosters", beside).unwrap();
    let tube = TubeOptions { diameter_m: Some(0.038), name: Some("booster tube".into()) };
    rocket.add_tube(0.4, 0.001, "kraft_phenolic", tube).unwrap();
    example::add_motor_mount(&mut rocket).unwrap();
    rocket.set_motor(example::h54(None).unwrap()).unwrap();
    rocket
}

#[test]
fn boosters_beside_the_stack_add_their_mass_drag_and_thrust_and_drop_at_their_burnout() {
    let alone = example::rocket().unwrap();
    let two = with_boosters(0.05, 2);
    let one = with_boosters(0.05, 1);
    // Each copy weighs the same, off the axis: the mass grows by one booster a copy and the
    // axial inertia by its parallel-axis term at least.
    let mass = |r: &Rocket| r.mass_properties(0.0).unwrap();
    let booster_kg = mass(&one).mass_kg - mass(&alone).mass_kg;
    assert!(booster_kg > 0.1, "{booster_kg}");
    assert!((mass(&two).mass_kg - mass(&alone).mass_kg - 2.0 * booster_kg).abs() < 1e-9);
    let inertia_added = mass(&two).inertia_axial_kg_m2 - mass(&alone).inertia_axial_kg_m2;
    assert!(inertia_added > 2.0 * booster_kg * 0.05 * 0.05, "{inertia_added}");
    // Their tubes add friction and their fronts and bases pressure drag.
    let cd0 = |r: &Rocket| r.cd0(0.3, false).unwrap();
    assert!(cd0(&two) > cd0(&one) && cd0(&one) > cd0(&alone), "{} {} {}", cd0(&two), cd0(&one), cd0(&alone));
    // Their motors burn beside the sustainer's: three H54s' impulse, then the boosters drop at
    // their burnout and each body lands on its own.
    let flight = fly(&two).unwrap();
    let [top, boosters] = flight.bodies() else { panic!("two bodies, got {}", flight.bodies().len()) };
    assert_eq!((top.name.as_str(), boosters.name.as_str()), ("sustainer", "boosters"));
    let burn_s = two.motors()[1].motor.burn_time_s();
    assert_eq!(boosters.separation_time_s, Some(burn_s));
    for body in [top, boosters] {
        assert_eq!(body.events.last().map(|e| e.kind), Some(EventKind::GroundHit), "{}", body.name);
    }
    // Two more motors' impulse carry the sustainer higher than its own does, the boosters'
    // weight and drag and all (1275 m against 1038 m).
    let solo = example::fly().unwrap();
    assert!(top.summary.apogee_m > 1.15 * solo.apogee_m(), "{} vs {}", top.summary.apogee_m, solo.apogee_m());
    // Both boosters drop as one body: the stack's mass is shared, none lost.
    let at = event(top, EventKind::Separation).time_s;
    let stack = top.recording.rows().iter().find(|row| row.0[0] == at).unwrap();
    let m = |row: &hpr_engine::flight::Sample| row.get("mass_kg").unwrap();
    let (up, down) = (event(top, EventKind::Separation).sample, event(boosters, EventKind::Separation).sample);
    assert!((m(stack) - m(&up) - 2.0 * m(&down)).abs() < 1e-9 * m(stack), "{} {} {}", m(stack), m(&up), m(&down));
    // The same flight bit for bit, and again from the design's JSON, which carries the set.
    assert_eq!(fly(&two).unwrap().to_json().unwrap(), flight.to_json().unwrap());
    let json = serde_json::to_string(two.design()).unwrap();
    assert!(json.contains("\"beside\":{\"count\":2,\"radial_m\":0.05"), "{json}");
    let back = Rocket::from_design(serde_json::from_str(&json).unwrap()).unwrap();
    assert_eq!(fly(&back).unwrap().to_json().unwrap(), flight.to_json().unwrap());
}

#[test]
fn beside_stages_that_cannot_fly_are_refused_naming_the_stage() {
    let mut rocket = example::rocket().unwrap();
    let bad = Beside { count: 0, radial_m: 0.05, angle_rad: 0.0, forward_end_m: 0.5 };
    assert_eq!(
        rocket.add_beside_stage("pods", bad).unwrap_err().to_string(),
        "stage `pods` flies beside the stack as copies off the axis: expected at least one copy and a distance of zero or more, got 0 copies at 0.05 m"
    );
    // Boosters that let go while a stage below them is still on.
    let mut two = with_boosters(0.05, 2);
    two.add_stage("booster").unwrap();
    two.add_tube(0.3, 0.00115, "kraft_phenolic", TubeOptions::default()).unwrap();
    two.separate("booster", Separation { event: SeparationEvent::Never, delay_s: 0.0 }).unwrap();
    assert_eq!(
        refused(&two),
        "stage `boosters`, beside the stack, separates at 3.500 s while stage `booster` below it is still on; hpr flies a beside stage's separation once the stages after it have dropped away"
    );
}

#[test]
fn a_dropped_stage_flies_nose_first_while_stable_and_tumbles_once_it_turns_over_when_not() {
    let column = |sample: &hpr_engine::flight::Sample, name: &str| sample.get(name).unwrap();
    // The boosters have no fins: alone, their open fronts lift ahead of their centres of mass,
    // and they turn over and tumble soon after they drop.
    let flight = fly(&with_boosters(0.05, 2)).unwrap();
    let [_, boosters] = flight.bodies() else { panic!("two bodies, got {}", flight.bodies().len()) };
    let dropped = event(boosters, EventKind::Separation);
    assert!(column(&dropped.sample, "static_margin_cal") < 0.0, "{:?}", dropped.sample);
    let tumble = event(boosters, EventKind::Tumble);
    assert!(tumble.time_s > dropped.time_s && tumble.time_s < dropped.time_s + 2.0, "{}", tumble.time_s);
    let alpha_deg = column(&tumble.sample, "angle_of_attack_rad").to_degrees();
    assert!((alpha_deg - 17.0).abs() < 0.5, "{alpha_deg}");
    // So is the example's booster, its three small fins too close to its CG.
    let flight = fly(&example::two_stage_rocket().unwrap()).unwrap();
    let [_, booster] = flight.bodies() else { panic!("two bodies, got {}", flight.bodies().len()) };
    assert!(column(&event(booster, EventKind::Separation).sample, "static_margin_cal") < 0.0);
    assert!(booster.events.iter().any(|e| e.kind == EventKind::Tumble));
    // On four fins twice as wide it is stable alone: it flies on nose first in 6-DOF (its
    // attitude turns with its path) and never tumbles.
    let flight = fly(&with_booster_fins(4, 0.12)).unwrap();
    let [_, booster] = flight.bodies() else { panic!("two bodies, got {}", flight.bodies().len()) };
    let dropped = event(booster, EventKind::Separation);
    assert!(column(&dropped.sample, "static_margin_cal") > 0.0, "{:?}", dropped.sample);
    assert!(booster.events.iter().all(|e| e.kind != EventKind::Tumble));
    let apogee = event(booster, EventKind::Apogee);
    assert!(column(&apogee.sample, "pitch_deg") < column(&dropped.sample, "pitch_deg") - 10.0);
}

/// The two-stage example rocket with its booster's fins `count` of them, each `span_m` wide.
fn with_booster_fins(count: u32, span_m: f64) -> Rocket {
    use hpr_engine::rocket::{CrossSection, FinOptions};
    let mut rocket = example::rocket().unwrap();
    rocket.set_ignition(0, Ignition { event: IgnitionEvent::BurnoutBelow, delay_s: 0.0 }).unwrap();
    rocket.add_stage("booster").unwrap();
    rocket.add_tube(example::BOOSTER_TUBE_M, 0.00115, "kraft_phenolic", TubeOptions::default()).unwrap();
    example::add_motor_mount(&mut rocket).unwrap();
    let fins = FinOptions {
        cross_section: CrossSection::Rounded,
        ..FinOptions::trapezoidal(0.12, 0.05, span_m, 0.06, 0.003175, "birch_plywood")
    };
    rocket.add_fins(count, fins).unwrap();
    rocket.set_motor(example::h54(None).unwrap()).unwrap();
    rocket
}

#[test]
fn a_dropped_stage_alone_flies_its_bodys_cross_flow_damping_against_its_turn() {
    use hpr_api::Vector3;
    use hpr_engine::airframe::Airframe;
    let rocket = example::two_stage_rocket().unwrap();
    assert!(rocket.cross_flow_damping().is_none());
    let staging = rocket.staging().unwrap().unwrap();
    assert!(staging.segments.iter().all(|segment| segment.rocket.cross_flow_damping().is_none()));
    let booster = &staging.dropped[0].rocket;
    let damping = booster.cross_flow_damping().unwrap();
    // The booster is a tube: ∫ d |x − x_cg|³ dx = d (a⁴ + b⁴) / 4 with a and b its ends from the CG.
    let cg_m = booster.mass_properties(30.0).unwrap().cg_m;
    let (a, b) = (cg_m, booster.length_m() - cg_m);
    let d = booster.reference_diameter_m();
    let tube = d * (a.powi(4) + b.powi(4)) / 4.0;
    assert!(
        (damping.lever_integral_m5(cg_m) - tube).abs() < 1e-3 * tube,
        "{} vs {tube}",
        damping.lever_integral_m5(cg_m)
    );
    let moment = damping.moment(1.2, &Vector3::new(0.0, 10.0, 0.0), cg_m);
    assert!(moment.y < 0.0 && moment.x == 0.0, "{moment:?}");
}
