//! Tierpsy Tracker HDF5: `*_featuresN.hdf5` (skeletons in `/coordinates/skeletons`,
//! micrometres) and `*_skeletons.hdf5` (skeletons in `/skeleton`, pixels), both indexed by the
//! table `/trajectories_data`: one record per (worm, frame) with `worm_index_joined`,
//! `frame_number`, `skeleton_id` (the row of the skeletons array, −1 where the frame has none)
//! and, in skeletons files, `has_skeleton` (an HDF5 bitfield, as PyTables stores booleans).
//!
//! Each worm is one trial with one frame per record, in frame order; a record without a
//! skeleton (`skeleton_id` < 0, `has_skeleton` false, or NaN coordinates) is a frame with every
//! point missing. Units and rate are the attributes of `/trajectories_data` that Tierpsy's
//! `copy_unit_conversions` writes: `xy_units` (the skeletons' length unit; `micrometers` in
//! featuresN, `pixels` in skeletons files), `microns_per_pixel` and `fps` (t = frame / fps).

use super::file::H5;
use super::{frame, point, rate, trial, unit_name, Pose};
use crate::error::Result;
use std::collections::BTreeMap;

const TABLE: &str = "/trajectories_data";

/// Reads a Tierpsy file whose skeletons are the dataset `skeletons` ((n, points, 2)).
pub fn read(h5: &H5, skeletons: &str) -> Result<Pose> {
    let t = h5.table(TABLE)?;
    let worm = t.column(h5, "worm_index_joined")?;
    let frame_no = t.column(h5, "frame_number")?;
    let id = if t.has("skeleton_id") {
        t.column(h5, "skeleton_id")?
    } else {
        (0..t.rows).map(|r| r as f64).collect()
    };
    let has = if t.has("has_skeleton") {
        Some(t.column(h5, "has_skeleton")?)
    } else {
        None
    };
    let sk = h5.array(skeletons)?;
    let [n, m, 2] = sk.shape[..] else {
        return Err(h5.fail(
            skeletons,
            format!("shape {:?} is not (skeletons, points, 2)", sk.shape),
        ));
    };
    let fps = rate(h5.attr_f64(TABLE, "fps"));
    let units = h5
        .attr_string(TABLE, "xy_units")
        .map(|u| unit_name(&u))
        .or_else(|| {
            Some(
                if skeletons == "/skeleton" {
                    "px"
                } else {
                    "µm"
                }
                .into(),
            )
        });
    let mut worms: BTreeMap<i64, Vec<usize>> = BTreeMap::new();
    for (r, &w) in worm.iter().enumerate().take(t.rows) {
        worms.entry(w as i64).or_default().push(r);
    }
    let mut trials = Vec::with_capacity(worms.len());
    for (w, mut rows) in worms {
        rows.sort_by(|&a, &b| frame_no[a].total_cmp(&frame_no[b]));
        let mut frames = Vec::with_capacity(rows.len());
        for r in rows {
            let s = id[r];
            let present = s >= 0.0 && has.as_ref().is_none_or(|h| h[r] != 0.0);
            let points = if present {
                let s = s as usize;
                if s >= n {
                    return Err(h5.fail(TABLE, format!("record {r}: skeleton_id {s} is beyond the {n} skeletons of {skeletons}")));
                }
                (0..m)
                    .map(|j| {
                        point(
                            h5,
                            skeletons,
                            sk.data[(s * m + j) * 2],
                            sk.data[(s * m + j) * 2 + 1],
                        )
                    })
                    .collect::<Result<_>>()?
            } else {
                vec![None; m]
            };
            let f = frame_no[r];
            frames.push(frame(f, fps.map(|fps| f / fps), r, points));
        }
        trials.push(trial(h5, Some(&format!("worm {w}")), frames));
    }
    Ok(Pose {
        trials,
        units,
        fps,
        nodes: None,
        dropped_low_likelihood: 0,
    })
}

/// `microns_per_pixel` of a Tierpsy file, where it states one.
pub fn microns_per_pixel(h5: &H5) -> Option<f64> {
    rate(h5.attr_f64(TABLE, "microns_per_pixel"))
}
