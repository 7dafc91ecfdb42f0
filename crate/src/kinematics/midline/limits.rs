//! What a file may make the readers hold, so that no input (a huge file, an endless stream
//! such as `/dev/zero`, a zip bomb) can exhaust memory: wasm32 has a 4 GiB address space and
//! an allocation failure there is an abort (`unreachable`), not an error. Each limit is
//! checked before the memory it guards is allocated, and a file past it is refused with
//! [`Error::TooLarge`] naming the limit.
//!
//! - [`Limits::whole`]: bytes of a file that is read whole (WCON, geophase JSON, zip archives,
//!   HDF5, and text that is not UTF-8), and the total of a zip archive's inflated entries.
//!   Parsing such a file takes about as much memory again, so 512 MiB keeps the peak near
//!   1.5 GiB. Long CSV and DeepLabCut CSV are streamed and have no byte limit.
//! - [`Limits::record`]: bytes of one CSV record (a line), which the stream buffers whole;
//!   a DeepLabCut header of a thousand body parts is under 100 kB.
//! - [`Limits::cells`]: CSV cells of one file, each of which becomes part of an 8-byte number
//!   (2²⁶ cells: 16.7 M long-CSV points, about 0.5 GiB once read).
//! - [`Limits::points`]: midline points over all files of one analysis (2²⁴ = 16.8 M points,
//!   0.4 GiB of frames; a one-hour Tierpsy recording at 25 fps and 49 points is 4.4 M).
//! - [`Limits::samples`]: frames × N of the resampled midlines (2²⁶ numbers, 0.5 GiB per array).
//! - [`Limits::zip_ratio`]: inflated / compressed size of a zip entry. Deflate reaches about
//!   1000 : 1 on constant bytes; midline text compresses 3–10 : 1, so 250 : 1 is refused as a
//!   zip bomb once 1 MiB has been inflated.

use crate::error::Error;
use serde::Serialize;

/// The readers' limits (see the module doc for each one's reason).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Limits {
    /// Bytes of a file read whole.
    pub whole: usize,
    /// Bytes of one CSV record.
    pub record: usize,
    /// CSV cells of one file.
    pub cells: usize,
    /// Midline points of all files.
    pub points: usize,
    /// Frames × N of the resampled midlines.
    pub samples: usize,
    /// Largest inflated / compressed size of a zip entry.
    pub zip_ratio: u64,
}

/// The limits every reader uses.
pub const LIMITS: Limits = Limits {
    whole: 512 << 20,
    record: 16 << 20,
    cells: 1 << 26,
    points: 1 << 24,
    samples: 1 << 26,
    zip_ratio: 250,
};

impl Default for Limits {
    fn default() -> Self {
        LIMITS
    }
}

/// Inflated bytes of a zip entry before [`Limits::zip_ratio`] applies (small entries of a
/// few repeated bytes compress far better than any ratio, and cost nothing).
pub const ZIP_RATIO_FROM: u64 = 1 << 20;

/// `bytes` as people write sizes: `512 MiB`, `16 MiB`, `4 kiB`, or bytes below 1 kiB.
pub fn size(bytes: u64) -> String {
    const UNITS: [(u64, &str); 3] = [(1 << 30, "GiB"), (1 << 20, "MiB"), (1 << 10, "kiB")];
    match UNITS.iter().find(|(u, _)| bytes >= *u) {
        Some((u, name)) if bytes.is_multiple_of(*u) => format!("{} {name}", bytes / u),
        Some((u, name)) => format!("{:.1} {name}", bytes as f64 / *u as f64),
        None => format!("{bytes} bytes"),
    }
}

/// The refusal of `file` (at `line`, when it has one) for `what`.
pub fn too_large(file: &str, line: Option<usize>, what: String) -> Error {
    Error::TooLarge {
        file: file.to_string(),
        line,
        what,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_read_as_people_write_them() {
        assert_eq!(size(LIMITS.whole as u64), "512 MiB");
        assert_eq!(size(3 << 30), "3 GiB");
        assert_eq!(size((1 << 30) + (1 << 29)), "1.5 GiB");
        assert_eq!(size(4096), "4 kiB");
        assert_eq!(size(100), "100 bytes");
    }
}
