//! The RockSim `.rse` reader (Physics reference §7.2; OpenRocket wiki, "RSE File").
//!
//! An `<engine-database>` holds an `<engine-list>` of `<engine>` elements, each with its facts
//! as attributes — `code`, `mfg`, `dia` and `len` in mm, `initWt` and `propWt` in g, `delays`
//! as comma-separated seconds — an optional `<comments>` and a `<data>` of `<eng-data t= f=/>`
//! points (s, N). The points' `m` and `cg` columns are not read: the motor recomputes its
//! propellant from the impulse delivered (Physics reference §7.3 recommends it; where a file's `m`
//! column was checked it equals that rule) and keeps its centre of mass at half its length.
//! Other attributes (`Itot`, `avgThrust`, the plot settings) are ignored: hpr works them out
//! from the curve.
//!
//! ```
//! let text = r#"<engine-database><engine-list>
//!   <engine mfg="hpr" code="X10" dia="24" len="70" initWt="30" propWt="10" delays="3,5">
//!     <data><eng-data t="0.1" f="12"/><eng-data t="0.9" f="8"/><eng-data t="1.0" f="0"/></data>
//!   </engine>
//! </engine-list></engine-database>"#;
//! let motors = hpr_formats::rse::read(text, "x10.rse").unwrap();
//! assert!((motors[0].info().propellant_mass_kg - 0.010).abs() < 1e-12);
//! ```

use std::collections::HashMap;

use hpr_api::Result;
use hpr_models::motor::{ThrustCurveMotor, ThrustCurveSpec};
use quick_xml::events::{BytesStart, Event};

use crate::motor_file::{check_point, finish_block, parse_delays, parse_error, parse_number, tidy_points, MotorBlock};

/// Reads the motors of a RockSim file's text; `file` names it in errors and in each motor's
/// `source` (with the `<engine>`'s line when the file holds several).
pub fn read(text: &str, file: &str) -> Result<Vec<ThrustCurveMotor>> {
    Ok(parse(text, file)?.into_iter().map(|block| block.motor).collect())
}

/// Like [`read`], with each motor's line and comments.
pub fn parse(text: &str, file: &str) -> Result<Vec<MotorBlock>> {
    let lines = LineIndex::new(text);
    let mut reader = quick_xml::Reader::from_str(text);
    reader.config_mut().trim_text(true);
    let mut engines: Vec<Engine> = Vec::new();
    let mut open: Option<Engine> = None;
    let mut in_comments = false;
    loop {
        let position = usize::try_from(reader.buffer_position()).unwrap_or(usize::MAX);
        let event = reader.read_event().map_err(|error| {
            let at = usize::try_from(reader.error_position()).unwrap_or(usize::MAX);
            parse_error(file, lines.line_of(at), format!("expected well-formed XML, found an error: {error}"))
        })?;
        let line = lines.line_of(lines.next_content(text, position));
        match event {
            Event::Start(element) | Event::Empty(element) if element.name().as_ref() == b"engine" => {
                if let Some(engine) = open.take() {
                    engines.push(engine);
                }
                let attributes = attributes(&element, file, line)?;
                let spec = engine_spec(&attributes).map_err(|message| parse_error(file, line, message))?;
                open = Some(Engine { spec, line, comments: Vec::new() });
            }
            Event::Start(element) | Event::Empty(element) if element.name().as_ref() == b"eng-data" => {
                let Some(engine) = open.as_mut() else {
                    return Err(parse_error(
                        file,
                        line,
                        "expected `<eng-data>` inside an `<engine>`, found it outside".into(),
                    ));
                };
                let attributes = attributes(&element, file, line)?;
                let point = data_point(&attributes).map_err(|message| parse_error(file, line, message))?;
                engine.spec.points.push(point);
            }
            Event::Start(element) if element.name().as_ref() == b"comments" => in_comments = true,
            Event::End(element) if element.name().as_ref() == b"comments" => in_comments = false,
            Event::Text(content) if in_comments => {
                if let (Some(engine), Ok(content)) = (open.as_mut(), content.unescape()) {
                    engine.comments.extend(content.lines().map(str::trim).filter(|l| !l.is_empty()).map(str::to_owned));
                }
            }
            Event::End(element) if element.name().as_ref() == b"engine" => {
                if let Some(engine) = open.take() {
                    engines.push(engine);
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some(engine) = open.take() {
        engines.push(engine);
    }
    if engines.is_empty() {
        return Err(parse_error(file, lines.count(), "expected an `<engine>` element, found none".into()));
    }
    let several = engines.len() > 1;
    engines
        .into_iter()
        .map(|mut engine| {
            if engine.spec.points.is_empty() {
                let message = format!(
                    "motor `{}`: expected `<eng-data>` points in its `<data>`, found none",
                    engine.spec.designation
                );
                return Err(parse_error(file, engine.line, message));
            }
            tidy_points(&mut engine.spec.points);
            finish_block(engine.spec, engine.line, engine.comments, file, several)
        })
        .collect()
}

struct Engine {
    spec: ThrustCurveSpec,
    line: usize,
    comments: Vec<String>,
}

/// An element's attributes by lower-case name.
fn attributes(element: &BytesStart<'_>, file: &str, line: usize) -> Result<HashMap<String, String>> {
    let mut map = HashMap::new();
    for attribute in element.attributes() {
        let attribute = attribute.map_err(|error| {
            parse_error(file, line, format!("expected well-formed attributes, found an error: {error}"))
        })?;
        let key = String::from_utf8_lossy(attribute.key.as_ref()).to_ascii_lowercase();
        let value = attribute.unescape_value().map_err(|error| {
            parse_error(file, line, format!("expected an attribute value, found an error: {error}"))
        })?;
        map.insert(key, value.trim().to_owned());
    }
    Ok(map)
}

fn required<'a>(
    attributes: &'a HashMap<String, String>,
    name: &str,
    what: &str,
) -> std::result::Result<&'a str, String> {
    attributes
        .get(&name.to_ascii_lowercase())
        .map(String::as_str)
        .ok_or_else(|| format!("expected the `<engine>` attribute `{name}` ({what}), found none"))
}

fn engine_spec(attributes: &HashMap<String, String>) -> std::result::Result<ThrustCurveSpec, String> {
    let designation = required(attributes, "code", "the designation")?;
    let context = |message: String| format!("motor `{designation}`: {message}");
    let manufacturer = required(attributes, "mfg", "the manufacturer").map_err(context)?;
    let number = |name: &str, what: &str| -> std::result::Result<f64, String> {
        parse_number(required(attributes, name, what).map_err(context)?, what).map_err(context)
    };
    let diameter_mm = number("dia", "the diameter in mm")?;
    let length_mm = number("len", "the length in mm")?;
    let total_mass_g = number("initWt", "the loaded mass in g")?;
    let propellant_mass_g = number("propWt", "the propellant mass in g")?;
    // A motor may be all propellant in code, but a motor file that says so left its casing out.
    if total_mass_g == propellant_mass_g {
        return Err(context(format!(
            "expected a loaded mass above the propellant mass of {propellant_mass_g} g (the casing's mass), found the same {total_mass_g} g"
        )));
    }
    let delays_s = match attributes.get("delays") {
        Some(delays) => parse_delays(delays).map_err(context)?,
        None => Vec::new(),
    };
    Ok(ThrustCurveSpec {
        manufacturer: manufacturer.to_owned(),
        designation: designation.to_owned(),
        diameter_m: diameter_mm / 1000.0,
        length_m: length_mm / 1000.0,
        delays_s,
        propellant_mass_kg: propellant_mass_g / 1000.0,
        total_mass_kg: total_mass_g / 1000.0,
        points: Vec::new(),
        source: None,
        nozzle_exit_diameter_m: None,
    })
}

fn data_point(attributes: &HashMap<String, String>) -> std::result::Result<[f64; 2], String> {
    let time_s = parse_number(required(attributes, "t", "a time in s")?, "a time in s")?;
    let thrust_n = parse_number(required(attributes, "f", "a thrust in N")?, "a thrust in N")?;
    check_point(time_s, thrust_n)
}

/// Byte offsets of line starts, to turn the XML reader's positions into line numbers.
struct LineIndex {
    starts: Vec<usize>,
}

impl LineIndex {
    fn new(text: &str) -> Self {
        let mut starts = vec![0];
        starts.extend(text.bytes().enumerate().filter(|(_, byte)| *byte == b'\n').map(|(i, _)| i + 1));
        Self { starts }
    }

    /// The 1-based line of a byte offset.
    fn line_of(&self, offset: usize) -> usize {
        self.starts.partition_point(|&start| start <= offset).max(1)
    }

    fn count(&self) -> usize {
        self.starts.len()
    }

    /// The offset of the first non-blank byte at or after `offset` (where the next element
    /// starts), or `offset` itself at the end.
    fn next_content(&self, text: &str, offset: usize) -> usize {
        text.as_bytes()
            .get(offset..)
            .and_then(|rest| rest.iter().position(|byte| !byte.is_ascii_whitespace()))
            .map_or(offset, |skip| offset + skip)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ONE: &str = r#"<engine-database>
  <engine-list>
    <engine mfg="hpr" code="Y20" Type="reloadable" dia="29." len="124." initWt="100." propWt="40"
            delays="4,7,1000" auto-calc-mass="1" auto-calc-cg="1">
      <comments>An invented motor
for this test</comments>
      <data>
        <eng-data t="0." f="0." m="40" cg="62"/>
        <eng-data t="0.05" f="30" m="39" cg="62"/>
        <eng-data t="1.0" f="20" m="5" cg="62"/>
        <eng-data t="1.2" f="0" m="0" cg="62"/>
      </data>
    </engine>
  </engine-list>
</engine-database>
"#;

    #[test]
    fn reads_an_engine_in_si_units() {
        let blocks = parse(ONE, "y20.rse").unwrap();
        assert_eq!(blocks.len(), 1);
        let block = &blocks[0];
        assert_eq!(block.line, 3);
        assert_eq!(block.comments, vec!["An invented motor".to_owned(), "for this test".to_owned()]);
        let info = block.motor.info();
        assert_eq!((info.manufacturer.as_str(), info.designation.as_str()), ("hpr", "Y20"));
        assert!((info.diameter_m - 0.029).abs() < 1e-15);
        assert!((info.length_m - 0.124).abs() < 1e-15);
        assert!((info.total_mass_kg - 0.1).abs() < 1e-15);
        assert!((info.propellant_mass_kg - 0.04).abs() < 1e-15);
        assert_eq!(info.delays_s, vec![4.0, 7.0]);
        assert_eq!(block.motor.points().len(), 4);
        assert_eq!(block.motor.source(), Some("y20.rse"));
    }

    #[test]
    fn errors_name_the_line_and_what_is_missing() {
        let text = ONE.replace(r#"propWt="40""#, "");
        let error = read(&text, "y20.rse").unwrap_err().to_string();
        assert_eq!(
            error,
            "y20.rse line 3: motor `Y20`: expected the `<engine>` attribute `propWt` (the propellant mass in g), found none"
        );
        let text = ONE.replace(r#"t="1.0" f="20""#, r#"t="1.0" f="-20""#);
        let error = read(&text, "y20.rse").unwrap_err().to_string();
        assert_eq!(error, "y20.rse line 10: expected a thrust of zero or more, found -20 N");
        let error = read("<engine-database></engine-database>", "none.rse").unwrap_err().to_string();
        assert_eq!(error, "none.rse line 1: expected an `<engine>` element, found none");
        let error = read("<engine-database><engine-list></engine></engine-database>", "bad.rse").unwrap_err();
        assert!(error.to_string().starts_with("bad.rse line 1: expected well-formed XML"), "{error}");
    }

    #[test]
    fn the_impulse_is_the_area_under_its_points() {
        let motors = read(ONE, "y20.rse").unwrap();
        let expected_ns = 0.5 * 30.0 * 0.05 + 0.5 * 50.0 * 0.95 + 0.5 * 20.0 * 0.2;
        assert!((motors[0].total_impulse_ns() - expected_ns).abs() < 1e-12);
    }
}
