//! Issue 12, case 13: a motor name that fits several curves (`G80`: AeroTech's files hold a
//! 94 N s and a 116 N s curve; `K550W`: an `.eng` and an `.rse` curve) takes one by the
//! catalogue's documented rule, lists every curve it fits, lets each be named exactly (its
//! file, its digest) and says which it took where a flight is set up (`hpr sim --motor`, an
//! `.ork` motor with no digest of the catalogue's).

use hpr_formats::catalog::{self, catalog_matches, choice_note, find_entry, find_entry_for_design};
use hpr_formats::from_file::motor_name_note;

fn first_source(entry: &catalog::CatalogEntry) -> &str {
    entry.sources.first().map_or("", String::as_str)
}

#[test]
fn an_ambiguous_name_lists_every_curve_it_fits_the_one_taken_first() {
    let g80: Vec<(&str, String)> = catalog_matches("G80")
        .unwrap()
        .into_iter()
        .map(|entry| (first_source(entry), format!("{:.1}", entry.info().total_impulse_ns)))
        .collect();
    assert_eq!(g80, [("AeroTech_G80_2.eng", "94.0".into()), ("AeroTech_G80_3.eng", "116.3".into())]);
    assert!(std::ptr::eq(catalog_matches("G80").unwrap()[0], find_entry("G80").unwrap()));
    // The curve OpenRocket's examples flew comes first.
    let k550: Vec<&str> = catalog_matches("K550W").unwrap().into_iter().map(first_source).collect();
    assert_eq!(k550, ["AeroTech_K550.eng", "AeroTech_K550.rse"]);
    assert_eq!(catalog_matches("H54").unwrap().len(), 1);
}

#[test]
fn each_curve_is_named_exactly_by_its_file_or_its_digest() {
    for entry in catalog_matches("G80").unwrap() {
        assert!(std::ptr::eq(find_entry(first_source(entry)).unwrap(), entry));
        assert!(std::ptr::eq(find_entry(entry.openrocket_digest()).unwrap(), entry));
        assert!(std::ptr::eq(find_entry(&entry.openrocket_digest().to_ascii_uppercase()).unwrap(), entry));
    }
}

#[test]
fn the_curve_taken_is_noted_unless_it_was_named_exactly() {
    let taken = find_entry("G80").unwrap();
    let note = choice_note("G80", taken).unwrap();
    assert!(
        note.starts_with("motor `G80` fits 2 curves of AeroTech G80: took AeroTech_G80_2.eng (94.0 N s)"),
        "{note}"
    );
    assert!(note.contains("not AeroTech_G80_3.eng (116.3 N s)"), "{note}");
    assert_eq!(motor_name_note("G80").as_deref(), Some(note.as_str()));
    assert_eq!(motor_name_note("AeroTech_G80_3.eng"), None);
    assert_eq!(motor_name_note(taken.openrocket_digest()), None);
    assert_eq!(motor_name_note("H54"), None);
    // An .ork motor named by manufacturer and designation alone gets the same note.
    let (entry, note) = find_entry_for_design("AeroTech", "G80", None).unwrap();
    assert!(std::ptr::eq(entry, taken));
    assert!(note.unwrap().starts_with("motor `AeroTech G80` fits 2 curves"));
    let (_, by_digest) = find_entry_for_design("AeroTech", "G80", Some(taken.openrocket_digest())).unwrap();
    assert_eq!(by_digest, None);
}

#[test]
fn a_curves_file_name_flies_that_curve_from_the_catalogue() {
    let motor = hpr_formats::from_file::motor_from_name_or_file("AeroTech_G80_3.eng", None).unwrap();
    assert_eq!(format!("{:.1}", motor.model().info().total_impulse_ns), "116.3");
    let missing = hpr_formats::from_file::motor_from_name_or_file("no_such_motor.eng", None).unwrap_err();
    assert!(missing.to_string().contains("no_such_motor.eng"), "{missing}");
}

#[test]
fn an_ork_motor_without_a_catalogue_digest_says_which_curve_it_flies() {
    hpr_models::link();
    // The level 1 guide's H128W has no digest; AeroTech's H128W is an `.eng` and an `.rse` curve.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/fixtures/ork/guides/level-1.ork");
    let design = hpr_formats::from_file::rocket_from_file(path, &Default::default()).unwrap();
    let expected = find_entry_for_design("AeroTech", "H128W", None).unwrap().1.unwrap();
    let notes = design.rocket.notes();
    let note = notes.iter().find(|note| note.contains("fits 2 curves")).unwrap_or_else(|| panic!("{notes:?}"));
    assert!(note.ends_with(&expected), "{note}");
    assert!(note.contains("motor `AeroTech H128W` fits 2 curves of AeroTech H128W: took "), "{note}");
}
