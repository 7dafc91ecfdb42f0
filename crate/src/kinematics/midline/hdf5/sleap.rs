//! SLEAP analysis HDF5 (`sleap-convert --format analysis`, sleap-io `save_analysis_h5`):
//! `/tracks` holds the points of every (frame, track, node) with x and y, `/node_names` the
//! skeleton's nodes in the points' order, `/track_names` and `/track_occupancy` (which tracks
//! have an instance in which frame).
//!
//! The axis order of `/tracks` comes from its `dims` attribute: standard (frame, track, node,
//! xy) or MATLAB (track, xy, node, frame), the transposed array that SLEAP writes for MATLAB
//! by default. Files from before `dims` (legacy SLEAP) are in MATLAB order; a shape that
//! cannot be that (axis 1 is not 2) is read as standard. `track_occupancy` follows its own
//! `dims` (SLEAP keeps it (frame, track) in both orders) or, without them, whichever order
//! its shape fits. Each track is one trial holding the frames it occupies; NaN points are
//! missing. Lengths are pixels; the file states no frame rate.

use super::file::H5;
use super::{frame, point, trial, Pose};
use crate::error::Result;

/// Strides of the four logical axes (frame, track, node, xy) in the stored array, and their
/// extents.
struct Axes {
    stride: [usize; 4],
    len: [usize; 4],
}

const NAMES: [&str; 4] = ["frame", "track", "node", "xy"];

fn axes(h5: &H5, path: &str, shape: &[usize], dims: &[String]) -> Result<Axes> {
    if shape.len() != 4 {
        return Err(h5.fail(
            path,
            format!(
                "has {} dimensions, (frame, track, node, xy) are 4",
                shape.len()
            ),
        ));
    }
    let order: Vec<usize> = if dims.len() == 4 {
        dims.iter()
            .map(|d| {
                NAMES.iter().position(|n| n == d).ok_or_else(|| {
                    h5.fail(
                        path,
                        format!("dims entry `{d}` is not frame, track, node or xy"),
                    )
                })
            })
            .collect::<Result<_>>()?
    } else if shape[1] == 2 {
        vec![1, 3, 2, 0]
    } else {
        vec![0, 1, 2, 3]
    };
    let mut seen = [false; 4];
    order.iter().for_each(|&a| seen[a] = true);
    if seen.contains(&false) {
        return Err(h5.fail(path, format!("dims {dims:?} repeat an axis")));
    }
    let mut stride = [0; 4];
    let mut len = [0; 4];
    let mut s = 1;
    for k in (0..4).rev() {
        stride[order[k]] = s;
        len[order[k]] = shape[k];
        s *= shape[k];
    }
    if len[3] != 2 {
        return Err(h5.fail(path, format!("its xy axis has {} entries, not 2", len[3])));
    }
    Ok(Axes { stride, len })
}

/// Reads the analysis file.
pub fn read(h5: &H5) -> Result<Pose> {
    let path = "/tracks";
    let tracks = h5.array(path)?;
    let dims = h5.attr_strings(path, "dims").unwrap_or_default();
    let ax = axes(h5, path, &tracks.shape, &dims)?;
    let [n_frames, n_tracks, n_nodes, _] = ax.len;
    let nodes = h5.strings("/node_names")?;
    if nodes.len() != n_nodes {
        return Err(h5.fail(
            "/node_names",
            format!("names {} nodes, /tracks has {n_nodes}", nodes.len()),
        ));
    }
    let names = if h5.has("/track_names") {
        h5.strings("/track_names")?
    } else {
        Vec::new()
    };
    let occupied = occupancy(h5, n_frames, n_tracks)?;
    let at = |f: usize, t: usize, n: usize, c: usize| {
        tracks.data[f * ax.stride[0] + t * ax.stride[1] + n * ax.stride[2] + c * ax.stride[3]]
    };
    let mut trials = Vec::with_capacity(n_tracks);
    for t in 0..n_tracks {
        let mut frames = Vec::new();
        for f in 0..n_frames {
            let here = match &occupied {
                Some(o) => o(f, t),
                None => (0..n_nodes).any(|n| !at(f, t, n, 0).is_nan()),
            };
            if !here {
                continue;
            }
            let points = (0..n_nodes)
                .map(|n| point(h5, path, at(f, t, n, 0), at(f, t, n, 1)))
                .collect::<Result<_>>()?;
            frames.push(frame(f as f64, None, f, points));
        }
        let name = names
            .get(t)
            .cloned()
            .unwrap_or_else(|| format!("track {t}"));
        trials.push(trial(h5, Some(&name), frames));
    }
    Ok(Pose {
        trials,
        units: Some("px".into()),
        fps: None,
        nodes: Some(nodes),
        dropped_low_likelihood: 0,
    })
}

type Occupied = Box<dyn Fn(usize, usize) -> bool>;

/// `track_occupancy` as a test of (frame, track), if the file has it.
fn occupancy(h5: &H5, n_frames: usize, n_tracks: usize) -> Result<Option<Occupied>> {
    let path = "/track_occupancy";
    if !h5.has(path) {
        return Ok(None);
    }
    let occ = h5.array(path)?;
    let dims = h5.attr_strings(path, "dims").unwrap_or_default();
    let frame_first = match (dims.first().map(String::as_str), occ.shape.as_slice()) {
        (Some("frame"), _) => true,
        (Some("track"), _) => false,
        (_, [a, b]) if *a == n_frames && *b == n_tracks => true,
        (_, [a, b]) if *a == n_tracks && *b == n_frames => false,
        _ => {
            return Err(h5.fail(
                path,
                format!(
                    "shape {:?} fits neither ({n_frames}, {n_tracks}) nor its transpose",
                    occ.shape
                ),
            ))
        }
    };
    let want = if frame_first {
        [n_frames, n_tracks]
    } else {
        [n_tracks, n_frames]
    };
    if occ.shape != want {
        return Err(h5.fail(
            path,
            format!("shape {:?}, /tracks needs {want:?}", occ.shape),
        ));
    }
    let data = occ.data;
    Ok(Some(Box::new(move |f, t| {
        let v = if frame_first {
            data[f * n_tracks + t]
        } else {
            data[t * n_frames + f]
        };
        v != 0.0 && !v.is_nan()
    })))
}
