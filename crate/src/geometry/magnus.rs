//! The next order beyond the body-velocity integral, and the start phase of a cycle.
//!
//! For ġ = g ξ(t) (body velocity on the right, [`crate::se2`]) the Magnus expansion of the net
//! pose over one cycle is g(T) = exp(Ω₁ + Ω₂ + …) with
//!
//!   Ω₁ = ∫₀ᵀ ξ dt,   Ω₂ = ½ ∫₀ᵀ [C(t), ξ(t)] dt,  C(t) = ∫₀ᵗ ξ ds,
//!
//! (Ω̇ = ξ + ½[Ω, ξ] + …, the same sign as DA = dA + [A₁, A₂] in
//! [`crate::geometry::height`]). Ω₁ is the body-velocity integral; exp(Ω₁ + Ω₂) is the
//! second-order estimate of what composition on SE(2) adds, from velocity samples alone.
//!
//! Ω₁ does not depend on where in the cycle it starts, Ω₂ and the net pose do: starting at t₀
//! the net pose is expressed in the body frame at t₀. With one cycle's trajectory g(t) of direct
//! RFT (g(0) = e), periodicity gives g(t₀ + T) = g(T) g(t₀), so the net pose from t₀ is
//! g(t₀)⁻¹ g(T) g(t₀) ([`conjugate`]), no further solves. [`start_average`] averages a net pose
//! over the start phases of the trajectory's steps; [`magnus`] averages its estimate over the same
//! starts, so both compare like with like. Samples are equally spaced over one period
//! (`h` = T / N, sample n at t = n h, no repeated endpoint); integrals are trapezoidal.

use crate::se2::{bracket, conjugate, exp};

/// exp(Ω₁ + Ω₂) from `xi` (N samples of ξ over one period, spacing `h`), averaged over the N
/// start phases, as (x, y, θ).
pub fn magnus(xi: &[[f64; 3]], h: f64) -> [f64; 3] {
    let n = xi.len();
    let mut sum = [0.0; 3];
    for start in 0..n {
        let pose = magnus_from(xi, h, start);
        for r in 0..3 {
            sum[r] += pose[r] / n as f64;
        }
    }
    sum
}

/// exp(Ω₁ + Ω₂) of the cycle that starts at sample `start`.
pub fn magnus_from(xi: &[[f64; 3]], h: f64, start: usize) -> [f64; 3] {
    let n = xi.len();
    if n == 0 {
        return [0.0; 3];
    }
    let at = |k: usize| xi[(start + k) % n];
    let mut c = [0.0; 3];
    let mut omega2 = [0.0; 3];
    // ∫ [C, ξ] dt by the trapezoid rule over the N + 1 points of [t₀, t₀ + T]; C by the
    // trapezoid rule too. [C(t₀), ξ] = 0 at the first point.
    for k in 1..=n {
        let (a, b) = (at(k - 1), at(k));
        for r in 0..3 {
            c[r] += 0.5 * h * (a[r] + b[r]);
        }
        let w = if k == n { 0.5 } else { 1.0 };
        let br = bracket(c, b);
        for r in 0..3 {
            omega2[r] += 0.5 * w * h * br[r];
        }
    }
    exp([0, 1, 2].map(|r| c[r] + omega2[r]))
}

/// The net pose of one cycle `net` seen from the body frame at every pose of `poses` (the
/// trajectory's steps, the last, = `net`, excluded as the repeat of the first), each frame offset
/// by `offset(k)` (the mpc gauge β(α(t_k)), zero otherwise): the mean and the largest distance in
/// the plane of one start from that mean.
pub fn start_average(
    poses: &[[f64; 3]],
    net: [f64; 3],
    offset: &dyn Fn(usize) -> [f64; 3],
) -> ([f64; 3], f64) {
    let starts = poses.len().saturating_sub(1).max(1);
    let each: Vec<[f64; 3]> = (0..starts)
        .map(|k| {
            conjugate(
                offset(k),
                conjugate(poses.get(k).copied().unwrap_or([0.0; 3]), net),
            )
        })
        .collect();
    let mut mean = [0.0; 3];
    for e in &each {
        for r in 0..3 {
            mean[r] += e[r] / starts as f64;
        }
    }
    let spread = each
        .iter()
        .map(|e| (e[0] - mean[0]).hypot(e[1] - mean[1]))
        .fold(0.0, f64::max);
    (mean, spread)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::se2::compose;

    #[test]
    fn constant_velocity_is_the_exponential() {
        // [C, ξ] = 0 when ξ is constant, so Ω = T ξ exactly.
        let xi = vec![[0.3, -0.1, 0.2]; 64];
        let h = 1.0 / 64.0;
        let g = magnus(&xi, h);
        let e = exp([0.3, -0.1, 0.2]);
        assert!((0..3).all(|r| (g[r] - e[r]).abs() < 1e-13), "{g:?} {e:?}");
    }

    #[test]
    fn second_order_estimate_matches_composition_to_third_order() {
        // Forward for half the cycle, then a turn: exactly g(T) = exp(a) exp(b) =
        // exp(a + b + ½[a, b] + O(|a|³)). With |a|, |b| = 10⁻² the bracket is 5·10⁻⁵ and the
        // remainder ~10⁻⁶; the trapezoid rule errs only at the two jumps of ξ, O(h |a|²).
        let (a, b) = ([1e-2, 0.0, 0.0], [0.0, 0.0, 1e-2]);
        let n = 2000;
        let h = 1.0 / n as f64;
        let xi: Vec<[f64; 3]> = (0..n)
            .map(|k| {
                if k < n / 2 {
                    a.map(|v| 2.0 * v)
                } else {
                    b.map(|v| 2.0 * v)
                }
            })
            .collect();
        let direct = compose(exp(a), exp(b));
        let est = magnus_from(&xi, h, 0);
        let first = exp([a[0] + b[0], a[1] + b[1], a[2] + b[2]]);
        assert!(
            (direct[1] - first[1]).abs() > 4e-5,
            "the bracket matters here: {direct:?} {first:?}"
        );
        assert!(
            (0..3).all(|r| (est[r] - direct[r]).abs() < 2e-6),
            "{est:?} {direct:?}"
        );
        // Averaged over start phases against the exact trajectory seen from every start.
        let poses: Vec<[f64; 3]> = (0..=n)
            .map(|k| {
                let t = k as f64 * h;
                if k <= n / 2 {
                    exp(a.map(|v| 2.0 * t * v))
                } else {
                    compose(exp(a), exp(b.map(|v| 2.0 * (t - 0.5) * v)))
                }
            })
            .collect();
        let (mean, _) = start_average(&poses, direct, &|_| [0.0; 3]);
        let avg = magnus(&xi, h);
        assert!(
            (0..3).all(|r| (avg[r] - mean[r]).abs() < 2e-6),
            "{avg:?} {mean:?}"
        );
    }

    #[test]
    fn a_translation_is_the_same_from_every_start() {
        let poses: Vec<[f64; 3]> = (0..=10).map(|k| [0.1 * k as f64, 0.0, 0.0]).collect();
        let (mean, spread) = start_average(&poses, [1.0, 0.0, 0.0], &|_| [0.0; 3]);
        assert!((mean[0] - 1.0).abs() < 1e-15 && mean[1].abs() < 1e-15 && spread < 1e-15);
        // A body turned by 90° at some starts sees the same world translation sideways.
        let turned: Vec<[f64; 3]> = (0..=4)
            .map(|k| {
                [
                    0.0,
                    0.0,
                    if k % 2 == 1 {
                        std::f64::consts::FRAC_PI_2
                    } else {
                        0.0
                    },
                ]
            })
            .collect();
        let (m, s) = start_average(&turned, [1.0, 0.0, 0.0], &|_| [0.0; 3]);
        assert!(
            (m[0] - 0.5).abs() < 1e-12 && (m[1] + 0.5).abs() < 1e-12 && s > 0.7,
            "{m:?} {s}"
        );
    }
}
