//! Body-velocity solve: the quasi-static force and torque balance for ξ.
//!
//! SI "Swimmer movement and environmental forces" (Rieser, Chong et al. 2024): a node at body
//! position r moves with v = (ξ_x − ξ_θ r_y, ξ_y + ξ_θ r_x) + Σ_j (∂r/∂w_j) ẇ_j, i.e.
//! v = B(r) ξ + u with B = [[1, 0, −r_y], [0, 1, r_x]]. Inertia is negligible (coasting
//! number ≪ 1, main text), so the net force and torque vanish:
//!
//!   R(ξ) = ∫ Bᵀ f(B ξ + u, t) ds = 0   (3 equations: F_x, F_y, torque about the frame origin).
//!
//! Linear laws give ξ = −(∫ Bᵀ K B ds)⁻¹ ∫ Bᵀ K u ds exactly (K = −∂f/∂v). Nonlinear laws use
//! Newton with the analytic Jacobian ∫ Bᵀ (∂f/∂v) B ds and a backtracking line search on |R|²,
//! started from the viscous (drag ratio 1.5) solution as the paper does with fsolve. Converged
//! means |R| ≤ [`TOLERANCE`] · ∫ |f| ds (10⁻¹⁰: far below fsolve's default 10⁻⁶, and reached in
//! ~5 iterations for most solves), with ∫ |f| ds > 0: a balance with no force at all does not
//! determine ξ and is a failure. Forces are summed in the law's own unit
//! ([`ForceLaw::force_unit`], e.g. W μ for Coulomb friction), so the test is relative to the
//! forces the law can produce and a law scaled by a weight of 10⁻³⁰⁰ is solved like one at unit
//! weight (in absolute units its squared residuals would underflow to 0 and any start would
//! read as converged). When the line search finds no descent along the Newton step,
//! Levenberg–Marquardt steps are tried; if Newton still fails, it is retried by continuation in
//! the regularisation of rate-independent laws (see `solve/newton.rs`). On failure the viscous
//! solution is returned and [`SolverStats::failures`] counts it (the paper's fallback, "10
//! cases in over 1800").
//! ξ is in BL and rad per unit of shape-time (the gait parameter), in the body frame.
//!
//! **Cost.** One evaluation of R is one force-law call per node; ∂f/∂v (from the laws' dual
//! numbers) is kept per node and the 3 × 3 Jacobian is assembled in closed form
//! (`Problem::jacobian`) only at accepted iterates, never at rejected line-search trials.
//! [`solve`] starts Newton from the guesses it is given, in turn (grid continuation: a secant
//! prediction, then the neighbouring solution, see [`crate::physics::branches`]), and computes
//! the viscous start only if those attempts fail.
//!
//! **Why sidewinding rejects about half of its line-search trials** (measured: 112 522 of
//! 212 057 evaluations on the preset's 51 × 51 grid, against 3–5 % for the other laws). The
//! contact patches of sidewinding are static at the solution: those segments sit inside the
//! regularisation layer |v| ≲ ε U of their rate-independent law, where ∂f/∂v ~ 1/ε. Newton's
//! linear model of R is then valid only within ~ε U of the current ξ, while the step it
//! proposes is of the size of ξ itself, so full steps cross the layer and |R| grows (×5–30 in the
//! traces); the line search halves the step 4–8 times and accepts a small decrease, and from the
//! viscous start this repeats until the direct attempt gives up and the ε-continuation
//! (`solve/newton.rs`) takes over. It is not a kink (the laws are C¹) nor the contact weights
//! (c(s) depends on α only, not on ξ). Not fixed here: a quadratic backtracking model did not
//! cut the count (tried and measured); what does cut the work per grid point is starting near
//! the answer (continuation along the grid rows), solving half of the directions (odd laws),
//! half of the grid rows (laws without handedness, [`crate::physics::mirror`]), and giving up
//! a continuation stage early (`solve/newton.rs`).
//!
//! Rate-independent laws ([`ForceLaw::rate_independent`]) see node velocities divided by the
//! RMS shape-change speed U = √(∫ |u|² ds), so their regularisation ε is relative to U and ξ is
//! exactly proportional to α̇ > 0 (a gait's displacement per cycle does not depend on its
//! speed). At U = 0 (no shape change) they give ξ = 0 without a solve.

use crate::error::{Error, Result};
use crate::physics::body::Posture;
use crate::physics::rft::{ForceLaw, NodeContext, Viscous};
use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

mod newton;
use newton::DIRECT_ITERATIONS;

/// Relative residual below which Newton has converged.
pub const TOLERANCE: f64 = 1e-10;
/// Newton iterations before giving up (per continuation stage; the steep regularised laws can
/// need many damped steps before the quadratic phase).
pub const MAX_ITERATIONS: usize = 100;

/// How many body-velocity solves ran, how many failed, and what they cost.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct SolverStats {
    /// Force-balance solves.
    pub solves: u64,
    /// Solves that did not converge (viscous fallback for [`body_velocity`], masked on grids).
    pub failures: u64,
    /// Force-balance evaluations, accepted and rejected (the unit of work).
    pub evaluations: u64,
    /// Evaluations at rejected line-search or Levenberg–Marquardt trials.
    pub rejected: u64,
}

impl SolverStats {
    /// Adds another tally to this one.
    pub fn merge(&mut self, other: SolverStats) {
        self.solves += other.solves;
        self.failures += other.failures;
        self.evaluations += other.evaluations;
        self.rejected += other.rejected;
    }
}

/// A body-velocity solve and whether it converged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution {
    /// ξ = (ξ_x, ξ_y, ξ_θ), body frame.
    pub xi: [f64; 3],
    /// False when Newton and the continuation failed (`xi` is then the viscous fallback).
    pub converged: bool,
}

/// ∂f/∂v of every node at the last evaluation (row-major 2 × 2), kept so that the Jacobian
/// is assembled only for accepted iterates.
type Slopes = Vec<[[f64; 2]; 2]>;

/// One force balance R(ξ) = ∫ Bᵀ f(B ξ + u) ds = 0: the law, the body, its contact and the
/// shape-change velocity u of every node.
struct Problem<'a> {
    law: &'a dyn ForceLaw,
    posture: &'a Posture,
    ctx: &'a [NodeContext],
    u: Vec<[f64; 2]>,
    /// 1/U for rate-independent laws (U the RMS shape-change speed), else 1.
    inv_speed: f64,
    /// 1 / [`ForceLaw::force_unit`]: forces are summed in the law's own unit.
    inv_unit: f64,
    evaluations: std::cell::Cell<u64>,
}

impl<'a> Problem<'a> {
    fn new(
        law: &'a dyn ForceLaw,
        posture: &'a Posture,
        ctx: &'a [NodeContext],
        alpha_dot: [f64; 2],
    ) -> Self {
        let u = shape_velocity(posture, alpha_dot);
        let inv_speed = velocity_scale(law, posture, &u).map_or(1.0, |v| 1.0 / v);
        Problem {
            law,
            posture,
            ctx,
            u,
            inv_speed,
            inv_unit: 1.0 / law.force_unit(),
            evaluations: std::cell::Cell::new(0),
        }
    }

    /// The same body and motion under another law (the viscous start).
    fn with_law<'b>(&'b self, law: &'b dyn ForceLaw) -> Problem<'b> {
        let inv_speed = velocity_scale(law, self.posture, &self.u).map_or(1.0, |v| 1.0 / v);
        let inv_unit = 1.0 / law.force_unit();
        Problem {
            law,
            posture: self.posture,
            ctx: self.ctx,
            u: self.u.clone(),
            inv_speed,
            inv_unit,
            evaluations: std::cell::Cell::new(0),
        }
    }

    /// Residual R(ξ) and force scale ∫|f| ds at velocity gain `gain`, both in units of the law's
    /// [`ForceLaw::force_unit`]; ∂f/∂v of every node (already times the node weight, the
    /// velocity factor and 1/unit) goes to `slopes`.
    fn residual(&self, xi: &Vector3<f64>, gain: f64, slopes: &mut Slopes) -> (Vector3<f64>, f64) {
        self.evaluations.set(self.evaluations.get() + 1);
        let p = self.posture;
        let inv = self.inv_speed * gain;
        slopes.clear();
        let (mut r0, mut r1, mut r2, mut scale) = (0.0, 0.0, 0.0, 0.0);
        for k in 0..p.pos.len() {
            let [rx, ry] = p.pos[k];
            let v = [
                xi[0] - xi[2] * ry + self.u[k][0],
                xi[1] + xi[2] * rx + self.u[k][1],
            ];
            let sf = self
                .law
                .force([v[0] * inv, v[1] * inv], p.tangent[k], self.ctx[k]);
            let w = p.weights[k];
            let f = [sf.f[0] * self.inv_unit, sf.f[1] * self.inv_unit];
            let (fx, fy) = (w * f[0], w * f[1]);
            r0 += fx;
            r1 += fy;
            r2 += rx * fy - ry * fx;
            // In the law's unit |f| is O(1) at most, so the plain root neither overflows nor
            // underflows where the force matters.
            scale += w * (f[0] * f[0] + f[1] * f[1]).sqrt();
            let g = w * inv * self.inv_unit;
            let d = sf.dfdv;
            slopes.push([[g * d[0][0], g * d[0][1]], [g * d[1][0], g * d[1][1]]]);
        }
        (Vector3::new(r0, r1, r2), scale)
    }

    /// ∂R/∂ξ = ∫ Bᵀ (∂f/∂v) B ds in closed form, B = [[1, 0, −r_y], [0, 1, r_x]]: with
    /// K = ∂f/∂v and the torque arm q = (−r_y, r_x), the blocks are K, K q, qᵀK and qᵀK q.
    fn jacobian(&self, slopes: &Slopes) -> Matrix3<f64> {
        let mut j = [0.0; 9];
        for (k, [[a, b], [c, d]]) in slopes.iter().enumerate() {
            let [rx, ry] = self.posture.pos[k];
            let (kq0, kq1) = (-a * ry + b * rx, -c * ry + d * rx);
            j[0] += a;
            j[1] += b;
            j[2] += kq0;
            j[3] += c;
            j[4] += d;
            j[5] += kq1;
            j[6] += -ry * a + rx * c;
            j[7] += -ry * b + rx * d;
            j[8] += -ry * kq0 + rx * kq1;
        }
        Matrix3::from_row_slice(&j)
    }

    /// One Newton step from ξ = 0: exact for a linear law.
    fn linear_solve(&self) -> Result<Vector3<f64>> {
        let mut slopes = Vec::with_capacity(self.u.len());
        let (r, _) = self.residual(&Vector3::zeros(), 1.0, &mut slopes);
        self.jacobian(&slopes)
            .lu()
            .solve(&(-r))
            .filter(|x| x.iter().all(|v| v.is_finite()))
            .ok_or_else(|| Error::Internal("singular drag matrix (body has no contact?)".into()))
    }
}

/// The RMS shape-change speed U that rate-independent laws are fed velocities in units of;
/// `None` for other laws, and for U = 0.
fn velocity_scale(law: &dyn ForceLaw, p: &Posture, u: &[[f64; 2]]) -> Option<f64> {
    if !law.rate_independent() {
        return None;
    }
    let u2: f64 = u
        .iter()
        .zip(&p.weights)
        .map(|(v, w)| w * (v[0] * v[0] + v[1] * v[1]))
        .sum();
    (u2 > 0.0).then(|| u2.sqrt())
}

/// Shape-change velocity of every node, u_k = Σ_j ∂r_k/∂w_j ẇ_j.
fn shape_velocity(p: &Posture, alpha_dot: [f64; 2]) -> Vec<[f64; 2]> {
    p.dpos
        .iter()
        .map(|d| {
            [
                d[0][0] * alpha_dot[0] + d[1][0] * alpha_dot[1],
                d[0][1] * alpha_dot[0] + d[1][1] * alpha_dot[1],
            ]
        })
        .collect()
}

/// Solves the force and torque balance for the body velocity ξ = (ξ_x, ξ_y, ξ_θ); on failure
/// returns the viscous fallback (counted in [`SolverStats::failures`]).
pub fn body_velocity(
    law: &dyn ForceLaw,
    posture: &Posture,
    ctx: &[NodeContext],
    alpha_dot: [f64; 2],
    stats: &mut SolverStats,
) -> Result<[f64; 3]> {
    Ok(solve(law, posture, ctx, alpha_dot, &[], stats)?.xi)
}

/// Solves the balance starting Newton from each of `starts` in turn (neighbouring solutions,
/// best guess first) until one converges; the viscous start is computed only if all of them
/// fail. Never returns an unconverged ξ as converged.
pub fn solve(
    law: &dyn ForceLaw,
    posture: &Posture,
    ctx: &[NodeContext],
    alpha_dot: [f64; 2],
    starts: &[[f64; 3]],
    stats: &mut SolverStats,
) -> Result<Solution> {
    if ctx.len() != posture.pos.len() {
        return Err(Error::Internal(
            "contact vector does not match the body nodes".into(),
        ));
    }
    if !alpha_dot.iter().all(|a| a.is_finite()) {
        return Err(Error::param("shape velocity", "must be finite"));
    }
    let problem = Problem::new(law, posture, ctx, alpha_dot);
    stats.solves += 1;
    let mut rejected = 0;
    let solution = solve_problem(&problem, starts, &mut rejected);
    stats.evaluations += problem.evaluations.get();
    stats.rejected += rejected;
    let solution = solution?;
    if !solution.converged {
        stats.failures += 1;
    }
    Ok(solution)
}

fn solve_problem(problem: &Problem, starts: &[[f64; 3]], rejected: &mut u64) -> Result<Solution> {
    let done = |xi: Vector3<f64>| Solution {
        xi: [xi[0], xi[1], xi[2]],
        converged: true,
    };
    if problem.law.is_linear() {
        return Ok(done(problem.linear_solve()?));
    }
    if problem.law.rate_independent()
        && velocity_scale(problem.law, problem.posture, &problem.u).is_none()
    {
        return Ok(done(Vector3::zeros()));
    }
    for s in starts.iter().filter(|s| s.iter().all(|v| v.is_finite())) {
        let (xi, ok) = problem.newton(
            Vector3::from(*s),
            1.0,
            TOLERANCE,
            DIRECT_ITERATIONS,
            false,
            rejected,
        );
        if ok {
            return Ok(done(xi));
        }
    }
    let viscous = Viscous::new(crate::physics::substrate::DRAG_RATIO.default)?;
    let fallback = problem.with_law(&viscous).linear_solve()?;
    problem.evaluations.set(problem.evaluations.get() + 1);
    let (xi, ok) = problem.newton(fallback, 1.0, TOLERANCE, DIRECT_ITERATIONS, false, rejected);
    if ok {
        return Ok(done(xi));
    }
    match problem.continuation(fallback, rejected) {
        Some(xi) => Ok(done(xi)),
        None => Ok(Solution {
            xi: [fallback[0], fallback[1], fallback[2]],
            converged: false,
        }),
    }
}

/// The net force and torque left at `xi` and the force scale ∫|f| ds, both in units of the
/// law's [`ForceLaw::force_unit`] (for residual checks).
pub fn residual(
    law: &dyn ForceLaw,
    posture: &Posture,
    ctx: &[NodeContext],
    alpha_dot: [f64; 2],
    xi: [f64; 3],
) -> ([f64; 3], f64) {
    let problem = Problem::new(law, posture, ctx, alpha_dot);
    let (r, scale) = problem.residual(&Vector3::from(xi), 1.0, &mut Vec::new());
    ([r[0], r[1], r[2]], scale)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::body::{posture, Frame, ShapeBasis};

    fn full(p: &Posture) -> Vec<NodeContext> {
        vec![NodeContext::FULL; p.pos.len()]
    }

    #[test]
    fn isotropic_drag_keeps_the_centroid_fixed() {
        // With f = −v, ∫ f ds = 0 says the centroid's world velocity is zero. In the mean frame
        // the origin *is* the centroid, so ξ_x = ξ_y = 0 exactly; only ξ_θ (a zero-angular-
        // momentum reorientation, as for a falling cat) can be non-zero.
        let basis = ShapeBasis::serpenoid(1.0, 100).unwrap();
        let p = posture(&basis, [4.0, 1.0], Frame::Mean).unwrap();
        let mut stats = SolverStats::default();
        let law = Viscous::new(1.0).unwrap();
        let xi = body_velocity(&law, &p, &full(&p), [0.3, -0.7], &mut stats).unwrap();
        assert!(xi[0].abs() < 1e-13 && xi[1].abs() < 1e-13, "{xi:?}");
        assert_eq!((stats.solves, stats.failures), (1, 0));
    }

    #[test]
    fn balance_residual_vanishes_at_the_solution() {
        let basis = ShapeBasis::serpenoid(1.5, 100).unwrap();
        let p = posture(&basis, [2.0, 5.0], Frame::Head).unwrap();
        let law = Viscous::new(2.0).unwrap();
        let mut stats = SolverStats::default();
        let xi = body_velocity(&law, &p, &full(&p), [1.0, 0.0], &mut stats).unwrap();
        let (res, scale) = residual(&law, &p, &full(&p), [1.0, 0.0], xi);
        assert!(
            res.iter().all(|r| r.abs() < 1e-12 * scale),
            "{res:?} {scale}"
        );
    }
}
