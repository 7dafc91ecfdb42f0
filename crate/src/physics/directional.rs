//! The directional connection ξ(α, φ): the body velocity at shape α for the unit shape velocity
//! of direction φ, over the whole circle of directions, sampled on a grid.
//!
//! The linear connection ([`crate::physics::connection`]) keeps only the least-squares linear
//! part of ξ(α, ·). Rate-independent laws (granular, Coulomb, sidewinding) are homogeneous of
//! degree one and odd in α̇, ξ(α, cα̇) = c ξ(α, α̇) for c > 0 and ξ(α, −α̇) = −ξ(α, α̇)
//! (SI "Geometric formulation"; the speed normalisation of [`crate::physics::solve`]), but not
//! linear: ξ(α, α̇) = |α̇| ξ̂(α, φ) with ξ̂ a function on the circle of directions
//! φ = atan2(α̇₂, α̇₁). Here ξ̂ is solved at K directions φ_k = φ₀(α) + 2πk/K per node (K even:
//! the odd law gives φ_{k+K/2} without a solve, so K/2 solves per node) and represented between
//! them by [`Representation`]: piecewise linear, the local cubic (4-point Lagrange) through the
//! four nearest directions, or the WENO blend of the three 4-point cubics that contain the cell
//! (`weno`). Between nodes every ξ̂(·, φ₀(·) + 2πk/K) is the bicubic Catmull–Rom interpolant of
//! [`ScalarField`]. A linear law (viscous) is stored exactly as its two columns ξ(α, e₁),
//! ξ(α, e₂) and evaluated as ξ = α̇₁ ξ(α, e₁) + α̇₂ ξ(α, e₂): the directional connection is then
//! the linear one.
//!
//! **Aligned directions.** The origin φ₀ ([`Origin`]) is the axis (φ₀ = 0) or the wave phase,
//! φ₀(α) = atan2(w₂, w₁) + π/2: the direction of α̇ that advances the serpenoid's phase at
//! fixed amplitude, the pure travelling wave and the tangent of every circle about the origin.
//! Nonlinear laws use the wave phase ([`Origin::of`]). Why (measured with
//! `examples/directional_diagnose.rs`, which splits the line-integral error along a gait
//! against solves at the gait's own (α, φ)): for the sidewinder (b = 7.23) at K = 40 from the
//! axis, of its 4.1 % the representation in φ is (+1.7, −3.0) % of bl in (dx, dy), the grid
//! interpolation in α (+0.25, −0.64) % at 31 nodes and (+0.01, −0.12) % at 51, and the branch
//! (cold solves of the body-velocity integral against solves started from the field) 0.00 %;
//! 20 of the 38 440 directions were filled, no node masked. Profiles of ξ̂(α(t), ·) along the
//! gait show why φ is the culprit: on the half of the cycle with static contact, ξ̂ has a kink
//! (rounded over ≈ 0.05 rad, slope jump ≈ 2–5 × |ξ̂| per rad) within 0.07 rad of the gait's
//! own direction, since the contact wave is phase-locked to the shape
//! ([`crate::physics::contact`]) and the patches on the ground are those that the travelling
//! wave leaves at rest. Directions from the axis put that kink anywhere in a cell, so every
//! representation smears it along the whole gait and converges as K⁻¹…K⁻²; directions from
//! the wave phase put a solved direction on it at every node, and along any circle about the
//! origin the field reads directions 0 and K/2 only (no representation error at all; the α
//! interpolation is at fixed φ − φ₀, along which ξ̂ is smooth). The granular laws without
//! contact show the same to a lesser degree (their circle errors too fall from 1–3 % to 0).
//!
//! **Measured** (`examples/directional.rs`: the line integral against the body-velocity
//! integral with the true ξ, vector error |Δ(dx, dy)| / bl in % at a 31-node grid, K solved
//! directions; solves per node against the linear connection's sampling in brackets). The
//! preset's circle, local cubic, from the axis (before) and from the wave phase (now, every
//! representation):
//!
//! | preset | linear fit | axis K = 24 (2.8×) | axis K = 32 (3.8×) | axis K = 40 (4.7×) | wave phase K = 8…40 |
//! |---|---|---|---|---|---|
//! | sandfish | 21.8 | 1.3 | 0.6 | 0.3 | 0.0 |
//! | shovelnose-subsurface | 7.5 | 2.6 | 0.9 | 0.3 | 0.0 |
//! | shovelnose-surface | 4.3 | 2.9 | 1.9 | 1.3 | 0.0 |
//! | sidewinder (b = 7.23) | 77.4 | 8.4 | 5.9 | 4.1 (4.8×) | 0.0 |
//! | sidewinder-smooth-board | 6.7 | 2.6 | 2.0 | 1.6 | 0.0 |
//! | sidewinder-rough-board | 7.5 | 2.8 | 2.1 | 1.6 | 0.0 |
//!
//! A circle about the origin is the one gait for which the wave phase reads only solved
//! directions, so the representation and K are chosen on gaits whose direction crosses the
//! cells: the same circle centred at a quarter of its amplitude (nearest the origin at half the
//! amplitude) and at half (through the origin). Wave phase, piecewise linear / local cubic /
//! WENO, and the axis's local cubic at K = 24 for comparison (c-elegans, viscous: 0.0):
//!
//! | preset, centre | linear fit | K = 16 (1.9×) | K = 24 (2.8×) | K = 32 (3.8×) | axis, cubic, K = 24 |
//! |---|---|---|---|---|---|
//! | sandfish, ¼ | 8.5 | 3.3 / 1.3 / 2.8 | 1.3 / 0.1 / 0.0 | 0.3 / 0.1 / 0.0 | 0.1 |
//! | sandfish, ½ | 5.5 | 0.5 / 1.3 / 1.1 | 0.7 / 0.0 / 0.2 | 0.3 / 0.2 / 0.4 | 0.1 |
//! | shovelnose-subsurface, ¼ | 11.0 | 4.0 / 4.8 / 3.6 | 0.6 / 0.6 / 1.2 | 1.2 / 1.2 / 1.0 | 1.3 |
//! | shovelnose-subsurface, ½ | 6.7 | 0.5 / 1.2 / 0.3 | 1.2 / 0.4 / 0.9 | 0.3 / 0.2 / 0.2 | 0.3 |
//! | shovelnose-surface, ¼ | 1.6 | 0.4 / 1.0 / 0.4 | 0.2 / 0.2 / 0.3 | 0.1 / 0.1 / 0.1 | 0.1 |
//! | shovelnose-surface, ½ | 4.4 | 0.9 / 0.0 / 0.2 | 0.5 / 0.1 / 1.0 | 0.3 / 0.1 / 0.3 | 0.3 |
//! | sidewinder, ¼ | 33.5 | 0.4 / 3.3 / 1.6 | 0.3 / 1.0 / 0.7 | 0.4 / 0.4 / 0.4 | 0.2 |
//! | sidewinder, ½ | 13.6 | 0.9 / 1.0 / 0.9 | 0.6 / 0.4 / 0.6 | 0.5 / 0.2 / 0.3 | 4.7 |
//! | sidewinder-smooth-board, ¼ | 8.3 | 2.0 / 1.7 / 1.8 | 0.9 / 0.8 / 1.1 | 0.6 / 0.4 / 0.8 | 0.1 |
//! | sidewinder-smooth-board, ½ | 20.9 | 1.2 / 0.5 / 0.5 | 0.7 / 0.4 / 0.5 | 0.5 / 0.3 / 0.4 | 4.4 |
//! | sidewinder-rough-board, ¼ | 8.4 | 2.3 / 1.9 / 2.1 | 1.0 / 0.8 / 1.2 | 0.7 / 0.4 / 0.9 | 0.1 |
//! | sidewinder-rough-board, ½ | 21.4 | 1.1 / 0.6 / 0.6 | 0.6 / 0.4 / 0.5 | 0.4 / 0.2 / 0.4 | 4.4 |
//!
//! The choice: the wave phase for nonlinear laws, the local cubic (the smallest worst case at
//! K = 24: 1.0 %, against 1.3 % piecewise linear and 1.2 % WENO) and [`DEFAULT_DIRECTIONS`]
//! = 24, the smallest K measured with every preset within 2 % on all three gaits, at 2.8× the
//! linear connection's solves per node (K = 16, 1.9×, leaves 4.8 %). WENO, which keeps a kink
//! from being straddled, does not pay here: with the wave phase the strong kink sits on a solved
//! direction, and what is left are kinks rounded over about a cell, where its one-sided stencils
//! are no better than the centred cubic. Through the origin (centre ½) the axis field does not
//! converge at all for the sidewinding laws (4.4–4.8 % at every K): their contact, and so ξ,
//! depends on atan2(w₂, w₁), discontinuous at α = 0, which the wave phase's directions follow.
//! At 51 nodes and K = 24 (wave phase, local cubic) every preset stays within 1.0 % on all three
//! gaits (circles 0.0; worst the sidewinder's centred at ¼, 1.0 %, and the rough board's, 0.9 %);
//! the axis field's error through the origin falls to 2.6–2.8 % there, a grid error.
//!
//! **Error map.** Without further solves, [`DirectionalField::error`] estimates the
//! representation's error at every node as the relative error of the representation built from
//! the even-numbered half of the directions at the odd-numbered ones,
//! √(Σ_odd |ξ_k − ξ̂_{K/2}(φ_k)|² / Σ_odd |ξ_k|²): the error of K/2 directions, an upper bound of
//! that of K where ξ̂ is smooth in φ (a cubic's error falls 16-fold when K doubles; at a kink in
//! φ only 2–4-fold). It sits beside the linearity residual of the linear fit. 0 for linear laws.
//!
//! **Failed solves.** A node where some direction does not converge in the row's continuation
//! is solved again direction by direction; directions that still fail are filled by linear
//! interpolation in φ from the converged ones, counted in [`DirectionalField::filled`]; a node
//! with more than a quarter of its directions failed is masked (NaN), and a gait that reads it
//! is refused.
//!
//! Mirror symmetry ([`crate::physics::mirror`]): without handedness ξ(−α, −α̇) = M ξ(α, α̇),
//! M = diag(1, −1, −1), so ξ̂(−α, φ) = M ξ̂(α, φ + π) and only the rows from the centre up are
//! solved (direction k at −α is direction k + K/2 at α from the axis, direction k from the wave
//! phase, φ₀(−α) = φ₀(α) + π). Units: ξ in BL and rad per unit of shape change; layout of the fields row-major
//! (i·m + j, i the w₁ index).

use crate::error::{require_range, Error, Result};
use crate::physics::mirror;
use crate::physics::model::Swimmer;
use crate::physics::solve::SolverStats;
use crate::shape::grid::{Grid, ScalarField};
use std::f64::consts::TAU;

mod origin;
mod repair;
mod representation;
mod rows;
mod weno;
pub use origin::Origin;
pub use representation::Representation;
use representation::{halving_error, near};
pub use rows::DirectionalRows;
use rows::{direction, join, Plan};

/// Directions K per node chosen from the measured errors (module doc): the smallest K of those
/// measured that brings the line integral within 2 % of the body-velocity integral for every
/// preset, on its circle and on the circles centred at a quarter and at half of its amplitude
/// (wave-phase origin, local cubic; 2.8× the linear connection's solves per node).
pub const DEFAULT_DIRECTIONS: usize = 24;
/// Accepted K: even (the odd law's half) and at least 8 (four for the cubic and its half).
pub const DIRECTIONS: (usize, usize) = (8, 360);

/// ξ̂(α, φ_k) on a grid for every direction k (or ξ(α, e₁), ξ(α, e₂) for a linear law).
#[derive(Debug, Clone)]
pub struct DirectionalField {
    linear: bool,
    origin: Origin,
    representation: Representation,
    /// `xi[k][r]`: direction k, row r (x, y, θ).
    xi: Vec<[ScalarField; 3]>,
    /// The representation error estimate at every node (module doc).
    pub error: ScalarField,
    /// Row-major indices of the nodes where the force balance failed in too many directions to
    /// fill (NaN in the field; module doc, "Failed solves").
    pub failed: Vec<usize>,
    /// Directions (over all nodes) that failed to converge and were filled in φ.
    pub filled: usize,
    /// Solves of this sampling.
    pub stats: SolverStats,
}

impl Plan {
    /// K directions (2 columns for a linear law, whose origin is then the axis), checked.
    fn new(swimmer: &Swimmer, k: usize, origin: Origin) -> Result<Plan> {
        let linear = swimmer.law().is_linear();
        let origin = if linear { Origin::Axis } else { origin };
        let count = if linear {
            2
        } else {
            require_range("directions", k, DIRECTIONS.0, DIRECTIONS.1)?
        };
        if !linear && !count.is_multiple_of(2) {
            return Err(Error::param(
                "directions",
                format!("must be even (odd laws give direction k + K/2 from k), got {count}"),
            ));
        }
        let symmetric = swimmer.law().is_mirror_symmetric() && swimmer.contact_model().is_none();
        Ok(Plan {
            linear,
            origin,
            count,
            symmetric,
        })
    }
}

impl DirectionalField {
    /// Samples ξ̂ at `k` directions (ignored for a linear law, exact with two) on `grid`, each
    /// row by continuation from its centre (`branches`), from the swimmer's [`Origin::of`].
    pub fn sample(
        swimmer: &Swimmer,
        grid: Grid,
        k: usize,
        representation: Representation,
    ) -> Result<Self> {
        Self::sample_from(swimmer, grid, k, representation, Origin::of(swimmer))
    }

    /// [`DirectionalField::sample`] with the directions from `origin` (the axis for a linear
    /// law, whose two columns are exact): every solved row in one band ([`Self::from_rows`]).
    pub fn sample_from(
        swimmer: &Swimmer,
        grid: Grid,
        k: usize,
        representation: Representation,
        origin: Origin,
    ) -> Result<Self> {
        let mut stats = SolverStats::default();
        let all = Plan::new(swimmer, k, origin)?.rows(grid.m());
        let band = Self::sample_rows(swimmer, &grid, k, origin, all, &mut stats)?;
        Self::from_rows(swimmer, grid, k, representation, origin, &[band], stats)
    }

    /// The rows of an m × m grid a field of `swimmer` with K = `k` solves (the rest are mirror
    /// images).
    pub fn sampled_rows(swimmer: &Swimmer, m: usize, k: usize) -> Result<std::ops::Range<usize>> {
        Ok(Plan::new(swimmer, k, Origin::of(swimmer))?.rows(m))
    }

    /// The band `rows` of the field of [`DirectionalField::sample_from`] (the layout:
    /// [`DirectionalRows`]), its solves counted in `stats`.
    pub fn sample_rows(
        swimmer: &Swimmer,
        grid: &Grid,
        k: usize,
        origin: Origin,
        rows: std::ops::Range<usize>,
        stats: &mut SolverStats,
    ) -> Result<DirectionalRows> {
        rows::sample(swimmer, grid, &Plan::new(swimmer, k, origin)?, rows, stats)
    }

    /// The field from `bands` that cover the [`DirectionalField::sampled_rows`] once each (any
    /// order), `stats` their solves.
    pub fn from_rows(
        swimmer: &Swimmer,
        grid: Grid,
        k: usize,
        representation: Representation,
        origin: Origin,
        bands: &[DirectionalRows],
        stats: SolverStats,
    ) -> Result<Self> {
        let plan = Plan::new(swimmer, k, origin)?;
        let (values, filled) = join(&plan, &grid, bands)?;
        Self::assemble(&plan, grid, representation, values, filled, stats)
    }

    /// The field from the solved rows' `values[n][k]` (NaN elsewhere): the mirror rows filled
    /// in, the fields built, the representation's error map estimated.
    fn assemble(
        plan: &Plan,
        grid: Grid,
        representation: Representation,
        mut values: Vec<Vec<[f64; 3]>>,
        filled: usize,
        stats: SolverStats,
    ) -> Result<Self> {
        let (linear, origin, count) = (plan.linear, plan.origin, plan.count);
        let m = grid.m();
        for n in 0..plan.rows(m).start * m {
            let source = &values[mirror::mirror_node(m, n)];
            let image: Vec<[f64; 3]> = (0..count)
                .map(|d| {
                    // Linear: ξ(−α, e) = −M ξ(α, e); nonlinear: ξ̂(−α, φ) = M ξ̂(α, φ + π),
                    // which is direction k + K/2 at α from the axis and direction k from the wave
                    // phase (φ₀(−α) = φ₀(α) + π).
                    let (x, sign) = match (linear, origin) {
                        (true, _) => (source[d], -1.0),
                        (false, Origin::Axis) => (source[(d + count / 2) % count], 1.0),
                        (false, Origin::WavePhase) => (source[d], 1.0),
                    };
                    [sign * x[0], -sign * x[1], -sign * x[2]]
                })
                .collect();
            values[n] = image;
        }
        let failed = (0..m * m)
            .filter(|&n| values[n].iter().flatten().any(|v| v.is_nan()))
            .collect();
        let xi = (0..count)
            .map(|d| {
                let field =
                    |r: usize| ScalarField::new(grid, values.iter().map(|v| v[d][r]).collect());
                Ok([field(0)?, field(1)?, field(2)?])
            })
            .collect::<Result<Vec<_>>>()?;
        let error = ScalarField::new(
            grid,
            values
                .iter()
                .map(|v| {
                    if linear {
                        0.0
                    } else {
                        halving_error(representation, v)
                    }
                })
                .collect(),
        )?;
        Ok(DirectionalField {
            linear,
            origin,
            representation,
            xi,
            error,
            failed,
            filled,
            stats,
        })
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        self.error.grid()
    }

    /// Solved directions per node (2 for a linear law).
    pub fn directions(&self) -> usize {
        self.xi.len()
    }

    /// The same samples with another representation between directions.
    pub fn with_representation(mut self, representation: Representation) -> Self {
        self.representation = representation;
        let count = self.xi.len();
        if !self.linear {
            let nodes = self.error.values().len();
            let values = (0..nodes).map(|n| {
                let xis: Vec<[f64; 3]> = (0..count)
                    .map(|d| self.xi[d].each_ref().map(|f| f.values()[n]))
                    .collect();
                halving_error(representation, &xis)
            });
            self.error = ScalarField::new(*self.grid(), values.collect()).unwrap_or(self.error);
        }
        self
    }

    /// The representation between directions.
    pub fn representation(&self) -> Representation {
        self.representation
    }

    /// Where the directions of a node start.
    pub fn origin(&self) -> Origin {
        self.origin
    }

    /// ξ(α, α̇) from the sampled field (no solve): NaN where it reads a failed node.
    pub fn at(&self, alpha: [f64; 2], alpha_dot: [f64; 2]) -> [f64; 3] {
        let s = self.grid().stencil(alpha);
        let node = |d: usize| self.xi[d].each_ref().map(|f| f.at_stencil(&s));
        if self.linear {
            let (a, b) = (node(0), node(1));
            return [0, 1, 2].map(|r| a[r] * alpha_dot[0] + b[r] * alpha_dot[1]);
        }
        let speed = alpha_dot[0].hypot(alpha_dot[1]);
        if speed == 0.0 {
            return [0.0; 3];
        }
        let count = self.xi.len();
        let phi = alpha_dot[1].atan2(alpha_dot[0]) - self.origin.angle(alpha);
        let u = phi.rem_euclid(TAU) / TAU * count as f64;
        let k0 = (u.floor() as usize).min(count - 1);
        let values = near(node, k0, count);
        [0, 1, 2].map(|r| {
            speed
                * self
                    .representation
                    .interpolate(u - k0 as f64, &values.map(|x| x[r]))
        })
    }

    /// The least-squares linear part A = (2/K) Σ ξ̂_k α̇_kᵀ at a node (the columns for a linear
    /// law): rows x, y, θ, columns w₁, w₂.
    pub fn linear_part(&self, node: usize) -> [[f64; 2]; 3] {
        let count = self.xi.len();
        if self.linear {
            return [0, 1, 2].map(|r| [self.xi[0][r].values()[node], self.xi[1][r].values()[node]]);
        }
        let (m, axis) = (self.grid().m(), self.grid().axis());
        let origin = self.origin.angle([axis[node / m], axis[node % m]]);
        let mut a = [[0.0; 2]; 3];
        for (d, x) in self.xi.iter().enumerate() {
            let e = direction(d, count, origin);
            for r in 0..3 {
                for c in 0..2 {
                    a[r][c] += 2.0 / count as f64 * x[r].values()[node] * e[c];
                }
            }
        }
        a
    }
}

#[cfg(test)]
mod tests;
