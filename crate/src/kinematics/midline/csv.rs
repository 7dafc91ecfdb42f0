//! Long CSV reader: one row per (frame, point), the simplest format a tracker can write and
//! the CLI's reference input.
//!
//! The header names the columns: `frame` (or `t`/`time` when there is no `frame`), `point`,
//! the first columns whose names start with `x` and with `y` (else the first other columns
//! whose names contain them), and an optional `trial`/`id`
//! column that splits trials. A `t`/`time` column next to `frame` gives the time in seconds.
//! Names match case-insensitively and can be overridden. Empty cells, `NaN`, `NA` and `null`
//! are missing values; `Inf` is an error. Points are ordered by their numeric `point` value,
//! which must run head to tail; frames by their numeric frame value.

use super::decimal;
use super::records::{Record, Records, Rows};
use super::sniff::snippet;
use super::{coordinate, is_missing, RawFrame, ReadOptions, Trial};
use crate::error::{Error, Result};
use std::collections::HashMap;

#[derive(Clone, Copy)]
struct Columns {
    frame: usize,
    time: Option<usize>,
    point: usize,
    x: usize,
    y: usize,
    trial: Option<usize>,
}

fn no_rows(file: &str) -> Error {
    Error::Data {
        file: file.to_string(),
        message: "no data rows".to_string(),
    }
}

fn parse_err(file: &str, line: usize, message: String) -> Error {
    Error::Parse {
        file: file.to_string(),
        line: Some(line),
        message,
    }
}

fn find_columns(file: &str, header: &[String], opts: &ReadOptions) -> Result<Columns> {
    let lower: Vec<String> = header
        .iter()
        .map(|h| h.trim().to_ascii_lowercase())
        .collect();
    // A repeated name would make "the column named x" depend on which copy is read.
    for (j, h) in lower.iter().enumerate().filter(|(_, h)| !h.is_empty()) {
        if let Some(i) = lower[..j].iter().position(|g| g == h) {
            let name = header[j].trim();
            return Err(parse_err(
                file,
                1,
                format!(
                    "columns {} and {} of the header are both named `{name}`; rename one",
                    i + 1,
                    j + 1
                ),
            ));
        }
    }
    let named = |name: &str| lower.iter().position(|h| h == name);
    let pick = |over: &Option<String>, what: &str, auto: Option<usize>| -> Result<usize> {
        match over {
            Some(name) => named(&name.trim().to_ascii_lowercase()).ok_or_else(|| {
                parse_err(
                    file,
                    1,
                    format!("column `{name}` (given for {what}) is not in the header"),
                )
            }),
            None => {
                auto.ok_or_else(|| parse_err(file, 1, format!("no {what} column in the header")))
            }
        }
    };
    let time_auto = named("t").or_else(|| named("time"));
    let frame = pick(
        &opts.frame_col,
        "frame (`frame`, `t` or `time`)",
        named("frame").or(time_auto),
    )?;
    let point = pick(&opts.point_col, "point (`point`)", named("point"))?;
    // The contract's rule is "the first name starting with x/y"; files such as `mxmm,mymm`
    // (the lamprey data) fall back to the first other column whose name contains x/y.
    let taken = [
        named("frame"),
        time_auto,
        named("point"),
        named("trial"),
        named("id"),
    ];
    let starts = |c: char| {
        lower.iter().position(|h| h.starts_with(c)).or_else(|| {
            (0..lower.len()).find(|i| !taken.contains(&Some(*i)) && lower[*i].contains(c))
        })
    };
    let x = pick(&opts.x_col, "x (a name starting with `x`)", starts('x'))?;
    let y = pick(&opts.y_col, "y (a name starting with `y`)", starts('y'))?;
    let trial = named("trial").or_else(|| named("id"));
    let time = time_auto.filter(|&t| t != frame);
    Ok(Columns {
        frame,
        time,
        point,
        x,
        y,
        trial,
    })
}

fn number(file: &str, line: usize, field: &str, cell: &[u8]) -> Result<Option<f64>> {
    if let Some(v) = decimal::parse(cell) {
        return coordinate(field, v)
            .map(Some)
            .map_err(|m| parse_err(file, line, m));
    }
    // The text is UTF-8 and fields split at ASCII bytes, so a cell is UTF-8 too.
    // A cell that starts with a digit, sign or point and ends with a digit or point is not
    // a missing-value word and has no white space to trim: parse it straight away.
    let plain = matches!(cell.first(), Some(b'0'..=b'9' | b'-' | b'+' | b'.'))
        && matches!(cell.last(), Some(b'0'..=b'9' | b'.'));
    let cell = std::str::from_utf8(cell).unwrap_or("");
    if !plain && is_missing(cell) {
        return Ok(None);
    }
    let v: f64 = if plain {
        cell.parse()
    } else {
        cell.trim().parse()
    }
    .map_err(|_| {
        parse_err(
            file,
            line,
            format!("field `{field}`: `{}` is not a number", snippet(cell)),
        )
    })?;
    coordinate(field, v)
        .map(Some)
        .map_err(|m| parse_err(file, line, m))
}

fn required(file: &str, line: usize, field: &str, cell: &[u8]) -> Result<f64> {
    number(file, line, field, cell)?
        .ok_or_else(|| parse_err(file, line, format!("field `{field}` is empty")))
}

/// One frame being collected. Points arrive in any order; their `point` values are kept
/// until [`Acc::finish`] orders them, but only once one differs from its position (most
/// files number points 0, 1, 2, … in order, and then the keys are implicit).
struct Acc {
    frame: f64,
    t: Option<f64>,
    line: usize,
    keys: Option<Vec<f64>>,
    points: Vec<Option<[f64; 2]>>,
    in_order: bool,
}

impl Acc {
    fn key(&self, i: usize) -> f64 {
        self.keys.as_ref().map_or(i as f64, |k| k[i])
    }

    fn push(&mut self, point: f64, xy: Option<[f64; 2]>) {
        let j = self.points.len();
        if self.keys.is_none() && point.to_bits() != (j as f64).to_bits() {
            self.keys = Some((0..j).map(|i| i as f64).collect());
        }
        if let Some(k) = &mut self.keys {
            k.push(point);
        }
        self.points.push(xy);
    }

    fn finish(mut self, file: &str, field: &str, frame_is_time: bool) -> Result<RawFrame> {
        if !self.in_order {
            let mut order: Vec<usize> = (0..self.points.len()).collect();
            order.sort_by(|&a, &b| self.key(a).total_cmp(&self.key(b)));
            if let Some(w) = order.windows(2).find(|w| self.key(w[0]) == self.key(w[1])) {
                let message = format!(
                    "field `{field}`: point {} appears twice in frame {} (the frame starts at line {})",
                    self.key(w[1]),
                    self.frame,
                    self.line
                );
                return Err(parse_err(file, self.line, message));
            }
            self.points = order.iter().map(|&i| self.points[i]).collect();
        }
        let t = if frame_is_time {
            Some(self.frame)
        } else {
            self.t
        };
        Ok(RawFrame {
            frame: self.frame,
            t,
            line: self.line,
            points: self.points,
        })
    }
}

/// The length unit a column name ends in (`x_px`, `mxmm`, `x (mm)`), if any.
fn unit_suffix(name: &str) -> Option<String> {
    let n = name
        .trim()
        .trim_end_matches([')', ']'])
        .to_ascii_lowercase();
    ["px", "pixels", "mm", "um", "µm", "cm"]
        .into_iter()
        .find(|u| n.len() > u.len() && n.ends_with(u))
        .map(|u| if u == "pixels" { "px" } else { u }.to_string())
}

/// Reads a long CSV into one trial per `trial`/`id` value (one trial if there is no such column).
pub fn read(file: &str, text: &str, opts: &ReadOptions) -> Result<Vec<Trial>> {
    read_with_units(file, text, opts).map(|r| r.0)
}

/// [`read`], plus the length unit named by the x column (see `unit_suffix`): the
/// chunked reader (`LongCsv`) fed the whole text as one chunk.
pub fn read_with_units(
    file: &str,
    text: &str,
    opts: &ReadOptions,
) -> Result<(Vec<Trial>, Option<String>)> {
    read_limited(file, text, opts, &super::limits::LIMITS)
}

/// [`read_with_units`] under `limits` (those of the chunked reader that hands it the text).
pub(super) fn read_limited(
    file: &str,
    text: &str,
    opts: &ReadOptions,
    limits: &super::limits::Limits,
) -> Result<(Vec<Trial>, Option<String>)> {
    let mut records = Records::new(file, LongCsv::new(file, opts)).limited(limits);
    records.push(text.as_bytes())?;
    records.finish()?.finish()
}

/// The header's columns and their names (for messages).
struct Header {
    cols: Columns,
    names: Vec<String>,
}

/// The long CSV reader as a sink of [`Records`]: the first record is the header, every
/// other one a row of one point. Column indices are resolved once, from the header; a row
/// costs no allocation beyond its point's slot in its frame.
pub(super) struct LongCsv {
    file: String,
    opts: ReadOptions,
    header: Option<Header>,
    trial_names: Vec<String>,
    trial_index: HashMap<Vec<u8>, usize>,
    frames: Vec<Vec<Acc>>,
    frame_index: HashMap<(usize, u64), usize>,
    /// Rows of one frame are usually adjacent: the last (trial, frame bits, frame index).
    last: Option<(usize, u64, usize)>,
}

impl LongCsv {
    pub(super) fn new(file: &str, opts: &ReadOptions) -> Self {
        LongCsv {
            file: file.to_string(),
            opts: opts.clone(),
            header: None,
            trial_names: Vec::new(),
            trial_index: HashMap::new(),
            frames: Vec::new(),
            frame_index: HashMap::new(),
            last: None,
        }
    }

    /// The trials (frames ordered by frame value, points by point value) and the x unit.
    pub(super) fn finish(self) -> Result<(Vec<Trial>, Option<String>)> {
        let file = self.file.as_str();
        let Some(header) = self.header else {
            // No header at all: the header's own error (no frame column).
            return Err(find_columns(file, &[], &self.opts)
                .err()
                .unwrap_or_else(|| no_rows(file)));
        };
        if self.frames.is_empty() {
            return Err(no_rows(file));
        }
        let name = |i: usize| header.names[i].as_str();
        let (frame_name, point_name) = (name(header.cols.frame), name(header.cols.point));
        let frame_is_time = {
            let h = frame_name.to_ascii_lowercase();
            h == "t" || h == "time"
        };
        let mut trials = Vec::with_capacity(self.frames.len());
        for (accs, tname) in self.frames.into_iter().zip(&self.trial_names) {
            let mut raw = accs
                .into_iter()
                .map(|acc| acc.finish(file, point_name, frame_is_time))
                .collect::<Result<Vec<_>>>()?;
            raw.sort_by(|a, b| a.frame.total_cmp(&b.frame));
            trials.push(Trial {
                file: file.to_string(),
                name: if tname.is_empty() {
                    file.to_string()
                } else {
                    format!("{file}:{tname}")
                },
                frames: raw,
            });
        }
        Ok((trials, unit_suffix(name(header.cols.x))))
    }

    fn trial(&mut self, key: &[u8]) -> usize {
        match self.last {
            Some((ti, _, _)) if self.trial_names[ti].as_bytes() == key => ti,
            _ => match self.trial_index.get(key) {
                Some(&ti) => ti,
                None => {
                    self.trial_index
                        .insert(key.to_vec(), self.trial_names.len());
                    self.trial_names
                        .push(String::from_utf8_lossy(key).into_owned());
                    self.frames.push(Vec::new());
                    self.trial_names.len() - 1
                }
            },
        }
    }
}

impl Rows for LongCsv {
    fn row(&mut self, line: usize, rec: &Record) -> Result<()> {
        let file = self.file.as_str();
        let Some(header) = &self.header else {
            let names: Vec<String> = (0..rec.len()).map(|i| snippet(rec.text(i))).collect();
            let cols = find_columns(file, &names, &self.opts)?;
            self.header = Some(Header { cols, names });
            return Ok(());
        };
        let (cols, names) = (header.cols, &header.names);
        let cell = |i: usize| rec.get(i).unwrap_or(b"");
        // A row with a frame is not blank: only rows without one are looked at whole.
        if cell(cols.frame).is_empty() && rec.is_blank() {
            return Ok(());
        }
        let frame = required(file, line, &names[cols.frame], cell(cols.frame))?;
        let point = required(file, line, &names[cols.point], cell(cols.point))?;
        let x = number(file, line, &names[cols.x], cell(cols.x))?;
        let y = number(file, line, &names[cols.y], cell(cols.y))?;
        let t = match cols.time {
            Some(c) => number(file, line, &names[c], cell(c))?,
            None => None,
        };
        let trial_key = cols.trial.map(cell).unwrap_or(b"");
        let ti = self.trial(trial_key);
        // Frames are keyed by the bits of the parsed value so that `1` and `1.0` agree.
        let bits = (frame + 0.0).to_bits();
        let fi = match self.last {
            Some((lt, lb, fi)) if lt == ti && lb == bits => fi,
            _ => {
                let frames = &mut self.frames[ti];
                *self.frame_index.entry((ti, bits)).or_insert_with(|| {
                    // Frames of one file mostly have the same point count: size for it once.
                    let m = frames.last().map_or(0, |a: &Acc| a.points.len());
                    frames.push(Acc {
                        frame,
                        t,
                        line,
                        keys: None,
                        points: Vec::with_capacity(m),
                        in_order: true,
                    });
                    frames.len() - 1
                })
            }
        };
        self.last = Some((ti, bits, fi));
        let acc = &mut self.frames[ti][fi];
        if acc.t.is_none() {
            acc.t = t;
        }
        if let Some(prev) = acc.points.len().checked_sub(1).map(|j| acc.key(j)) {
            if prev == point {
                let point_name = self
                    .header
                    .as_ref()
                    .map_or("", |h| h.names[h.cols.point].as_str());
                return Err(parse_err(
                    &self.file,
                    line,
                    format!(
                        "field `{point_name}`: point {point} appears twice in frame {}",
                        acc.frame
                    ),
                ));
            }
            acc.in_order &= prev < point;
        }
        acc.push(point, x.zip(y).map(|(x, y)| [x, y]));
        Ok(())
    }
}
