//! The motor-file readers against the real files in `../shared/data` (ThrustCurve.org files
//! kept by OpenRocket, RASAero's bundle, and the corpus of files found in public projects).

use std::path::{Path, PathBuf};

use hpr_formats::motor_file::{read_motor_blocks, read_motor_file};

fn shared_data() -> Option<PathBuf> {
    hpr_testing::shared_data("")
}

fn motor_files(folder: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut folders = vec![folder.to_path_buf()];
    while let Some(folder) = folders.pop() {
        let Ok(entries) = std::fs::read_dir(&folder) else { continue };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                folders.push(path);
            } else if matches!(
                path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref(),
                Some("eng" | "rse")
            ) {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

#[test]
fn every_thrustcurve_file_and_the_rasaero_bundle_read_shared_data() {
    let Some(data) = shared_data() else { return };
    let files = motor_files(&data.join("motors"));
    assert_eq!(files.len(), 152, "151 single-motor files and the bundle");
    let mut motors = 0;
    for file in &files {
        let read = read_motor_file(file).unwrap_or_else(|error| panic!("{}: {error}", file.display()));
        for motor in &read {
            assert!(motor.total_impulse_ns() > 0.0);
            assert!(motor.info().propellant_mass_kg < motor.info().total_mass_kg);
        }
        motors += read.len();
    }
    assert_eq!(motors, 151 + 889);
}

#[test]
fn the_h54_files_agree_with_their_stated_impulse_shared_data() {
    let Some(data) = shared_data() else { return };
    let motors = data.join("motors");
    // The .rse states Itot="168.197" and burn-time="3.5"; both files carry the same curve.
    for name in ["Cesaroni_H54.eng", "Cesaroni_H54.rse"] {
        let motor = &read_motor_file(motors.join(name)).unwrap()[0];
        assert!((motor.total_impulse_ns() - 168.197).abs() < 0.01, "{name}: {}", motor.total_impulse_ns());
        assert!((motor.burn_time_s() - 3.5).abs() < 1e-12);
        assert_eq!(motor.info().delays_s, vec![3.0, 5.0, 7.0, 8.0, 9.0]);
        assert!((motor.info().propellant_mass_kg - 0.0966).abs() < 1e-12);
        assert!((motor.info().total_mass_kg - 0.209).abs() < 1e-12);
        assert!((motor.info().diameter_m - 0.029).abs() < 1e-12);
    }
}

#[test]
fn the_bundle_names_each_motor_by_its_line_shared_data() {
    let Some(data) = shared_data() else { return };
    let blocks = read_motor_blocks(data.join("motors/bundles/RASAero_Motors.eng")).unwrap();
    let first = &blocks[0];
    assert_eq!(first.motor.info().designation, "D9W");
    assert_eq!(first.line, 9);
    assert_eq!(first.motor.source(), Some("RASAero_Motors.eng line 9"));
    assert_eq!(first.comments[0], "Aerotech D9 RASP.ENG file made from NAR published data");
}

#[test]
fn the_rse_mass_column_is_the_impulse_rule_shared_data() {
    // Physics reference §7.2: RocketPy's E18 file lists the propellant left, which equals m_p0 (1 − I/I_tot).
    let Some(data) = shared_data() else { return };
    let Some(file) =
        motor_files(&data.join("motor-corpus")).into_iter().find(|f| f.ends_with("rse_motor_example_file.rse"))
    else {
        hpr_testing::skip("the corpus has no rse_motor_example_file.rse");
        return;
    };
    let motor = &read_motor_file(&file).unwrap()[0];
    let casing_kg = motor.info().total_mass_kg - motor.info().propellant_mass_kg;
    for (time_s, propellant_g) in [(0.4, 14.6638), (1.2, 3.9964), (2.0, 0.1145)] {
        let state = hpr_api::Motor::state(motor, &hpr_api::MotorContext { time_s }).unwrap();
        // The file gives four decimals of a gram.
        assert!(((state.mass_kg - casing_kg) * 1000.0 - propellant_g).abs() < 1e-4, "at {time_s} s");
    }
}

#[test]
fn every_corpus_file_reads_or_says_why_shared_data() {
    let Some(data) = shared_data() else { return };
    let files = motor_files(&data.join("motor-corpus"));
    assert!(files.len() >= 70, "found {} files", files.len());
    let mut read = 0;
    for file in &files {
        match read_motor_file(file) {
            Ok(motors) => {
                assert!(!motors.is_empty());
                read += 1;
            }
            Err(error) => {
                let message = error.to_string();
                println!("{}: {message}", file.display());
                assert!(message.contains("line"), "an error names its line: {message}");
                assert!(!message.ends_with('.'), "no trailing period: {message}");
            }
        }
    }
    println!("{read} of {} corpus files read", files.len());
    assert!(read * 10 >= files.len() * 9, "only {read} of {} read", files.len());
}
