//! The `.ork` reader on the project's own fixtures (`validation/fixtures/ork/reader/`): every
//! component, the format-version quirks, the three containers, broken files, and random bytes.

#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

use std::io::Write;

use hpr_formats::ork::{
    read_ork_bytes, AutoLength, AxialMethod, ComponentKind, Container, DeployEvent, Dimensions, Finish, IgnitionEvent,
    Planform, ReferenceType, Wall,
};
use proptest::prelude::*;

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/fixtures/ork/reader");

fn fixture(name: &str) -> Vec<u8> {
    std::fs::read(format!("{FIXTURES}/{name}")).unwrap()
}

fn gzip(bytes: &[u8]) -> Vec<u8> {
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    encoder.write_all(bytes).unwrap();
    encoder.finish().unwrap()
}

fn zip_of(entries: &[(&str, &[u8])]) -> Vec<u8> {
    let mut out = std::io::Cursor::new(Vec::new());
    let mut writer = zip::ZipWriter::new(&mut out);
    for (name, bytes) in entries {
        writer.start_file(*name, zip::write::SimpleFileOptions::default()).unwrap();
        writer.write_all(bytes).unwrap();
    }
    writer.finish().unwrap();
    out.into_inner()
}

#[test]
fn every_component_kind_is_read_with_its_values() {
    let document = read_ork_bytes(&fixture("every-component-v1.10.ork"), "every.ork").unwrap();
    assert_eq!(document.format_version.to_string(), "1.10");
    assert_eq!(document.container, Container::PlainXml);
    assert_eq!(document.rocket.reference, ReferenceType::Custom { length_m: 0.06 });
    let kinds: std::collections::HashSet<ComponentKind> = document.components().iter().map(|c| c.kind).collect();
    for (kind, element) in ComponentKind::ALL {
        assert!(kinds.contains(&kind), "no <{element}> read");
    }
    let by_name = |name: &str| *document.components().iter().find(|c| c.name == name).unwrap();

    let nose = by_name("Nose");
    assert_eq!(nose.finish, Some(Finish::Smooth));
    assert_eq!(nose.overrides.mass_kg, Some(0.12));
    assert_eq!(nose.overrides.cg_m, Some(0.15));
    assert!(!nose.overrides.mass_covers_subcomponents);
    let Dimensions::Symmetric { shape, aft_radius, aft_shoulder, wall, .. } = &nose.dimensions else { panic!() };
    assert_eq!(shape, "haack");
    assert_eq!(*aft_radius, AutoLength::Auto { cached_m: Some(0.0275) });
    assert!(aft_shoulder.unwrap().capped);
    assert_eq!(*wall, Wall::Shell { thickness_m: 0.002 });

    let Dimensions::Symmetric { wall, fore_shoulder, .. } = &by_name("Shoulder").dimensions else { panic!() };
    assert_eq!((*wall, *fore_shoulder), (Wall::Filled, None));
    assert_eq!(by_name("Shoulder").overrides.cd, Some(0.05));

    let mount = by_name("Mount");
    let Dimensions::InnerTube { cluster, .. } = &mount.dimensions else { panic!() };
    assert_eq!((cluster.layout.as_str(), cluster.count, cluster.rotation_deg), ("3-ring", 3, 15.0));
    let motor_mount = mount.motor_mount.as_ref().unwrap();
    let motor = motor_mount.motor("cfg-a").unwrap();
    assert_eq!((motor.manufacturer.as_str(), motor.designation.as_str(), motor.delay_s), ("AeroTech", "H128W", None));
    assert_eq!(motor_mount.motor("cfg-b").unwrap().delay_s, Some(10.0));
    assert_eq!(motor_mount.ignition_for("cfg-a").event, IgnitionEvent::Launch);
    assert_eq!(motor_mount.ignition_for("cfg-a").delay_s, 0.25);
    assert_eq!(motor_mount.ignition_for("cfg-b").event, IgnitionEvent::Automatic);
    assert_eq!(motor_mount.overhang_m, 0.01);

    let main = by_name("Main");
    let deployment = main.deployment.as_ref().unwrap();
    assert_eq!((deployment.default.event.clone(), deployment.default.altitude_m), (DeployEvent::Altitude, 150.0));
    assert_eq!(deployment.for_configuration("cfg-b").event, DeployEvent::Apogee);
    let Dimensions::Parachute { cd, diameter_m, line_count, .. } = main.dimensions else { panic!() };
    assert_eq!((cd, diameter_m, line_count), (Some(1.5), 0.9, 8));
    let Dimensions::Streamer { cd, .. } = by_name("Streamer").dimensions else { panic!() };
    assert_eq!(cd, None, "cd auto is read as none");

    let ring = by_name("Ring");
    assert_eq!((ring.instance_count, ring.instance_separation_m), (2, 0.2));
    let Dimensions::Ring { outer_radius, inner_radius, .. } = ring.dimensions else { panic!() };
    assert_eq!(outer_radius.known_m(), Some(0.031));
    assert_eq!(inner_radius.and_then(AutoLength::known_m), Some(0.0195));

    let Dimensions::Fins(fins) = &by_name("Fins").dimensions else { panic!() };
    assert_eq!((fins.count, fins.angle_offset_deg, fins.cant_deg), (4, 45.0, 0.5));
    assert_eq!(fins.tab.as_ref().unwrap().relative_to, "front");
    assert_eq!(fins.fillet_material.as_ref().unwrap().density, 1100.0);
    let Dimensions::Fins(free) = &by_name("Free form").dimensions else { panic!() };
    let Planform::FreeForm { points_m } = &free.planform else { panic!() };
    assert_eq!(points_m.len(), 4);
    let canards = by_name("Canards");
    assert_eq!(canards.axial.method, AxialMethod::Top, "legacy <position> read when <axialoffset> is absent");
    let Dimensions::TubeFins { count, radius, .. } = by_name("Tube fins").dimensions else { panic!() };
    assert_eq!((count, radius.known_m()), (6, Some(0.0125)));

    let stage = &document.rocket.stages[0];
    let separation = stage.separation.as_ref().unwrap();
    assert_eq!(separation.for_configuration("cfg-b").event, "burnout");
    assert_eq!(separation.for_configuration("cfg-a").event, "ejection");
    assert_eq!(by_name("Pods").instance_count, 2);
    assert_eq!(by_name("Strap-ons").instance_count, 3);
    assert_eq!(document.rocket.configurations[0].stage_active, vec![(0, true), (1, false)]);
    assert!(document.rocket.configurations[0].is_default);
    assert_eq!(document.rocket.configurations[0].name.as_deref(), Some("single H"));
}

#[test]
fn a_stored_simulation_keeps_conditions_summary_and_series() {
    let document = read_ork_bytes(&fixture("every-component-v1.10.ork"), "every.ork").unwrap();
    let simulation = &document.simulations[0];
    assert_eq!((simulation.name.as_str(), simulation.status.as_str()), ("Sim A", "uptodate"));
    let conditions = &simulation.conditions;
    assert_eq!(conditions.configuration_id.as_deref(), Some("cfg-a"));
    assert_eq!((conditions.rod_length_m, conditions.rod_angle_deg), (Some(1.5), Some(5.0)));
    // The 1.10 average-wind block wins over the legacy elements.
    assert_eq!(conditions.wind_speed_m_s, Some(3.0));
    assert_eq!(conditions.wind_from_rad, Some(std::f64::consts::PI));
    assert!((conditions.wind_turbulence.unwrap() - 0.1).abs() < 1e-12);
    assert_eq!(conditions.wind_levels.len(), 1);
    assert_eq!((conditions.base_temperature_k, conditions.base_pressure_pa), (Some(300.0), Some(86000.0)));
    assert_eq!(simulation.extensions.len(), 1);
    let data = simulation.flight_data.as_ref().unwrap();
    assert_eq!((data.max_altitude_m, data.ground_hit_velocity_m_s), (Some(512.5), Some(5.5)));
    assert_eq!(data.warnings, vec!["Recovery device deployment at high speed".to_string()]);
    let branch = &data.branches[0];
    assert_eq!(branch.first_value("CG location"), Some(0.61));
    assert_eq!(branch.first_value("Stability margin calibers"), Some(3.1));
    assert!(branch.rows[1][4].is_nan() && branch.rows[1][5].is_nan(), "NaN and empty values are missing");
    assert_eq!(branch.events, vec![(0.0, "launch".to_string()), (10.1, "apogee".to_string())]);
}

#[test]
fn format_1_0_quirks_are_read_and_unknown_parts_noted() {
    let document = read_ork_bytes(&fixture("legacy-v1.0.ork"), "legacy.ork").unwrap();
    assert_eq!(document.format_version.to_string(), "1.0");
    let body = *document.components().iter().find(|c| c.name == "Body tube").unwrap();
    let Dimensions::BodyTube { radius, .. } = body.dimensions else { panic!() };
    assert_eq!(radius, AutoLength::Auto { cached_m: None });
    assert!(body.overrides.mass_covers_subcomponents, "the single 1.0 flag covers the mass");
    let mount = document.components().iter().find_map(|c| c.motor_mount.clone()).unwrap();
    assert_eq!(mount.motors.len(), 2);
    assert_eq!((mount.ignition.event.clone(), mount.overhang_m), (IgnitionEvent::Automatic, 0.003));
    assert!(document.rocket.configurations.iter().all(|c| c.stage_active.is_empty()));
    assert!(document.rocket.configurations[1].is_default);
    assert!(document.notes.iter().any(|note| note.contains("passed over <someday>")), "notes: {:?}", document.notes);
    assert_eq!(document.simulations[0].extensions, vec!["com.example.MyListener".to_string()]);
    assert_eq!(document.simulations[0].flight_data, None);
}

#[test]
fn gzip_and_zip_containers_read_the_same_design() {
    let plain = fixture("legacy-v1.0.ork");
    let from_plain = read_ork_bytes(&plain, "x.ork").unwrap();
    let from_gzip = read_ork_bytes(&gzip(&plain), "x.ork").unwrap();
    let from_zip = read_ork_bytes(&zip_of(&[("rocket.ork", &plain), ("decals/a.png", b"png")]), "x.ork").unwrap();
    assert_eq!(from_gzip.container, Container::Gzip);
    assert_eq!(from_zip.container, Container::Zip);
    assert_eq!(from_zip.attachments, vec!["decals/a.png".to_string()]);
    assert_eq!(from_plain.rocket, from_gzip.rocket);
    assert_eq!(from_plain.rocket, from_zip.rocket);
}

#[test]
fn broken_files_get_clear_errors() {
    let cases: [(&[u8], &str); 7] = [
        (b"", "x.ork line 1: expected an xml root element, found none"),
        (b"<rocket/>", "x.ork line 1: expected an <openrocket> root element, found <rocket>"),
        (b"<openrocket><rocket/></openrocket>", "x.ork line 1: expected a version attribute on <openrocket>, found none"),
        (b"<openrocket version=\"2.0\"><rocket/></openrocket>", "x.ork line 1: expected an OpenRocket format version from 1.0 to 1.11, found 2.0"),
        (b"<openrocket version=\"1.4\"></openrocket>", "x.ork line 1: expected a <rocket> element inside <openrocket>, found none"),
        (
            b"<openrocket version=\"1.4\"><rocket><subcomponents><stage><subcomponents>\n<bodytube><length>long</length></bodytube></subcomponents></stage></subcomponents></rocket></openrocket>",
            "x.ork line 2: expected a number in <length>, found \"long\"",
        ),
        (b"PK\x03\x04garbage", "x.ork: expected a zip archive (the file starts with PK), found"),
    ];
    for (bytes, expected) in cases {
        let message = read_ork_bytes(bytes, "x.ork").unwrap_err().to_string();
        assert!(message.starts_with(expected), "expected `{expected}`, got `{message}`");
    }
    let full = fixture("every-component-v1.10.ork");
    let message = read_ork_bytes(&full[..full.len() / 2], "half.ork").unwrap_err().to_string();
    assert!(message.contains("cut short") || message.contains("expected"), "{message}");
}

#[test]
fn a_newer_minor_version_is_read_with_a_note() {
    let text = b"<openrocket version=\"1.12\"><rocket><subcomponents><stage/></subcomponents></rocket></openrocket>";
    let document = read_ork_bytes(text, "new.ork").unwrap();
    assert!(document.notes.iter().any(|note| note.contains("1.12 is newer")), "{:?}", document.notes);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_give_errors_not_panics(bytes in proptest::collection::vec(any::<u8>(), 0..2048)) {
        let _ = read_ork_bytes(&bytes, "random.ork");
        let mut zipped = b"PK".to_vec();
        zipped.extend_from_slice(&bytes);
        let _ = read_ork_bytes(&zipped, "random.ork");
        let mut gzipped = vec![0x1f, 0x8b];
        gzipped.extend_from_slice(&bytes);
        let _ = read_ork_bytes(&gzipped, "random.ork");
    }

    #[test]
    fn truncated_files_give_errors_not_panics(cut in 0.0f64..1.0, container in 0usize..3) {
        let plain = fixture("every-component-v1.10.ork");
        let bytes = match container { 0 => plain, 1 => gzip(&plain), _ => zip_of(&[("rocket.ork", &plain)]) };
        // Truncation is proportional, so every part of the file gets cut somewhere.
        let end = ((bytes.len() as f64) * cut) as usize;
        let result = read_ork_bytes(&bytes[..end], "cut.ork");
        prop_assert!(result.is_err() || (container == 0 && bytes[end..].iter().all(u8::is_ascii_whitespace)));
    }

    #[test]
    fn mutated_xml_gives_errors_not_panics(position in 0usize..20000, byte in any::<u8>()) {
        let mut bytes = fixture("every-component-v1.10.ork");
        let index = position % bytes.len();
        bytes[index] = byte;
        let _ = read_ork_bytes(&bytes, "mutated.ork");
    }
}
