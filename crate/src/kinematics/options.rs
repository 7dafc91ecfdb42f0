//! The options of the `pca` command ([`PcaOptions`]): how files are read (format, columns,
//! likelihood cut-off, frame rate, nodes, gaps, head end), how midlines are resampled and
//! smoothed (N points, σ as a fraction of the body length), how λ_s is found, and what the
//! report includes. Every stage of kinematics that takes them (loading, pooling, the report)
//! reads them from here, and [`PcaOptions::check`] checks their domains; lengths in file units.

use crate::error::{require_non_negative, require_positive, require_range, Error, Result};
use crate::kinematics::curvature::LambdaSMode;
use crate::kinematics::midline::prep::Head;
use crate::kinematics::midline::{dlc, Format};

/// Accepted points per resampled midline: 1000 keep the N × N covariance at 8 MB and its
/// eigen-decomposition fast.
pub const POINTS: (usize, usize) = (4, 1000);
/// Accepted modes to report (and never more than the points): 50 bound the sine fits, each a
/// scan over n.
pub const MODES: (usize, usize) = (1, 50);
/// Accepted nodes per axis of the (w₁, w₂) density.
pub const DENSITY_GRID: (usize, usize) = (2, 1000);
/// Accepted lengths of a filled gap, in frames: no file holds more frames than midline points
/// ([`crate::kinematics::midline::limits::LIMITS`]), so a longer gap cannot occur.
pub const FILL_GAPS: (usize, usize) = (0, crate::kinematics::midline::limits::LIMITS.points);
/// Accepted Gaussian smoothing σ, body lengths: beyond half the body the kernel flattens the
/// curvature it is meant to denoise.
pub const SMOOTH: (f64, f64) = (0.0, 0.5);

/// Options of the `pca` command (the CLI contract; fields are only ever added).
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(default)]
pub struct PcaOptions {
    /// The text format, `None` (`auto`) to detect it; read from `auto`, `csv`, `wcon`, `dlc`
    /// or `json` ([`Format::parse`]).
    #[serde(deserialize_with = "Format::deserialize_choice")]
    pub format: Option<Format>,
    /// N, points per resampled midline.
    pub points: usize,
    /// K, modes to report.
    pub modes: usize,
    /// Long CSV column overrides.
    pub frame_col: Option<String>,
    /// Long CSV point column override.
    pub point_col: Option<String>,
    /// Long CSV x column override.
    pub x_col: Option<String>,
    /// Long CSV y column override.
    pub y_col: Option<String>,
    /// Smoothing: `None` (default) chooses a penalised smoother from the data
    /// (`crate::kinematics::smoothing`); `Some(σ)` is a Gaussian kernel along the body, σ as a
    /// fraction of the body length; `Some(0)` interpolates exactly.
    pub smooth: Option<f64>,
    /// How λ_s is found: `auto` (the user value if given, else zero crossings), `zero_crossings`
    /// (2 × mean arc length between adjacent zero crossings of κ, per trial, falling back to L/n
    /// for trials without crossings), `waves` (L/n, n from the sine fit of mode 1) or `user`.
    pub lambda_s_mode: LambdaSMode,
    /// λ_s in file units, for `user`.
    pub lambda_s: Option<f64>,
    /// DeepLabCut points below this likelihood are missing (0 keeps all; default
    /// [`crate::kinematics::midline::dlc::DEFAULT_MIN_LIKELIHOOD`]).
    pub min_likelihood: f64,
    /// Frame rate, for files without times (t = frame / fps).
    pub fps: Option<f64>,
    /// Node (body part) names to use as the midline, in order, for files that name their
    /// points (DeepLabCut, SLEAP, NWB); `None` keeps each file's own order.
    pub nodes: Option<Vec<String>>,
    /// Fill runs of at most this many missing frames per point by interpolation in time (0 = off).
    pub fill_gaps: usize,
    /// Head end of the point lists: `first`, `last` or `auto` (the end leading the motion).
    pub head: Head,
    /// Add per-trial projections on the K modes.
    pub include_projections: bool,
    /// Add per-trial projections on 3 modes (3-D trajectory views).
    pub include_projections3: bool,
    /// Add the list of cycles.
    pub include_cycles: bool,
    /// Add the template summary (mean ± sd over cycles).
    pub include_template: bool,
    /// Add the (w₁, w₂) density.
    pub include_density: bool,
    /// Grid size of the density.
    pub density_grid: usize,
    /// Add the N × N covariance matrix of κλ_s.
    pub include_covariance: bool,
}

impl Default for PcaOptions {
    fn default() -> Self {
        PcaOptions {
            format: None,
            points: 100,
            modes: 2,
            frame_col: None,
            point_col: None,
            x_col: None,
            y_col: None,
            smooth: None,
            lambda_s_mode: LambdaSMode::Auto,
            lambda_s: None,
            min_likelihood: dlc::DEFAULT_MIN_LIKELIHOOD,
            fps: None,
            nodes: None,
            fill_gaps: 0,
            head: Head::First,
            include_projections: false,
            include_projections3: false,
            include_cycles: false,
            include_template: false,
            include_density: false,
            density_grid: 40,
            include_covariance: false,
        }
    }
}

impl PcaOptions {
    /// Checks every option against its domain (the names of format, head and λ_s mode were
    /// checked when read); a λ_s mode `user` needs a λ_s.
    pub fn check(&self) -> Result<()> {
        let o = self;
        require_range("points", o.points, POINTS.0, POINTS.1)?;
        require_range("modes", o.modes, MODES.0, o.points.min(MODES.1))?;
        require_range(
            "density_grid",
            o.density_grid,
            DENSITY_GRID.0,
            DENSITY_GRID.1,
        )?;
        require_range("fill_gaps", o.fill_gaps, FILL_GAPS.0, FILL_GAPS.1)?;
        if let Some(s) = o.smooth {
            require_non_negative("smooth", s)?;
            if s > SMOOTH.1 {
                return Err(Error::param(
                    "smooth",
                    format!(
                        "must be in [{}, {}] body lengths, got {s}",
                        SMOOTH.0, SMOOTH.1
                    ),
                ));
            }
        }
        let (lo, hi) = crate::kinematics::midline::dlc::MIN_LIKELIHOOD_RANGE;
        if !(lo..=hi).contains(&o.min_likelihood) {
            return Err(Error::param(
                "min_likelihood",
                format!("must be in [{lo}, {hi}], got {}", o.min_likelihood),
            ));
        }
        if let Some(l) = o.lambda_s {
            require_positive("lambda_s", l)?;
        }
        if let Some(f) = o.fps {
            require_positive("fps", f)?;
        }
        if o.lambda_s_mode == LambdaSMode::User && o.lambda_s.is_none() {
            return Err(Error::param(
                "lambda_s",
                "lambda_s_mode `user` needs a lambda_s value",
            ));
        }
        Ok(())
    }
}
