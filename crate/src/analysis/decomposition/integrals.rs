//! The integrals of the error decomposition along a gait: ∮ ξ(α(t), α̇(t)) dt with the true
//! nonlinear body velocity of the force balance (one solve per phase) or with the directional
//! field's ξ (interpolated, no solves), by the periodic trapezoid rule over `steps` phases
//! (spectrally accurate for smooth gaits), each ξ moved to the model's frame (mpc:
//! ξ' = Ad_{β⁻¹} ξ + β⁻¹β̇, β̇ = ∇β · α̇); and the connection's mean regression residual along
//! the gait. Units: BL and rad per cycle; every velocity and integral is `[x, y, θ]` in the
//! body frame.

use crate::analysis::sampled::SampledModel;
use crate::error::Result;
use crate::physics::directional::DirectionalField;
use crate::physics::solve::SolverStats;
use crate::shape::gait::{phases, Gait};

/// ∮ ξ(α(t), α̇(t)) dt in the model's frame, by the periodic trapezoid rule over `steps` phases.
pub fn body_velocity_integral(
    model: &SampledModel,
    gait: &dyn Gait,
    steps: usize,
    stats: &mut SolverStats,
) -> Result<[f64; 3]> {
    crate::physics::simulate::require_steps(steps)?;
    let xi = frame_velocities(model, gait, steps, &mut |a, v| {
        model.swimmer.body_velocity(a, v, stats)
    })?;
    Ok(sum(&xi, gait.period() / steps as f64))
}

/// ∮ ξ dt with ξ from the directional field (no solves), in the model's frame; refused where the
/// gait reads a node where the field's solves failed.
pub fn directional_integral(
    model: &SampledModel,
    field: &DirectionalField,
    gait: &dyn Gait,
    steps: usize,
) -> Result<[f64; 3]> {
    crate::physics::simulate::require_steps(steps)?;
    Ok(sum(
        &directional_velocities(model, field, gait, steps)?,
        gait.period() / steps as f64,
    ))
}

pub(super) fn directional_velocities(
    model: &SampledModel,
    field: &DirectionalField,
    gait: &dyn Gait,
    steps: usize,
) -> Result<Vec<[f64; 3]>> {
    let mut check = |a: [f64; 2], v: [f64; 2]| {
        if !field.grid().contains(a) {
            return Err(crate::Error::OutOfGrid(format!("point ({:.4}, {:.4}) of the gait is outside the directional field's grid; enlarge `range`", a[0], a[1])));
        }
        let xi = field.at(a, v);
        match xi.iter().all(|x| x.is_finite()) {
            true => Ok(xi),
            false => Err(crate::Error::param(
                "gait",
                format!("the gait reads grid nodes near ({:.2}, {:.2}) where the directional field's force balance failed", a[0], a[1]),
            )),
        }
    };
    frame_velocities(model, gait, steps, &mut check)
}

pub(super) fn sum(xi: &[[f64; 3]], h: f64) -> [f64; 3] {
    let mut s = [0.0; 3];
    for x in xi {
        for r in 0..3 {
            s[r] += h * x[r];
        }
    }
    s
}

/// ξ(α(t), α̇(t)) at `steps` equally spaced phases, from `xi_of` in the posture frame, moved to
/// the model's frame.
pub(super) fn frame_velocities(
    model: &SampledModel,
    gait: &dyn Gait,
    steps: usize,
    xi_of: &mut dyn FnMut([f64; 2], [f64; 2]) -> Result<[f64; 3]>,
) -> Result<Vec<[f64; 3]>> {
    let grads = model.mpc.as_ref().map(|m| {
        m.beta
            .each_ref()
            .map(|b| [b.derivative(0), b.derivative(1)])
    });
    phases(gait, steps)
        .into_iter()
        .map(|t| {
            let (alpha, alpha_dot) = (gait.shape(t), gait.shape_velocity(t));
            let xi = xi_of(alpha, alpha_dot)?;
            Ok(match (&model.mpc, &grads) {
                (Some(m), Some(g)) => {
                    let beta = m.beta_at(alpha);
                    let rate = g
                        .each_ref()
                        .map(|d| d[0].at(alpha) * alpha_dot[0] + d[1].at(alpha) * alpha_dot[1]);
                    to_offset_frame(xi, beta, rate)
                }
                _ => xi,
            })
        })
        .collect()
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
    phases(gait, samples)
        .iter()
        .map(|&t| field.at(gait.shape(t)))
        .sum::<f64>()
        / samples as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identity_offset_leaves_the_velocity_unchanged() {
        assert_eq!(
            to_offset_frame([1.0, 2.0, 3.0], [0.0; 3], [0.0; 3]),
            [1.0, 2.0, 3.0]
        );
    }

    #[test]
    fn a_quarter_turned_frame_sees_forward_motion_as_rightward() {
        let v = to_offset_frame(
            [1.0, 0.0, 0.0],
            [0.0, 0.0, std::f64::consts::FRAC_PI_2],
            [0.0; 3],
        );
        assert!(
            (v[0]).abs() < 1e-15 && (v[1] + 1.0).abs() < 1e-15 && v[2] == 0.0,
            "{v:?}"
        );
    }
}
