//! `hpr convert IN OUT`: reads any design hpr reads (an OpenRocket `.ork`, a `.hpr`, a `.hprz`
//! or a rocket's JSON) and writes it as `.hpr`, `.hprz` or the rocket's JSON, by OUT's extension.
//! A `.ork` is converted in one configuration (`--config`, else its default), with its recovery
//! devices unless `--no-recovery`; what reading it noted is printed.

use std::fmt::Write as _;
use std::path::PathBuf;

use hpr_api::Result;
use hpr_formats::from_file::{rocket_from_file, write_design_file};

use super::reading::ReadingArgs;

/// `hpr convert`'s arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct ConvertArgs {
    /// The design to read: `.ork`, `.hpr`, `.hprz` or a rocket's `.json`.
    pub input: PathBuf,
    /// The file to write: `.hpr`, `.hprz` or `.json`.
    pub output: PathBuf,
    /// Which configuration, motor and recovery to read the design with.
    #[command(flatten)]
    pub reading: ReadingArgs,
}

/// Converts, returning what to print.
pub fn run(args: &ConvertArgs) -> Result<String> {
    let design = rocket_from_file(&args.input, &args.reading.options()?)?;
    write_design_file(&args.output, &design)?;
    let rocket = &design.rocket;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "wrote {}: {} ({} configuration {}), {} parts, {} motor mounts filled, {} recovery devices",
        args.output.display(),
        rocket.name(),
        design.source.format,
        design.source.configuration.as_deref().unwrap_or("-"),
        rocket.components().len(),
        rocket.motors().len(),
        rocket.parachute_devices().len()
    );
    if !rocket.notes().is_empty() {
        let _ = writeln!(out, "notes:");
        for note in rocket.notes() {
            let _ = writeln!(out, "  - {note}");
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn converts_the_level_1_ork_to_hpr_and_reads_it_back() {
        hpr_models::link();
        let input =
            PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/fixtures/ork/guides/level-1.ork"));
        let output = std::env::temp_dir().join(format!("hpr-convert-test-{}.hpr", std::process::id()));
        let args = ConvertArgs { input, output: output.clone(), reading: ReadingArgs::default() };
        let printed = run(&args).unwrap();
        assert!(printed.contains("hpr level 1 (ork configuration [H128W-6])"), "{printed}");
        assert!(printed.contains("1 recovery devices"), "{printed}");
        // The book's "Converting" section shows this run, written to `level-1.hpr`.
        let chapter =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/src/the-hpr-design-format.md"))
                .unwrap();
        let shown = printed.replace(&output.display().to_string(), "level-1.hpr");
        assert!(
            chapter.contains(&format!("$ hpr convert validation/fixtures/ork/guides/level-1.ork level-1.hpr\n{shown}")),
            "{shown}"
        );
        let back = rocket_from_file(
            &output,
            &hpr_formats::from_file::FromFileOptions { recovery: true, ..Default::default() },
        )
        .unwrap();
        assert_eq!(back.rocket.parachute_devices().len(), 1);
        std::fs::remove_file(&output).unwrap();
    }

    #[test]
    fn an_output_of_another_kind_is_refused() {
        let input =
            PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../validation/fixtures/ork/guides/level-1.ork"));
        let args = ConvertArgs { input, output: "out.txt".into(), reading: ReadingArgs::default() };
        assert_eq!(
            run(&args).unwrap_err().to_string(),
            "expected an output file ending in .hpr, .hprz or .json, found out.txt"
        );
    }
}
