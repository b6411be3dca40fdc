//! The one error type of the library.

use thiserror::Error;

/// Every error hpr reports. Each message says what was expected and what was found, in lower
/// case, without a trailing period: the wording is API and tests assert it.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum HprError {
    /// An argument or design value outside what it may be.
    #[error("{0}")]
    InvalidInput(String),
    /// A file (or text standing for one) that could not be read as its format.
    #[error("{}", parse_message(file, *line, message))]
    Parse {
        /// The file's name, or a description such as `<text>`.
        file: String,
        /// The 1-based line the problem is on (0 when no line applies).
        line: usize,
        /// What was expected and what was found.
        message: String,
    },
    /// A name (motor, material, model, part) that is not there.
    #[error("{0}")]
    NotFound(String),
    /// A model refused to answer (outside its range, a callable that raised, ...).
    #[error("{0}")]
    Model(String),
    /// A function of the user's (a Python callable) raised; a Monte Carlo run stops on it
    /// rather than counting a failed flight, and the binding raises the function's own error.
    #[error("{0}")]
    Callback(String),
    /// The integrator or an event search could not go on.
    #[error("{0}")]
    Integration(String),
    /// Something hpr cannot fly yet, with where and why.
    #[error("{0}")]
    Unsupported(String),
    /// An operating-system error reading or writing a file.
    #[error("{path}: {message}")]
    Io {
        /// The path that was read or written.
        path: String,
        /// The operating system's message.
        message: String,
    },
}

impl HprError {
    /// An [`HprError::InvalidInput`] from anything printable.
    pub fn invalid(message: impl Into<String>) -> Self {
        Self::InvalidInput(message.into())
    }

    /// An [`HprError::Io`] for `path`.
    pub fn io(path: impl AsRef<std::path::Path>, error: &std::io::Error) -> Self {
        Self::Io { path: path.as_ref().display().to_string(), message: error.to_string() }
    }
}

/// The library's result type.
pub type Result<T, E = HprError> = std::result::Result<T, E>;

/// `value` followed by its unit, or alone when the quantity has none (a scale factor, a Mach
/// number), so a message never ends in a stray space.
fn with_unit(value: f64, unit: &str) -> String {
    if unit.is_empty() {
        readable_number(value)
    } else {
        format!("{} {unit}", readable_number(value))
    }
}

/// A parse error's text: the file, its line when one applies, and the message.
fn parse_message(file: &str, line: usize, message: &str) -> String {
    if line == 0 {
        format!("{file}: {message}")
    } else {
        format!("{file} line {line}: {message}")
    }
}

/// `value` as a message prints it: as Rust writes it (the shortest text that reads back to the
/// same number) when that is short, and in scientific notation to six significant digits when
/// it is very large or very small, so a message never carries a 309-digit number.
pub fn readable_number(value: f64) -> String {
    let magnitude = value.abs();
    if value.is_finite() && value != 0.0 && !(1e-4..1e9).contains(&magnitude) {
        let text = format!("{value:.5e}");
        match text.split_once('e') {
            Some((mantissa, exponent)) if mantissa.contains('.') => {
                format!("{}e{exponent}", mantissa.trim_end_matches('0').trim_end_matches('.'))
            }
            _ => text,
        }
    } else {
        value.to_string()
    }
}

/// Checks that `value` is finite and positive, naming it and its unit otherwise.
// The checks run in the flight's inner loop: inlined, with the message made out of line.
#[inline]
pub fn require_positive(name: &str, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(not_positive(name, value, unit))
    }
}

#[cold]
#[inline(never)]
fn not_positive(name: &str, value: f64, unit: &str) -> HprError {
    HprError::invalid(format!("{name} must be a finite number above zero, got {}", with_unit(value, unit)))
}

/// Checks that `value` is finite and not negative, naming it and its unit otherwise.
#[inline]
pub fn require_non_negative(name: &str, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(negative(name, value, unit))
    }
}

#[cold]
#[inline(never)]
fn negative(name: &str, value: f64, unit: &str) -> HprError {
    HprError::invalid(format!("{name} must be a finite number, zero or more, got {}", with_unit(value, unit)))
}

/// Checks that `value` is finite, naming it and its unit otherwise.
#[inline]
pub fn require_finite(name: &str, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(not_finite(name, value, unit))
    }
}

#[cold]
#[inline(never)]
fn not_finite(name: &str, value: f64, unit: &str) -> HprError {
    HprError::invalid(format!("{name} must be a finite number, got {}", with_unit(value, unit)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_far_from_one_are_printed_short() {
        assert_eq!(readable_number(1e300), "1e300");
        assert_eq!(readable_number(-1.355365025431029e21), "-1.35537e21");
        assert_eq!(readable_number(2.5e-7), "2.5e-7");
        assert_eq!(readable_number(123456.25), "123456.25");
        assert_eq!(readable_number(0.1), "0.1");
        assert_eq!(readable_number(f64::NEG_INFINITY), "-inf");
        let error = require_positive("a length", -f64::MAX, "m").unwrap_err();
        assert_eq!(error.to_string(), "a length must be a finite number above zero, got -1.79769e308 m");
    }

    #[test]
    fn a_parse_error_with_no_line_names_none() {
        let error = HprError::Parse { file: "a.hpr".into(), line: 0, message: "expected json".into() };
        assert_eq!(error.to_string(), "a.hpr: expected json");
        let error = HprError::Parse { file: "a.hpr".into(), line: 3, message: "expected json".into() };
        assert_eq!(error.to_string(), "a.hpr line 3: expected json");
    }

    #[test]
    fn a_unitless_value_ends_the_message_without_a_space() {
        let error = require_positive("a motor's impulse scale", 0.0, "").unwrap_err();
        assert_eq!(error.to_string(), "a motor's impulse scale must be a finite number above zero, got 0");
        let error = require_non_negative("a length", -1.5, "m").unwrap_err();
        assert_eq!(error.to_string(), "a length must be a finite number, zero or more, got -1.5 m");
        let error = require_finite("a Mach number", f64::NAN, "").unwrap_err();
        assert_eq!(error.to_string(), "a Mach number must be a finite number, got NaN");
    }
}
