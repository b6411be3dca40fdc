//! The RASP `.eng` reader (Physics reference §7.1; ThrustCurve.org, "RASP File Format").
//!
//! A file holds one motor or several. Each is a block of `;` comment lines, a header of seven
//! fields — `name diameter_mm length_mm delays propellant_kg total_kg manufacturer` — and
//! `time_s thrust_n` lines. A block ends at the next `;` line, the next header or the end of
//! the file. Text after a `;` on any line is a comment; blank lines are skipped. Delays are
//! `-` or `,` separated seconds, `P` for plugged, with 99 s or more meaning none. Dimensions
//! are converted from mm, masses are already kg. The points are sorted and a shared time keeps
//! its last point (see [`crate::motor_file`]); the motor adds the implied `(0, 0)`.
//!
//! ```
//! let text = "; an invented motor\nX10 24 70 3-5 0.01 0.03 hpr\n0.1 12\n0.9 8\n1.0 0\n";
//! let motors = hpr_formats::eng::read(text, "x10.eng").unwrap();
//! assert_eq!(motors[0].info().designation, "X10");
//! assert!((motors[0].info().diameter_m - 0.024).abs() < 1e-12);
//! ```

use hpr_api::Result;
use hpr_models::motor::{ThrustCurveMotor, ThrustCurveSpec};

use crate::motor_file::{check_point, finish_block, parse_delays, parse_error, parse_number, tidy_points, MotorBlock};

/// Reads the motors of a RASP file's text; `file` names it in errors and in each motor's
/// `source` (with the header's line when the file holds several motors).
pub fn read(text: &str, file: &str) -> Result<Vec<ThrustCurveMotor>> {
    Ok(parse(text, file)?.into_iter().map(|block| block.motor).collect())
}

/// Like [`read`], with each motor's header line and comments.
pub fn parse(text: &str, file: &str) -> Result<Vec<MotorBlock>> {
    let mut reader = Reader { file, blocks: Vec::new(), pending_comments: Vec::new(), open: None };
    for (index, raw) in text.lines().enumerate() {
        reader.line(index + 1, raw)?;
    }
    reader.close_block()?;
    if reader.blocks.is_empty() {
        return Err(parse_error(file, text.lines().count(), "expected a motor header line, found none".into()));
    }
    let several = reader.blocks.len() > 1;
    reader.blocks.into_iter().map(|block| finish_block(block.spec, block.line, block.comments, file, several)).collect()
}

/// A header read, and the points that follow it so far.
struct OpenBlock {
    spec: ThrustCurveSpec,
    line: usize,
    comments: Vec<String>,
}

struct Reader<'a> {
    file: &'a str,
    /// The blocks read, with their points tidied, built once their sources are known.
    blocks: Vec<OpenBlock>,
    pending_comments: Vec<String>,
    open: Option<OpenBlock>,
}

impl Reader<'_> {
    fn line(&mut self, number: usize, raw: &str) -> Result<()> {
        let trimmed = raw.trim_start_matches('\u{feff}').trim();
        if let Some(comment) = trimmed.strip_prefix(';') {
            // A comment line ends the data block above it.
            self.close_block()?;
            let comment = comment.trim();
            if !comment.is_empty() {
                self.pending_comments.push(comment.to_owned());
            }
            return Ok(());
        }
        let content = trimmed.split(';').next().unwrap_or("").trim();
        if content.is_empty() {
            return Ok(());
        }
        let fields: Vec<&str> = content.split_whitespace().collect();
        let is_point = fields.len() == 2 && fields.iter().all(|field| field.parse::<f64>().is_ok());
        match &mut self.open {
            Some(block) if is_point => {
                let time_s = parse_number(fields[0], "a time in s").map_err(|m| parse_error(self.file, number, m))?;
                let thrust_n =
                    parse_number(fields[1], "a thrust in N").map_err(|m| parse_error(self.file, number, m))?;
                let point = check_point(time_s, thrust_n).map_err(|m| parse_error(self.file, number, m))?;
                block.spec.points.push(point);
                Ok(())
            }
            Some(_) if fields.len() != 7 => Err(parse_error(
                self.file,
                number,
                format!("expected a `time_s thrust_n` pair or a new motor's header, found `{content}`"),
            )),
            _ => {
                // A header right after data starts the next motor, as when a file leaves out
                // the `;` line between blocks.
                self.close_block()?;
                let spec = parse_header(&fields, content).map_err(|message| parse_error(self.file, number, message))?;
                let comments = std::mem::take(&mut self.pending_comments);
                self.open = Some(OpenBlock { spec, line: number, comments });
                Ok(())
            }
        }
    }

    fn close_block(&mut self) -> Result<()> {
        let Some(mut block) = self.open.take() else {
            return Ok(());
        };
        if block.spec.points.is_empty() {
            let message = format!(
                "motor `{}`: expected `time_s thrust_n` lines after its header, found none",
                block.spec.designation
            );
            return Err(parse_error(self.file, block.line, message));
        }
        tidy_points(&mut block.spec.points);
        self.blocks.push(block);
        Ok(())
    }
}

/// The seven header fields as a spec without points.
fn parse_header(fields: &[&str], content: &str) -> std::result::Result<ThrustCurveSpec, String> {
    if fields.len() != 7 {
        return Err(format!(
            "expected a header of 7 fields (name diameter_mm length_mm delays propellant_kg total_kg manufacturer), found {} in `{content}`",
            fields.len()
        ));
    }
    let diameter_mm = parse_number(fields[1], "the diameter in mm")?;
    let length_mm = parse_number(fields[2], "the length in mm")?;
    let delays_s = parse_delays(fields[3])?;
    let propellant_mass_kg = parse_number(fields[4], "the propellant mass in kg")?;
    let total_mass_kg = parse_number(fields[5], "the total mass in kg")?;
    // A motor may be all propellant in code (a team's motor whose casing is in the airframe),
    // but a motor file that says so has left its casing's mass out.
    if total_mass_kg == propellant_mass_kg {
        return Err(format!(
            "expected a total mass above the propellant mass of {propellant_mass_kg} kg (the casing's mass), found the same {total_mass_kg} kg"
        ));
    }
    Ok(ThrustCurveSpec {
        manufacturer: fields[6].to_owned(),
        designation: fields[0].to_owned(),
        diameter_m: diameter_mm / 1000.0,
        length_m: length_mm / 1000.0,
        delays_s,
        propellant_mass_kg,
        total_mass_kg,
        points: Vec::new(),
        source: None,
        nozzle_exit_diameter_m: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO_MOTORS: &str = "\
; first motor, invented for this test
A1 18 70 3-5-7 0.0050 0.0150 hpr
0.1 4.0
0.5 3.0 ; a note after the numbers
0.8 0.0
;
; second motor
B2-P 24 95 P .012 .030 hpr
0.2 10
1.2 0
";

    #[test]
    fn reads_several_motors_with_their_comments_and_units() {
        let blocks = parse(TWO_MOTORS, "two.eng").unwrap();
        assert_eq!(blocks.len(), 2);
        let first = &blocks[0];
        assert_eq!(first.line, 2);
        assert_eq!(first.comments, vec!["first motor, invented for this test".to_owned()]);
        let info = first.motor.info();
        assert_eq!(info.designation, "A1");
        assert_eq!(info.manufacturer, "hpr");
        assert_eq!(info.delays_s, vec![3.0, 5.0, 7.0]);
        assert!((info.diameter_m - 0.018).abs() < 1e-15);
        assert!((info.length_m - 0.070).abs() < 1e-15);
        assert_eq!(first.motor.points(), &[[0.0, 0.0], [0.1, 4.0], [0.5, 3.0], [0.8, 0.0]]);
        assert_eq!(first.motor.source(), Some("two.eng line 2"));
        let second = &blocks[1];
        assert_eq!(second.motor.info().delays_s, Vec::<f64>::new());
        assert!((second.motor.info().propellant_mass_kg - 0.012).abs() < 1e-15);
        assert_eq!(second.comments, vec!["second motor".to_owned()]);
    }

    #[test]
    fn a_single_motor_names_its_file() {
        let motors = read("C3 18 70 0 0.01 0.02 hpr\n0.3 5\n0.6 0\n", "c3.eng").unwrap();
        assert_eq!(motors[0].source(), Some("c3.eng"));
    }

    #[test]
    fn a_header_without_separator_starts_the_next_motor() {
        let text = "A1 18 70 3 0.005 0.015 hpr\n0.1 4\n0.8 0\nB2 18 70 3 0.005 0.015 hpr\n0.2 6\n0.9 0\n";
        assert_eq!(read(text, "x.eng").unwrap().len(), 2);
    }

    #[test]
    fn errors_name_the_file_the_line_and_what_was_found() {
        let error = read("A1 18 70 3 0.005 hpr\n0.1 4\n", "short.eng").unwrap_err().to_string();
        assert_eq!(
            error,
            "short.eng line 1: expected a header of 7 fields (name diameter_mm length_mm delays propellant_kg total_kg manufacturer), found 6 in `A1 18 70 3 0.005 hpr`"
        );
        let error = read("A1 18 70 3 0.005 0.015 hpr\n0.1 4\n0.5 three\n", "bad.eng").unwrap_err().to_string();
        assert_eq!(
            error,
            "bad.eng line 3: expected a `time_s thrust_n` pair or a new motor's header, found `0.5 three`"
        );
        let error = read("A1 18 70 3 0.005 0.015 hpr\n0.1 -4\n", "neg.eng").unwrap_err().to_string();
        assert_eq!(error, "neg.eng line 2: expected a thrust of zero or more, found -4 N");
        let error = read("A1 eighteen 70 3 0.005 0.015 hpr\n0.1 4\n", "d.eng").unwrap_err().to_string();
        assert_eq!(error, "d.eng line 1: expected the diameter in mm as a number, found `eighteen`");
        let error = read("A1 18 70 3 0.02 0.015 hpr\n0.1 4\n0.2 0\n", "m.eng").unwrap_err().to_string();
        assert_eq!(
            error,
            "m.eng line 1: motor `A1`: a motor's propellant mass must be at most its loaded mass, got 0.02 kg of propellant in 0.015 kg"
        );
        let error = read("; nothing here\n", "empty.eng").unwrap_err().to_string();
        assert_eq!(error, "empty.eng line 1: expected a motor header line, found none");
        let error = read("A1 18 70 3 0.005 0.015 hpr\n;\n", "nopoints.eng").unwrap_err().to_string();
        assert_eq!(
            error,
            "nopoints.eng line 1: motor `A1`: expected `time_s thrust_n` lines after its header, found none"
        );
    }

    #[test]
    fn windows_line_ends_and_a_byte_order_mark_are_fine() {
        let text = "\u{feff};c\r\nA1 18 70 3 0.005 0.015 hpr\r\n0.1 4\r\n0.8 0\r\n";
        let motors = read(text, "crlf.eng").unwrap();
        assert!((motors[0].total_impulse_ns() - (0.5 * 4.0 * 0.1 + 0.5 * 4.0 * 0.7)).abs() < 1e-12);
    }
}
