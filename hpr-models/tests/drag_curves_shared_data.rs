//! RocketPy's drag curves from `../shared/data` (skipped with a note when it is absent): the
//! Calisto curves read into a table with their own numbers; every other drag CSV there either
//! reads or is refused with a parse error naming its file and line, never a panic.

// Test code: a failed unwrap is a failed test.
#![allow(clippy::unwrap_used)]

use std::path::PathBuf;

use hpr_models::drag::{read_drag_curve_csv, read_drag_curve_csv_any_order, DragTable};

fn rockets_dir() -> Option<PathBuf> {
    hpr_testing::shared_data("rocketpy/data/rockets")
}

#[test]
fn calisto_drag_curves_shared_data() {
    let Some(dir) = rockets_dir() else { return };
    let read = |name: &str| std::fs::read_to_string(dir.join("calisto").join(name)).unwrap();
    let power_off = read("powerOffDragCurve.csv");
    let table = DragTable::from_rocketpy_csv(&power_off, "powerOffDragCurve.csv").unwrap();
    let table = table
        .with_power_on(read_drag_curve_csv(&read("powerOnDragCurve.csv"), "powerOnDragCurve.csv").unwrap())
        .unwrap();
    // Every row of the file comes back at its own Mach number, and midway between two rows the
    // table gives their mean.
    let rows: Vec<[f64; 2]> = power_off
        .lines()
        .filter(|line| !line.trim().is_empty())
        .map(|line| {
            let mut fields = line.split(',').map(|f| f.trim().parse::<f64>().unwrap());
            [fields.next().unwrap(), fields.next().unwrap()]
        })
        .collect();
    assert_eq!(table.power_off().rows(), rows);
    for pair in rows.windows(2) {
        let mid_mach = 0.5 * (pair[0][0] + pair[1][0]);
        let expected = 0.5 * (pair[0][1] + pair[1][1]);
        assert!((table.cd0_at(mid_mach, false).unwrap() - expected).abs() < 1e-12, "mach {mid_mach}");
    }
    assert!(table.has_power_on());
    let (first, last) = table.power_off().mach_range();
    println!("calisto power-off curve: {} rows, mach {first} to {last}", rows.len());
}

#[test]
fn every_rocketpy_drag_csv_reads_or_names_its_line_shared_data() {
    let Some(dir) = rockets_dir() else { return };
    let mut read = 0;
    let mut refused = Vec::new();
    for rocket in std::fs::read_dir(&dir).unwrap() {
        let rocket = rocket.unwrap().path();
        if !rocket.is_dir() {
            continue;
        }
        for file in std::fs::read_dir(&rocket).unwrap() {
            let path = file.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().to_string();
            let lower = name.to_lowercase();
            if !(lower.ends_with(".csv") && (lower.contains("drag") || lower.contains("cd"))) {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            match read_drag_curve_csv(&text, &name) {
                Ok(rows) => {
                    assert!(!rows.is_empty());
                    read += 1;
                }
                Err(error) => {
                    let message = error.to_string();
                    assert!(message.starts_with(&format!("{name} line ")), "{message}");
                    // Out of order is the only refusal the lenient reader forgives.
                    let lenient = read_drag_curve_csv_any_order(&text, &name);
                    if message.contains("mach must increase") {
                        let rows = lenient.unwrap();
                        assert!(rows.windows(2).all(|pair| pair[0][0] < pair[1][0]), "{name}");
                        DragTable::new(rows, None, None).unwrap();
                    } else {
                        assert!(lenient.is_err(), "{name}");
                    }
                    refused.push(message);
                }
            }
        }
    }
    println!("{read} drag curves read; {} refused:", refused.len());
    for message in &refused {
        println!("  {message}");
    }
    assert!(read >= 10, "only {read} of RocketPy's drag curves read");
}
