//! Not-a-knot cubic splines y(u) over strictly increasing knots u (the ends are not forced
//! straight, as a natural spline would do; a cubic through four or more knots is exact). The
//! second derivatives solve one tridiagonal system per set of knots (Thomas algorithm), the
//! x and y series of a midline as the two lanes of one SIMD pair; each segment is then stored
//! as its cubic [y_i, b_i, c_i, d_i] in t = u − u_i. Units: u and y in the caller's units.

use crate::error::{Error, Result};
use std::ops::{Add, Mul};
use wide::f64x2;

/// A not-a-knot cubic spline y(u) through (u_i, y_i), u strictly increasing. Segment i is
/// y_i + b_i t + c_i t² + d_i t³ with t = u − u_i; the coefficients are computed once, from
/// the second derivatives m, so that an evaluation is three multiply-adds.
#[derive(Debug, Clone, Default)]
pub struct Spline {
    u: Vec<f64>,
    /// [y_i, b_i, c_i, d_i] of each segment.
    cubic: Vec<[f64; 4]>,
}

/// The value of cubic `[y, b, c, d]` at t: one series (`f64`) or the x and y lanes of a
/// midline's two (`f64x2`, [`Segment`]).
pub(super) fn value<T: Copy + Add<Output = T> + Mul<Output = T>>([y, b, c, d]: [T; 4], t: T) -> T {
    y + t * (b + t * (c + t * d))
}

/// The first derivative of cubic `[y, b, c, d]` at t, for `f64` or `f64x2` as [`value`].
pub(super) fn slope<T: Copy + Add<Output = T> + Mul<Output = T> + From<f64>>(
    [_, b, c, d]: [T; 4],
    t: T,
) -> T {
    b + t * (T::from(2.0) * c + T::from(3.0) * t * d)
}

/// The tridiagonal system in the second derivatives m_1..m_{n−1} of the splines through one
/// set of knots, with the not-a-knot rows that eliminate m_0 and m_n. It depends on the knots
/// only, so the Thomas algorithm's elimination of the matrix is done once ([`Knots::factor`])
/// for the x and the y spline of a midline, and the two right-hand sides are solved together,
/// x and y as the two lanes of one `wide::f64x2` (one vector division per step of the
/// elimination's dependent chain instead of two in turn). Lane operations are the IEEE
/// operations of solving each system on its own, in the same order, so the results are the
/// same bits. The buffers are kept from one midline to the next.
#[derive(Debug, Clone, Default)]
pub(super) struct Knots {
    /// Knot spacings h_i = u_{i+1} − u_i.
    h: Vec<f64>,
    /// Sub-diagonal of the system.
    a: Vec<f64>,
    /// Eliminated super-diagonal c_i / denom_i.
    cp: Vec<f64>,
    /// Pivots of the elimination.
    denom: Vec<f64>,
    /// Scratch, (x, y) per knot: chord slopes, right-hand side (solved in place), second
    /// derivatives.
    slope: Vec<f64x2>,
    r: Vec<f64x2>,
    m: Vec<f64x2>,
}

impl Knots {
    /// Sets up and eliminates the system of knots `u` (at least 4, strictly increasing).
    pub(super) fn factor(&mut self, u: &[f64]) -> Result<()> {
        let n = u.len().checked_sub(1).filter(|&n| n >= 3);
        let n = n.ok_or_else(|| Error::Internal("spline needs >= 4 matching knots".into()))?;
        let h = &mut self.h;
        h.clear();
        h.extend(u.windows(2).map(|w| w[1] - w[0]));
        if h.iter().any(|&h| h.is_nan() || h <= 0.0) {
            return Err(Error::Internal(
                "spline knots must increase strictly".into(),
            ));
        }
        // n >= 3 segments, so k >= 2 and the two modified rows are distinct.
        let k = n - 1;
        let row = |j: usize| {
            let i = j + 1;
            let (h0, h1) = (h[0], h[1]);
            let (hp, hl) = (h[n - 2], h[n - 1]);
            let b = match j {
                0 => (h0 + h1) * (h0 + 2.0 * h1) / h1,
                _ if j == k - 1 => (hp + hl) * (2.0 * hp + hl) / hp,
                _ => 2.0 * (h[i - 1] + h[i]),
            };
            let a = if j == k - 1 {
                (hp * hp - hl * hl) / hp
            } else {
                h[i - 1]
            };
            let c = if j == 0 {
                (h1 * h1 - h0 * h0) / h1
            } else {
                h[i]
            };
            (a, b, c)
        };
        let (a, cp, denom) = (&mut self.a, &mut self.cp, &mut self.denom);
        a.clear();
        cp.clear();
        denom.clear();
        for i in 0..k {
            let (ai, bi, ci) = row(i);
            let d = if i > 0 { bi - ai * cp[i - 1] } else { bi };
            if !d.is_finite() || d.abs() <= 1e-300 {
                return Err(Error::Internal("singular spline system".into()));
            }
            a.push(ai);
            cp.push(ci / d);
            denom.push(d);
        }
        Ok(())
    }

    /// The second derivatives m_0..m_n of the splines through (u_i, x_i) and (u_i, y_i),
    /// `xy[i]` = [x_i, y_i], into `self.m`.
    pub(super) fn solve(&mut self, xy: &[[f64; 2]]) {
        let (h, n) = (&self.h, self.h.len());
        let k = n - 1;
        let c = f64x2::splat;
        self.slope.clear();
        self.slope.extend(
            (0..n).map(|i| (f64x2::from_array(xy[i + 1]) - f64x2::from_array(xy[i])) / c(h[i])),
        );
        let (slope, r) = (&self.slope, &mut self.r);
        r.clear();
        r.extend((0..k).map(|j| c(6.0) * (slope[j + 1] - slope[j])));
        for i in 0..k {
            r[i] = (r[i]
                - if i > 0 {
                    c(self.a[i]) * r[i - 1]
                } else {
                    c(0.0)
                })
                / c(self.denom[i]);
        }
        for i in (0..k.saturating_sub(1)).rev() {
            r[i] = r[i] - c(self.cp[i]) * r[i + 1];
        }
        let m = &mut self.m;
        m.clear();
        m.push(c(0.0));
        m.extend_from_slice(r);
        m.push(c(0.0));
        let (h0, h1) = (h[0], h[1]);
        let (hp, hl) = (h[n - 2], h[n - 1]);
        m[0] = (c(h0 + h1) * m[1] - c(h0) * m[2]) / c(h1);
        m[n] = (c(hp + hl) * m[n - 1] - c(hl) * m[n - 2]) / c(hp);
    }

    /// The x and y cubics [y_i, b_i, c_i, d_i] of segment i of the splines last solved for,
    /// whose values at u_i are `p0` (b_i from the chord slope that the solve computed, not
    /// divided again).
    pub(super) fn cubic(&self, i: usize, p0: [f64; 2]) -> [[f64; 4]; 2] {
        let c = f64x2::splat;
        let (h, m0, m1) = (self.h[i], self.m[i], self.m[i + 1]);
        let b = (self.slope[i] - c(h) * (c(2.0) * m0 + m1) / c(6.0)).to_array();
        let (c2, d) = (
            (m0 / c(2.0)).to_array(),
            ((m1 - m0) / c(6.0 * h)).to_array(),
        );
        [0, 1].map(|l| [p0[l], b[l], c2[l], d[l]])
    }
}

impl Spline {
    /// Fits the spline; needs at least 4 knots and strictly increasing `u`.
    pub fn new(u: &[f64], y: &[f64]) -> Result<Spline> {
        if y.len() != u.len() {
            return Err(Error::Internal("spline needs >= 4 matching knots".into()));
        }
        let mut knots = Knots::default();
        knots.factor(u)?;
        let mut spline = Spline::default();
        spline.fit(u, y, &mut knots);
        Ok(spline)
    }

    /// Fits the spline through (u_i, y_i) on the factored system of `u`, in this spline's buffers.
    fn fit(&mut self, u: &[f64], y: &[f64], knots: &mut Knots) {
        // One series: the same values in both lanes of the paired solve.
        let yy: Vec<[f64; 2]> = y.iter().map(|&v| [v, v]).collect();
        knots.solve(&yy);
        self.cubic.clear();
        self.cubic
            .extend((0..knots.h.len()).map(|i| knots.cubic(i, yy[i])[0]));
        self.u.clear();
        self.u.extend_from_slice(u);
    }

    fn segment(&self, u: f64) -> usize {
        let n = self.u.len() - 1;
        self.u.partition_point(|&k| k <= u).clamp(1, n) - 1
    }

    /// Value and first derivative at `u` (cubic extrapolation outside the knots).
    pub fn eval(&self, u: f64) -> (f64, f64) {
        self.eval_in(self.segment(u), u)
    }

    /// [`Spline::eval`] with the cubic of segment `i` (no search; the caller knows it).
    pub fn eval_in(&self, i: usize, u: f64) -> (f64, f64) {
        let t = u - self.u[i];
        (value(self.cubic[i], t), slope(self.cubic[i], t))
    }

    /// The first derivative at `u` in segment `i` (the arc-length integrand needs no value).
    pub fn slope_in(&self, i: usize, u: f64) -> f64 {
        slope(self.cubic[i], u - self.u[i])
    }
}
