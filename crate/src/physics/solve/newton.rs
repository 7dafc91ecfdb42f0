//! Newton's method for the force balance of [`super`]: the direct attempt with a backtracking
//! line search on |R|² (Levenberg–Marquardt steps when the line search stalls), and the
//! ε-continuation of rate-independent laws that takes over when the direct attempt fails
//! (why: see the parent module's note on sidewinding). Units as in [`super`].

use super::{Problem, Slopes, MAX_ITERATIONS, TOLERANCE};
use nalgebra::{Matrix3, Vector3};

/// First gain of the ε-continuation: feeding a degree-0 law velocities × g is the same as using
/// the regularisation ε / g, so the continuation starts at ε × 100, where the problem is smooth.
const FIRST_GAIN: f64 = 0.01;
/// Largest and smallest factor between the gains of two continuation stages. The step grows
/// after a converged stage and shrinks (square root) after a failed one, so the branch is
/// followed down to ε itself even where it bends (measured: fixed steps of ×1.4–3 lost it at
/// 8 of the 441 nodes of the sidewinding grid, 21 × 21 over ±12).
const MAX_STAGE_FACTOR: f64 = 3.0;
const MIN_STAGE_FACTOR: f64 = 1.02;
/// Relative residual that is good enough to start the next continuation stage.
const STAGE_TOLERANCE: f64 = 1e-6;
/// Iterations of the first, direct Newton attempt (most solves converge in ~5; the rest are
/// handed to the continuation early rather than ground through many damped steps). The direct
/// attempt also gives up at its first stalled line search, without Levenberg–Marquardt steps.
pub(super) const DIRECT_ITERATIONS: usize = 15;
/// Smallest line-search step tried before a step counts as stalled (8 halvings: sidewinding's
/// accepted steps need 4–8, see the parent module's note).
const MIN_STEP: f64 = 1.0 / 256.0;
/// Factor of each backtracking step (halving: the classic Armijo backtracking, Nocedal & Wright
/// Alg. 3.1, without a sufficient-decrease constant since any decrease of |R| is accepted).
const BACKTRACK: f64 = 0.5;
/// Levenberg–Marquardt damping λ, relative to diag JᵀJ: first and last value tried, and the
/// factor between tries. 10⁻³ is Marquardt's usual start (almost the Gauss–Newton step); at
/// 10⁶ the step is steepest descent shortened a million-fold, below which no decrease that
/// the line search missed is left to find.
const LM_FIRST_DAMPING: f64 = 1e-3;
const LM_LAST_DAMPING: f64 = 1e6;
const LM_DAMPING_GROWTH: f64 = 10.0;
/// Iterations of an intermediate continuation stage. A stage that converges does so in 2–6
/// iterations; one that has not after 8 is cheaper to retry with a shorter step than to grind
/// on (measured on sidewinding, 21 × 21 over ±8: failed 40-iteration stages were a third of all
/// evaluations, 176 each; with 8 the continued ξ are bit-identical and the grid needs 27 % fewer
/// evaluations).
const STAGE_ITERATIONS: usize = 8;

impl Problem<'_> {
    /// Newton on a sequence of smoother problems, each started from the previous solution.
    /// Used when Newton on the sharp problem fails, typically because some segments are
    /// (nearly) static, as the contact patches of sidewinding are, where the regularised
    /// friction is steepest. Only the last stage (the real problem) must converge to
    /// [`TOLERANCE`].
    pub(super) fn continuation(
        &self,
        start: Vector3<f64>,
        rejected: &mut u64,
    ) -> Option<Vector3<f64>> {
        if !self.law.rate_independent() {
            return None;
        }
        let (mut gain, mut factor) = (FIRST_GAIN, MAX_STAGE_FACTOR);
        let mut xi = self
            .newton(
                start,
                gain,
                STAGE_TOLERANCE,
                STAGE_ITERATIONS,
                true,
                rejected,
            )
            .0;
        loop {
            let next = (gain * factor).min(1.0);
            let last = next >= 1.0;
            let (tol, iters) = if last {
                (TOLERANCE, MAX_ITERATIONS)
            } else {
                (STAGE_TOLERANCE, STAGE_ITERATIONS)
            };
            let (x, converged) = self.newton(xi, next, tol, iters, true, rejected);
            if converged {
                if last {
                    return Some(x);
                }
                (xi, gain, factor) = (x, next, (factor * factor).min(MAX_STAGE_FACTOR));
            } else {
                factor = factor.sqrt();
                if factor < MIN_STAGE_FACTOR {
                    return None;
                }
            }
        }
    }

    /// Damped Newton iteration at velocity gain `gain`, to relative residual `tol` within
    /// `iters` iterations, with Levenberg–Marquardt rescue steps when `rescue`. Returns the last
    /// iterate (always finite) and whether it converged. The Jacobian is assembled only at
    /// accepted iterates.
    // Seven arguments: the problem, its start, and the stage's gain, tolerance, iteration cap,
    // rescue switch and work tally; a struct for one private call site would only rename them.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn newton(
        &self,
        start: Vector3<f64>,
        gain: f64,
        tol: f64,
        iters: usize,
        rescue: bool,
        rejected: &mut u64,
    ) -> (Vector3<f64>, bool) {
        let n = self.u.len();
        let (mut slopes, mut trial_slopes) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let mut xi = start;
        let (mut r, mut scale) = self.residual(&xi, gain, &mut slopes);
        // No force at all (scale 0) leaves ξ undetermined: that is never convergence.
        let done = |r: &Vector3<f64>, scale: f64| scale > 0.0 && r.norm() <= tol * scale;
        // The line search starts at twice the last accepted step (at most the full one): where
        // the model is valid only within the regularisation layer, the halvings that found
        // that step would otherwise be repeated at every iteration.
        let mut first = 1.0;
        for _ in 0..iters {
            let norm = r.norm();
            if done(&r, scale) {
                return (xi, true);
            }
            let jac = self.jacobian(&slopes);
            let Some(step) = jac.lu().solve(&(-r)) else {
                return (xi, false);
            };
            let mut t = first;
            loop {
                let trial = xi + step * t;
                let (rt, st) = self.residual(&trial, gain, &mut trial_slopes);
                if rt.norm() < norm && trial.iter().all(|v| v.is_finite()) {
                    first = (2.0 * t).min(1.0);
                    xi = trial;
                    (r, scale) = (rt, st);
                    std::mem::swap(&mut slopes, &mut trial_slopes);
                    break;
                }
                *rejected += 1;
                // No descent along the Newton direction: try Levenberg–Marquardt steps, which
                // turn towards steepest descent of |R|² as the damping grows; failing those,
                // give up rather than wander off (a huge accepted step once faked convergence).
                if t < MIN_STEP {
                    if !rescue {
                        return (xi, false);
                    }
                    if let Some((x, rr, ss)) =
                        self.damped_step(&xi, &r, &jac, gain, &mut trial_slopes, rejected)
                    {
                        (xi, r, scale) = (x, rr, ss);
                        std::mem::swap(&mut slopes, &mut trial_slopes);
                        break;
                    }
                    return (xi, false);
                }
                t *= BACKTRACK;
            }
        }
        let converged = done(&r, scale);
        (xi, converged)
    }

    /// A Levenberg–Marquardt step (JᵀJ + λ diag JᵀJ) d = −JᵀR that decreases |R|, if one exists
    /// for λ from [`LM_FIRST_DAMPING`] to [`LM_LAST_DAMPING`] (relative); its slopes are left in
    /// `slopes`.
    fn damped_step(
        &self,
        xi: &Vector3<f64>,
        r: &Vector3<f64>,
        jac: &Matrix3<f64>,
        gain: f64,
        slopes: &mut Slopes,
        rejected: &mut u64,
    ) -> Option<(Vector3<f64>, Vector3<f64>, f64)> {
        let jtj = jac.transpose() * jac;
        let g = jac.transpose() * r;
        let diag = Matrix3::from_diagonal(&jtj.diagonal());
        let mut lambda = LM_FIRST_DAMPING;
        while lambda <= LM_LAST_DAMPING {
            if let Some(d) = (jtj + diag * lambda).lu().solve(&(-g)) {
                let trial = xi + d;
                let (rt, st) = self.residual(&trial, gain, slopes);
                if rt.norm() < r.norm() && trial.iter().all(|v| v.is_finite()) {
                    return Some((trial, rt, st));
                }
                *rejected += 1;
            }
            lambda *= LM_DAMPING_GROWTH;
        }
        None
    }
}
