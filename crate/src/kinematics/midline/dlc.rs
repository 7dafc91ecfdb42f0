//! DeepLabCut CSV reader.
//!
//! Header rows: `scorer`, optionally `individuals` (multi-animal projects), `bodyparts`,
//! `coords` (`x`, `y`, and `likelihood` for network output). Leading index columns (the
//! frame number, or an image path split over 1–3 columns) are those whose `coords` cell is
//! not a coordinate name. Each individual is one trial; its body parts, in column order,
//! are the midline points head to tail. A point whose likelihood is below `min_likelihood`,
//! or with an empty/`NaN` cell, is missing ([`DEFAULT_MIN_LIKELIHOOD`] explains the default).
//! A likelihood outside 0..1 is refused, and so is a file whose likelihoods are all NaN.
//! Multi-animal files put landmarks under the individual `single` (DLC's `uniquebodyparts`);
//! it is skipped when real individuals exist. The frame number is the numeric index when
//! there is one, else the data row's 0-based position. Lengths are in the file's unit (px).

use super::records::{Record, Records, Rows};
use super::sniff::snippet;
use super::{coordinate_value, is_missing, Format, Loaded, RawFrame, Trial};
use crate::error::{Error, Result};

fn perr(file: &str, line: usize, message: String) -> Error {
    Error::Parse {
        file: file.to_string(),
        line: Some(line),
        message,
    }
}

struct Part {
    x: usize,
    y: usize,
    likelihood: Option<usize>,
}

/// The default of `min_likelihood`: DeepLabCut's own `pcutoff`, which every new project's
/// `config.yaml` sets to 0.6 and which DLC uses to hide low-confidence points in its plots,
/// videos and `rmse_pcutoff` evaluation. A point the network rates below it is not trusted by
/// DLC itself, so it is missing here too unless the user asks otherwise.
pub const DEFAULT_MIN_LIKELIHOOD: f64 = 0.6;

/// The accepted range of `min_likelihood`, both ends included: a likelihood is a probability
/// (0 keeps every point, 1 only the certain ones).
pub const MIN_LIKELIHOOD_RANGE: (f64, f64) = (0.0, 1.0);

/// The individual that multi-animal projects use for `uniquebodyparts` (landmarks and
/// objects that belong to no animal).
pub const UNIQUE_INDIVIDUAL: &str = "single";

/// Reads a DeepLabCut CSV into one trial per individual.
pub fn read(file: &str, text: &str, min_likelihood: f64) -> Result<Vec<Trial>> {
    read_counted(file, text, min_likelihood).map(|r| r.0)
}

/// [`read`], plus the number of points set missing because their likelihood was below
/// `min_likelihood`: the chunked reader (`Dlc`) fed the whole text as one chunk.
pub fn read_counted(file: &str, text: &str, min_likelihood: f64) -> Result<(Vec<Trial>, usize)> {
    read_limited(file, text, min_likelihood, &super::limits::LIMITS)
        .map(|l| (l.trials, l.dropped_low_likelihood))
}

/// [`read_counted`] under `limits` (those of the chunked reader that hands it the text).
pub(super) fn read_limited(
    file: &str,
    text: &str,
    min_likelihood: f64,
    limits: &super::limits::Limits,
) -> Result<Loaded> {
    let mut records = Records::new(file, Dlc::new(file, min_likelihood)).limited(limits);
    records.push(text.as_bytes())?;
    records.finish()?.finish()
}

/// Where each individual's body parts are: the first coordinate column, and per
/// individual its parts in column order.
struct Layout {
    first: usize,
    inds: Vec<(String, Vec<(String, Part)>)>,
}

/// The DeepLabCut reader as a sink of [`Records`]: up to four header rows (through
/// `coords`), then one frame per row for every individual. In multi-animal files the
/// [`UNIQUE_INDIVIDUAL`] is skipped when other individuals exist: its body parts are not on
/// an animal's midline.
pub(super) struct Dlc {
    file: String,
    min_likelihood: f64,
    head: Vec<Vec<String>>,
    layout: Option<Layout>,
    trials: Vec<Trial>,
    dropped: usize,
    /// Likelihood cells read, and those of them empty or NaN.
    likelihoods: (usize, usize),
    row: usize,
}

fn label(row: Option<&Vec<String>>) -> String {
    row.and_then(|r| r.first())
        .map_or(String::new(), |c| c.to_ascii_lowercase())
}

impl Dlc {
    pub(super) fn new(file: &str, min_likelihood: f64) -> Self {
        Dlc {
            file: file.to_string(),
            min_likelihood,
            head: Vec::with_capacity(4),
            layout: None,
            trials: Vec::new(),
            dropped: 0,
            likelihoods: (0, 0),
            row: 0,
        }
    }

    /// The file as read: its trials, the points dropped for low likelihood, and the body
    /// parts as node names (for `nodes`).
    pub(super) fn finish(mut self) -> Result<Loaded> {
        if self.layout.is_none() {
            self.layout = Some(layout(&self.file, &self.head)?);
        }
        if self.trials.iter().all(|t| t.frames.is_empty()) {
            return Err(Error::Data {
                file: self.file,
                message: "no data rows after the header".into(),
            });
        }
        let (read, nan) = self.likelihoods;
        if read > 0 && nan == read {
            return Err(Error::Data {
                file: self.file,
                message: all_nan(read),
            });
        }
        let nodes = self.layout.as_ref().and_then(|lay| {
            shared_nodes(
                lay.inds
                    .iter()
                    .map(|(_, parts)| parts.iter().map(|p| p.0.as_str())),
            )
        });
        Ok(Loaded {
            dropped_low_likelihood: self.dropped,
            nodes,
            ..Loaded::text(self.trials, Format::Dlc, Some("px".to_string()))
        })
    }
}

impl Rows for Dlc {
    fn row(&mut self, line: usize, rec: &Record) -> Result<()> {
        let file = self.file.as_str();
        let Some(lay) = &self.layout else {
            self.head
                .push((0..rec.len()).map(|i| rec.text(i).to_string()).collect());
            if self.head.len() == 4 || label(self.head.last()) == "coords" {
                let lay = layout(file, &self.head)?;
                self.trials = lay
                    .inds
                    .iter()
                    .map(|(ind, _)| Trial {
                        file: file.to_string(),
                        name: if ind.is_empty() {
                            file.to_string()
                        } else {
                            format!("{file}:{ind}")
                        },
                        frames: Vec::new(),
                    })
                    .collect();
                self.layout = Some(lay);
            }
            return Ok(());
        };
        // The frame is the index column's number; image paths and files without an index
        // column count data rows from 0.
        let first = lay.first;
        let index = if first > 0 {
            rec.text(first - 1).parse::<f64>().ok()
        } else {
            None
        };
        let frame = index.filter(|f| f.is_finite()).unwrap_or(self.row as f64);
        self.row += 1;
        let cell = |c: usize, what: &str, bp: &str| -> Result<Option<f64>> {
            let s = rec.text(c);
            if is_missing(s) {
                return Ok(None);
            }
            let v: f64 = s.parse().map_err(|_| {
                perr(
                    file,
                    line,
                    format!("field `{bp}.{what}`: `{}` is not a number", snippet(s)),
                )
            })?;
            coordinate_value(v)
                .map(Some)
                .map_err(|m| perr(file, line, format!("field `{bp}.{what}`: {m}")))
        };
        for ((_, parts), trial) in lay.inds.iter().zip(self.trials.iter_mut()) {
            let mut points = Vec::with_capacity(parts.len());
            for (bp, p) in parts {
                let (x, y) = (cell(p.x, "x", bp)?, cell(p.y, "y", bp)?);
                let l = match p.likelihood {
                    Some(c) => {
                        let l = cell(c, "likelihood", bp)?;
                        self.likelihoods.0 += 1;
                        match l {
                            None => self.likelihoods.1 += 1,
                            Some(l) if !(0.0..=1.0).contains(&l) => {
                                return Err(perr(file, line, out_of_range(bp, l)))
                            }
                            Some(_) => {}
                        }
                        l
                    }
                    None => Some(1.0),
                };
                points.push(match (x, y, l) {
                    (Some(x), Some(y), Some(l)) if l >= self.min_likelihood => Some([x, y]),
                    (Some(_), Some(_), Some(_)) => {
                        self.dropped += 1;
                        None
                    }
                    _ => None,
                });
            }
            trial.frames.push(RawFrame {
                frame,
                t: None,
                line,
                points,
            });
        }
        Ok(())
    }
}

/// The body part names of every individual, in column order, when all individuals have the
/// same list; `None` when they differ (then no one list of node names fits every trial).
pub(super) fn shared_nodes<'a, P>(individuals: impl IntoIterator<Item = P>) -> Option<Vec<String>>
where
    P: IntoIterator<Item = &'a str>,
{
    let mut lists = individuals
        .into_iter()
        .map(|p| p.into_iter().map(str::to_string).collect::<Vec<_>>());
    let first = lists.next()?;
    lists.all(|l| l == first).then_some(first)
}

/// Why a file whose `count` likelihoods are all NaN (or empty) is refused: its points are
/// all missing, which the frame count alone would report as "a missing point".
pub(super) fn all_nan(count: usize) -> String {
    format!(
        "every likelihood is NaN or empty ({count} points): the file holds no point the network rated, so none can be used"
    )
}

/// Why a likelihood outside 0..1 (DeepLabCut's are probabilities) is refused.
pub(super) fn out_of_range(part: &str, l: f64) -> String {
    format!(
        "field `{}.likelihood`: {l} is not a likelihood (expected 0 to 1)",
        snippet(part)
    )
}

/// The column layout from the header rows (`scorer`, `individuals`?, `bodyparts`, `coords`).
fn layout(file: &str, rows: &[Vec<String>]) -> Result<Layout> {
    if label(rows.first()) != "scorer" {
        return Err(perr(
            file,
            1,
            "a DeepLabCut CSV starts with a `scorer` row".into(),
        ));
    }
    let multi = label(rows.get(1)) == "individuals";
    let (bp_row, coord_row) = if multi { (2, 3) } else { (1, 2) };
    if label(rows.get(bp_row)) != "bodyparts" || label(rows.get(coord_row)) != "coords" {
        return Err(perr(
            file,
            bp_row + 1,
            "expected the header rows `bodyparts` then `coords`".into(),
        ));
    }
    let cell = |r: usize, c: usize| rows[r].get(c).map(String::as_str);
    let coords = &rows[coord_row];
    let first = coords
        .iter()
        .position(|c| matches!(c.as_str(), "x" | "y" | "likelihood"))
        .ok_or_else(|| perr(file, coord_row + 1, "field `coords`: no x/y columns".into()))?;
    // (individual, body part) groups in column order.
    let mut groups: Vec<(String, String, [Option<usize>; 3])> = Vec::new();
    for c in first..coords.len() {
        let ind = if multi {
            snippet(cell(1, c).unwrap_or(""))
        } else {
            String::new()
        };
        let bp = snippet(cell(bp_row, c).unwrap_or(""));
        let slot = match cell(coord_row, c) {
            Some("x") => 0,
            Some("y") => 1,
            Some("likelihood") => 2,
            other => {
                let other = snippet(other.unwrap_or(""));
                return Err(perr(
                    file,
                    coord_row + 1,
                    format!(
                        "field `coords`, column {}: `{other}` is not x, y or likelihood",
                        c + 1
                    ),
                ));
            }
        };
        let g = match groups.iter().position(|g| g.0 == ind && g.1 == bp) {
            Some(g) => g,
            None => {
                groups.push((ind.clone(), bp.clone(), [None; 3]));
                groups.len() - 1
            }
        };
        if groups[g].2[slot].replace(c).is_some() {
            return Err(perr(
                file,
                coord_row + 1,
                format!("field `coords`: body part `{bp}` repeats a coordinate"),
            ));
        }
    }
    let mut inds: Vec<(String, Vec<(String, Part)>)> = Vec::new();
    for (ind, bp, [x, y, l]) in groups {
        let (Some(x), Some(y)) = (x, y) else {
            return Err(perr(
                file,
                coord_row + 1,
                format!("field `coords`: body part `{bp}` lacks x or y"),
            ));
        };
        let part = Part {
            x,
            y,
            likelihood: l,
        };
        match inds.iter_mut().find(|i| i.0 == ind) {
            Some(i) => i.1.push((bp, part)),
            None => inds.push((ind, vec![(bp, part)])),
        }
    }
    if inds.len() > 1 {
        inds.retain(|(ind, _)| ind != UNIQUE_INDIVIDUAL);
    }
    Ok(Layout { first, inds })
}
