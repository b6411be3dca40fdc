//! Reading single values out of the element tree: numbers, booleans, "auto" lengths, materials
//! and placements, each failing with the file, line and element when the text is not a value.

use hpr_api::{readable_number as readable, HprError, Result};

use super::document::{AutoLength, AxialMethod, AxialPlacement, MaterialKind, OrkMaterial};
use super::xml_tree::XmlElement;

/// The most instances of one part (fins in a set, lugs, buttons, rings, pods, shroud lines) a
/// design may give: no rocket carries more of one part, and each instance of a lug, button,
/// ring or pod is a part of the rocket hpr builds (what the repeats make together, nested in
/// pods, is bounded too: `to_rocket::repeats`).
pub const MAX_COUNT: u32 = 1000;

/// The elements that hold a size, in metres, kilograms or seconds: never negative.
const SIZES: [&str; 38] = [
    "length",
    "radius",
    "outerradius",
    "innerradius",
    "aftradius",
    "foreradius",
    "thickness",
    "aftshoulderlength",
    "aftshoulderradius",
    "aftshoulderthickness",
    "foreshoulderlength",
    "foreshoulderradius",
    "foreshoulderthickness",
    "shoulderlength",
    "shoulderradius",
    "shoulderthickness",
    "rootchord",
    "tipchord",
    "height",
    "tabheight",
    "tablength",
    "filletradius",
    "mass",
    "overridemass",
    "packedlength",
    "packedradius",
    "diameter",
    "outerdiameter",
    "innerdiameter",
    "linelength",
    "deploydelay",
    "deployaltitude",
    "delay",
    "baseheight",
    "flangeheight",
    "screwheight",
    "launchrodlength",
    "cordlength",
];

/// The largest size a design may give, in its unit (m, kg or s): no part of a rocket is a
/// thousand kilometres long or weighs a thousand tonnes.
pub const MAX_SIZE: f64 = 1e6;

/// The reader's state while it walks one file: the file's name and the notes it collects.
#[derive(Debug)]
pub(crate) struct ReadContext {
    pub file: String,
    pub notes: Vec<String>,
}

impl ReadContext {
    pub fn error(&self, line: usize, message: impl Into<String>) -> HprError {
        HprError::Parse { file: self.file.clone(), line, message: message.into() }
    }

    pub fn note(&mut self, note: impl Into<String>) {
        let note = note.into();
        if !self.notes.contains(&note) {
            self.notes.push(note);
        }
    }

    /// Parses a number, naming the element when the text is not one: a finite number, and for
    /// a size (a length, radius, thickness, chord, mass, delay) zero or more and at most
    /// [`MAX_SIZE`]. OpenRocket writes none of NaN, infinity or a negative size (none of the
    /// 232 designs of the corpus hpr is checked against holds one), so such a value is a
    /// damaged file, not a default to take.
    pub fn parse_number(&self, text: &str, element: &str, line: usize) -> Result<f64> {
        let value = text
            .trim()
            .parse::<f64>()
            .map_err(|_| self.error(line, format!("expected a number in <{element}>, found \"{}\"", shorten(text))))?;
        if !value.is_finite() {
            return Err(self.error(line, format!("expected a finite number in <{element}>, found {}", readable(value))));
        }
        if SIZES.contains(&element) && !(0.0..=MAX_SIZE).contains(&value) {
            return Err(self.error(
                line,
                format!(
                    "expected a size of zero or more, at most {}, in <{element}>, found {}",
                    readable(MAX_SIZE),
                    readable(value)
                ),
            ));
        }
        if element == "cant" && value.abs() > 90.0 {
            return Err(self.error(
                line,
                format!("expected a fin cant between -90 and 90 degrees in <cant>, found {}", readable(value)),
            ));
        }
        Ok(value)
    }

    /// An optional numeric child; an empty one is an error (OpenRocket writes no empty number).
    pub fn number(&self, parent: &XmlElement, name: &str) -> Result<Option<f64>> {
        match parent.child(name) {
            None => Ok(None),
            Some(child) if child.text.trim().is_empty() => {
                Err(self.error(child.line, format!("expected a number in <{name}>, found an empty element")))
            }
            Some(child) => self.parse_number(&child.text, name, child.line).map(Some),
        }
    }

    /// A numeric child that OpenRocket always writes; when a file leaves it out, OpenRocket's
    /// own default is taken and a note says so.
    pub fn number_or(&mut self, parent: &XmlElement, name: &str, default: f64, owner: &str) -> Result<f64> {
        match self.number(parent, name)? {
            Some(value) => Ok(value),
            None => {
                self.note(format!("{owner}: no <{name}>, taken as {default}"));
                Ok(default)
            }
        }
    }

    /// A numeric attribute.
    pub fn number_attribute(&self, element: &XmlElement, name: &str) -> Result<Option<f64>> {
        match element.attribute(name) {
            None => Ok(None),
            Some(text) if text.trim().is_empty() => Ok(None),
            Some(text) => text.trim().parse::<f64>().map(Some).map_err(|_| {
                self.error(
                    element.line,
                    format!("expected a number in attribute {name} of <{}>, found \"{}\"", element.name, shorten(text)),
                )
            }),
        }
    }

    /// A non-negative integer child such as a fin count, at most [`MAX_COUNT`].
    pub fn count(&self, parent: &XmlElement, name: &str) -> Result<Option<u32>> {
        match parent.child(name) {
            None => Ok(None),
            Some(child) => {
                let value = self.parse_number(&child.text, name, child.line)?;
                if !(value.is_finite() && value >= 0.0 && value.fract() == 0.0) {
                    return Err(self.error(
                        child.line,
                        format!("expected a whole number zero or more in <{name}>, found {}", readable(value)),
                    ));
                }
                if value > f64::from(MAX_COUNT) {
                    return Err(self.error(
                        child.line,
                        format!("expected at most {MAX_COUNT} in <{name}>, found {}", readable(value)),
                    ));
                }
                // The checks above make the conversion exact.
                Ok(Some(value as u32))
            }
        }
    }

    /// A boolean child (`true`/`false`).
    pub fn boolean(&self, parent: &XmlElement, name: &str) -> Result<Option<bool>> {
        match parent.child(name) {
            None => Ok(None),
            Some(child) => match child.text.trim() {
                "true" => Ok(Some(true)),
                "false" => Ok(Some(false)),
                other => {
                    Err(self
                        .error(child.line, format!("expected true or false in <{name}>, found \"{}\"", shorten(other))))
                }
            },
        }
    }

    /// A length that may be `auto`, `auto <cached value>` or a number.
    pub fn auto_length(&self, parent: &XmlElement, name: &str) -> Result<Option<AutoLength>> {
        let Some(child) = parent.child(name) else { return Ok(None) };
        let text = child.text.trim();
        if let Some(rest) = text.strip_prefix("auto") {
            let rest = rest.trim();
            let cached_m = if rest.is_empty() { None } else { Some(self.parse_number(rest, name, child.line)?) };
            Ok(Some(AutoLength::Auto { cached_m }))
        } else {
            Ok(Some(AutoLength::Value { length_m: self.parse_number(text, name, child.line)? }))
        }
    }

    /// A material element (`material`, `linematerial`, `filletmaterial`).
    pub fn material(&self, parent: &XmlElement, name: &str) -> Result<Option<OrkMaterial>> {
        let Some(child) = parent.child(name) else { return Ok(None) };
        let kind = match child.attribute("type") {
            Some("bulk") => MaterialKind::Bulk,
            Some("surface") => MaterialKind::Surface,
            Some("line") => MaterialKind::Line,
            other => {
                return Err(self.error(
                    child.line,
                    format!(
                        "expected material type bulk, surface or line in <{name}>, found {}",
                        other.unwrap_or("none")
                    ),
                ))
            }
        };
        let density = self
            .number_attribute(child, "density")?
            .ok_or_else(|| self.error(child.line, format!("expected a density attribute on <{name}>, found none")))?;
        Ok(Some(OrkMaterial { kind, name: child.text.clone(), density }))
    }

    /// The axial placement: `<axialoffset method=…>` (1.8+), else the legacy `<position type=…>`,
    /// else "after the previous sibling".
    pub fn axial(&self, element: &XmlElement) -> Result<AxialPlacement> {
        let (child, attribute) = match (element.child("axialoffset"), element.child("position")) {
            (Some(child), _) => (child, "method"),
            (None, Some(child)) => (child, "type"),
            (None, None) => return Ok(AxialPlacement { method: AxialMethod::After, offset_m: 0.0 }),
        };
        let method = match child.attribute(attribute).unwrap_or("after") {
            "top" => AxialMethod::Top,
            "middle" => AxialMethod::Middle,
            "bottom" => AxialMethod::Bottom,
            "absolute" => AxialMethod::Absolute,
            "after" => AxialMethod::After,
            other => {
                return Err(self.error(
                    child.line,
                    format!(
                        "expected a position method top, middle, bottom, absolute or after, found \"{}\"",
                        shorten(other)
                    ),
                ))
            }
        };
        let offset_m =
            if child.text.is_empty() { 0.0 } else { self.parse_number(&child.text, &child.name, child.line)? };
        Ok(AxialPlacement { method, offset_m })
    }
}

/// Cuts long text for a message.
pub(crate) fn shorten(text: &str) -> String {
    let mut out: String = text.chars().take(40).collect();
    if text.chars().count() > 40 {
        out.push('…');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::xml_tree::parse_xml;
    use super::*;

    fn context() -> ReadContext {
        ReadContext { file: "t.ork".into(), notes: Vec::new() }
    }

    #[test]
    fn reads_auto_lengths_in_every_spelling() {
        let element = parse_xml("<a><r1>auto</r1><r2>auto 0.0125</r2><r3>0.02</r3></a>", "t").unwrap();
        let context = context();
        assert_eq!(context.auto_length(&element, "r1").unwrap(), Some(AutoLength::Auto { cached_m: None }));
        assert_eq!(context.auto_length(&element, "r2").unwrap(), Some(AutoLength::Auto { cached_m: Some(0.0125) }));
        assert_eq!(context.auto_length(&element, "r3").unwrap(), Some(AutoLength::Value { length_m: 0.02 }));
        assert_eq!(context.auto_length(&element, "r4").unwrap(), None);
    }

    #[test]
    fn a_bad_number_names_the_element_and_line() {
        let element = parse_xml("<a>\n<length>long</length></a>", "t").unwrap();
        let error = context().number(&element, "length").unwrap_err().to_string();
        assert_eq!(error, "t.ork line 2: expected a number in <length>, found \"long\"");
    }

    #[test]
    fn legacy_position_is_read_when_axialoffset_is_absent() {
        let element = parse_xml("<a><position type=\"bottom\">-0.045</position></a>", "t").unwrap();
        let placement = context().axial(&element).unwrap();
        assert_eq!((placement.method, placement.offset_m), (AxialMethod::Bottom, -0.045));
    }
}
