//! How large an input hpr reads: every file is read through [`read_file`] with the limit of its
//! kind, so a path to `/dev/zero`, a link to a disk image or a crafted archive entry is refused
//! with the limit in the message once the limit is passed, never read to its end.
//!
//! The limits are far above any real file: the largest design in the `.ork` corpus hpr is
//! checked against is 2.2 MB, the largest published thrust curve 0.4 MB, the largest drag table
//! a few kB; a motor file's limit leaves room for a curve of a million points (about 20 MB).

use std::io::Read;
use std::path::Path;

use hpr_api::{HprError, Result};

/// One MiB, bytes.
const MIB: u64 = 1024 * 1024;

/// The kinds of input, each with its limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputKind {
    /// A design file (`.ork`, `.hpr`, `.hprz`, rocket JSON), as stored.
    Design,
    /// A motor file (`.eng`, `.rse`).
    Motor,
    /// A drag table (CSV).
    DragTable,
    /// The entries of an `.hprz` archive, unpacked, all together.
    ArchiveEntries,
    /// A site file (`hpr sim --site`: the site, rail and models, JSON or TOML).
    Site,
}

impl InputKind {
    /// The largest input of this kind hpr reads, bytes.
    pub const fn limit_bytes(self) -> u64 {
        match self {
            Self::Design => 64 * MIB,
            Self::Motor => 64 * MIB,
            Self::DragTable => 16 * MIB,
            Self::ArchiveEntries => 64 * MIB,
            Self::Site => MIB,
        }
    }

    /// What the input is, for a message.
    pub const fn noun(self) -> &'static str {
        match self {
            Self::Design => "a design file",
            Self::Motor => "a motor file",
            Self::DragTable => "a drag table",
            Self::ArchiveEntries => "an archive's entries unpacked together",
            Self::Site => "a site file",
        }
    }

    /// The refusal of an input larger than the limit, `name` naming it.
    pub fn too_large(self, name: &str) -> HprError {
        HprError::invalid(format!(
            "{name}: expected {} of at most {} MiB, found more",
            self.noun(),
            self.limit_bytes() / MIB
        ))
    }
}

/// Reads all of `reader`, or refuses it past `kind`'s limit having read one byte more; `name`
/// names it in messages.
pub fn read_limited(reader: impl Read, kind: InputKind, name: &str) -> Result<Vec<u8>> {
    read_within(reader, kind.limit_bytes(), kind, name)
}

/// [`read_limited`] with `limit` bytes left of `kind`'s (what earlier parts of the same input
/// took is spent).
pub fn read_within(reader: impl Read, limit: u64, kind: InputKind, name: &str) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    reader
        .take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|error| HprError::Io { path: name.to_string(), message: error.to_string() })?;
    if bytes.len() as u64 > limit {
        return Err(kind.too_large(name));
    }
    Ok(bytes)
}

/// Reads the file at `path`, refusing it past `kind`'s limit (a regular file by its length,
/// before any byte is read; a device or pipe once the limit is read).
pub fn read_file(path: impl AsRef<Path>, kind: InputKind) -> Result<Vec<u8>> {
    let path = path.as_ref();
    let file = std::fs::File::open(path).map_err(|error| HprError::io(path, &error))?;
    let name = path.display().to_string();
    if let Ok(metadata) = file.metadata() {
        if metadata.is_file() && metadata.len() > kind.limit_bytes() {
            return Err(kind.too_large(&name));
        }
    }
    read_limited(file, kind, &name)
}

/// [`read_file`] as text: UTF-8, or an error naming the file.
pub fn read_text_file(path: impl AsRef<Path>, kind: InputKind) -> Result<String> {
    let path = path.as_ref();
    let bytes = read_file(path, kind)?;
    String::from_utf8(bytes).map_err(|error| HprError::Io {
        path: path.display().to_string(),
        message: format!("expected utf-8 text, found invalid bytes at offset {}", error.utf8_error().valid_up_to()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_endless_input_is_refused_at_its_limit_with_the_limit_named() {
        let endless = std::io::repeat(0);
        let error = read_limited(endless, InputKind::DragTable, "zeros.csv").unwrap_err();
        assert_eq!(error.to_string(), "zeros.csv: expected a drag table of at most 16 MiB, found more");
    }

    #[test]
    fn an_input_at_its_limit_is_read_whole() {
        let limit = InputKind::DragTable.limit_bytes();
        let bytes = read_limited(std::io::repeat(b'x').take(limit), InputKind::DragTable, "full.csv").unwrap();
        assert_eq!(bytes.len() as u64, limit);
    }
}
