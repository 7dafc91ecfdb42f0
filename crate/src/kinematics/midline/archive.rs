//! Zip archives of midline files (`.wcon.zip`, which the WCON specification recommends:
//! WCON_format.md, "Compression"), read with the pure-Rust `zip` crate (deflate through
//! miniz_oxide), so that the same code runs in wasm.
//!
//! Every regular entry is one midline file, named `archive:entry` in messages, except that an
//! archive of a single entry keeps the archive's own name (the file the user gave). Folders and
//! macOS resource forks (`__MACOSX/`) are skipped. Entries are capped at [`MAX_ENTRY`] bytes
//! uncompressed, checked while inflating (a header can lie), so that a zip bomb is refused.

use crate::error::{Error, Result};
use std::io::Read;

/// Largest uncompressed entry: 1 GiB, a quarter of wasm32's 4 GiB address space.
pub const MAX_ENTRY: u64 = 1 << 30;

fn bad(file: &str, message: String) -> Error {
    Error::Parse {
        file: file.to_string(),
        line: None,
        message,
    }
}

/// The entries of a zip archive as `(name for messages, uncompressed bytes)`.
pub fn entries(file: &str, bytes: &[u8]) -> Result<Vec<(String, Vec<u8>)>> {
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes))
        .map_err(|e| bad(file, format!("a zip archive that cannot be read: {e}")))?;
    let mut out = Vec::new();
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(|e| bad(file, format!("zip entry {}: {e}", i + 1)))?;
        let name = super::sniff::snippet(entry.name());
        if entry.is_dir() || name.starts_with("__MACOSX/") {
            continue;
        }
        // The declared size only sizes the first allocation, up to 16 MiB: it may lie.
        let mut data = Vec::with_capacity(entry.size().min(1 << 24) as usize);
        (&mut entry)
            .take(MAX_ENTRY + 1)
            .read_to_end(&mut data)
            .map_err(|e| bad(file, format!("zip entry `{name}`: {e}")))?;
        if data.len() as u64 > MAX_ENTRY {
            return Err(bad(
                file,
                format!("zip entry `{name}` is larger than {MAX_ENTRY} bytes uncompressed"),
            ));
        }
        out.push((name, data));
    }
    match out.len() {
        0 => Err(Error::Data {
            file: file.to_string(),
            message: "the zip archive holds no file".into(),
        }),
        1 => Ok(out
            .into_iter()
            .map(|(_, d)| (file.to_string(), d))
            .collect()),
        _ => Ok(out
            .into_iter()
            .map(|(n, d)| (format!("{file}:{n}"), d))
            .collect()),
    }
}
