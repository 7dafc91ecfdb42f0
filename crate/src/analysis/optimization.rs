//! The `optimize` command: the gait of [`crate::geometry::optimize`] that maximises the
//! geometric displacement per cycle along x, y or θ on a model's sampled height function, from
//! several start circles, checked against direct RFT.
//!
//! Reported: the optimum's coefficients and sampled path, its value and direct-RFT check, the
//! best centred circle, and the animal's gait (the circle of `amplitude`, `offset`) with its
//! value, its fraction of the optimum, and its distance from the optimum (RMS over the phase,
//! minimised over phase shifts, and Hausdorff), in units of w (κλ_s).

use crate::analysis::options::AnalysisOptions;
use crate::analysis::predict::Displacement;
use crate::error::{require_positive, require_range, Error, Result};
use crate::geometry::optimize::{ascend, Objective, Start, MAX_ORDER};
use crate::physics::coiling::{circle_shapes, require_uncoiled};
use crate::physics::params::ModelParams;
use crate::physics::simulate::require_steps;
use crate::shape::gait::{distances, phases, Circle, Fourier, Gait};
use crate::shape::grid::Grid;
use serde::{Deserialize, Serialize};

/// Inputs of [`optimize`].
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(default)]
pub struct OptimizeParams {
    /// Substrate, body and frame.
    #[serde(flatten)]
    pub model: ModelParams,
    /// Component to maximise.
    pub objective: Objective,
    /// Fourier order K (1..=4).
    pub order: usize,
    /// Shape-space bound: the gait stays in |α| ≤ bound.
    pub bound: f64,
    /// The animal's circle amplitude κ_mλ_s (compared with the optimum).
    pub amplitude: f64,
    /// The animal's circle offset x_c.
    pub offset: f64,
    /// Ascent iterations.
    pub iterations: usize,
    /// Grid (default [−1.05 bound, 1.05 bound]²), RK steps of the optimum's direct-RFT check,
    /// bracket and mpc settings.
    #[serde(flatten)]
    pub options: AnalysisOptions,
}

/// Accepted ascent iterations.
pub const ITERATIONS: (usize, usize) = (0, 100_000);

impl OptimizeParams {
    /// Every check [`optimize`] makes before its first solve: the bound, the animal's circle
    /// and the grid it samples (the bound with a 5 % margin, since the optimised gait touches it).
    pub fn checked(&self) -> Result<(f64, Circle, Grid)> {
        require_range("order", self.order, 1, MAX_ORDER)?;
        let bound = require_positive("bound", self.bound)?;
        require_range("iterations", self.iterations, ITERATIONS.0, ITERATIONS.1)?;
        require_steps(self.options.steps)?;
        let animal = Circle::new(self.amplitude, self.offset)?;
        let grid = self.options.grid_with_margin("bound", bound, 1.05)?;
        // The optimised gait may reach any shape within the bound.
        let basis = self.model.build()?.basis().clone();
        require_uncoiled(&basis, circle_shapes(bound, 0.0), "bound", bound)?;
        Ok((bound, animal, grid))
    }
}

impl Default for OptimizeParams {
    fn default() -> Self {
        OptimizeParams {
            model: ModelParams::default(),
            objective: Objective::X,
            order: 3,
            bound: 10.0,
            amplitude: 8.0,
            offset: 0.0,
            iterations: 300,
            options: AnalysisOptions::default(),
        }
    }
}

/// A gait and its scores.
#[derive(Debug, Clone, Serialize)]
pub struct ScoredGait {
    /// Fourier coefficients.
    pub center: [f64; 2],
    /// a_k (w1, w2), k = 1..=K.
    pub cos: Vec<[f64; 2]>,
    /// b_k (w1, w2), k = 1..=K.
    pub sin: Vec<[f64; 2]>,
    /// Geometric value of the objective component.
    pub value: f64,
}

/// A centred circle and its geometric value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CircleScore {
    /// κ_mλ_s.
    pub amplitude: f64,
    /// Value of the objective component.
    pub value: f64,
}

/// Output of [`optimize`].
#[derive(Debug, Clone, Serialize)]
pub struct Optimization {
    /// Component maximised.
    pub objective: Objective,
    /// The optimal gait.
    pub optimum: ScoredGait,
    /// The optimum sampled at 120 phases (for plotting).
    pub path: Vec<[f64; 2]>,
    /// Direct RFT of the optimum.
    pub optimum_rft: Displacement,
    /// Best centred circle (of 40 amplitudes up to the bound).
    pub best_circle: CircleScore,
    /// The animal's circle value.
    pub animal_value: f64,
    /// animal_value / optimum value.
    pub animal_fraction: f64,
    /// RMS distance from the animal's circle to the optimum, minimised over phase shifts.
    pub distance_rms: f64,
    /// Hausdorff distance between the two paths.
    pub distance_hausdorff: f64,
    /// Ascent iterations used.
    pub iterations: usize,
}

/// Runs the optimisation (see the module doc).
pub fn optimize(params: &OptimizeParams) -> Result<Optimization> {
    let (bound, animal, grid) = params.checked()?;
    let analysis = params.options.sample_on(&params.model, grid)?;
    let height = analysis.height(params.options.bracket);
    let row = params.objective.row();
    let score = |g: &dyn Gait| -> Result<f64> { Ok(height.integrate(g)?[row]) };
    // Best centred circle: a dense scan (40 amplitudes up to the bound).
    let scan: Vec<(f64, f64)> = (1..=40)
        .map(|k| {
            let a = bound * k as f64 / 40.0;
            Ok((a, score(&Circle::new(a, 0.0)?)?))
        })
        .collect::<Result<_>>()?;
    let (amplitude, value) =
        scan.iter()
            .copied()
            .fold((bound, f64::MIN), |b, s| if s.1 > b.1 { s } else { b });
    let best_circle = CircleScore { amplitude, value };
    let mut starts = vec![Start {
        center: [0.0; 2],
        radius: amplitude,
        reverse: false,
    }];
    let shift = bound / 3.0;
    for reverse in [false, true] {
        for s in [shift, -shift] {
            let center = if params.objective == Objective::Y {
                [0.0, s]
            } else {
                [s, 0.0]
            };
            starts.push(Start {
                center,
                radius: 2.0 * bound / 3.0 - 1e-9,
                reverse,
            });
        }
    }
    let mut best: Option<(Fourier, f64, usize)> = None;
    for s in &starts {
        // A start may poke out of the grid by rounding; skip it rather than fail.
        let Ok(r) = ascend(
            &height,
            params.objective,
            params.order,
            *s,
            bound,
            params.iterations,
        ) else {
            continue;
        };
        if best.as_ref().is_none_or(|b| r.1 > b.1) {
            best = Some(r);
        }
    }
    let (opt, value, iterations) = best.ok_or_else(|| Error::Internal("no start gait".into()))?;
    let mut stats = analysis.stats;
    let optimum_rft = analysis.rft(&opt, params.options.steps, &mut stats)?.into();
    let animal_value = score(&animal)?;
    let (distance_rms, distance_hausdorff) = distances(&opt, &animal);
    Ok(Optimization {
        objective: params.objective,
        path: phases(&opt, 120).iter().map(|&t| opt.shape(t)).collect(),
        optimum: ScoredGait {
            center: opt.center,
            cos: opt.cos.clone(),
            sin: opt.sin.clone(),
            value,
        },
        optimum_rft,
        best_circle,
        animal_value,
        animal_fraction: if value != 0.0 {
            animal_value / value
        } else {
            0.0
        },
        distance_rms,
        distance_hausdorff,
        iterations,
    })
}
