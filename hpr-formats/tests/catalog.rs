//! The bundled motor catalogue: its size, its de-duplication, and the look-up rules.

use std::path::PathBuf;

use hpr_api::HprError;
use hpr_formats::catalog::{
    self, find_by_manufacturer_and_designation, find_entry, find_motor, generate, motors, names, record, search,
};

fn shared() -> Option<PathBuf> {
    hpr_testing::shared_data("motors")?;
    Some(hpr_testing::shared_data_dir().join(".."))
}

#[test]
fn the_catalogue_holds_at_least_500_distinct_motors() {
    let all = motors();
    assert!(all.len() >= 500, "only {} motors", all.len());
    for (i, a) in all.iter().enumerate() {
        assert!(!a.sources.is_empty(), "{} names no source", a.display_name());
        for b in &all[i + 1..] {
            let same_motor = a.manufacturer == b.manufacturer
                && names::identity_key(&a.designation) == names::identity_key(&b.designation);
            assert!(
                !(same_motor && a.motor().points() == b.motor().points()),
                "{} ({}) and {} ({}) are one curve",
                a.display_name(),
                a.sources[0],
                b.display_name(),
                b.sources[0]
            );
        }
    }
}

#[test]
fn manufacturers_are_canonical() {
    let makers: std::collections::BTreeSet<&str> = motors().iter().map(|m| m.manufacturer.as_str()).collect();
    for code in ["AT", "CTI", "Aerotech", "E", "HT", "Pro38", "AERO"] {
        assert!(!makers.contains(code), "`{code}` left as a manufacturer");
    }
    assert!(makers.contains("AeroTech") && makers.contains("Cesaroni Technology") && makers.contains("Estes"));
}

#[test]
fn h54_resolves_by_each_of_its_names() {
    let by_common = find_entry("H54").unwrap();
    assert_eq!(by_common.manufacturer, "Cesaroni Technology");
    assert_eq!(by_common.common_name, "H54");
    for query in
        ["h54", "168H54-10A", "168h54", "Cesaroni H54", "CTI h54", "cesaroni technology 168-H54-WH_LB-10A", " H 54 "]
    {
        let entry = find_entry(query).unwrap_or_else(|error| panic!("`{query}`: {error}"));
        assert_eq!(entry.designation, by_common.designation, "`{query}`");
    }
    // The .rse states Itot="168.197" N·s for this curve.
    let motor = find_motor("H54").unwrap();
    assert!((motor.total_impulse_ns() - 168.197).abs() < 0.01 * 168.197, "{}", motor.total_impulse_ns());
    assert_eq!(motor.info().delays_s, vec![3.0, 5.0, 7.0, 8.0, 9.0]);
}

#[test]
fn an_unknown_name_gives_the_nearest() {
    let error = find_motor("Z9000").unwrap_err();
    let HprError::NotFound(message) = &error else { panic!("expected not found, got {error:?}") };
    let prefix = "no motor with a bundled thrust curve matches `Z9000`; nearest: ";
    assert!(message.starts_with(prefix), "{message}");
    assert_eq!(message[prefix.len()..].split(", ").count(), 5, "{message}");
    // With a manufacturer, the nearest of its motors.
    let error = find_motor("Cesaroni H56").unwrap_err().to_string();
    assert!(error.starts_with("no motor with a bundled thrust curve matches `Cesaroni H56`; nearest: "), "{error}");
    assert!(error.contains("Cesaroni Technology 168-H54-WH_LB-10A"), "{error}");
    assert!(!error.contains("AeroTech"), "{error}");
}

#[test]
fn a_name_shared_by_several_motors_lists_them() {
    let error = find_motor("J350").unwrap_err();
    let HprError::InvalidInput(message) = &error else { panic!("expected invalid input, got {error:?}") };
    assert!(message.starts_with("`J350` matches "), "{message}");
    assert!(message.contains("AeroTech J350W") && message.contains("Loki Research"), "{message}");
    assert!(message.ends_with("name one by its manufacturer and full designation"), "{message}");
    // With its manufacturer or full designation, one motor.
    assert_eq!(find_entry("AeroTech J350W").unwrap().designation, "J350W");
    assert_eq!(find_entry("Loki J350").unwrap().manufacturer, "Loki Research");
    // An exact designation wins over common names: `G80` is AeroTech's G80, not the G80T.
    assert_eq!(find_entry("G80").unwrap().designation, "G80");
}

#[test]
fn one_motor_with_several_curves_resolves_to_the_preferred() {
    // OpenRocket's examples flew the 8.8 N·s C6 of Estes_C6.rse, not the 10 N·s Estes_C6.eng.
    let entry = find_entry("Estes C6").unwrap();
    assert_eq!(entry.sources[0], "Estes_C6.rse");
    assert!((entry.motor().total_impulse_ns() - 8.8).abs() < 0.1, "{}", entry.motor().total_impulse_ns());
    // The other curve stays reachable by its file.
    let other = find_entry("Estes_C6.eng").unwrap();
    assert!((other.motor().total_impulse_ns() - 10.0).abs() < 0.1);
    assert_eq!(find_entry("RASAero_Motors.eng line 9").unwrap().designation, "D9W");
}

#[test]
fn design_files_find_motors_by_manufacturer_and_designation() {
    for (maker, designation, common) in [
        ("AeroTech", "G64W", "G64"),
        ("AeroTech", "G80T", "G80"),
        ("HyperTEK", "2800CC172L-L540", "L540"),
        ("Estes", "A3T", "A3"),
        ("Estes", "B6", "B6"),
        ("AT", "I59WN", "I59"),
        ("Cesaroni Technology", "168H54-10A", "H54"),
    ] {
        let motor = find_by_manufacturer_and_designation(maker, designation)
            .unwrap_or_else(|error| panic!("{maker} {designation}: {error}"));
        let entry = catalog::motors().iter().find(|e| e.motor().points() == motor.points()).unwrap();
        assert_eq!(entry.common_name, common, "{maker} {designation}");
    }
    // OpenRocket's designs write ThrustCurve.org's designations: impulse figure, common name,
    // delay, or a product-line prefix; the common name with the best-agreeing rest finds them.
    for (maker, designation, expected) in [
        ("Cesaroni Technology", "1635K445-17A", "K445"),
        ("Cesaroni Technology", "6026M1670-P", "M1670-BS"),
        ("Cesaroni Technology", "15227-N2501-WH", "N2501-WH-P"),
        ("AeroTech", "HP-I65W", "I65W"),
        ("AeroTech", "M2500T-S", "M2500T"),
    ] {
        let found = catalog::candidates_by_manufacturer_and_designation(maker, designation);
        let names: Vec<&str> = found.iter().map(|entry| entry.designation.as_str()).collect();
        assert_eq!(names, vec![expected], "{maker} {designation}");
    }
    assert_eq!(catalog::candidates_by_manufacturer_and_designation("AeroTech", "M685W").len(), 2);
    assert!(catalog::candidates_by_manufacturer_and_designation("Klima", "D9").is_empty());
    assert!(find_motor("Klima D9").is_err(), "another maker's D9 is not Klima's");
    let error = find_by_manufacturer_and_designation("Quest", "C12").unwrap_err().to_string();
    assert!(error.starts_with("no motor with a bundled thrust curve matches `Quest C12`; nearest: Quest "), "{error}");
}

#[test]
fn every_motor_of_openrockets_examples_but_quests_two_is_there_shared_data() {
    let Some(shared) = shared() else { return };
    let text = std::fs::read_to_string(shared.join("reference/openrocket/example_sims.json")).unwrap();
    let index: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut missing = Vec::new();
    let listed = index["distinct_motors"].as_array().unwrap();
    for motor in listed {
        let (maker, designation) = (motor["manufacturer"].as_str().unwrap(), motor["designation"].as_str().unwrap());
        if find_by_manufacturer_and_designation(maker, designation).is_err() {
            missing.push(format!("{maker} {designation}"));
        }
    }
    println!("{} of {} example motors found; missing: {missing:?}", listed.len() - missing.len(), listed.len());
    assert_eq!(missing, vec!["Quest C12".to_owned(), "Quest D16".to_owned()]);
}

#[test]
fn listing_queries_select_makers_classes_and_names() {
    let cesaroni = search("cesaroni");
    assert!(cesaroni.len() > 100 && cesaroni.iter().all(|m| m.manufacturer == "Cesaroni Technology"));
    let class_h = search("h");
    assert!(!class_h.is_empty() && class_h.iter().all(|m| m.motor().impulse_class() == "H"));
    assert!(search("H54").iter().any(|m| m.common_name == "H54"));
    let k1000 = search("K1000");
    assert!(
        !k1000.is_empty()
            && k1000.iter().all(|m| m.common_name.starts_with("K1000") || m.designation.contains("K1000"))
    );
    let cesaroni_h1 = search("Cesaroni H1");
    assert!(!cesaroni_h1.is_empty());
    assert!(cesaroni_h1.iter().all(|m| m.manufacturer == "Cesaroni Technology" && m.common_name.starts_with("H1")));
    assert_eq!(search("").len(), motors().len());
    assert!(search("no such motor").is_empty());
}

#[test]
fn an_empty_name_is_refused() {
    let error = find_motor(" - ").unwrap_err().to_string();
    assert_eq!(error, "a motor's name must hold letters or digits, got ` - `");
}

#[test]
fn the_committed_catalogue_is_what_the_generator_writes_shared_data() {
    let Some(shared) = shared() else { return };
    let index = shared.join("reference/openrocket/motor_index.json");
    let corpus = shared.join("data/motor-corpus");
    if !index.is_file() || !corpus.is_dir() {
        // Without OpenRocket's names or the corpus the generator writes another (valid) catalogue.
        hpr_testing::skip(&format!("{} or {} is not there (the shared data)", index.display(), corpus.display()));
        return;
    }
    let generated = generate::generate(&shared.join("data/motors"), Some(&corpus), Some(&index)).unwrap();
    let committed = record::read_catalog(include_str!("../data/catalog.jsonl"), "catalog.jsonl").unwrap();
    assert_eq!(generated.records.len(), committed.len(), "run scripts/generate-catalog.sh");
    for (fresh, kept) in generated.records.iter().zip(&committed) {
        assert_eq!(fresh, kept, "run scripts/generate-catalog.sh");
    }
    // 151 single-motor files, 889 bundle motors and the 74 corpus files that read, each source
    // named once; the corpus's 7 others are skipped with their reason.
    let sources: usize = committed.iter().map(|r| r.sources.len()).sum();
    assert_eq!(sources, 151 + 889 + 74);
    let skipped: Vec<&str> = generated.skipped.iter().map(|(file, _)| file.as_str()).collect();
    assert_eq!(skipped.len(), 7, "{skipped:?}");
    assert!(skipped.contains(&"MiguelDaehn__DAT_Quark2/Q2_04.eng"), "{skipped:?}");
    let (_, why) = generated.skipped.iter().find(|(file, _)| file.ends_with("Poineer-5k-0630-nofuel.eng")).unwrap();
    assert!(why.contains("expected a total mass above the propellant mass"), "{why}");
}

#[test]
fn corpus_motors_name_their_repository_and_fill_gaps_only() {
    let corpus = |entry: &&catalog::CatalogEntry| entry.sources[0].starts_with(generate::CORPUS_SOURCE_PREFIX);
    let from_corpus: Vec<_> = motors().iter().filter(corpus).collect();
    assert!(!from_corpus.is_empty());
    for entry in &from_corpus {
        // `https://github.com/OWNER/REPO/blob/COMMIT/PATH`
        let rest = &entry.sources[0][generate::CORPUS_SOURCE_PREFIX.len()..];
        let parts: Vec<&str> = rest.splitn(5, '/').collect();
        assert!(parts.len() == 5 && parts[2] == "blob" && parts[3].len() == 40, "{}", entry.sources[0]);
    }
    // A team's own motor, under the manufacturer its file names.
    let pioneer = find_by_manufacturer_and_designation("Fhehs", "Pioneer-5K").unwrap();
    assert_eq!(pioneer.info().manufacturer, "Fhehs");
    // A motor the older collections lack, by the name OpenRocket's designs give it.
    let o5500 = find_by_manufacturer_and_designation("AeroTech", "O5500X-PS").unwrap();
    assert_eq!(o5500.impulse_class(), "O");
    // A corpus curve of a motor the older collections hold does not take its name's look-up.
    let l1350 = find_entry("Cesaroni L1350").unwrap();
    assert!(!l1350.sources[0].starts_with(generate::CORPUS_SOURCE_PREFIX), "{}", l1350.sources[0]);
    assert!(find_entry("Cesaroni_4263L1350-P.eng").unwrap().sources[0].starts_with(generate::CORPUS_SOURCE_PREFIX));
    // Nor does a corpus file's name for a known curve: `K350` stays Animal's and Loki's.
    assert!(find_motor("K350").unwrap_err().to_string().starts_with("`K350` matches 2 motors"));
    // The common name of a made-up designation is not a class group inside a word.
    let skuld = find_entry("TUST SKULD1700N").unwrap();
    assert_eq!(skuld.common_name, "SKULD1700N");
}

#[test]
fn a_catalogue_line_that_breaks_the_rules_names_its_line() {
    let mut lines: Vec<String> = include_str!("../data/catalog.jsonl").lines().take(3).map(str::to_owned).collect();
    lines[0] = lines[0].replacen(&format!("\"motors\":{}", motors().len()), "\"motors\":2", 1);
    lines[2] = lines[2].replacen("\"total_mass_kg\":", "\"total_mass_kg\":-", 1);
    let error = catalog::parse_catalog(&lines.join("\n"), "broken.jsonl").unwrap_err().to_string();
    assert!(error.starts_with("broken.jsonl line 3: "), "{error}");
}

#[test]
fn openrockets_stored_digests_name_our_curves_shared_data() {
    let Some(shared) = shared() else { return };
    let text = std::fs::read_to_string(shared.join("reference/openrocket/example_sims.json")).unwrap();
    let index: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut stored = std::collections::BTreeSet::new();
    for design in index["designs"].as_array().unwrap() {
        for configuration in design["motor_configurations"].as_array().unwrap() {
            for motor in configuration["motors"].as_array().unwrap() {
                let name =
                    format!("{} {}", motor["manufacturer"].as_str().unwrap(), motor["designation"].as_str().unwrap());
                stored.insert((name, motor["digest"].as_str().unwrap().to_owned()));
            }
        }
    }
    let mut matched = Vec::new();
    for (name, digest) in &stored {
        let found: Vec<_> =
            motors().iter().filter(|entry| catalog::digest::openrocket_digest(entry.motor()) == *digest).collect();
        if let Some(entry) = found.first() {
            matched.push(format!("{name} = {} ({})", entry.display_name(), entry.sources[0]));
        }
    }
    println!("{} of {} stored digests match:\n{}", matched.len(), stored.len(), matched.join("\n"));
    // OpenRocket reference §3.2: the copied files hold 25 of the 29 (motor, digest) pairs of the
    // examples; Estes A10, a second Estes A8 curve and Quest's C12 and D16 are not among them.
    assert_eq!(matched.len(), 25, "{matched:#?}");
    let unmatched: Vec<&str> = stored
        .iter()
        .filter(|(_, digest)| catalog::find_by_digest(digest).is_none())
        .map(|(name, _)| name.as_str())
        .collect();
    assert_eq!(unmatched, vec!["Estes A10", "Estes A8", "Quest C12", "Quest D16"]);
    for (name, digest) in &stored {
        let Some(entry) = catalog::find_by_digest(digest) else { continue };
        let (maker, designation) = name.split_once(' ').unwrap();
        assert_eq!(entry.manufacturer, maker);
        let by_design = catalog::find_for_design(maker, designation, Some(digest)).unwrap();
        assert_eq!(by_design.points(), entry.motor().points(), "{name}");
    }
}

#[test]
fn a_digest_from_an_openrocket_design_finds_its_curve() {
    // OpenRocket's "A simple model rocket" example stores this digest for its Estes C6.
    let entry = catalog::find_by_digest("c8743ef3fa99e14a89885cbe0ead47b2").unwrap();
    assert_eq!(entry.display_name(), "Estes C6");
    assert_eq!(entry.openrocket_digest(), "c8743ef3fa99e14a89885cbe0ead47b2");
    // The digest wins over a name that would pick another curve; without one, the name decides.
    let by_digest = catalog::find_for_design("Estes", "C6-0", Some("C8743EF3FA99E14A89885CBE0EAD47B2")).unwrap();
    assert_eq!(by_digest.points(), entry.motor().points());
    let by_name = catalog::find_for_design("Estes", "C6", Some("00000000000000000000000000000000")).unwrap();
    assert_eq!(by_name.points(), entry.motor().points());
    assert!(catalog::find_by_digest("not a digest").is_none());
}
