//! OpenRocket `.ork` design files.
//!
//! [`read_ork_file`] and [`read_ork_bytes`] read any `.ork` OpenRocket writes (ZIP, gzip or
//! plain XML; format versions 1.0 to 1.11) into an [`OrkDocument`]: hpr's own tree of the
//! design, its flight configurations and its stored simulations, with every value as the file
//! has it. The facts about the format are in the book's OpenRocket reference §4; the code is
//! hpr's own.
//!
//! ```
//! let xml = r#"<openrocket version="1.4"><rocket><name>r</name>
//!   <subcomponents><stage><name>s</name></stage></subcomponents></rocket></openrocket>"#;
//! let document = hpr_formats::ork::read_ork_bytes(xml.as_bytes(), "r.ork").unwrap();
//! assert_eq!(document.format_version.to_string(), "1.4");
//! assert_eq!(document.rocket.stages.len(), 1);
//! ```

mod column_names;
mod configuration;
mod container;
mod document;
mod fillets;
mod folder;
mod odd_geometry;
mod pod_mass;
mod read_components;
mod read_simulations;
mod recovery;
mod stages;
mod stored_motor;
mod stored_sum;
mod to_rocket;
mod values;
mod xml_tree;

use std::path::Path;

use hpr_api::Result;

pub use configuration::{all_motors_lit_at_launch, choose_configuration, configuration_label};
pub use container::Container;
pub use document::*;
pub use folder::ork_files_under;
pub use recovery::streamer_auto_cd;
pub use stored_motor::MISSING_MOTOR;
pub use to_rocket::{rocket_from_ork, OrkFlightDesign, OrkFlightOptions, OPENROCKET_PARACHUTE_CD};
use values::{shorten, ReadContext};
use xml_tree::XmlElement;

/// Reads a `.ork` file from disk.
pub fn read_ork_file(path: impl AsRef<Path>) -> Result<OrkDocument> {
    let path = path.as_ref();
    let bytes = crate::size_limit::read_file(path, crate::size_limit::InputKind::Design)?;
    let name =
        path.file_name().map(|name| name.to_string_lossy().into_owned()).unwrap_or_else(|| path.display().to_string());
    read_ork_bytes(&bytes, &name)
}

/// Reads a `.ork` design from its bytes; `file_name` names it in messages.
pub fn read_ork_bytes(bytes: &[u8], file_name: &str) -> Result<OrkDocument> {
    let unpacked = container::unpack(bytes, file_name)?;
    let root = xml_tree::parse_xml(&unpacked.xml, file_name)?;
    let mut context = ReadContext { file: file_name.to_string(), notes: Vec::new() };
    if root.name != "openrocket" {
        return Err(
            context.error(root.line, format!("expected an <openrocket> root element, found <{}>", shorten(&root.name)))
        );
    }
    let format_version = read_version(&mut context, &root)?;
    let rocket_element = root
        .child("rocket")
        .ok_or_else(|| context.error(root.line, "expected a <rocket> element inside <openrocket>, found none"))?;
    let rocket = read_rocket(&mut context, rocket_element)?;
    let simulations = read_simulations::read_simulations(&mut context, &root)?;
    for child in &root.children {
        if !matches!(child.name.as_str(), "rocket" | "simulations" | "datatypes" | "photostudio" | "docprefs") {
            context.note(format!("passed over <{}> at line {}", child.name, child.line));
        }
    }
    if root.child("datatypes").is_some() {
        context.note("the file's custom expressions (<datatypes>) are not computed by hpr");
    }
    Ok(OrkDocument {
        file_name: file_name.to_string(),
        container: unpacked.container,
        format_version,
        creator: root.attribute("creator").map(str::to_string),
        rocket,
        simulations,
        attachments: unpacked.attachments,
        notes: context.notes,
    })
}

fn read_version(context: &mut ReadContext, root: &XmlElement) -> Result<FormatVersion> {
    let text = root
        .attribute("version")
        .ok_or_else(|| context.error(root.line, "expected a version attribute on <openrocket>, found none"))?;
    let parsed =
        text.trim().split_once('.').and_then(|(major, minor)| Some((major.parse().ok()?, minor.parse().ok()?)));
    let Some((major, minor)) = parsed else {
        return Err(
            context.error(root.line, format!("expected a format version such as 1.10, found \"{}\"", shorten(text)))
        );
    };
    let version = FormatVersion { major, minor };
    if version < FormatVersion::OLDEST || major != 1 {
        return Err(context
            .error(root.line, format!("expected an OpenRocket format version from 1.0 to 1.11, found {version}")));
    }
    if version > FormatVersion::NEWEST {
        context.note(format!("format version {version} is newer than 1.11, the newest hpr knows; read as 1.11"));
    }
    Ok(version)
}

fn read_rocket(context: &mut ReadContext, element: &XmlElement) -> Result<OrkRocket> {
    let reference = match element.child_text("referencetype").unwrap_or("maximum") {
        "nosecone" => ReferenceType::NoseCone,
        "custom" => match context.number(element, "customreference")? {
            Some(length_m) => ReferenceType::Custom { length_m },
            None => {
                context.note("custom reference type without <customreference>: the largest diameter is used");
                ReferenceType::Maximum
            }
        },
        "maximum" => ReferenceType::Maximum,
        other => {
            context.note(format!("reference type \"{}\" unknown: the largest diameter is used", shorten(other)));
            ReferenceType::Maximum
        }
    };
    let mut configurations = Vec::new();
    for configuration in element.children_named("motorconfiguration") {
        let Some(id) = configuration.attribute("configid") else {
            context.note(format!(
                "a <motorconfiguration> at line {} has no configid and was passed over",
                configuration.line
            ));
            continue;
        };
        let mut stage_active = Vec::new();
        for stage in configuration.children_named("stage") {
            let number = context.number_attribute(stage, "number")?;
            let active = stage.attribute("active").map(|value| value.trim() == "true").unwrap_or(true);
            if let Some(number) = number.filter(|n| n.is_finite() && *n >= 0.0 && n.fract() == 0.0 && *n < 1e6) {
                // Checked whole, non-negative and small above.
                stage_active.push((number as u32, active));
            }
        }
        configurations.push(FlightConfiguration {
            id: id.to_string(),
            name: configuration.child_text("name").filter(|name| !name.is_empty()).map(str::to_string),
            is_default: configuration.attribute("default").map(|value| value.trim() == "true").unwrap_or(false),
            stage_active,
        });
    }
    let name = element.child_text("name").unwrap_or("").to_string();
    let path = if name.is_empty() { "rocket".to_string() } else { name.clone() };
    let stages = read_components::read_children(context, element, &path)?;
    for stage in &stages {
        if !matches!(stage.kind, ComponentKind::Stage) {
            context
                .note(format!("{path}: <{}> directly under the rocket, outside any stage", stage.kind.element_name()));
        }
    }
    Ok(OrkRocket {
        name,
        designer: element.child_text("designer").map(str::to_string),
        reference,
        configurations,
        stages,
    })
}
