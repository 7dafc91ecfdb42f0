//! BFGS ascent with Armijo backtracking (Nocedal & Wright, *Numerical Optimization*, Alg. 6.1
//! with the inverse-Hessian update of Eq. 6.17), for the gait optimiser of [`super`]: the
//! objective may refuse a point (`None`: outside the feasible set), which the line search
//! treats like a failed sufficient-increase test. The inverse Hessian starts as I/|g| so that
//! the first step has unit length, and restarts there when curvature information is lost.

use nalgebra::{DMatrix, DVector};

/// An objective with its gradient; None outside the feasible set.
pub type ObjectiveFn<'a> = dyn Fn(&[f64]) -> Option<(f64, Vec<f64>)> + 'a;

/// BFGS ascent of `eval` from `p`; returns the final point and the iterations used.
pub fn bfgs(eval: &ObjectiveFn, mut p: Vec<f64>, iterations: usize) -> (Vec<f64>, usize) {
    let n = p.len();
    let Some((mut j, mut g)) = eval(&p) else {
        return (p, 0);
    };
    let mut hinv =
        DMatrix::<f64>::identity(n, n) / g.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-12);
    for it in 0..iterations {
        let gv = DVector::from_vec(g.clone());
        let mut dir = &hinv * &gv;
        if dir.dot(&gv) <= 0.0 {
            // Lost curvature information: restart from the gradient.
            hinv = DMatrix::identity(n, n) / gv.norm().max(1e-12);
            dir = &hinv * &gv;
        }
        let slope = dir.dot(&gv);
        let mut t = 1.0;
        let accepted = loop {
            let trial: Vec<f64> = p.iter().zip(dir.iter()).map(|(a, b)| a + t * b).collect();
            if let Some((jt, gt)) = eval(&trial) {
                if jt >= j + 1e-4 * t * slope {
                    break Some((trial, jt, gt));
                }
            }
            t *= 0.5;
            if t < 1e-10 {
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
        if sy > 1e-14 {
            let rho = 1.0 / sy;
            let i = DMatrix::<f64>::identity(n, n);
            let a = &i - rho * &s * y.transpose();
            hinv = &a * &hinv * a.transpose() + rho * &s * s.transpose();
        }
        let done = (jt - j).abs() <= 1e-13 * jt.abs().max(1e-12);
        (p, j, g) = (trial, jt, gt);
        if done {
            return (p, it + 1);
        }
    }
    (p, iterations)
}
