//! The checked sampling of the connection: the failed nodes (refused when most of the grid)
//! and the ambiguous ones, where the force balance has another solution than the branch the
//! continuation of [`crate::physics::branches`] followed ([`SampleReport`]).
//!
//! **Ambiguous nodes.** Every [`PROBE`]-th node along both axes is also solved from the viscous
//! start; where that converges to a different ξ (relative difference above
//! [`BRANCH_TOLERANCE`]), the node is ambiguous, and its neighbours within two nodes are checked
//! the same way, flooding the whole ambiguous region. Isolated ambiguous nodes between probes
//! are not found (a documented limit: the probes cost 1/[`PROBE`]² of a cold sweep). Which of
//! the solutions an ambiguous node continues depends on the starts: the secant predictor moved
//! 14 of the 441 nodes of sidewinding at n = 1.5 (21 × 21 over ±8) to another solution, every
//! one of them flagged ambiguous before or after (54 → 56 flagged, the same 2 failed). The
//! flood runs in rounds ([`Flood`]) so that a worker pool can do its cold solves (bare
//! sidewinding at n = 1.5, 21 × 21 over ±12: 148 cold nodes in 4 rounds besides the 36 probes).
//!

use crate::error::{Error, Result};
use crate::physics::branches::{cold_probes, Probe, PROBE};
use crate::physics::connection::ConnectionField;
use crate::physics::mirror;
use crate::physics::model::Swimmer;
use crate::physics::solve::SolverStats;
use crate::shape::grid::Grid;
use serde::Serialize;

/// Relative difference of ξ above which two converged solutions are different branches (the
/// solves converge to a force residual of 10⁻¹⁰, so converged copies of one solution agree
/// to ~10⁻⁸).
pub const BRANCH_TOLERANCE: f64 = 1e-5;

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
        probes: &[Probe],
        stats: &mut SolverStats,
    ) -> Result<(Self, SampleReport)> {
        let failed = self.failed_nodes(swimmer)?;
        let ambiguous = find_ambiguous(swimmer, &self, probes, stats)?;
        Ok((self, SampleReport { failed, ambiguous }))
    }
}

/// The ambiguity search over an assembled field, in rounds so that its cold solves can run
/// anywhere (a worker pool): every round checks the queued nodes whose cold solve is known,
/// queues the neighbours (within two nodes) of those found ambiguous, and names the nodes it
/// still needs ([`Flood::pending`]); their cold solves come back through [`Flood::feed`].
/// The probe nodes (every 4th along both axes of the sampled rows, and their mirror images)
/// seed the queue, with the cold solves computed with the rows (`ConnectionRows::probes`). The
/// result does not depend on the rounds or the order: a node is checked once, by its own cold
/// solve (or its image node's, [`crate::physics::mirror`]), and it is checked if and only if it
/// is a probe node or a neighbour of an ambiguous one.
pub struct Flood {
    m: usize,
    /// The sampled rows ([`mirror::sampled_rows`]): a node outside them takes the mirror image
    /// of its image node's cold solve.
    sampled: std::ops::Range<usize>,
    known: std::collections::HashMap<usize, Probe>,
    checked: Vec<bool>,
    queue: Vec<usize>,
    ambiguous: Vec<usize>,
}

impl Flood {
    /// The search over `field` seeded with the rows' `probes` (none for linear laws, which have
    /// one solution).
    pub fn new(swimmer: &Swimmer, field: &ConnectionField, probes: &[Probe]) -> Flood {
        let m = field.grid().m();
        let sampled = mirror::sampled_rows(swimmer, m);
        let on_lattice = |n: usize| (n / m).is_multiple_of(PROBE) && (n % m).is_multiple_of(PROBE);
        let queue = if swimmer.law().is_linear() {
            Vec::new()
        } else {
            (0..m * m)
                .filter(|&n| on_lattice(mirror::source_node(&sampled, m, n)))
                .collect()
        };
        let known = probes.iter().map(|p| (p.node, *p)).collect();
        Flood {
            m,
            sampled,
            known,
            checked: vec![false; m * m],
            queue,
            ambiguous: Vec::new(),
        }
    }

    /// A at node `n` from the viscous start, and whether that failed, if known: its own cold
    /// solve, or the mirror image of its image node's.
    fn cold(&self, n: usize) -> Option<([f64; 6], bool)> {
        let source = mirror::source_node(&self.sampled, self.m, n);
        let probe = self.known.get(&source)?;
        let mut a = probe.a;
        if source != n {
            mirror::mirror_entries(&mut a);
        }
        Some((a, probe.failed))
    }

    /// Checks every queued node whose cold solve is known; returns the queued nodes still
    /// without one (increasing, no repeats), empty once the search is complete.
    pub fn pending(&mut self, field: &ConnectionField) -> Vec<usize> {
        let m = self.m;
        let at = |n: usize| [0, 1, 2, 3, 4, 5].map(|e| field.entries[e / 2][e % 2].values()[n]);
        let mut need = std::collections::BTreeSet::new();
        let mut waiting = Vec::new();
        while let Some(n) = self.queue.pop() {
            let here = at(n);
            if self.checked[n] || here.iter().any(|v| v.is_nan()) {
                continue;
            }
            let Some((cold, failed)) = self.cold(n) else {
                need.insert(mirror::source_node(&self.sampled, m, n));
                waiting.push(n);
                continue;
            };
            self.checked[n] = true;
            if failed || !differ(&cold, &here) {
                continue;
            }
            self.ambiguous.push(n);
            let (i, j) = ((n / m) as isize, (n % m) as isize);
            for (a, b) in (-2..=2).flat_map(|di| (-2..=2).map(move |dj| (i + di, j + dj))) {
                if (0..m as isize).contains(&a) && (0..m as isize).contains(&b) {
                    self.queue.push(a as usize * m + b as usize);
                }
            }
        }
        self.queue.extend(waiting.iter().rev());
        need.into_iter().collect()
    }

    /// Hands back cold solves ([`cold_probes`]) of pending nodes.
    pub fn feed(&mut self, probes: &[Probe]) -> Result<()> {
        for p in probes {
            if p.node >= self.m * self.m {
                return Err(Error::param(
                    "probes",
                    format!("node {} is not on a {m} × {m} grid", p.node, m = self.m),
                ));
            }
            self.known.insert(p.node, *p);
        }
        Ok(())
    }

    /// The ambiguous nodes (row-major, increasing); refused while nodes are pending.
    pub fn finish(mut self, field: &ConnectionField) -> Result<Vec<usize>> {
        let left = self.pending(field);
        if !left.is_empty() {
            return Err(Error::param(
                "probes",
                format!(
                    "{} nodes of the ambiguity search have no cold solve",
                    left.len()
                ),
            ));
        }
        self.ambiguous.sort_unstable();
        Ok(self.ambiguous)
    }
}

/// The whole ambiguity search in this thread: [`Flood`] with its cold solves done here.
pub(crate) fn find_ambiguous(
    swimmer: &Swimmer,
    field: &ConnectionField,
    probes: &[Probe],
    stats: &mut SolverStats,
) -> Result<Vec<usize>> {
    let axis = field.grid().axis();
    let mut flood = Flood::new(swimmer, field, probes);
    loop {
        let need = flood.pending(field);
        if need.is_empty() {
            return flood.finish(field);
        }
        flood.feed(&cold_probes(swimmer, &axis, &need, stats)?)?;
    }
}

/// True when two connections at one node belong to different branches.
fn differ(a: &[f64; 6], b: &[f64; 6]) -> bool {
    let scale = a
        .iter()
        .chain(b)
        .fold(0.0f64, |s, v| s.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
        > BRANCH_TOLERANCE * scale
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::ModelParams;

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
}
