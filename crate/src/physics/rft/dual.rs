//! Forward-mode dual numbers carrying the gradient with respect to the segment velocity (v_x, v_y).
//!
//! The nonlinear force laws are written once, as ordinary formulas on [`D`], and the exact
//! Jacobian ∂f/∂v that the Newton solve in [`crate::physics::solve`] needs falls out of the chain rule
//! (forward-mode automatic differentiation). No finite differences, so no step-size error.
//!
//! **The gradient pair.** Every operation does the same arithmetic on both gradient entries.
//! Natively LLVM packed those pairs into SSE2 instructions by itself; for wasm32 it did not,
//! and V8 ran the pairs as twice the scalar instructions: the nonlinear laws were 1.3× slower
//! in wasm than natively. `pair` does them as one two-lane operation of the `wide` crate, which
//! is 128-bit SIMD in wasm when the build has `simd128` (`.cargo/config.toml` turns it on for
//! wasm32; bench/RESULTS.md has the measurement). Lane operations are the IEEE operations of
//! the scalar rules, in the same order and without fused multiply-adds, so every target gives
//! the same bits.

// The product and quotient rules mix + and − into * and /, which is the point of dual numbers.
#![allow(clippy::suspicious_arithmetic_impl)]

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The gradient-pair arithmetic of [`D`], lane by lane, as `wide`'s two-lane vectors: SSE2
/// natively, 128-bit SIMD in wasm with `simd128`, scalar otherwise.
mod pair {
    use wide::f64x2;

    // The conversions between [f64; 2] and the vector fold away once inlined (LLVM keeps the
    // pair in one register from one operation to the next).
    #[inline(always)]
    fn lanes(a: [f64; 2]) -> f64x2 {
        f64x2::from_array(a)
    }

    /// a + b.
    #[inline(always)]
    pub fn add(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
        (lanes(a) + lanes(b)).to_array()
    }

    /// a − b.
    #[inline(always)]
    pub fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
        (lanes(a) - lanes(b)).to_array()
    }

    /// a k.
    #[inline(always)]
    pub fn scale(a: [f64; 2], k: f64) -> [f64; 2] {
        (lanes(a) * f64x2::splat(k)).to_array()
    }

    /// −a.
    #[inline(always)]
    pub fn neg(a: [f64; 2]) -> [f64; 2] {
        (-lanes(a)).to_array()
    }

    /// a p + q b (the product rule).
    #[inline(always)]
    pub fn mix(a: [f64; 2], p: f64, b: [f64; 2], q: f64) -> [f64; 2] {
        (lanes(a) * f64x2::splat(p) + f64x2::splat(q) * lanes(b)).to_array()
    }

    /// (a − q b) / r (the quotient rule).
    #[inline(always)]
    pub fn quot(a: [f64; 2], b: [f64; 2], q: f64, r: f64) -> [f64; 2] {
        ((lanes(a) - f64x2::splat(q) * lanes(b)) / f64x2::splat(r)).to_array()
    }
}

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
        D {
            v,
            d: pair::scale(self.d, dv),
        }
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

    /// (sin x, cos x) from one `libm::sincos`: one range reduction for both, where std's
    /// `sin_cos` is a call of `sin` and one of `cos`.
    pub fn sin_cos(self) -> (D, D) {
        let (s, c) = libm::sincos(self.v);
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
        D {
            v: self.v + o.v,
            d: pair::add(self.d, o.d),
        }
    }
}

impl Sub for D {
    type Output = D;
    fn sub(self, o: D) -> D {
        D {
            v: self.v - o.v,
            d: pair::sub(self.d, o.d),
        }
    }
}

impl Mul for D {
    type Output = D;
    fn mul(self, o: D) -> D {
        D {
            v: self.v * o.v,
            d: pair::mix(self.d, o.v, o.d, self.v),
        }
    }
}

impl Div for D {
    type Output = D;
    fn div(self, o: D) -> D {
        let q = self.v / o.v;
        D {
            v: q,
            d: pair::quot(self.d, o.d, q, o.v),
        }
    }
}

impl Neg for D {
    type Output = D;
    fn neg(self) -> D {
        D {
            v: -self.v,
            d: pair::neg(self.d),
        }
    }
}

impl Add<f64> for D {
    type Output = D;
    fn add(self, o: f64) -> D {
        D {
            v: self.v + o,
            d: self.d,
        }
    }
}

impl Mul<f64> for D {
    type Output = D;
    fn mul(self, o: f64) -> D {
        D {
            v: self.v * o,
            d: pair::scale(self.d, o),
        }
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

/// Checks the SIMD pair of every operation against its rule written out lane by lane, bit for
/// bit. Run natively by this module's tests and in the wasm test runs (node and Chromium) by
/// `crate::bindings`, where the pair is wasm's v128.
#[cfg(test)]
pub(crate) fn check_gradient_pairs_bit_for_bit() {
    // Values that span signs, magnitudes and a subnormal.
    let values: [f64; 8] = [0.3, -0.7, 1.0, -2.5e-3, 7.25e5, 1e-310, 3.0e-9, -41.0];
    for (i, &x) in values.iter().enumerate() {
        for (j, &y) in values.iter().enumerate() {
            let a = D {
                v: x.abs() + 0.1,
                d: [y, values[(i + j) % values.len()]],
            };
            let b = D {
                v: y,
                d: [values[(i + 3) % values.len()], x],
            };
            let k = values[(j + 5) % values.len()];
            let got = [
                (a + b).d,
                (a - b).d,
                (a * b).d,
                (a / b).d,
                (-a).d,
                (a * k).d,
                a.sqrt().d,
            ];
            for (g, want) in got.iter().zip(scalar_rules(a, b, k)) {
                assert_eq!(
                    g.map(f64::to_bits),
                    want.map(f64::to_bits),
                    "a {a:?} b {b:?} k {k}: {g:?} vs {want:?}"
                );
            }
        }
    }
}

/// The rules of every operation written out lane by lane, for the SIMD pair to match.
#[cfg(test)]
fn scalar_rules(a: D, b: D, k: f64) -> [[f64; 2]; 7] {
    let q = a.v / b.v;
    [
        [a.d[0] + b.d[0], a.d[1] + b.d[1]],
        [a.d[0] - b.d[0], a.d[1] - b.d[1]],
        [a.d[0] * b.v + a.v * b.d[0], a.d[1] * b.v + a.v * b.d[1]],
        [(a.d[0] - q * b.d[0]) / b.v, (a.d[1] - q * b.d[1]) / b.v],
        [-a.d[0], -a.d[1]],
        [a.d[0] * k, a.d[1] * k],
        [0.5 / a.v.sqrt() * a.d[0], 0.5 / a.v.sqrt() * a.d[1]],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gradient_pairs_are_the_scalar_rules_bit_for_bit() {
        super::check_gradient_pairs_bit_for_bit();
    }

    #[test]
    fn gradients_match_finite_differences() {
        let f = |x: f64, y: f64| {
            let vx = D {
                v: x,
                d: [1.0, 0.0],
            };
            let vy = D {
                v: y,
                d: [0.0, 1.0],
            };
            let r = (vx * vx + vy * vy + 0.01).sqrt();
            (vx / r).sin() * (vy / r).abs() + vy.atan2(vx).cos() * 2.0 - 1.0 / (1.0 + vx * vx)
        };
        let (x, y, h) = (0.3, -0.7, 1e-6);
        let g = f(x, y);
        let fx = (f(x + h, y).v - f(x - h, y).v) / (2.0 * h);
        let fy = (f(x, y + h).v - f(x, y - h).v) / (2.0 * h);
        assert!(
            (g.d[0] - fx).abs() < 1e-8 && (g.d[1] - fy).abs() < 1e-8,
            "{g:?} {fx} {fy}"
        );
    }
}
