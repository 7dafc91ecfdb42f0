//! Gait optimisation (beyond the paper): the ascent to the Fourier-series gait of order K ≤ 4 (default 3)
//! that maximises the geometric displacement per cycle along x, y or θ, inside the disc
//! |α| ≤ `bound` of shape space.
//!
//! Search space: star-shaped gaits α(φ) = c + r(φ)(d sin φ, cos φ), d = ±1 (clockwise for +1,
//! like the serpenoid circle), r(φ) = r₀ + Σ_{k=1}^{K−1} (a_k cos kφ + b_k sin kφ) > 0. This
//! is exactly a Cartesian Fourier series of order K (products of harmonics k and 1 give k ± 1),
//! and it is returned as one. Why not free Cartesian coefficients: a path that winds n times
//! around a region collects n times its displacement, so an unconstrained series of order 3
//! simply runs a circle three times per "cycle"; the polar form keeps winding number one.
//!
//! Objective: J(p) = ∮_γ H_r dw2 = ∬_γ f_r, f_r the height function of row r (dA, or DA with
//! `bracket`), sampled at N phases (periodic trapezoid rule). Gradient after Ramasamy & Hatton's
//! "soap-bubble" argument (2019): moving the boundary by δα changes ∬ f by ∮ f (δα · n) ds; for
//! any parametrisation this is δJ = ∫ f(α(t)) (δw1 ẇ2 − δw2 ẇ1) dt, so with Fourier
//! parameters p (∂α/∂p = e₁, e₂ for the centre, ψ_k(φ)(d sin φ, cos φ) for the radius terms)
//! every partial derivative is one boundary quadrature, independent of the orientation.
//! Bound: quadratic penalty μ ∫ max(0, |α| − bound)² dt with μ raised ×10 over four stages
//! (μ₀ = 10 max|f|), each stage a BFGS ascent with backtracking (Armijo); the result is then
//! scaled into the disc. Starts: the best centred circle, and circles of radius 2·bound/3
//! offset by ±bound/3 along w1 (or w2 for y) in both directions; the best result wins, so
//! the optimum is never below the best centred circle.

use crate::error::{Error, Result};
use crate::geometry::height::HeightFunction;
use crate::shape::gait::{phases, Fourier, Gait};
use bfgs::bfgs;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

mod bfgs;

/// Highest Fourier order the optimiser accepts.
pub const MAX_ORDER: usize = 4;
/// Boundary samples of the objective and its gradient.
pub const SAMPLES: usize = 360;
/// r(φ) below this fraction of the mean radius p[2] counts as a pinched gait (the polar
/// parametrisation degenerates as r → 0; 10⁻³ refuses it well before).
const MIN_RADIUS: f64 = 1e-3;
/// Penalty stages of the bound: μ starts at [`FIRST_PENALTY`] × max |height| and grows by
/// [`PENALTY_GROWTH`] per stage (the quadratic-penalty method, Nocedal & Wright §17.1), each
/// stage a BFGS run from the last one's optimum with a quarter of the iterations. At the last
/// μ (10⁴ × the height scale) the bound is nearly hard; the final projection makes it exact.
const PENALTY_STAGES: i32 = 4;
const FIRST_PENALTY: f64 = 10.0;
const PENALTY_GROWTH: f64 = 10.0;

/// The displacement component to maximise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Objective {
    /// Forward Δx.
    #[default]
    X,
    /// Lateral Δy.
    Y,
    /// Rotation Δθ.
    Theta,
}

impl Objective {
    /// The row of the height function (x, y, θ) this component is.
    pub fn row(self) -> usize {
        match self {
            Objective::X => 0,
            Objective::Y => 1,
            Objective::Theta => 2,
        }
    }
}

/// Polar parameters p = (c₁, c₂, r₀, a₁, b₁, …, a_{K−1}, b_{K−1}) as a Cartesian series of
/// order K (see the module doc), for direction `d` = ±1.
fn to_fourier(p: &[f64], d: f64) -> Result<Fourier> {
    let k_max = (p.len() - 3) / 2 + 1;
    let (mut cos, mut sin) = (vec![[0.0; 2]; k_max + 1], vec![[0.0; 2]; k_max + 1]);
    let mut center = [p[0], p[1]];
    // r(φ) sin φ and r(φ) cos φ, harmonic by harmonic (index = harmonic, 0 = constant).
    sin[1][0] += d * p[2];
    cos[1][1] += p[2];
    for k in 1..k_max {
        let (a, b) = (p[1 + 2 * k], p[2 + 2 * k]);
        // cos kφ sin φ = ½[sin(k+1)φ − sin(k−1)φ],  sin kφ sin φ = ½[cos(k−1)φ − cos(k+1)φ]
        sin[k + 1][0] += d * a / 2.0;
        sin[k - 1][0] -= d * a / 2.0;
        cos[k - 1][0] += d * b / 2.0;
        cos[k + 1][0] -= d * b / 2.0;
        // cos kφ cos φ = ½[cos(k+1)φ + cos(k−1)φ],  sin kφ cos φ = ½[sin(k+1)φ + sin(k−1)φ]
        cos[k + 1][1] += a / 2.0;
        cos[k - 1][1] += a / 2.0;
        sin[k + 1][1] += b / 2.0;
        sin[k - 1][1] += b / 2.0;
    }
    center[0] += cos[0][0];
    center[1] += cos[0][1];
    Fourier::new(center, cos[1..].to_vec(), sin[1..].to_vec())
}

/// r(φ) for the polar parameters.
fn radius(p: &[f64], phi: f64) -> f64 {
    let mut r = p[2];
    for k in 1..(p.len() - 3) / 2 + 1 {
        let (s, c) = (k as f64 * phi).sin_cos();
        r += p[1 + 2 * k] * c + p[2 + 2 * k] * s;
    }
    r
}

/// J(p) and its soap-bubble gradient for row `row`; None if the gait leaves the grid or
/// r(φ) stops being positive.
fn value_and_gradient(
    height: &HeightFunction,
    row: usize,
    p: &[f64],
    d: f64,
) -> Option<(f64, Vec<f64>)> {
    let f = to_fourier(p, d).ok()?;
    let dt = TAU / SAMPLES as f64;
    let comp = &height.components[row];
    let mut j = 0.0;
    let mut grad = vec![0.0; p.len()];
    for t in phases(&f, SAMPLES) {
        let (w, v) = (f.shape(t), f.shape_velocity(t));
        if !height.grid().contains(w) || radius(p, t) <= MIN_RADIUS * p[2].abs() {
            return None;
        }
        j += comp.row_primitive(w) * v[1] * dt;
        let s = comp.at(w) * dt;
        // δJ = ∫ f (δw1 ẇ2 − δw2 ẇ1) dt; δw = e₁, e₂ for c, and ψ(φ)(d sin φ, cos φ) for r.
        grad[0] += s * v[1];
        grad[1] -= s * v[0];
        let (sn, cs) = t.sin_cos();
        let normal = s * (d * sn * v[1] - cs * v[0]);
        grad[2] += normal;
        for k in 1..(p.len() - 3) / 2 + 1 {
            let (sk, ck) = (k as f64 * t).sin_cos();
            grad[1 + 2 * k] += normal * ck;
            grad[2 + 2 * k] += normal * sk;
        }
    }
    Some((j, grad))
}

/// Scales the gait into the disc |α| ≤ bound (about the origin, which keeps it star-shaped).
fn project(p: &mut [f64], d: f64, bound: f64) {
    let Ok(f) = to_fourier(p, d) else { return };
    let r = phases(&f, SAMPLES)
        .iter()
        .map(|&t| f.shape(t))
        .fold(0.0, |m: f64, w| m.max(w[0].hypot(w[1])));
    if r > bound {
        p.iter_mut().for_each(|v| *v *= bound / r);
    }
}

/// Penalised objective J − μ ∫ max(0, |α| − bound)² dt and its gradient.
fn penalised(
    height: &HeightFunction,
    row: usize,
    p: &[f64],
    d: f64,
    bound: f64,
    mu: f64,
) -> Option<(f64, Vec<f64>)> {
    let (mut j, mut g) = value_and_gradient(height, row, p, d)?;
    let f = to_fourier(p, d).ok()?;
    let dt = TAU / SAMPLES as f64;
    for t in phases(&f, SAMPLES) {
        let w = f.shape(t);
        let r = w[0].hypot(w[1]);
        if r <= bound {
            continue;
        }
        j -= mu * (r - bound).powi(2) * dt;
        let u = [w[0] / r, w[1] / r];
        let c = 2.0 * mu * (r - bound) * dt;
        g[0] -= c * u[0];
        g[1] -= c * u[1];
        let (sn, cs) = t.sin_cos();
        let radial = c * (u[0] * d * sn + u[1] * cs);
        g[2] -= radial;
        for k in 1..(p.len() - 3) / 2 + 1 {
            let (sk, ck) = (k as f64 * t).sin_cos();
            g[1 + 2 * k] -= radial * ck;
            g[2 + 2 * k] -= radial * sk;
        }
    }
    Some((j, g))
}

/// A start gait: centre, radius, direction (`reverse` for counter-clockwise).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Start {
    /// Centre c.
    pub center: [f64; 2],
    /// Radius r₀.
    pub radius: f64,
    /// Counter-clockwise instead of the serpenoid clockwise direction.
    pub reverse: bool,
}

/// Penalised BFGS ascent of order `order` from a circle; returns the optimum as a
/// Cartesian series, its value and the iterations used.
pub fn ascend(
    height: &HeightFunction,
    objective: Objective,
    order: usize,
    start: Start,
    bound: f64,
    iterations: usize,
) -> Result<(Fourier, f64, usize)> {
    let row = objective.row();
    let d = if start.reverse { -1.0 } else { 1.0 };
    let mut p = vec![0.0; 3 + 2 * (order.max(1) - 1)];
    p[..3].copy_from_slice(&[start.center[0], start.center[1], start.radius]);
    project(&mut p, d, bound);
    let scale = height.components[row]
        .values()
        .iter()
        .fold(0.0, |m: f64, v| m.max(v.abs()));
    let mut used = 0;
    for stage in 0..PENALTY_STAGES {
        let mu = FIRST_PENALTY * scale.max(1e-12) * PENALTY_GROWTH.powi(stage);
        let eval = |q: &[f64]| penalised(height, row, q, d, bound, mu);
        let (q, it) = bfgs(&eval, p.clone(), iterations / PENALTY_STAGES as usize + 1);
        (p, used) = (q, used + it);
    }
    project(&mut p, d, bound);
    let (j, _) = value_and_gradient(height, row, &p, d)
        .ok_or_else(|| Error::OutOfGrid("the optimised gait leaves the grid".into()))?;
    Ok((to_fourier(&p, d)?, j, used))
}
