//! Reading the `pca` command's input files, whole or in chunks ([`Inputs`]): raw bytes (or
//! text) of each file →
//! [`crate::kinematics::midline::read_bytes`] (kind from the bytes, zip entries, BOM) → trials,
//! checked for point counts per file, plus the [`FileFacts`] that the plausibility checks
//! need (each file's length unit, the DeepLabCut points dropped for low likelihood).

use crate::error::{Error, Result};
use crate::kinematics::midline::limits::{too_large, LIMITS};
use crate::kinematics::midline::stream::Reader;
use crate::kinematics::midline::{self, Format, ReadOptions, Trial};
use crate::kinematics::options::PcaOptions;

fn read_options(o: &PcaOptions) -> ReadOptions {
    ReadOptions {
        frame_col: o.frame_col.clone(),
        point_col: o.point_col.clone(),
        x_col: o.x_col.clone(),
        y_col: o.y_col.clone(),
        min_likelihood: o.min_likelihood,
        nodes: o.nodes.clone(),
    }
}

/// What reading the files learnt beside the trials.
#[derive(Debug, Clone, Default)]
pub struct FileFacts {
    /// (file, length unit) of each file that names its unit.
    pub units: Vec<(String, String)>,
    /// DeepLabCut points dropped for low likelihood, all files.
    pub dropped_low_likelihood: usize,
    /// What was read from each file (or zip entry), in reading order.
    pub sources: Vec<Source>,
}

/// What one file (or zip entry) was read as.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Source {
    /// The file's name.
    pub file: String,
    /// The format (or HDF5 layout) that was read.
    pub format: String,
    /// Its length unit, where it says.
    pub units: Option<String>,
    /// Its frame rate (Hz), where it says.
    pub fps: Option<f64>,
    /// The node names of the points used, in order, where the file names them.
    pub nodes: Option<Vec<String>>,
    /// Trials (animals) read from it.
    pub trials: usize,
}

/// Reads all files (their raw bytes, or text) into trials (no preprocessing).
pub fn read_files<B: AsRef<[u8]>>(files: &[(String, B)], opts: &PcaOptions) -> Result<Vec<Trial>> {
    load_files(files, opts).map(|r| r.0)
}

/// [`read_files`], plus the [`FileFacts`]: [`Inputs`] fed each file as one chunk.
pub fn load_files<B: AsRef<[u8]>>(
    files: &[(String, B)],
    opts: &PcaOptions,
) -> Result<(Vec<Trial>, FileFacts)> {
    Inputs::whole(files, opts).map(|i| (i.trials, i.facts))
}

/// The `pca` command's input files, read one after another from byte chunks: `begin` a
/// file, `push` its bytes in chunks of any size, `end` it (which reads what is left and
/// checks its point counts), and so on for the next file.
pub struct Inputs {
    format: Option<Format>,
    ro: ReadOptions,
    current: Option<Reader>,
    names: Vec<String>,
    trials: Vec<Trial>,
    facts: FileFacts,
    /// N of the resampled midlines, and the points and frames read so far (for the limits).
    resampled: usize,
    held: Held,
}

/// What the trials read so far hold, against [`LIMITS`].
#[derive(Default)]
struct Held {
    points: usize,
    frames: usize,
}

impl Inputs {
    /// No file yet; `opts` gives the format and the readers' options, checked here so that
    /// a bad option is refused before any file is read.
    pub fn new(opts: &PcaOptions) -> Result<Inputs> {
        opts.check()?;
        Ok(Inputs {
            format: opts.format,
            ro: read_options(opts),
            current: None,
            names: Vec::new(),
            trials: Vec::new(),
            facts: FileFacts::default(),
            resampled: opts.points,
            held: Held::default(),
        })
    }

    /// The current file will be `bytes` long: a file read whole and larger than the readers'
    /// limit is refused before its bytes are read ([`Reader::expect`]).
    pub fn expect(&mut self, bytes: u64) -> Result<()> {
        self.current
            .as_mut()
            .ok_or_else(|| Error::param("files", "a size given before a file was begun"))?
            .expect(bytes);
        Ok(())
    }

    /// Every file read whole, as one chunk.
    pub fn whole<B: AsRef<[u8]>>(files: &[(String, B)], opts: &PcaOptions) -> Result<Inputs> {
        let mut inputs = Inputs::new(opts)?;
        for (name, bytes) in files {
            inputs.begin(name)?;
            inputs.push(bytes.as_ref())?;
            inputs.end()?;
        }
        Ok(inputs)
    }

    /// Starts file `name`.
    pub fn begin(&mut self, name: &str) -> Result<()> {
        if let Some(open) = self.names.last().filter(|_| self.current.is_some()) {
            return Err(Error::param(
                "files",
                format!("{name} begun before {open} ended"),
            ));
        }
        self.current = Some(Reader::new(name, self.format, &self.ro));
        self.names.push(name.to_string());
        Ok(())
    }

    /// The next chunk of the current file; false once the file is refused (the caller may
    /// stop reading it and call `end`, which gives the refusal).
    pub fn push(&mut self, chunk: &[u8]) -> Result<bool> {
        let reader = self
            .current
            .as_mut()
            .ok_or_else(|| Error::param("files", "bytes pushed before a file was begun"))?;
        reader.push(chunk);
        Ok(reader.wants_more())
    }

    /// Ends the current file: its trials join those of the files before.
    pub fn end(&mut self) -> Result<()> {
        let reader = self
            .current
            .take()
            .ok_or_else(|| Error::param("files", "a file ended that was not begun"))?;
        for mut loaded in reader.finish()? {
            if let Some(nodes) = &self.ro.nodes {
                midline::select_nodes(&mut loaded, nodes)?;
            }
            midline::check_point_counts(&loaded.trials)?;
            self.facts.sources.push(Source {
                file: loaded.trials.first().map_or_else(
                    || self.names.last().cloned().unwrap_or_default(),
                    |t| t.file.clone(),
                ),
                format: loaded.format.name().to_string(),
                units: loaded.units.clone(),
                fps: loaded.fps,
                nodes: loaded.nodes.clone(),
                trials: loaded.trials.len(),
            });
            if let (Some(u), Some(t)) = (loaded.units, loaded.trials.first()) {
                self.facts.units.push((t.file.clone(), u));
            }
            self.facts.dropped_low_likelihood += loaded.dropped_low_likelihood;
            self.hold(&loaded.trials)?;
            self.trials.extend(loaded.trials);
        }
        Ok(())
    }

    /// Counts `trials` against the limits on points (all files) and on the resampled frames
    /// × N ([`crate::kinematics::midline::limits`]).
    fn hold(&mut self, trials: &[Trial]) -> Result<()> {
        let frames: usize = trials.iter().map(|t| t.frames.len()).sum();
        let points: usize = trials
            .iter()
            .flat_map(|t| &t.frames)
            .map(|f| f.points.len())
            .sum();
        self.held.frames += frames;
        self.held.points += points;
        let file = trials.first().map_or("", |t| t.file.as_str());
        if self.held.points > LIMITS.points {
            let what = format!(
                "the files hold {} midline points so far, more than {}, the most one analysis may hold",
                self.held.points, LIMITS.points
            );
            return Err(too_large(file, None, what));
        }
        let samples = self.held.frames.saturating_mul(self.resampled);
        if samples > LIMITS.samples {
            let what = format!(
                "{} frames × {} points (`points`) are {samples} resampled values, more than {}, the most one analysis may hold (lower `points`)",
                self.held.frames, self.resampled, LIMITS.samples
            );
            return Err(too_large(file, None, what));
        }
        Ok(())
    }

    /// The files read, their trials and facts; refuses a file still open and no file at all.
    pub fn finish(self) -> Result<(Vec<String>, Vec<Trial>, FileFacts)> {
        if self.current.is_some() {
            return Err(Error::param(
                "files",
                format!("{} did not end", self.names.join(", ")),
            ));
        }
        if self.names.is_empty() {
            return Err(Error::param("files", "no input file"));
        }
        Ok((self.names, self.trials, self.facts))
    }
}
