//! From a `.ork` tree to a flyable rocket: what is flown, what is noted, what is refused and
//! how the refusal reads. Small designs are written here, in OpenRocket's format.

#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

use hpr_api::HprError;
use hpr_formats::ork::{read_ork_bytes, rocket_from_ork, OrkFlightOptions};

/// A one-stage design: a nose, a tube holding `parts` and a motor tube with an AeroTech H128W
/// whose ignition is `ignition`; `stages` adds more stages after the first.
fn design(parts: &str, ignition: &str, stages: &str) -> Vec<u8> {
    format!(
        r#"<openrocket version="1.9" creator="hpr test"><rocket><name>t</name>
<motorconfiguration configid="c1" default="true"><stage number="0" active="true"/><stage number="1" active="true"/></motorconfiguration>
<subcomponents><stage><name>Sustainer</name><subcomponents>
<nosecone><name>Nose</name><material type="bulk" density="1050.0">ABS</material><length>0.2</length><thickness>0.002</thickness>
<shape>ogive</shape><shapeparameter>1.0</shapeparameter><aftradius>0.03</aftradius></nosecone>
<bodytube><name>Tube</name><material type="bulk" density="1300.0">Blue tube</material><length>0.8</length><thickness>0.0015</thickness><radius>auto</radius>
<subcomponents>
<innertube><name>Mount</name><axialoffset method="bottom">0.0</axialoffset><material type="bulk" density="958.0">KP</material><length>0.25</length>
<outerradius>0.0155</outerradius><thickness>0.0008</thickness><clusterconfiguration>single</clusterconfiguration>
<motormount>{ignition}<overhang>0.0</overhang><motor configid="c1"><manufacturer>AeroTech</manufacturer><designation>H128W</designation><delay>6</delay></motor></motormount></innertube>
<trapezoidfinset><name>Fins</name><fincount>3</fincount><axialoffset method="bottom">0.0</axialoffset><material type="bulk" density="630.0">Ply</material>
<thickness>0.003</thickness><crosssection>square</crosssection><rootchord>0.12</rootchord><tipchord>0.05</tipchord><sweeplength>0.06</sweeplength><height>0.07</height></trapezoidfinset>
{parts}
</subcomponents></bodytube></subcomponents></stage>{stages}</subcomponents></rocket></openrocket>"#
    )
    .into_bytes()
}

const AT_LAUNCH: &str = "<ignitionevent>automatic</ignitionevent><ignitiondelay>0.0</ignitiondelay>";

fn fly(bytes: &[u8], recovery: bool) -> Result<hpr_formats::ork::OrkFlightDesign, HprError> {
    let document = read_ork_bytes(bytes, "t.ork").unwrap();
    rocket_from_ork(&document, &OrkFlightOptions { recovery, ..OrkFlightOptions::default() })
}

#[test]
fn a_plain_design_flies_with_its_motor_and_parachute() {
    let chute = r#"<parachute><name>Chute</name><axialoffset method="top">0.05</axialoffset><packedlength>0.05</packedlength><packedradius>0.02</packedradius>
<cd>auto</cd><material type="surface" density="0.067">Nylon</material><deployevent>apogee</deployevent><deployaltitude>0</deployaltitude><deploydelay>1.0</deploydelay>
<diameter>0.9</diameter><linecount>8</linecount><linelength>0.9</linelength><linematerial type="line" density="0.001">Line</linematerial></parachute>"#;
    let design = fly(&design(chute, AT_LAUNCH, ""), true).unwrap();
    let rocket = &design.rocket;
    assert_eq!(design.configuration_label.as_deref(), Some("[H128W-6]"));
    assert_eq!(rocket.motors().len(), 1);
    assert_eq!(rocket.motors()[0].motor.delay_s(), Some(6.0));
    assert_eq!(rocket.parachute_devices().len(), 1);
    let chute = &rocket.parachute_devices()[0];
    assert_eq!((chute.trigger, chute.lag_s), (hpr_engine::airframe::Trigger::Apogee, 1.0));
    // cd auto is OpenRocket's 0.8 on the canopy's full area.
    let area = std::f64::consts::PI * 0.45 * 0.45;
    let json = serde_json::to_value(&chute.drag).unwrap();
    assert_eq!(json["drag_coefficient"], 0.8, "{json}");
    assert!((0.8 * area - 0.508_938).abs() < 1e-5);
    // The tube's auto radius is the nose's.
    assert_eq!(rocket.reference_diameter_m(), 0.06);
}

#[test]
fn an_air_start_is_a_motor_lit_after_its_delay() {
    let late = "<ignitionevent>launch</ignitionevent><ignitiondelay>2.0</ignitiondelay>";
    let rocket = fly(&design("", late, ""), false).unwrap().rocket;
    let ignition = rocket.motors()[0].ignition;
    assert_eq!((ignition.event, ignition.delay_s), (hpr_engine::rocket::IgnitionEvent::Launch, 2.0));
    assert_eq!(hpr_engine::airframe::Airframe::ignitions_s(&rocket), vec![(0, 2.0)]);
    let never = "<ignitionevent>never</ignitionevent><ignitiondelay>0.0</ignitiondelay>";
    let HprError::InvalidInput(message) = fly(&design("", never, ""), false).unwrap_err() else { panic!() };
    assert!(message.ends_with("expected a motor lit at launch, found none; fly one with --motor"), "{message}");
}

#[test]
fn tube_fins_fly_with_their_lift_drag_and_mass() {
    let tube_fins = |radius: &str| {
        format!(
            r#"<tubefinset><name>Rings</name><instancecount>6</instancecount><axialoffset method="bottom">0.0</axialoffset>
<material type="bulk" density="680.0">Card</material><length>0.08</length><radius>{radius}</radius><thickness>0.0005</thickness></tubefinset>"#
        )
    };
    let rocket = fly(&design(&tube_fins("0.01"), AT_LAUNCH, ""), false).unwrap().rocket;
    let tubes = rocket
        .components()
        .iter()
        .find_map(|c| match &c.kind {
            hpr_engine::rocket::ComponentKind::TubeFinSet(t) => Some(t.clone()),
            _ => None,
        })
        .unwrap();
    assert_eq!((tubes.count, tubes.length_m, tubes.outer_radius_m, tubes.wall_m), (6, 0.08, 0.01, 0.0005));
    // Six tubes of π(0.01² − 0.0095²)·0.08 m³ at 680 kg/m³.
    let bare = fly(&design("", AT_LAUNCH, ""), false).unwrap().rocket;
    let tube_kg = 6.0 * std::f64::consts::PI * (0.01f64.powi(2) - 0.0095f64.powi(2)) * 0.08 * 680.0;
    let added = rocket.mass_properties(0.0).unwrap().mass_kg - bare.mass_properties(0.0).unwrap().mass_kg;
    assert!((added - tube_kg).abs() < 1e-9, "{added} vs {tube_kg}");
    // They add drag, and lift aft of the centre of mass: the margin grows.
    assert!(rocket.cd0(0.3, false).unwrap() > bare.cd0(0.3, false).unwrap());
    let margin = |r: &hpr_engine::rocket::Rocket| r.static_margin_cal(0.0, 0.3).unwrap();
    assert!(margin(&rocket) > margin(&bare) + 0.3, "{} vs {}", margin(&rocket), margin(&bare));
    // An automatic radius is the one at which six tubes touch: the body's own (0.03 m).
    let auto = fly(&design(&tube_fins("auto"), AT_LAUNCH, ""), false).unwrap().rocket;
    let radius = auto.components().iter().find_map(|c| match &c.kind {
        hpr_engine::rocket::ComponentKind::TubeFinSet(t) => Some(t.outer_radius_m),
        _ => None,
    });
    assert!((radius.unwrap() - 0.03).abs() < 1e-12, "{radius:?}");
}

/// Two boosters on the tube's surface, `gap` m beyond it, each a 0.3 m tube of 15 mm radius;
/// with an H128W of their own when `powered`.
fn boosters(gap: &str, powered: bool) -> String {
    let motor = if powered {
        r#"<motormount><ignitionevent>automatic</ignitionevent><ignitiondelay>0.0</ignitiondelay><overhang>0.0</overhang>
<motor configid="c1"><type>reload</type><manufacturer>AeroTech</manufacturer><designation>H128W</designation><diameter>0.029</diameter><length>0.194</length><delay>0.0</delay></motor></motormount>"#
    } else {
        ""
    };
    format!(
        r#"<parallelstage><name>Boosters</name><instancecount>2</instancecount><radiusoffset method="relative">{gap}</radiusoffset><angleoffset method="relative">90.0</angleoffset><axialoffset method="bottom">0.0</axialoffset>
<separationevent>burnout</separationevent><separationdelay>0.0</separationdelay>
<subcomponents><bodytube><name>B</name><material type="bulk" density="680.0">Card</material><length>0.3</length><thickness>0.0005</thickness><radius>0.015</radius>{motor}</bodytube></subcomponents></parallelstage>"#
    )
}

#[test]
fn boosters_fly_beside_the_stack_and_separate_at_their_event() {
    let rocket = fly(&design(&boosters("0.005", true), AT_LAUNCH, ""), false).unwrap().rocket;
    let stages = rocket.stages();
    assert_eq!(stages.iter().map(|s| s.name.as_str()).collect::<Vec<_>>(), ["Sustainer", "Boosters"]);
    let beside = stages[1].beside.unwrap();
    // The tube's 0.03 m radius, the booster's 0.015 m and the 5 mm gap; the set's aft end at the
    // tube's (0.2 m nose, 0.8 m tube).
    assert_eq!(beside.count, 2);
    assert!((beside.radial_m - 0.05).abs() < 1e-12, "{}", beside.radial_m);
    assert!((beside.angle_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert!((beside.forward_end_m - 0.7).abs() < 1e-12, "{}", beside.forward_end_m);
    assert_eq!(stages[1].separation.event, hpr_engine::rocket::SeparationEvent::Burnout);
    // OpenRocket's automatic ignition lights boosters at launch.
    assert!(rocket.motors().iter().all(|m| m.ignition.is_at_launch()));
    let plan = rocket.staging().unwrap().unwrap();
    let h128_burn_s = rocket.motors()[1].motor.burn_time_s();
    assert_eq!((plan.dropped.len(), plan.dropped[0].separation_s), (1, h128_burn_s));
    // With no motor of their own in the configuration they never let go, as in OpenRocket.
    let riding = fly(&design(&boosters("0.0", false), AT_LAUNCH, ""), false).unwrap().rocket;
    assert_eq!(riding.stages()[1].separation.event, hpr_engine::rocket::SeparationEvent::Never);
    assert!(riding.staging().unwrap().is_none(), "nothing leaves the stack: one rocket");
    assert!(riding.notes().iter().any(|n| n.contains("it stays on to the ground")), "{:?}", riding.notes());
}

#[test]
fn pods_with_motors_fly_beside_the_stack_and_stay_on() {
    let pods = boosters("0.0", true)
        .replace("parallelstage", "podset")
        .replace("<separationevent>burnout</separationevent><separationdelay>0.0</separationdelay>\n", "");
    let rocket = fly(&design(&pods, AT_LAUNCH, ""), false).unwrap().rocket;
    let stages = rocket.stages();
    assert_eq!(stages[1].separation.event, hpr_engine::rocket::SeparationEvent::Never);
    assert_eq!(stages[1].beside.map(|b| b.count), Some(2));
    assert_eq!(rocket.motors().len(), 2);
    assert!(rocket.staging().unwrap().is_none());
    assert!(
        rocket.notes().iter().any(|n| n.contains("2 pods with motors flown beside the stack")),
        "{:?}",
        rocket.notes()
    );
}

#[test]
fn unpowered_pods_fly_beside_the_stack_and_phantom_pods_as_masses_with_a_note() {
    let pods = r#"<podset><name>Pods</name><instancecount>2</instancecount><radiusoffset method="surface">0.0</radiusoffset><axialoffset method="top">0.1</axialoffset>
<subcomponents><bodytube><name>Pod</name><material type="bulk" density="1000.0">Card</material><length>0.2</length><thickness>0.001</thickness><radius>0.01</radius></bodytube></subcomponents></podset>"#;
    let with = fly(&design(pods, AT_LAUNCH, ""), false).unwrap().rocket;
    let without = fly(&design("", AT_LAUNCH, ""), false).unwrap().rocket;
    // Two tubes of π(0.01² − 0.009²)·0.2 m³ at 1000 kg/m³, beside the stack for good.
    let pod_kg = 2.0 * std::f64::consts::PI * (0.01f64.powi(2) - 0.009f64.powi(2)) * 0.2 * 1000.0;
    let added = with.mass_properties(0.0).unwrap().mass_kg - without.mass_properties(0.0).unwrap().mass_kg;
    assert!((added - pod_kg).abs() < 1e-9, "added {added} kg, expected {pod_kg} kg");
    assert_eq!(with.stages()[1].beside.map(|b| b.count), Some(2));
    assert_eq!(with.stages()[1].separation.event, hpr_engine::rocket::SeparationEvent::Never);
    assert!(with.staging().unwrap().is_none(), "pods never leave the stack: one rocket");
    assert!(
        with.notes().iter().any(|n| n.contains("2 pods flown beside the stack with their own lift and drag")),
        "{:?}",
        with.notes()
    );
    // Their tubes add drag of their own.
    let cd = |r: &hpr_engine::rocket::Rocket| r.drag_breakdown(0.3, false).unwrap().total;
    assert!(cd(&with) > cd(&without), "{} against {}", cd(&with), cd(&without));
    // A "phantom" pod (a tube of no length, OpenRocket's way to hold fins off the axis) is no
    // body: its fins fly on the main body, as before.
    let phantom = r#"<podset><name>Wing pod</name><instancecount>1</instancecount><axialoffset method="top">0.1</axialoffset>
<subcomponents><bodytube><name>(phantom body)</name><material type="bulk" density="1000.0">Card</material><length>0.0</length><thickness>0.0</thickness><radius>0.0</radius>
<subcomponents><trapezoidfinset><name>Wing</name><fincount>2</fincount><axialoffset method="bottom">0.0</axialoffset><material type="bulk" density="630.0">Ply</material>
<thickness>0.003</thickness><crosssection>square</crosssection><rootchord>0.05</rootchord><tipchord>0.03</tipchord><sweeplength>0.01</sweeplength><height>0.04</height></trapezoidfinset></subcomponents></bodytube></subcomponents></podset>"#;
    let winged = fly(&design(phantom, AT_LAUNCH, ""), false).unwrap().rocket;
    assert!(winged.stages().is_empty(), "{:?}", winged.stages());
    assert!(winged.notes().iter().any(|n| n.contains("1 pods flown as masses")), "{:?}", winged.notes());
    assert!(winged.components().iter().any(|c| c.name == "Wing"));
    // So is a pod inside the body it sits on (vanes round a motor tube, on the axis).
    let inside = pods.replace(
        r#"<radiusoffset method="surface">0.0</radiusoffset>"#,
        r#"<radiusoffset method="free">0.0</radiusoffset>"#,
    );
    let vanes = fly(&design(&inside, AT_LAUNCH, ""), false).unwrap().rocket;
    assert!(vanes.stages().is_empty(), "{:?}", vanes.stages());
    assert!(vanes.notes().iter().any(|n| n.contains("2 pods flown as masses")), "{:?}", vanes.notes());
}

#[test]
fn a_second_stage_is_a_stage_with_its_separation_and_one_that_never_comes_is_refused_by_name() {
    let booster = |event: &str| {
        format!(
            r#"<stage><name>Booster</name><separationevent>{event}</separationevent><separationdelay>0.5</separationdelay><subcomponents>
<bodytube><name>Booster tube</name><material type="bulk" density="1300.0">Blue</material><length>0.3</length><thickness>0.0015</thickness><radius>0.03</radius></bodytube>
</subcomponents></stage>"#
        )
    };
    // The motor sits in the upper stage, which is not the bottom one: `automatic` would be the
    // booster's ejection charge, so it is lit at launch explicitly.
    let launch = "<ignitionevent>launch</ignitionevent><ignitiondelay>0.0</ignitiondelay>";
    let staged = fly(&design("", launch, &booster("launch")), false).unwrap().rocket;
    let stages = staged.stages();
    assert_eq!(stages.iter().map(|s| s.name.as_str()).collect::<Vec<_>>(), ["Sustainer", "Booster"]);
    assert_eq!(stages[1].separation.event, hpr_engine::rocket::SeparationEvent::Launch);
    assert_eq!(stages[1].separation.delay_s, 0.5);
    let plan = staged.staging().unwrap().unwrap();
    assert_eq!((plan.segments.len(), plan.dropped.len(), plan.dropped[0].separation_s), (2, 1, 0.5));
    // The booster has no motor, so its ejection charge never comes.
    let stacked = fly(&design("", launch, &booster("ejection")), false).unwrap().rocket;
    let HprError::InvalidInput(message) = stacked.staging().unwrap_err() else { panic!() };
    assert_eq!(
        message,
        "stage `Booster` separates at ejection, which never comes: no motor of stage `Booster` has an ejection charge (a delay)"
    );
    let HprError::Unsupported(message) = fly(&design("", launch, &booster("apogee")), false).unwrap_err() else {
        panic!()
    };
    assert!(message.contains("stage `Booster` (line 14) separates at `apogee`"), "{message}");
}

#[test]
fn a_motor_missing_from_the_catalogue_is_named() {
    let bytes = String::from_utf8(design("", AT_LAUNCH, "")).unwrap().replace("H128W", "Z9999X");
    let HprError::NotFound(message) = fly(bytes.as_bytes(), false).unwrap_err() else { panic!() };
    assert!(message.contains("found 1 not there: AeroTech Z9999X"), "{message}");
    assert!(message.ends_with("fly another with --motor"), "{message}");
}
