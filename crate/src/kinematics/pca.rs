//! Principal components of pooled curvature profiles (SI "Principal components analysis"
//! of Rieser, Chong et al. 2024).
//!
//! Input layout: `data[f * n + j]` is κλ_s (non-dimensional) of frame f at point j, frames of
//! all trials pooled. The covariance C = Σ_f (x_f − μ)(x_f − μ)ᵀ / (F − 1) is accumulated in
//! blocks of [`BLOCK`] frames with nalgebra's gemm, so memory stays at the data plus O(n²),
//! and is diagonalised with nalgebra's `SymmetricEigen`. Eigenvalues are sorted descending
//! (negative round-off clamped to 0); variance fractions are λ_i / Σλ.
//!
//! Mode scaling: each mode v_i is scaled to ‖v_i‖² = n/2, so that a pure sine mode has
//! amplitude 1 and the projection w_i = (2/n) v_i·x is the serpenoid amplitude of the
//! foundation convention κλ_s ≈ Σ w_i v_i. Sign convention (after the sine fit of
//! [`sine_fit`], v ≈ A sin(2πns/L + φ)): every mode except the second is signed so that its
//! sine coefficient A cos φ is ≥ 0 (φ ∈ [−π/2, π/2]); the second mode is signed so that its
//! phase leads the first by φ₂ − φ₁ ∈ [0, π) (mod 2π). A sin/cos pair thus comes out as
//! (v₁, v₂) ≈ (sin, cos), in which a head-to-tail wave runs clockwise in the (w₁, w₂) plane.

use crate::error::{Error, Result};
use nalgebra::{DMatrix, SymmetricEigen};
use std::f64::consts::PI;

/// Frames per covariance block.
pub const BLOCK: usize = 1024;

/// A frame farther from the mean than this many times the median squared distance is a
/// folded outlier ([`Pca::fit_denoised`]); for Gaussian-like profiles of ≥ 2 effective
/// dimensions the median is ≥ 0.7 of the mean, so 25 × is a > 10σ event.
pub const FOLDED: f64 = 25.0;

/// Fit of v(s) ≈ A sin(2πns/L + φ) to one mode.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ModeFit {
    /// n: waves along the body.
    pub waves: f64,
    /// φ in (−π, π].
    pub phase: f64,
    /// 1 − SS_res / Σv² (no intercept in the model, so the total is uncentred).
    pub r2: f64,
    /// A, in the mode's own scale (≈ 1 for a pure sine mode).
    pub amplitude: f64,
}

/// Result of a PCA.
#[derive(Debug, Clone)]
pub struct Pca {
    /// Points per profile.
    pub points: usize,
    /// Frames pooled.
    pub frames: usize,
    /// Mean profile μ.
    pub mean: Vec<f64>,
    /// Covariance matrix, n × n.
    pub covariance: DMatrix<f64>,
    /// Eigenvalues, descending, ≥ 0.
    pub eigenvalues: Vec<f64>,
    /// The kept modes, scaled and signed as documented above, in eigenvalue order.
    pub modes: Vec<Vec<f64>>,
    /// Sine fit of every mode.
    pub fits: Vec<ModeFit>,
}

impl Pca {
    /// Runs the PCA and keeps the first `keep` modes (all eigenvalues are kept); needs at
    /// least 2 frames and non-zero variance. `what` names the data in error messages.
    pub fn fit(data: &[f64], n: usize, keep: usize, what: &str) -> Result<Pca> {
        Pca::fit_parts(&[data], n, keep, what)
    }

    /// [`Pca::fit`] over data split in parts (one per trial), each frame-major.
    pub fn fit_parts(parts: &[&[f64]], n: usize, keep: usize, what: &str) -> Result<Pca> {
        Pca::fit_denoised(parts, n, keep, what, None).map(|r| r.0)
    }

    /// [`Pca::fit_parts`] of noisy profiles: the known noise covariance `noise` (n × n,
    /// row-major) is subtracted from the sample covariance before the eigen-decomposition
    /// (noise independent of the shape adds its covariance to the shape's), and frames whose
    /// squared distance from the mean exceeds `FOLDED` × the median are left out of the mean
    /// and the covariance (a midline folded by noise has curvatures far beyond any posture,
    /// and a handful of them would set the modes). Returns the PCA and the frames left out.
    pub fn fit_denoised(
        parts: &[&[f64]],
        n: usize,
        keep: usize,
        what: &str,
        noise: Option<&[f64]>,
    ) -> Result<(Pca, usize)> {
        if n < 2 || parts.iter().any(|p| !p.len().is_multiple_of(n)) {
            return Err(Error::Internal(format!(
                "PCA data is not a multiple of {n} values"
            )));
        }
        let frames: usize = parts.iter().map(|p| p.len() / n).sum();
        if frames < 2 {
            return Err(Error::Data {
                file: what.to_string(),
                message: format!("PCA needs at least 2 usable frames, got {frames}"),
            });
        }
        let mean_of = |keep: &dyn Fn(usize) -> bool| {
            let mut mean = vec![0.0; n];
            let mut count = 0usize;
            for (f, row) in parts.iter().flat_map(|p| p.chunks_exact(n)).enumerate() {
                if keep(f) {
                    count += 1;
                    for (m, x) in mean.iter_mut().zip(row) {
                        *m += x;
                    }
                }
            }
            mean.iter_mut().for_each(|m| *m /= count.max(1) as f64);
            (mean, count)
        };
        let (mut mean, mut used) = mean_of(&|_| true);
        let mut out: Vec<bool> = Vec::new();
        if noise.is_some() {
            let d: Vec<f64> = parts
                .iter()
                .flat_map(|p| p.chunks_exact(n))
                .map(|row| row.iter().zip(&mean).map(|(x, m)| (x - m) * (x - m)).sum())
                .collect();
            let mut sorted = d.clone();
            let mid = sorted.len() / 2;
            let limit = FOLDED * *sorted.select_nth_unstable_by(mid, f64::total_cmp).1;
            out = d.iter().map(|&v| v > limit).collect();
            if out.iter().any(|&o| o) && out.iter().filter(|&&o| !o).count() >= 2 {
                (mean, used) = mean_of(&|f| !out[f]);
            } else {
                out.clear();
            }
        }
        let excluded = frames - used;
        let mut cov = DMatrix::<f64>::zeros(n, n);
        let mut first = 0;
        for chunk in parts.iter().flat_map(|p| p.chunks(BLOCK * n)) {
            let b = chunk.len() / n;
            let mut blk = DMatrix::<f64>::from_column_slice(n, b, chunk);
            for (k, mut col) in blk.column_iter_mut().enumerate() {
                let drop = out.get(first + k).copied().unwrap_or(false);
                for (x, m) in col.iter_mut().zip(&mean) {
                    *x = if drop { 0.0 } else { *x - m };
                }
            }
            first += b;
            let blk_t = blk.transpose();
            cov.gemm(1.0, &blk, &blk_t, 1.0);
        }
        cov /= (used.max(2) - 1) as f64;
        if let Some(noise) = noise.filter(|c| c.len() == n * n) {
            for i in 0..n {
                for j in 0..n {
                    cov[(i, j)] -= noise[i * n + j];
                }
            }
        }
        if cov.iter().any(|v| !v.is_finite()) {
            // Finite inputs whose squares overflow: curvatures spanning too many orders of
            // magnitude (near-coincident points), a fault of the data, not of the code.
            return Err(Error::Data {
                file: what.to_string(),
                message: "κλ_s overflows in the covariance: some curvatures are astronomically large (points almost on top of each other?)".into(),
            });
        }
        let eig = SymmetricEigen::new(cov.clone());
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
        let eigenvalues: Vec<f64> = order.iter().map(|&i| eig.eigenvalues[i].max(0.0)).collect();
        let total: f64 = eigenvalues.iter().sum();
        if total.is_nan() || total <= 0.0 {
            return Err(Error::Data {
                file: what.to_string(),
                message: "all curvature profiles are identical: zero variance".to_string(),
            });
        }
        let scale = (n as f64 / 2.0).sqrt();
        let mut modes = Vec::with_capacity(n);
        let mut fits = Vec::with_capacity(n);
        for (k, &i) in order.iter().take(keep.min(n)).enumerate() {
            let mut v: Vec<f64> = eig
                .eigenvectors
                .column(i)
                .iter()
                .map(|x| x * scale)
                .collect();
            let mut f = sine_fit(&v);
            let flip = if k == 1 {
                let d = wrap(f.phase - fits.first().map_or(0.0, |f0: &ModeFit| f0.phase));
                !(0.0..PI).contains(&d)
            } else {
                f.phase.cos() < 0.0
            };
            if flip {
                v.iter_mut().for_each(|x| *x = -*x);
                f.phase = wrap(f.phase + PI);
            }
            modes.push(v);
            fits.push(f);
        }
        Ok((
            Pca {
                points: n,
                frames,
                mean,
                covariance: cov,
                eigenvalues,
                modes,
                fits,
            },
            excluded,
        ))
    }

    /// Variance fractions λ_i / Σλ, descending, summing to 1.
    pub fn variance_fraction(&self) -> Vec<f64> {
        let total: f64 = self.eigenvalues.iter().sum();
        self.eigenvalues.iter().map(|l| l / total).collect()
    }

    /// Projections w_i = (2/n) v_i·x of one profile on the first `k` modes (not centred, so
    /// that a mean curvature shows up as an offset of the gait).
    pub fn project(&self, profile: &[f64], k: usize) -> Vec<f64> {
        let c = 2.0 / self.points as f64;
        self.modes
            .iter()
            .take(k)
            .map(|v| c * v.iter().zip(profile).map(|(a, b)| a * b).sum::<f64>())
            .collect()
    }
}

/// Wraps an angle into (−π, π].
pub fn wrap(a: f64) -> f64 {
    let w = a - 2.0 * PI * ((a + PI) / (2.0 * PI)).floor();
    if w <= -PI {
        w + 2.0 * PI
    } else {
        w
    }
}

fn fit_at(v: &[f64], n: f64) -> (f64, f64, f64) {
    // Least squares in (a, b) for v ≈ a sin(kx) + b cos(kx), x = s/L in [0, 1]; sin and cos
    // advance by a rotation recurrence, accurate to ~1e-13 over 10⁴ points.
    let m = v.len();
    let (ds, dc) = (2.0 * PI * n / (m - 1) as f64).sin_cos();
    let (mut s, mut c) = (0.0f64, 1.0f64);
    let (mut ss, mut cc, mut sc, mut vs, mut vc, mut vv) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for &y in v {
        ss += s * s;
        cc += c * c;
        sc += s * c;
        vs += y * s;
        vc += y * c;
        vv += y * y;
        (s, c) = (s * dc + c * ds, c * dc - s * ds);
    }
    let det = ss * cc - sc * sc;
    if det.is_nan() || det.abs() <= 1e-12 * (ss * cc).max(1e-300) {
        return (0.0, 0.0, f64::INFINITY);
    }
    let a = (vs * cc - vc * sc) / det;
    let b = (vc * ss - vs * sc) / det;
    (a, b, (vv - a * vs - b * vc).max(0.0))
}

/// Upper end of the wave-number scan: no undulator carries 50 waves.
pub const MAX_WAVES: f64 = 50.0;

/// Best fit of v(s) ≈ A sin(2πns/L + φ), s/L = j/(m−1): a grid search over n in
/// [0.25, min((m−1)/4, [`MAX_WAVES`])] (at least 4 samples per wave) in steps of 0.05, well below the ≈ 1 wave
/// spacing of the residual's local minima, refined by golden section.
pub fn sine_fit(v: &[f64]) -> ModeFit {
    let m = v.len();
    let total: f64 = v.iter().map(|y| y * y).sum();
    if m < 4 || total.is_nan() || total <= 0.0 {
        return ModeFit {
            waves: 0.0,
            phase: 0.0,
            r2: 0.0,
            amplitude: 0.0,
        };
    }
    let n_max = ((m - 1) as f64 / 4.0).clamp(0.5, MAX_WAVES);
    let steps = ((n_max - 0.25) / 0.05).ceil() as usize;
    let mut best = (0.25, f64::INFINITY);
    for i in 0..=steps {
        let n = 0.25 + 0.05 * i as f64;
        let r = fit_at(v, n).2;
        if r < best.1 {
            best = (n, r);
        }
    }
    let (mut lo, mut hi) = ((best.0 - 0.05).max(0.2), best.0 + 0.05);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..50 {
        let x1 = hi - g * (hi - lo);
        let x2 = lo + g * (hi - lo);
        if fit_at(v, x1).2 < fit_at(v, x2).2 {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    let n = 0.5 * (lo + hi);
    let (a, b, res) = fit_at(v, n);
    ModeFit {
        waves: n,
        phase: b.atan2(a),
        r2: 1.0 - res / total,
        amplitude: a.hypot(b),
    }
}
