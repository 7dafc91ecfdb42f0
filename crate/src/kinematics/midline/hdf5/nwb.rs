//! NWB files with the ndx-pose extension: every group whose `neurodata_type` is
//! `PoseEstimation` (anywhere under the root, usually `/processing/behavior/`) is one trial.
//! Its `PoseEstimationSeries` groups are the body parts, each with `data` ((frames, 2) or
//! (frames, 3); x and y are used), whose attributes give the `unit` and the `conversion`
//! factor (NWB: data × conversion is in `unit`), and either `timestamps` (seconds) or
//! `starting_time` with its `rate` attribute (Hz). Body parts are in the order of the
//! skeleton's `nodes` (the `Skeleton` the container links to, or a `nodes` dataset in older
//! ndx-pose), then any other series in the file's order. Soft and hard links are followed by
//! the HDF5 layer, so a series whose timestamps link to another's reads as its own.
//! `confidence` is not used as a threshold: its meaning differs between pose estimators.

use super::file::H5;
use super::{frame, point, rate, trial, unit_name, Pose};
use crate::error::Result;

/// Group nesting searched for `PoseEstimation` containers.
const MAX_DEPTH: usize = 6;
/// Groups visited in that search. An NWB file has tens to hundreds; a damaged one whose groups
/// link back to an ancestor would otherwise make the walk exponential in [`MAX_DEPTH`] (b⁷
/// visits for b such links: fuzzed 39 KiB files took seconds to be refused).
const MAX_VISITS: usize = 4096;

fn kind(h5: &H5, path: &str) -> Option<String> {
    h5.attr_string(path, "neurodata_type")
}

fn containers(
    h5: &H5,
    path: &str,
    depth: usize,
    out: &mut Vec<String>,
    visits: &mut usize,
) -> Result<()> {
    if depth > MAX_DEPTH || out.len() > 64 {
        return Ok(());
    }
    for g in h5.child_groups(path) {
        *visits += 1;
        if *visits > MAX_VISITS {
            return Err(crate::error::Error::Parse {
                file: h5.file.clone(),
                line: None,
                message: format!(
                    "more than {MAX_VISITS} groups to search for PoseEstimation, reached at \
                     `{path}` (groups that link back to their ancestors, or a damaged file)"
                ),
            });
        }
        let child = if path == "/" {
            format!("/{g}")
        } else {
            format!("{path}/{g}")
        };
        if kind(h5, &child).as_deref() == Some("PoseEstimation") {
            out.push(child);
        } else if !child.starts_with("/specifications") {
            containers(h5, &child, depth + 1, out, visits)?;
        }
    }
    Ok(())
}

/// Skeleton node order of a container, if it names one.
fn node_order(h5: &H5, pe: &str) -> Vec<String> {
    if h5.has(&format!("{pe}/nodes")) {
        return h5.strings(&format!("{pe}/nodes")).unwrap_or_default();
    }
    h5.child_groups(pe)
        .into_iter()
        .map(|g| format!("{pe}/{g}"))
        .find(|g| kind(h5, g).as_deref() == Some("Skeleton") && h5.has(&format!("{g}/nodes")))
        .and_then(|g| h5.strings(&format!("{g}/nodes")).ok())
        .unwrap_or_default()
}

/// Reads every `PoseEstimation` container.
pub fn read(h5: &H5) -> Result<Pose> {
    let mut found = Vec::new();
    containers(h5, "/", 0, &mut found, &mut 0)?;
    if found.is_empty() {
        return Err(crate::error::Error::NotMidline {
            file: h5.file.clone(),
            what: "an NWB file without ndx-pose PoseEstimation data".into(),
        });
    }
    let mut trials = Vec::new();
    let (mut units, mut fps, mut nodes_all): (Option<String>, Option<f64>, Option<Vec<String>>) =
        (None, None, None);
    for pe in found {
        let series: Vec<String> = h5
            .child_groups(&pe)
            .into_iter()
            .filter(|g| kind(h5, &format!("{pe}/{g}")).as_deref() == Some("PoseEstimationSeries"))
            .collect();
        if series.is_empty() {
            return Err(h5.fail(&pe, "PoseEstimation has no PoseEstimationSeries"));
        }
        let order = node_order(h5, &pe);
        let mut names: Vec<String> = order
            .iter()
            .filter(|n| series.contains(n))
            .cloned()
            .collect();
        let rest: Vec<String> = series
            .iter()
            .filter(|s| !names.contains(s))
            .cloned()
            .collect();
        names.extend(rest);
        let mut columns = Vec::with_capacity(names.len());
        let mut times: Option<Vec<f64>> = None;
        for name in &names {
            let path = format!("{pe}/{name}/data");
            let data = h5.array(&path)?;
            let [n, d] = data.shape[..] else {
                return Err(h5.fail(
                    &path,
                    format!("shape {:?} is not (frames, 2 or 3)", data.shape),
                ));
            };
            if !(2..=3).contains(&d) {
                return Err(h5.fail(&path, format!("has {d} coordinates per frame, not 2 or 3")));
            }
            let conversion = h5
                .attr_f64(&path, "conversion")
                .filter(|c| c.is_finite() && *c != 0.0)
                .unwrap_or(1.0);
            let unit = h5.attr_string(&path, "unit").map(|u| unit_name(&u));
            if let (Some(a), Some(b)) = (&units, &unit) {
                if a != b {
                    return Err(h5.fail(
                        &path,
                        format!("unit `{b}` differs from the `{a}` of other series"),
                    ));
                }
            }
            units = units.or(unit);
            if times.is_none() {
                times = Some(series_times(h5, &format!("{pe}/{name}"), n, &mut fps)?);
            }
            if let Some(&(first, _)) = columns.first() {
                if first != n {
                    return Err(h5.fail(&path, format!("has {n} frames, the first series {first}")));
                }
            }
            let xy: Vec<f64> = data
                .data
                .chunks_exact(d)
                .flat_map(|r| [r[0] * conversion, r[1] * conversion])
                .collect();
            columns.push((n, xy));
        }
        let n = columns[0].0;
        let times = times.unwrap_or_default();
        let mut frames = Vec::with_capacity(n);
        for k in 0..n {
            let points = columns
                .iter()
                .map(|(_, xy)| point(h5, &pe, xy[2 * k], xy[2 * k + 1]))
                .collect::<Result<_>>()?;
            frames.push(frame(
                k as f64,
                times.get(k).copied().filter(|t| t.is_finite()),
                k,
                points,
            ));
        }
        let label = pe.rsplit('/').next().unwrap_or("");
        trials.push(trial(h5, Some(label), frames));
        match &nodes_all {
            None => nodes_all = Some(names),
            Some(prev) if *prev != names => nodes_all = Some(Vec::new()),
            _ => {}
        }
    }
    Ok(Pose {
        trials,
        units,
        fps,
        nodes: nodes_all.filter(|n| !n.is_empty()),
        dropped_low_likelihood: 0,
    })
}

/// Times (s) of the `n` frames of a series: `timestamps`, or `starting_time` + k / `rate`.
fn series_times(h5: &H5, series: &str, n: usize, fps: &mut Option<f64>) -> Result<Vec<f64>> {
    let ts = format!("{series}/timestamps");
    if h5.has(&ts) {
        let t = h5.array(&ts)?;
        if t.data.len() != n {
            return Err(h5.fail(&ts, format!("has {} times for {n} frames", t.data.len())));
        }
        return Ok(t.data);
    }
    let st = format!("{series}/starting_time");
    if h5.has(&st) {
        let start = h5.array(&st)?.data.first().copied().unwrap_or(0.0);
        if let Some(r) = rate(h5.attr_f64(&st, "rate")) {
            *fps = Some(r);
            return Ok((0..n).map(|k| start + k as f64 / r).collect());
        }
    }
    Ok(Vec::new())
}
