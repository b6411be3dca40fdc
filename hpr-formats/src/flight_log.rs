//! Flight logs: an altimeter's or flight computer's CSV export read as altitude against time,
//! a simulated flight compared with it, and the drag scale that makes the flight match it.
//!
//! A log is any comma-separated file with a header line naming its columns (Raven, TeleMetrum,
//! RRC3, CATS and spreadsheet exports are): the time column in seconds and an altitude column
//! above the pad in metres or feet are taken, rows whose cells are not numbers skipped.

use std::path::Path;

use hpr_api::{HprError, Result};
use hpr_engine::airframe::Airframe;
use hpr_engine::environment::Environment;
use hpr_engine::flight::{Flight, FlightOptions};
use hpr_engine::monte_carlo::scaled_models::ScaledDrag;

/// Feet in metres (international foot).
pub const FOOT_M: f64 = 0.3048;
/// The speed no sample-to-sample change in altitude may imply, m/s (past Mach 3): faster is an
/// instrument's glitch, dropped.
const GLITCH_SPEED_M_S: f64 = 1000.0;
/// Noise allowed on top of it, m.
const GLITCH_MARGIN_M: f64 = 20.0;
/// The height both a log and a flight are timed from: where each first passes it, m.
pub const LAUNCH_DETECT_M: f64 = 10.0;

/// What to read of a log.
#[derive(Debug, Clone, PartialEq)]
pub struct LogColumns {
    /// The time column's header (after trimming spaces and a leading `#`).
    pub time: String,
    /// The altitude-above-the-pad column's header (the first of two of the same name).
    pub altitude: String,
    /// The altitude's unit: `m` or `ft`.
    pub altitude_unit: String,
}

/// A log's altitude above the pad against time, in time order.
#[derive(Debug, Clone, PartialEq)]
pub struct FlightLog {
    /// (time s, altitude m).
    pub samples: Vec<[f64; 2]>,
    /// Rows dropped as glitches.
    pub glitches: usize,
}

impl FlightLog {
    /// Reads the log file at `path`.
    pub fn from_csv(path: impl AsRef<Path>, columns: &LogColumns) -> Result<Self> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|error| HprError::io(path, &error))?;
        Self::from_csv_text(&text, &path.display().to_string(), columns)
    }

    /// Reads a log from its text; `file` names it in errors.
    pub fn from_csv_text(text: &str, file: &str, columns: &LogColumns) -> Result<Self> {
        let scale = match columns.altitude_unit.as_str() {
            "m" => 1.0,
            "ft" => FOOT_M,
            other => {
                return Err(HprError::invalid(format!("a log's altitude unit must be `m` or `ft`, got `{other}`")))
            }
        };
        let mut samples: Vec<[f64; 2]> = Vec::new();
        let mut glitches = 0;
        for [t, h] in read_column(text, file, &columns.time, &columns.altitude, 1)? {
            let h = h * scale;
            if let Some(last) = samples.last() {
                if t <= last[0] {
                    continue;
                }
                if (h - last[1]).abs() > GLITCH_SPEED_M_S * (t - last[0]) + GLITCH_MARGIN_M {
                    glitches += 1;
                    continue;
                }
            }
            samples.push([t, h]);
        }
        if samples.len() < 2 {
            return Err(HprError::Parse {
                file: file.into(),
                line: 0,
                message: format!(
                    "expected rows of numbers in `{}` and `{}`, found {}",
                    columns.time,
                    columns.altitude,
                    samples.len()
                ),
            });
        }
        Ok(Self { samples, glitches })
    }

    /// The highest sample: (time s, altitude m).
    pub fn apogee(&self) -> [f64; 2] {
        self.samples.iter().copied().fold([0.0, f64::NEG_INFINITY], |best, s| if s[1] > best[1] { s } else { best })
    }
}

/// One column of a log's CSV text against its time column, as (time, value) in file order:
/// the `occurrence`-th column headed `column` (1 for the first; a TeleMetrum export heads both
/// its barometric and its satellite altitude `altitude`), rows whose two cells are not finite
/// numbers skipped. Headers are trimmed of spaces and a leading `#`; `file` names it in errors.
pub fn read_column(text: &str, file: &str, time: &str, column: &str, occurrence: usize) -> Result<Vec<[f64; 2]>> {
    let mut lines = text.lines();
    let header: Vec<String> =
        lines.next().unwrap_or("").split(',').map(|h| h.trim().trim_start_matches('#').trim().to_string()).collect();
    let position = |name: &str, nth: usize| {
        header.iter().enumerate().filter(|(_, h)| *h == name).nth(nth.max(1) - 1).map(|(i, _)| i).ok_or_else(|| {
            HprError::Parse {
                file: file.into(),
                line: 1,
                message: if nth > 1 {
                    format!("expected {nth} columns `{name}`, found the columns {header:?}")
                } else {
                    format!("expected a column `{name}`, found the columns {header:?}")
                },
            }
        })
    };
    let (time, value) = (position(time, 1)?, position(column, occurrence)?);
    Ok(lines
        .filter_map(|line| {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let number = |i: usize| cells.get(i).and_then(|c| c.parse::<f64>().ok()).filter(|v| v.is_finite());
            Some([number(time)?, number(value)?])
        })
        .collect())
}

/// When a series of (time, height) first passes `height_m`, interpolated.
pub fn time_passing(series: &[[f64; 2]], height_m: f64) -> Option<f64> {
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

/// A flight against a log over the log's ascent, both timed from their passing
/// [`LAUNCH_DETECT_M`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LogComparison {
    /// The flight's apogee less the log's, m (the flight's height gained from its start).
    pub apogee_error_m: f64,
    /// The same over the log's apogee.
    pub apogee_error_fraction: f64,
    /// The log's time at the flight's ignition, s.
    pub time_offset_s: f64,
    /// The log's time from the flight's ignition to its apogee, s.
    pub log_apogee_time_s: f64,
    /// Root mean square of the flight's altitude less the log's over the log's ascent, m.
    pub altitude_rms_m: f64,
    /// The log samples compared.
    pub samples: usize,
}

/// The ascent of a flight as (time since ignition s, centre of mass's height gained m).
pub fn ascent(flight: &Flight) -> Result<Vec<[f64; 2]>> {
    let times = flight.column("time_s")?;
    let heights = flight.column("height_above_ground_m")?;
    let start = heights.first().copied().unwrap_or(0.0);
    let apogee_t = flight.apogee_time_s();
    Ok(times.iter().zip(&heights).filter(|(t, _)| **t <= apogee_t).map(|(t, h)| [*t, h - start]).collect())
}

/// The log's time at the ascent's ignition, s: where each first passes [`LAUNCH_DETECT_M`].
pub fn time_offset(log: &FlightLog, ascent: &[[f64; 2]]) -> Result<f64> {
    let none = |what: &str| {
        HprError::invalid(format!("the {what} never passes {LAUNCH_DETECT_M} m, so the two can't be timed together"))
    };
    Ok(time_passing(&log.samples, LAUNCH_DETECT_M).ok_or_else(|| none("log"))?
        - time_passing(ascent, LAUNCH_DETECT_M).ok_or_else(|| none("flight"))?)
}

/// Compares an ascent ([`ascent`]) with `log`.
pub fn compare_ascent(log: &FlightLog, ascent: &[[f64; 2]]) -> Result<LogComparison> {
    let offset = time_offset(log, ascent)?;
    let [apogee_t, apogee_m] = log.apogee();
    let compared: Vec<[f64; 2]> = log.samples.iter().copied().filter(|s| s[0] >= offset && s[0] <= apogee_t).collect();
    let sum: f64 = compared.iter().map(|s| (value_at(ascent, s[0] - offset) - s[1]).powi(2)).sum();
    let flight_apogee = ascent.iter().map(|s| s[1]).fold(f64::NEG_INFINITY, f64::max);
    Ok(LogComparison {
        apogee_error_m: flight_apogee - apogee_m,
        apogee_error_fraction: (flight_apogee - apogee_m) / apogee_m,
        time_offset_s: offset,
        log_apogee_time_s: apogee_t - offset,
        altitude_rms_m: (sum / compared.len().max(1) as f64).sqrt(),
        samples: compared.len(),
    })
}

/// Compares `flight` with `log`.
pub fn compare(log: &FlightLog, flight: &Flight) -> Result<LogComparison> {
    compare_ascent(log, &ascent(flight)?)
}

/// The drag scale that best matches a log, and how well it is known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragFit {
    /// The factor on the flight's C_D0 (hpr's own, or the drag table's) that minimises the
    /// altitude RMS against the log.
    pub scale: f64,
    /// Its standard uncertainty: from the RMS's curvature at the best scale, taking the log's
    /// residuals as independent with the residual RMS as their spread (so a lower bound: a
    /// log's errors are correlated in time).
    pub scale_sd: f64,
    /// The comparison at the best scale.
    pub comparison: LogComparison,
    /// Flights flown to find it.
    pub flights: usize,
}

/// Finds the drag scale, in 0.2 to 5, that makes the flight of `airframe` match `log` best
/// (golden-section search on the altitude RMS over the log's ascent, to 0.1%), with its
/// uncertainty. `options.drag`, when given, is scaled; otherwise the airframe's own drag is.
pub fn fit_drag(
    airframe: &dyn Airframe,
    environment: &Environment,
    rail_length_m: f64,
    options: &FlightOptions,
    log: &FlightLog,
) -> Result<DragFit> {
    let mut flights = 0;
    let mut rms = |scale: f64| -> Result<LogComparison> {
        flights += 1;
        let mut options = options.clone();
        options.interval_s = options.interval_s.or(Some(0.05));
        let drag = options.drag.take().unwrap_or_else(|| airframe.own_drag());
        options.drag = Some(std::sync::Arc::new(ScaledDrag { inner: drag, scale }));
        let flight = Flight::new(airframe, environment, rail_length_m, options)?;
        compare(log, &flight)
    };
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (0.2f64.ln(), 5f64.ln());
    let mut c = b - phi * (b - a);
    let mut d = a + phi * (b - a);
    let (mut fc, mut fd) = (rms(c.exp())?.altitude_rms_m, rms(d.exp())?.altitude_rms_m);
    while (b - a).abs() > 1e-3 {
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - phi * (b - a);
            fc = rms(c.exp())?.altitude_rms_m;
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + phi * (b - a);
            fd = rms(d.exp())?.altitude_rms_m;
        }
    }
    let scale = (0.5 * (a + b)).exp();
    let best = rms(scale)?;
    // The sum of squares S(k) = n·RMS²; its second derivative by central differences.
    let h = 0.02 * scale;
    let n = best.samples as f64;
    let s = |c: &LogComparison| n * c.altitude_rms_m.powi(2);
    let (lo, hi) = (rms(scale - h)?, rms(scale + h)?);
    let curvature = (s(&hi) - 2.0 * s(&best) + s(&lo)) / (h * h);
    let variance = best.altitude_rms_m.powi(2) * n / (n - 1.0).max(1.0);
    let scale_sd = if curvature > 0.0 { (2.0 * variance / curvature).sqrt() } else { f64::INFINITY };
    Ok(DragFit { scale, scale_sd, comparison: best, flights })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn columns() -> LogColumns {
        LogColumns { time: "t".into(), altitude: "alt".into(), altitude_unit: "ft".into() }
    }

    #[test]
    fn a_log_reads_its_columns_in_feet_and_drops_a_glitch() {
        let text = "# t, other, alt\n0, x, 0\n0.5, x, 100\n1.0, x, 50000\n1.5, x, 300\nbad,row\n";
        let log = FlightLog::from_csv_text(text, "log.csv", &columns()).unwrap();
        assert_eq!(log.samples, vec![[0.0, 0.0], [0.5, 30.48], [1.5, 300.0 * 0.3048]]);
        assert_eq!(log.glitches, 1);
        let missing = FlightLog::from_csv_text("time,height\n0,1\n", "log.csv", &columns()).unwrap_err().to_string();
        assert!(missing.contains("expected a column `t`"), "{missing}");
        let unit = LogColumns { altitude_unit: "yards".into(), ..columns() };
        assert!(FlightLog::from_csv_text(text, "log.csv", &unit).is_err());
    }

    #[test]
    fn the_second_column_of_a_name_is_read_when_asked() {
        // As a TeleMetrum export heads its barometric and its satellite altitude.
        let text = "#time, altitude, height, altitude\n0, 1400, 0, 1394\n1, 1500, 100, NaN\n2, 1600, 200, 1601\n";
        assert_eq!(
            read_column(text, "t.csv", "time", "altitude", 1).unwrap(),
            vec![[0.0, 1400.0], [1.0, 1500.0], [2.0, 1600.0]]
        );
        assert_eq!(read_column(text, "t.csv", "time", "altitude", 2).unwrap(), vec![[0.0, 1394.0], [2.0, 1601.0]]);
        let third = read_column(text, "t.csv", "time", "altitude", 3).unwrap_err().to_string();
        assert!(third.contains("expected 3 columns `altitude`"), "{third}");
    }

    #[test]
    fn a_flight_shifted_in_time_has_no_error_once_aligned() {
        let flight: Vec<[f64; 2]> =
            (0..200).map(|i| [i as f64 * 0.1, 100.0 * (i as f64 * 0.1) - 4.0 * (i as f64 * 0.1).powi(2)]).collect();
        let log = FlightLog { samples: flight.iter().map(|s| [s[0] + 1.5, s[1]]).collect(), glitches: 0 };
        let c = compare_ascent(&log, &flight).unwrap();
        assert!((c.time_offset_s - 1.5).abs() < 1e-9);
        assert!(c.altitude_rms_m < 1e-6 && c.apogee_error_m.abs() < 1e-9, "{c:?}");
        // A log 5% below the flight reads a few percent of the climb.
        let low = FlightLog { samples: log.samples.iter().map(|s| [s[0], 0.95 * s[1]]).collect(), glitches: 0 };
        let c = compare_ascent(&low, &flight).unwrap();
        assert!(c.altitude_rms_m > 10.0 && c.altitude_rms_m < 40.0, "{c:?}");
        assert!((c.apogee_error_fraction - 0.05 / 0.95).abs() < 1e-3, "{c:?}");
    }
}
