//! SLEAP `.slp` project and predictions files: compound tables joined by index ranges,
//! `frames` (video, frame_idx, instance_id_start..end) → `instances` (instance_type 0 = user,
//! 1 = predicted; track, skeleton, from_predicted, point_id_start..end) → `points` (user) or
//! `pred_points` (predicted), each (x, y, visible, ...). The JSON attribute `json` of
//! `/metadata` names the nodes (`nodes[i].name`) and gives each skeleton's node order
//! (`skeletons[k].nodes[j].id`, an index into `nodes`): the points of an instance are in its
//! skeleton's order. Track names are the JSON pairs `[spawned_on, name]` of `/tracks_json`.
//!
//! Each track (of each video) is one trial, with one frame per frame it has an instance in;
//! where a frame has both, the user-labelled instance wins over the prediction (as SLEAP's
//! analysis export does), and a prediction a user instance was made from is dropped.
//! Untracked instances become the trials `untracked k`, the k-th of each frame. A point that
//! is not visible, or NaN, is missing. Lengths are pixels (SLEAP ≥ 1.1 coordinates, origin
//! at the centre of the top-left pixel); the file states no frame rate.

use super::file::{Table, H5};
use super::{frame, point, trial, Pose};
use crate::error::{Error, Result};
use std::collections::{BTreeMap, HashSet};

/// The node names of skeleton `k`, in its points' order, from the metadata JSON.
fn skeleton_nodes(h5: &H5, k: usize) -> Result<Vec<String>> {
    let path = "/metadata";
    let json = h5
        .attr_string(path, "json")
        .ok_or_else(|| h5.fail(path, "has no `json` attribute (the skeleton)"))?;
    let meta: serde_json::Value = serde_json::from_str(&json)
        .map_err(|e| h5.fail(path, format!("attribute `json` is not JSON ({e})")))?;
    let names: Vec<String> = meta["nodes"]
        .as_array()
        .ok_or_else(|| h5.fail(path, "metadata JSON has no `nodes` list"))?
        .iter()
        .map(|n| {
            n["name"]
                .as_str()
                .map(str::to_string)
                .ok_or_else(|| h5.fail(path, "a metadata node has no name"))
        })
        .collect::<Result<_>>()?;
    let skel = meta["skeletons"]
        .get(k)
        .ok_or_else(|| h5.fail(path, format!("metadata JSON has no skeleton {k}")))?;
    skel["nodes"]
        .as_array()
        .ok_or_else(|| h5.fail(path, format!("skeleton {k} has no `nodes` list")))?
        .iter()
        .map(|n| {
            n["id"]
                .as_u64()
                .and_then(|i| names.get(i as usize).cloned())
                .ok_or_else(|| {
                    h5.fail(
                        path,
                        format!("skeleton {k}: a node id is not an index into `nodes`"),
                    )
                })
        })
        .collect()
}

/// Track names from `/tracks_json` (`[spawned_on, "name"]` per track).
fn track_names(h5: &H5) -> Vec<String> {
    let raw = if h5.has("/tracks_json") {
        h5.strings("/tracks_json").unwrap_or_default()
    } else {
        Vec::new()
    };
    raw.iter()
        .enumerate()
        .map(|(i, s)| {
            serde_json::from_str::<serde_json::Value>(s)
                .ok()
                .and_then(|v| v.get(1).and_then(|n| n.as_str().map(str::to_string)))
                .unwrap_or_else(|| format!("track {i}"))
        })
        .collect()
}

/// Points tables' columns.
struct Points {
    x: Vec<f64>,
    y: Vec<f64>,
    visible: Vec<f64>,
}

fn points_table(h5: &H5, path: &str) -> Result<Points> {
    if !h5.has(path) {
        return Ok(Points {
            x: Vec::new(),
            y: Vec::new(),
            visible: Vec::new(),
        });
    }
    let t: Table = h5.table(path)?;
    let visible = if t.has("visible") {
        t.column(h5, "visible")?
    } else {
        vec![1.0; t.rows]
    };
    Ok(Points {
        x: t.column(h5, "x")?,
        y: t.column(h5, "y")?,
        visible,
    })
}

/// Reads the `.slp` file.
pub fn read(h5: &H5) -> Result<Pose> {
    let frames = h5.table("/frames")?;
    let inst = h5.table("/instances")?;
    if inst.rows == 0 {
        return Err(Error::NotMidline {
            file: h5.file.clone(),
            what: "a SLEAP file without instances (images or a skeleton only)".into(),
        });
    }
    let col = |t: &Table, name: &str| t.column(h5, name);
    let (f_id, f_video, f_idx) = (
        col(&frames, "frame_id")?,
        col(&frames, "video")?,
        col(&frames, "frame_idx")?,
    );
    let (i_id, i_type, i_frame) = (
        col(&inst, "instance_id")?,
        col(&inst, "instance_type")?,
        col(&inst, "frame_id")?,
    );
    let (i_track, i_skel) = (col(&inst, "track")?, col(&inst, "skeleton")?);
    let (p0, p1) = (col(&inst, "point_id_start")?, col(&inst, "point_id_end")?);
    let from_pred = if inst.has("from_predicted") {
        col(&inst, "from_predicted")?
    } else {
        vec![-1.0; inst.rows]
    };
    let user = points_table(h5, "/points")?;
    let pred = points_table(h5, "/pred_points")?;
    let skel = i_skel.first().copied().unwrap_or(0.0);
    if i_skel.iter().any(|&s| s != skel) {
        return Err(h5.fail(
            "/instances",
            "uses several skeletons; geophase reads one skeleton per file",
        ));
    }
    let nodes = skeleton_nodes(h5, skel as usize)?;
    let tracks = track_names(h5);
    // frame_id → (video, frame_idx).
    let frame_of: BTreeMap<u64, (u64, f64)> = f_id
        .iter()
        .zip(&f_video)
        .zip(&f_idx)
        .map(|((&id, &v), &i)| (id as u64, (v as u64, i)))
        .collect();
    let replaced: HashSet<u64> = (0..inst.rows)
        .filter(|&i| i_type[i] == 0.0 && from_pred[i] >= 0.0)
        .map(|i| from_pred[i] as u64)
        .collect();
    // (video, track key) → frame_idx → (is user, instance row); untracked keys count down from -1.
    let mut trials: BTreeMap<(u64, i64), BTreeMap<u64, (bool, usize)>> = BTreeMap::new();
    let mut untracked: BTreeMap<(u64, u64), i64> = BTreeMap::new();
    for i in 0..inst.rows {
        if i_type[i] != 0.0 && replaced.contains(&(i_id[i] as u64)) {
            continue;
        }
        let &(video, fidx) = frame_of.get(&(i_frame[i] as u64)).ok_or_else(|| {
            h5.fail(
                "/instances",
                format!(
                    "instance {i} refers to frame {} that /frames lacks",
                    i_frame[i]
                ),
            )
        })?;
        let key = if i_track[i] >= 0.0 {
            i_track[i] as i64
        } else {
            let k = untracked.entry((video, fidx as u64)).or_insert(0);
            *k -= 1;
            *k
        };
        let is_user = i_type[i] == 0.0;
        let slot = trials.entry((video, key)).or_default().entry(fidx as u64);
        let e = slot.or_insert((is_user, i));
        if is_user && !e.0 {
            *e = (true, i);
        }
    }
    let videos = trials.keys().map(|k| k.0).collect::<HashSet<_>>().len();
    let mut out = Vec::with_capacity(trials.len());
    for ((video, key), by_frame) in trials {
        let mut fr = Vec::with_capacity(by_frame.len());
        for (fidx, (is_user, i)) in by_frame {
            let (table, path) = if is_user {
                (&user, "/points")
            } else {
                (&pred, "/pred_points")
            };
            let start = p0[i] as usize;
            let count = (p1[i] - p0[i]).max(0.0) as usize;
            let mut points = Vec::with_capacity(nodes.len());
            for j in 0..nodes.len() {
                let k = start + j;
                let p = if j < count && k < table.x.len() && table.visible[k] != 0.0 {
                    point(h5, path, table.x[k], table.y[k])?
                } else {
                    None
                };
                points.push(p);
            }
            fr.push(frame(fidx as f64, None, i, points));
        }
        let track = if key >= 0 {
            tracks
                .get(key as usize)
                .cloned()
                .unwrap_or_else(|| format!("track {key}"))
        } else {
            format!("untracked {}", -key - 1)
        };
        let name = if videos > 1 {
            format!("video {video}:{track}")
        } else {
            track
        };
        out.push(trial(h5, Some(&name), fr));
    }
    Ok(Pose {
        trials: out,
        units: Some("px".into()),
        fps: None,
        nodes: Some(nodes),
        dropped_low_likelihood: 0,
    })
}
