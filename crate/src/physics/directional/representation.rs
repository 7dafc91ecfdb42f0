//! How ξ̂(α, φ) is represented between the K solved directions φ_k = 2πk/K: piecewise
//! linear, or the local cubic, the 4-point Lagrange interpolant through directions
//! k − 1, …, k + 2 (periodic in φ, error O(K⁻⁴) where ξ̂ is smooth); and the estimate of that
//! error from the directions themselves, the representation of the even half evaluated at the
//! odd ones (the module doc of [`super`]). Units: ξ̂ in BL and rad per unit of shape change;
//! a node's directions are `xis[k]` = (x, y, θ) for k = 0..K.

use serde::{Deserialize, Serialize};

/// How ξ̂(α, φ) is represented between the solved directions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Representation {
    /// Linear between the two neighbouring directions.
    PiecewiseLinear,
    /// The 4-point Lagrange cubic through directions k − 1, …, k + 2 (periodic).
    #[default]
    LocalCubic,
}

impl Representation {
    /// Indices (mod K, offsets from k₀ = ⌊φK/2π⌋) and weights of the directions that give ξ̂
    /// at local coordinate t ∈ [0, 1) of cell k₀.
    pub(super) fn weights(self, t: f64) -> [(isize, f64); 4] {
        match self {
            Representation::PiecewiseLinear => [(0, 1.0 - t), (1, t), (-1, 0.0), (2, 0.0)],
            Representation::LocalCubic => [
                (-1, -t * (t - 1.0) * (t - 2.0) / 6.0),
                (0, (t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0),
                (1, -(t + 1.0) * t * (t - 2.0) / 2.0),
                (2, (t + 1.0) * t * (t - 1.0) / 6.0),
            ],
        }
    }
}

/// The relative error of the representation from the even directions at the odd ones.
pub(super) fn halving_error(representation: Representation, xis: &[[f64; 3]]) -> f64 {
    let half = xis.len() / 2;
    let (mut err, mut norm) = (0.0, 0.0);
    for k in (1..xis.len()).step_by(2) {
        // Direction k sits halfway between even directions k − 1 and k + 1: t = ½ in the half
        // set's cell (k − 1)/2.
        let k0 = (k - 1) / 2;
        let mut est = [0.0; 3];
        for (offset, w) in representation.weights(0.5) {
            let x = xis[2 * ((k0 as isize + offset).rem_euclid(half as isize) as usize)];
            for r in 0..3 {
                est[r] += w * x[r];
            }
        }
        for r in 0..3 {
            err += (xis[k][r] - est[r]).powi(2);
            norm += xis[k][r].powi(2);
        }
    }
    if norm > 0.0 {
        (err / norm).sqrt()
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cubic_weights_reproduce_cubics_and_linear_weights_lines() {
        for t in [0.0, 0.25, 0.5, 0.9] {
            let f = |x: f64| 1.0 - 2.0 * x + 0.5 * x * x - 0.3 * x * x * x;
            let c: f64 = Representation::LocalCubic
                .weights(t)
                .iter()
                .map(|&(o, w)| w * f(o as f64))
                .sum();
            assert!((c - f(t)).abs() < 1e-14, "{t}");
            let l: f64 = Representation::PiecewiseLinear
                .weights(t)
                .iter()
                .map(|&(o, w)| w * (3.0 - o as f64))
                .sum();
            assert!((l - (3.0 - t)).abs() < 1e-14);
        }
    }
}
