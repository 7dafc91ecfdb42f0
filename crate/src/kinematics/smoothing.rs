//! Smoothing chosen from the data: a penalised (Whittaker–Henderson) smoother of the raw
//! midline points, its bandwidth minimising the estimated risk of the curvature.
//!
//! Model: raw point j of a frame is p_j + ε_j, ε Gaussian with sd σ·L (L the frame's length).
//! - σ from the fourth differences Δ⁴p_j = p_j − 4p_{j+1} + 6p_{j+2} − 4p_{j+3} + p_{j+4}: for
//!   a smooth midline of N ≥ `MIN_POINTS` points they are O(L/N⁴) (below 1e-5 L for the
//!   paper's shapes at 49 points), while noise gives |Δ⁴ε|² = 70σ²L²·χ²₂, whose median is
//!   70σ²L²·2 ln 2; the median over the points of up to [`SAMPLE_FRAMES`] frames (robust to
//!   a few folded frames) gives σ.
//! - The smoother: ẑ = (I + λ DᵀD)⁻¹ y per coordinate, D the third differences (a discrete
//!   quintic smoothing spline, whose second derivative, the curvature, is estimated without
//!   forcing it to 0 at the ends), solved by a banded Cholesky factorisation (half bandwidth
//!   3) shared by every frame with the same point count; bandwidth h = λ^{1/6} points,
//!   reported as h/(N − 1) body lengths.
//! - The risk of κ·L, summed over the body, for each h of a log grid (and h = 0):
//!   R(h) = bias² + σ² ‖K H_h‖²_F with K = (N−1)² × second differences; the bias² is
//!   estimated by plug-in on a pilot ẑ₀ = H₀ y (H₀ minimising Mallows' C_p for the positions),
//!   |K (H_h − I) ẑ₀|² − 2σ² ‖K (H_h − I) H₀‖²_F (the second term removes the pilot's noise), as a mean
//!   over the sampled frames. The h with the least R is used for every frame.
//!
//! Units: σ and h in body lengths; positions in file units (each frame is scaled by its own
//! length before the risk is measured).

use crate::kinematics::midline::Trial;

mod whittaker;
pub use whittaker::{lambda_of, Whittaker};

/// Fewer raw points than this carry too little of the body for a noise estimate (a
/// DeepLabCut skeleton of a few landmarks): such data is not smoothed by default.
pub const MIN_POINTS: usize = 12;
/// More raw points than this are not used to choose the smoothing (its risk needs n × n
/// smoother matrices per candidate bandwidth: 32 MB at 400); trackers give 12–100.
pub const MAX_POINTS: usize = 400;
/// Frames sampled (evenly) for the noise estimate and the choice of h.
pub const SAMPLE_FRAMES: usize = 400;
/// Candidate bandwidths: log-spaced from 0.5 points to (N − 1)/6 (a sixth of the body).
const GRID: usize = 24;

/// What the data chose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Choice {
    /// Position noise σ, body lengths.
    pub noise: f64,
    /// Bandwidth, body lengths (0 = no smoothing).
    pub bandwidth: f64,
    /// Raw points per frame the choice was made for.
    pub points: usize,
}

/// Complete frames (every point present) of `trials` with at least `MIN_POINTS` points,
/// up to `max` of them, evenly spaced over all trials; each centred and scaled by its length.
fn sample(trials: &[Trial], max: usize) -> (usize, Vec<Vec<[f64; 2]>>) {
    let mut counts = std::collections::BTreeMap::<usize, usize>::new();
    for f in trials.iter().flat_map(|t| &t.frames) {
        if (MIN_POINTS..=MAX_POINTS).contains(&f.points.len())
            && f.points.iter().all(Option::is_some)
        {
            *counts.entry(f.points.len()).or_default() += 1;
        }
    }
    let Some((&n, &total)) = counts.iter().max_by_key(|(_, &c)| c) else {
        return (0, Vec::new());
    };
    let stride = total.div_ceil(max).max(1);
    let frames = trials
        .iter()
        .flat_map(|t| &t.frames)
        .filter(|f| f.points.len() == n && f.points.iter().all(Option::is_some))
        .step_by(stride)
        .filter_map(|f| {
            let p: Vec<[f64; 2]> = f.points.iter().flatten().copied().collect();
            // Chords over every k-th point: noise lengthens a chord of d by ≈ σ²/d, 6 % of
            // the body at σ = 0.5 % L between 49 points, 0.4 % over 4 of them.
            let k = (n / 12).max(1);
            let mut idx: Vec<usize> = (0..n).step_by(k).collect();
            if idx.last() != Some(&(n - 1)) {
                idx.push(n - 1);
            }
            let len: f64 = idx
                .windows(2)
                .map(|w| (p[w[1]][0] - p[w[0]][0]).hypot(p[w[1]][1] - p[w[0]][1]))
                .sum();
            (len.is_finite() && len > 0.0).then(|| {
                let c = [
                    p.iter().map(|q| q[0]).sum::<f64>() / n as f64,
                    p.iter().map(|q| q[1]).sum::<f64>() / n as f64,
                ];
                p.iter()
                    .map(|q| [(q[0] - c[0]) / len, (q[1] - c[1]) / len])
                    .collect()
            })
        })
        .collect();
    (n, frames)
}

/// σ (body lengths) from the median fourth difference of the sampled frames.
fn noise(frames: &[Vec<[f64; 2]>]) -> f64 {
    let mut d2: Vec<f64> = frames
        .iter()
        .flat_map(|p| {
            p.windows(5).map(|w| {
                let c =
                    |k: usize| w[0][k] - 4.0 * w[1][k] + 6.0 * w[2][k] - 4.0 * w[3][k] + w[4][k];
                c(0) * c(0) + c(1) * c(1)
            })
        })
        .filter(|v| v.is_finite())
        .collect();
    if d2.is_empty() {
        return 0.0;
    }
    let mid = d2.len() / 2;
    let (_, m, _) = d2.select_nth_unstable_by(mid, f64::total_cmp);
    (*m / (70.0 * 2.0 * std::f64::consts::LN_2)).sqrt()
}

/// |K v|² with K = (n − 1)² × second differences (κ·L of a unit-length midline).
fn curvature_energy(v: &[f64], n: usize) -> f64 {
    let s = ((n - 1) as f64).powi(2);
    v.windows(3)
        .map(|w| (s * (w[0] - 2.0 * w[1] + w[2])).powi(2))
        .sum()
}

/// Columns H e_i of a smoother.
fn columns(w: &Whittaker, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| {
            let mut e = vec![0.0; n];
            e[i] = 1.0;
            w.apply(&mut e);
            e
        })
        .collect()
}

/// Chooses the bandwidth for `trials` (see the module doc); `None` when no frame has
/// `MIN_POINTS` complete points.
pub fn choose(trials: &[Trial]) -> Option<Choice> {
    let (n, frames) = sample(trials, SAMPLE_FRAMES);
    if frames.is_empty() {
        return None;
    }
    let sigma = noise(&frames);
    let s2 = sigma * sigma;
    let top = ((n - 1) as f64 / 6.0).max(1.0);
    let hs: Vec<f64> = std::iter::once(0.0)
        .chain((0..GRID).map(|k| 0.5 * (top / 0.5).powf(k as f64 / (GRID - 1) as f64)))
        .collect();
    let smoothers: Vec<Whittaker> = hs
        .iter()
        .map(|&h| Whittaker::new(n, lambda_of(h)))
        .collect();
    let smooth = |w: &Whittaker, p: &[[f64; 2]]| -> [Vec<f64>; 2] {
        [0, 1].map(|c| {
            let mut v: Vec<f64> = p.iter().map(|q| q[c]).collect();
            w.apply(&mut v);
            v
        })
    };
    // Pilot: Mallows' C_p of the positions, E|y − ẑ|² = |bias|² + σ²(2n − 2 tr H) per coordinate.
    let cols: Vec<Vec<Vec<f64>>> = smoothers.iter().map(|w| columns(w, n)).collect();
    let cp = |k: usize| -> f64 {
        let trace: f64 = (0..n).map(|i| cols[k][i][i]).sum();
        let rss: f64 = frames
            .iter()
            .map(|p| {
                let z = smooth(&smoothers[k], p);
                (0..n)
                    .map(|j| (p[j][0] - z[0][j]).powi(2) + (p[j][1] - z[1][j]).powi(2))
                    .sum::<f64>()
            })
            .sum::<f64>()
            / frames.len() as f64;
        rss + 2.0 * s2 * (2.0 * trace - n as f64)
    };
    let pilot = (0..hs.len())
        .map(|k| (k, cp(k)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(0, |b| b.0);
    let z0: Vec<[Vec<f64>; 2]> = frames
        .iter()
        .map(|p| smooth(&smoothers[pilot], p))
        .collect();
    let risk = |k: usize| -> f64 {
        let w = &smoothers[k];
        let variance: f64 = cols[k].iter().map(|c| curvature_energy(c, n)).sum::<f64>() * s2;
        // ‖K (H − I) H₀‖²_F over the columns of H₀.
        let pilot_noise: f64 = cols[pilot]
            .iter()
            .map(|c| {
                let mut v = c.clone();
                w.apply(&mut v);
                v.iter_mut().zip(c).for_each(|(a, b)| *a -= b);
                curvature_energy(&v, n)
            })
            .sum();
        let bias: f64 = z0
            .iter()
            .map(|z| {
                z.iter()
                    .map(|zc| {
                        let mut v = zc.clone();
                        w.apply(&mut v);
                        v.iter_mut().zip(zc).for_each(|(a, b)| *a -= b);
                        curvature_energy(&v, n)
                    })
                    .sum::<f64>()
            })
            .sum::<f64>()
            / z0.len() as f64;
        (bias - 2.0 * s2 * pilot_noise).max(0.0) + variance
    };
    let best = (0..hs.len())
        .map(|k| (k, risk(k)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(0, |b| b.0);
    Some(Choice {
        noise: sigma,
        bandwidth: hs[best] / (n - 1) as f64,
        points: n,
    })
}

/// How the frames of a `pca` run are smoothed.
#[derive(Debug, Clone, Default)]
pub enum Smoother {
    /// Exact interpolation (`smooth` 0, or too few points to choose).
    #[default]
    None,
    /// Gaussian kernel of σ body lengths after resampling (`crate::kinematics::resample::smooth`).
    Gaussian(f64),
    /// The penalised smoother of the raw points at the data's `Choice`.
    Penalised(Choice),
}

/// What was used, for the report: `{method, value, noise}`.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SmoothingReport {
    /// `penalised` (chosen from the data), `gaussian` (given σ), `none`.
    pub method: String,
    /// Bandwidth (penalised) or σ (gaussian), body lengths; 0 for none.
    pub value: f64,
    /// Estimated position noise σ in body lengths (`null` unless measured).
    pub noise: Option<f64>,
    /// Frames left out of the covariance as folded outliers (penalised only).
    pub frames_excluded: usize,
    /// Why nothing was chosen from the data, when it was not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

impl Smoother {
    /// From the `smooth` option: `Some(0)` none, `Some(σ)` Gaussian, `None` chosen from `trials`.
    pub fn of(smooth: Option<f64>, trials: &[Trial]) -> Smoother {
        match smooth {
            Some(s) if s > 0.0 => Smoother::Gaussian(s),
            Some(_) => Smoother::None,
            None => choose(trials).map_or(Smoother::None, Smoother::Penalised),
        }
    }

    /// The report of this smoother (`excluded` frames left out by the PCA's guard).
    pub fn report(&self, smooth: Option<f64>, excluded: usize) -> SmoothingReport {
        let (method, value, noise) = match self {
            Smoother::None => ("none", 0.0, None),
            Smoother::Gaussian(s) => ("gaussian", *s, None),
            Smoother::Penalised(c) => ("penalised", c.bandwidth, Some(c.noise)),
        };
        let note = (smooth.is_none() && matches!(self, Smoother::None)).then(|| {
            format!("no frame has {MIN_POINTS} to {MAX_POINTS} complete points: not smoothed")
        });
        SmoothingReport {
            method: method.into(),
            value,
            noise,
            frames_excluded: excluded,
            note,
        }
    }

    /// The penalised smoother for frames of `n` raw points, if this is one (`None` below
    /// `MIN_POINTS`); bandwidths are kept in body lengths, so other point counts get theirs.
    pub fn penalised(&self, n: usize) -> Option<Whittaker> {
        match self {
            Smoother::Penalised(c) if n >= MIN_POINTS && c.bandwidth > 0.0 => {
                Some(Whittaker::new(n, lambda_of(c.bandwidth * (n - 1) as f64)))
            }
            _ => None,
        }
    }
}

/// The noise covariance of κ·L at `out` resampled points, per unit σ² (σ in body lengths):
/// J Jᵀ with J the response of the whole per-frame chain (this smoother, the resampling, the
/// curvature) to a normal displacement of each raw point of a straight unit midline of `raw`
/// points, by finite differences (exact to first order: κ is linear in a small normal
/// displacement of a straight line). Layout: `out` × `out`, row-major.
pub fn noise_covariance(whittaker: &Whittaker, raw: usize, out: usize) -> Option<Vec<f64>> {
    let delta = 1e-6;
    let mut resampler = crate::kinematics::resample::Resampler::default();
    let mut curvature = crate::kinematics::curvature::Curvature::default();
    let (mut pts, mut kappa, mut buf) = (Vec::new(), Vec::new(), Vec::new());
    let mut jac = vec![0.0; out * raw];
    for i in 0..raw {
        let mut p: Vec<[f64; 2]> = (0..raw)
            .map(|j| {
                [
                    j as f64 / (raw - 1) as f64,
                    if j == i { delta } else { 0.0 },
                ]
            })
            .collect();
        whittaker.apply_points(&mut p, &mut buf);
        resampler.resample(&p, out, &mut pts).ok()?;
        curvature.curvature(&pts, &mut kappa);
        for (r, k) in kappa.iter().enumerate() {
            jac[r * raw + i] = k / delta;
        }
    }
    let mut cov = vec![0.0; out * out];
    for a in 0..out {
        for b in 0..out {
            cov[a * out + b] = (0..raw).map(|i| jac[a * raw + i] * jac[b * raw + i]).sum();
        }
    }
    Some(cov)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn noisy_trial(sigma: f64, n: usize) -> Trial {
        let mut rng = crate::kinematics::synthetic::SplitMix::new(3);
        let frames = (0..200)
            .map(|f| {
                let t = f as f64 * 0.1;
                let p = crate::kinematics::synthetic::serpenoid(
                    6.0 * t.sin(),
                    6.0 * t.cos(),
                    1.0,
                    0.0,
                    1.0,
                    n,
                );
                crate::kinematics::midline::RawFrame {
                    frame: f as f64,
                    t: None,
                    line: f + 1,
                    points: p
                        .iter()
                        .map(|q| Some([q[0] + sigma * rng.normal(), q[1] + sigma * rng.normal()]))
                        .collect(),
                }
            })
            .collect();
        Trial {
            file: "x".into(),
            name: "x".into(),
            frames,
        }
    }

    #[test]
    fn the_noise_estimate_recovers_the_noise_and_clean_data_is_barely_smoothed() {
        // 200 frames × 45 fourth differences: the median's relative sd is ≈ 1/√9000 per
        // frame sample, a few % at most; the body length is ≈ 1 (noise adds < 0.1 %).
        for sigma in [1e-3, 5e-3, 1e-2] {
            let c = choose(&[noisy_trial(sigma, 49)]).unwrap();
            assert!((c.noise / sigma - 1.0).abs() < 0.05, "{sigma}: {c:?}");
            assert!(c.bandwidth > 0.0, "{c:?}");
        }
        let clean = choose(&[noisy_trial(0.0, 49)]).unwrap();
        assert!(clean.noise < 1e-4, "{clean:?}");
        // More noise, wider smoothing.
        let (a, b) = (
            choose(&[noisy_trial(1e-3, 49)]).unwrap(),
            choose(&[noisy_trial(1e-2, 49)]).unwrap(),
        );
        assert!(
            b.bandwidth > a.bandwidth && a.bandwidth > clean.bandwidth,
            "{clean:?} {a:?} {b:?}"
        );
    }

    #[test]
    fn few_landmarks_are_not_smoothed() {
        assert_eq!(choose(&[noisy_trial(1e-3, 8)]), None);
    }
}
