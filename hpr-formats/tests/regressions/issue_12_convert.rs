//! Issue 12, case 7: `hpr convert` wrote NaN and infinity as JSON `null` and exited 0, and the
//! `.hpr` it wrote then failed to read or flew another design (a NaN launch-rod length came back
//! as the default rail). A design that would not read back as itself is refused.

use hpr_formats::from_file::{rocket_from_file, write_design_file, FromFileOptions};

const LEVEL_1: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/fixtures/ork/guides/level-1.ork");

#[test]
fn a_nan_launch_rod_is_refused_by_name_not_written_as_null() {
    let mut design =
        rocket_from_file(LEVEL_1, &FromFileOptions { recovery: true, ..FromFileOptions::default() }).unwrap();
    let mut launch = design.launch.unwrap_or_default();
    launch.rail_length_m = Some(f64::NAN);
    design.launch = Some(launch);
    let path = std::env::temp_dir().join(format!("hpr-issue-12-nan-{}.hpr", std::process::id()));
    let error = write_design_file(&path, &design).unwrap_err();
    assert!(!path.exists(), "nothing is written");
    assert_eq!(
        error.to_string(),
        format!(
            "{}: the design cannot be written faithfully: `launch.rail_length_m` is not a finite number (NaN or infinity), which JSON cannot hold",
            path.display()
        )
    );
}

#[test]
fn a_design_that_reads_back_as_itself_is_written() {
    let design = rocket_from_file(LEVEL_1, &FromFileOptions { recovery: true, ..FromFileOptions::default() }).unwrap();
    for extension in ["hpr", "hprz", "json"] {
        let path = std::env::temp_dir().join(format!("hpr-issue-12-ok-{}.{extension}", std::process::id()));
        write_design_file(&path, &design).unwrap();
        let back = rocket_from_file(&path, &FromFileOptions { recovery: true, ..FromFileOptions::default() }).unwrap();
        std::fs::remove_file(&path).unwrap();
        assert_eq!(back.rocket.design_json().unwrap(), design.rocket.design_json().unwrap(), "{extension}");
    }
}
