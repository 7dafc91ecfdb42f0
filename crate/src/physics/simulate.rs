//! Direct RFT time integration: ġ = g ξ(α(t), α̇(t)) over one gait cycle.
//!
//! Main text Eq. "ġ = R(θ) ξ" (Rieser, Chong et al. 2024). g ∈ SE(2) is the world pose
//! (x, y, θ) of the body frame; ξ is the body velocity from the full (nonlinear) force balance,
//! not the regressed connection. ξ depends on t only (through the shape), so the Lie-group
//! Runge–Kutta–Munthe-Kaas method of order 4 (Munthe-Kaas 1999; Iserles et al. 2000) applies:
//! stages u₂ = h k₁/2, u₃ = h k₂/2, u₄ = h k₃ with k_i = dexp⁻¹_{−u_i}(ξ(t + c_i h)) truncated
//! as ξ + ½[u, ξ] + (1/12)[u, [u, ξ]] (right action), and g ← g · exp(h (k₁ + 2k₂ + 2k₃ + k₄)/6). The SE(2)
//! exponential is exact (SI Eq. for e^ξ, Bass et al. 2022). [`DEFAULT_STEPS`] steps per cycle
//! converge to ~1e-9 relative for the viscous serpenoid gaits (tested).
//! Poses are (x, y, θ) in BL and rad, starting from the identity.

use crate::error::{require_range, Error, Result};
use crate::physics::model::Swimmer;
use crate::physics::solve::SolverStats;
use crate::se2::{bracket, compose, exp};
use crate::shape::gait::Gait;

/// Steps per cycle by default.
pub const DEFAULT_STEPS: usize = 200;
/// Accepted RK steps per cycle.
pub const STEPS: (usize, usize) = (4, 100_000);

/// `steps` if it is in [`STEPS`] (checked by every integration over a cycle).
pub fn require_steps(steps: usize) -> Result<usize> {
    require_range("steps", steps, STEPS.0, STEPS.1)
}

fn axpy(a: f64, x: [f64; 3], y: [f64; 3]) -> [f64; 3] {
    [y[0] + a * x[0], y[1] + a * x[1], y[2] + a * x[2]]
}

/// dexp⁻¹_{−u}(k) to the order RKMK4 needs. With g = g₀ exp(Ω) and ġ = g ξ (the body
/// velocity acts on the right), Ω̇ = dexp⁻¹_{−Ω}(ξ) = ξ + ½[Ω, ξ] + (1/12)[Ω, [Ω, ξ]] + …
fn dexpinv(u: [f64; 3], k: [f64; 3]) -> [f64; 3] {
    let uk = bracket(u, k);
    let uuk = bracket(u, uk);
    axpy(1.0 / 12.0, uuk, axpy(0.5, uk, k))
}

/// World trajectory of the body frame over one cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Pose after every step, starting with the identity (steps + 1 entries).
    pub poses: Vec<[f64; 3]>,
    /// Net displacement (x, y, θ) after one cycle, in the initial body frame.
    pub net: [f64; 3],
}

/// Integrates one cycle of `gait` with `steps` RKMK4 steps.
pub fn simulate(
    swimmer: &Swimmer,
    gait: &dyn Gait,
    steps: usize,
    stats: &mut SolverStats,
) -> Result<Trajectory> {
    require_steps(steps)?;
    let h = gait.period() / steps as f64;
    let mut xi_at = |t: f64| swimmer.body_velocity(gait.shape(t), gait.shape_velocity(t), stats);
    let mut g = [0.0; 3];
    let mut poses = Vec::with_capacity(steps + 1);
    poses.push(g);
    let mut start = xi_at(0.0)?;
    for n in 0..steps {
        let t = n as f64 * h;
        let k1 = start;
        let mid = xi_at(t + h / 2.0)?;
        let end = xi_at(t + h)?;
        let k2 = dexpinv([k1[0] * h / 2.0, k1[1] * h / 2.0, k1[2] * h / 2.0], mid);
        let k3 = dexpinv([k2[0] * h / 2.0, k2[1] * h / 2.0, k2[2] * h / 2.0], mid);
        let k4 = dexpinv([k3[0] * h, k3[1] * h, k3[2] * h], end);
        let v = [0, 1, 2].map(|i| h * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0);
        g = compose(g, exp(v));
        if !g.iter().all(|c| c.is_finite()) {
            // Huge shapes (amplitude 10³⁰⁰) give finite ξ whose cycle overflows: a NaN pose
            // must not pass as a displacement.
            return Err(Error::param("gait", format!("direct RFT overflowed at step {} of {steps}: the gait's shapes are too large (reduce the amplitude)", n + 1)));
        }
        poses.push(g);
        start = end;
    }
    Ok(Trajectory { net: g, poses })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::ModelParams;
    use crate::shape::gait::Circle;
    use approx::assert_relative_eq;

    #[test]
    fn rk_steps_converge_at_fourth_order() {
        let s = ModelParams {
            drag_ratio: Some(2.0),
            ..Default::default()
        }
        .build()
        .unwrap();
        let gait = Circle::new(6.0, 2.0).unwrap();
        let mut st = SolverStats::default();
        let run = |n: usize, st: &mut SolverStats| simulate(&s, &gait, n, st).unwrap().net;
        let (a, b, c) = (run(25, &mut st), run(50, &mut st), run(800, &mut st));
        let e1 = ((a[0] - c[0]).powi(2) + (a[1] - c[1]).powi(2)).sqrt();
        let e2 = ((b[0] - c[0]).powi(2) + (b[1] - c[1]).powi(2)).sqrt();
        assert!(
            e1 / e2 > 10.0,
            "halving h should cut the error ~16x: {e1} {e2}"
        );
        let d = run(DEFAULT_STEPS, &mut st);
        assert_relative_eq!(d[0], c[0], max_relative = 1e-7);
        assert_relative_eq!(d[2], c[2], max_relative = 1e-7, epsilon = 1e-12);
    }
}
