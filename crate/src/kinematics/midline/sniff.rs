//! What a file is, from its bytes (never from its name): empty, an image, an archive,
//! other binary data, or text in one of the midline formats.
//!
//! Magic numbers: PNG `89 50 4E 47 0D 0A 1A 0A`, JPEG `FF D8 FF`, GIF `GIF87a`/`GIF89a`,
//! PDF `%PDF-`, HDF5 `89 48 44 46 0D 0A 1A 0A` (read by [`super::hdf5`]), gzip `1F 8B`,
//! zip `PK 03 04` (or `PK 05 06`, an empty archive). UTF-16 and UTF-32 text is named as such,
//! by its byte order mark or its pattern of NULs (`wide_text`). Other bytes are binary when
//! the first [`PROBE`] bytes hold a NUL or the whole is not UTF-8. Text (after an optional UTF-8 byte
//! order mark) is classified by [`super::Format::detect`].

/// Bytes looked at for NUL bytes and for the JSON `format` key.
pub const PROBE: usize = 8192;

/// The kind of a file's content.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// No bytes, or only white space.
    Empty,
    /// A zip archive (`.wcon.zip`).
    Zip,
    /// An HDF5 file (pose data of DeepLabCut, SLEAP, Tierpsy, NWB or WormPose).
    Hdf5,
    /// A format that is recognised but holds no midline text; the string says what it is.
    Foreign(&'static str),
    /// Text (UTF-8, byte order mark removed).
    Text,
}

const MAGIC: [(&[u8], &str); 6] = [
    (b"\x89PNG\r\n\x1a\n", "a PNG image"),
    (b"\xff\xd8\xff", "a JPEG image"),
    (b"GIF87a", "a GIF image"),
    (b"GIF89a", "a GIF image"),
    (b"%PDF-", "a PDF document"),
    (b"\x1f\x8b", "gzip-compressed data (decompress it first)"),
];

/// The UTF-8 byte order mark.
pub const BOM: &[u8] = b"\xef\xbb\xbf";

/// `bytes` without a leading UTF-8 byte order mark.
pub fn strip_bom(bytes: &[u8]) -> &[u8] {
    bytes.strip_prefix(BOM).unwrap_or(bytes)
}

/// Classifies `bytes` by their first bytes (and, for text, by being UTF-8 without NULs).
pub fn kind(bytes: &[u8]) -> Kind {
    if let Some((_, what)) = MAGIC.iter().find(|(m, _)| bytes.starts_with(m)) {
        return Kind::Foreign(what);
    }
    if bytes.starts_with(super::hdf5::file::SIGNATURE) {
        return Kind::Hdf5;
    }
    if bytes.starts_with(b"PK\x03\x04") || bytes.starts_with(b"PK\x05\x06") {
        return Kind::Zip;
    }
    if let Some(what) = wide_text(bytes) {
        return Kind::Foreign(what);
    }
    let body = strip_bom(bytes);
    if body.iter().all(u8::is_ascii_whitespace) {
        return Kind::Empty;
    }
    if body[..body.len().min(PROBE)].contains(&0) {
        return Kind::Foreign("binary data");
    }
    Kind::Text
}

/// Byte order marks of the wide Unicode encodings, UTF-32 first (its little-endian mark
/// begins with UTF-16's).
const WIDE_BOMS: [(&[u8], &str); 4] = [
    (b"\xff\xfe\x00\x00", UTF32LE),
    (b"\x00\x00\xfe\xff", UTF32BE),
    (b"\xff\xfe", UTF16LE),
    (b"\xfe\xff", UTF16BE),
];
const UTF32LE: &str = "UTF-32 (little-endian) text (save it as UTF-8)";
const UTF32BE: &str = "UTF-32 (big-endian) text (save it as UTF-8)";
const UTF16LE: &str = "UTF-16 (little-endian) text (save it as UTF-8)";
const UTF16BE: &str = "UTF-16 (big-endian) text (save it as UTF-8)";

/// Share of ASCII characters from which NUL-padded bytes are text in a wide encoding: midline
/// files (CSV, JSON) are ASCII but for names, and binary data is rarely this regular.
const WIDE_ASCII: f64 = 0.9;

/// The wide Unicode encoding `bytes` are in, by their byte order mark or, without one, by the
/// pattern of NULs in the first [`PROBE`] bytes: they decode in that encoding to characters
/// that are all printable or white space and at least [`WIDE_ASCII`] ASCII.
fn wide_text(bytes: &[u8]) -> Option<&'static str> {
    if let Some((_, what)) = WIDE_BOMS.iter().find(|(m, _)| bytes.starts_with(m)) {
        return Some(what);
    }
    let head = &bytes[..bytes.len().min(PROBE)];
    if !head.contains(&0) {
        return None;
    }
    let units = |width: usize, big: bool| -> Vec<u32> {
        head.chunks_exact(width)
            .map(|c| {
                let fold = |acc: u32, b: &u8| (acc << 8) | u32::from(*b);
                if big {
                    c.iter().fold(0, fold)
                } else {
                    c.iter().rev().fold(0, fold)
                }
            })
            .collect()
    };
    let textual = |chars: Vec<Option<char>>| {
        let n = chars.len();
        let ascii = chars
            .iter()
            .filter(|c| c.is_some_and(|c| c.is_ascii()))
            .count();
        n > 0
            && chars
                .iter()
                .all(|c| c.is_some_and(|c| !c.is_control() || c.is_ascii_whitespace()))
            && ascii as f64 >= WIDE_ASCII * n as f64
    };
    for (big, what32, what16) in [(false, UTF32LE, UTF16LE), (true, UTF32BE, UTF16BE)] {
        let wide = units(4, big).into_iter().map(char::from_u32).collect();
        if head.len().is_multiple_of(4) && textual(wide) {
            return Some(what32);
        }
        let mut u16s: Vec<u16> = units(2, big).into_iter().map(|u| u as u16).collect();
        // A probe cut through a surrogate pair leaves half a character at its end.
        if head.len() < bytes.len() && u16s.last().is_some_and(|u| (0xd800..0xdc00).contains(u)) {
            u16s.pop();
        }
        let narrow = char::decode_utf16(u16s).map(|c| c.ok()).collect();
        if head.len().is_multiple_of(2) && textual(narrow) {
            return Some(what16);
        }
    }
    None
}

/// Where the first invalid UTF-8 byte sits: (1-based line, the byte).
pub fn utf8_error(bytes: &[u8], e: std::str::Utf8Error) -> (usize, u8) {
    let at = e.valid_up_to();
    let line = 1 + bytes[..at].iter().filter(|&&b| b == b'\n').count();
    (line, bytes.get(at).copied().unwrap_or(0))
}

/// A short, printable excerpt of user data for messages: control characters (NUL, ESC, ...)
/// escaped as `\u{..}`, at most 40 characters.
pub fn snippet(s: &str) -> String {
    const MAX: usize = 40;
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i == MAX {
            out.push('…');
            break;
        }
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// True if the first [`PROBE`] bytes of `text` contain `needle` (searched in bytes, so
/// that no multi-byte character is ever cut).
pub fn head_contains(text: &str, needle: &str) -> bool {
    let head = &text.as_bytes()[..text.len().min(PROBE)];
    head.windows(needle.len()).any(|w| w == needle.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    const CSV: &str = "frame,point,x,y\n0,0,1.5,2\n0,1,µ,3\n";

    fn utf16(text: &str, big: bool) -> Vec<u8> {
        text.encode_utf16()
            .flat_map(|u| {
                if big {
                    u.to_be_bytes()
                } else {
                    u.to_le_bytes()
                }
            })
            .collect()
    }

    fn utf32(text: &str, big: bool) -> Vec<u8> {
        text.chars()
            .flat_map(|c| {
                let u = c as u32;
                if big {
                    u.to_be_bytes()
                } else {
                    u.to_le_bytes()
                }
            })
            .collect()
    }

    #[test]
    fn wide_text_is_named_with_or_without_a_byte_order_mark() {
        for (bytes, what) in [
            (utf16(CSV, false), UTF16LE),
            (utf16(CSV, true), UTF16BE),
            (utf32(CSV, false), UTF32LE),
            (utf32(CSV, true), UTF32BE),
            (utf16(&format!("\u{feff}{CSV}"), false), UTF16LE),
            (utf16(&format!("\u{feff}{CSV}"), true), UTF16BE),
            (utf32(&format!("\u{feff}{CSV}"), false), UTF32LE),
            (utf32(&format!("\u{feff}{CSV}"), true), UTF32BE),
        ] {
            assert_eq!(kind(&bytes), Kind::Foreign(what), "{bytes:?}");
        }
    }

    #[test]
    fn a_probe_cut_through_a_surrogate_pair_is_still_utf16() {
        // 𝑥 (U+1D465) is a surrogate pair; placed so that the probe ends between its halves.
        let mut text = "x".repeat(PROBE / 2 - 1);
        text.push_str("𝑥,1\n");
        assert_eq!(kind(&utf16(&text, false)), Kind::Foreign(UTF16LE));
    }

    #[test]
    fn binary_data_with_nuls_is_not_mistaken_for_wide_text() {
        for bytes in [
            vec![1, 0, 2, 0, 0xff],
            vec![0x66, 0x72, 0, 1, 2, 3, 0xff, 0],
            b"frame,point,x,y\n0,0,1\0,2\n".to_vec(),
            vec![0; 64],
            (0..=255u8).cycle().take(4096).collect(),
        ] {
            assert_eq!(kind(&bytes), Kind::Foreign("binary data"), "{bytes:?}");
        }
        assert_eq!(kind(CSV.as_bytes()), Kind::Text);
    }
}
