//! The local connection A(α): body velocity per unit shape velocity, ξ = A(α) α̇.
//!
//! Main text Eq. "ξ = A(α) α̇" (Rieser, Chong et al. 2024; Hatton & Choset 2013). A is 3 × 2:
//! rows x, y, θ (BL and rad per unit of w), columns w1, w2. For linear force laws the columns
//! are exactly ξ(α, e₁) and ξ(α, e₂). For nonlinear (rate-independent) laws, as in the SI, A is
//! the least-squares fit of ξ against α̇ over K unit directions α̇_k = (cos φ_k, sin φ_k),
//! φ_k = 2πk/K; because Σ α̇_k α̇_kᵀ = (K/2) I, the fit is A = (2/K) Σ ξ_k α̇_kᵀ. The relative
//! residual √(Σ|ξ_k − Aα̇_k|² / Σ|ξ_k|²) tests the paper's linearity ansatz (Figs. S1–S4).
//!
//! [`ConnectionField`] samples A on a [`Grid`]: six [`ScalarField`]s, `entries[row][col]`.

use crate::error::{Error, Result};
use crate::physics::branches;
use crate::physics::mirror;
use crate::physics::model::Swimmer;
use crate::physics::solve::{solve, SolverStats};
use crate::shape::grid::{Grid, ScalarField};
use serde::Serialize;
use std::f64::consts::TAU;

/// A at one shape, with the regression residual (0 for linear laws).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LocalConnection {
    /// Rows x, y, θ; columns w1, w2.
    #[serde(rename = "A")]
    pub a: [[f64; 2]; 3],
    /// Relative residual of the linear fit.
    pub residual: f64,
}

/// The shape-velocity directions A is fitted on: e₁, e₂ for linear laws, else the K unit
/// vectors (cos φ_k, sin φ_k).
pub(crate) fn directions(swimmer: &Swimmer) -> Vec<[f64; 2]> {
    if swimmer.law().is_linear() {
        return vec![[1.0, 0.0], [0.0, 1.0]];
    }
    let k = swimmer.directions();
    (0..k)
        .map(|d| {
            let phi = TAU * d as f64 / k as f64;
            [phi.cos(), phi.sin()]
        })
        .collect()
}

/// ξ for every direction at one shape, and whether every solve converged.
pub(crate) struct NodeSolve {
    pub(crate) xis: Vec<[f64; 3]>,
    pub(crate) converged: bool,
}

/// Solves every direction at `alpha`, Newton started from each of `starts` in turn (guesses for
/// every direction from neighbouring shapes, best first) before the viscous start. For an odd
/// law with an even K, direction k + K/2 is −(direction k), so ξ_{k+K/2} = −ξ_k exactly and
/// only the first half is solved.
pub(crate) fn solve_node(
    swimmer: &Swimmer,
    alpha: [f64; 2],
    dirs: &[[f64; 2]],
    starts: &[Vec<[f64; 3]>],
    stats: &mut SolverStats,
) -> Result<NodeSolve> {
    let posture = swimmer.posture(alpha)?;
    let ctx = swimmer.contact(alpha, &posture)?;
    let law = swimmer.law();
    let k = dirs.len();
    let solved = if law.is_odd() && !law.is_linear() && k % 2 == 0 {
        k / 2
    } else {
        k
    };
    let mut xis = Vec::with_capacity(k);
    let mut converged = true;
    for (d, &dir) in dirs.iter().enumerate().take(solved) {
        let guesses: Vec<[f64; 3]> = starts.iter().filter_map(|s| s.get(d).copied()).collect();
        let s = solve(law, &posture, &ctx, dir, &guesses, stats)?;
        converged &= s.converged;
        xis.push(s.xi);
    }
    for d in solved..k {
        let xi = xis[d - solved];
        xis.push([-xi[0], -xi[1], -xi[2]]);
    }
    Ok(NodeSolve { xis, converged })
}

/// The least-squares A = (2/K) Σ ξ_k α̇_kᵀ and its relative residual (exact columns for the
/// two unit directions of a linear law).
fn fit(linear: bool, dirs: &[[f64; 2]], xis: &[[f64; 3]]) -> LocalConnection {
    if linear {
        let a = [0, 1, 2].map(|r| [xis[0][r], xis[1][r]]);
        return LocalConnection { a, residual: 0.0 };
    }
    let k = dirs.len() as f64;
    let mut a = [[0.0; 2]; 3];
    for (dir, xi) in dirs.iter().zip(xis) {
        for r in 0..3 {
            for c in 0..2 {
                a[r][c] += 2.0 / k * xi[r] * dir[c];
            }
        }
    }
    let (mut err, mut norm) = (0.0, 0.0);
    for (dir, xi) in dirs.iter().zip(xis) {
        for r in 0..3 {
            let fit = a[r][0] * dir[0] + a[r][1] * dir[1];
            err += (xi[r] - fit).powi(2);
            norm += xi[r].powi(2);
        }
    }
    let residual = if norm > 0.0 { (err / norm).sqrt() } else { 0.0 };
    LocalConnection { a, residual }
}

/// Computes A(α). Where a solve failed (counted in `stats`), A and the residual are NaN: a
/// viscous fallback is never passed off as the law's connection.
pub fn local_connection(
    swimmer: &Swimmer,
    alpha: [f64; 2],
    stats: &mut SolverStats,
) -> Result<LocalConnection> {
    let dirs = directions(swimmer);
    let node = solve_node(swimmer, alpha, &dirs, &[], stats)?;
    if !node.converged {
        return Ok(LocalConnection {
            a: [[f64::NAN; 2]; 3],
            residual: f64::NAN,
        });
    }
    Ok(fit(swimmer.law().is_linear(), &dirs, &node.xis))
}

/// A sampled on every node of a grid. Nodes where a solve failed are NaN in every entry (the
/// mask, see [`ConnectionField::masked`]).
#[derive(Debug, Clone)]
pub struct ConnectionField {
    /// `entries[row][col]`: row x, y, θ; column w1, w2.
    pub entries: [[ScalarField; 2]; 3],
    /// Regression residual at every node.
    pub residual: ScalarField,
}

/// Which nodes of a sampled grid failed and which have a second solution (row-major indices
/// `i * m + j`, i the w1 index).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct SampleReport {
    /// Nodes where some direction did not converge (masked: NaN in the field).
    pub failed: Vec<usize>,
    /// Nodes where Newton from the viscous start converges to another solution than the
    /// continuation from the neighbouring node (the field keeps the continued branch).
    pub ambiguous: Vec<usize>,
}

/// A on a band of grid rows: the unit of work of a worker pool.
///
/// Layout: row-major over (i, j, entry) for i in `rows`, j in 0..m, with the seven entries
/// A_x,w1, A_x,w2, A_y,w1, A_y,w2, A_θ,w1, A_θ,w2, residual ([`ConnectionRows::ENTRIES`]).
/// Every row is computed independently of the others, so bands assembled with
/// [`ConnectionField::from_rows`] equal the serial [`ConnectionField::sample`] bit for bit.
#[derive(Debug, Clone, PartialEq)]
pub struct ConnectionRows {
    /// The grid rows (w₁ indices) covered.
    pub rows: std::ops::Range<usize>,
    /// `rows.len() × m × 7` values.
    pub values: Vec<f64>,
    /// The ambiguity probes of these rows: cold solves computed with the rows so that a pool
    /// spreads them too ([`branches::Probe`]).
    pub probes: Vec<branches::Probe>,
}

impl ConnectionRows {
    /// Values per node.
    pub const ENTRIES: usize = 7;
}

impl ConnectionField {
    /// Samples A on `grid`, calling `progress(done, total)` after every grid row.
    pub fn sample(
        swimmer: &Swimmer,
        grid: Grid,
        stats: &mut SolverStats,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Self> {
        Ok(Self::sample_with_report(swimmer, grid, stats, progress)?.0)
    }

    /// [`ConnectionField::sample`] with the list of failed and ambiguous nodes. Refuses a grid
    /// where most nodes fail (see `crate::physics::branches`).
    pub fn sample_with_report(
        swimmer: &Swimmer,
        grid: Grid,
        stats: &mut SolverStats,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<(Self, SampleReport)> {
        let rows = Self::sample_rows(
            swimmer,
            &grid,
            mirror::sampled_rows(swimmer, grid.m()),
            stats,
            progress,
        )?;
        let probes = rows.probes.clone();
        Self::from_rows(swimmer, grid, &[rows])?.checked(swimmer, &probes, stats)
    }

    /// The checks every assembled field gets, serial or from a worker pool's bands (so both
    /// give the same result and the same solver counts): the refusal of a mostly failed grid,
    /// and the search for ambiguous nodes (from the bands' `probes`, see `ConnectionRows`).
    pub fn checked(
        self,
        swimmer: &Swimmer,
        probes: &[branches::Probe],
        stats: &mut SolverStats,
    ) -> Result<(Self, SampleReport)> {
        let failed = self.failed_nodes(swimmer)?;
        let ambiguous = branches::find_ambiguous(swimmer, &self, probes, stats)?;
        Ok((self, SampleReport { failed, ambiguous }))
    }

    /// The masked nodes of [`ConnectionField::checked`]'s report, refused when they are most
    /// of the grid (with the parameter most likely at fault).
    pub fn failed_nodes(&self, swimmer: &Swimmer) -> Result<Vec<usize>> {
        let m = self.grid().m();
        let failed = self.masked();
        if 2 * failed.len() > m * m {
            return Err(branches::refusal(swimmer, failed.len(), m * m));
        }
        Ok(failed)
    }

    /// Samples A on the grid rows `rows` (w₁ indices), calling `progress(done, rows.len())`
    /// after every row. Each row is solved by continuation from its centre
    /// (`branches::sweep_row`), independently of the other rows; failed nodes are NaN.
    pub fn sample_rows(
        swimmer: &Swimmer,
        grid: &Grid,
        rows: std::ops::Range<usize>,
        stats: &mut SolverStats,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<ConnectionRows> {
        let axis = grid.axis();
        let m = grid.m();
        if rows.start > rows.end || rows.end > m {
            return Err(Error::param(
                "rows",
                format!("{rows:?} is not a range of rows of a {m}-node grid"),
            ));
        }
        let dirs = directions(swimmer);
        let linear = swimmer.law().is_linear();
        let mut values = Vec::with_capacity(rows.len() * m * ConnectionRows::ENTRIES);
        let mut probes = Vec::new();
        for (done, i) in rows.clone().enumerate() {
            let row = branches::sweep_row(swimmer, &axis, axis[i], &dirs, stats)?;
            probes.extend(branches::probes_of_row(swimmer, &axis, i, &row, stats)?);
            for node in row {
                if node.converged {
                    let lc = fit(linear, &dirs, &node.xis);
                    values.extend(lc.a.iter().flatten());
                    values.push(lc.residual);
                } else {
                    values.extend([f64::NAN; ConnectionRows::ENTRIES]);
                }
            }
            progress(done + 1, rows.len());
        }
        Ok(ConnectionRows {
            rows,
            values,
            probes,
        })
    }

    /// Assembles bands of rows that together cover the sampled rows of `grid` once
    /// ([`mirror::sampled_rows`]: all rows, or for a mirror-symmetric swimmer those from the
    /// centre up, whose images fill the others).
    pub fn from_rows(swimmer: &Swimmer, grid: Grid, bands: &[ConnectionRows]) -> Result<Self> {
        let m = grid.m();
        let e = ConnectionRows::ENTRIES;
        let sampled = mirror::sampled_rows(swimmer, m);
        let mut values = vec![vec![f64::NAN; m * m]; e];
        let mut covered = vec![false; m];
        for band in bands {
            if band.rows.end > m || band.values.len() != band.rows.len() * m * e {
                return Err(Error::param(
                    "rows",
                    format!(
                        "a band of rows {:?} does not fit a {m}-node grid",
                        band.rows
                    ),
                ));
            }
            if band.rows.start < sampled.start {
                let i = band.rows.start;
                return Err(Error::param("rows", format!("grid row {i} is the mirror image of row {}: this model samples rows {sampled:?}", m - 1 - i)));
            }
            for (k, node) in band.values.chunks_exact(e).enumerate() {
                let (i, j) = (band.rows.start + k / m, k % m);
                if j == 0 && std::mem::replace(&mut covered[i], true) {
                    return Err(Error::param("rows", format!("grid row {i} is given twice")));
                }
                for (c, &v) in node.iter().enumerate() {
                    values[c][i * m + j] = v;
                }
            }
        }
        if let Some(i) = sampled.clone().find(|&i| !covered[i]) {
            return Err(Error::param("rows", format!("grid row {i} is missing")));
        }
        for n in 0..sampled.start * m {
            let source = mirror::mirror_node(m, n);
            let mut node: Vec<f64> = values.iter().map(|v| v[source]).collect();
            mirror::mirror_entries(&mut node);
            for (c, v) in node.into_iter().enumerate() {
                values[c][n] = v;
            }
        }
        let fields: Vec<ScalarField> = values
            .into_iter()
            .map(|v| ScalarField::new(grid, v))
            .collect::<Result<_>>()?;
        let [xw1, xw2, yw1, yw2, tw1, tw2, residual]: [ScalarField; 7] = fields
            .try_into()
            .map_err(|_| Error::Internal("connection field count".into()))?;
        Ok(ConnectionField {
            entries: [[xw1, xw2], [yw1, yw2], [tw1, tw2]],
            residual,
        })
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        self.entries[0][0].grid()
    }

    /// Row-major indices of the masked (NaN) nodes.
    pub fn masked(&self) -> Vec<usize> {
        let e = &self.entries;
        (0..e[0][0].values().len())
            .filter(|&k| e.iter().flatten().any(|f| f.values()[k].is_nan()))
            .collect()
    }

    /// Interpolated A at any shape in the grid.
    pub fn at(&self, alpha: [f64; 2]) -> [[f64; 2]; 3] {
        let e = &self.entries;
        [0, 1, 2].map(|r| [e[r][0].at(alpha), e[r][1].at(alpha)])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::ModelParams;

    #[test]
    fn straight_body_connection_has_no_net_drive() {
        // At α = 0 the body is straight; bending it along either mode produces only lateral
        // and rotational recoil, never forward thrust (the x row vanishes by symmetry).
        let s = ModelParams {
            drag_ratio: Some(2.0),
            ..Default::default()
        }
        .build()
        .unwrap();
        let mut st = SolverStats::default();
        let lc = local_connection(&s, [0.0, 0.0], &mut st).unwrap();
        assert!(
            lc.a[0][0].abs() < 1e-12 && lc.a[0][1].abs() < 1e-12,
            "{:?}",
            lc.a
        );
        assert_eq!(st.solves, 2);
    }

    #[test]
    fn bands_of_rows_assemble_to_the_serial_field_bit_for_bit() {
        let s = ModelParams {
            drag_ratio: Some(1.7),
            ..Default::default()
        }
        .build()
        .unwrap();
        let grid = Grid::symmetric(7.0, 9).unwrap();
        let mut st = SolverStats::default();
        let serial = ConnectionField::sample(&s, grid, &mut st, &mut |_, _| {}).unwrap();
        // Viscous drag has no handedness: rows 4..9 are sampled, 0..4 are their images.
        let bands: Vec<_> = [6..9, 4..6, 0..4]
            .into_iter()
            .map(|r| ConnectionField::sample_rows(&s, &grid, r, &mut st, &mut |_, _| {}).unwrap())
            .collect();
        let pooled = ConnectionField::from_rows(&s, grid, &bands[..2]).unwrap();
        for (a, b) in serial
            .entries
            .iter()
            .flatten()
            .zip(pooled.entries.iter().flatten())
        {
            assert!(a
                .values()
                .iter()
                .zip(b.values())
                .all(|(x, y)| x.to_bits() == y.to_bits()));
        }
        assert!(
            ConnectionField::from_rows(&s, grid, &bands[..1]).is_err(),
            "a missing row is refused"
        );
        assert!(
            ConnectionField::from_rows(&s, grid, &bands).is_err(),
            "an image row is refused"
        );
        assert!(
            ConnectionField::from_rows(&s, grid, &[bands[0].clone(), bands[0].clone()]).is_err()
        );
    }

    #[test]
    fn connection_is_linear_in_shape_velocity_for_viscous_drag() {
        let s = ModelParams {
            drag_ratio: Some(1.5),
            ..Default::default()
        }
        .build()
        .unwrap();
        let mut st = SolverStats::default();
        let alpha = [3.0, -4.0];
        let lc = local_connection(&s, alpha, &mut st).unwrap();
        let xi = s.body_velocity(alpha, [0.6, -0.8], &mut st).unwrap();
        for (row, v) in lc.a.iter().zip(xi) {
            assert!((row[0] * 0.6 - row[1] * 0.8 - v).abs() < 1e-12);
        }
    }
}
