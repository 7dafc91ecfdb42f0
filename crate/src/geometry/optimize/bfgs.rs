//! BFGS ascent with Armijo backtracking (Nocedal & Wright, *Numerical Optimization*, Alg. 6.1
//! with the inverse-Hessian update of Eq. 6.17), for the gait optimiser of [`super`]: the
//! objective may refuse a point (`None`: outside the feasible set), which the line search
//! treats like a failed sufficient-increase test. The inverse Hessian starts as I/|g| so that
//! the first step has unit length, and restarts there when curvature information is lost.

use nalgebra::{DMatrix, DVector};

/// Armijo's sufficient-increase constant c₁ (Nocedal & Wright §3.1 suggest 10⁻⁴).
const ARMIJO: f64 = 1e-4;
/// Backtracking factor of the line search (halving, Nocedal & Wright Alg. 3.1 with ρ = ½).
const BACKTRACK: f64 = 0.5;
/// Smallest step tried (after about 33 halvings the step is below the rounding of the point,
/// so the search has stalled).
const MIN_STEP: f64 = 1e-10;
/// Curvature sᵀy below which the BFGS update is skipped (it would divide by rounding noise;
/// Nocedal & Wright §6.1 require sᵀy > 0).
const MIN_CURVATURE: f64 = 1e-14;
/// Relative change of J below which the ascent has converged (a few ulps of J's magnitude).
const STOP: f64 = 1e-13;
/// Floor of the magnitudes divided by (|g| for the first inverse Hessian, |J| in the stop
/// test), so that a zero gradient or objective does not divide by zero.
const TINY: f64 = 1e-12;

/// An objective with its gradient; None outside the feasible set.
pub type ObjectiveFn<'a> = dyn Fn(&[f64]) -> Option<(f64, Vec<f64>)> + 'a;

/// BFGS ascent of `eval` from `p`; returns the final point and the iterations used.
pub fn bfgs(eval: &ObjectiveFn, mut p: Vec<f64>, iterations: usize) -> (Vec<f64>, usize) {
    let n = p.len();
    let Some((mut j, mut g)) = eval(&p) else {
        return (p, 0);
    };
    let mut hinv =
        DMatrix::<f64>::identity(n, n) / g.iter().map(|v| v * v).sum::<f64>().sqrt().max(TINY);
    for it in 0..iterations {
        let gv = DVector::from_vec(g.clone());
        let mut dir = &hinv * &gv;
        if dir.dot(&gv) <= 0.0 {
            // Lost curvature information: restart from the gradient.
            hinv = DMatrix::identity(n, n) / gv.norm().max(TINY);
            dir = &hinv * &gv;
        }
        let slope = dir.dot(&gv);
        let mut t = 1.0;
        let accepted = loop {
            let trial: Vec<f64> = p.iter().zip(dir.iter()).map(|(a, b)| a + t * b).collect();
            if let Some((jt, gt)) = eval(&trial) {
                if jt >= j + ARMIJO * t * slope {
                    break Some((trial, jt, gt));
                }
            }
            t *= BACKTRACK;
            if t < MIN_STEP {
                break None;
            }
        };
        let Some((trial, jt, gt)) = accepted else {
            return (p, it);
        };
        let s = DVector::from_iterator(n, trial.iter().zip(&p).map(|(a, b)| a - b));
        // Ascent on J is descent on −J: y = −(g_new − g_old).
        let y = DVector::from_iterator(n, g.iter().zip(&gt).map(|(a, b)| a - b));
        let sy = s.dot(&y);
        if sy > MIN_CURVATURE {
            let rho = 1.0 / sy;
            let i = DMatrix::<f64>::identity(n, n);
            let a = &i - rho * &s * y.transpose();
            hinv = &a * &hinv * a.transpose() + rho * &s * s.transpose();
        }
        let done = (jt - j).abs() <= STOP * jt.abs().max(TINY);
        (p, j, g) = (trial, jt, gt);
        if done {
            return (p, it + 1);
        }
    }
    (p, iterations)
}
