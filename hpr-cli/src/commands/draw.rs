//! `hpr draw`: the rocket drawn to scale from the side, with its CG and CP at launch, as SVG.

use std::path::PathBuf;

use hpr_api::{HprError, Result};
use hpr_formats::example;
use hpr_formats::from_file::{rocket_from_file, FromFileOptions};
use hpr_pictures::rocket_drawing::draw_rocket;

/// `hpr draw`'s arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct DrawArgs {
    /// A design file: OpenRocket `.ork`, hpr `.hpr`/`.hprz`, or a rocket's JSON; the bundled
    /// example rocket when left out.
    pub file: Option<PathBuf>,
    /// The motor configuration to draw (an `.ork`'s name, id or number); the file's default.
    #[arg(long)]
    pub config: Option<String>,
    /// Where to write the SVG (rocket.svg by default).
    #[arg(short, long, value_name = "FILE.svg", default_value = "rocket.svg")]
    pub output: PathBuf,
}

/// Runs `hpr draw` and returns what it prints.
pub fn run(args: &DrawArgs) -> Result<String> {
    let rocket = match &args.file {
        None if args.config.is_some() => {
            return Err(HprError::invalid("--config picks a configuration of a design file, and no file was given"))
        }
        None => example::rocket()?,
        Some(path) => {
            let options = FromFileOptions { configuration: args.config.clone(), recovery: true, motor_override: None };
            rocket_from_file(path, &options)?.rocket
        }
    };
    let drawing = draw_rocket(&rocket)?;
    std::fs::write(&args.output, &drawing.svg).map_err(|error| HprError::io(&args.output, &error))?;
    Ok(format!("wrote {}\n", args.output.display()))
}
