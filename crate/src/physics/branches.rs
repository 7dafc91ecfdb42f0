//! Sampling the connection on a grid by continuation: warm starts, failed and ambiguous nodes.
//!
//! Issue 11 (failed solves) and issue 10 (warm starts). Every grid row (fixed w1, i.e. a band
//! of the worker pool) is solved on its own, so bands stay bit-identical to the serial field:
//! the centre node (w1, w2 ≈ 0) from the viscous start, then outwards along w2 in both
//! directions, direction by direction, each node's Newton started from the secant
//! extrapolation of the two previous converged nodes (predictor–corrector continuation), and
//! from the previous node's solution itself if that fails. The secant start leaves a relative
//! force residual of 1–8 % where the previous solution left 20–60 %: one Newton iteration
//! fewer (measured, bare sidewinding 21 × 21 over ±8: 34 057 → 27 463 evaluations; the
//! presets' default grids: 10–14 % fewer; bench/RESULTS.md, session 7). Starting near the
//! answer saves iterations and, where the force balance has several solutions (the sidewinder
//! preset below w2 ≈ −4: multi-start Newton finds three for α̇ = ±e₂ at (w1, w2) =
//! (−1, −8.33)), follows the branch connected to the unambiguous centre line instead of
//! landing on a different one at every node (the checkerboard that cold starts from the
//! viscous solution gave). A swimmer without handedness sweeps only the rows from the centre
//! up; the others are their mirror images, and so are their cold solves
//! ([`crate::physics::mirror`]).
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
//! **Failed nodes** (no convergence from the warm start, the viscous start or the
//! ε-continuation of [`crate::physics::solve`]) are masked: NaN in every entry of the field,
//! listed in [`SampleReport::failed`]. A grid where more than half of the nodes fail is refused
//! with an error naming the parameter most likely at fault.

use crate::error::{Error, Result};
use crate::physics::connection::{local_connection, solve_node, ConnectionField, NodeSolve};
use crate::physics::mirror;
use crate::physics::model::Swimmer;
use crate::physics::rft::NodeContext;
use crate::physics::solve::SolverStats;

/// Spacing (nodes) of the ambiguity probes.
pub const PROBE: usize = 4;
/// Relative difference of ξ above which two converged solutions are different branches (the
/// solves converge to a force residual of 10⁻¹⁰, so converged copies of one solution agree
/// to ~10⁻⁸).
pub const BRANCH_TOLERANCE: f64 = 1e-5;

/// The nodes of one grid row at w1, solved by continuation from the row's centre.
pub(crate) fn sweep_row(
    swimmer: &Swimmer,
    axis: &[f64],
    w1: f64,
    dirs: &[[f64; 2]],
    stats: &mut SolverStats,
) -> Result<Vec<NodeSolve>> {
    let m = axis.len();
    let centre = m / 2;
    let linear = swimmer.law().is_linear();
    let mut nodes: Vec<Option<NodeSolve>> = (0..m).map(|_| None).collect();
    for leg in [(centre..m).collect::<Vec<_>>(), (0..centre).rev().collect()] {
        // Converged nodes of the leg so far, nearest last; the second leg continues the first
        // through the centre.
        let mut behind: Vec<usize> = match leg.first() == Some(&centre) {
            true => Vec::new(),
            false => {
                let converged = |k: &usize| {
                    nodes
                        .get(*k)
                        .and_then(Option::as_ref)
                        .is_some_and(|n| n.converged)
                };
                [centre + 1, centre].into_iter().filter(converged).collect()
            }
        };
        for j in leg {
            let starts = if linear {
                Vec::new()
            } else {
                predictors(&nodes, &behind, j)
            };
            let node = solve_node(swimmer, [w1, axis[j]], dirs, &starts, stats)?;
            if node.converged {
                behind.push(j);
            }
            nodes[j] = Some(node);
        }
    }
    nodes
        .into_iter()
        .map(|n| n.ok_or_else(|| Error::Internal("row node left unsolved".into())))
        .collect()
}

/// Starting guesses for node `j` from the converged nodes `behind` it on its row (nearest
/// last): the secant predictor ξ_a + (ξ_a − ξ_b)(j − a)/(a − b) through the last two, then the
/// nearest node's ξ itself, which Newton falls back to where the secant overshoots (near a fold
/// of the solution branch). A three-node (quadratic) predictor was tried and needed more
/// evaluations: ξ(w2) bends sharply where the contact pattern changes.
fn predictors(nodes: &[Option<NodeSolve>], behind: &[usize], j: usize) -> Vec<Vec<[f64; 3]>> {
    let xis = |k: usize| nodes[k].as_ref().map(|n| n.xis.as_slice());
    match *behind {
        [.., b, a] => match (xis(a), xis(b)) {
            (Some(xa), Some(xb)) => {
                let f = (j as f64 - a as f64) / (a as f64 - b as f64);
                let secant = xa
                    .iter()
                    .zip(xb)
                    .map(|(p, q)| [0, 1, 2].map(|r| p[r] + (p[r] - q[r]) * f))
                    .collect();
                vec![secant, xa.to_vec()]
            }
            _ => Vec::new(),
        },
        [a] => xis(a).map(<[_]>::to_vec).into_iter().collect(),
        [] => Vec::new(),
    }
}

/// The cold solve (from the viscous start) at one node, for the ambiguity check: A's six
/// entries in the order of `crate::physics::connection::ConnectionRows` and whether a solve
/// failed. The probe nodes' ones are computed with their rows (`probes_of_row`), so that a
/// worker pool spreads them with the sampling; the flood's few extra nodes are solved later.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probe {
    /// Row-major node index i·m + j.
    pub node: usize,
    /// A_x,w1, A_x,w2, A_y,w1, A_y,w2, A_θ,w1, A_θ,w2 from the viscous start.
    pub a: [f64; 6],
    /// Some direction did not converge from the viscous start.
    pub failed: bool,
}

impl Probe {
    /// Values per probe in a flat layout: node, the six entries, failed (0 or 1).
    pub const ENTRIES: usize = 8;
}

/// The cold solve at node (i, j); its solves count in `stats`, its failures do not (they mask
/// nothing: the field keeps the continued branch).
fn cold_solve(
    swimmer: &Swimmer,
    axis: &[f64],
    (i, j): (usize, usize),
    stats: &mut SolverStats,
) -> Result<Probe> {
    let mut st = SolverStats::default();
    let cold = local_connection(swimmer, [axis[i], axis[j]], &mut st)?;
    stats.merge(SolverStats { failures: 0, ..st });
    let a = [0, 1, 2, 3, 4, 5].map(|e| cold.a[e / 2][e % 2]);
    Ok(Probe {
        node: i * axis.len() + j,
        a,
        failed: st.failures > 0,
    })
}

/// The probes of grid row `i` (every [`PROBE`]-th row and column; none for linear laws, which
/// have one solution): cold solves at its converged probe nodes.
pub(crate) fn probes_of_row(
    swimmer: &Swimmer,
    axis: &[f64],
    i: usize,
    row: &[NodeSolve],
    stats: &mut SolverStats,
) -> Result<Vec<Probe>> {
    if swimmer.law().is_linear() || i % PROBE != 0 {
        return Ok(Vec::new());
    }
    (0..axis.len())
        .step_by(PROBE)
        .filter(|&j| row[j].converged)
        .map(|j| cold_solve(swimmer, axis, (i, j), stats))
        .collect()
}

/// The cold solves at `nodes` (row-major indices of converged nodes), for the flood of
/// [`Flood`]: what a worker computes for [`Flood::pending`].
pub fn cold_probes(
    swimmer: &Swimmer,
    axis: &[f64],
    nodes: &[usize],
    stats: &mut SolverStats,
) -> Result<Vec<Probe>> {
    let m = axis.len();
    nodes
        .iter()
        .map(|&n| match n < m * m {
            true => cold_solve(swimmer, axis, (n / m, n % m), stats),
            false => Err(Error::param(
                "nodes",
                format!("node {n} is not on a {m} × {m} grid"),
            )),
        })
        .collect()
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

/// The error for a grid where most solves failed, naming the likely culprit: the parameter
/// that scales the law's forces when they overflow f64 arithmetic, else the grid's extent
/// (coiled shapes far out in shape space).
pub(crate) fn refusal(swimmer: &Swimmer, failed: usize, total: usize) -> Error {
    let law = swimmer.law();
    let f = law.force([1.0, 0.0], [0.0, 1.0], NodeContext::FULL).f;
    let magnitude = (f[0] * f[0] + f[1] * f[1]).sqrt();
    let head = format!("the force balance failed at {failed} of {total} grid nodes");
    match law.force_parameter() {
        Some(name) if !magnitude.is_finite() || magnitude > FORCE_LIMIT => Error::param(
            name,
            format!("{head}: forces of {magnitude:e} per unit length overflow the balance; `{name}` is most likely at fault"),
        ),
        _ => Error::param(
            "range",
            format!("{head}: the grid reaches shapes the balance cannot solve; reduce `range` (or `amplitude`, which sets it)"),
        ),
    }
}

/// Force per unit length beyond which sums over ~10³ nodes and their squares lose f64 range.
const FORCE_LIMIT: f64 = 1e100;
