//! A run as CSV: two comment lines recording hpr's version, the seed and the deviations, then
//! a header and one row a flight, in the order of [`MonteCarlo::columns`].
//!
//! Numbers are written in Rust's shortest form that reads back to the same `f64`, so the file
//! holds the run's numbers exactly; NaN (a failed flight's figures) is written `NaN`.

use std::fmt::Write;

use super::run::{FlightResult, MonteCarlo};

impl MonteCarlo {
    /// The run as CSV text, as `hpr mc --export` writes it.
    pub fn to_csv(&self) -> String {
        let mut text = self.csv_header();
        for flight in &self.flights {
            text.push_str(&Self::csv_row(flight));
        }
        text
    }

    /// The CSV's two comment lines and its header line.
    pub(super) fn csv_header(&self) -> String {
        let mut text = String::new();
        let deviations: Vec<String> =
            self.dispersion.named().iter().map(|(name, value)| format!("{name}={}", number(*value))).collect();
        let _ = writeln!(text, "# hpr {} monte carlo: seed {}, runs {}", self.hpr_version, self.seed, self.runs);
        let _ = writeln!(text, "# {}", deviations.join(" "));
        let _ = writeln!(text, "{}", self.columns().join(","));
        text
    }

    /// One flight's CSV line.
    pub(super) fn csv_row(flight: &FlightResult) -> String {
        let mut row: Vec<String> = vec![flight.index.to_string()];
        row.extend(flight.inputs.iter().chain(&flight.outcomes).map(|v| number(*v)));
        match &flight.failure {
            None => row.extend(["flown".to_string(), String::new(), String::new()]),
            Some((at, reason)) => row.extend(["failed".to_string(), at.name().to_string(), quoted(reason)]),
        }
        row.join(",") + "\n"
    }
}

fn number(value: f64) -> String {
    if value.is_nan() {
        "NaN".into()
    } else {
        format!("{value}")
    }
}

/// A text field quoted as RFC 4180 wants: in double quotes, with its own quotes doubled.
fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('"', "\"\""))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly_and_text_is_quoted() {
        for value in [0.1, 1.0 / 3.0, 1e-9, 12345.678901234567, -0.0] {
            assert_eq!(number(value).parse::<f64>().unwrap().to_bits(), value.to_bits());
        }
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(quoted("a \"b\", c"), "\"a \"\"b\"\", c\"");
    }
}
