//! `hpr draw`, `hpr sim --plot/--kml/--geojson/--export FILE.parquet` and `hpr mc --plot/--kml/
//! --geojson/--export FILE.parquet` on the bundled rocket and on every OpenRocket example that
//! flies.
#![allow(clippy::unwrap_used)] // tests may unwrap

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn hpr(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hpr")).args(args).output().expect("the hpr binary runs")
}

fn folder(name: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&path);
    std::fs::create_dir_all(&path).unwrap();
    path
}

fn text(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A Parquet file begins and ends with its magic number.
fn is_parquet(path: &Path) -> bool {
    let bytes = std::fs::read(path).unwrap();
    bytes.len() > 8 && bytes.starts_with(b"PAR1") && bytes.ends_with(b"PAR1")
}

/// Every output of `hpr sim` for `design` (the bundled rocket when None) into `dir`.
fn sim_everything(design: Option<&Path>, dir: &Path) -> Output {
    let (plots, kml, geojson, parquet) =
        (dir.join("plots"), dir.join("flight.kml"), dir.join("flight.geojson"), dir.join("flight.parquet"));
    let mut args: Vec<String> = vec!["sim".into()];
    args.extend(design.map(|d| d.display().to_string()));
    for (flag, path) in [("--plot", &plots), ("--kml", &kml), ("--geojson", &geojson), ("--export", &parquet)] {
        args.push(flag.into());
        args.push(path.display().to_string());
    }
    hpr(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

fn check_sim_outputs(dir: &Path) {
    for kind in ["altitude_speed", "trajectory", "stability", "drag"] {
        let svg = text(&dir.join("plots").join(format!("{kind}.svg")));
        assert!(svg.starts_with("<svg") && svg.contains("<polyline"), "{kind}");
    }
    let kml = text(&dir.join("flight.kml"));
    assert!(kml.contains("<LineString>") && kml.contains("<name>apogee</name>"));
    let geojson: serde_json::Value = serde_json::from_str(&text(&dir.join("flight.geojson"))).unwrap();
    assert_eq!(geojson["features"][0]["geometry"]["type"], "LineString");
    assert!(is_parquet(&dir.join("flight.parquet")));
}

#[test]
fn draw_writes_the_bundled_rocket_with_its_cg_and_cp() {
    let dir = folder("draw");
    let out = dir.join("rocket.svg");
    let output = hpr(&["draw", "-o", out.to_str().unwrap()]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert_eq!(String::from_utf8_lossy(&output.stdout), format!("wrote {}\n", out.display()));
    let svg = text(&out);
    assert!(svg.contains("class=\"cg\"") && svg.contains("class=\"cp\"") && svg.contains("class=\"nose\""));
}

#[test]
fn sim_writes_its_plots_maps_and_parquet_for_the_bundled_rocket() {
    let dir = folder("sim");
    let output = sim_everything(None, &dir);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let printed = String::from_utf8_lossy(&output.stdout);
    assert!(printed.contains("altitude_speed.svg") && printed.contains("flight.kml"), "{printed}");
    check_sim_outputs(&dir);
}

#[test]
fn a_staged_flight_is_drawn_with_its_stages_and_maps_and_plots_every_body() {
    let design = Path::new(env!("CARGO_MANIFEST_DIR")).join("../validation/designs/two-stage-rocket.json");
    let dir = folder("staged");
    let drawing = dir.join("rocket.svg");
    let drawn = hpr(&["draw", design.to_str().unwrap(), "-o", drawing.to_str().unwrap()]);
    assert!(drawn.status.success(), "{}", String::from_utf8_lossy(&drawn.stderr));
    assert_eq!(text(&drawing).matches("class=\"stage-joint\"").count(), 1);
    let output = sim_everything(Some(&design), &dir);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    check_sim_outputs(&dir);
    let kml = text(&dir.join("flight.kml"));
    assert_eq!(kml.matches("<LineString>").count(), 2);
    assert!(kml.contains("<name>sustainer</name>") && kml.contains("<name>booster</name>"));
    let geojson: serde_json::Value = serde_json::from_str(&text(&dir.join("flight.geojson"))).unwrap();
    let lines: Vec<&str> = geojson["features"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["geometry"]["type"] == "LineString")
        .map(|f| f["properties"]["body"].as_str().unwrap())
        .collect();
    assert_eq!(lines, ["sustainer", "booster"]);
    let trajectory = text(&dir.join("plots").join("trajectory.svg"));
    assert!(trajectory.contains("booster") && trajectory.contains("sustainer"));
}

#[test]
fn a_staged_flights_export_holds_every_bodys_rows_each_named_from_the_pad() {
    let design = Path::new(env!("CARGO_MANIFEST_DIR")).join("../validation/designs/two-stage-rocket.json");
    let dir = folder("staged-export");
    let csv = dir.join("flight.csv");
    let output = hpr(&["sim", design.to_str().unwrap(), "--export", csv.to_str().unwrap()]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let recording = text(&csv);
    let mut lines = recording.lines().skip(1);
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[..2], ["body", "time_s"]);
    // Each body's rows in one run, the top first, each from the pad (the same first row).
    let mut runs: Vec<(String, f64, usize)> = Vec::new();
    for line in lines {
        let (body, rest) = line.split_once(',').unwrap();
        let time: f64 = rest.split(',').next().unwrap().parse().unwrap();
        match runs.last_mut() {
            Some((name, _, count)) if name == body => *count += 1,
            _ => runs.push((body.to_owned(), time, 1)),
        }
    }
    let names: Vec<&str> = runs.iter().map(|(name, _, _)| name.as_str()).collect();
    assert_eq!(names, ["sustainer", "booster"]);
    assert!(runs.iter().all(|&(_, first_time, count)| first_time == runs[0].1 && count > 10), "{runs:?}");
    let single = dir.join("single.csv");
    assert!(hpr(&["sim", "--export", single.to_str().unwrap()]).status.success());
    assert!(text(&single).lines().nth(1).unwrap().starts_with("time_s,"));
}

#[test]
fn a_map_file_of_the_wrong_kind_is_refused_before_the_flight() {
    let output = hpr(&["sim", "--kml", "flight.txt"]);
    assert!(!output.status.success());
    assert_eq!(String::from_utf8_lossy(&output.stderr), "error: --kml writes a .kml file, got flight.txt\n");
}

#[test]
fn mc_writes_its_pictures_maps_and_parquet() {
    let dir = folder("mc");
    let (plots, kml, geojson, parquet) =
        (dir.join("plots"), dir.join("run.kml"), dir.join("run.geojson"), dir.join("run.parquet"));
    let output = hpr(&[
        "mc",
        "--runs",
        "20",
        "--wind-sd",
        "0.2",
        "--wind-from-sd",
        "15",
        "--plot",
        plots.to_str().unwrap(),
        "--kml",
        kml.to_str().unwrap(),
        "--geojson",
        geojson.to_str().unwrap(),
        "--export",
        parquet.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    for kind in ["landing", "apogee"] {
        assert!(text(&plots.join(format!("{kind}.svg"))).starts_with("<svg"));
    }
    let kml = text(&kml);
    assert_eq!(kml.matches("<Point>").count(), 20);
    assert_eq!(kml.matches("<Polygon>").count(), 3);
    let geojson: serde_json::Value = serde_json::from_str(&text(&geojson)).unwrap();
    assert_eq!(geojson["features"].as_array().unwrap().len(), 23);
    assert!(is_parquet(&parquet));
}

#[test]
fn every_openrocket_example_that_flies_is_drawn_plotted_and_mapped_shared_data() {
    let Some(examples) = hpr_testing::shared_data("openrocket/examples") else { return };
    let files = hpr_formats::ork::ork_files_under(&examples);
    let mut flown = 0;
    for file in &files {
        let name = file.file_stem().unwrap().to_string_lossy().replace(' ', "_");
        let dir = folder(&format!("ork-{name}"));
        let plain = hpr(&["sim", file.to_str().unwrap()]);
        if !plain.status.success() {
            // It doesn't fly (the reason is the conformance report's); the pictures must not change that.
            assert!(!sim_everything(Some(file), &dir).status.success(), "{}", file.display());
            continue;
        }
        let drawn = hpr(&["draw", file.to_str().unwrap(), "-o", dir.join("rocket.svg").to_str().unwrap()]);
        assert!(drawn.status.success(), "{}: {}", file.display(), String::from_utf8_lossy(&drawn.stderr));
        let output = sim_everything(Some(file), &dir);
        assert!(output.status.success(), "{}: {}", file.display(), String::from_utf8_lossy(&output.stderr));
        check_sim_outputs(&dir);
        let mc = hpr(&["mc", file.to_str().unwrap(), "--runs", "5", "--plot", dir.join("mc").to_str().unwrap()]);
        assert!(mc.status.success(), "{}: {}", file.display(), String::from_utf8_lossy(&mc.stderr));
        flown += 1;
    }
    println!("{flown} of {} OpenRocket examples fly; each drawn, plotted, mapped and exported", files.len());
    assert!(flown > 0);
}
