//! The `.ork` container: a ZIP archive, a gzip stream or plain XML, told apart by the first
//! bytes as OpenRocket's own loader does (OpenRocket reference §4.1), never by the file's extension.

use std::io::{Cursor, Read};

use hpr_api::{HprError, Result};
use serde::{Deserialize, Serialize};

/// A decompressed design may not be larger than this: the largest real file in the corpus holds
/// about 40 MB of XML, and a bound stops a crafted archive from filling memory.
const MAX_XML_BYTES: u64 = 512 * 1024 * 1024;

/// How the design's XML was stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Container {
    /// A ZIP archive whose first `*.ork` entry is the design (OpenRocket 13.04 and later).
    Zip,
    /// A gzip stream of the XML.
    Gzip,
    /// The XML as it is.
    PlainXml,
}

/// The design's XML text and what else the container held.
#[derive(Debug, Clone)]
pub(crate) struct Unpacked {
    pub container: Container,
    pub xml: String,
    /// The ZIP's other entries (decals, preview image), by name.
    pub attachments: Vec<String>,
}

fn read_limited(reader: impl Read, file: &str, what: &str) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    reader.take(MAX_XML_BYTES + 1).read_to_end(&mut bytes).map_err(|error| HprError::Parse {
        file: file.to_string(),
        line: 0,
        message: format!("expected a readable {what}, found {error}"),
    })?;
    if bytes.len() as u64 > MAX_XML_BYTES {
        return Err(HprError::Parse {
            file: file.to_string(),
            line: 0,
            message: format!("expected a design of at most {} MiB once unpacked, found more", MAX_XML_BYTES >> 20),
        });
    }
    Ok(bytes)
}

fn into_text(bytes: Vec<u8>, file: &str) -> Result<String> {
    // A byte-order mark is legal at the start of XML; quick-xml wants text without it.
    let bytes = match bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]) {
        Some(rest) => rest.to_vec(),
        None => bytes,
    };
    String::from_utf8(bytes).map_err(|error| HprError::Parse {
        file: file.to_string(),
        line: 0,
        message: format!("expected utf-8 xml text, found invalid bytes at offset {}", error.utf8_error().valid_up_to()),
    })
}

/// Unpacks the design's XML from the bytes of a `.ork` file.
pub(crate) fn unpack(bytes: &[u8], file: &str) -> Result<Unpacked> {
    if bytes.starts_with(b"PK") {
        let mut archive = zip::ZipArchive::new(Cursor::new(bytes)).map_err(|error| HprError::Parse {
            file: file.to_string(),
            line: 0,
            message: format!("expected a zip archive (the file starts with PK), found {error}"),
        })?;
        let names: Vec<String> = archive.file_names().map(str::to_string).collect();
        // OpenRocket takes the first entry that ends in .ork; the archive's order is the file's.
        let mut design_index = None;
        for index in 0..archive.len() {
            let entry = archive.by_index_raw(index).map_err(|error| HprError::Parse {
                file: file.to_string(),
                line: 0,
                message: format!("expected readable zip entries, found {error}"),
            })?;
            if entry.name().to_ascii_lowercase().ends_with(".ork") {
                design_index = Some((index, entry.name().to_string()));
                break;
            }
        }
        let Some((index, design_name)) = design_index else {
            let listed = if names.is_empty() { "no entries".to_string() } else { names.join(", ") };
            let hint = if names.iter().any(|name| name.to_ascii_lowercase().ends_with(".rkt")) {
                " (a RockSim design, which hpr does not read)"
            } else {
                ""
            };
            return Err(HprError::Parse {
                file: file.to_string(),
                line: 0,
                message: format!("expected a zip entry ending in .ork, found {listed}{hint}"),
            });
        };
        let entry = archive.by_index(index).map_err(|error| HprError::Parse {
            file: file.to_string(),
            line: 0,
            message: format!("expected to unpack zip entry {design_name}, found {error}"),
        })?;
        let xml = into_text(read_limited(entry, file, "zip entry")?, file)?;
        let attachments = names.into_iter().filter(|name| *name != design_name).collect();
        Ok(Unpacked { container: Container::Zip, xml, attachments })
    } else if bytes.starts_with(&[0x1f, 0x8b]) {
        let decoder = flate2::read::GzDecoder::new(bytes);
        let xml = into_text(read_limited(decoder, file, "gzip stream")?, file)?;
        Ok(Unpacked { container: Container::Gzip, xml, attachments: Vec::new() })
    } else {
        Ok(Unpacked { container: Container::PlainXml, xml: into_text(bytes.to_vec(), file)?, attachments: Vec::new() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    #[test]
    fn sniffs_each_container_from_its_bytes() {
        let xml = "<openrocket version=\"1.0\"/>";
        assert_eq!(unpack(xml.as_bytes(), "t").unwrap().container, Container::PlainXml);

        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
        gz.write_all(xml.as_bytes()).unwrap();
        let unpacked = unpack(&gz.finish().unwrap(), "t").unwrap();
        assert_eq!((unpacked.container, unpacked.xml.as_str()), (Container::Gzip, xml));

        let mut zip_bytes = Cursor::new(Vec::new());
        let mut writer = zip::ZipWriter::new(&mut zip_bytes);
        let options = zip::write::SimpleFileOptions::default();
        writer.start_file("decals/a.png", options).unwrap();
        writer.write_all(b"png").unwrap();
        writer.start_file("rocket.ORK", options).unwrap();
        writer.write_all(xml.as_bytes()).unwrap();
        writer.finish().unwrap();
        let unpacked = unpack(zip_bytes.get_ref(), "t").unwrap();
        assert_eq!(unpacked.container, Container::Zip);
        assert_eq!(unpacked.xml, xml);
        assert_eq!(unpacked.attachments, vec!["decals/a.png".to_string()]);
    }

    #[test]
    fn a_zip_without_a_design_says_what_it_holds() {
        let mut zip_bytes = Cursor::new(Vec::new());
        let mut writer = zip::ZipWriter::new(&mut zip_bytes);
        writer.start_file("design.rkt", zip::write::SimpleFileOptions::default()).unwrap();
        writer.finish().unwrap();
        let error = unpack(zip_bytes.get_ref(), "x.ork").unwrap_err().to_string();
        assert_eq!(
            error,
            "x.ork: expected a zip entry ending in .ork, found design.rkt (a RockSim design, which hpr does not read)"
        );
    }
}
