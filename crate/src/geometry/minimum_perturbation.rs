//! Minimum perturbation coordinates (mpc): the body frame that makes the connection as small as
//! possible, so that the height-function integral best predicts the net motion.
//!
//! After Hatton & Choset, "Nonconservativity and noncommutativity in locomotion" (EPJ ST 2015)
//! and the SI "Minimum perturbation coordinates" of Rieser, Chong et al. (PNAS 2024).
//!
//! **Gauge change.** The new frame sits at the pose β(α) = (β_x, β_y, β_θ) ∈ SE(2) relative to
//! the base frame of `field` (the mean frame in the `predict` command); its world pose is g' = g β.
//! From ġ = g ξ, ξ' = g'⁻¹ġ' = Ad_{β⁻¹} ξ + β⁻¹β̇, so with b = (β_x, β_y) and J b = (−β_y, β_x)
//!
//!   A'_θ = A_θ + ∇β_θ,   A'_{xy} = R(−β_θ) (A_{xy} + J b A_θ + ∇b)   (exact).
//!
//! **θ row** (Hodge–Helmholtz): minimise ∫|A_θ + ∇β_θ|², i.e. ∇²β_θ = −∇·A_θ with the natural
//! boundary condition n·(∇β_θ + A_θ) = 0; β_θ is fixed to zero mean over the grid.
//! **x, y rows**: R(−β_θ) preserves |A'_x|² + |A'_y|² pointwise, so β_x, β_y minimise
//! ∫|A_x + ∇β_x − β_y A_θ|² + |A_y + ∇β_y + β_x A_θ|², a coupled linear least-squares problem
//! (with the base frame's A_θ, as the formula above shows).
//!
//! **Discretisation.** Both functionals are sampled on the grid edges: the gradient along an
//! edge is the node difference over h, A and b are the averages of the two end nodes, and each
//! edge carries the trapezoid weight h² (h²/2 on the boundary). The normal equations (a
//! 5-point Neumann Laplacian for θ, its coupled 2 × 2 block version for x, y) are assembled
//! as block 5-point matrices and solved by conjugate gradients preconditioned with symmetric
//! block Gauss–Seidel (`frame/sparse.rs`): O(m²) work per iteration, O(√m)–O(m) iterations.
//! A' is then evaluated at the nodes with the central differences of
//! [`ScalarField::derivative`].
//!
//! **Net motion in mpc.** Since α(T) = α(0) = α₀, the mpc frame's net pose over a cycle in its
//! own initial frame is g'(0)⁻¹ g'(T) = β(α₀)⁻¹ · Δ_base · β(α₀) ([`crate::se2::conjugate`]).
//! Units: β_x, β_y in BL, β_θ in rad; fields are row-major like every [`ScalarField`].

use crate::error::{require_positive, require_range, Error, Result};
use crate::physics::connection::ConnectionField;
use crate::shape::grid::{Grid, ScalarField};
use serde::{Deserialize, Serialize};
use sparse::Block5;

mod sparse;

/// Solver settings for [`minimum_perturbation`].
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(default)]
pub struct MpcParams {
    /// Relative residual ‖r‖/‖b‖ at which conjugate gradients stop.
    pub tolerance: f64,
    /// Iteration cap per solve.
    pub max_iterations: usize,
}

/// Default CG tolerance: the relative 10⁻¹⁰ the force balance is solved to
/// ([`crate::physics::solve::TOLERANCE`]), so that β is as precise as the connection it comes
/// from.
pub const DEFAULT_TOLERANCE: f64 = 1e-10;
/// Default CG iteration cap: the preconditioned CG needs O(√m)–O(m) iterations on an m × m
/// grid (module doc), far fewer than 20 000 at the largest grid (401 nodes a side), so the cap
/// only stops a solve that does not converge.
pub const DEFAULT_MAX_ITERATIONS: usize = 20_000;

impl Default for MpcParams {
    fn default() -> Self {
        MpcParams {
            tolerance: DEFAULT_TOLERANCE,
            max_iterations: DEFAULT_MAX_ITERATIONS,
        }
    }
}

/// Convergence record of the two solves and the connection norms ∫|A|² before and after.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct MpcStats {
    /// CG iterations of the θ solve.
    pub iterations_theta: usize,
    /// CG iterations of the coupled x, y solve.
    pub iterations_xy: usize,
    /// Final relative residuals (θ, xy).
    pub residual: [f64; 2],
    /// ∫(|A_x|² + |A_y|²) and ∫|A_θ|² in the base frame.
    pub norm_before: [f64; 2],
    /// The same in mpc.
    pub norm_after: [f64; 2],
}

/// The mpc frame: its offset β from the base frame and the connection expressed in it.
#[derive(Debug, Clone)]
pub struct Mpc {
    /// β_x, β_y (BL) and β_θ (rad) at every node.
    pub beta: [ScalarField; 3],
    /// A' in mpc.
    pub connection: ConnectionField,
    /// Solver record.
    pub stats: MpcStats,
}

impl Mpc {
    /// β at any shape (bicubic interpolant).
    pub fn beta_at(&self, alpha: [f64; 2]) -> [f64; 3] {
        [0, 1, 2].map(|r| self.beta[r].at(alpha))
    }
}

/// One grid edge: end nodes, direction (0 = w1, 1 = w2) and quadrature weight.
struct Edge {
    n0: usize,
    n1: usize,
    dir: usize,
    w: f64,
}

fn edges(grid: &Grid) -> Vec<Edge> {
    let (m, h) = (grid.m(), grid.step());
    let edge_weight = |k: usize| {
        if k == 0 || k == m - 1 {
            h * h / 2.0
        } else {
            h * h
        }
    };
    let mut out = Vec::with_capacity(2 * m * (m - 1));
    for i in 0..m {
        for j in 0..m {
            let n0 = i * m + j;
            if i + 1 < m {
                out.push(Edge {
                    n0,
                    n1: n0 + m,
                    dir: 0,
                    w: edge_weight(j),
                });
            }
            if j + 1 < m {
                out.push(Edge {
                    n0,
                    n1: n0 + 1,
                    dir: 1,
                    w: edge_weight(i),
                });
            }
        }
    }
    out
}

/// Preconditioned conjugate gradients for the symmetric positive (semi-)definite `apply`.
fn pcg(matrix: &Block5, rhs: &[f64], params: &MpcParams) -> (Vec<f64>, usize, f64) {
    let n = rhs.len();
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let norm_b = dot(rhs, rhs).sqrt().max(f64::MIN_POSITIVE);
    let mut x = vec![0.0; n];
    let mut r = rhs.to_vec();
    let precond = |r: &[f64]| -> Vec<f64> {
        let mut z = vec![0.0; n];
        matrix.precondition(r, &mut z);
        z
    };
    let mut z = precond(&r);
    let mut p = z.clone();
    let mut rz = dot(&r, &z);
    let mut ap = vec![0.0; n];
    let mut res = dot(&r, &r).sqrt() / norm_b;
    for it in 0..params.max_iterations {
        if res <= params.tolerance {
            return (x, it, res);
        }
        matrix.apply(&p, &mut ap);
        let pap = dot(&p, &ap);
        if pap <= 0.0 || !pap.is_finite() {
            return (x, it, res);
        }
        let alpha = rz / pap;
        x.iter_mut().zip(&p).for_each(|(x, p)| *x += alpha * p);
        r.iter_mut().zip(&ap).for_each(|(r, a)| *r -= alpha * a);
        res = dot(&r, &r).sqrt() / norm_b;
        z = precond(&r);
        let rz_new = dot(&r, &z);
        let beta = rz_new / rz;
        rz = rz_new;
        p.iter_mut().zip(&z).for_each(|(p, z)| *p = z + beta * *p);
    }
    (x, params.max_iterations, res)
}

/// Node values of one connection entry.
fn entry(field: &ConnectionField, r: usize, c: usize) -> &[f64] {
    field.entries[r][c].values()
}

/// ∫ Σ|A_r|² over the grid (trapezoid weights) for rows x+y and θ.
fn norms(field: &ConnectionField) -> [f64; 2] {
    let (m, h) = (field.grid().m(), field.grid().step());
    let w = |k: usize| if k == 0 || k == m - 1 { h / 2.0 } else { h };
    let mut out = [0.0; 2];
    for i in 0..m {
        for j in 0..m {
            let k = i * m + j;
            let sq = |r: usize| entry(field, r, 0)[k].powi(2) + entry(field, r, 1)[k].powi(2);
            out[0] += w(i) * w(j) * (sq(0) + sq(1));
            out[1] += w(i) * w(j) * sq(2);
        }
    }
    out
}

/// Solves for the mpc frame of `field` (see the module doc).
pub fn minimum_perturbation(field: &ConnectionField, params: &MpcParams) -> Result<Mpc> {
    require_positive("tolerance", params.tolerance)?;
    require_range("max_iterations", params.max_iterations, 1, 10_000_000)?;
    let grid = *field.grid();
    let (n, h) = (grid.m() * grid.m(), grid.step());
    let es = edges(&grid);
    let avg = |v: &[f64], e: &Edge| 0.5 * (v[e.n0] + v[e.n1]);
    let ath = [entry(field, 2, 0), entry(field, 2, 1)];

    // θ: minimise Σ w (l·b + Ā_θ)², l = (−1, 1)/h  ⇒  (Σ w l lᵀ) b = −Σ w l Ā_θ.
    let mut lap = Block5::new(grid.m(), 1);
    let mut rhs = vec![0.0; n];
    for e in &es {
        let l = [-1.0 / h, 1.0 / h];
        lap.add_edge(e.n0, e.n1, e.dir, &outer(e.w, &[l], 2));
        let a = avg(ath[e.dir], e);
        rhs[e.n0] -= e.w * l[0] * a;
        rhs[e.n1] -= e.w * l[1] * a;
    }
    let (mut bth, it_th, res_th) = pcg(&lap, &rhs, params);
    let mean = bth.iter().sum::<f64>() / n as f64;
    bth.iter_mut().for_each(|b| *b -= mean);

    // x, y: r_x = Δb_x/h − T b̄_y + Ā_x, r_y = Δb_y/h + T b̄_x + Ā_y, T = Ā_θ, unknowns
    // interleaved per node as (b_x, b_y); l_x, l_y their coefficients on [u(n0); u(n1)].
    let ax = [entry(field, 0, 0), entry(field, 0, 1)];
    let ay = [entry(field, 1, 0), entry(field, 1, 1)];
    let mut sys = Block5::new(grid.m(), 2);
    let mut rhs = vec![0.0; 2 * n];
    for e in &es {
        let t = avg(ath[e.dir], e);
        let lx = [-1.0 / h, -t / 2.0, 1.0 / h, -t / 2.0];
        let ly = [t / 2.0, -1.0 / h, t / 2.0, 1.0 / h];
        sys.add_edge(e.n0, e.n1, e.dir, &outer(e.w, &[lx, ly], 4));
        let (cx, cy) = (avg(ax[e.dir], e), avg(ay[e.dir], e));
        for (k, node) in [2 * e.n0, 2 * e.n0 + 1, 2 * e.n1, 2 * e.n1 + 1]
            .into_iter()
            .enumerate()
        {
            rhs[node] -= e.w * (lx[k] * cx + ly[k] * cy);
        }
    }
    let (bxy, it_xy, res_xy) = pcg(&sys, &rhs, params);
    if !bxy.iter().chain(&bth).all(|v| v.is_finite()) {
        return Err(Error::Internal(
            "mpc solve produced non-finite values".into(),
        ));
    }
    let beta = [
        ScalarField::new(grid, bxy.iter().step_by(2).copied().collect())?,
        ScalarField::new(grid, bxy.iter().skip(1).step_by(2).copied().collect())?,
        ScalarField::new(grid, bth)?,
    ];
    let connection = gauge_transform(field, &beta)?;
    let stats = MpcStats {
        iterations_theta: it_th,
        iterations_xy: it_xy,
        residual: [res_th, res_xy],
        norm_before: norms(field),
        norm_after: norms(&connection),
    };
    Ok(Mpc {
        beta,
        connection,
        stats,
    })
}

/// w Σ_r l_r l_rᵀ as a row-major k × k matrix, for coefficient rows of length k.
fn outer<const K: usize>(w: f64, rows: &[[f64; K]], k: usize) -> Vec<f64> {
    let mut out = vec![0.0; k * k];
    for l in rows {
        for a in 0..k {
            for b in 0..k {
                out[a * k + b] += w * l[a] * l[b];
            }
        }
    }
    out
}

/// The connection in the frame offset by β from the base frame (exact formula of the module
/// doc, with ∇β by central differences).
pub fn gauge_transform(
    field: &ConnectionField,
    beta: &[ScalarField; 3],
) -> Result<ConnectionField> {
    let grid = *field.grid();
    if beta.iter().any(|b| b.grid() != &grid) {
        return Err(Error::param(
            "beta",
            "β must be sampled on the connection's grid",
        ));
    }
    let n = grid.m() * grid.m();
    let grads = beta.each_ref().map(|b| [b.derivative(0), b.derivative(1)]);
    let (bx, by, bt) = (beta[0].values(), beta[1].values(), beta[2].values());
    let mut out = vec![vec![0.0; n]; 6];
    for c in 0..2 {
        let (axc, ayc, atc) = (entry(field, 0, c), entry(field, 1, c), entry(field, 2, c));
        let (gx, gy, gt) = (
            grads[0][c].values(),
            grads[1][c].values(),
            grads[2][c].values(),
        );
        for k in 0..n {
            let ux = axc[k] - by[k] * atc[k] + gx[k];
            let uy = ayc[k] + bx[k] * atc[k] + gy[k];
            let (s, co) = bt[k].sin_cos();
            out[c][k] = co * ux + s * uy;
            out[2 + c][k] = -s * ux + co * uy;
            out[4 + c][k] = atc[k] + gt[k];
        }
    }
    let mut f = out.into_iter().map(|v| ScalarField::new(grid, v));
    let mut next = || {
        f.next()
            .unwrap_or_else(|| Err(Error::Internal("field count".into())))
    };
    let entries = [[next()?, next()?], [next()?, next()?], [next()?, next()?]];
    Ok(ConnectionField {
        entries,
        residual: field.residual.clone(),
    })
}
