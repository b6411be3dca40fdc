//! A flight log's altitude against time, and how far a simulated flight is from it.

use hpr_api::{HprError, Result};

use super::spec::{read_text, rocketpy_data_dir, LogSpec};

/// Feet in metres.
const FOOT_M: f64 = 0.3048;
/// The height both the log and the flight are timed from: the first time each passes it.
pub const LAUNCH_DETECT_M: f64 = 10.0;

/// The speed no sample-to-sample change in a log may imply, m/s: past Mach 3, which none of
/// the suite's rockets reaches.
const GLITCH_SPEED_M_S: f64 = 1000.0;
/// Noise allowed on top of it, m.
const GLITCH_MARGIN_M: f64 = 20.0;

/// A log's (time s, altitude above the pad m) samples, in time order.
#[derive(Debug, Clone)]
pub struct FlightLog {
    /// The samples.
    pub samples: Vec<[f64; 2]>,
}

impl FlightLog {
    /// Reads a log's time and altitude columns (headers matched after trimming; the first of
    /// two columns of one name); rows whose cells are not numbers are skipped.
    pub fn read(spec: &LogSpec) -> Result<Self> {
        let path = rocketpy_data_dir().join(&spec.file);
        let text = read_text(&path)?;
        let scale = match spec.altitude_unit.as_str() {
            "m" => 1.0,
            "ft" => FOOT_M,
            other => return Err(HprError::invalid(format!("a log's altitude unit of `m` or `ft`, got `{other}`"))),
        };
        let mut lines = text.lines();
        let header: Vec<String> =
            lines.next().unwrap_or("").split(',').map(|h| h.trim().trim_start_matches('#').to_string()).collect();
        let column = |name: &str| {
            header.iter().position(|h| h == name).ok_or_else(|| {
                HprError::invalid(format!("the log {} has no column `{name}`; its columns are {header:?}", spec.file))
            })
        };
        let (time, altitude) = (column(&spec.time_column)?, column(&spec.altitude_column)?);
        let mut samples: Vec<[f64; 2]> = Vec::new();
        for line in lines {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let (Some(Ok(t)), Some(Ok(h))) =
                (cells.get(time).map(|c| c.parse::<f64>()), cells.get(altitude).map(|c| c.parse::<f64>()))
            else {
                continue;
            };
            if !(t.is_finite() && h.is_finite()) || samples.last().is_some_and(|last| t <= last[0]) {
                continue;
            }
            // A sample that would need the rocket to climb or fall faster than 1 km/s since the
            // last one kept is an instrument's glitch (the RRC3 log of Juno III ends on one).
            if samples
                .last()
                .is_some_and(|last| (h * scale - last[1]).abs() > GLITCH_SPEED_M_S * (t - last[0]) + GLITCH_MARGIN_M)
            {
                continue;
            }
            samples.push([t, h * scale]);
        }
        if samples.len() < 2 {
            return Err(HprError::invalid(format!(
                "the log {} should hold altitude samples, found {}",
                spec.file,
                samples.len()
            )));
        }
        Ok(Self { samples })
    }

    /// The highest sample: (time s, altitude m).
    pub fn apogee(&self) -> [f64; 2] {
        self.samples.iter().copied().fold([0.0, f64::NEG_INFINITY], |best, s| if s[1] > best[1] { s } else { best })
    }

    /// When the altitude first passes `height_m`, interpolated between samples.
    pub fn time_passing(&self, height_m: f64) -> Option<f64> {
        passing(&self.samples, height_m)
    }
}

/// When a series of (time, height) first passes `height_m`, interpolated.
pub fn passing(series: &[[f64; 2]], height_m: f64) -> Option<f64> {
    series.windows(2).find(|w| w[0][1] < height_m && w[1][1] >= height_m).map(|w| {
        let ([t0, h0], [t1, h1]) = (w[0], w[1]);
        t0 + (t1 - t0) * (height_m - h0) / (h1 - h0)
    })
}

/// A series' value at `t`, linear between samples (held at the ends).
pub fn value_at(series: &[[f64; 2]], t: f64) -> f64 {
    let i = series.partition_point(|s| s[0] < t);
    if i == 0 {
        return series[0][1];
    }
    if i >= series.len() {
        return series[series.len() - 1][1];
    }
    let ([t0, h0], [t1, h1]) = (series[i - 1], series[i]);
    h0 + (h1 - h0) * (t - t0) / (t1 - t0)
}

/// A simulated ascent against a log: both timed from their passing [`LAUNCH_DETECT_M`].
#[derive(Debug, Clone, Copy)]
pub struct LogComparison {
    /// The log's time at the flight's ignition, s.
    pub time_offset_s: f64,
    /// The log's time from ignition to its apogee, s.
    pub log_apogee_time_s: f64,
    /// Root mean square of simulated less logged altitude over the log's ascent, m.
    pub altitude_rms_m: f64,
}

/// Compares `flight` (time since ignition, height gained) with `log` over the log's ascent.
pub fn compare(log: &FlightLog, flight: &[[f64; 2]]) -> Option<LogComparison> {
    let offset = log.time_passing(LAUNCH_DETECT_M)? - passing(flight, LAUNCH_DETECT_M)?;
    let [apogee_t, _] = log.apogee();
    let ascent: Vec<[f64; 2]> = log.samples.iter().copied().filter(|s| s[0] >= offset && s[0] <= apogee_t).collect();
    if ascent.is_empty() {
        return None;
    }
    let sum: f64 = ascent.iter().map(|s| (value_at(flight, s[0] - offset) - s[1]).powi(2)).sum();
    Some(LogComparison {
        time_offset_s: offset,
        log_apogee_time_s: apogee_t - offset,
        altitude_rms_m: (sum / ascent.len() as f64).sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flight_shifted_in_time_has_no_error_once_aligned() {
        let flight: Vec<[f64; 2]> =
            (0..200).map(|i| [i as f64 * 0.1, 100.0 * (i as f64 * 0.1) - 4.0 * (i as f64 * 0.1).powi(2)]).collect();
        let log = FlightLog { samples: flight.iter().map(|s| [s[0] + 1.5, s[1]]).collect() };
        let c = compare(&log, &flight).unwrap();
        assert!((c.time_offset_s - 1.5).abs() < 1e-9);
        assert!(c.altitude_rms_m < 1e-6, "{}", c.altitude_rms_m);
        // A log 5% below the flight reads a few percent of the climb.
        let low = FlightLog { samples: log.samples.iter().map(|s| [s[0], 0.95 * s[1]]).collect() };
        let rms = compare(&low, &flight).unwrap().altitude_rms_m;
        assert!(rms > 10.0 && rms < 40.0, "{rms}");
    }
}
