//! Performance curves: geometric prediction against direct RFT along a family of gaits.
//!
//! - `amplitude`: serpenoid circles (centred, or about x_c = `offset`), Δx per cycle against
//!   κ_mλ_s (main text Fig. 5 ii),
//!   with the optimum located (golden-section search on the height-function integral; parabolic
//!   refinement of the sampled RFT curve);
//! - `offset`: circles of fixed amplitude (default 8) offset by x_c along w1, rotation Δθ per
//!   cycle against x_c (omega and differential turns, main text Fig. 6E), one series per drag
//!   ratio in `drag_ratios` (viscous) or the model's law;
//! - `sidewinding`: centred circles, Δ = √(Δx² + Δy²) from the x and y height functions
//!   (main text Fig. 9); the sidewinding contact model comes from the substrate parameters.
//!
//! One connection grid (half-width [`crate::analysis::options::RANGE_MARGIN`] × the largest amplitude) serves a whole
//! series, so the geometric curve costs one sampling plus cheap boundary integrals. Units: BL
//! and rad per cycle, in the model's frame (`mpc` included).

use crate::analysis::budget::Work;
use crate::analysis::options::AnalysisOptions;
use crate::analysis::predict::Displacement;
use crate::analysis::sampled::SampledModel;
use crate::error::{require_finite, require_range, Error, Result};
use crate::geometry::height::HeightFunction;
use crate::physics::coiling::{circle_shapes, require_uncoiled};
use crate::physics::params::ModelParams;
use crate::physics::simulate::require_steps;
use crate::physics::solve::SolverStats;
use crate::shape::gait::Circle;
use crate::shape::grid::Grid;
use serde::{Deserialize, Serialize};

/// Which curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum CurveKind {
    /// Δx against κ_mλ_s (centred circles).
    #[default]
    Amplitude,
    /// Δθ against the offset x_c.
    Offset,
    /// √(Δx² + Δy²) against κ_mλ_s.
    Sidewinding,
}

/// Inputs of [`curve`].
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(default)]
pub struct CurveParams {
    /// Substrate, body and frame.
    #[serde(flatten)]
    pub model: ModelParams,
    /// Which curve.
    pub kind: CurveKind,
    /// First abscissa (amplitude, or offset for `offset`); default 1 (amplitude) or 0.
    pub from: Option<f64>,
    /// Last abscissa; default 12 (amplitude) or 4 (offset).
    pub to: Option<f64>,
    /// Samples along the curve.
    pub points: usize,
    /// Circle amplitude for the `offset` curve.
    pub amplitude: f64,
    /// Gait centre x_c along w1 for the `amplitude` and `sidewinding` curves (default 0).
    pub offset: f64,
    /// Viscous drag ratios, one series each (empty: the model as given).
    pub drag_ratios: Vec<f64>,
    /// Compute the direct-RFT reference curve.
    pub rft: bool,
    /// Grid (one for the whole curve, from its largest gait), steps, bracket and mpc settings.
    #[serde(flatten)]
    pub options: AnalysisOptions,
}

impl Default for CurveParams {
    fn default() -> Self {
        CurveParams {
            model: ModelParams::default(),
            kind: CurveKind::Amplitude,
            from: None,
            to: None,
            points: 12,
            amplitude: 8.0,
            offset: 0.0,
            drag_ratios: Vec::new(),
            rft: true,
            options: AnalysisOptions::default(),
        }
    }
}

/// One gait on a curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurvePoint {
    /// Amplitude κ_mλ_s, or offset x_c for `offset`.
    pub x: f64,
    /// Height-function prediction; NaN (null in JSON) when the gait reads masked nodes.
    pub geometric: Displacement,
    /// Direct RFT (when requested; it needs no grid, so masked nodes do not withhold it).
    pub rft: Option<Displacement>,
    /// Share of the gait's area on masked nodes ([`HeightFunction::masked_fraction`]): filled
    /// from the sound nodes up to [`crate::geometry::MAX_FILLED_SHARE`], beyond it the
    /// reason `geometric` is withheld.
    pub masked: f64,
}

/// Where the curve peaks (amplitude and sidewinding curves).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Optimum {
    /// Abscissa of the geometric maximum.
    pub x: f64,
    /// The geometric maximum (Δx or Δ, BL per cycle).
    pub value: f64,
    /// Abscissa of the RFT maximum (parabola through the best sample and its neighbours).
    pub rft_x: Option<f64>,
    /// The RFT maximum.
    pub rft_value: Option<f64>,
}

/// One series (one drag ratio, or the model as given).
#[derive(Debug, Clone, Serialize)]
pub struct CurveSeries {
    /// The drag ratio of this series (viscous override), if any.
    pub drag_ratio: Option<f64>,
    /// Samples.
    pub points: Vec<CurvePoint>,
    /// Peak (amplitude and sidewinding).
    pub optimum: Option<Optimum>,
    /// Body-velocity solves.
    pub solver: SolverStats,
}

/// Output of [`curve`].
#[derive(Debug, Clone, Serialize)]
pub struct Curve {
    /// Which curve.
    pub kind: CurveKind,
    /// Series.
    pub series: Vec<CurveSeries>,
}

/// Computes the curve (see the module doc).
pub fn curve(params: &CurveParams) -> Result<Curve> {
    let grid = params.sample_grid()?;
    params.work()?.check(params.options.force)?;
    let mut series = Vec::new();
    for (drag_ratio, model) in params.models() {
        let analysis = SampledModel::new(&model, grid, &params.options.mpc)?;
        series.push(curve_series(&analysis, params, drag_ratio)?);
    }
    Ok(Curve {
        kind: params.kind,
        series,
    })
}

/// Accepted points on a curve.
pub const POINTS: (usize, usize) = (2, 1000);

impl CurveParams {
    /// The abscissae `from..=to` (defaults by kind), checked.
    fn abscissae(&self) -> Result<(f64, f64, Vec<f64>)> {
        require_range("points", self.points, POINTS.0, POINTS.1)?;
        let offset_kind = self.kind == CurveKind::Offset;
        let from = require_finite(
            "from",
            self.from.unwrap_or(if offset_kind { 0.0 } else { 1.0 }),
        )?;
        let to = require_finite(
            "to",
            self.to.unwrap_or(if offset_kind { 4.0 } else { 12.0 }),
        )?;
        let centre = require_finite("offset", self.offset)?;
        let kind = format!("{:?}", self.kind).to_lowercase();
        if to <= from {
            return Err(Error::param(
                "to",
                format!("{to} must be above `from` {from} for an {kind} curve"),
            ));
        }
        if !offset_kind && centre == 0.0 && from <= 0.0 {
            return Err(Error::param(
                "from",
                format!("{from} must be > 0 (the first gait's amplitude)"),
            ));
        }
        if !offset_kind && from <= centre.abs() {
            return Err(Error::param("from", format!("{from} must exceed |`offset`| = {} (the gait radius is the amplitude minus |offset|)", centre.abs())));
        }
        if offset_kind && from.abs().max(to.abs()) >= self.amplitude {
            let (name, x) = if from.abs() >= to.abs() {
                ("from", from)
            } else {
                ("to", to)
            };
            return Err(Error::param(
                name,
                format!(
                    "offset {x} must be smaller in size than `amplitude` {}",
                    self.amplitude
                ),
            ));
        }
        let xs = (0..self.points)
            .map(|k| from + (to - from) * k as f64 / (self.points - 1) as f64)
            .collect();
        Ok((from, to, xs))
    }

    /// One model per series: the model at every drag ratio of `drag_ratios`, or as given.
    fn models(&self) -> Vec<(Option<f64>, ModelParams)> {
        if self.drag_ratios.is_empty() {
            return vec![(None, self.model.clone())];
        }
        let m = |d: f64| ModelParams {
            drag_ratio: Some(d),
            ..self.model.clone()
        };
        self.drag_ratios.iter().map(|&d| (Some(d), m(d))).collect()
    }

    /// The work of every series' grid together ([`Work`]; no solve).
    pub fn work(&self) -> Result<Work> {
        let grid = self.sample_grid()?;
        self.models().iter().try_fold(Work::default(), |w, (_, m)| {
            Ok(w.plus(Work::of_model(m, &grid)?))
        })
    }

    /// The one grid every series samples: `range`, or the margin × the largest gait.
    /// Direct RFT's steps are checked here too, so that they are refused before any solve.
    pub fn sample_grid(&self) -> Result<Grid> {
        if self.rft {
            require_steps(self.options.steps)?;
        }
        let (from, to, _) = self.abscissae()?;
        let (what, extent) = if self.kind == CurveKind::Offset {
            ("amplitude", self.amplitude)
        } else {
            ("to", to)
        };
        let grid = self.options.grid_for(what, extent)?;
        let basis = self.model.build()?.basis().clone();
        match self.kind {
            CurveKind::Offset => {
                for x in [from, to] {
                    require_uncoiled(
                        &basis,
                        circle_shapes(self.amplitude, x),
                        "amplitude",
                        self.amplitude,
                    )?;
                }
            }
            _ => require_uncoiled(&basis, circle_shapes(to, self.offset), "to", to)?,
        }
        Ok(grid)
    }
}

/// One series of [`curve`] on an already sampled model (`drag_ratio` only labels it).
pub fn curve_series(
    analysis: &SampledModel,
    params: &CurveParams,
    drag_ratio: Option<f64>,
) -> Result<CurveSeries> {
    let offset_kind = params.kind == CurveKind::Offset;
    let (from, to, xs) = params.abscissae()?;
    let centre = params.offset;
    let o = &params.options;
    let height = analysis.height(o.bracket);
    let mut stats = analysis.stats;
    let gait = |x: f64| match offset_kind {
        true => Circle::new(params.amplitude, x),
        false => Circle::new(x, centre),
    };
    let mut points = Vec::with_capacity(xs.len());
    for &x in &xs {
        let g = gait(x)?;
        let (geometric, masked) = match height.integrate_filled(&g)? {
            Ok((d, share)) => (d.into(), share),
            Err(share) => ([f64::NAN; 3].into(), share),
        };
        let rft = match params.rft {
            true => Some(analysis.rft(&g, o.steps, &mut stats)?.into()),
            false => None,
        };
        points.push(CurvePoint {
            x,
            geometric,
            rft,
            masked,
        });
    }
    let score = |d: &Displacement| {
        if params.kind == CurveKind::Sidewinding {
            d.bl
        } else {
            d.dx
        }
    };
    let optimum = match offset_kind || points.iter().all(|p| p.masked > 0.0) {
        true => None,
        false => Some(locate_optimum(
            &height,
            &points,
            &score,
            (from, to),
            centre,
        )?),
    };
    Ok(CurveSeries {
        drag_ratio,
        points,
        optimum,
        solver: stats,
    })
}

/// Golden-section search of the geometric score around the best sample; parabolic peak of
/// the RFT samples. Masked gaits score −∞, so the search stays where the prediction exists.
fn locate_optimum(
    height: &HeightFunction,
    points: &[CurvePoint],
    score: &dyn Fn(&Displacement) -> f64,
    (from, to): (f64, f64),
    centre: f64,
) -> Result<Optimum> {
    let finite = |v: f64| if v.is_finite() { v } else { f64::NEG_INFINITY };
    let best = |f: &dyn Fn(&CurvePoint) -> f64| {
        (0..points.len())
            .max_by(|&a, &b| finite(f(&points[a])).total_cmp(&finite(f(&points[b]))))
            .unwrap_or(0)
    };
    let k = best(&|p| score(&p.geometric));
    let (mut a, mut b) = (
        points[k.saturating_sub(1)].x,
        points[(k + 1).min(points.len() - 1)].x,
    );
    let eval = |x: f64| -> Result<f64> {
        let g = Circle::new(x.clamp(from, to), centre)?;
        Ok(height
            .integrate_unmasked(&g)?
            .map_or(f64::NEG_INFINITY, |d| score(&d.into())))
    };
    let phi = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (b - phi * (b - a), a + phi * (b - a));
    let (mut fc, mut fd) = (eval(c)?, eval(d)?);
    for _ in 0..40 {
        if fc > fd {
            (b, d, fd) = (d, c, fc);
            c = b - phi * (b - a);
            fc = eval(c)?;
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + phi * (b - a);
            fd = eval(d)?;
        }
    }
    let x = 0.5 * (a + b);
    let (mut rft_x, mut rft_value) = (None, None);
    if points.iter().all(|p| p.rft.is_some()) {
        let s = |i: usize| points[i].rft.as_ref().map_or(0.0, score);
        let j = best(&|p| p.rft.as_ref().map_or(f64::MIN, score));
        let (xj, yj) = (points[j].x, s(j));
        (rft_x, rft_value) = (Some(xj), Some(yj));
        if j > 0 && j + 1 < points.len() {
            // Vertex of the parabola through three equally spaced samples.
            let (y0, y2, h) = (s(j - 1), s(j + 1), points[j + 1].x - xj);
            let den = y0 - 2.0 * yj + y2;
            if den < 0.0 {
                let u = 0.5 * (y0 - y2) / den;
                rft_x = Some(xj + u * h);
                rft_value = Some(yj - 0.25 * (y0 - y2) * u);
            }
        }
    }
    Ok(Optimum {
        x,
        value: eval(x)?,
        rft_x,
        rft_value,
    })
}
