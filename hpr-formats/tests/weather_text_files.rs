//! The text weather readers on fixtures of our own (`tests/fixtures/weather`, made by its
//! `make_text_fixtures.py`): University of Wyoming sounding lists, and CSV and JSON profiles.

use std::path::PathBuf;

use hpr_formats::weather::read_profile;
use hpr_formats::weather::time::{format_utc, parse_iso8601_utc};
use hpr_formats::weather::wyoming;
use hpr_models::atmosphere::{geometric_height_m, ProfileAtmosphere, ProfileLevel};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/weather").join(name)
}

const KNOT_M_S: f64 = 1852.0 / 3600.0;

/// The level a sounding lists at `pressure_hpa`, `height` m (geometric), `temperature_c`, a wind
/// of `knots` from `from_deg` and mixing ratio `g_kg`.
fn level(
    pressure_hpa: f64,
    height_m: f64,
    temperature_c: f64,
    knots: f64,
    from_deg: f64,
    g_kg: Option<f64>,
) -> ProfileLevel {
    let speed = knots * KNOT_M_S;
    ProfileLevel {
        height_m,
        pressure_pa: pressure_hpa * 100.0,
        temperature_k: temperature_c + 273.15,
        wind_east_m_s: -speed * from_deg.to_radians().sin(),
        wind_north_m_s: -speed * from_deg.to_radians().cos(),
        specific_humidity: g_kg.map(|w| (w / 1000.0) / (1.0 + w / 1000.0)),
    }
}

fn close(a: &ProfileLevel, b: &ProfileLevel) -> bool {
    let near = |x: f64, y: f64| (x - y).abs() <= 1e-9 * (1.0 + y.abs());
    near(a.height_m, b.height_m)
        && near(a.pressure_pa, b.pressure_pa)
        && near(a.temperature_k, b.temperature_k)
        && near(a.wind_east_m_s, b.wind_east_m_s)
        && near(a.wind_north_m_s, b.wind_north_m_s)
        && match (a.specific_humidity, b.specific_humidity) {
            (Some(x), Some(y)) => near(x, y),
            (None, None) => true,
            _ => false,
        }
}

#[test]
fn a_wyoming_page_gives_each_sounding_with_its_time_and_gaps_filled_between_levels() {
    let text = std::fs::read_to_string(fixture("wyoming_two_soundings.html")).unwrap();
    let soundings = wyoming::read(&text, "wyoming_two_soundings.html").unwrap();
    assert_eq!(soundings.len(), 2);
    let times: Vec<String> = soundings.iter().map(|s| format_utc(s.time_s.unwrap())).collect();
    assert_eq!(times, ["2020-02-22T00:00Z", "2020-02-22T12:00Z"]);
    assert_eq!(soundings[0].title, "99999 HPR Testfield Observations at 00Z 22 Feb 2020");
    let levels = soundings[0].profile.levels();
    // 1000 and 925 hPa lie under the ground (no temperature, no wind): dropped. 800 hPa has no
    // wind and 700 hPa no temperature: filled linearly in height from the levels around them.
    assert_eq!(levels.len(), 7);
    let z = geometric_height_m;
    assert!(close(&levels[0], &level(880.0, z(1190.0), 12.4, 6.0, 200.0, Some(5.95))));
    assert!(close(&levels[1], &level(850.0, z(1478.0), 10.0, 10.0, 230.0, Some(5.23))));
    let (below, above) =
        (level(850.0, z(1478.0), 10.0, 10.0, 230.0, Some(5.23)), level(750.0, z(2490.0), 3.2, 18.0, 260.0, Some(3.26)));
    let f = (z(1970.0) - z(1478.0)) / (z(2490.0) - z(1478.0));
    let mix = |a: f64, b: f64| a + (b - a) * f;
    let filled = &levels[2];
    assert_eq!(filled.temperature_k, 6.6 + 273.15);
    assert!((filled.wind_east_m_s - mix(below.wind_east_m_s, above.wind_east_m_s)).abs() < 1e-12);
    assert!((filled.wind_north_m_s - mix(below.wind_north_m_s, above.wind_north_m_s)).abs() < 1e-12);
    let q = filled.specific_humidity.unwrap();
    assert!((q - mix(below.specific_humidity.unwrap(), above.specific_humidity.unwrap())).abs() < 1e-15);
    let g = (z(3035.0) - z(2490.0)) / (z(4230.0) - z(2490.0));
    assert!((levels[4].temperature_k - (276.35 + (264.25 - 276.35) * g)).abs() < 1e-9);
    // The later sounding is the fixture's 2 K warmer.
    assert!((soundings[1].profile.levels()[0].temperature_k - levels[0].temperature_k - 2.0).abs() < 1e-9);
    assert!(soundings[1].profile.source().ends_with("(2020-02-22T12:00Z)"), "{}", soundings[1].profile.source());
}

#[test]
fn the_time_picks_a_sounding_of_a_page_and_a_time_it_lacks_is_refused_with_the_ones_it_has() {
    let path = fixture("wyoming_two_soundings.html");
    let noon = read_profile(&path, 47.5, 9.0, Some("2020-02-22T12:00Z"), None).unwrap();
    assert!((noon.levels()[0].temperature_k - (14.4 + 273.15)).abs() < 1e-9);
    let error = read_profile(&path, 47.5, 9.0, None, None).unwrap_err();
    assert_eq!(
        error.to_string(),
        "wyoming_two_soundings.html: the page holds 2 soundings (2020-02-22T00:00Z, 2020-02-22T12:00Z): give the launch time of one"
    );
    let error = read_profile(&path, 47.5, 9.0, Some("2020-02-22T06:00Z"), None).unwrap_err();
    assert_eq!(
        error.to_string(),
        "wyoming_two_soundings.html: no sounding of 2020-02-22T06:00Z in the page: it holds 2020-02-22T00:00Z, 2020-02-22T12:00Z"
    );
}

#[test]
fn csv_and_json_profiles_read_the_same_levels_with_their_units_converted() {
    let csv = read_profile(fixture("profile.csv"), 0.0, 0.0, None, None).unwrap();
    let json = read_profile(fixture("profile.json"), 0.0, 0.0, None, None).unwrap();
    assert_eq!(csv.levels(), json.levels());
    assert_eq!(json.source(), "a profile of our own");
    assert_eq!(csv.source(), "profile.csv");
    assert_eq!(csv.levels().len(), 5);
    assert!(close(&csv.levels()[1], &level(850.0, 1478.0, 10.0, 10.0, 230.0, None)));
    assert!(close(&csv.levels()[4], &level(500.0, 5620.0, -19.1, 41.0, 285.0, None)));
}

/// A CSV file of `text` in a folder of this test's own, read.
fn read_csv(name: &str, text: &str) -> hpr_api::Result<ProfileAtmosphere> {
    let dir = std::env::temp_dir().join(format!("hpr-weather-text-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a folder of the test's own");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("the file written");
    let profile = read_profile(&path, 0.0, 0.0, None, None);
    std::fs::remove_file(&path).expect("the file removed");
    profile
}

#[test]
fn a_profile_of_heights_alone_or_pressures_alone_is_hydrostatic_from_the_standard_at_its_lowest_level() {
    let by_pressure = read_csv(
        "by_pressure.csv",
        "pressure_hpa,temperature_c,wind_east_m_s,wind_north_m_s\n950,15,1,0\n850,8,4,1\n700,-2,9,2\n",
    )
    .unwrap();
    let heights: Vec<f64> = by_pressure.levels().iter().map(|l| l.height_m).collect();
    // 950 hPa is the standard's pressure at 540 m; the layers above are a kilometre or so thick.
    assert!((heights[0] - 540.0).abs() < 5.0, "{heights:?}");
    assert!(heights[1] - heights[0] > 900.0 && heights[2] - heights[1] > 1400.0, "{heights:?}");
    // Those heights flown back to pressures give the pressures again.
    let rows: Vec<String> = by_pressure
        .levels()
        .iter()
        .map(|l| format!("{:?},{:?},{:?},{:?}", l.height_m, l.temperature_k, l.wind_east_m_s, l.wind_north_m_s))
        .collect();
    let by_height = read_csv(
        "by_height.csv",
        &format!("height_m,temperature_k,wind_east_m_s,wind_north_m_s\n{}\n", rows.join("\n")),
    )
    .unwrap();
    for (a, b) in by_height.levels().iter().zip(by_pressure.levels()) {
        assert!((a.pressure_pa / b.pressure_pa - 1.0).abs() < 1e-4, "{} and {} Pa", a.pressure_pa, b.pressure_pa);
    }
}

#[test]
fn bad_tables_are_refused_with_the_line_what_was_expected_and_what_was_found() {
    let error = |name: &str, text: &str| read_csv(name, text).unwrap_err().to_string();
    let header = "height_m,pressure_hpa,temperature_c,wind_speed_m_s,wind_from_deg\n";
    assert_eq!(
        error("order.csv", &format!("{header}100,1000,15,2,270\n# a comment\n90,990,14,3,270\n")),
        "order.csv line 4: levels go from the ground up: expected a height above the level before's 100 m, found 90 m"
    );
    assert_eq!(
        error("short.csv", &format!("{header}100,1000,15,2\n")),
        "short.csv line 2: expected 5 values (height_m, pressure_hpa, temperature_c, wind_speed_m_s, wind_from_deg), found 4"
    );
    assert_eq!(
        error("word.csv", &format!("{header}100,1000,warm,2,270\n")),
        "word.csv line 2: expected a number in column `temperature_c`, found `warm`"
    );
    assert!(error("unknown.csv", "height_m,temp_c\n1,2\n3,4\n").starts_with(
        "unknown.csv: unknown column `temp_c`: the columns are height_m, height_ft, geopotential_height_m,"
    ));
    assert_eq!(
        error("nowind.csv", "height_m,temperature_c\n100,15\n200,14\n"),
        "nowind.csv: expected the wind as wind_speed_m_s (or wind_speed_kt) with wind_from_deg, or as wind_east_m_s with wind_north_m_s"
    );
    assert_eq!(
        error("one.csv", &format!("{header}100,1000,15,2,270\n")),
        "one.csv: expected at least two levels, found 1"
    );
}

#[test]
fn a_text_file_refuses_a_time_or_a_member_it_cannot_use_and_an_unknown_file_says_what_it_expected() {
    let csv = fixture("profile.csv");
    let error = read_profile(&csv, 0.0, 0.0, Some("2020-02-22T12:00Z"), None).unwrap_err();
    assert_eq!(
        error.to_string(),
        "profile.csv: a CSV profile is the air of one time, so --time (time=) picks nothing from it; got 2020-02-22T12:00Z: leave it out"
    );
    let error = read_profile(&csv, 0.0, 0.0, None, Some(1)).unwrap_err();
    assert_eq!(
        error.to_string(),
        "profile.csv: ensemble member 1 asked for, but the file holds one profile, no ensemble"
    );
    let error = read_profile(fixture("README.md"), 0.0, 0.0, None, None).unwrap_err();
    assert!(error.to_string().starts_with("README.md: expected a weather file: netCDF (ERA5, GFS), a University of Wyoming sounding list (TEXT:LIST), or a CSV or JSON profile; found"), "{error}");
    let dir = std::env::temp_dir().join(format!("hpr-weather-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("mixed.json");
    std::fs::write(&path, r#"{"levels": [{"height_m": 1, "temperature_k": 280, "wind_east_m_s": 0, "wind_north_m_s": 0}, {"height_m": 2, "temperature_k": 280}]}"#).unwrap();
    let error = read_profile(&path, 0.0, 0.0, None, None).unwrap_err();
    assert_eq!(
        error.to_string(),
        "mixed.json: level 1: expected the keys of level 0 (height_m, temperature_k, wind_east_m_s, wind_north_m_s), found height_m, temperature_k"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_wyoming_list_with_levels_out_of_order_or_other_units_is_refused_at_its_line() {
    let text = std::fs::read_to_string(fixture("wyoming_two_soundings.html")).unwrap();
    let swapped = text.replacen("  850.0   1478", "  890.0   1478", 1);
    let error = wyoming::read(&swapped, "swapped.html").unwrap_err();
    assert_eq!(
        error.to_string(),
        "swapped.html line 13: levels go from the ground up: expected a level above line 12's (880 hPa, 1478 m), found 890 hPa"
    );
    let knots = text.replacen("   knot ", "    m/s ", 1);
    let error = wyoming::read(&knots, "knots.html").unwrap_err();
    assert_eq!(error.to_string(), "knots.html line 8: expected column SKNT in knot, found `m/s`");
    assert_eq!(parse_iso8601_utc("2020-02-22T00:00Z").unwrap(), wyoming::read(&text, "a").unwrap()[0].time_s.unwrap());
}
