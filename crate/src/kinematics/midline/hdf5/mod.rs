//! Pose data in HDF5 files, as the trackers write them, read from the file's bytes.
//!
//! The layout is told from the content, never from the file name ([`detect`], in this order):
//!
//! | layout | what identifies it | units |
//! |---|---|---|
//! | DeepLabCut `.h5` ([`dlc`]) | table `/df_with_missing/table` (pandas `frame_table`, or any top group's `table` with `values_block_0_kind`) | px |
//! | SLEAP `.analysis.h5` ([`sleap`]) | dataset `/tracks` (4-D) with `/node_names` | px |
//! | SLEAP `.slp` ([`slp`]) | tables `/frames`, `/instances` and group `/metadata` | px |
//! | Tierpsy `*_featuresN.hdf5` ([`tierpsy`]) | `/coordinates/skeletons` and `/trajectories_data` | `xy_units` (µm) |
//! | Tierpsy `*_skeletons.hdf5` ([`tierpsy`]) | `/skeleton` and `/trajectories_data` | `xy_units` (px) |
//! | NWB with ndx-pose ([`nwb`]) | root `neurodata_type` = `NWBFile` and a `PoseEstimation` group | the series' `unit` |
//! | WormPose `.h5` ([`wormpose`]) | dataset `/skeletons` of shape (frames, points, 2) | px |
//!
//! Every reader gives what the text readers give ([`super::Trial`]s of frames of points
//! head first, `None` = missing), plus the length unit, the frame rate and the node (body
//! part) names where the file has them, in the file's order. Files with another layout, or
//! with the layout's datasets but no pose in them, are refused with the file, the dataset and
//! the reason. The HDF5 decoding itself is [`mod@file`]; DeepLabCut's column labels are pickles,
//! read by [`pickle`].

pub mod dlc;
pub mod file;
pub mod nwb;
pub mod pickle;
pub mod sleap;
pub mod slp;
pub mod tierpsy;
pub mod wormpose;

use super::{coordinate, RawFrame, ReadOptions, Trial};
use crate::error::{Error, Result};
use file::H5;

/// The HDF5 layouts that hold pose data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// DeepLabCut's pandas table.
    DlcTable,
    /// SLEAP analysis export.
    SleapAnalysis,
    /// SLEAP project / predictions file.
    Slp,
    /// Tierpsy Tracker features file.
    TierpsyFeatures,
    /// Tierpsy Tracker skeletons file.
    TierpsySkeletons,
    /// NWB with ndx-pose.
    Nwb,
    /// WormPose skeletons.
    WormPose,
}

impl Layout {
    /// The layout's name in messages and reports.
    pub fn name(self) -> &'static str {
        match self {
            Layout::DlcTable => "DeepLabCut HDF5",
            Layout::SleapAnalysis => "SLEAP analysis HDF5",
            Layout::Slp => "SLEAP .slp",
            Layout::TierpsyFeatures => "Tierpsy featuresN HDF5",
            Layout::TierpsySkeletons => "Tierpsy skeletons HDF5",
            Layout::Nwb => "NWB ndx-pose",
            Layout::WormPose => "WormPose HDF5",
        }
    }
}

/// What a reader found in one file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Pose {
    /// One trial per animal (track, individual, worm, PoseEstimation).
    pub trials: Vec<Trial>,
    /// Length unit of the coordinates (`px`, `µm`, ...).
    pub units: Option<String>,
    /// Frame rate (Hz), where the file states it.
    pub fps: Option<f64>,
    /// Node (body part) names in the points' order, where the file names them.
    pub nodes: Option<Vec<String>>,
    /// Points set missing for a likelihood below `min_likelihood` (DeepLabCut).
    pub dropped_low_likelihood: usize,
}

/// Which layout `h5` has; refuses a file with none of them, naming what is at its top level.
pub fn detect(h5: &H5) -> Result<Layout> {
    if dlc::table_path(h5).is_some() {
        return Ok(Layout::DlcTable);
    }
    if h5.has("/tracks") && h5.has("/node_names") {
        return Ok(Layout::SleapAnalysis);
    }
    if h5.has("/frames") && h5.has("/instances") {
        return Ok(Layout::Slp);
    }
    if h5.has("/trajectories_data") && h5.has("/coordinates/skeletons") {
        return Ok(Layout::TierpsyFeatures);
    }
    if h5.has("/trajectories_data") && h5.has("/skeleton") {
        return Ok(Layout::TierpsySkeletons);
    }
    if h5.attr_string("/", "neurodata_type").as_deref() == Some("NWBFile") {
        return Ok(Layout::Nwb);
    }
    if h5
        .shape("/skeletons")
        .is_ok_and(|s| s.len() == 3 && s[2] == 2)
    {
        return Ok(Layout::WormPose);
    }
    if h5.group("/metadata").is_some() && h5.has("/videos_json") {
        return Err(Error::NotMidline {
            file: h5.file.clone(),
            what: "a SLEAP file without instance tables (images only?)".into(),
        });
    }
    let mut top = h5.top_level();
    top.truncate(12);
    Err(Error::NotMidline {
        file: h5.file.clone(),
        what: format!(
            "an HDF5 file without pose data in a layout geophase reads (DeepLabCut, SLEAP, Tierpsy, NWB ndx-pose, WormPose); top level: {}",
            if top.is_empty() { "empty".to_string() } else { top.join(", ") }
        ),
    })
}

/// Reads HDF5 `bytes` (taken, so that a large file is held once) with the layout found in
/// them.
pub fn read(file: &str, bytes: Vec<u8>, opts: &ReadOptions) -> Result<(Layout, Pose)> {
    let h5 = H5::open(file, bytes)?;
    let layout = detect(&h5)?;
    let pose = match layout {
        Layout::DlcTable => dlc::read(&h5, opts.min_likelihood)?,
        Layout::SleapAnalysis => sleap::read(&h5)?,
        Layout::Slp => slp::read(&h5)?,
        Layout::TierpsyFeatures => tierpsy::read(&h5, "/coordinates/skeletons")?,
        Layout::TierpsySkeletons => tierpsy::read(&h5, "/skeleton")?,
        Layout::Nwb => nwb::read(&h5)?,
        Layout::WormPose => wormpose::read(&h5)?,
    };
    if pose.trials.iter().all(|t| t.frames.is_empty()) {
        return Err(Error::Data {
            file: file.to_string(),
            message: format!("{}: no frames with pose data", layout.name()),
        });
    }
    Ok((layout, pose))
}

/// One point from its coordinates: `NaN` in either is missing; an infinite or absurd value is
/// refused, naming `path`.
pub(crate) fn point(h5: &H5, path: &str, x: f64, y: f64) -> Result<Option<[f64; 2]>> {
    if x.is_nan() || y.is_nan() {
        return Ok(None);
    }
    for v in [x, y] {
        coordinate("x/y", v).map_err(|m| h5.fail(path, m))?;
    }
    Ok(Some([x, y]))
}

/// A frame of a trial read from record `row` (0-based) of its dataset.
pub(crate) fn frame(
    frame: f64,
    t: Option<f64>,
    row: usize,
    points: Vec<Option<[f64; 2]>>,
) -> RawFrame {
    RawFrame {
        frame,
        t,
        line: row + 1,
        points,
    }
}

/// A trial of file `h5` named `file:name` (or the file's name alone).
pub(crate) fn trial(h5: &H5, name: Option<&str>, frames: Vec<RawFrame>) -> Trial {
    Trial {
        file: h5.file.clone(),
        name: match name {
            Some(n) if !n.is_empty() => format!("{}:{n}", h5.file),
            _ => h5.file.clone(),
        },
        frames,
    }
}

/// A frame rate from the file, if it is a finite positive number.
pub(crate) fn rate(v: Option<f64>) -> Option<f64> {
    v.filter(|f| f.is_finite() && *f > 0.0)
}

/// The common unit names of length units in HDF5 attributes, as the reports write them.
pub(crate) fn unit_name(u: &str) -> String {
    match u.trim().to_ascii_lowercase().as_str() {
        "pixels" | "pixel" | "px" => "px".into(),
        "micrometers" | "micrometres" | "micrometer" | "micrometre" | "microns" | "um" | "µm"
        | "μm" => "µm".into(),
        "millimeters" | "millimetres" | "mm" => "mm".into(),
        "meters" | "metres" | "m" => "m".into(),
        other => other.to_string(),
    }
}
