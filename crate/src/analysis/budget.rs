//! The work budget of a run that samples connection grids: a run whose cost is out of bounds
//! is refused before it starts.
//!
//! **What it counts.** Sampling A on an m × m grid solves the force balance of
//! [`crate::physics::solve`] at every node for every fitted shape-velocity direction, and
//! every solve evaluates the force law at every body segment, so the work of one grid is
//!
//!   W = m² × D × N   (body-velocity solves × body nodes),
//!
//! with D the directions A is fitted on (K = `directions` for a nonlinear law, the two unit
//! vectors for a linear one, [`crate::physics::connection`]) and N = `segments`. A run that
//! samples several grids (the series of a curve, the runs of a `--vary` band) adds them up.
//! Odd laws solve half of the K directions and mirror the rest, swimmers without handedness
//! solve half of the grid rows ([`crate::physics::mirror`]), and the ambiguity probes of
//! [`crate::physics::branches`] add about 1/16; W counts every node and all K, so it is an
//! upper bound of the work.
//!
//! **Why the limit is [`WORK_LIMIT`].** Measured CPU cost per unit of W (bench/RESULTS.md,
//! "The work budget's limit": wasm in node, one core, K = 8, N = 100, so 800 units per grid point of a
//! nonlinear law): sidewinding at n = 1.5 (the costliest: a second solution branch and its
//! search) 1.30–1.42 ms per point → 1.8 µs per unit ([`COSTLIEST_SECONDS_PER_UNIT`]), at n = 1
//! 0.56–0.60 ms → 0.75 µs, granular surface 0.20–0.23 ms → 0.29 µs, Coulomb 0.10 ms →
//! 0.13 µs, granular subsurface 0.06 ms → 0.08 µs, viscous 0.04–0.05 ms for its 200 units →
//! 0.25 µs. (The limit was chosen when sidewinding cost 5.0 µs per unit; the solver has since
//! got faster under it.) W = 5 × 10⁷
//! is then about 1½ minutes of one core for the costliest law, 15 s for the granular surface
//! and under 15 s for the others, while every default run fits with room (a nonlinear law at
//! its defaults stays within up to a 249 × 249 grid; the page's grids are 21–41). Beyond it a
//! run is refused before any solve with the estimate, the limit and what to change, unless
//! `force` is set; the run at the largest accepted body, `--grid 401 --directions 360
//! --segments 2000`, is W = 1.2 × 10¹¹: about 2½ days at that rate.

use crate::error::{Error, Result};
use crate::physics::model::Swimmer;
use crate::physics::node::directions;
use crate::physics::params::ModelParams;
use crate::shape::grid::Grid;
use serde::Serialize;

/// Largest work W (body-velocity solves × body nodes) a run may take without `force`.
pub const WORK_LIMIT: u64 = 50_000_000;
/// CPU seconds per unit of W of the costliest law measured (sidewinding, see the module doc).
pub const COSTLIEST_SECONDS_PER_UNIT: f64 = 1.8e-6;

/// The work of a run: W and the factors of its largest grid.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Work {
    /// Connection grids sampled.
    pub grids: usize,
    /// Nodes per axis of the largest grid.
    pub grid: usize,
    /// Directions solved per node of the largest grid.
    pub directions: usize,
    /// Body segments of the largest grid's swimmer.
    pub segments: usize,
    /// W summed over every grid.
    pub estimate: u64,
}

impl Work {
    /// The work of sampling `swimmer`'s connection on `grid`.
    pub fn of(swimmer: &Swimmer, grid: &Grid) -> Work {
        let (m, d, n) = (
            grid.m(),
            directions(swimmer).len(),
            swimmer.basis().segments(),
        );
        let estimate = (m as u64 * m as u64)
            .saturating_mul(d as u64)
            .saturating_mul(n as u64);
        Work {
            grids: 1,
            grid: m,
            directions: d,
            segments: n,
            estimate,
        }
    }

    /// The work of `swimmer`'s connection at one shape (`connection`: one node, D × N).
    pub fn at_shape(swimmer: &Swimmer) -> Work {
        let (d, n) = (directions(swimmer).len(), swimmer.basis().segments());
        Work {
            grids: 1,
            grid: 1,
            directions: d,
            segments: n,
            estimate: d as u64 * n as u64,
        }
    }

    /// The work of sampling `model` on `grid` (builds the swimmer; no solve).
    pub fn of_model(model: &ModelParams, grid: &Grid) -> Result<Work> {
        Ok(Work::of(&model.build()?, grid))
    }

    /// Both runs' work together (the factors of the larger).
    pub fn plus(self, other: Work) -> Work {
        let larger = if other.estimate > self.estimate {
            other
        } else {
            self
        };
        Work {
            grids: self.grids + other.grids,
            estimate: self.estimate.saturating_add(other.estimate),
            ..larger
        }
    }

    /// True when the run fits the budget.
    pub fn within(&self) -> bool {
        self.estimate <= WORK_LIMIT
    }

    /// CPU seconds on one core at the costliest measured rate (an upper estimate).
    pub fn seconds(&self) -> f64 {
        self.estimate as f64 * COSTLIEST_SECONDS_PER_UNIT
    }

    /// The estimate with its factors and the time it stands for.
    pub fn summary(&self) -> String {
        let grids = if self.grids > 1 {
            format!("{} grids of up to ", self.grids)
        } else {
            String::new()
        };
        format!(
            "{grids}{m}² grid nodes × {d} directions × {n} segments = {w:.2e} units of work (body-velocity solves × body nodes), up to {t} on one core",
            m = self.grid,
            d = self.directions,
            n = self.segments,
            w = self.estimate as f64,
            t = duration(self.seconds()),
        )
    }

    /// Refuses a run beyond the budget unless `force` (before any solve).
    pub fn check(&self, force: bool) -> Result<()> {
        if force || self.within() {
            return Ok(());
        }
        let limit = WORK_LIMIT as f64;
        Err(Error::param(
            "grid",
            format!(
                "{}: beyond the limit of {limit:.1e} units (up to {}); reduce `grid` (or `directions`, `segments`), or set `force: true` (`--force` in the CLI) to run it anyway",
                self.summary(),
                duration(limit * COSTLIEST_SECONDS_PER_UNIT),
            ),
        ))
    }
}

/// `seconds` in the largest whole unit that keeps it readable.
fn duration(seconds: f64) -> String {
    match seconds {
        s if s < 120.0 => format!("{s:.0} s"),
        s if s < 7200.0 => format!("{:.0} min", s / 60.0),
        s if s < 172_800.0 => format!("{:.0} h", s / 3600.0),
        s => format!("{:.0} days", s / 86_400.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::substrate::Substrate;

    fn swimmer(substrate: Substrate, directions: usize, segments: usize) -> Swimmer {
        let p = ModelParams {
            substrate: Some(substrate),
            directions: Some(directions),
            segments: Some(segments),
            ..Default::default()
        };
        p.build().unwrap()
    }

    #[test]
    fn estimate_is_nodes_times_directions_times_segments() {
        // A nonlinear law solves all K directions; a linear one the two columns of A.
        let grid = Grid::symmetric(8.0, 401).unwrap();
        let w = Work::of(&swimmer(Substrate::GranularSurface, 360, 2000), &grid);
        assert_eq!(w.estimate, 401 * 401 * 360 * 2000);
        assert_eq!(
            (w.grid, w.directions, w.segments, w.grids),
            (401, 360, 2000, 1)
        );
        let v = Work::of(&swimmer(Substrate::Viscous, 360, 2000), &grid);
        assert_eq!(v.estimate, 401 * 401 * 2 * 2000);
        let both = w.plus(v);
        assert_eq!(
            (both.grids, both.estimate, both.directions),
            (2, w.estimate + v.estimate, 360)
        );
    }

    #[test]
    fn refuses_beyond_the_limit_with_the_estimate_unless_forced() {
        let big = Work::of(
            &swimmer(Substrate::GranularSurface, 360, 2000),
            &Grid::symmetric(8.0, 401).unwrap(),
        );
        let msg = big.check(false).unwrap_err().to_string();
        for part in [
            "401² grid nodes",
            "360 directions",
            "2000 segments",
            "1.16e11",
            "5.0e7",
            "force: true",
            "--force",
            "days",
        ] {
            assert!(msg.contains(part), "{part} missing from: {msg}");
        }
        assert_eq!(big.check(true), Ok(()));
        // Every default run fits: a nonlinear law at K = 8, N = 100 up to a 249-node grid.
        let default = |m: usize| {
            Work::of(
                &swimmer(Substrate::GranularSurface, 8, 100),
                &Grid::symmetric(8.0, m).unwrap(),
            )
        };
        assert_eq!(default(249).check(false), Ok(()));
        assert!(default(251).check(false).is_err());
    }
}
