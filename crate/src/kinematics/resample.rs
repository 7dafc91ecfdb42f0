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

use wide::f64x2;

mod spline;
pub use spline::Spline;
use spline::{slope, value, Knots};

/// Sub-intervals per spline segment when tabulating arc length; with 3-point
/// Gauss–Legendre on each, the relative length error stays below 1e-9 for smooth midlines.
pub const SUBSTEPS: usize = 4;

const GL3_NODE: f64 = 0.774_596_669_241_483_4; // √(3/5)
const GL3_WEIGHTS: [f64; 2] = [5.0 / 9.0, 8.0 / 9.0];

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
