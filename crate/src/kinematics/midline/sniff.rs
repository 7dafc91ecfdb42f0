//! What a file is, from its bytes (never from its name): empty, an image, an archive,
//! other binary data, or text in one of the midline formats.
//!
//! Magic numbers: PNG `89 50 4E 47 0D 0A 1A 0A`, JPEG `FF D8 FF`, GIF `GIF87a`/`GIF89a`,
//! PDF `%PDF-`, HDF5 `89 48 44 46 0D 0A 1A 0A` (read by [`super::hdf5`]), gzip `1F 8B`,
//! zip `PK 03 04` (or `PK 05 06`, an empty archive). Other bytes are binary when the first
//! [`PROBE`] bytes hold a NUL or the whole is not UTF-8. Text (after an optional UTF-8 byte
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
    let body = strip_bom(bytes);
    if body.iter().all(u8::is_ascii_whitespace) {
        return Kind::Empty;
    }
    if body[..body.len().min(PROBE)].contains(&0) {
        return Kind::Foreign("binary data");
    }
    Kind::Text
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
