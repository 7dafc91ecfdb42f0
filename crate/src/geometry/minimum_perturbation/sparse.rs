//! Block 5-point-stencil matrices on a grid and symmetric Gauss–Seidel preconditioned CG.
//!
//! The mpc normal equations couple each node only with its four grid neighbours, with b × b
//! blocks (b = 1 for β_θ, b = 2 for (β_x, β_y)). Storage per node: the diagonal block and the
//! four neighbour blocks (order: i−1, i+1, j−1, j+1; node n = i·m + j), row-major b × b.
//! The preconditioner is block SSOR, M = (D/ω + L)(D/ω)⁻¹(D/ω + U) (one forward and one
//! backward relaxed block Gauss–Seidel sweep; the constant factor ω/(2 − ω) is irrelevant to
//! CG): symmetric positive definite whenever the diagonal blocks are, 0 < ω < 2.

/// A symmetric block 5-point matrix.
pub struct Block5 {
    m: usize,
    b: usize,
    omega: f64,
    diag: Vec<f64>,
    off: [Vec<f64>; 4],
}

/// SSOR relaxation ω ≈ 2 / (1 + c π h) (the optimal-ω form of Young's SOR theory for the
/// Laplacian, h the grid step in cells): c = 3.5 minimised the iterations on 41² and 101²
/// C. elegans connections (ω = 1.8 on 101²: half the iterations of ω = 1).
const SSOR_C: f64 = 3.5;
/// Largest ω used: SSOR diverges at ω = 2, and close to it convergence is erratic.
const MAX_OMEGA: f64 = 1.95;

impl Block5 {
    /// Zero matrix for an m × m grid with b × b blocks.
    pub fn new(m: usize, b: usize) -> Self {
        let len = m * m * b * b;
        let omega = (2.0 / (1.0 + SSOR_C * std::f64::consts::PI / (m.max(2) - 1) as f64))
            .clamp(1.0, MAX_OMEGA);
        Block5 {
            m,
            b,
            omega,
            diag: vec![0.0; len],
            off: [0, 1, 2, 3].map(|_| vec![0.0; len]),
        }
    }

    /// Adds the 2b × 2b element matrix `local` of the edge n0 → n1 (n1 = n0 + m for `dir` 0,
    /// n0 + 1 for `dir` 1), unknowns ordered [u(n0); u(n1)].
    pub fn add_edge(&mut self, n0: usize, n1: usize, dir: usize, local: &[f64]) {
        let (b, bb, w) = (self.b, self.b * self.b, 2 * self.b);
        let (fwd, back) = if dir == 0 { (1, 0) } else { (3, 2) };
        for r in 0..b {
            for c in 0..b {
                self.diag[n0 * bb + r * b + c] += local[r * w + c];
                self.diag[n1 * bb + r * b + c] += local[(b + r) * w + b + c];
                self.off[fwd][n0 * bb + r * b + c] += local[r * w + b + c];
                self.off[back][n1 * bb + r * b + c] += local[(b + r) * w + c];
            }
        }
    }

    /// Neighbour index in direction `d`, if inside the grid.
    fn neighbour(&self, n: usize, d: usize) -> Option<usize> {
        let (i, j, m) = (n / self.m, n % self.m, self.m);
        match d {
            0 if i > 0 => Some(n - m),
            1 if i + 1 < m => Some(n + m),
            2 if j > 0 => Some(n - 1),
            3 if j + 1 < m => Some(n + 1),
            _ => None,
        }
    }

    /// out += block · x[k..k+b] for the block starting at `at` in `blocks`.
    fn gemv(&self, blocks: &[f64], at: usize, x: &[f64], k: usize, out: &mut [f64], sign: f64) {
        let b = self.b;
        for r in 0..b {
            out[r] += sign
                * (0..b)
                    .map(|c| blocks[at + r * b + c] * x[k + c])
                    .sum::<f64>();
        }
    }

    /// y = A x.
    pub fn apply(&self, x: &[f64], y: &mut [f64]) {
        let (b, bb) = (self.b, self.b * self.b);
        for n in 0..self.m * self.m {
            let mut acc = [0.0; 2];
            self.gemv(&self.diag, n * bb, x, n * b, &mut acc, 1.0);
            for d in 0..4 {
                if let Some(k) = self.neighbour(n, d) {
                    self.gemv(&self.off[d], n * bb, x, k * b, &mut acc, 1.0);
                }
            }
            y[n * b..n * b + b].copy_from_slice(&acc[..b]);
        }
    }

    /// Solves the b × b diagonal block of node n against `r` (b ≤ 2).
    fn solve_diag(&self, n: usize, r: [f64; 2]) -> [f64; 2] {
        let bb = self.b * self.b;
        let d = &self.diag[n * bb..n * bb + bb];
        if self.b == 1 {
            return [r[0] / d[0], 0.0];
        }
        let det = d[0] * d[3] - d[1] * d[2];
        [
            (d[3] * r[0] - d[1] * r[1]) / det,
            (d[0] * r[1] - d[2] * r[0]) / det,
        ]
    }

    /// z = M⁻¹ r for the symmetric Gauss–Seidel preconditioner.
    pub fn precondition(&self, r: &[f64], z: &mut [f64]) {
        let (b, bb, nn) = (self.b, self.b * self.b, self.m * self.m);
        // Forward: (D + L) y = r, L = neighbours with a smaller index (i−1, j−1).
        for n in 0..nn {
            let mut acc = [0.0; 2];
            acc[..b].copy_from_slice(&r[n * b..n * b + b]);
            for d in [0, 2] {
                if let Some(k) = self.neighbour(n, d) {
                    self.gemv(&self.off[d], n * bb, z, k * b, &mut acc, -1.0);
                }
            }
            let y = self.solve_diag(n, acc);
            for r in 0..b {
                z[n * b + r] = self.omega * y[r];
            }
        }
        // Backward: (D + U) z = D y, i.e. z_n = y_n − D_n⁻¹ Σ_U A z.
        for n in (0..nn).rev() {
            let mut acc = [0.0; 2];
            for d in [1, 3] {
                if let Some(k) = self.neighbour(n, d) {
                    self.gemv(&self.off[d], n * bb, z, k * b, &mut acc, 1.0);
                }
            }
            let c = self.solve_diag(n, acc);
            for r in 0..b {
                z[n * b + r] -= self.omega * c[r];
            }
        }
    }
}
