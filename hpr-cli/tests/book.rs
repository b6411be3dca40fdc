//! The book's command-line examples: every ```console block of the chapters this crate's
//! commands appear in is run, and its output must be what the block shows.

use std::process::Command;

/// The chapters whose console blocks are `hpr` commands this crate runs today.
const CHAPTERS: &[&str] = &["motors.md", "stages.md"];

/// The words of a command line, with double quotes grouping words.
fn words(line: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut word = String::new();
    let mut quoted = false;
    let mut started = false;
    for c in line.chars() {
        match c {
            '"' => {
                quoted = !quoted;
                started = true;
            }
            c if c.is_whitespace() && !quoted => {
                if started {
                    words.push(std::mem::take(&mut word));
                    started = false;
                }
            }
            c => {
                word.push(c);
                started = true;
            }
        }
    }
    if started {
        words.push(word);
    }
    words
}

/// `(command line, shown output)` of each console block.
fn console_blocks(chapter: &str) -> Vec<(String, String)> {
    let mut blocks = Vec::new();
    let mut lines = chapter.lines();
    while let Some(line) = lines.next() {
        if line.trim() != "```console" {
            continue;
        }
        let command = lines.next().unwrap_or("").trim_start_matches("$ ").to_owned();
        let mut shown = String::new();
        for line in lines.by_ref() {
            if line.starts_with("```") {
                break;
            }
            shown.push_str(line);
            shown.push('\n');
        }
        blocks.push((command, shown));
    }
    blocks
}

#[test]
fn the_chapters_console_blocks_show_what_hpr_prints() {
    for name in CHAPTERS {
        let path = format!("{}/../docs/src/{name}", env!("CARGO_MANIFEST_DIR"));
        let chapter = std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"));
        let blocks = console_blocks(&chapter);
        assert!(!blocks.is_empty(), "{name} has no console blocks");
        for (command, shown) in blocks {
            let words = words(&command);
            assert_eq!(words[0], "hpr", "{name}: `{command}` is not an hpr command");
            // From the repository's root, as the chapters say to run them.
            let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
            let output = Command::new(env!("CARGO_BIN_EXE_hpr")).current_dir(root).args(&words[1..]).output().unwrap();
            let printed =
                String::from_utf8_lossy(&output.stdout).into_owned() + &String::from_utf8_lossy(&output.stderr);
            assert_eq!(printed, shown, "{name}: `{command}` prints something else now");
        }
    }
}

#[test]
fn command_lines_split_like_a_shell() {
    assert_eq!(words(r#"hpr motors "Cesaroni H15" --json"#), vec!["hpr", "motors", "Cesaroni H15", "--json"]);
}
