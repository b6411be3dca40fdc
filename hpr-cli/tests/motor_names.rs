//! Issue 12, case 13 on the command line: `hpr motors show` lists every curve an ambiguous
//! name fits, and `hpr sim --motor` notes which it took.

use std::process::Command;

fn hpr(arguments: &[&str]) -> String {
    let output = Command::new(env!("CARGO_BIN_EXE_hpr")).args(arguments).output().expect("the hpr binary runs");
    assert!(output.status.success(), "hpr {arguments:?}: {}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout).expect("hpr prints text")
}

#[test]
fn motors_show_lists_every_curve_an_ambiguous_name_fits() {
    let text = hpr(&["motors", "show", "G80"]);
    assert!(text.contains("`G80` fits 2 curves (the first is shown and flown):"), "{text}");
    let listed: Vec<&str> = text.lines().filter(|line| line.starts_with("  AeroTech G80 ")).collect();
    assert_eq!(listed.len(), 2, "{text}");
    assert!(listed[0].contains("94.0 N s") && listed[0].contains("AeroTech_G80_2.eng"), "{}", listed[0]);
    assert!(listed[1].contains("116.3 N s") && listed[1].contains("AeroTech_G80_3.eng"), "{}", listed[1]);
    let json: serde_json::Value = serde_json::from_str(&hpr(&["motors", "show", "G80", "--json"])).unwrap();
    let sources: Vec<&str> =
        json["matches"].as_array().unwrap().iter().map(|m| m["sources"][0].as_str().unwrap()).collect();
    assert_eq!(sources, ["AeroTech_G80_2.eng", "AeroTech_G80_3.eng"]);
    assert!(!hpr(&["motors", "show", "H54"]).contains("curves (the first"));
}

#[test]
fn sim_notes_the_curve_an_ambiguous_name_took_and_flies_a_named_one() {
    let text = hpr(&["sim", "--motor", "G80"]);
    assert!(
        text.contains("note: motor `G80` fits 2 curves of AeroTech G80: took AeroTech_G80_2.eng (94.0 N s)"),
        "{text}"
    );
    let exact = hpr(&["sim", "--motor", "AeroTech_G80_3.eng"]);
    assert!(!exact.contains("fits 2 curves"), "{exact}");
    let apogee = |text: &str| text.lines().find(|line| line.contains("apogee")).map(str::to_owned);
    assert!(apogee(&text).is_some());
    assert_ne!(apogee(&text), apogee(&exact), "the 116 N s curve flies another flight");
}
