//! `hpr-ekman`: the whole `hpr` command with this crate's wind model registered beside hpr's own,
//! so `hpr-ekman models` lists `ekman` and `hpr-ekman sim --wind ekman:...` flies it.

fn main() -> std::process::ExitCode {
    // Keeps this crate's registration in the binary, as `hpr_cli::run` keeps hpr-models'.
    hpr_example_wind::link();
    hpr_cli::run()
}
