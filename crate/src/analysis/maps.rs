//! CLI/bindings entry points for maps and gait integrals: `height` and `gait-integral`.
//!
//! - [`height_map`]: the connection rows (quiver plots), dA and DA = dA + [A₁, A₂] on the grid,
//!   and in the mpc frame the offset β = (β_x, β_y, β_θ) of [`crate::geometry::minimum_perturbation`];
//! - [`gait_integral`]: one gait ([`GaitSpec`]: circle, offset circle, ellipse, Fourier series,
//!   polyline) integrated over dA and DA, the Stokes cross-check ∮A·dα, the exp-map corrected
//!   displacement e^{Δ} and (optionally) direct RFT, all in one frame.
//!
//! Units: x, y in BL, θ in rad per cycle; w dimensionless (κλ_s). Field arrays are row-major,
//! index i·m + j with i the w1 index, on `axis` for both w1 and w2.

use crate::analysis::options::AnalysisOptions;
use crate::analysis::predict::Displacement;
use crate::analysis::sampled::{FlaggedNodes, SampledModel};
use crate::error::{Error, Result};
use crate::geometry::height::{exp_corrected, line_integral};
use crate::geometry::minimum_perturbation::MpcStats;
use crate::physics::body::Frame;
use crate::physics::params::ModelParams;
use crate::physics::solve::SolverStats;
use crate::shape::extent::extent;
use crate::shape::gait::{orientation, signed_area, Circle, Ellipse, Fourier, Gait, Polyline};
use crate::shape::grid::{Grid, ScalarField};
use serde::{Deserialize, Serialize};

/// A gait description, as JSON (`{"kind": "ellipse", "a": 6, "b": 3, "phi": 0.3}`) or parsed
/// from the CLI forms of [`GaitSpec::parse`].
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum GaitSpec {
    /// Centred serpenoid circle of amplitude κ_mλ_s (clockwise: head-to-tail wave).
    Circle { amplitude: f64 },
    /// Circle of outer extent `amplitude` centred at (`offset`, 0) (turning, main text).
    Offset { amplitude: f64, offset: f64 },
    /// w = c + R(φ)(a sin t, b cos t).
    Ellipse {
        a: f64,
        b: f64,
        #[serde(default)]
        phi: f64,
        #[serde(default)]
        center: [f64; 2],
    },
    /// Fourier series, `cos[k-1]`, `sin[k-1]` the (w1, w2) coefficients of harmonic k.
    Fourier {
        center: [f64; 2],
        cos: Vec<[f64; 2]>,
        sin: Vec<[f64; 2]>,
    },
    /// Closed polygon through the points, in order.
    Polyline { points: Vec<[f64; 2]> },
}

impl Default for GaitSpec {
    fn default() -> Self {
        GaitSpec::Circle { amplitude: 6.0 }
    }
}

impl GaitSpec {
    /// Parses `circle:r`, `offset:r,xc` or `ellipse:a,b,phi` (files go through
    /// [`GaitSpec::from_points_text`]).
    pub fn parse(text: &str) -> Result<Self> {
        let (kind, args) = text.split_once(':').unwrap_or((text, ""));
        let nums: Vec<f64> = args
            .split(',')
            .filter(|s| !s.trim().is_empty())
            .map(|s| match s.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(Error::param(
                    "gait",
                    format!("`{s}` is not a finite number"),
                )),
            })
            .collect::<Result<_>>()?;
        let want = |n: usize| -> Result<()> {
            if nums.len() == n {
                Ok(())
            } else {
                Err(Error::param(
                    "gait",
                    format!("`{kind}` takes {n} numbers, got `{args}`"),
                ))
            }
        };
        match kind {
            "circle" => want(1).map(|_| GaitSpec::Circle { amplitude: nums[0] }),
            "offset" => want(2).map(|_| GaitSpec::Offset {
                amplitude: nums[0],
                offset: nums[1],
            }),
            "ellipse" => want(3).map(|_| GaitSpec::Ellipse {
                a: nums[0],
                b: nums[1],
                phi: nums[2],
                center: [0.0; 2],
            }),
            other => Err(Error::param(
                "gait",
                format!("unknown gait `{other}` (circle:r | offset:r,xc | ellipse:a,b,phi | FILE)"),
            )),
        }
    }

    /// A polyline from text with two numbers (w1, w2) per line, separated by commas, tabs or
    /// spaces; blank lines, `#` comments and a non-numeric header line are skipped.
    pub fn from_points_text(text: &str, file: &str) -> Result<Self> {
        let mut points = Vec::new();
        for (k, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let cols: Vec<&str> = line
                .split(|c: char| c == ',' || c.is_whitespace())
                .filter(|s| !s.is_empty())
                .collect();
            let parsed: Option<Vec<f64>> = cols.iter().map(|c| c.parse().ok()).collect();
            match parsed {
                Some(v) if v.len() >= 2 => points.push([v[0], v[1]]),
                _ if points.is_empty() && k == 0 => continue,
                _ => {
                    return Err(Error::Parse {
                        file: file.into(),
                        line: Some(k + 1),
                        message: format!("expected two numbers w1, w2, got `{line}`"),
                    })
                }
            }
        }
        Polyline::new(points.clone()).map_err(|e| Error::Data {
            file: file.into(),
            message: e.to_string(),
        })?;
        Ok(GaitSpec::Polyline { points })
    }

    /// The gait.
    pub fn build(&self) -> Result<Box<dyn Gait>> {
        Ok(match self {
            GaitSpec::Circle { amplitude } => Box::new(Circle::new(*amplitude, 0.0)?),
            GaitSpec::Offset { amplitude, offset } => Box::new(Circle::new(*amplitude, *offset)?),
            GaitSpec::Ellipse { a, b, phi, center } => {
                Box::new(Ellipse::new(*center, *a, *b, *phi)?)
            }
            GaitSpec::Fourier { center, cos, sin } => {
                Box::new(Fourier::new(*center, cos.clone(), sin.clone())?)
            }
            GaitSpec::Polyline { points } => Box::new(Polyline::new(points.clone())?),
        })
    }
}

/// Inputs of [`gait_integral`].
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(default)]
pub struct GaitIntegralParams {
    /// Substrate, body and frame (`head`, `mean`, `mpc`).
    #[serde(flatten)]
    pub model: ModelParams,
    /// The gait.
    pub gait: GaitSpec,
    /// Also integrate the gait with direct RFT.
    pub rft: bool,
    /// Grid, range (default from the gait's extent), steps and mpc settings.
    #[serde(flatten)]
    pub options: AnalysisOptions,
}

impl GaitIntegralParams {
    /// The gait and the grid [`gait_integral`] samples (its range from the gait's extent).
    pub fn sampled_on(&self) -> Result<(Box<dyn Gait>, Grid)> {
        let gait = self.gait.build()?;
        if self.rft {
            crate::physics::simulate::require_steps(self.options.steps)?;
        }
        let grid = self.options.grid_for("gait", extent(gait.as_ref()))?;
        Ok((gait, grid))
    }
}

impl Default for GaitIntegralParams {
    fn default() -> Self {
        GaitIntegralParams {
            model: ModelParams::default(),
            gait: GaitSpec::default(),
            rft: true,
            options: AnalysisOptions::default(),
        }
    }
}

/// Output of [`gait_integral`].
#[derive(Debug, Clone, Serialize)]
pub struct GaitIntegral {
    /// Frame of every displacement.
    pub frame: Frame,
    /// Grid half-width used.
    pub range: f64,
    /// Signed area ½∮(w1 dw2 − w2 dw1) (negative = clockwise).
    pub area: f64,
    /// "clockwise" or "counter-clockwise".
    pub orientation: &'static str,
    /// ∬ dA (signed by the orientation).
    pub curl: Displacement,
    /// ∬ DA = ∬ (dA + [A₁, A₂]).
    pub total: Displacement,
    /// ∮ A·dα (equals `curl` by Stokes up to discretisation).
    pub line: Displacement,
    /// e^{curl}: exp-map corrected displacement from the cycle-averaged body velocity.
    pub exp_map: Displacement,
    /// Direct RFT net pose per cycle (when requested).
    pub rft: Option<Displacement>,
    /// mpc solver record (mpc only).
    pub mpc: Option<MpcStats>,
}

/// Integrates one gait (see the module doc).
pub fn gait_integral(params: &GaitIntegralParams) -> Result<GaitIntegral> {
    let (gait, grid) = params.sampled_on()?;
    let range = grid.half_width();
    let analysis = params.options.sample_on(&params.model, grid)?;
    let curl = analysis.height(false).integrate(gait.as_ref())?;
    let total = analysis.height(true).integrate(gait.as_ref())?;
    let line = line_integral(analysis.connection(), gait.as_ref())?;
    let mut stats = analysis.stats;
    let rft = match params.rft {
        true => Some(
            analysis
                .rft(gait.as_ref(), params.options.steps, &mut stats)?
                .into(),
        ),
        false => None,
    };
    Ok(GaitIntegral {
        frame: analysis.frame,
        range,
        area: signed_area(gait.as_ref()),
        orientation: orientation(gait.as_ref()),
        curl: curl.into(),
        total: total.into(),
        line: line.into(),
        exp_map: exp_corrected(curl).into(),
        rft,
        mpc: analysis.mpc.as_ref().map(|m| m.stats),
    })
}

/// Inputs of [`height_map`].
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(default)]
pub struct HeightParams {
    /// Substrate, body and frame.
    #[serde(flatten)]
    pub model: ModelParams,
    /// Grid nodes per axis (11…201 are practical; mpc included), the half-width `range`
    /// (required: a height map has no gait to take it from) and mpc settings.
    #[serde(flatten)]
    pub options: AnalysisOptions,
}

/// Output of [`height_map`]: row-major fields on `axis` × `axis`.
#[derive(Debug, Clone, Serialize)]
pub struct HeightMap {
    /// Frame of every field.
    pub frame: Frame,
    /// Node coordinates of both axes.
    pub axis: Vec<f64>,
    /// A: `connection[row][col]`, rows x, y, θ, columns w1, w2 (for quiver plots).
    pub connection: [[Vec<f64>; 2]; 3],
    /// dA for rows x, y, θ.
    pub curl: [Vec<f64>; 3],
    /// DA = dA + [A₁, A₂] for rows x, y, θ.
    pub total: [Vec<f64>; 3],
    /// mpc offset from the mean frame: β_x, β_y (BL), β_θ (rad) (mpc only).
    pub beta: Option<[Vec<f64>; 3]>,
    /// Linearity-ansatz residual of the connection regression at every node.
    pub residual: Vec<f64>,
    /// mpc solver record (mpc only).
    pub mpc: Option<MpcStats>,
    /// Body-velocity solves used to sample A.
    pub solver: SolverStats,
    /// The failed (masked) and ambiguous nodes as `[w1, w2]`.
    #[serde(flatten)]
    pub flagged: FlaggedNodes,
}

/// The model of `params` sampled on its grid (`range` is required).
pub fn sample_height(params: &HeightParams) -> Result<SampledModel> {
    params.options.sample_on(&params.model, params.grid()?)
}

impl HeightParams {
    /// The grid of the map: `range` is required.
    pub fn grid(&self) -> Result<Grid> {
        let range = self.options.range.ok_or_else(|| {
            Error::param("range", "a height map needs the grid half-width `range`")
        })?;
        Grid::symmetric(range, self.options.grid)
    }
}

/// Samples the connection and height functions on a grid (see the module doc).
pub fn height_map(params: &HeightParams) -> Result<HeightMap> {
    Ok(HeightMap::of(&sample_height(params)?))
}

impl HeightMap {
    /// Every field of an already sampled model.
    pub fn of(analysis: &SampledModel) -> HeightMap {
        let vals = |f: &ScalarField| f.values().to_vec();
        let field = analysis.connection();
        let (curl, total) = (analysis.height(false), analysis.height(true));
        HeightMap {
            frame: analysis.frame,
            axis: analysis.grid().axis(),
            connection: field.entries.each_ref().map(|row| row.each_ref().map(vals)),
            curl: curl.components.each_ref().map(vals),
            total: total.components.each_ref().map(vals),
            beta: analysis.mpc.as_ref().map(|m| m.beta.each_ref().map(vals)),
            residual: vals(&analysis.base.residual),
            mpc: analysis.mpc.as_ref().map(|m| m.stats),
            solver: analysis.stats,
            flagged: analysis.flagged(),
        }
    }
}
