//! Regressions: the bad-input corpus (`corpus/`, each file with the outcome it must get) and the
//! cases that need more than a file, one module per issue's case (`issue_<N>_<slug>.rs`).
#![allow(clippy::unwrap_used)] // tests may unwrap: a failure is the message

mod corpus;
mod issue_12_case_01_thrust_points;
mod issue_12_case_02_repeats;
mod issue_12_case_13_ambiguous_motor_names;
mod issue_12_convert;
mod issue_12_size_limits;
