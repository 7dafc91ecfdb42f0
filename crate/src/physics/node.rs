//! The local connection A(α): body velocity per unit shape velocity, ξ = A(α) α̇.
//!
//! Main text Eq. "ξ = A(α) α̇" (Rieser, Chong et al. 2024; Hatton & Choset 2013). A is 3 × 2:
//! rows x, y, θ (BL and rad per unit of w), columns w1, w2. For linear force laws the columns
//! are exactly ξ(α, e₁) and ξ(α, e₂). For nonlinear (rate-independent) laws, as in the SI, A is
//! the least-squares fit of ξ against α̇ over K unit directions α̇_k = (cos φ_k, sin φ_k),
//! φ_k = 2πk/K; because Σ α̇_k α̇_kᵀ = (K/2) I, the fit is A = (2/K) Σ ξ_k α̇_kᵀ. The relative
//! residual √(Σ|ξ_k − Aα̇_k|² / Σ|ξ_k|²) tests the paper's linearity ansatz (Figs. S1–S4).
//!
//! Here A at one node ([`local_connection`]); [`crate::physics::connection`] samples it on a grid.

use crate::error::Result;
use crate::physics::model::Swimmer;
use crate::physics::solve::{solve, SolverStats};
use serde::Serialize;
use std::f64::consts::TAU;

/// A at one shape, with the regression residual (0 for linear laws).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LocalConnection {
    /// Rows x, y, θ; columns w1, w2.
    #[serde(rename = "A")]
    pub a: [[f64; 2]; 3],
    /// Relative residual of the linear fit.
    pub residual: f64,
}

/// The shape-velocity directions A is fitted on: e₁, e₂ for linear laws, else the K unit
/// vectors (cos φ_k, sin φ_k).
pub(crate) fn directions(swimmer: &Swimmer) -> Vec<[f64; 2]> {
    if swimmer.law().is_linear() {
        return vec![[1.0, 0.0], [0.0, 1.0]];
    }
    let k = swimmer.directions();
    (0..k)
        .map(|d| {
            let phi = TAU * d as f64 / k as f64;
            [phi.cos(), phi.sin()]
        })
        .collect()
}

/// ξ for every direction at one shape, and whether every solve converged.
pub(crate) struct NodeSolve {
    pub(crate) xis: Vec<[f64; 3]>,
    pub(crate) converged: bool,
}

/// Solves every direction at `alpha`, Newton started from each of `starts` in turn (guesses for
/// every direction from neighbouring shapes, best first) before the viscous start. For an odd
/// law with an even K, direction k + K/2 is −(direction k), so ξ_{k+K/2} = −ξ_k exactly and
/// only the first half is solved.
pub(crate) fn solve_node(
    swimmer: &Swimmer,
    alpha: [f64; 2],
    dirs: &[[f64; 2]],
    starts: &[Vec<[f64; 3]>],
    stats: &mut SolverStats,
) -> Result<NodeSolve> {
    let posture = swimmer.posture(alpha)?;
    let ctx = swimmer.contact(alpha, &posture)?;
    let law = swimmer.law();
    let k = dirs.len();
    let solved = if law.is_odd() && !law.is_linear() && k.is_multiple_of(2) {
        k / 2
    } else {
        k
    };
    let mut xis = Vec::with_capacity(k);
    let mut converged = true;
    for (d, &dir) in dirs.iter().enumerate().take(solved) {
        let guesses: Vec<[f64; 3]> = starts.iter().filter_map(|s| s.get(d).copied()).collect();
        let s = solve(law, &posture, &ctx, dir, &guesses, stats)?;
        converged &= s.converged;
        xis.push(s.xi);
    }
    for d in solved..k {
        let xi = xis[d - solved];
        xis.push([-xi[0], -xi[1], -xi[2]]);
    }
    Ok(NodeSolve { xis, converged })
}

/// The least-squares A = (2/K) Σ ξ_k α̇_kᵀ and its relative residual (exact columns for the
/// two unit directions of a linear law).
pub(crate) fn fit(linear: bool, dirs: &[[f64; 2]], xis: &[[f64; 3]]) -> LocalConnection {
    if linear {
        let a = [0, 1, 2].map(|r| [xis[0][r], xis[1][r]]);
        return LocalConnection { a, residual: 0.0 };
    }
    let k = dirs.len() as f64;
    let mut a = [[0.0; 2]; 3];
    for (dir, xi) in dirs.iter().zip(xis) {
        for r in 0..3 {
            for c in 0..2 {
                a[r][c] += 2.0 / k * xi[r] * dir[c];
            }
        }
    }
    let (mut err, mut norm) = (0.0, 0.0);
    for (dir, xi) in dirs.iter().zip(xis) {
        for r in 0..3 {
            let fit = a[r][0] * dir[0] + a[r][1] * dir[1];
            err += (xi[r] - fit).powi(2);
            norm += xi[r].powi(2);
        }
    }
    let residual = if norm > 0.0 { (err / norm).sqrt() } else { 0.0 };
    LocalConnection { a, residual }
}

/// Computes A(α). Where a solve failed (counted in `stats`), A and the residual are NaN: a
/// viscous fallback is never passed off as the law's connection.
pub fn local_connection(
    swimmer: &Swimmer,
    alpha: [f64; 2],
    stats: &mut SolverStats,
) -> Result<LocalConnection> {
    let dirs = directions(swimmer);
    let node = solve_node(swimmer, alpha, &dirs, &[], stats)?;
    if !node.converged {
        return Ok(LocalConnection {
            a: [[f64::NAN; 2]; 3],
            residual: f64::NAN,
        });
    }
    Ok(fit(swimmer.law().is_linear(), &dirs, &node.xis))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::body::Frame;
    use crate::physics::mirror::{is_mirror_symmetric, sampled_rows};
    use crate::physics::params::ModelParams;
    use crate::physics::substrate::Substrate;

    #[test]
    fn straight_body_connection_has_no_net_drive() {
        // At α = 0 the body is straight; bending it along either mode produces only lateral
        // and rotational recoil, never forward thrust (the x row vanishes by symmetry).
        let s = ModelParams {
            drag_ratio: Some(2.0),
            ..Default::default()
        }
        .build()
        .unwrap();
        let mut st = SolverStats::default();
        let lc = local_connection(&s, [0.0, 0.0], &mut st).unwrap();
        assert!(
            lc.a[0][0].abs() < 1e-12 && lc.a[0][1].abs() < 1e-12,
            "{:?}",
            lc.a
        );
        assert_eq!(st.solves, 2);
    }

    #[test]
    fn connection_is_linear_in_shape_velocity_for_viscous_drag() {
        let s = ModelParams {
            drag_ratio: Some(1.5),
            ..Default::default()
        }
        .build()
        .unwrap();
        let mut st = SolverStats::default();
        let alpha = [3.0, -4.0];
        let lc = local_connection(&s, alpha, &mut st).unwrap();
        let xi = s.body_velocity(alpha, [0.6, -0.8], &mut st).unwrap();
        for (row, v) in lc.a.iter().zip(xi) {
            assert!((row[0] * 0.6 - row[1] * 0.8 - v).abs() < 1e-12);
        }
    }

    /// The identity itself, solved at both shapes from the viscous start (no grid, no
    /// continuation): for a linear and a nonlinear law, in both frames.
    #[test]
    fn the_connection_at_minus_alpha_is_the_mirror_image() {
        for (substrate, frame) in [
            (Substrate::Viscous, Frame::Head),
            (Substrate::GranularSurface, Frame::Mean),
            (Substrate::Coulomb, Frame::Head),
        ] {
            let params = ModelParams {
                substrate: Some(substrate),
                frame: Some(frame),
                ..Default::default()
            };
            let swimmer = params.build().unwrap();
            assert!(is_mirror_symmetric(&swimmer), "{substrate:?}");
            let mut st = SolverStats::default();
            let a = local_connection(&swimmer, [2.5, -4.0], &mut st).unwrap().a;
            let b = local_connection(&swimmer, [-2.5, 4.0], &mut st).unwrap().a;
            let scale = a.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
            for (r, sign) in [(0, -1.0), (1, 1.0), (2, 1.0)] {
                for c in 0..2 {
                    // Both solves converge to a force residual of 1e-10 of ∫|f| ds; the
                    // images agree to rounding, far inside 1e-9 of the largest entry.
                    assert!(
                        (b[r][c] - sign * a[r][c]).abs() <= 1e-9 * scale,
                        "{substrate:?} {frame:?}: {a:?} vs {b:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn sidewinding_contact_has_a_handedness() {
        let swimmer = ModelParams {
            substrate: Some(Substrate::Sidewinding),
            ..Default::default()
        }
        .build()
        .unwrap();
        assert!(!is_mirror_symmetric(&swimmer));
        assert_eq!(sampled_rows(&swimmer, 21), 0..21);
        let mut st = SolverStats::default();
        let a = local_connection(&swimmer, [2.5, -4.0], &mut st).unwrap().a;
        let b = local_connection(&swimmer, [-2.5, 4.0], &mut st).unwrap().a;
        assert!(
            (b[1][0] - a[1][0]).abs() > 1e-3 * a[1][0].abs(),
            "the lifted body is not the mirror image: {a:?} {b:?}"
        );
    }
}
