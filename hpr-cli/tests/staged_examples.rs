//! Issue 14's "done when": `hpr sim` flies every configuration of OpenRocket's six staged
//! examples (stages, air starts, boosters, powered pods, tube fins), each body to its landing.

use std::process::Command;

/// The staged examples, by file name in OpenRocket's examples folder.
const STAGED: [&str; 6] = [
    "Two stage high power rocket.ork",
    "Three stage low power rocket.ork",
    "Airstart timing.ork",
    "Parallel booster staging.ork",
    "Pods--powered with recovery deployment.ork",
    "Tube fin rocket.ork",
];

#[test]
fn hpr_sim_flies_every_configuration_of_the_six_staged_examples_shared_data() {
    let Some(examples) = hpr_testing::shared_data("openrocket/examples") else { return };
    let mut flown = 0;
    for name in STAGED {
        let path = examples.join(name);
        let document = hpr_formats::ork::read_ork_file(&path).unwrap();
        assert!(!document.rocket.configurations.is_empty(), "{name}: no configuration");
        for number in 1..=document.rocket.configurations.len() {
            let config = number.to_string();
            let output = Command::new(env!("CARGO_BIN_EXE_hpr"))
                .args(["sim", path.to_str().unwrap(), "--config", &config])
                .output()
                .expect("the hpr binary runs");
            let text = String::from_utf8_lossy(&output.stdout);
            assert!(
                output.status.success(),
                "{name}, configuration {number}: {}",
                String::from_utf8_lossy(&output.stderr)
            );
            assert!(text.contains("\napogee "), "{name}, configuration {number}: {text}");
            // A staged flight lists each body (one when the configuration drops nothing), every one
            // with its own landing.
            if let Some(bodies) = text.split("\nbodies (each to its own landing)\n").nth(1) {
                let lines: Vec<&str> = bodies.lines().take_while(|line| line.starts_with("  ")).collect();
                assert!(!lines.is_empty(), "{name}, configuration {number}: {bodies}");
                assert!(lines.iter().all(|line| line.contains(" lands ")), "{name}, configuration {number}: {bodies}");
            }
            flown += 1;
        }
    }
    println!("{flown} configurations of the six staged examples flown");
    assert!(flown >= STAGED.len());
}
