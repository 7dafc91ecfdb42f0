//! The `pca` pipeline: midline files → resampled midlines → κλ_s → pooled PCA → report.
//!
//! Steps (SI "Curvature measurements" and "Principal components analysis" of Rieser, Chong
//! et al. 2024): read every file ([`crate::kinematics::midline`]); order points head to tail, fill short
//! gaps if asked, set times from `fps`; skip and count frames with a missing point or a
//! degenerate shape; resample each frame to `points` points evenly spaced in arc length
//! ([`crate::kinematics::resample`]), optionally smooth; take κ(s) ([`crate::kinematics::curvature`]); make it
//! non-dimensional with λ_s per trial (one animal); pool all frames of all trials into one
//! PCA ([`crate::kinematics::pca`]); project, cut cycles and fit templates ([`crate::kinematics::template`]).
//! Lengths in the report are in the files' units (mm for WCON); κλ_s, modes and projections
//! are non-dimensional. Layout: frame-major, `points` values per frame.

pub use super::loading::{load_files, read_files, FileFacts, Inputs, Source};
pub use super::pooling::{curvatures, pool, pool_denoised, Counts, Pooled, TrialCurvature};
use crate::error::{Error, Result};
use crate::kinematics::midline::prep;
use crate::kinematics::midline::Trial;
use crate::kinematics::options::PcaOptions;
pub use crate::kinematics::pca::ModeFit;
use crate::kinematics::pca::{wrap, Pca};
use crate::kinematics::plausibility::{self, Facts};
use crate::kinematics::smoothing::{noise_covariance, Smoother, SmoothingReport};
use crate::kinematics::template::{self, Cycle, Density, Template};

/// Projections of one trial, frame by frame.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Projection {
    /// Trial name.
    pub trial: String,
    /// Frame numbers of the used frames.
    pub frame: Vec<f64>,
    /// Times (s), `null` where unknown.
    #[serde(default)]
    pub t: Vec<Option<f64>>,
    /// w[k] = (w₁, …, w_K) at frame k.
    pub w: Vec<Vec<f64>>,
}

/// Per-trial facts, with the trial's own template (in the report with `include_template`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct TrialSummary {
    /// Trial name.
    pub trial: String,
    /// Frames of this trial in the PCA.
    pub frames_used: usize,
    /// Median body length, file units.
    pub body_length: f64,
    /// λ_s used for this trial, file units.
    pub lambda_s: f64,
    /// Mean ± sd over this trial's cycles; `null` without a full cycle.
    pub template: Option<Template>,
}

/// Result of the `pca` command.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PcaReport {
    /// Frames in all files.
    pub frames_total: usize,
    /// Frames that entered the PCA.
    pub frames_used: usize,
    /// frames_total − frames_used.
    pub frames_skipped: usize,
    /// Of the skipped frames, those with a missing point.
    pub frames_missing: usize,
    /// Of the skipped frames, those with duplicate adjacent points or zero length.
    pub frames_degenerate: usize,
    /// Point values filled by `fill_gaps`.
    pub gaps_filled: usize,
    /// DeepLabCut points set missing for a likelihood below `min_likelihood`.
    pub points_dropped_low_likelihood: usize,
    /// Single missing interior points filled from their neighbours along the body
    /// ([`prep::bridge`]), after `fill_gaps`.
    pub points_bridged: usize,
    /// Trials (animals) with at least one used frame.
    pub trials: usize,
    /// Trials whose point order was reversed to put the head first.
    pub trials_reversed: usize,
    /// N.
    pub points: usize,
    /// Median body length over used frames, file units.
    pub body_length: f64,
    /// λ_s, file units (mean over used frames of the per-trial values).
    pub lambda_s: f64,
    /// `zero_crossings`, `waves`, `user`, or `zero_crossings+waves` when some trials fell back.
    pub lambda_s_source: String,
    /// All eigenvalue fractions, descending, summing to 1.
    pub variance_fraction: Vec<f64>,
    /// K modes of length N, scaled so that a pure sine has amplitude 1 (see `crate::kinematics::pca`).
    pub modes: Vec<Vec<f64>>,
    /// Sine fit of each reported mode.
    pub fit: Vec<ModeFit>,
    /// φ₂ − φ₁ in (−π, π]: ≈ +π/2 for a sin/cos pair under the sign convention.
    pub phase_relation: f64,
    /// Sense of the (w₁, w₂) path over all frames: `clockwise` (head-to-tail wave),
    /// `counter-clockwise` or `none`.
    pub direction: String,
    /// Per-trial projections on the K modes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub projections: Option<Vec<Projection>>,
    /// Per-trial projections on 3 modes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub projections3: Option<Vec<Projection>>,
    /// Every gait cycle.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cycles: Option<Vec<Cycle>>,
    /// Template summary; `null` inside the option if no full cycle was found.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub template: Option<Option<Template>>,
    /// Per-trial summaries (with `include_template`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trial_templates: Option<Vec<TrialSummary>>,
    /// Density of (w₁, w₂).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density: Option<Density>,
    /// Covariance of κλ_s, N rows of N.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub covariance: Option<Vec<Vec<f64>>>,
    /// The smoothing used: `{method, value, noise, frames_excluded}` (see `crate::kinematics::smoothing`).
    pub smoothing: SmoothingReport,
    /// Plausibility warnings (`crate::kinematics::plausibility`); empty when all looks right.
    pub warnings: Vec<String>,
    /// What each file was read as: format, units, frame rate, nodes (absent without files).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub sources: Vec<Source>,
}

/// Runs the whole `pca` command on `(file name, file bytes or text)` pairs.
pub fn analyze<B: AsRef<[u8]>>(files: &[(String, B)], opts: &PcaOptions) -> Result<PcaReport> {
    opts.check()?;
    if files.is_empty() {
        return Err(Error::param("files", "no input file"));
    }
    analyze_inputs(Inputs::whole(files, opts)?, opts)
}

/// Runs the `pca` command on files read by [`Inputs`] (every file ended).
pub fn analyze_inputs(inputs: Inputs, opts: &PcaOptions) -> Result<PcaReport> {
    opts.check()?;
    let (names, trials, facts) = inputs.finish()?;
    analyze_loaded(trials, &facts, opts, &names.join(", "))
}

/// The pipeline after reading; `what` names the input in error messages.
pub fn analyze_trials(trials: Vec<Trial>, opts: &PcaOptions, what: &str) -> Result<PcaReport> {
    analyze_loaded(trials, &FileFacts::default(), opts, what)
}

fn analyze_loaded(
    trials: Vec<Trial>,
    facts: &FileFacts,
    opts: &PcaOptions,
    what: &str,
) -> Result<PcaReport> {
    analyze_motion(trials, facts, opts, what).map(|r| r.0)
}

/// The used frames of one trial with their world poses and (w₁, w₂): what
/// [`crate::kinematics::observe`] measures the motion from.
#[derive(Debug, Clone)]
pub struct TrialMotion {
    /// Trial name.
    pub trial: String,
    /// Frame numbers of the used frames.
    pub frames: Vec<f64>,
    /// Times (s) where known.
    pub t: Vec<Option<f64>>,
    /// Mean-frame world pose (x, y in file units, θ rad) of each used frame.
    pub poses: Vec<[f64; 3]>,
    /// Head point of each used frame, file units.
    pub heads: Vec<[f64; 2]>,
    /// Body length of each used frame, file units.
    pub lengths: Vec<f64>,
    /// (w₁, w₂) of each used frame.
    pub w: Vec<[f64; 2]>,
    /// λ_s of this trial, file units.
    pub lambda_s: f64,
}

/// The `pca` report and each trial's [`TrialMotion`].
pub fn analyze_motion(
    mut trials: Vec<Trial>,
    facts: &FileFacts,
    opts: &PcaOptions,
    what: &str,
) -> Result<(PcaReport, Vec<TrialMotion>)> {
    opts.check()?;
    let n = opts.points;
    let mut gaps_filled = 0;
    let mut bridged = prep::Bridged::default();
    let mut trials_reversed = 0;
    for t in &mut trials {
        trials_reversed += usize::from(prep::orient(t, opts.head));
        gaps_filled += prep::fill_gaps(t, opts.fill_gaps);
        let b = prep::bridge(t);
        bridged.points += b.points;
        bridged.frames += b.frames;
        if let Some(fps) = opts.fps {
            prep::set_times(t, fps);
        }
    }
    let smoother = Smoother::of(opts.smooth, &trials);
    let (mut tcs, counts) = curvatures(trials, n, &smoother);
    let used: usize = tcs.iter().map(|t| t.lengths.len()).sum();
    if used < 2 {
        let mut bad = counts
            .first_bad
            .as_deref()
            .map(|b| format!("; first degenerate frame: {b}"))
            .unwrap_or_default();
        if facts.dropped_low_likelihood > 0 {
            bad.push_str(&format!(
                "; {} points were below min_likelihood {} (lower it to keep them)",
                facts.dropped_low_likelihood, opts.min_likelihood
            ));
        }
        return Err(Error::Data {
            file: what.to_string(),
            message: format!(
                "at least 2 frames are needed (found {used} usable of {}: {} have a missing point, {} are degenerate{bad})",
                counts.total, counts.missing, counts.degenerate
            ),
        });
    }
    let jj = match &smoother {
        Smoother::Penalised(c) => smoother
            .penalised(c.points)
            .and_then(|w| noise_covariance(&w, c.points, n))
            .map(|jj| (c.noise * c.noise, jj)),
        _ => None,
    };
    let pooled = pool_denoised(
        &mut tcs,
        n,
        opts,
        what,
        jj.as_ref().map(|(s2, jj)| (*s2, jj.as_slice())),
    )?;
    let pca = &pooled.pca;
    let project = |k: usize| -> Vec<Projection> {
        tcs.iter()
            .zip(&pooled.data)
            .map(|(tc, d)| Projection {
                trial: tc.name.clone(),
                frame: tc.frames.clone(),
                t: tc.t.clone(),
                w: d.chunks_exact(n).map(|row| pca.project(row, k)).collect(),
            })
            .collect()
    };
    let planar = project(2);
    let area: f64 = planar
        .iter()
        .map(|p| template::signed_area(&pairs(&p.w)))
        .sum();
    let scale: f64 = planar
        .iter()
        .flat_map(|p| p.w.iter())
        .map(|w| w[0] * w[0] + w[1] * w[1])
        .sum();
    let direction = if area.abs() <= 1e-9 * scale {
        "none"
    } else if area < 0.0 {
        "clockwise"
    } else {
        "counter-clockwise"
    };
    let want_cycles = opts.include_cycles || opts.include_template;
    let cycles: Vec<Cycle> = if want_cycles {
        planar
            .iter()
            .flat_map(|p| template::segment_cycles(&p.trial, &p.frame, &p.t, &pairs(&p.w)))
            .collect()
    } else {
        Vec::new()
    };
    let mut lengths: Vec<f64> = tcs.iter().flat_map(|t| t.lengths.iter().copied()).collect();
    let lambda_s = tcs
        .iter()
        .zip(&pooled.lambda_s)
        .map(|(t, l)| l * t.lengths.len() as f64)
        .sum::<f64>()
        / used as f64;
    let k = opts.modes;
    let template = opts.include_template.then(|| template::summarise(&cycles));
    let body_length = super::pooling::median(&mut lengths);
    let amplitude = match &template {
        Some(Some(t)) => t.radius.mean,
        _ => (scale / used as f64).sqrt(),
    };
    let motions: Vec<TrialMotion> = tcs
        .iter()
        .zip(&planar)
        .zip(&pooled.lambda_s)
        .map(|((tc, p), &lambda_s)| TrialMotion {
            trial: tc.name.clone(),
            frames: tc.frames.clone(),
            t: tc.t.clone(),
            poses: tc.poses.clone(),
            heads: tc.heads.clone(),
            lengths: tc.lengths.clone(),
            w: pairs(&p.w),
            lambda_s,
        })
        .collect();
    let warnings = plausibility::warnings(&Facts {
        fits: &pca.fits[..k.min(2)],
        lambda_s,
        body_length,
        amplitude,
        units: &facts.units,
        bridged,
    });
    Ok((
        PcaReport {
            frames_total: counts.total,
            frames_used: used,
            frames_skipped: counts.total - used,
            frames_missing: counts.missing,
            frames_degenerate: counts.degenerate,
            gaps_filled,
            points_dropped_low_likelihood: facts.dropped_low_likelihood,
            points_bridged: bridged.points,
            trials: tcs.iter().filter(|t| !t.lengths.is_empty()).count(),
            trials_reversed,
            points: n,
            body_length,
            lambda_s,
            lambda_s_source: pooled.source.clone(),
            variance_fraction: pca.variance_fraction(),
            modes: pca.modes[..k].to_vec(),
            fit: pca.fits[..k].to_vec(),
            phase_relation: wrap(pca.fits[1].phase - pca.fits[0].phase),
            direction: direction.to_string(),
            projections: opts.include_projections.then(|| {
                if k == 2 {
                    planar.clone()
                } else {
                    project(k)
                }
            }),
            projections3: (opts.include_projections3 && n >= 3).then(|| project(3)),
            template,
            trial_templates: opts.include_template.then(|| {
                tcs.iter()
                    .zip(&pooled.lambda_s)
                    .filter(|(tc, _)| !tc.lengths.is_empty())
                    .map(|(tc, &lambda_s)| {
                        let own: Vec<Cycle> = cycles
                            .iter()
                            .filter(|c| c.trial == tc.name)
                            .cloned()
                            .collect();
                        TrialSummary {
                            trial: tc.name.clone(),
                            frames_used: tc.lengths.len(),
                            body_length: super::pooling::median(&mut tc.lengths.clone()),
                            lambda_s,
                            template: template::summarise(&own),
                        }
                    })
                    .collect()
            }),
            cycles: opts.include_cycles.then_some(cycles),
            density: opts.include_density.then(|| {
                let all: Vec<[f64; 2]> = planar.iter().flat_map(|p| pairs(&p.w)).collect();
                template::density(&all, opts.density_grid)
            }),
            covariance: opts.include_covariance.then(|| covariance_rows(pca)),
            smoothing: smoother.report(opts.smooth, pooled.excluded),
            warnings,
            sources: facts.sources.clone(),
        },
        motions,
    ))
}

fn pairs(w: &[Vec<f64>]) -> Vec<[f64; 2]> {
    w.iter().map(|v| [v[0], v[1]]).collect()
}

fn covariance_rows(pca: &Pca) -> Vec<Vec<f64>> {
    pca.covariance
        .row_iter()
        .map(|r| r.iter().copied().collect())
        .collect()
}
