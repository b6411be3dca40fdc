//! The `hpr` command as a library: [`run`] is the whole command, so a crate that ships models of
//! its own builds an `hpr` binary of its own in three lines (link its registrations, then call
//! [`run`]) and every subcommand finds its models by name. Each subcommand lives in its own
//! file under `commands/` and returns its output as text, which [`run`] prints; an error goes
//! to standard error with a failing exit status.

pub mod commands;

use std::ffi::OsString;
use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// hpr: flight simulation for high-power rockets.
#[derive(Debug, Parser)]
#[command(name = "hpr", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Fly one rocket (the bundled example without a file) and say what happened.
    Sim(Box<commands::sim::SimArgs>),
    /// List every registered model: kind, name, summary, parameters and source.
    Models(commands::models::ModelsArgs),
    /// List or search the bundled motor catalogue, or show one motor.
    Motors(commands::motors::MotorsArgs),
    /// Convert a design file (.ork, .hpr, .hprz, rocket JSON) to .hpr, .hprz or rocket JSON.
    Convert(commands::convert::ConvertArgs),
    /// Fly a design against a flight log: apogee error, altitude RMS, time offset, fitted drag.
    Compare(Box<commands::compare::CompareArgs>),
    /// Fly a design many times with its inputs scattered: the spread of apogee and landing.
    Mc(Box<commands::mc::McArgs>),
    /// Find the ballast or dimension that puts the apogee (or a margin) on a chosen value.
    Solve(Box<commands::solve::SolveArgs>),
    /// List the known errors of hpr's drag and stability, a line each, or explain one.
    Issues(commands::issues::IssuesArgs),
    /// Draw a design to scale from the side, with its CG and CP at launch, as SVG.
    Draw(commands::draw::DrawArgs),
}

/// Runs the command on this process's arguments: parses them, runs the subcommand, prints its
/// output (or the error, to standard error) and gives the exit status. hpr-models' own models
/// are linked here; a caller with models of its own links its crate's before calling.
pub fn run() -> ExitCode {
    run_from(std::env::args_os())
}

/// [`run`] on the arguments given, the first being the program's name.
pub fn run_from(arguments: impl IntoIterator<Item = impl Into<OsString> + Clone>) -> ExitCode {
    // Keeps hpr-models' registrations in the binary (the `inventory` linking trap).
    hpr_models::link();
    let cli = Cli::parse_from(arguments);
    let result = match &cli.command {
        Command::Sim(args) => commands::sim::run(args),
        Command::Models(args) => commands::models::run(args),
        Command::Motors(args) => commands::motors::run(args),
        Command::Convert(args) => commands::convert::run(args),
        Command::Mc(args) => commands::mc::run(args),
        Command::Solve(args) => commands::solve::run(args),
        Command::Compare(args) => commands::compare::run(args),
        Command::Issues(args) => commands::issues::run(args),
        Command::Draw(args) => commands::draw::run(args),
    };
    match result {
        Ok(output) => {
            // A closed pipe (`hpr motors | head`) is not an error worth a panic.
            let _ = std::io::stdout().lock().write_all(output.as_bytes());
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::FAILURE
        }
    }
}
