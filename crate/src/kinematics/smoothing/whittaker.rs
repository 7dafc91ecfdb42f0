//! The Whittaker–Henderson smoother of one midline coordinate: ẑ = (I + λ DᵀD)⁻¹ y, D the
//! third differences (rows (−1, 3, −3, 1)), a discrete quintic smoothing spline that keeps
//! polynomials of degree ≤ 2. (I + λ DᵀD) is factored once as L Lᵀ, L lower banded with half
//! bandwidth 3, and each frame is two banded triangular solves, O(N). The bandwidth h, in
//! points, sets λ = h⁶. Layout: `y[j]` at raw point j, head (0) to tail; positions in file
//! units.

/// (I + λ DᵀD) for third differences D, factored as L Lᵀ with L lower banded (half bandwidth 3).
#[derive(Debug, Clone)]
pub struct Whittaker {
    n: usize,
    /// `l[i][k]` = L(i, i − k), k = 0..=3.
    l: Vec<[f64; 4]>,
}

impl Whittaker {
    /// The factored system of `n` points and penalty λ ≥ 0.
    pub fn new(n: usize, lambda: f64) -> Whittaker {
        // DᵀD(i, i−k) = Σ_r d_{r,i} d_{r,i−k}, rows r = 0..n−4 with d_r = (−1, 3, −3, 1) at r..r+3.
        let d = [-1.0, 3.0, -3.0, 1.0];
        let rows = n.saturating_sub(3);
        let a = |i: usize, k: usize| -> f64 {
            let j = i - k;
            let mut s = 0.0;
            for r in i.saturating_sub(3)..=j.min(rows.saturating_sub(1)) {
                if r < rows && i >= r && i - r < 4 && j >= r {
                    s += d[i - r] * d[j - r];
                }
            }
            lambda * s + if k == 0 { 1.0 } else { 0.0 }
        };
        let mut l = vec![[0.0; 4]; n];
        for i in 0..n {
            for k in (0..=3.min(i)).rev() {
                let j = i - k;
                let mut s = a(i, k);
                for m in 1..=3 {
                    if m + k <= 3 && j >= m {
                        s -= l[i][k + m] * l[j][m];
                    }
                }
                l[i][k] = if k == 0 {
                    s.max(1e-300).sqrt()
                } else {
                    s / l[j][0]
                };
            }
        }
        Whittaker { n, l }
    }

    /// ẑ = (I + λ DᵀD)⁻¹ y, in place.
    pub fn apply(&self, y: &mut [f64]) {
        let (n, l) = (self.n, &self.l);
        for i in 0..n {
            let mut s = y[i];
            for k in 1..=3.min(i) {
                s -= l[i][k] * y[i - k];
            }
            y[i] = s / l[i][0];
        }
        for i in (0..n).rev() {
            let mut s = y[i];
            for k in 1..=3 {
                if i + k < n {
                    s -= l[i + k][k] * y[i + k];
                }
            }
            y[i] = s / l[i][0];
        }
    }

    /// Smooths the x and y coordinates of `points` in place (centred first, so that the
    /// factorisation's rounding acts on the shape, not on the position in the image).
    pub fn apply_points(&self, points: &mut [[f64; 2]], buf: &mut Vec<f64>) {
        let n = points.len() as f64;
        for c in 0..2 {
            let mean = points.iter().map(|p| p[c]).sum::<f64>() / n;
            buf.clear();
            buf.extend(points.iter().map(|p| p[c] - mean));
            self.apply(buf);
            for (p, v) in points.iter_mut().zip(buf.iter()) {
                p[c] = v + mean;
            }
        }
    }
}

/// The penalty λ of bandwidth `h` points.
pub fn lambda_of(h: f64) -> f64 {
    h.powi(6)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_smoother_keeps_quadratics_and_solves_its_system() {
        // D annihilates polynomials of degree ≤ 2, so they pass unchanged at any λ.
        let n = 30;
        let w = Whittaker::new(n, 1e4);
        let q: Vec<f64> = (0..n)
            .map(|j| 1.0 + 0.3 * j as f64 - 0.02 * (j * j) as f64)
            .collect();
        let mut z = q.clone();
        w.apply(&mut z);
        for (a, b) in z.iter().zip(&q) {
            assert!((a - b).abs() < 1e-9, "{a} {b}");
        }
        // (I + λ DᵀD) ẑ = y, checked with D applied directly.
        let y: Vec<f64> = (0..n).map(|j| ((j * 7919) % 13) as f64).collect();
        let mut z = y.clone();
        let lambda = 3.7;
        Whittaker::new(n, lambda).apply(&mut z);
        let dz: Vec<f64> = z
            .windows(4)
            .map(|v| -v[0] + 3.0 * v[1] - 3.0 * v[2] + v[3])
            .collect();
        let mut back = z.clone();
        for (r, d) in dz.iter().enumerate() {
            for (k, c) in [-1.0, 3.0, -3.0, 1.0].iter().enumerate() {
                back[r + k] += lambda * c * d;
            }
        }
        for (a, b) in back.iter().zip(&y) {
            assert!((a - b).abs() < 1e-9, "{a} {b}");
        }
    }
}
