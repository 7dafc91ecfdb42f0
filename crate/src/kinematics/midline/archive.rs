//! Zip archives of midline files (`.wcon.zip`, which the WCON specification recommends:
//! WCON_format.md, "Compression"), read with the pure-Rust `zip` crate (deflate through
//! miniz_oxide), so that the same code runs in wasm.
//!
//! Every regular entry is one midline file, named `archive:entry` in messages, except that an
//! archive of a single entry keeps the archive's own name (the file the user gave). Folders and
//! macOS resource forks (`__MACOSX/`) are skipped. Entries are inflated one at a time and handed
//! to the caller, each checked as it inflates (a header can lie), so that a zip bomb is refused
//! before it takes memory ([`super::limits`]): its first [`sniff::PROBE`] bytes must not be
//! binary, all entries together may inflate to at most [`Limits::whole`] bytes, and past
//! [`ZIP_RATIO_FROM`] bytes an entry may not declare or inflate to more than
//! [`Limits::zip_ratio`] times its compressed size, nor inflate past the size it declares.

use super::limits::{size, too_large, Limits, ZIP_RATIO_FROM};
use super::sniff::{self, Kind};
use crate::error::{Error, Result};
use std::io::Read;

/// Bytes inflated per read.
const STEP: usize = 1 << 16;

fn bad(file: &str, message: String) -> Error {
    Error::Parse {
        file: file.to_string(),
        line: None,
        message,
    }
}

/// Calls `each(name for messages, uncompressed bytes)` for every entry of a zip archive, in
/// order, inflating the next entry only after `each` returned.
pub fn each_entry(
    file: &str,
    bytes: &[u8],
    limits: &Limits,
    mut each: impl FnMut(String, Vec<u8>) -> Result<()>,
) -> Result<()> {
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes))
        .map_err(|e| bad(file, format!("a zip archive that cannot be read: {e}")))?;
    let mut regular = Vec::new();
    for i in 0..zip.len() {
        let entry = zip
            .by_index_raw(i)
            .map_err(|e| bad(file, format!("zip entry {}: {e}", i + 1)))?;
        let name = sniff::snippet(entry.name());
        if !entry.is_dir() && !name.starts_with("__MACOSX/") {
            regular.push((i, name));
        }
    }
    if regular.is_empty() {
        return Err(Error::Data {
            file: file.to_string(),
            message: "the zip archive holds no file".into(),
        });
    }
    let single = regular.len() == 1;
    let mut inflated = 0u64;
    for (i, name) in regular {
        let shown = if single {
            file.to_string()
        } else {
            format!("{file}:{name}")
        };
        let mut entry = zip
            .by_index(i)
            .map_err(|e| bad(file, format!("zip entry {}: {e}", i + 1)))?;
        let compressed = entry.compressed_size().max(1);
        let declared = entry.size();
        let bomb = |what: String| {
            too_large(
                file,
                None,
                format!("zip entry `{name}` {what} (a zip bomb?)"),
            )
        };
        if declared > ZIP_RATIO_FROM && declared > limits.zip_ratio * compressed {
            return Err(bomb(format!(
                "would inflate to {}, more than {} times its compressed size",
                size(declared),
                limits.zip_ratio
            )));
        }
        // The declared size only sizes the first allocation, up to 16 MiB: it may lie.
        let mut data = Vec::with_capacity(entry.size().min(1 << 24) as usize);
        let mut step = vec![0u8; STEP];
        loop {
            let n = entry
                .read(&mut step)
                .map_err(|e| bad(file, format!("zip entry `{name}`: {e}")))?;
            if n == 0 {
                break;
            }
            inflated += n as u64;
            if inflated > limits.whole as u64 {
                let what = format!(
                    "zip entry `{name}` inflates past {}, the most an archive may hold uncompressed",
                    size(limits.whole as u64)
                );
                return Err(too_large(file, None, what));
            }
            let had = data.len();
            data.extend_from_slice(&step[..n]);
            let len = data.len() as u64;
            if len > declared {
                return Err(bomb(format!(
                    "inflates past the {} its header declares",
                    size(declared)
                )));
            }
            if len > ZIP_RATIO_FROM && len > limits.zip_ratio * compressed {
                return Err(bomb(format!(
                    "inflates to more than {} times its compressed size",
                    limits.zip_ratio
                )));
            }
            // Binary entries are named from their first bytes, before the rest is inflated.
            if had < sniff::PROBE && data.len() >= sniff::PROBE {
                if let Kind::Foreign(what) = sniff::kind(&data) {
                    return Err(Error::NotMidline {
                        file: shown,
                        what: what.to_string(),
                    });
                }
            }
        }
        each(shown, data)?;
    }
    Ok(())
}
