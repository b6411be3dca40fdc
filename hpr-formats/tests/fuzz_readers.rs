//! Fuzzing on stable Rust: every reader (`.eng`, `.rse`, `.ork`, `.hpr`, `.hprz`, drag CSV) is
//! given seed files mutated at random (bytes flipped, cut short, spliced, numbers replaced by
//! NaN, negatives, empties and extremes) and must answer with what it read or an error, never a
//! panic, a hang or unbounded memory (the size limits bound it), and its messages must name no
//! "line 0" and carry no Rust debug text. The seeds are the repository's own files, and the
//! `shared_data` test adds a few of `../shared/data`'s when it is there. Each test stops after a
//! fixed number of cases, so `cargo test` stays in seconds.
#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

use std::path::{Path, PathBuf};

use hpr_formats::design_file::write_hprz;
use hpr_formats::from_file::{rocket_from_bytes, FromFileOptions};
use hpr_formats::motor_file::parse_motor_bytes;
use hpr_models::drag::read_drag_curve_csv;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

const REPOSITORY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

/// The texts a number is replaced by: what OpenRocket and hand-edited files were seen to hold.
const ODD_NUMBERS: [&str; 9] = ["NaN", "-1", "-1e300", "1e308", "", "inf", "0", "1000000000", "-0"];

/// One seed: a file's name (its extension picks the reader) and bytes.
#[derive(Debug, Clone)]
struct Seed {
    name: String,
    bytes: Vec<u8>,
}

/// A way of spoiling a seed.
#[derive(Debug, Clone)]
enum Mutation {
    Flip { at: usize, byte: u8 },
    Cut { at: usize },
    Splice { from: usize, to: usize, length: usize },
    Number { which: usize, odd: usize },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(at, byte)| Mutation::Flip { at, byte }),
        any::<usize>().prop_map(|at| Mutation::Cut { at }),
        (any::<usize>(), any::<usize>(), 1usize..64).prop_map(|(from, to, length)| Mutation::Splice {
            from,
            to,
            length
        }),
        (any::<usize>(), 0..ODD_NUMBERS.len()).prop_map(|(which, odd)| Mutation::Number { which, odd }),
        (any::<usize>(), 0..ODD_NUMBERS.len()).prop_map(|(which, odd)| Mutation::Number { which, odd }),
    ]
}

/// The runs of digits (with a sign, point and exponent) in `bytes`, as ranges.
fn numbers(bytes: &[u8]) -> Vec<std::ops::Range<usize>> {
    let mut runs = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i].is_ascii_digit() {
            let mut start = i;
            if start > 0 && bytes[start - 1] == b'-' {
                start -= 1;
            }
            while i < bytes.len() && (bytes[i].is_ascii_digit() || b".eE+-".contains(&bytes[i])) {
                i += 1;
            }
            runs.push(start..i);
        } else {
            i += 1;
        }
    }
    runs
}

fn mutate(bytes: &[u8], mutations: &[Mutation]) -> Vec<u8> {
    let mut out = bytes.to_vec();
    for m in mutations {
        if out.is_empty() {
            break;
        }
        let n = out.len();
        match *m {
            Mutation::Flip { at, byte } => out[at % n] = byte,
            Mutation::Cut { at } => out.truncate(at % n),
            Mutation::Splice { from, to, length } => {
                let from = from % n;
                let piece: Vec<u8> = out[from..(from + length).min(n)].to_vec();
                let to = to % n;
                out.splice(to..to, piece);
            }
            Mutation::Number { which, odd } => {
                let runs = numbers(&out);
                if !runs.is_empty() {
                    let run = runs[which % runs.len()].clone();
                    out.splice(run, ODD_NUMBERS[odd].bytes());
                }
            }
        }
    }
    out
}

/// Reads `bytes` as `name` with the reader its extension picks; the message when it refuses.
fn read(name: &str, bytes: &[u8]) -> Option<String> {
    let lower = name.to_ascii_lowercase();
    let result = if lower.ends_with(".eng") || lower.ends_with(".rse") {
        parse_motor_bytes(bytes, name).map(|_| ())
    } else if lower.ends_with(".csv") {
        read_drag_curve_csv(&String::from_utf8_lossy(bytes), name).map(|_| ())
    } else {
        rocket_from_bytes(bytes, name, &FromFileOptions { recovery: true, ..FromFileOptions::default() }).map(|_| ())
    };
    result.err().map(|error| error.to_string())
}

fn check_message(name: &str, message: &str) -> std::result::Result<(), TestCaseError> {
    prop_assert!(!message.is_empty(), "{name}: an empty message");
    prop_assert!(!message.contains(" line 0"), "{name}: {message}");
    for debug in ["Some(", "None)", "Ok(", "Err("] {
        prop_assert!(!message.contains(debug), "{name}: Rust debug text in {message}");
    }
    Ok(())
}

fn fuzz(seeds: &[Seed], cases: u32) {
    assert!(!seeds.is_empty());
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    let mut runner = TestRunner::new(config);
    let strategy = (0..seeds.len(), proptest::collection::vec(mutation(), 1..4));
    runner
        .run(&strategy, |(which, mutations)| {
            let seed = &seeds[which];
            let bytes = mutate(&seed.bytes, &mutations);
            match read(&seed.name, &bytes) {
                Some(message) => check_message(&seed.name, &message),
                None => Ok(()),
            }
        })
        .unwrap();
}

fn seed(path: &Path) -> Seed {
    Seed { name: path.file_name().unwrap().to_string_lossy().into_owned(), bytes: std::fs::read(path).unwrap() }
}

/// The repository's own seeds: the regression corpus, the `.ork` fixtures, an `.hprz` made from
/// one, and a motor file and a drag table written here.
fn repository_seeds() -> Vec<Seed> {
    let mut seeds = Vec::new();
    for folder in ["hpr-formats/tests/regressions/corpus", "validation/fixtures/ork/guides"] {
        let mut paths: Vec<PathBuf> =
            std::fs::read_dir(Path::new(REPOSITORY).join(folder)).unwrap().map(|e| e.unwrap().path()).collect();
        paths.sort();
        for path in paths {
            let name = path.to_string_lossy().to_string();
            if !name.ends_with(".expect") && !name.ends_with(".md") {
                seeds.push(seed(&path));
            }
        }
    }
    let level_1 = Path::new(REPOSITORY).join("validation/fixtures/ork/guides/level-1.ork");
    let design = hpr_formats::from_file::rocket_from_file(&level_1, &FromFileOptions::default()).unwrap();
    seeds.push(Seed { name: "level-1.hprz".into(), bytes: write_hprz(&design).unwrap() });
    seeds.push(Seed {
        name: "invented.eng".into(),
        bytes: b"; invented\nA1 18 70 3-5-7 0.0050 0.0150 hpr\n0.1 4.0\n0.5 3.0\n0.8 0.0\n".to_vec(),
    });
    seeds.push(Seed { name: "drag.csv".into(), bytes: b"mach,cd\n0.0,0.5\n0.8,0.55\n1.2,0.7\n".to_vec() });
    seeds
}

#[test]
fn mutated_repository_files_get_an_answer_or_a_clean_error() {
    hpr_models::link();
    fuzz(&repository_seeds(), 400);
}

/// Up to `count` files under `folder` ending in `extension` and smaller than 200 kB, in name
/// order (a fixed pick, so a failure repeats).
fn shared_files(folder: &Path, extension: &str, count: usize) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut stack = vec![folder.to_path_buf()];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e.eq_ignore_ascii_case(extension))
                && entry.metadata().is_ok_and(|m| m.len() < 200_000)
            {
                found.push(path);
            }
        }
    }
    found.sort();
    found.truncate(count);
    found
}

#[test]
fn mutated_shared_data_files_get_an_answer_or_a_clean_error_shared_data() {
    let Some(shared) = hpr_testing::shared_data("") else { return };
    hpr_models::link();
    let mut seeds = Vec::new();
    for (extension, count) in [("eng", 4), ("rse", 4), ("ork", 4), ("csv", 4)] {
        seeds.extend(shared_files(&shared, extension, count).iter().map(|path| seed(path)));
    }
    println!("{} seeds from {}", seeds.len(), shared.display());
    fuzz(&seeds, 300);
}
