//! Pipeline internals of [`super`]: resampling and curvature per frame, λ_s per trial,
//! and the pooled PCA. Layout: frame-major, N values per frame; κ in 1/(file unit).

use crate::error::{Error, Result};
use crate::kinematics::curvature::{Curvature, LambdaSMode, ZeroCrossings};
use crate::kinematics::midline::{RawFrame, Trial};
use crate::kinematics::options::PcaOptions;
use crate::kinematics::pca::Pca;
use crate::kinematics::resample::{smooth, Degenerate, Resampler};
use crate::kinematics::smoothing::{Smoother, Whittaker};

/// The curvatures of one trial.
#[derive(Debug, Clone)]
pub struct TrialCurvature {
    /// File name.
    pub file: String,
    /// Trial name.
    pub name: String,
    /// Frame numbers of the used frames.
    pub frames: Vec<f64>,
    /// Times of the used frames, where known.
    pub t: Vec<Option<f64>>,
    /// Body length of each used frame.
    pub lengths: Vec<f64>,
    /// World pose (x, y, θ) of each used frame's mean frame: the centroid of the resampled
    /// midline (trapezoid weights) and its mean chord angle, pointing towards the head.
    pub poses: Vec<[f64; 3]>,
    /// Head point (the first resampled point) of each used frame.
    pub heads: Vec<[f64; 2]>,
    /// κ, 1/(file unit), frames × N (moved into [`Pooled::data`] by [`pool`]).
    pub kappa: Vec<f64>,
    /// λ_s zero-crossing statistics of this trial.
    pub crossings: ZeroCrossings,
}

/// Frame counts of a preprocessing run.
#[derive(Debug, Clone, Default)]
pub struct Counts {
    /// All frames.
    pub total: usize,
    /// Frames with a missing point.
    pub missing: usize,
    /// Degenerate frames.
    pub degenerate: usize,
    /// First degenerate frame, for the error message.
    pub first_bad: Option<String>,
}

/// Resamples and takes the curvature of every complete frame of every trial. The trials are
/// used up frame by frame, so that the raw points are freed as the curvatures are made.
pub fn curvatures(
    trials: Vec<Trial>,
    n: usize,
    smoother: &Smoother,
) -> (Vec<TrialCurvature>, Counts) {
    let mut counts = Counts::default();
    let mut out = Vec::with_capacity(trials.len());
    let mut work = FrameWork::default();
    for Trial { file, name, frames } in trials {
        // Sized for every frame at once: growing by doubling would copy κ and touch fresh
        // memory for each larger copy.
        let m = frames.len();
        let mut tc = TrialCurvature {
            file,
            name,
            frames: Vec::with_capacity(m),
            t: Vec::with_capacity(m),
            lengths: Vec::with_capacity(m),
            poses: Vec::with_capacity(m),
            heads: Vec::with_capacity(m),
            kappa: Vec::with_capacity(m * n),
            crossings: ZeroCrossings::default(),
        };
        for f in frames {
            counts.total += 1;
            match work.frame(&f, n, smoother, &mut tc) {
                Ok(()) => {}
                Err(None) => counts.missing += 1,
                Err(Some(d)) => {
                    counts.degenerate += 1;
                    counts.first_bad.get_or_insert_with(|| {
                        let why = match d {
                            Degenerate::DuplicatePoint(j) => {
                                format!("point {j} duplicates point {}", j - 1)
                            }
                            Degenerate::ZeroLength => "zero-length midline".to_string(),
                            Degenerate::TooFewPoints => "fewer than 4 points".to_string(),
                            Degenerate::NonFinite => "coordinates too large (overflow)".to_string(),
                        };
                        format!(
                            "{}: frame {} (line/record {}): {why}",
                            tc.file, f.frame, f.line
                        )
                    });
                }
            }
        }
        out.push(tc);
    }
    (out, counts)
}

/// The buffers of [`curvatures`], kept from one frame to the next.
#[derive(Default)]
struct FrameWork {
    pts: Vec<[f64; 2]>,
    points: Vec<[f64; 2]>,
    kappa: Vec<f64>,
    resampler: Resampler,
    curvature: Curvature,
    /// The penalised smoother of the last raw point count seen.
    whittaker: Option<(usize, Option<Whittaker>)>,
    buf: Vec<f64>,
}

impl FrameWork {
    /// Resamples frame `f`, takes its curvature and adds it to `tc`; the error is `None` for
    /// a frame with a missing point, else why the frame is degenerate.
    ///
    /// Never inlined: V8 runs a wasm function in its baseline tier for the whole of a call
    /// that began there (it has no on-stack replacement for wasm), so the work of all frames
    /// inside the one call of [`curvatures`] would never reach the optimising tier; as a call
    /// per frame it does from the first frames on. (wasm-opt, which inlines functions with one
    /// caller, is told to keep this one: `scripts/build.sh`, `NO_INLINE`.)
    #[inline(never)]
    fn frame(
        &mut self,
        f: &RawFrame,
        n: usize,
        smoother: &Smoother,
        tc: &mut TrialCurvature,
    ) -> std::result::Result<(), Option<Degenerate>> {
        self.pts.clear();
        self.pts.extend(f.points.iter().flatten().copied());
        if f.points.is_empty() || self.pts.len() != f.points.len() {
            return Err(None);
        }
        if let Smoother::Penalised(_) = smoother {
            let raw = self.pts.len();
            if self.whittaker.as_ref().is_none_or(|w| w.0 != raw) {
                self.whittaker = Some((raw, smoother.penalised(raw)));
            }
            if let Some((_, Some(w))) = &self.whittaker {
                w.apply_points(&mut self.pts, &mut self.buf);
            }
        }
        let length = self
            .resampler
            .resample(&self.pts, n, &mut self.points)
            .map_err(Some)?;
        if let Smoother::Gaussian(sigma) = smoother {
            self.points = smooth(&self.points, *sigma);
        }
        self.curvature.curvature(&self.points, &mut self.kappa);
        tc.poses
            .push(mean_pose(&self.points, self.curvature.mean_chord_angle()));
        tc.heads.push(self.points[0]);
        tc.crossings.add(&self.kappa, length / (n - 1) as f64);
        tc.kappa.extend_from_slice(&self.kappa);
        tc.frames.push(f.frame);
        tc.t.push(f.t);
        tc.lengths.push(length);
        Ok(())
    }
}

/// Trapezoid centroid of evenly spaced `points` and the head-ward mean chord angle
/// (`tail_angle` is the mean of the head-to-tail chord angles).
fn mean_pose(points: &[[f64; 2]], tail_angle: f64) -> [f64; 3] {
    let m = points.len();
    let w = |j: usize| if j == 0 || j + 1 == m { 0.5 } else { 1.0 };
    let (mut c, mut total) = ([0.0; 2], 0.0);
    for (j, p) in points.iter().enumerate() {
        c[0] += w(j) * p[0];
        c[1] += w(j) * p[1];
        total += w(j);
    }
    [
        c[0] / total,
        c[1] / total,
        tail_angle + std::f64::consts::PI,
    ]
}

pub(super) fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let m = v.len();
    if m % 2 == 1 {
        v[m / 2]
    } else {
        0.5 * (v[m / 2 - 1] + v[m / 2])
    }
}

/// Pooled κλ_s of all trials, plus the λ_s used per trial and its source.
pub struct Pooled {
    /// Per trial, frames × N of κλ_s (non-dimensional), taken over from the trials' κ.
    pub data: Vec<Vec<f64>>,
    /// λ_s of each trial (file units; 0 for trials without used frames).
    pub lambda_s: Vec<f64>,
    /// See [`super::PcaReport::lambda_s_source`].
    pub source: String,
    /// The PCA of `data`.
    pub pca: Pca,
    /// Frames left out of the covariance as folded outliers (only with a noise model).
    pub excluded: usize,
}

fn parts(d: &[Vec<f64>]) -> Vec<&[f64]> {
    d.iter().map(Vec::as_slice).collect()
}

fn scale_all(data: &mut [Vec<f64>], factor: &[f64]) {
    for (d, &f) in data.iter_mut().zip(factor) {
        d.iter_mut().for_each(|k| *k *= f);
    }
}

/// A user λ_s is refused beyond this many body lengths either way: κλ_s would then be the
/// curvature scaled by a length unrelated to the body (a unit mistake), and at 1e300 its
/// squares overflow the covariance.
pub const USER_LAMBDA_LIMIT: f64 = 1e3;

fn check_user_lambda(tcs: &[TrialCurvature], lambda_s: f64) -> Result<()> {
    for tc in tcs.iter().filter(|tc| !tc.lengths.is_empty()) {
        let ratio = lambda_s / median(&mut tc.lengths.clone());
        if !(1.0 / USER_LAMBDA_LIMIT..=USER_LAMBDA_LIMIT).contains(&ratio) {
            return Err(Error::param(
                "lambda_s",
                format!(
                    "{lambda_s:e} is {ratio:.3e} body lengths of {}; expected {:e} to {USER_LAMBDA_LIMIT:e} body lengths (same unit as the file)",
                    tc.name,
                    1.0 / USER_LAMBDA_LIMIT
                ),
            ));
        }
    }
    Ok(())
}

/// Chooses λ_s per trial and runs the PCA (twice when some λ_s = L/n needs n from mode 1).
/// Moves each trial's κ into [`Pooled::data`] and scales it in place, so that the pooled
/// data never exists twice in memory.
pub fn pool(tcs: &mut [TrialCurvature], n: usize, opts: &PcaOptions, what: &str) -> Result<Pooled> {
    pool_denoised(tcs, n, opts, what, None)
}

/// [`pool`] with a noise model: `noise` = (σ², the n × n covariance of κ·L per unit σ²,
/// row-major; [`crate::kinematics::smoothing::noise_covariance`]). The covariance of κλ_s is
/// σ² (λ_s / L_f)² J Jᵀ for frame f, so the mean of (λ_s / L_f)² over the frames scales it.
pub fn pool_denoised(
    tcs: &mut [TrialCurvature],
    n: usize,
    opts: &PcaOptions,
    what: &str,
    noise: Option<(f64, &[f64])>,
) -> Result<Pooled> {
    let med_len = |tc: &TrialCurvature| median(&mut tc.lengths.clone());
    let mode = opts.lambda_s_mode.resolve(opts.lambda_s.is_some());
    let mut lam: Vec<Option<f64>> = tcs
        .iter()
        .map(|tc| match mode {
            _ if tc.lengths.is_empty() => Some(0.0),
            LambdaSMode::User => opts.lambda_s,
            LambdaSMode::ZeroCrossings => tc.crossings.lambda_s(),
            LambdaSMode::Waves | LambdaSMode::Auto => None,
        })
        .collect();
    if mode == LambdaSMode::User {
        check_user_lambda(tcs, opts.lambda_s.unwrap_or(f64::NAN))?;
    }
    let mut data: Vec<Vec<f64>> = tcs
        .iter_mut()
        .map(|tc| std::mem::take(&mut tc.kappa))
        .collect();
    let keep = opts
        .modes
        .max(if opts.include_projections3 { 3 } else { 2 })
        .min(n);
    let fallback = lam.iter().any(Option::is_none);
    if fallback {
        // n from mode 1 of a PCA with λ_s = L (only the scale differs, not the modes).
        let prelim: Vec<f64> = tcs
            .iter()
            .zip(&lam)
            .map(|(tc, l)| l.unwrap_or_else(|| med_len(tc)))
            .collect();
        scale_all(&mut data, &prelim);
        let waves = Pca::fit_parts(&parts(&data), n, 1, what)?.fits[0].waves;
        if waves.is_nan() || waves <= 0.0 {
            return Err(Error::Data {
                file: what.into(),
                message: "cannot find λ_s: mode 1 has no wave".into(),
            });
        }
        for (l, tc) in lam.iter_mut().zip(tcs.iter()) {
            if l.is_none() {
                *l = Some(med_len(tc) / waves);
            }
        }
        let undo: Vec<f64> = prelim
            .iter()
            .map(|p| if *p > 0.0 { 1.0 / p } else { 0.0 })
            .collect();
        scale_all(&mut data, &undo);
    }
    let lam: Vec<f64> = lam.into_iter().map(|l| l.unwrap_or(0.0)).collect();
    scale_all(&mut data, &lam);
    let noise = noise.map(|(s2, jj)| {
        let (mut sum, mut count) = (0.0, 0usize);
        for (tc, l) in tcs.iter().zip(&lam) {
            for len in &tc.lengths {
                sum += (l / len).powi(2);
                count += 1;
            }
        }
        let scale = s2 * sum / count.max(1) as f64;
        jj.iter().map(|v| v * scale).collect::<Vec<f64>>()
    });
    let (pca, excluded) = Pca::fit_denoised(&parts(&data), n, keep, what, noise.as_deref())?;
    let source = match (mode, fallback) {
        (LambdaSMode::ZeroCrossings, true) => "zero_crossings+waves",
        (LambdaSMode::ZeroCrossings, false) => "zero_crossings",
        (LambdaSMode::User, _) => "user",
        (LambdaSMode::Waves | LambdaSMode::Auto, _) => "waves",
    };
    Ok(Pooled {
        data,
        lambda_s: lam,
        source: source.into(),
        pca,
        excluded,
    })
}
