//! Regressions, one file per issue's case: `issue_<N>_<slug>.rs`.
#![allow(clippy::unwrap_used)] // tests may unwrap

mod issue_12_case_12_builder_arguments;
mod issue_12_summary_extremes;
