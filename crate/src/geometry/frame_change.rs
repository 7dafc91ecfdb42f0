//! Results of the base (posture) frame re-expressed in a body frame offset from it by β(α),
//! such as the minimum-perturbation frame (SI "Minimum perturbation coordinates" of Rieser,
//! Chong et al. 2024; Hatton & Choset 2015).
//!
//! The new frame's world pose is g' = g · β(α). Placed so that it starts at the identity, a
//! cycle α(t) from α₀ = α(0) = α(T) reads g'(t) = β(α₀)⁻¹ · g(t) · β(α(t)), so its net pose is
//! g'(T) = β(α₀)⁻¹ · Δ · β(α₀) ([`conjugate`]); world points are placed by β(α₀)⁻¹. The body
//! itself moves no differently: only the frame that describes it changes.
//!
//! Units: poses (x, y, θ) in BL, BL, rad. Layouts: `poses` row-major `[step][x, y, θ]`
//! ((steps + 1) × 3, step n at t_n = n T / steps), `positions` row-major `[step][node][x, y]`.

use crate::error::{Error, Result};
use crate::se2::{compose, conjugate, inverse};
use crate::shape::gait::Gait;

/// The net pose per cycle `net` of the base frame in the frame offset by `beta`, for a cycle
/// of `gait` (which starts at shape `gait.shape(0)`).
pub fn net_in_frame(
    beta: &dyn Fn([f64; 2]) -> [f64; 3],
    gait: &dyn Gait,
    net: [f64; 3],
) -> [f64; 3] {
    conjugate(beta(gait.shape(0.0)), net)
}

/// A trajectory over one cycle of `gait` in `steps` steps (base-frame `poses` starting at the
/// identity, world `positions`) re-expressed in place in the frame offset by `beta`: poses
/// g'(t_n) = β(α₀)⁻¹ · g(t_n) · β(α(t_n)), positions β(α₀)⁻¹ · p. Returns the new net pose,
/// the last pose. Refused when the slices do not hold steps + 1 frames.
pub fn trajectory_in_frame(
    beta: &dyn Fn([f64; 2]) -> [f64; 3],
    gait: &dyn Gait,
    steps: usize,
    poses: &mut [f64],
    positions: &mut [f64],
) -> Result<[f64; 3]> {
    if steps == 0
        || poses.len() != 3 * (steps + 1)
        || !positions.len().is_multiple_of(2 * (steps + 1))
    {
        return Err(Error::param(
            "animation",
            "poses and positions do not match its steps",
        ));
    }
    let h = gait.period() / steps as f64;
    let place = inverse(beta(gait.shape(0.0)));
    for (n, pose) in poses.chunks_exact_mut(3).enumerate() {
        let g = compose(
            place,
            compose([pose[0], pose[1], pose[2]], beta(gait.shape(n as f64 * h))),
        );
        pose.copy_from_slice(&g);
    }
    for p in positions.chunks_exact_mut(2) {
        let w = compose(place, [p[0], p[1], 0.0]);
        p.copy_from_slice(&w[..2]);
    }
    Ok([poses[3 * steps], poses[3 * steps + 1], poses[3 * steps + 2]])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::se2::exp;
    use crate::shape::gait::Circle;
    use approx::assert_relative_eq;

    const STEPS: usize = 16;
    /// A base-frame net pose with translation and rotation.
    const NET: [f64; 3] = [0.31, -0.12, 0.4];

    /// An offset that varies over shape space (nothing special about it: any smooth β works).
    fn beta(a: [f64; 2]) -> [f64; 3] {
        [
            0.1 * a[0] - 0.05 * a[1],
            0.02 * a[0] * a[1],
            0.3 * a[1] - 0.1,
        ]
    }

    /// A base-frame trajectory: poses exp(t ξ) along a constant twist (a circular arc), and
    /// two points of a body at each step.
    fn trajectory() -> (Vec<f64>, Vec<f64>) {
        let xi = [0.2, 0.05, 0.6];
        let mut poses = Vec::new();
        let mut positions = Vec::new();
        for n in 0..=STEPS {
            let g = exp(xi.map(|v| v * n as f64 / STEPS as f64));
            poses.extend(g);
            for p in [[0.5, 0.0], [-0.5, 0.1]] {
                let w = compose(g, [p[0], p[1], 0.0]);
                positions.extend([w[0], w[1]]);
            }
        }
        (poses, positions)
    }

    fn close(a: &[f64], b: &[f64]) {
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(b) {
            assert_relative_eq!(*x, *y, epsilon = 1e-14);
        }
    }

    /// Ad_g ξ = (R(θ) v + ω (y, −x), ω) for g = (x, y, θ): the matrix g ξ g⁻¹ in se(2).
    fn adjoint(g: [f64; 3], xi: [f64; 3]) -> [f64; 3] {
        let (s, c) = g[2].sin_cos();
        [
            c * xi[0] - s * xi[1] + xi[2] * g[1],
            s * xi[0] + c * xi[1] - xi[2] * g[0],
            xi[2],
        ]
    }

    #[test]
    fn the_identity_offset_changes_nothing() {
        let gait = Circle::new(3.0, 1.0).unwrap();
        let id = |_: [f64; 2]| [0.0; 3];
        assert_eq!(net_in_frame(&id, &gait, NET), NET);
        let (base_poses, base_positions) = trajectory();
        let (mut poses, mut positions) = (base_poses.clone(), base_positions.clone());
        let net = trajectory_in_frame(&id, &gait, STEPS, &mut poses, &mut positions).unwrap();
        assert_eq!(poses, base_poses);
        assert_eq!(positions, base_positions);
        assert_eq!(
            net,
            [poses[3 * STEPS], poses[3 * STEPS + 1], poses[3 * STEPS + 2]]
        );
    }

    #[test]
    fn there_and_back_is_the_identity() {
        let gait = Circle::new(3.0, 1.0).unwrap();
        let back = |a: [f64; 2]| inverse(beta(a));
        let net = net_in_frame(&beta, &gait, NET);
        close(&net_in_frame(&back, &gait, net), &NET);
        let (base_poses, base_positions) = trajectory();
        let (mut poses, mut positions) = (base_poses.clone(), base_positions.clone());
        trajectory_in_frame(&beta, &gait, STEPS, &mut poses, &mut positions).unwrap();
        trajectory_in_frame(&back, &gait, STEPS, &mut poses, &mut positions).unwrap();
        close(&poses, &base_poses);
        close(&positions, &base_positions);
    }

    #[test]
    fn the_new_frame_starts_at_the_identity_and_ends_at_the_conjugated_net_pose() {
        let gait = Circle::new(3.0, 1.0).unwrap();
        let (mut poses, mut positions) = trajectory();
        let base_net = [poses[3 * STEPS], poses[3 * STEPS + 1], poses[3 * STEPS + 2]];
        let net = trajectory_in_frame(&beta, &gait, STEPS, &mut poses, &mut positions).unwrap();
        close(&poses[..3], &[0.0; 3]);
        // The circle closes (α(T) = α₀), so the last pose is β(α₀)⁻¹ Δ β(α₀).
        close(&net, &net_in_frame(&beta, &gait, base_net));
        // Rigid: the distance between the two body points is the same in either frame.
        let (_, base) = trajectory();
        let d = |p: &[f64]| (p[0] - p[2]).hypot(p[1] - p[3]);
        for (a, b) in positions.chunks(4).zip(base.chunks(4)) {
            assert_relative_eq!(d(a), d(b), epsilon = 1e-14);
        }
    }

    #[test]
    fn a_motion_maps_by_the_adjoint_of_the_inverse_offset() {
        let gait = Circle::new(2.0, 0.0).unwrap();
        let offset: [f64; 3] = [0.4, -0.7, 1.1];
        let constant = |_: [f64; 2]| offset;
        // A pure translation: only the rotation of the offset acts, R(−β_θ) v.
        let (s, c) = offset[2].sin_cos();
        close(
            &net_in_frame(&constant, &gait, [0.3, 0.0, 0.0]),
            &[c * 0.3, -s * 0.3, 0.0],
        );
        // Any motion exp(ξ): β⁻¹ exp(ξ) β = exp(Ad_{β⁻¹} ξ).
        let xi = [0.25, -0.1, 0.8];
        close(
            &net_in_frame(&constant, &gait, exp(xi)),
            &exp(adjoint(inverse(offset), xi)),
        );
    }

    #[test]
    fn slices_that_do_not_match_the_steps_are_refused() {
        let gait = Circle::new(2.0, 0.0).unwrap();
        let (mut poses, mut positions) = trajectory();
        assert!(trajectory_in_frame(&beta, &gait, STEPS + 1, &mut poses, &mut positions).is_err());
        assert!(trajectory_in_frame(&beta, &gait, 0, &mut poses, &mut positions).is_err());
        assert!(trajectory_in_frame(&beta, &gait, STEPS, &mut poses, &mut positions[1..]).is_err());
    }
}
