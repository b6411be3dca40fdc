//! Ctrl-C stops `hpr mc` cleanly: exit status 130, a line saying how many flights flew, and
//! no half-written export left behind; and piped, no bar at all.
#![cfg(unix)]
#![allow(clippy::unwrap_used)] // tests may unwrap

use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[test]
fn ctrl_c_stops_a_run_saying_how_many_flights_flew_and_removes_the_half_written_export() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("mc-stopped");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let export = dir.join("run.csv");
    let child = Command::new(env!("CARGO_BIN_EXE_hpr"))
        .args(["mc", "--runs", "1000000", "--export", export.to_str().unwrap()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The export is made once the nominal flight has flown and the handler is in place.
    let started = Instant::now();
    while !export.exists() {
        assert!(started.elapsed() < Duration::from_secs(120), "the run never began its export");
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(Duration::from_millis(1500));
    let signalled = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(signalled.success());
    let output = child.wait_with_output().unwrap();
    assert_eq!(output.status.code(), Some(130));
    assert!(output.stdout.is_empty(), "a stopped run prints no summary");
    let said = String::from_utf8_lossy(&output.stderr);
    let line = said.lines().find(|l| l.starts_with("stopped by Ctrl-C: ")).unwrap_or_else(|| panic!("{said}"));
    let flown: usize = line["stopped by Ctrl-C: ".len()..].split(' ').next().unwrap().parse().unwrap();
    assert!(flown < 1_000_000, "{line}");
    assert_eq!(
        line,
        format!("stopped by Ctrl-C: {flown} of 1000000 flights flown; {} removed, half written", export.display())
    );
    assert!(!export.exists(), "the half-written export is still there");
}

#[test]
fn a_piped_run_draws_no_progress_bar() {
    let output = Command::new(env!("CARGO_BIN_EXE_hpr")).args(["mc", "--runs", "4"]).output().unwrap();
    assert!(output.status.success());
    assert!(output.stderr.is_empty(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(String::from_utf8_lossy(&output.stdout).contains("4 flown, 0 failed"));
}
