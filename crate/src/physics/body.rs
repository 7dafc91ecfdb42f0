//! Backbone geometry: curvature modes → positions, tangents and their shape derivatives.
//!
//! Follows the SI "Swimmer geometry" of Rieser, Chong et al. (PNAS 2024): the curvature is a
//! superposition of two modes, κ(s, α)·λ_s = w1 v1(s) + w2 v2(s), with α = (w1, w2), and the
//! backbone is found by integrating the tangent angle θ(s) = ∫₀ˢ κ dσ along the body.
//!
//! Conventions (shared by every module):
//! - body length L = 1, so lengths are in body lengths (BL); s runs from the head (0) to the
//!   tail (1) and is sampled at `segments + 1` nodes s_k = k / segments;
//! - the serpenoid modes are v1 = sin(2πns), v2 = cos(2πns), with λ_s = L/n;
//! - the body frame's x axis points *forward* (towards the head), so a head-to-tail wave
//!   propels the body towards +x: positions are r(s) = −∫₀ˢ (cos θ, sin θ) dσ in the head
//!   frame, and the unit tangent (cos θ, sin θ) points towards the head;
//! - integrals along s use the trapezoid rule on the nodes (second order in 1/segments).
//!
//! Array layout: every per-node vector has `segments + 1` entries, node k at index k.

use crate::error::{require_positive, require_range, Error, Result};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Most segments accepted: enough for convergence studies, small enough for a browser.
pub const MAX_SEGMENTS: usize = 5000;

/// Two curvature modes sampled on the body nodes, plus the λ_s that non-dimensionalises them.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeBasis {
    modes: [Vec<f64>; 2],
    lambda_s: f64,
}

impl ShapeBasis {
    /// The serpenoid basis v1 = sin(2πns), v2 = cos(2πns) with λ_s = 1/n.
    pub fn serpenoid(waves: f64, segments: usize) -> Result<Self> {
        let n = require_positive("waves", waves)?;
        require_range("segments", segments, 4, MAX_SEGMENTS)?;
        let s = nodes(segments);
        let v1 = s.iter().map(|s| (2.0 * PI * n * s).sin()).collect();
        let v2 = s.iter().map(|s| (2.0 * PI * n * s).cos()).collect();
        Ok(ShapeBasis {
            modes: [v1, v2],
            lambda_s: 1.0 / n,
        })
    }

    /// Any two modes sampled on equally spaced nodes from head to tail (for PCA modes).
    pub fn from_modes(v1: Vec<f64>, v2: Vec<f64>, lambda_s: f64) -> Result<Self> {
        require_positive("lambda_s", lambda_s)?;
        if v1.len() != v2.len() {
            return Err(Error::param(
                "modes",
                "the two modes have different lengths",
            ));
        }
        require_range("mode length", v1.len(), 5, MAX_SEGMENTS + 1)?;
        if v1.iter().chain(&v2).any(|v| !v.is_finite()) {
            return Err(Error::param("modes", "modes contain NaN or Inf"));
        }
        Ok(ShapeBasis {
            modes: [v1, v2],
            lambda_s,
        })
    }

    /// Number of segments between the nodes.
    pub fn segments(&self) -> usize {
        self.modes[0].len() - 1
    }

    /// λ_s in body lengths.
    pub fn lambda_s(&self) -> f64 {
        self.lambda_s
    }

    /// Mode `j` (0 or 1) at every node.
    pub fn mode(&self, j: usize) -> &[f64] {
        &self.modes[j]
    }
}

/// Node positions s_k = k/segments.
pub fn nodes(segments: usize) -> Vec<f64> {
    (0..=segments).map(|k| k as f64 / segments as f64).collect()
}

/// Trapezoid quadrature weights on the nodes (they sum to L = 1).
pub fn trapezoid_weights(segments: usize) -> Vec<f64> {
    let ds = 1.0 / segments as f64;
    (0..=segments)
        .map(|k| {
            if k == 0 || k == segments {
                ds / 2.0
            } else {
                ds
            }
        })
        .collect()
}

/// Which point and orientation of the body the body frame is attached to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Frame {
    /// The s = 0 frame, aligned with the head tangent.
    Head,
    /// The backbone centroid with the mean tangent angle (default).
    #[default]
    Mean,
    /// Minimum perturbation coordinates (Hatton & Choset 2015). Postures are the `Mean` ones;
    /// the geometry layer's minimum-perturbation frame applies the gauge change to the
    /// connection and to RFT net poses.
    Mpc,
}

/// The backbone at one shape, in the chosen body frame.
#[derive(Debug, Clone)]
pub struct Posture {
    /// Quadrature weight of each node (BL).
    pub weights: Vec<f64>,
    /// Node positions in the body frame (BL).
    pub pos: Vec<[f64; 2]>,
    /// Unit tangents in the body frame, pointing towards the head.
    pub tangent: Vec<[f64; 2]>,
    /// ∂pos/∂w_j for j = 0, 1 (BL per unit of w).
    pub dpos: Vec<[[f64; 2]; 2]>,
    /// Tangent angle relative to the body frame (rad).
    pub theta: Vec<f64>,
}

/// Cumulative trapezoid integral of `f` over the nodes, starting at 0.
fn cumulative(f: impl Fn(usize) -> f64, nodes: usize, ds: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(nodes);
    let mut acc = 0.0;
    out.push(0.0);
    let mut prev = f(0);
    for k in 1..nodes {
        let cur = f(k);
        acc += 0.5 * (prev + cur) * ds;
        out.push(acc);
        prev = cur;
    }
    out
}

/// Computes the backbone at shape `alpha` in `frame`.
pub fn posture(basis: &ShapeBasis, alpha: [f64; 2], frame: Frame) -> Result<Posture> {
    if !alpha.iter().all(|w| w.is_finite()) {
        return Err(Error::param(
            "shape",
            format!("w1, w2 must be finite, got {alpha:?}"),
        ));
    }
    let segments = basis.segments();
    let count = segments + 1;
    let ds = 1.0 / segments as f64;
    let scale = 1.0 / basis.lambda_s;
    let (v1, v2) = (basis.mode(0), basis.mode(1));
    let theta_j = [
        cumulative(|k| v1[k] * scale, count, ds),
        cumulative(|k| v2[k] * scale, count, ds),
    ];
    let theta: Vec<f64> = (0..count)
        .map(|k| alpha[0] * theta_j[0][k] + alpha[1] * theta_j[1][k])
        .collect();
    let x = cumulative(|k| -theta[k].cos(), count, ds);
    let y = cumulative(|k| -theta[k].sin(), count, ds);
    let d = |j: usize| {
        let tj = &theta_j[j];
        let th = &theta;
        (
            cumulative(|k| th[k].sin() * tj[k], count, ds),
            cumulative(|k| -th[k].cos() * tj[k], count, ds),
        )
    };
    let (d0, d1) = (d(0), d(1));
    let head = Posture {
        weights: trapezoid_weights(segments),
        pos: (0..count).map(|k| [x[k], y[k]]).collect(),
        tangent: theta.iter().map(|t| [t.cos(), t.sin()]).collect(),
        dpos: (0..count)
            .map(|k| [[d0.0[k], d0.1[k]], [d1.0[k], d1.1[k]]])
            .collect(),
        theta,
    };
    Ok(match frame {
        Frame::Head => head,
        Frame::Mean | Frame::Mpc => to_mean_frame(head, &theta_j),
    })
}

/// Re-expresses a head-frame posture in the centroid / mean-tangent-angle frame.
///
/// With r̄ = ∫ r ds, θ̄ = ∫ θ ds and r' = R(−θ̄)(r − r̄), the shape derivative is
/// ∂r'/∂w = R(−θ̄)(∂r/∂w − ∂r̄/∂w) − (∂θ̄/∂w) J r', where J rotates by +90°.
fn to_mean_frame(head: Posture, theta_j: &[Vec<f64>; 2]) -> Posture {
    let w = &head.weights;
    let mean = |f: &dyn Fn(usize) -> f64| (0..w.len()).map(|k| w[k] * f(k)).sum::<f64>();
    let theta_bar = mean(&|k| head.theta[k]);
    let r_bar = [mean(&|k| head.pos[k][0]), mean(&|k| head.pos[k][1])];
    let dtheta_bar = [mean(&|k| theta_j[0][k]), mean(&|k| theta_j[1][k])];
    let dr_bar = [0, 1].map(|j| [mean(&|k| head.dpos[k][j][0]), mean(&|k| head.dpos[k][j][1])]);
    let (c, s) = (theta_bar.cos(), theta_bar.sin());
    let rot = |v: [f64; 2]| [c * v[0] + s * v[1], -s * v[0] + c * v[1]];
    let pos: Vec<[f64; 2]> = head
        .pos
        .iter()
        .map(|p| rot([p[0] - r_bar[0], p[1] - r_bar[1]]))
        .collect();
    let dpos = head
        .dpos
        .iter()
        .zip(&pos)
        .map(|(dp, p)| {
            [0, 1].map(|j| {
                let q = rot([dp[j][0] - dr_bar[j][0], dp[j][1] - dr_bar[j][1]]);
                [q[0] + dtheta_bar[j] * p[1], q[1] - dtheta_bar[j] * p[0]]
            })
        })
        .collect();
    let theta: Vec<f64> = head.theta.iter().map(|t| t - theta_bar).collect();
    Posture {
        tangent: theta.iter().map(|t| [t.cos(), t.sin()]).collect(),
        weights: head.weights,
        pos,
        dpos,
        theta,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn straight_body_lies_behind_the_head() {
        let basis = ShapeBasis::serpenoid(1.0, 100).unwrap();
        let p = posture(&basis, [0.0, 0.0], Frame::Head).unwrap();
        assert_relative_eq!(p.pos[100][0], -1.0, epsilon = 1e-12);
        let m = posture(&basis, [0.0, 0.0], Frame::Mean).unwrap();
        assert_relative_eq!(m.pos[0][0], 0.5, epsilon = 1e-12);
    }

    #[test]
    fn constant_curvature_gives_a_circular_arc() {
        // w2 with n → 0 is not representable; use from_modes with a constant mode instead:
        // κ = w1/λ_s = 2π makes the unit body a closed circle of radius 1/(2π).
        let segs = 2000;
        let basis = ShapeBasis::from_modes(vec![1.0; segs + 1], vec![0.0; segs + 1], 1.0).unwrap();
        let p = posture(&basis, [2.0 * PI, 0.0], Frame::Head).unwrap();
        let end = p.pos[segs];
        assert!(end[0].abs() < 1e-9 && end[1].abs() < 1e-9, "{end:?}");
        assert_relative_eq!(p.theta[segs], 2.0 * PI, epsilon = 1e-9);
    }

    #[test]
    fn shape_derivatives_match_finite_differences() {
        let basis = ShapeBasis::serpenoid(1.3, 200).unwrap();
        for frame in [Frame::Head, Frame::Mean] {
            let a = [3.0, -2.0];
            let p = posture(&basis, a, frame).unwrap();
            let h = 1e-6;
            for j in 0..2 {
                let mut ap = a;
                let mut am = a;
                ap[j] += h;
                am[j] -= h;
                let pp = posture(&basis, ap, frame).unwrap();
                let pm = posture(&basis, am, frame).unwrap();
                for k in (0..=200).step_by(17) {
                    for c in 0..2 {
                        let fd = (pp.pos[k][c] - pm.pos[k][c]) / (2.0 * h);
                        assert_relative_eq!(p.dpos[k][j][c], fd, epsilon = 1e-7);
                    }
                }
            }
        }
    }

    #[test]
    fn mean_frame_has_zero_centroid_and_mean_angle() {
        let basis = ShapeBasis::serpenoid(0.8, 100).unwrap();
        let p = posture(&basis, [5.0, 2.0], Frame::Mean).unwrap();
        let cx: f64 = p.pos.iter().zip(&p.weights).map(|(r, w)| r[0] * w).sum();
        let th: f64 = p.theta.iter().zip(&p.weights).map(|(t, w)| t * w).sum();
        assert!(cx.abs() < 1e-12 && th.abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_parameters() {
        assert!(ShapeBasis::serpenoid(0.0, 100).is_err());
        assert!(ShapeBasis::serpenoid(1.0, 2).is_err());
        let b = ShapeBasis::serpenoid(1.0, 10).unwrap();
        assert!(posture(&b, [f64::NAN, 0.0], Frame::Mean).is_err());
    }
}
