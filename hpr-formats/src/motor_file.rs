//! What the motor-file readers share: the motor block they produce, text decoding, and
//! [`read_motor_file`], which picks the reader by extension or content.

use std::path::Path;

use hpr_api::{HprError, Result};
use hpr_models::motor::{ThrustCurveMotor, ThrustCurveSpec};

use crate::{eng, rse};

/// One motor as a file holds it: its checked motor, the line its header (or `<engine>`
/// element) starts on, and the comment lines above or inside it.
#[derive(Debug, Clone)]
pub struct MotorBlock {
    /// The motor, built and checked.
    pub motor: ThrustCurveMotor,
    /// The 1-based line of its header.
    pub line: usize,
    /// Its comments, one per line, without the `;` (RASP) or the tags (RockSim).
    pub comments: Vec<String>,
}

/// The two motor-file formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotorFileFormat {
    /// RASP `.eng` (Physics reference §7.1).
    Eng,
    /// RockSim `.rse` XML (Physics reference §7.2).
    Rse,
}

impl MotorFileFormat {
    /// The format a file's name says, else the one its text looks like: XML starts with `<`
    /// once blank space and a byte-order mark are skipped.
    pub fn detect(file: &str, text: &str) -> Self {
        let lower = file.to_ascii_lowercase();
        if lower.ends_with(".rse") {
            Self::Rse
        } else if lower.ends_with(".eng") {
            Self::Eng
        } else if text.trim_start_matches('\u{feff}').trim_start().starts_with('<') {
            Self::Rse
        } else {
            Self::Eng
        }
    }
}

/// Reads a RASP `.eng` or RockSim `.rse` file into its motors, choosing the reader by the
/// extension (`.eng`, `.rse`, any case) or, for another name, by the content.
pub fn read_motor_file(path: impl AsRef<Path>) -> Result<Vec<ThrustCurveMotor>> {
    Ok(read_motor_blocks(path)?.into_iter().map(|block| block.motor).collect())
}

/// Like [`read_motor_file`], with each motor's line and comments.
pub fn read_motor_blocks(path: impl AsRef<Path>) -> Result<Vec<MotorBlock>> {
    let path = path.as_ref();
    let bytes = crate::size_limit::read_file(path, crate::size_limit::InputKind::Motor)?;
    let file = path.file_name().map(|name| name.to_string_lossy().into_owned()).unwrap_or_default();
    parse_motor_bytes(&bytes, &file)
}

/// Parses a motor file's bytes; `file` names it in errors and picks the format.
pub fn parse_motor_bytes(bytes: &[u8], file: &str) -> Result<Vec<MotorBlock>> {
    let text = decode_text(bytes);
    match MotorFileFormat::detect(file, &text) {
        MotorFileFormat::Eng => eng::parse(&text, file),
        MotorFileFormat::Rse => rse::parse(&text, file),
    }
}

/// A motor file's text: UTF-8 when the bytes are, else Latin-1 (each byte one character),
/// which is what older RASP and RockSim files from ThrustCurve.org are written in.
pub fn decode_text(bytes: &[u8]) -> String {
    match std::str::from_utf8(bytes) {
        Ok(text) => text.to_owned(),
        Err(_) => bytes.iter().map(|&byte| char::from(byte)).collect(),
    }
}

/// Puts a curve read from a file in the order [`ThrustCurveMotor::new`] asks for: sorted by
/// time (a stable sort, so the file's order holds among equal times), and, where several
/// points share a time, only the last one written kept. A file's step (two thrusts at one
/// time) thus becomes the value after the step; the implied `(0, 0)` point is added by the
/// motor itself. The same clean-up as OpenRocket's loaders make, by other rules for the
/// shared times (OpenRocket reference §3.1).
pub(crate) fn tidy_points(points: &mut Vec<[f64; 2]>) {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let mut tidy: Vec<[f64; 2]> = Vec::with_capacity(points.len());
    for point in points.drain(..) {
        match tidy.last_mut() {
            Some(last) if last[0] == point[0] => *last = point,
            _ => tidy.push(point),
        }
    }
    *points = tidy;
}

/// Builds the motor of a block, turning a rule it breaks into a parse error at its header.
fn build_motor(spec: ThrustCurveSpec, file: &str, line: usize) -> Result<ThrustCurveMotor> {
    let designation = spec.designation.clone();
    ThrustCurveMotor::new(spec).map_err(|error| parse_error(file, line, format!("motor `{designation}`: {error}")))
}

/// Builds a block read from a file: names its source (the file, with the header's line when
/// the file holds `several` motors) and checks it as a motor.
pub(crate) fn finish_block(
    mut spec: ThrustCurveSpec,
    line: usize,
    comments: Vec<String>,
    file: &str,
    several: bool,
) -> Result<MotorBlock> {
    spec.source = Some(if several { format!("{file} line {line}") } else { file.to_owned() });
    let motor = build_motor(spec, file, line)?;
    Ok(MotorBlock { motor, line, comments })
}

/// A thrust point read from a file, refused when its time or thrust is negative.
pub(crate) fn check_point(time_s: f64, thrust_n: f64) -> std::result::Result<[f64; 2], String> {
    if time_s < 0.0 {
        return Err(format!("expected a time of zero or more, found {time_s} s"));
    }
    if thrust_n < 0.0 {
        return Err(format!("expected a thrust of zero or more, found {thrust_n} N"));
    }
    Ok([time_s, thrust_n])
}

/// A [`HprError::Parse`] at `line` of `file`.
pub(crate) fn parse_error(file: &str, line: usize, message: String) -> HprError {
    HprError::Parse { file: file.to_owned(), line, message }
}

/// A finite number from a field, or what was expected and found.
pub(crate) fn parse_number(field: &str, what: &str) -> std::result::Result<f64, String> {
    match field.parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(value),
        _ => Err(format!("expected {what} as a number, found `{field}`")),
    }
}

/// The delays of a RASP header field or a RockSim `delays` attribute: seconds separated by
/// `-` or `,`. `P` (plugged) and `None` mean no charge and give no delay; a value of 99 s or
/// more is the formats' placeholder for "none" and is dropped (as OpenRocket does,
/// Physics reference §7.1). The delays come back sorted, each once.
pub(crate) fn parse_delays(field: &str) -> std::result::Result<Vec<f64>, String> {
    let mut delays_s = Vec::new();
    for token in field.split(['-', ',']).map(str::trim).filter(|token| !token.is_empty()) {
        if token.eq_ignore_ascii_case("p") || token.eq_ignore_ascii_case("none") {
            continue;
        }
        match token.parse::<f64>() {
            Ok(delay_s) if delay_s.is_finite() && delay_s >= 0.0 => {
                if delay_s < 99.0 {
                    delays_s.push(delay_s);
                }
            }
            _ => return Err(format!("expected delays in seconds like `6-10-14` or `P`, found `{field}`")),
        }
    }
    delays_s.sort_by(f64::total_cmp);
    delays_s.dedup();
    Ok(delays_s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_read_as_the_formats_write_them() {
        assert_eq!(parse_delays("6-10-14").unwrap(), vec![6.0, 10.0, 14.0]);
        assert_eq!(parse_delays("13-10-8-6-4").unwrap(), vec![4.0, 6.0, 8.0, 10.0, 13.0]);
        assert_eq!(parse_delays("3,5,7").unwrap(), vec![3.0, 5.0, 7.0]);
        assert_eq!(parse_delays("P").unwrap(), Vec::<f64>::new());
        assert_eq!(parse_delays("6-10-14-P").unwrap(), vec![6.0, 10.0, 14.0]);
        assert_eq!(parse_delays("0").unwrap(), vec![0.0]);
        assert_eq!(parse_delays("20-100").unwrap(), vec![20.0]);
        assert_eq!(parse_delays("1000").unwrap(), Vec::<f64>::new());
        assert_eq!(parse_delays("x").unwrap_err(), "expected delays in seconds like `6-10-14` or `P`, found `x`");
    }

    #[test]
    fn tidy_points_sorts_and_keeps_the_last_of_a_shared_time() {
        let mut points = vec![[0.01, 45.0], [0.01, 522.0], [0.12, 304.0], [0.084, 300.0], [1.63, 5.16], [1.63, 0.0]];
        tidy_points(&mut points);
        assert_eq!(points, vec![[0.01, 522.0], [0.084, 300.0], [0.12, 304.0], [1.63, 0.0]]);
    }

    #[test]
    fn latin1_bytes_decode_one_character_each() {
        assert_eq!(decode_text(b"caf\xe9"), "café");
        assert_eq!(decode_text("café".as_bytes()), "café");
    }

    #[test]
    fn the_format_comes_from_the_name_then_the_text() {
        assert_eq!(MotorFileFormat::detect("a.RSE", ""), MotorFileFormat::Rse);
        assert_eq!(MotorFileFormat::detect("a.eng", "<x/>"), MotorFileFormat::Eng);
        assert_eq!(MotorFileFormat::detect("motor.txt", "\u{feff}  <engine-database>"), MotorFileFormat::Rse);
        assert_eq!(MotorFileFormat::detect("motor.txt", "; comment"), MotorFileFormat::Eng);
    }
}
