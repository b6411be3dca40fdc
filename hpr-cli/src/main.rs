//! The `hpr` command: the library's [`hpr_cli::run`], with hpr's own models.

fn main() -> std::process::ExitCode {
    hpr_cli::run()
}
