//! A suite rocket's flight log, read with hpr's log reader ([`hpr_formats::flight_log`]).

use hpr_api::Result;
use hpr_formats::flight_log::{FlightLog, LogColumns};

use super::spec::{rocketpy_data_dir, LogSpec};

/// Reads the log `spec` names from RocketPy's data folder.
pub fn read(spec: &LogSpec) -> Result<FlightLog> {
    let columns = LogColumns {
        time: spec.time_column.clone(),
        altitude: spec.altitude_column.clone(),
        altitude_unit: spec.altitude_unit.clone(),
    };
    FlightLog::from_csv(rocketpy_data_dir().join(&spec.file), &columns)
}
