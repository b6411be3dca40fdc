//! The flags every command that reads a design file shares: which configuration, which motor,
//! and whether its recovery devices come along.

use hpr_api::Result;
use hpr_formats::from_file::{motor_from_name_or_file, FromFileOptions};

/// How a design file is read, for every command that reads one: `--config`, `--motor` and
/// `--no-recovery`.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct ReadingArgs {
    /// The motor configuration to use (an `.ork`'s name, id or number); the file's default.
    #[arg(long)]
    pub config: Option<String>,
    /// A motor in place of the design's: a catalogue name (`H128W-10`) or a `.eng`/`.rse` file.
    #[arg(long)]
    pub motor: Option<String>,
    /// Leave out the parachutes and streamers the design file stores.
    #[arg(long = "no-recovery")]
    pub no_recovery: bool,
}

impl ReadingArgs {
    /// The reader's options these flags ask for (a `--motor` read from the catalogue or its file).
    pub fn options(&self) -> Result<FromFileOptions> {
        let motor_override = self.motor.as_deref().map(|m| motor_from_name_or_file(m, None)).transpose()?;
        Ok(FromFileOptions { configuration: self.config.clone(), recovery: !self.no_recovery, motor_override })
    }
}
