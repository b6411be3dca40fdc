//! The `hpr` command: a thin dispatcher. Each subcommand lives in its own file under
//! `commands/` and returns its output as text, which is printed here; an error goes to
//! standard error with a failing exit status.

mod commands;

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

fn main() -> ExitCode {
    // Keeps hpr-models' registrations in the binary (the `inventory` linking trap).
    hpr_models::link();
    let cli = Cli::parse();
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
