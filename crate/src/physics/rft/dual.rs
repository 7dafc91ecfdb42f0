//! Forward-mode dual numbers carrying the gradient with respect to the segment velocity (v_x, v_y).
//!
//! The nonlinear force laws are written once, as ordinary formulas on [`D`], and the exact
//! Jacobian ∂f/∂v that the Newton solve in [`crate::physics::solve`] needs falls out of the chain rule
//! (forward-mode automatic differentiation). No finite differences, so no step-size error.

// The product and quotient rules mix + and − into * and /, which is the point of dual numbers.
#![allow(clippy::suspicious_arithmetic_impl)]

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A value and its gradient with respect to (v_x, v_y).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct D {
    /// The value.
    pub v: f64,
    /// ∂value/∂v_x, ∂value/∂v_y.
    pub d: [f64; 2],
}

impl D {
    /// A constant (zero gradient).
    pub fn cst(v: f64) -> D {
        D { v, d: [0.0; 2] }
    }

    /// Builds the value from its chain-rule parts: value `v`, derivative `dv` of the outer
    /// function at `self`.
    fn chain(self, v: f64, dv: f64) -> D {
        D { v, d: [dv * self.d[0], dv * self.d[1]] }
    }

    /// √x (x > 0 by construction where it is used: every argument carries a + ε² or + 1).
    pub fn sqrt(self) -> D {
        let r = self.v.sqrt();
        self.chain(r, 0.5 / r)
    }

    /// sin x.
    pub fn sin(self) -> D {
        self.chain(self.v.sin(), self.v.cos())
    }

    /// cos x.
    pub fn cos(self) -> D {
        self.chain(self.v.cos(), -self.v.sin())
    }

    /// (sin x, cos x) from one `sin_cos`: half the transcendental calls of `sin` and `cos`
    /// apart, which each need both.
    pub fn sin_cos(self) -> (D, D) {
        let (s, c) = self.v.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }

    /// |x|, with the one-sided derivative of x ≥ 0 at the kink (a measure-zero set).
    pub fn abs(self) -> D {
        let s = if self.v < 0.0 { -1.0 } else { 1.0 };
        self.chain(self.v.abs(), s)
    }

    /// atan2(self, x); zero gradient at the origin, where the angle is undefined.
    pub fn atan2(self, x: D) -> D {
        let r2 = self.v * self.v + x.v * x.v;
        let v = self.v.atan2(x.v);
        if r2 == 0.0 {
            return D::cst(v);
        }
        let d = [0, 1].map(|i| (x.v * self.d[i] - self.v * x.d[i]) / r2);
        D { v, d }
    }
}

impl Add for D {
    type Output = D;
    fn add(self, o: D) -> D {
        D { v: self.v + o.v, d: [self.d[0] + o.d[0], self.d[1] + o.d[1]] }
    }
}

impl Sub for D {
    type Output = D;
    fn sub(self, o: D) -> D {
        D { v: self.v - o.v, d: [self.d[0] - o.d[0], self.d[1] - o.d[1]] }
    }
}

impl Mul for D {
    type Output = D;
    fn mul(self, o: D) -> D {
        let d = [0, 1].map(|i| self.d[i] * o.v + self.v * o.d[i]);
        D { v: self.v * o.v, d }
    }
}

impl Div for D {
    type Output = D;
    fn div(self, o: D) -> D {
        let q = self.v / o.v;
        let d = [0, 1].map(|i| (self.d[i] - q * o.d[i]) / o.v);
        D { v: q, d }
    }
}

impl Neg for D {
    type Output = D;
    fn neg(self) -> D {
        D { v: -self.v, d: [-self.d[0], -self.d[1]] }
    }
}

impl Add<f64> for D {
    type Output = D;
    fn add(self, o: f64) -> D {
        D { v: self.v + o, d: self.d }
    }
}

impl Mul<f64> for D {
    type Output = D;
    fn mul(self, o: f64) -> D {
        D { v: self.v * o, d: [self.d[0] * o, self.d[1] * o] }
    }
}

impl Mul<D> for f64 {
    type Output = D;
    fn mul(self, o: D) -> D {
        o * self
    }
}

impl Add<D> for f64 {
    type Output = D;
    fn add(self, o: D) -> D {
        o + self
    }
}

impl Div<D> for f64 {
    type Output = D;
    fn div(self, o: D) -> D {
        D::cst(self) / o
    }
}

impl Sub<D> for f64 {
    type Output = D;
    fn sub(self, o: D) -> D {
        -o + self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gradients_match_finite_differences() {
        let f = |x: f64, y: f64| {
            let vx = D { v: x, d: [1.0, 0.0] };
            let vy = D { v: y, d: [0.0, 1.0] };
            let r = (vx * vx + vy * vy + 0.01).sqrt();
            (vx / r).sin() * (vy / r).abs() + vy.atan2(vx).cos() * 2.0 - 1.0 / (1.0 + vx * vx)
        };
        let (x, y, h) = (0.3, -0.7, 1e-6);
        let g = f(x, y);
        let fx = (f(x + h, y).v - f(x - h, y).v) / (2.0 * h);
        let fy = (f(x, y + h).v - f(x, y - h).v) / (2.0 * h);
        assert!((g.d[0] - fx).abs() < 1e-8 && (g.d[1] - fy).abs() < 1e-8, "{g:?} {fx} {fy}");
    }
}
