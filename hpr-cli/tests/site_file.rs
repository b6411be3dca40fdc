//! `--site FILE`: the site, rail and models from a JSON or TOML file, each checked against the
//! registry, a flag winning over it; the book's Weather chapter shows the TOML one flown.

use std::process::{Command, Output};

const FOLDER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/site/");

fn hpr(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hpr")).args(args).output().expect("the hpr binary runs")
}

fn printed(args: &[&str]) -> String {
    let output = hpr(args);
    assert!(output.status.success(), "hpr {args:?}: {}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout).expect("UTF-8")
}

#[test]
fn a_toml_site_file_sets_the_site_rail_wind_and_gravity_as_the_book_shows() {
    let text = printed(&["sim", "--site", &format!("{FOLDER}spaceport.toml")]);
    let header: String = text.lines().take(4).map(|line| format!("{line}\n")).collect();
    let chapter = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/src/weather.md")).unwrap();
    let shown = format!("$ hpr sim --site hpr-cli/tests/fixtures/site/spaceport.toml\n{header}");
    assert!(chapter.contains(&shown), "the Weather chapter should show:\n{shown}");
    assert!(header.contains("wind power_law {") && header.contains("gravity constant {\"g_m_s2\":9.81}"), "{header}");
    assert!(header.contains("rail 5.2 m at 85° toward 90°"), "{header}");
}

#[test]
fn a_flag_wins_over_the_site_file() {
    let text = printed(&[
        "sim",
        "--site",
        &format!("{FOLDER}spaceport.toml"),
        "--rail",
        "3",
        "--gravity",
        "ellipsoidal",
        "--wind",
        "2",
        "--wind-from",
        "90",
        "--elevation",
        "0",
    ]);
    assert!(text.contains("site 32.9900°, -106.9700°, 0 m; wind 2 m/s from 90°; gravity ellipsoidal\n"), "{text}");
    assert!(text.contains("rail 3 m at 85° toward 90°\n"), "{text}");
}

#[test]
fn a_json_site_file_flies_a_layers_wind_and_hpr_mc_takes_one_too() {
    let file = format!("{FOLDER}layers.json");
    let text = printed(&["sim", "--site", &file]);
    assert!(text.contains("site 47.2135°, 9.0033°, 407 m; wind layers {\"heights\":\"ground\""), "{text}");
    let run = printed(&["mc", "--site", &file, "--runs", "4", "--seed", "1"]);
    assert!(run.contains("4 flights"), "{run}");
}

#[test]
fn a_key_the_file_or_its_model_does_not_have_is_refused_naming_the_file() {
    let folder = std::env::temp_dir().join(format!("hpr-site-test-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let cases = [
        ("lat.toml", "[site]\nlat = 32.99\n", "lat.toml: [site] has no key `lat`; it takes: latitude_deg, longitude_deg, elevation_m"),
        (
            "wind.json",
            r#"{"wind": {"model": "power_law", "speed_m_s": 4}}"#,
            "wind.json: [wind] the wind `power_law` has no parameter `speed_m_s`; its parameters are: reference_speed_m_s, reference_height_m, exponent, from_deg",
        ),
        ("weather.toml", "[weather]\nfile = \"missing.nc\"\ntime = \"2020-02-22T13:00Z\"\n", "missing.nc"),
    ];
    for (name, contents, message) in cases {
        let path = folder.join(name);
        std::fs::write(&path, contents).unwrap();
        let output = hpr(&["sim", "--site", path.to_str().unwrap()]);
        assert!(!output.status.success(), "{name}");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.starts_with("error: ") && stderr.contains(message), "{name}: {stderr}");
    }
    std::fs::remove_dir_all(&folder).unwrap();
}
