//! Issue 12, case 2: a part OpenRocket repeats (the instance count of a launch lug, rail button
//! or ring) was built as one part per instance, so a thousand buttons were a thousand parts. It
//! is one part with a count and a spacing (`Repeat`), which must weigh, drag, guide and fly as
//! its instances placed one by one did, bit for bit.

use hpr_engine::airframe::Airframe;
use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_engine::rocket::{ComponentKind, Rocket};
use hpr_formats::from_file::{rocket_from_bytes, rocket_from_file, FromFileOptions};

const LEVEL_1: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/fixtures/ork/guides/level-1.ork");

fn options() -> FromFileOptions {
    FromFileOptions { recovery: true, ..FromFileOptions::default() }
}

/// `rocket` with every repeat written out as its instances, one part each, as the `.ork` reader
/// built them before: the same placement moved `spacing_m` aft per instance, and every index
/// that names a part (parents, motor mounts, stages) moved to match.
fn one_part_per_instance(rocket: &Rocket) -> Rocket {
    let mut design = rocket.design().clone();
    let mut first_of = Vec::with_capacity(design.components.len());
    let mut components = Vec::new();
    for component in &design.components {
        first_of.push(components.len());
        let repeat = component.kind.repeat();
        for k in 0..repeat.count {
            let mut part = component.clone();
            let shift = f64::from(k) * repeat.spacing_m;
            match &mut part.kind {
                ComponentKind::LaunchLug(l) => {
                    l.repeat = None;
                    l.placement.offset_m += shift;
                }
                ComponentKind::RailButton(b) => {
                    b.repeat = None;
                    b.placement.offset_m += shift;
                }
                ComponentKind::Ring(r) => {
                    r.repeat = None;
                    r.placement.offset_m += shift;
                }
                _ => {}
            }
            components.push(part);
        }
    }
    for part in &mut components {
        part.parent = part.parent.map(|p| first_of[p]);
    }
    for motor in &mut design.motors {
        motor.mount = first_of[motor.mount];
    }
    for stage in &mut design.stages {
        stage.first_component = first_of[stage.first_component];
    }
    design.components = components;
    Rocket::from_design(design).unwrap()
}

fn repeats(rocket: &Rocket) -> usize {
    rocket.components().iter().filter(|c| c.kind.repeat().count > 1).count()
}

/// The two rockets' structure and stability are the same numbers, their rail guides to
/// `guides_m` (0: bit for bit), and their drag at every speed and power to `drag_relative`.
fn assert_same_rocket(repeated: &Rocket, expanded: &Rocket, drag_relative: f64, guides_m: f64, what: &str) {
    assert_eq!(repeated.structure_mass(), expanded.structure_mass(), "{what}: the structure");
    for mach in [0.05, 0.3, 0.8, 0.95, 1.1, 1.6, 2.5] {
        for thrusting in [false, true] {
            let (a, b) =
                (repeated.drag_breakdown(mach, thrusting).unwrap(), expanded.drag_breakdown(mach, thrusting).unwrap());
            let what = format!("{what}: the drag at Mach {mach}, thrusting {thrusting}");
            if drag_relative == 0.0 {
                assert_eq!(a, b, "{what}");
            } else {
                for (x, y) in [(a.protrusions, b.protrusions), (a.overridden, b.overridden), (a.total, b.total)] {
                    assert!((x - y).abs() <= drag_relative * y.abs(), "{what}: {x} against {y}");
                }
                assert_eq!(
                    (a.friction, a.body_pressure, a.fin_pressure, a.base),
                    (b.friction, b.body_pressure, b.fin_pressure, b.base),
                    "{what}"
                );
            }
        }
    }
    let (a, b) = (repeated.rail_guides(), expanded.rail_guides());
    if guides_m == 0.0 {
        assert_eq!(a, b, "{what}: the rail guides");
    } else {
        for (x, y) in [(a.forward_m, b.forward_m), (a.aft_m, b.aft_m)] {
            assert!(x.zip(y).is_some_and(|(x, y)| (x - y).abs() <= guides_m) || x == y, "{what}: {a:?} against {b:?}");
        }
    }
    assert_eq!(repeated.margin(0.0, 0.3).unwrap(), expanded.margin(0.0, 0.3).unwrap(), "{what}: the margin");
}

fn flight(rocket: &Rocket) -> Flight {
    let site = Environment::new(32.99, -106.97, 1400.0).unwrap();
    Flight::new(rocket, &site, 2.0, FlightOptions::default()).unwrap()
}

#[test]
fn the_level_1_rockets_rail_buttons_are_one_part_and_fly_as_their_two_instances() {
    let design = rocket_from_file(LEVEL_1, &options()).unwrap();
    let rocket = &design.rocket;
    // Its two rail buttons, half a metre apart.
    let repeated: Vec<(String, u32, f64)> = rocket
        .components()
        .iter()
        .filter(|c| c.kind.repeat().count > 1)
        .map(|c| (c.name.clone(), c.kind.repeat().count, c.kind.repeat().spacing_m))
        .collect();
    assert_eq!(repeated, [("Rail buttons".to_string(), 2, 0.5)]);
    let expanded = one_part_per_instance(rocket);
    assert_eq!(expanded.components().len(), rocket.components().len() + 1);
    assert_same_rocket(rocket, &expanded, 0.0, 0.0, "level-1.ork");
    let (a, b) = (flight(rocket), flight(&expanded));
    assert_eq!(a.summary(), b.summary(), "the same flight, bit for bit");
    assert_eq!(a.apogee_m().to_bits(), b.apogee_m().to_bits());
}

#[test]
fn a_thousand_rail_buttons_are_one_part_that_weighs_and_drags_as_a_thousand() {
    let text = std::fs::read_to_string(LEVEL_1).unwrap();
    // The rail buttons' count of 2 (the only one in the file) made 1000, half a millimetre
    // apart, so that they still span half a metre of the tube.
    let (two_buttons, spaced) = ("<instancecount>2</instancecount>", "<instanceseparation>0.5</instanceseparation>");
    assert_eq!((text.matches(two_buttons).count(), text.matches(spaced).count()), (1, 1));
    let many = text
        .replace(two_buttons, "<instancecount>1000</instancecount>")
        .replace(spaced, "<instanceseparation>0.0005</instanceseparation>");
    let two = rocket_from_file(LEVEL_1, &options()).unwrap().rocket;
    let thousand = rocket_from_bytes(many.as_bytes(), "level-1.ork", &options()).unwrap().rocket;
    assert_eq!(thousand.components().len(), two.components().len(), "no part per instance");
    let buttons = thousand.components().iter().find(|c| matches!(c.kind, ComponentKind::RailButton(_))).unwrap();
    assert_eq!(buttons.kind.repeat().count, 1000);
    assert_eq!(
        thousand.instance_extents_m(thousand.components().iter().position(|c| c == buttons).unwrap()).count(),
        1000
    );
    let expanded = one_part_per_instance(&thousand);
    assert_eq!(expanded.components().len(), two.components().len() + 999);
    // A repeat's drag is its count times one instance's, where the instances' was a thousand
    // sums one after another: the same number but for the sum's rounding, a thousand roundings
    // against one.
    assert_same_rocket(&thousand, &expanded, 1e-12, 0.0, "1000 buttons");
    // 998 more buttons weigh 998 more buttons' mass.
    let ComponentKind::RailButton(button) = &buttons.kind else { unreachable!() };
    let added = thousand.structure_mass().mass_kg - two.structure_mass().mass_kg;
    assert!((added - 998.0 * button.mass_kg).abs() < 1e-9, "{added}");
}

#[test]
fn a_repeat_reads_back_from_the_rockets_json_as_itself() {
    let rocket = rocket_from_file(LEVEL_1, &options()).unwrap().rocket;
    let json = rocket.design_json().unwrap();
    assert!(json.contains("\"repeat\": {\n"), "{json}");
    let back = Rocket::from_json(&json).unwrap();
    assert_eq!(back.design(), rocket.design());
    assert_eq!(flight(&back).summary(), flight(&rocket).summary());
}

#[test]
fn a_repeat_of_no_parts_too_many_or_spaced_forward_is_refused_by_name() {
    let rocket = rocket_from_file(LEVEL_1, &options()).unwrap().rocket;
    let index = rocket.components().iter().position(|c| c.kind.repeat().count == 2).unwrap();
    let refused = |count: u32, spacing_m: f64| {
        let mut design = rocket.design().clone();
        if let ComponentKind::RailButton(b) = &mut design.components[index].kind {
            b.repeat = Some(hpr_engine::rocket::Repeat { count, spacing_m });
        }
        Rocket::from_design(design).unwrap_err().to_string()
    };
    let name = &rocket.components()[index].name;
    assert_eq!(refused(0, 0.1), format!("the rail button `{name}`'s repeat count must be 1 to 10000, got 0"));
    assert_eq!(refused(10_001, 0.1), format!("the rail button `{name}`'s repeat count must be 1 to 10000, got 10001"));
    assert_eq!(
        refused(2, -0.1),
        format!("the rail button `{name}`'s repeat spacing must be a finite number, zero or more, got -0.1 m")
    );
    // A repeat whose last instance lies far past the aft end is refused as a part would be.
    let far = refused(1000, 1.0);
    assert!(far.starts_with(&format!("the rail button `{name}` must be on the rocket")), "{far}");
}

/// Every `.ork` of the shared data flown in its default configuration: where it repeats a part,
/// the rocket with the repeat is the rocket with its instances, number for number.
#[test]
fn every_repeat_of_the_shared_ork_files_is_its_instances_shared_data() {
    let Some(data) = hpr_testing::shared_data("") else { return };
    hpr_models::link();
    let mut files = Vec::new();
    for folder in ["openrocket/examples", "ork-corpus"] {
        files.extend(hpr_formats::ork::ork_files_under(&data.join(folder)));
    }
    let (mut compared, mut staged) = (0, 0);
    for file in &files {
        let Ok(design) = rocket_from_file(file, &options()) else { continue };
        if repeats(&design.rocket) == 0 {
            continue;
        }
        let expanded = one_part_per_instance(&design.rocket);
        let what = file.display().to_string();
        assert_same_rocket(&design.rocket, &expanded, 0.0, 0.0, &what);
        compared += 1;
        // A staged rocket's pieces: the stacks flown on and the stages that drop away.
        let (Some(a), Some(b)) = (design.rocket.staging().unwrap(), expanded.staging().unwrap()) else { continue };
        let pieces = |s: &hpr_engine::rocket::Staging| {
            s.segments
                .iter()
                .map(|x| x.rocket.clone())
                .chain(s.dropped.iter().map(|x| x.rocket.clone()))
                .collect::<Vec<_>>()
        };
        for (n, (x, y)) in pieces(&a).iter().zip(pieces(&b)).enumerate() {
            if repeats(x) > 0 {
                println!("{what}: piece {n} repeats a part");
            }
            // A piece measures a part placed from the nose tip from its own front: the instance k
            // spacings aft is (offset - front) + k spacing there, where written out one by one it
            // was (offset + k spacing) - front, which may differ in the last bit.
            assert_same_rocket(x, &y, 0.0, 1e-12, &format!("{what}, piece {n}"));
            staged += 1;
        }
    }
    println!("{compared} of {} designs repeat a part; each is its instances, and so are the {staged} pieces of the staged ones", files.len());
    assert!(compared >= 50, "expected most of the corpus to repeat a part (two rail buttons), found {compared}");
}
