//! The `sweep`: predictions for a list of evenly spaced amplitudes of one gait family, on one
//! connection grid (half-width [`crate::analysis::options::RANGE_MARGIN`] × the largest
//! amplitude), so that the page's performance curve and the CLI's `sweep` are the same
//! numbers: both are the `amplitude` [`crate::analysis::curves::curve`] with direct RFT, each
//! point reported like one [`crate::analysis::predict::predict`] result, except that a gait
//! reading masked nodes (failed solves) keeps its direct RFT and gets a NaN geometric value
//! with its masked share instead of refusing the whole sweep. Units as in predict:
//! BL and rad per cycle in the model's frame.

use crate::analysis::curves::{curve, CurveKind, CurveParams, Optimum};
use crate::analysis::options::AnalysisOptions;
use crate::analysis::predict::Prediction;
use crate::error::{Error, Result};
use crate::geometry::height::exp_corrected;
use crate::physics::coiling::{circle_shapes, require_uncoiled};
use crate::physics::params::ModelParams;
use crate::physics::solve::SolverStats;
use serde::{Deserialize, Serialize};

/// Inputs of [`sweep`].
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(default)]
pub struct SweepParams {
    /// Substrate, body and frame.
    #[serde(flatten)]
    pub model: ModelParams,
    /// Gait amplitudes κ_mλ_s, ascending and evenly spaced (at least two).
    pub amplitudes: Vec<f64>,
    /// Gait centre x_c along w1 (|x_c| below the smallest amplitude).
    pub offset: f64,
    /// `sidewinding` scores √(dx² + dy²) when locating the optimum (else dx).
    pub sidewinding: bool,
    /// Grid, steps, bracket and mpc settings.
    #[serde(flatten)]
    pub options: AnalysisOptions,
}

/// Most amplitudes of one sweep (the points of its curve).
pub const MAX_AMPLITUDES: usize = 1000;

impl SweepParams {
    /// The `amplitude` (or `sidewinding`) curve with direct RFT that the sweep is, once its
    /// amplitudes are checked.
    pub fn curve_params(&self) -> Result<CurveParams> {
        let a = &self.amplitudes;
        let n = a.len();
        let (Some(&from), Some(&to)) = (a.first(), a.last()) else {
            return Err(Error::param("amplitudes", "needs at least two amplitudes"));
        };
        if n > MAX_AMPLITUDES {
            return Err(Error::param(
                "amplitudes",
                format!("at most {MAX_AMPLITUDES} values, got {n}"),
            ));
        }
        let step = (to - from) / (n.max(2) - 1) as f64;
        if n < 2
            || a.iter()
                .enumerate()
                .any(|(i, &x)| (x - (from + i as f64 * step)).abs() > 1e-9 * (1.0 + to.abs()))
        {
            return Err(Error::param(
                "amplitudes",
                format!("needs at least two ascending, evenly spaced values, got {a:?}"),
            ));
        }
        // The curve checks these too, but under the names of its abscissae, `from` and `to`.
        if from <= 0.0 {
            return Err(Error::param(
                "amplitudes",
                format!("must be > 0, got {from}"),
            ));
        }
        if from <= self.offset.abs() {
            return Err(Error::param(
                "offset",
                format!("|offset| {} must be below the smallest of `amplitudes`, {from} (the gait radius is the amplitude minus |offset|)", self.offset.abs()),
            ));
        }
        self.options.grid_for("amplitudes", to)?;
        let basis = self.model.build()?.basis().clone();
        require_uncoiled(&basis, circle_shapes(to, self.offset), "amplitudes", to)?;
        let kind = if self.sidewinding {
            CurveKind::Sidewinding
        } else {
            CurveKind::Amplitude
        };
        Ok(CurveParams {
            model: self.model.clone(),
            kind,
            from: Some(from),
            to: Some(to),
            points: n,
            offset: self.offset,
            rft: true,
            options: self.options.clone(),
            ..Default::default()
        })
    }
}

/// Output of [`sweep`].
#[derive(Debug, Clone, Serialize)]
pub struct Sweep {
    /// One prediction per amplitude, in order (each with the solves of the whole sweep).
    pub points: Vec<Prediction>,
    /// Body-velocity solves of the whole sweep.
    pub solver: SolverStats,
    /// Peak of the geometric and direct-RFT curves.
    pub optimum: Option<Optimum>,
}

/// Predictions at every amplitude of `params` (see the module doc).
pub fn sweep(params: &SweepParams) -> Result<Sweep> {
    let c = curve(&params.curve_params()?)?;
    let Some(series) = c.series.into_iter().next() else {
        return Err(Error::Internal("sweep: the curve has no series".into()));
    };
    let frame = params.model.frame();
    let points = series
        .points
        .iter()
        .map(|p| {
            let rft = p
                .rft
                .ok_or_else(|| Error::Internal("sweep: missing direct RFT".into()))?;
            let g = p.geometric;
            Ok(Prediction {
                amplitude: p.x,
                offset: params.offset,
                geometric: g,
                rft,
                solver: series.solver,
                frame,
                bracket: params.options.bracket,
                exp_map: exp_corrected([g.dx, g.dy, g.dtheta]).into(),
                mpc: None,
                masked: p.masked,
                flagged: None,
            })
        })
        .collect::<Result<_>>()?;
    Ok(Sweep {
        points,
        solver: series.solver,
        optimum: series.optimum,
    })
}
