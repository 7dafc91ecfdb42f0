//! DeepLabCut `.h5`: the pandas DataFrame that DeepLabCut saves with
//! `to_hdf(key="df_with_missing", format="table")`, i.e. a PyTables table
//! `/df_with_missing/table` with one record per frame: the field `index` (the frame number,
//! or the image path for labelled data) and the float block(s) `values_block_k`, one value per
//! column. The column labels are pickles (protocol 0, read by [`super::pickle`]) in the
//! table's attributes `values_block_k_kind`: one tuple per column, (scorer, body part,
//! coordinate) or, in multi-animal projects, (scorer, individual, body part, coordinate).
//!
//! Same output as the CSV reader ([`crate::kinematics::midline::dlc`]), so that a file and its
//! CSV export give the same trials: one trial per individual, its body parts in column order
//! head to tail, the individual `single` skipped when others exist, the frame number the
//! integer index or else the row's 0-based position, a point missing when x or y is NaN or
//! its likelihood is below `min_likelihood`. Lengths are pixels.

use super::file::H5;
use super::pickle::{self, Value};
use super::{frame, point, trial, Pose};
use crate::error::Result;
use crate::kinematics::midline::dlc::{all_nan, out_of_range, shared_nodes, UNIQUE_INDIVIDUAL};

/// The table of a DeepLabCut file: `/df_with_missing/table`, or the `table` of another top
/// group written by pandas with column labels (`values_block_0_kind`).
pub fn table_path(h5: &H5) -> Option<String> {
    let std = "/df_with_missing/table";
    if h5.has(std) {
        return Some(std.to_string());
    }
    h5.child_groups("/")
        .into_iter()
        .map(|g| format!("/{g}/table"))
        .find(|p| h5.has(p) && h5.attr_string(p, "values_block_0_kind").is_some())
}

/// A body part and the columns of its x, y and likelihood (`None` where absent).
type Part = (String, [Option<usize>; 3]);

/// One column's place: its block, its position in the block, and its labels.
struct Column {
    block: usize,
    pos: usize,
    individual: String,
    part: String,
    coord: String,
}

fn labels(h5: &H5, path: &str, attr: &str) -> Result<Vec<Vec<String>>> {
    let text = h5.attr_string(path, attr).ok_or_else(|| {
        h5.fail(
            path,
            format!("attribute `{attr}` (the column labels) is missing"),
        )
    })?;
    let value = pickle::decode(text.as_bytes())
        .map_err(|e| h5.fail(path, format!("attribute `{attr}`: {e}")))?;
    let Value::List(cols) = value else {
        return Err(h5.fail(
            path,
            format!("attribute `{attr}` is not a list of column labels"),
        ));
    };
    cols.into_iter()
        .map(|c| match c {
            Value::List(parts) => parts
                .into_iter()
                .map(|p| match p {
                    Value::Str(s) => Ok(s),
                    Value::Int(i) => Ok(i.to_string()),
                    _ => Err(h5.fail(
                        path,
                        format!("attribute `{attr}`: a column label is not text"),
                    )),
                })
                .collect(),
            Value::Str(s) => Ok(vec![s]),
            _ => Err(h5.fail(
                path,
                format!("attribute `{attr}`: a column label is not a tuple"),
            )),
        })
        .collect()
}

/// Reads the DeepLabCut table.
pub fn read(h5: &H5, min_likelihood: f64) -> Result<Pose> {
    let path = table_path(h5).ok_or_else(|| h5.fail("/df_with_missing/table", "is missing"))?;
    let table = h5.table(&path)?;
    let mut blocks = Vec::new();
    let mut columns = Vec::new();
    for name in table
        .field_names()
        .iter()
        .filter(|n| n.starts_with("values_block_"))
    {
        let labels = labels(h5, &path, &format!("{name}_kind"))?;
        let (values, width) = table.block(h5, name)?;
        if labels.len() != width {
            return Err(h5.fail(
                &path,
                format!("{name} has {width} columns but {} labels", labels.len()),
            ));
        }
        for (pos, l) in labels.into_iter().enumerate() {
            let (individual, part, coord) = match l.as_slice() {
                [_, bp, c] => (String::new(), bp.clone(), c.clone()),
                [_, ind, bp, c] => (ind.clone(), bp.clone(), c.clone()),
                other => {
                    return Err(h5.fail(
                        &path,
                        format!(
                            "column label {other:?} is not (scorer, [individual,] bodypart, coord)"
                        ),
                    ))
                }
            };
            columns.push(Column {
                block: blocks.len(),
                pos,
                individual,
                part,
                coord,
            });
        }
        blocks.push((values, width));
    }
    if columns.is_empty() {
        return Err(h5.fail(&path, "has no value columns"));
    }
    // Individuals with their body parts, in column order.
    let mut inds: Vec<(String, Vec<Part>)> = Vec::new();
    for (c, col) in columns.iter().enumerate() {
        let slot = match col.coord.as_str() {
            "x" => 0,
            "y" => 1,
            "likelihood" => 2,
            other => {
                return Err(h5.fail(
                    &path,
                    format!("column coordinate `{other}` is not x, y or likelihood"),
                ))
            }
        };
        let i = match inds.iter().position(|i| i.0 == col.individual) {
            Some(i) => i,
            None => {
                inds.push((col.individual.clone(), Vec::new()));
                inds.len() - 1
            }
        };
        let parts = &mut inds[i].1;
        let p = match parts.iter().position(|p| p.0 == col.part) {
            Some(p) => p,
            None => {
                parts.push((col.part.clone(), [None; 3]));
                parts.len() - 1
            }
        };
        if parts[p].1[slot].replace(c).is_some() {
            return Err(h5.fail(
                &path,
                format!(
                    "body part `{}` repeats coordinate `{}`",
                    col.part, col.coord
                ),
            ));
        }
    }
    if inds.len() > 1 {
        inds.retain(|(ind, _)| ind != UNIQUE_INDIVIDUAL);
    }
    let index = if table.has("index") {
        table.column(h5, "index").ok()
    } else {
        None
    };
    let value = |row: usize, c: usize| -> f64 {
        let col = &columns[c];
        let (values, width) = &blocks[col.block];
        values
            .get(row * width + col.pos)
            .copied()
            .unwrap_or(f64::NAN)
    };
    let mut dropped = 0;
    // Likelihood values read, and those of them NaN.
    let mut likelihoods = (0usize, 0usize);
    let mut trials = Vec::with_capacity(inds.len());
    for (ind, parts) in &inds {
        let mut frames = Vec::with_capacity(table.rows);
        for row in 0..table.rows {
            let mut points = Vec::with_capacity(parts.len());
            for (bp, [x, y, l]) in parts {
                let (Some(x), Some(y)) = (x, y) else {
                    return Err(h5.fail(&path, format!("body part `{bp}` lacks x or y")));
                };
                let p = point(h5, &path, value(row, *x), value(row, *y))?;
                let l = match l {
                    Some(c) => {
                        let l = value(row, *c);
                        likelihoods.0 += 1;
                        if l.is_nan() {
                            likelihoods.1 += 1;
                        } else if !(0.0..=1.0).contains(&l) {
                            let why = out_of_range(bp, l);
                            return Err(h5.fail(&path, format!("row {row}: {why}")));
                        }
                        l
                    }
                    None => 1.0,
                };
                points.push(match p {
                    Some(_) if l.is_nan() => None,
                    Some(q) if l >= min_likelihood => Some(q),
                    Some(_) => {
                        dropped += 1;
                        None
                    }
                    None => None,
                });
            }
            let f = index
                .as_ref()
                .map(|i| i[row])
                .filter(|f| f.is_finite())
                .unwrap_or(row as f64);
            frames.push(frame(f, None, row, points));
        }
        trials.push(trial(h5, Some(ind), frames));
    }
    if likelihoods.0 > 0 && likelihoods.1 == likelihoods.0 {
        return Err(h5.fail(&path, all_nan(likelihoods.0)));
    }
    Ok(Pose {
        trials,
        units: Some("px".into()),
        fps: None,
        nodes: shared_nodes(inds.iter().map(|(_, p)| p.iter().map(|p| p.0.as_str()))),
        dropped_low_likelihood: dropped,
    })
}
