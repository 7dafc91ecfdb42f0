//! Midline data as read from tracking files, before any processing.
//!
//! A [`Trial`] is one animal in one file: an ordered list of [`RawFrame`]s, each holding the
//! midline points **head first**, in the file's own length unit (after any unit conversion
//! the format defines). A missing point is `None`; the readers never drop a frame, so that
//! the facade can count what it skips. Array layout: `points[j]` is point `j` along the body.
//!
//! Readers take the file *text* and its name (for messages) so that they also run in wasm:
//! [`csv`] (long CSV, the CLI's reference input), [`wcon`] (Worm tracker
//! Commons), [`dlc`] (DeepLabCut) and [`json`] (the project's own format); [`prep`] fills
//! gaps, orders points head to tail and sets times. [`read_bytes`] takes the raw bytes
//! instead: [`sniff`] tells what they are (refusing empty, image and binary files by name),
//! [`archive`] opens zip archives, and a UTF-8 byte order mark is dropped for every format.
//! [`stream::Reader`] takes the bytes in chunks (long CSV and DeepLabCut CSV are parsed as
//! they arrive, by `records`); `read_bytes` is that reader fed one chunk. HDF5 files
//! (DeepLabCut, SLEAP, Tierpsy, NWB, WormPose) are told by their signature and read by
//! [`hdf5`], whatever `--format` says (it names text formats).

pub mod archive;
pub mod csv;
mod decimal;
pub mod dlc;
mod duplicate_keys;
pub mod hdf5;
pub mod json;
pub mod limits;
pub mod prep;
mod records;
pub mod sniff;
pub mod stream;
pub mod units;
pub mod wcon;

use crate::error::{Error, Result};

/// One time sample of one animal's midline.
#[derive(Debug, Clone, PartialEq)]
pub struct RawFrame {
    /// The frame number (or time, when the file has no frame column), used for ordering.
    pub frame: f64,
    /// Time in seconds, when the file gives it.
    pub t: Option<f64>,
    /// Where the frame starts in its file: 1-based line (CSV) or record index (JSON).
    pub line: usize,
    /// Midline points, head first; `None` = missing.
    pub points: Vec<Option<[f64; 2]>>,
}

/// All frames of one animal in one file.
#[derive(Debug, Clone, PartialEq)]
pub struct Trial {
    /// The file the trial came from.
    pub file: String,
    /// The trial's name (`trial`/`id` value, or the file name).
    pub name: String,
    /// Frames in time order.
    pub frames: Vec<RawFrame>,
}

/// Supported input formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Long CSV `frame,point,x,y[,trial]`.
    Csv,
    /// WCON (JSON).
    Wcon,
    /// DeepLabCut CSV.
    Dlc,
    /// `geophase-midlines/1` JSON.
    Json,
    /// Pose data in an HDF5 file, in the given layout.
    Hdf5(hdf5::Layout),
}

/// Column-name overrides and thresholds shared by the readers.
#[derive(Debug, Clone, Default)]
pub struct ReadOptions {
    /// Column holding the frame number (long CSV).
    pub frame_col: Option<String>,
    /// Column holding the point index (long CSV).
    pub point_col: Option<String>,
    /// Column holding x (long CSV).
    pub x_col: Option<String>,
    /// Column holding y (long CSV).
    pub y_col: Option<String>,
    /// DeepLabCut points with a lower likelihood are missing.
    pub min_likelihood: f64,
    /// Node (body part) names to keep, in this order ([`select_nodes`]); `None` keeps the file's.
    pub nodes: Option<Vec<String>>,
}

impl Format {
    /// The `--format` choices with their names, in the order listed to users; `auto` (`None`)
    /// detects the format from the content.
    pub const CHOICES: [(&'static str, Option<Format>); 5] = [
        ("auto", None),
        ("csv", Some(Format::Csv)),
        ("wcon", Some(Format::Wcon)),
        ("dlc", Some(Format::Dlc)),
        ("json", Some(Format::Json)),
    ];

    /// Parses a `--format` value (any case, blank = `auto`); `auto` gives `None`.
    pub fn parse(name: &str) -> std::result::Result<Option<Format>, String> {
        let name = name.trim().to_ascii_lowercase();
        let name = if name.is_empty() { "auto" } else { &name };
        Format::CHOICES
            .iter()
            .find(|c| c.0 == name)
            .map(|c| c.1)
            .ok_or_else(|| {
                let names = Format::CHOICES.map(|c| c.0);
                format!(
                    "unknown format `{name}` (expected {})",
                    crate::error::alternatives(&names)
                )
            })
    }

    /// Reads a `--format` value with [`Format::parse`] (for serde's `deserialize_with`).
    pub fn deserialize_choice<'de, D: serde::Deserializer<'de>>(
        d: D,
    ) -> std::result::Result<Option<Format>, D::Error> {
        let name = <String as serde::Deserialize>::deserialize(d)?;
        Format::parse(&name).map_err(serde::de::Error::custom)
    }

    /// Guesses the format from the content: JSON with `"format": "geophase-midlines/1"` is
    /// [`Format::Json`], other JSON is WCON, a first cell `scorer` is DeepLabCut, the rest
    /// long CSV.
    pub fn detect(_file: &str, text: &str) -> Format {
        let t = text.trim_start_matches('\u{feff}').trim_start();
        if t.starts_with('{') || t.starts_with('[') {
            if sniff::head_contains(t, json::FORMAT) {
                Format::Json
            } else {
                Format::Wcon
            }
        } else if t.get(..6).is_some_and(|s| s.eq_ignore_ascii_case("scorer")) {
            Format::Dlc
        } else {
            Format::Csv
        }
    }
}

impl Format {
    /// The format's name in messages and reports.
    pub fn name(self) -> &'static str {
        match self {
            Format::Csv => "long CSV",
            Format::Wcon => "WCON",
            Format::Dlc => "DeepLabCut CSV",
            Format::Json => "geophase JSON",
            Format::Hdf5(layout) => layout.name(),
        }
    }
}

/// Reads one file into trials, in the given format or the detected one.
pub fn read(
    file: &str,
    text: &str,
    format: Option<Format>,
    opts: &ReadOptions,
) -> Result<Vec<Trial>> {
    read_text(file, text, format, opts, &limits::LIMITS).map(|l| l.trials)
}

/// One file's trials and what the reader learnt about the file on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct Loaded {
    /// The trials, as [`read`] returns them.
    pub trials: Vec<Trial>,
    /// The format that was read.
    pub format: Format,
    /// Length unit of the coordinates, where the file says it (`mm` for WCON after
    /// conversion, `px` for DeepLabCut, the JSON `units`, a CSV x column suffix such as `x_px`).
    pub units: Option<String>,
    /// DeepLabCut points set missing for a likelihood below `min_likelihood`.
    pub dropped_low_likelihood: usize,
    /// Frame rate (Hz), where the file states it.
    pub fps: Option<f64>,
    /// Node (body part) names of the points, in their order, where the file names them.
    pub nodes: Option<Vec<String>>,
}

impl Loaded {
    /// What the text readers give: trials and their unit; no point dropped for a low
    /// likelihood, no frame rate and no node names (the DeepLabCut reader adds its own).
    pub(super) fn text(trials: Vec<Trial>, format: Format, units: Option<String>) -> Loaded {
        Loaded {
            trials,
            format,
            units,
            dropped_low_likelihood: 0,
            fps: None,
            nodes: None,
        }
    }
}

/// Reads `text` as `format` (detected when `None`), CSV under `limits`.
fn read_text(
    file: &str,
    text: &str,
    format: Option<Format>,
    opts: &ReadOptions,
    limits: &limits::Limits,
) -> Result<Loaded> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let format = format.unwrap_or_else(|| Format::detect(file, text));
    let (trials, units) = match format {
        Format::Csv => csv::read_limited(file, text, opts, limits)?,
        Format::Wcon => (wcon::read(file, text)?, Some("mm".to_string())),
        Format::Dlc => return dlc::read_limited(file, text, opts.min_likelihood, limits),
        Format::Json => json::read_with_units(file, text)?,
        Format::Hdf5(_) => {
            return Err(Error::NotMidline {
                file: file.to_string(),
                what: "text, not an HDF5 file".into(),
            })
        }
    };
    Ok(Loaded::text(trials, format, units))
}

/// Reads one file from its raw bytes: refuses what is not midline text with a message that
/// says what it is, opens zip archives (one [`Loaded`] per entry), drops a UTF-8 byte order
/// mark, then reads the text as [`read`] does.
/// This is [`stream::Reader`] fed one chunk.
pub fn read_bytes(
    file: &str,
    bytes: &[u8],
    format: Option<Format>,
    opts: &ReadOptions,
) -> Result<Vec<Loaded>> {
    let mut reader = stream::Reader::new(file, format, opts);
    reader.push(bytes);
    reader.finish()
}

/// [`read_bytes`] on bytes that are all there: the path of [`stream::Reader`] for what it
/// does not parse as it arrives, and for zip entries (`open_zip` false: no nested archive).
pub(super) fn read_whole(
    file: &str,
    bytes: &[u8],
    format: Option<Format>,
    opts: &ReadOptions,
    limits: &limits::Limits,
    open_zip: bool,
) -> Result<Vec<Loaded>> {
    let not = |what: &str| Error::NotMidline {
        file: file.to_string(),
        what: what.to_string(),
    };
    match sniff::kind(bytes) {
        sniff::Kind::Empty => Err(not("empty")),
        sniff::Kind::Foreign(what) => Err(not(what)),
        sniff::Kind::Hdf5 => read_hdf5(file, bytes.to_vec(), opts).map(|l| vec![l]),
        sniff::Kind::Zip if !open_zip => Err(not("a zip archive inside a zip archive")),
        sniff::Kind::Zip => {
            let mut out = Vec::new();
            archive::each_entry(file, bytes, limits, |name, data| {
                out.extend(read_whole(&name, &data, format, opts, limits, false)?);
                Ok(())
            })?;
            Ok(out)
        }
        sniff::Kind::Text => {
            let text = std::str::from_utf8(bytes).map_err(|e| {
                let (line, byte) = sniff::utf8_error(bytes, e);
                Error::Parse {
                    file: file.to_string(),
                    line: Some(line),
                    message: format!("not UTF-8 text (byte 0x{byte:02X}); save the file as UTF-8"),
                }
            })?;
            Ok(vec![read_text(file, text, format, opts, limits)?])
        }
    }
}

/// Reads an HDF5 file from its bytes (taken, so that they are held once).
pub(super) fn read_hdf5(file: &str, bytes: Vec<u8>, opts: &ReadOptions) -> Result<Loaded> {
    let (layout, pose) = hdf5::read(file, bytes, opts)?;
    Ok(Loaded {
        trials: pose.trials,
        format: Format::Hdf5(layout),
        units: pose.units,
        dropped_low_likelihood: pose.dropped_low_likelihood,
        fps: pose.fps,
        nodes: pose.nodes,
    })
}

/// Keeps the nodes `wanted` of every frame, in that order (the midline through named body
/// parts); refuses a name the file does not have, and a file that names no nodes.
pub fn select_nodes(loaded: &mut Loaded, wanted: &[String]) -> Result<()> {
    let file = loaded
        .trials
        .first()
        .map_or(String::new(), |t| t.file.clone());
    let Some(have) = &loaded.nodes else {
        return Err(Error::param(
            "nodes",
            format!(
                "{file} ({}) does not name its points; --nodes needs a file with node names",
                loaded.format.name()
            ),
        ));
    };
    let idx = wanted
        .iter()
        .map(|w| {
            have.iter().position(|h| h == w).ok_or_else(|| {
                Error::param(
                    "nodes",
                    format!(
                        "{file} has no node `{}` (its nodes: {})",
                        sniff::snippet(w),
                        have.join(", ")
                    ),
                )
            })
        })
        .collect::<Result<Vec<_>>>()?;
    for t in &mut loaded.trials {
        for f in t.frames.iter_mut().filter(|f| !f.points.is_empty()) {
            f.points = idx
                .iter()
                .map(|&i| f.points.get(i).copied().flatten())
                .collect();
        }
    }
    loaded.nodes = Some(wanted.to_vec());
    Ok(())
}

/// Checks a whole trial list for the structural errors no later stage can recover from: fewer than 4
/// points per frame, and point counts that differ between frames of one file. Frames
/// without any point (a `null` frame) are missing, not malformed.
pub fn check_point_counts(trials: &[Trial]) -> Result<()> {
    let mut expected: Option<(usize, &str)> = None;
    for trial in trials {
        for f in trial.frames.iter().filter(|f| !f.points.is_empty()) {
            let n = f.points.len();
            if n < 4 {
                return Err(Error::Data {
                    file: trial.file.clone(),
                    message: format!(
                        "frame {} (line/record {}): {n} points per frame, at least 4 are needed",
                        f.frame, f.line
                    ),
                });
            }
            match expected {
                Some((e, file)) if e != n && file == trial.file => {
                    return Err(Error::Data {
                        file: trial.file.clone(),
                        message: format!(
                            "frame {} (line/record {}) has {n} points, earlier frames have {e}: inconsistent point counts",
                            f.frame, f.line
                        ),
                    })
                }
                Some((_, file)) if file == trial.file => {}
                _ => expected = Some((n, &trial.file)),
            }
        }
    }
    Ok(())
}

/// Largest accepted coordinate magnitude, in file units. Resampling squares coordinate
/// differences and the PCA sums squares of κλ_s over up to 10⁹ values: with |x| ≤ 1e100 the
/// squares stay below 1e200 and their sums far from f64's 1.8e308, so a larger value can only
/// be a corrupt cell (or a unit mistake), refused by name instead of overflowing later.
pub const MAX_COORDINATE: f64 = 1e100;

/// Checks a coordinate read from a file; the message names the field and says why.
pub(crate) fn coordinate(field: &str, v: f64) -> std::result::Result<f64, String> {
    coordinate_value(v).map_err(|why| format!("field `{field}`: {why}"))
}

/// [`coordinate`] without the field: why `v` is refused, for readers that name the place
/// their own way.
pub(crate) fn coordinate_value(v: f64) -> std::result::Result<f64, String> {
    if !v.is_finite() {
        Err("infinite value".to_string())
    } else if v.abs() > MAX_COORDINATE {
        Err(format!(
            "{v:e} is beyond ±{MAX_COORDINATE:e} (a corrupt value or a unit mistake)"
        ))
    } else {
        Ok(v)
    }
}

/// True for the cells the contract treats as missing: empty, `NaN`, `NA`, `null`.
pub(crate) fn is_missing(cell: &str) -> bool {
    let c = cell.trim();
    c.is_empty()
        || c.eq_ignore_ascii_case("nan")
        || c.eq_ignore_ascii_case("na")
        || c.eq_ignore_ascii_case("null")
}
