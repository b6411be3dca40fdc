//! The subcommands, one file each.

pub mod compare;
pub mod convert;
pub mod draw;
pub mod issues;
pub mod mc;
pub mod mc_progress;
pub mod model_flag;
pub mod models;
pub mod motor_table;
pub mod motors;
pub mod parquet_export;
pub mod pictures;
pub mod reading;
pub mod setup;
pub mod sim;
pub mod site_file;
pub mod solve;
