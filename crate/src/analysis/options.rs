//! The options every geometric command shares (`predict`, `sweep`, `gait-integral`, `curve`,
//! `optimize`, `height`): how the connection is sampled (grid nodes per axis, half-width,
//! mpc solver settings), which height function is integrated (dA, or DA with `bracket`) and
//! how finely direct RFT integrates a cycle (`steps`), and `force`, which lifts the work budget
//! of [`crate::analysis::budget`]. One struct, flattened into each command's parameters, so
//! that the accepted keys and their defaults are written once.
//!
//! The grid is [−R, R]² with R = `range`, or [`RANGE_MARGIN`] × the gait's extent when no
//! range is given, so that the gait and the finite-difference stencils of dA stay inside.

use crate::analysis::budget::Work;
use crate::analysis::sampled::SampledModel;
use crate::error::{require_finite, Error, Result};
use crate::geometry::minimum_perturbation::MpcParams;
use crate::physics::params::ModelParams;
use crate::physics::simulate::DEFAULT_STEPS;
use crate::shape::grid::{Grid, MAX_RANGE};
use serde::{Deserialize, Serialize};

/// Grid half-width as a multiple of the gait's extent.
pub const RANGE_MARGIN: f64 = 1.2;
/// Grid nodes per axis (odd: a node at the origin).
pub const DEFAULT_GRID: usize = 51;

/// Grid, range, steps, bracket and mpc settings.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(default)]
pub struct AnalysisOptions {
    /// Grid nodes per axis.
    pub grid: usize,
    /// Grid half-width (default [`RANGE_MARGIN`] × the gait's extent).
    pub range: Option<f64>,
    /// RK steps per cycle of direct RFT.
    pub steps: usize,
    /// Integrate DA = dA + [A₁, A₂] instead of dA.
    pub bracket: bool,
    /// Solver settings of the mpc frame.
    pub mpc: MpcParams,
    /// Run even when the work estimate exceeds [`crate::analysis::budget::WORK_LIMIT`].
    pub force: bool,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            grid: DEFAULT_GRID,
            range: None,
            steps: DEFAULT_STEPS,
            bracket: false,
            mpc: MpcParams::default(),
            force: false,
        }
    }
}

impl AnalysisOptions {
    /// The grid for gaits reaching `extent` from the origin (`range` wins when given);
    /// `what` names the parameter the extent comes from, for the refusal of a bad one.
    pub fn grid_for(&self, what: &str, extent: f64) -> Result<Grid> {
        self.grid_with_margin(what, extent, RANGE_MARGIN)
    }

    /// The grid [−margin · extent, margin · extent]² (`range` wins when given).
    pub fn grid_with_margin(&self, what: &str, extent: f64, margin: f64) -> Result<Grid> {
        let range = match self.range {
            // A gait beyond the given range would only be refused after the grid is sampled.
            Some(r) if extent > r => {
                return Err(Error::OutOfGrid(format!(
                    "`{what}` {extent} reaches beyond the grid [-{r}, {r}]²; enlarge `range`"
                )));
            }
            Some(r) => require_finite("range", r)?,
            None => {
                let extent = require_finite(what, extent)?;
                if margin * extent > MAX_RANGE {
                    let most = MAX_RANGE / margin;
                    return Err(Error::param(
                        what,
                        format!(
                            "{extent:e} is beyond a grid of {margin} × it (at most {most:.3e})"
                        ),
                    ));
                }
                margin * extent.max(1e-3)
            }
        };
        Grid::symmetric(range, self.grid)
    }

    /// `model` sampled on `grid`, refused before any solve when its work exceeds the budget
    /// and `force` is not set.
    pub fn sample_on(&self, model: &ModelParams, grid: Grid) -> Result<SampledModel> {
        let swimmer = model.build()?;
        Work::of(&swimmer, &grid).check(self.force)?;
        SampledModel::from_swimmer(swimmer, grid, &self.mpc)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::grid::MAX_RANGE;

    #[test]
    fn a_grid_whose_node_spacing_would_overflow_is_refused_naming_its_source() {
        // 1.2 × 1e308 exceeds f64::MAX / 2, so 2R / (m − 1) would be inf and the nodes NaN.
        let o = AnalysisOptions::default();
        let e = o.grid_for("amplitude", 1e308).unwrap_err().to_string();
        assert!(
            e.starts_with("invalid parameter `amplitude`: 1e308 is beyond a grid"),
            "{e}"
        );
        assert!(o.grid_for("amplitude", MAX_RANGE / RANGE_MARGIN).is_ok());
        let given = AnalysisOptions {
            range: Some(f64::MAX),
            ..Default::default()
        };
        assert!(given
            .grid_for("amplitude", 1.0)
            .unwrap_err()
            .to_string()
            .starts_with("invalid parameter `range`: must be at most"));
    }

    #[test]
    fn a_gait_beyond_the_given_range_is_refused_before_sampling() {
        let o = AnalysisOptions {
            range: Some(4.0),
            ..Default::default()
        };
        assert!(matches!(
            o.grid_for("amplitude", 8.0),
            Err(crate::Error::OutOfGrid(_))
        ));
        assert!(o.grid_for("amplitude", 4.0).is_ok());
    }
}
