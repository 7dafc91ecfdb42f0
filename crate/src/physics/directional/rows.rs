//! The directional field in bands of rows, so that a pool of workers can sample it as it
//! samples the linear connection (page `www/pool.js`): `DirectionalField::sampled_rows` are
//! the rows solved (from the centre up for a mirror-symmetric swimmer), each worker runs
//! `DirectionalField::sample_rows` ([`sample`] here) on a band of them, and
//! `DirectionalField::from_rows` ([`join`]) joins the bands (in any order) into the field, bit for
//! bit the one of `DirectionalField::sample_from` (which is the one-band case: every row is swept
//! from its own centre, so a row's solves do not depend on the other rows). What is solved is a
//! [`Plan`], checked by the parent.
//!
//! Layout of a band's `values`: row-major over (i, j, k, r), (end − start) · m · K · 3 numbers,
//! i the w₁ index in `start..end`, j the w₂ index, k the direction, r = x, y, θ; NaN at a node
//! whose solves failed beyond repair. Units: ξ̂ in BL and rad per unit of shape change.

use super::origin::Origin;
use super::repair::repair;
use crate::error::{Error, Result};
use crate::physics::branches;
use crate::physics::model::Swimmer;
use crate::physics::solve::SolverStats;
use crate::shape::grid::Grid;
use std::ops::Range;

/// Rows `rows` of the directional field (module doc for the layout of `values`).
#[derive(Debug, Clone, PartialEq)]
pub struct DirectionalRows {
    /// The w₁ indices of the band.
    pub rows: Range<usize>,
    /// ξ̂ at every node and direction of the band.
    pub values: Vec<f64>,
    /// Directions of the band that failed and were filled in φ.
    pub filled: usize,
}

/// What a field of `swimmer` solves: linear or K directions from `origin`.
pub(super) struct Plan {
    pub(super) linear: bool,
    pub(super) origin: Origin,
    pub(super) count: usize,
    /// Rows from the centre up, the others their mirror images.
    pub(super) symmetric: bool,
}

impl Plan {
    /// The unit shape velocities solved at α.
    pub(super) fn dirs(&self, alpha: [f64; 2]) -> Vec<[f64; 2]> {
        if self.linear {
            vec![[1.0, 0.0], [0.0, 1.0]]
        } else {
            let o = self.origin.angle(alpha);
            (0..self.count)
                .map(|d| direction(d, self.count, o))
                .collect()
        }
    }

    /// The rows solved on an m × m grid.
    pub(super) fn rows(&self, m: usize) -> Range<usize> {
        if self.symmetric {
            m / 2..m
        } else {
            0..m
        }
    }
}

/// The unit shape velocity of direction k of K from the origin φ₀.
pub(super) fn direction(k: usize, count: usize, origin: f64) -> [f64; 2] {
    let phi = origin + std::f64::consts::TAU * k as f64 / count as f64;
    [phi.cos(), phi.sin()]
}

/// The band `rows` of the field that `plan` solves on `grid`, its solves counted in `stats`.
pub(super) fn sample(
    swimmer: &Swimmer,
    grid: &Grid,
    plan: &Plan,
    rows: Range<usize>,
    stats: &mut SolverStats,
) -> Result<DirectionalRows> {
    let (m, axis) = (grid.m(), grid.axis());
    let solved = plan.rows(m);
    if rows.start > rows.end || rows.start < solved.start || rows.end > solved.end {
        return Err(Error::param(
            "rows",
            format!(
                "{}..{} is not within the solved rows {}..{}",
                rows.start, rows.end, solved.start, solved.end
            ),
        ));
    }
    let count = plan.count;
    let dirs = |alpha: [f64; 2]| plan.dirs(alpha);
    let mut values = vec![f64::NAN; rows.len() * m * count * 3];
    let mut filled = 0;
    for (b, i) in rows.clone().enumerate() {
        let row = branches::sweep_row(swimmer, &axis, axis[i], &dirs, stats)?;
        for (j, node) in row.iter().enumerate() {
            let at = (b * m + j) * count * 3;
            let out = &mut values[at..at + count * 3];
            if node.converged {
                out.copy_from_slice(node.xis.as_flattened());
                continue;
            }
            let near = (0..m)
                .filter(|&k| row[k].converged)
                .min_by_key(|&k| k.abs_diff(j));
            let guesses = near.map_or(&[][..], |k| row[k].xis.as_slice());
            let alpha = [axis[i], axis[j]];
            if let Some((xis, n)) = repair(swimmer, alpha, &dirs(alpha), guesses, stats)? {
                out.copy_from_slice(xis.as_flattened());
                filled += n;
            }
        }
    }
    Ok(DirectionalRows {
        rows,
        values,
        filled,
    })
}

/// `bands` that cover the rows `plan` solves once each (any order) as `values[n][k]` over the
/// whole grid (NaN on the mirror rows) and the directions they filled.
pub(super) fn join(
    plan: &Plan,
    grid: &Grid,
    bands: &[DirectionalRows],
) -> Result<(Vec<Vec<[f64; 3]>>, usize)> {
    let (m, count) = (grid.m(), plan.count);
    let solved = plan.rows(m);
    let mut values = vec![vec![[f64::NAN; 3]; count]; m * m];
    let mut seen = vec![false; m];
    let mut filled = 0;
    for band in bands {
        let bad = |why: &str| {
            Error::param(
                "bands",
                format!("band {}..{}: {why}", band.rows.start, band.rows.end),
            )
        };
        if band.rows.start < solved.start || band.rows.end > solved.end {
            return Err(bad("outside the solved rows"));
        }
        if band.values.len() != band.rows.len() * m * count * 3 {
            return Err(bad(&format!(
                "{} values, expected rows × {m} × {count} × 3",
                band.values.len()
            )));
        }
        for (b, i) in band.rows.clone().enumerate() {
            if std::mem::replace(&mut seen[i], true) {
                return Err(bad(&format!("row {i} given twice")));
            }
            for j in 0..m {
                let at = (b * m + j) * count * 3;
                for (d, x) in values[i * m + j].iter_mut().enumerate() {
                    x.copy_from_slice(&band.values[at + 3 * d..at + 3 * d + 3]);
                }
            }
        }
        filled += band.filled;
    }
    if let Some(i) = solved.clone().find(|&i| !seen[i]) {
        return Err(Error::param("bands", format!("row {i} is missing")));
    }
    Ok((values, filled))
}
