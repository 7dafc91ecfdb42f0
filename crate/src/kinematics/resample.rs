//! Resampling a midline to N points evenly spaced in arc length, with a cubic spline.
//!
//! x(u) and y(u) are interpolated by not-a-knot cubic splines over the cumulative chord
//! length u (so a straight or circular input stays exact to O(h⁴) and the ends are not
//! forced straight, as a natural spline would do). The spline's arc length is tabulated on
//! [`SUBSTEPS`] sub-intervals per segment (Gauss–Legendre) and inverted by linear
//! interpolation plus one Newton step. [`Resampler`] does this for many frames with one set
//! of buffers, and solves the x and y splines with one elimination of their common system,
//! x and y as the two lanes of one SIMD pair.
//! Output layout: `points[j]` at arc length s_j = j·L/(N−1), j = 0 (head) … N−1 (tail);
//! units are those of the input.
//!
//! Optional smoothing ([`smooth`]) is a Gaussian kernel along s, with σ given as a fraction
//! of the body length; the ends are extended by point reflection (2p₀ − p₋ⱼ) so that the
//! kernel does not pull them inward.

use crate::error::{Error, Result};
use std::ops::{Add, Mul};
use wide::f64x2;

/// Sub-intervals per spline segment when tabulating arc length; with 3-point
/// Gauss–Legendre on each, the relative length error stays below 1e-9 for smooth midlines.
pub const SUBSTEPS: usize = 4;

const GL3_NODE: f64 = 0.774_596_669_241_483_4; // √(3/5)
const GL3_WEIGHTS: [f64; 2] = [5.0 / 9.0, 8.0 / 9.0];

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
fn value<T: Copy + Add<Output = T> + Mul<Output = T>>([y, b, c, d]: [T; 4], t: T) -> T {
    y + t * (b + t * (c + t * d))
}

/// The first derivative of cubic `[y, b, c, d]` at t, for `f64` or `f64x2` as [`value`].
fn slope<T: Copy + Add<Output = T> + Mul<Output = T> + From<f64>>([_, b, c, d]: [T; 4], t: T) -> T {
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
struct Knots {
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
    fn factor(&mut self, u: &[f64]) -> Result<()> {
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
    fn solve(&mut self, xy: &[[f64; 2]]) {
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
    fn cubic(&self, i: usize, p0: [f64; 2]) -> [[f64; 4]; 2] {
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

/// Why a frame cannot be resampled (the facade skips and counts such frames).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Degenerate {
    /// Two adjacent points coincide.
    DuplicatePoint(usize),
    /// The whole midline has zero length.
    ZeroLength,
    /// Fewer than 4 points.
    TooFewPoints,
    /// Coordinates so large that the spline overflows.
    NonFinite,
}

/// A midline resampled evenly in arc length.
#[derive(Debug, Clone)]
pub struct Resampled {
    /// N points, head first.
    pub points: Vec<[f64; 2]>,
    /// Arc length of the spline through the input points.
    pub length: f64,
}

/// Resamples `points` (≥ 4, head first) to `n` (≥ 2) points evenly spaced in arc length.
pub fn resample(points: &[[f64; 2]], n: usize) -> std::result::Result<Resampled, Degenerate> {
    let mut out = Vec::with_capacity(n);
    let length = Resampler::default().resample(points, n, &mut out)?;
    Ok(Resampled {
        points: out,
        length,
    })
}

/// One segment of the midline's x and y splines: its first knot and its two cubics, as
/// (x, y) lanes of each coefficient, so that both are evaluated at once.
#[derive(Debug, Clone, Copy)]
struct Segment {
    u: f64,
    xy: [f64x2; 4],
}

impl Segment {
    fn new(u: f64, [x, y]: [[f64; 4]; 2]) -> Segment {
        Segment {
            u,
            xy: [0, 1, 2, 3].map(|k| f64x2::from_array([x[k], y[k]])),
        }
    }

    /// (x, y) at u.
    fn point(&self, u: f64) -> [f64; 2] {
        value(self.xy, f64x2::splat(u - self.u)).to_array()
    }

    /// |(x', y')| at u; plain sqrt, not hypot (5x slower): overflowing input is caught as
    /// NonFinite after the resampling.
    fn speed(&self, u: f64) -> f64 {
        let [dx, dy] = slope(self.xy, f64x2::splat(u - self.u)).to_array();
        (dx * dx + dy * dy).sqrt()
    }
}

/// [`resample`] with its buffers kept from one midline to the next, so that resampling the
/// frames of a file allocates nothing after the first frame.
#[derive(Debug, Clone, Default)]
pub struct Resampler {
    u: Vec<f64>,
    knots: Knots,
    /// The x and y cubics of each segment (one knot, one load for both in the speed).
    segments: Vec<Segment>,
    /// Arc-length table: u, s and segment at the ends of the sub-intervals.
    tu: Vec<f64>,
    ts: Vec<f64>,
    tseg: Vec<usize>,
}

impl Resampler {
    /// [`resample`] of `points` into `out` (replaced); returns the arc length.
    pub fn resample(
        &mut self,
        points: &[[f64; 2]],
        n: usize,
        out: &mut Vec<[f64; 2]>,
    ) -> std::result::Result<f64, Degenerate> {
        if points.len() < 4 || n < 2 {
            return Err(Degenerate::TooFewPoints);
        }
        let u = &mut self.u;
        u.clear();
        u.push(0.0);
        for (j, w) in points.windows(2).enumerate() {
            let d = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
            if d.is_nan() || d <= 0.0 {
                return Err(Degenerate::DuplicatePoint(j + 1));
            }
            u.push(u[j] + d);
        }
        let total = u[u.len() - 1];
        if !total.is_finite() {
            return Err(Degenerate::NonFinite);
        }
        // Relative to the coordinates' size, a body shorter than this is a point.
        let scale = points
            .iter()
            .fold(0.0f64, |a, p| a.max(p[0].abs()).max(p[1].abs()));
        if total.is_nan() || total <= 1e-12 * scale.max(1e-300) {
            return Err(Degenerate::ZeroLength);
        }
        self.knots.factor(u).map_err(|_| Degenerate::ZeroLength)?;
        let (knots, segments) = (&mut self.knots, &mut self.segments);
        knots.solve(points);
        segments.clear();
        segments.extend((0..u.len() - 1).map(|i| Segment::new(u[i], knots.cubic(i, points[i]))));
        let segments = &self.segments;
        let speed = |i: usize, u: f64| segments[i].speed(u);
        // ∫ speed over [a, b] inside segment i, 3-point Gauss–Legendre (exact to degree 5).
        let gl = |i: usize, a: f64, b: f64| {
            let (c, r) = (0.5 * (a + b), 0.5 * (b - a));
            let x = r * GL3_NODE;
            r * (GL3_WEIGHTS[0] * (speed(i, c - x) + speed(i, c + x))
                + GL3_WEIGHTS[1] * speed(i, c))
        };
        // Arc-length table at the ends of SUBSTEPS sub-intervals of every segment.
        let (tu, ts, tseg) = (&mut self.tu, &mut self.ts, &mut self.tseg);
        tu.clear();
        ts.clear();
        tseg.clear();
        tu.push(0.0);
        ts.push(0.0);
        for seg in 0..u.len() - 1 {
            let h = (u[seg + 1] - u[seg]) / SUBSTEPS as f64;
            for k in 0..SUBSTEPS {
                let a = u[seg] + k as f64 * h;
                ts.push(ts[ts.len() - 1] + gl(seg, a, a + h));
                tu.push(a + h);
                tseg.push(seg);
            }
        }
        let length = ts[ts.len() - 1];
        out.clear();
        let mut k = 0;
        for j in 0..n {
            let target = length * j as f64 / (n - 1) as f64;
            while k + 2 < ts.len() && ts[k + 1] < target {
                k += 1;
            }
            let span = ts[k + 1] - ts[k];
            let f = if span > 0.0 {
                ((target - ts[k]) / span).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let seg = tseg[k];
            let mut uu = tu[k] + f * (tu[k + 1] - tu[k]);
            // One Newton step on s(u) = target removes the linear guess's O(h²) error.
            let v = speed(seg, uu);
            if v > 0.0 && j > 0 && j + 1 < n {
                uu += (target - ts[k] - gl(seg, tu[k], uu)) / v;
            }
            let s = &segments[seg];
            out.push(s.point(uu));
        }
        if !length.is_finite() || out.iter().any(|p| !(p[0].is_finite() && p[1].is_finite())) {
            return Err(Degenerate::NonFinite);
        }
        Ok(length)
    }
}

/// Gaussian smoothing along the body, σ = `sigma` × body length (0 = no smoothing).
/// Input must be evenly spaced in arc length (the output of [`resample`]).
pub fn smooth(points: &[[f64; 2]], sigma: f64) -> Vec<[f64; 2]> {
    let n = points.len();
    let sig = sigma * (n - 1) as f64;
    if sig.is_nan() || sig <= 0.0 || n < 3 {
        return points.to_vec();
    }
    let half = ((3.0 * sig).ceil() as usize).min(n - 1);
    let w: Vec<f64> = (0..=half)
        .map(|k| (-0.5 * (k as f64 / sig).powi(2)).exp())
        .collect();
    let at = |i: isize, c: usize| -> f64 {
        let last = (n - 1) as isize;
        if i < 0 {
            2.0 * points[0][c] - points[(-i) as usize][c]
        } else if i > last {
            2.0 * points[n - 1][c] - points[(2 * last - i) as usize][c]
        } else {
            points[i as usize][c]
        }
    };
    (0..n)
        .map(|i| {
            let mut acc = [0.0; 2];
            let mut norm = 0.0;
            for k in -(half as isize)..=(half as isize) {
                let wk = w[k.unsigned_abs()];
                norm += wk;
                for (c, a) in acc.iter_mut().enumerate() {
                    *a += wk * at(i as isize + k, c);
                }
            }
            [acc[0] / norm, acc[1] / norm]
        })
        .collect()
}
