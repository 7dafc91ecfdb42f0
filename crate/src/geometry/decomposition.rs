//! Error decomposition of the geometric prediction for one gait: where the gap to direct RFT
//! comes from.
//!
//! Five estimates of the net displacement per cycle, side by side (BL and rad per cycle, in the
//! model's frame, `mpc` included):
//! - `linear_curl`: Δ ≈ ∬_γ dA (main text Eq. "Δ ≈ ∬ ∇×A dα", the classic prediction);
//! - `linear_total`: the same with DA = dA + [A₁, A₂] (Hatton & Choset 2015);
//! - `exp_map`: e^{Δ_curl}, the SI's e^{ξ̄T} ([`crate::geometry::height::exp_corrected`]);
//! - `body_velocity_integral`: ∮ ξ(α, α̇) dt with the *true* nonlinear body velocity of the
//!   force balance along the gait, integrated component-wise in the body frame (no group
//!   composition): the linear approximation of main text Eq. "Δ ≈ ∫ A α̇ dt" without the
//!   linearity ansatz ξ = A α̇;
//! - `rft`: direct RFT, ġ = g ξ over one cycle ([`crate::physics::simulate`]).
//!
//! So `linear_curl − body_velocity_integral` is the linearity-ansatz error (zero for linear laws
//! up to the O(h²) grid error) and `body_velocity_integral − rft` the non-commutativity error
//! (the parallel-parking effect). The ansatz error is reported with the mean regression residual
//! √(Σ|ξ_k − Aα̇_k|²/Σ|ξ_k|²) of the connection along the gait (Figs. S1–S4).
//!
//! In mpc the true body velocity is moved to the new frame exactly as the connection is
//! ([`crate::geometry::minimum_perturbation`]): ξ' = Ad_{β⁻¹} ξ + β⁻¹β̇ with β̇ = ∇β · α̇ from
//! the same central differences, so for a linear law ξ' = A'α̇ node for node.
//! The integral is the periodic trapezoid rule over `steps` phases (spectrally accurate for
//! smooth gaits; one body-velocity solve per phase).

use crate::error::Result;
use crate::geometry::gait::{phases, Gait};
use crate::geometry::height::exp_corrected;
use crate::geometry::predict::Displacement;
use crate::geometry::sampled::SampledModel;
use crate::physics::solve::SolverStats;
use serde::Serialize;

/// The five estimates of one gait's net displacement per cycle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Decomposition {
    /// ∬ dA.
    pub linear_curl: Displacement,
    /// ∬ DA.
    pub linear_total: Displacement,
    /// e^{∬ dA}.
    pub exp_map: Displacement,
    /// ∮ ξ(α, α̇) dt with the nonlinear ξ.
    pub body_velocity_integral: Displacement,
    /// Direct RFT.
    pub rft: Displacement,
}

/// The two error sources in BL per cycle and which one dominates.
///
/// `ansatz` and `noncommutativity` are differences of `bl`; the `_vector` norms
/// |(dx, dy) − (dx', dy')| also count errors in direction, which `bl` hides (for sidewinding
/// the body-velocity integral and RFT can agree in `bl` but not in heading). `dominant` is
/// decided on the vector norms.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ErrorBudget {
    /// bl(linear_curl) − bl(body_velocity_integral): the linearity ansatz.
    pub ansatz: f64,
    /// bl(body_velocity_integral) − bl(rft): non-commutativity.
    pub noncommutativity: f64,
    /// |linear_curl − body_velocity_integral| in the plane (BL).
    pub ansatz_vector: f64,
    /// |body_velocity_integral − rft| in the plane (BL).
    pub noncommutativity_vector: f64,
    /// Mean regression residual of the connection along the gait (0 for linear laws).
    pub ansatz_residual: f64,
    /// `ansatz` or `noncommutativity`, whichever is larger in magnitude.
    pub dominant: &'static str,
    /// One sentence for the page and the reproduction report.
    pub summary: String,
}

impl Decomposition {
    /// The error budget; `ansatz_residual` comes from [`mean_residual`].
    pub fn budget(&self, ansatz_residual: f64) -> ErrorBudget {
        let ansatz = self.linear_curl.bl - self.body_velocity_integral.bl;
        let noncommutativity = self.body_velocity_integral.bl - self.rft.bl;
        let apart = |a: &Displacement, b: &Displacement| (a.dx - b.dx).hypot(a.dy - b.dy);
        let ansatz_vector = apart(&self.linear_curl, &self.body_velocity_integral);
        let noncommutativity_vector = apart(&self.body_velocity_integral, &self.rft);
        let dominant = if ansatz_vector >= noncommutativity_vector { "ansatz" } else { "noncommutativity" };
        let pct = |d: f64| if self.rft.bl > 0.0 { 100.0 * d / self.rft.bl } else { 0.0 };
        let summary = format!(
            "the linearity ansatz moves the prediction by {ansatz:+.3} BL in length ({:+.1}% of RFT; {ansatz_vector:.3} BL as a vector; mean residual {:.1}%), non-commutativity by {noncommutativity:+.3} BL ({:+.1}%; {noncommutativity_vector:.3} BL as a vector): {} dominates",
            pct(ansatz),
            100.0 * ansatz_residual,
            pct(noncommutativity),
            if dominant == "ansatz" { "the ansatz" } else { "non-commutativity" },
        );
        ErrorBudget { ansatz, noncommutativity, ansatz_vector, noncommutativity_vector, ansatz_residual, dominant, summary }
    }
}

/// The five estimates for `gait` on a sampled model (`steps` RK steps and quadrature phases).
pub fn decompose(model: &SampledModel, gait: &dyn Gait, steps: usize, stats: &mut SolverStats) -> Result<Decomposition> {
    let curl = model.height(false).integrate(gait)?;
    let total = model.height(true).integrate(gait)?;
    let bvi = body_velocity_integral(model, gait, steps, stats)?;
    let rft = model.rft(gait, steps, stats)?;
    Ok(Decomposition {
        linear_curl: curl.into(),
        linear_total: total.into(),
        exp_map: exp_corrected(curl).into(),
        body_velocity_integral: bvi.into(),
        rft: rft.into(),
    })
}

/// ∮ ξ(α(t), α̇(t)) dt in the model's frame, by the periodic trapezoid rule over `steps` phases.
pub fn body_velocity_integral(model: &SampledModel, gait: &dyn Gait, steps: usize, stats: &mut SolverStats) -> Result<[f64; 3]> {
    crate::physics::simulate::require_steps(steps)?;
    let h = gait.period() / steps as f64;
    let grads = model.mpc.as_ref().map(|m| m.beta.each_ref().map(|b| [b.derivative(0), b.derivative(1)]));
    let mut sum = [0.0; 3];
    for t in phases(gait, steps) {
        let (alpha, alpha_dot) = (gait.shape(t), gait.shape_velocity(t));
        let xi = model.swimmer.body_velocity(alpha, alpha_dot, stats)?;
        let xi = match (&model.mpc, &grads) {
            (Some(m), Some(g)) => {
                let beta = m.beta_at(alpha);
                let rate = g.each_ref().map(|d| d[0].at(alpha) * alpha_dot[0] + d[1].at(alpha) * alpha_dot[1]);
                to_offset_frame(xi, beta, rate)
            }
            _ => xi,
        };
        for (s, x) in sum.iter_mut().zip(xi) {
            *s += h * x;
        }
    }
    Ok(sum)
}

/// ξ' = Ad_{β⁻¹} ξ + β⁻¹β̇ for a frame offset by β moving at β̇ (the gauge change of
/// [`crate::geometry::minimum_perturbation::gauge_transform`], applied to one velocity).
fn to_offset_frame(xi: [f64; 3], beta: [f64; 3], rate: [f64; 3]) -> [f64; 3] {
    let ux = xi[0] - beta[1] * xi[2] + rate[0];
    let uy = xi[1] + beta[0] * xi[2] + rate[1];
    let (s, c) = beta[2].sin_cos();
    [c * ux + s * uy, -s * ux + c * uy, xi[2] + rate[2]]
}

/// Mean of the connection's regression residual over `samples` phases of the gait.
pub fn mean_residual(model: &SampledModel, gait: &dyn Gait, samples: usize) -> f64 {
    let samples = samples.max(1);
    let field = &model.base.residual;
    phases(gait, samples).iter().map(|&t| field.at(gait.shape(t))).sum::<f64>() / samples as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identity_offset_leaves_the_velocity_unchanged() {
        assert_eq!(to_offset_frame([1.0, 2.0, 3.0], [0.0; 3], [0.0; 3]), [1.0, 2.0, 3.0]);
    }

    #[test]
    fn a_quarter_turned_frame_sees_forward_motion_as_rightward() {
        let v = to_offset_frame([1.0, 0.0, 0.0], [0.0, 0.0, std::f64::consts::FRAC_PI_2], [0.0; 3]);
        assert!((v[0]).abs() < 1e-15 && (v[1] + 1.0).abs() < 1e-15 && v[2] == 0.0, "{v:?}");
    }
}
