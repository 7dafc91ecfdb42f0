//! Gaits: closed paths α(t) in the (w1, w2) shape plane, one cycle per t ∈ [0, 2π).
//!
//! The serpenoid template of the paper is a circle; turning uses a circle offset along w1
//! (main text, "In place turns"). With ρ = r − |x_c|:
//!
//!   w1 = ρ sin t + x_c,  w2 = ρ cos t,
//!
//! so κλ_s = ρ cos(2πns − t) + x_c sin(2πns): the wave travels from head to tail, and the path
//! runs clockwise in the (w1, w2) plane. `r` is κ_mλ_s of the centred circle. A reversed gait
//! runs t → −t (tail-to-head wave). Units: w is dimensionless (κλ_s), t is the gait phase.
//!
//! Other closed paths, all with period 2π:
//! - [`Ellipse`]: w = c + R(φ)(a sin t, b cos t), clockwise like the circle for a, b > 0 (so
//!   a = b = ρ, φ = 0 is the centred circle);
//! - [`Fourier`]: w = c + Σ_{k=1}^{K} (a_k cos kt + b_k sin kt), a_k, b_k ∈ ℝ²;
//! - [`Polyline`]: a closed polygon through user points (drawn, or an animal's cycle-averaged
//!   path), traversed in the given order at constant speed (t ∝ arc length).
//!
//! Orientation: the signed area ½∮(w1 dw2 − w2 dw1) ([`signed_area`]) is negative for
//! clockwise paths. Integrals over a gait are signed by it automatically (Green's theorem).

use crate::error::{require_finite, require_positive, Error, Result};
use std::f64::consts::TAU;

/// A closed, periodic path in shape space.
pub trait Gait: std::fmt::Debug {
    /// Shape α(t).
    fn shape(&self, t: f64) -> [f64; 2];
    /// Shape velocity dα/dt.
    fn shape_velocity(&self, t: f64) -> [f64; 2];
    /// The phase period (2π for every built-in gait).
    fn period(&self) -> f64 {
        TAU
    }
    /// The polygon's vertices (in order, not repeated at the end) when the gait is a polyline:
    /// integrals then use exact per-segment quadrature instead of phase sampling.
    fn vertices(&self) -> Option<&[[f64; 2]]> {
        None
    }
}

/// The (offset) serpenoid circle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    amplitude: f64,
    offset: f64,
    direction: f64,
}

impl Circle {
    /// Circle of outer extent `amplitude` = κ_mλ_s, centred at (`offset`, 0).
    pub fn new(amplitude: f64, offset: f64) -> Result<Self> {
        let r = require_positive("amplitude", amplitude)?;
        let xc = require_finite("offset", offset)?;
        if xc.abs() >= r {
            return Err(Error::param(
                "offset",
                format!("|offset| must be < amplitude ({r}), got {xc}"),
            ));
        }
        Ok(Circle {
            amplitude: r,
            offset: xc,
            direction: 1.0,
        })
    }

    /// The same path run backwards (a tail-to-head wave).
    pub fn reversed(mut self) -> Self {
        self.direction = -self.direction;
        self
    }

    /// Radius ρ = r − |x_c| of the path.
    pub fn radius(&self) -> f64 {
        self.amplitude - self.offset.abs()
    }

    /// κ_mλ_s.
    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }

    /// x_c.
    pub fn offset(&self) -> f64 {
        self.offset
    }
}

impl Gait for Circle {
    fn shape(&self, t: f64) -> [f64; 2] {
        let t = self.direction * t;
        let rho = self.radius();
        [rho * t.sin() + self.offset, rho * t.cos()]
    }

    fn shape_velocity(&self, t: f64) -> [f64; 2] {
        let d = self.direction;
        let t = d * t;
        let rho = self.radius();
        [d * rho * t.cos(), -d * rho * t.sin()]
    }
}

/// An ellipse with semi-axes `a` (along w1 before rotation), `b`, rotated by φ about its centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipse {
    center: [f64; 2],
    semi: [f64; 2],
    angle: f64,
}

impl Ellipse {
    /// w = c + R(φ)(a sin t, b cos t); negative `a` or `b` reverse the direction.
    pub fn new(center: [f64; 2], a: f64, b: f64, angle: f64) -> Result<Self> {
        for (name, v) in [
            ("center", center[0]),
            ("center", center[1]),
            ("angle", angle),
        ] {
            require_finite(name, v)?;
        }
        for (name, v) in [("a", a), ("b", b)] {
            if !v.is_finite() || v == 0.0 {
                return Err(Error::param(
                    name,
                    format!("semi-axis must be finite and non-zero, got {v}"),
                ));
            }
        }
        Ok(Ellipse {
            center,
            semi: [a, b],
            angle,
        })
    }

    fn rotate(&self, v: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.angle.sin_cos();
        [c * v[0] - s * v[1], s * v[0] + c * v[1]]
    }
}

impl Gait for Ellipse {
    fn shape(&self, t: f64) -> [f64; 2] {
        let v = self.rotate([self.semi[0] * t.sin(), self.semi[1] * t.cos()]);
        [self.center[0] + v[0], self.center[1] + v[1]]
    }

    fn shape_velocity(&self, t: f64) -> [f64; 2] {
        self.rotate([self.semi[0] * t.cos(), -self.semi[1] * t.sin()])
    }
}

/// A Fourier-series gait of order K = `cos.len()` = `sin.len()`.
#[derive(Debug, Clone, PartialEq)]
pub struct Fourier {
    /// Centre c (the constant term).
    pub center: [f64; 2],
    /// a_k for k = 1..=K, each (w1, w2).
    pub cos: Vec<[f64; 2]>,
    /// b_k for k = 1..=K, each (w1, w2).
    pub sin: Vec<[f64; 2]>,
}

/// Highest accepted Fourier order.
pub const MAX_FOURIER_ORDER: usize = 16;

impl Fourier {
    /// Checks the coefficients.
    pub fn new(center: [f64; 2], cos: Vec<[f64; 2]>, sin: Vec<[f64; 2]>) -> Result<Self> {
        if cos.len() != sin.len() || cos.is_empty() || cos.len() > MAX_FOURIER_ORDER {
            return Err(Error::param(
                "fourier",
                format!("need 1..={MAX_FOURIER_ORDER} cos and sin terms of equal count"),
            ));
        }
        let all = center
            .iter()
            .chain(cos.iter().flatten())
            .chain(sin.iter().flatten());
        if !all.into_iter().all(|v| v.is_finite()) {
            return Err(Error::param("fourier", "coefficients must be finite"));
        }
        Ok(Fourier { center, cos, sin })
    }

    /// The serpenoid circle of [`Circle`] as an order-`order` series.
    pub fn from_circle(circle: &Circle, order: usize) -> Result<Self> {
        let order = order.clamp(1, MAX_FOURIER_ORDER);
        let (mut cos, mut sin) = (vec![[0.0; 2]; order], vec![[0.0; 2]; order]);
        let rho = circle.radius() * circle.direction;
        sin[0] = [rho, 0.0];
        cos[0] = [0.0, circle.radius()];
        Fourier::new([circle.offset(), 0.0], cos, sin)
    }

    /// Order K.
    pub fn order(&self) -> usize {
        self.cos.len()
    }
}

impl Gait for Fourier {
    fn shape(&self, t: f64) -> [f64; 2] {
        let mut w = self.center;
        for (k, (a, b)) in self.cos.iter().zip(&self.sin).enumerate() {
            let (s, c) = ((k + 1) as f64 * t).sin_cos();
            w[0] += a[0] * c + b[0] * s;
            w[1] += a[1] * c + b[1] * s;
        }
        w
    }

    fn shape_velocity(&self, t: f64) -> [f64; 2] {
        let mut v = [0.0; 2];
        for (k, (a, b)) in self.cos.iter().zip(&self.sin).enumerate() {
            let kf = (k + 1) as f64;
            let (s, c) = (kf * t).sin_cos();
            v[0] += kf * (b[0] * c - a[0] * s);
            v[1] += kf * (b[1] * c - a[1] * s);
        }
        v
    }
}

/// A closed polygon, traversed in vertex order at constant speed over t ∈ [0, 2π).
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    points: Vec<[f64; 2]>,
    /// Phase at each vertex (0 first, 2π after the closing segment).
    knots: Vec<f64>,
}

impl Polyline {
    /// Closes the polygon through `points` (a repeated last point is dropped).
    pub fn new(mut points: Vec<[f64; 2]>) -> Result<Self> {
        if points.iter().flatten().any(|v| !v.is_finite()) {
            return Err(Error::param("gait", "polyline points must be finite"));
        }
        points.dedup();
        if points.len() > 1 && points.first() == points.last() {
            points.pop();
        }
        if points.len() < 3 {
            return Err(Error::param(
                "gait",
                "a closed polyline needs at least 3 distinct points",
            ));
        }
        let n = points.len();
        let mut knots = vec![0.0];
        for k in 0..n {
            let (p, q) = (points[k], points[(k + 1) % n]);
            knots.push(knots[k] + (q[0] - p[0]).hypot(q[1] - p[1]));
        }
        let total = knots[n];
        knots.iter_mut().for_each(|k| *k *= TAU / total);
        Ok(Polyline { points, knots })
    }

    /// Segment index and fraction at phase t.
    fn segment(&self, t: f64) -> (usize, f64) {
        let t = t.rem_euclid(TAU);
        let k = self
            .knots
            .partition_point(|&k| k <= t)
            .clamp(1, self.points.len())
            - 1;
        (k, (t - self.knots[k]) / (self.knots[k + 1] - self.knots[k]))
    }
}

impl Gait for Polyline {
    fn shape(&self, t: f64) -> [f64; 2] {
        let (k, f) = self.segment(t);
        let (p, q) = (self.points[k], self.points[(k + 1) % self.points.len()]);
        [p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1])]
    }

    fn shape_velocity(&self, t: f64) -> [f64; 2] {
        let (k, _) = self.segment(t);
        let (p, q) = (self.points[k], self.points[(k + 1) % self.points.len()]);
        let dt = self.knots[k + 1] - self.knots[k];
        [(q[0] - p[0]) / dt, (q[1] - p[1]) / dt]
    }

    fn vertices(&self) -> Option<&[[f64; 2]]> {
        Some(&self.points)
    }
}

/// Signed area ½∮(w1 dw2 − w2 dw1): shoelace for polylines, else the periodic trapezoid rule
/// over `AREA_SAMPLES` phases (spectrally accurate for smooth periodic paths).
pub fn signed_area(gait: &dyn Gait) -> f64 {
    if let Some(v) = gait.vertices() {
        let n = v.len();
        return 0.5
            * (0..n)
                .map(|k| v[k][0] * v[(k + 1) % n][1] - v[(k + 1) % n][0] * v[k][1])
                .sum::<f64>();
    }
    let h = gait.period() / AREA_SAMPLES as f64;
    phases(gait, AREA_SAMPLES)
        .iter()
        .map(|&t| {
            let (p, v) = (gait.shape(t), gait.shape_velocity(t));
            0.5 * (p[0] * v[1] - p[1] * v[0]) * h
        })
        .sum()
}

/// Phases for [`signed_area`].
pub const AREA_SAMPLES: usize = 720;

/// "clockwise" or "counter-clockwise" from the sign of the signed area.
pub fn orientation(gait: &dyn Gait) -> &'static str {
    if signed_area(gait) < 0.0 {
        "clockwise"
    } else {
        "counter-clockwise"
    }
}

/// RMS distance minimised over phase shifts, and the Hausdorff distance, at 180 phases.
pub fn distances(a: &dyn Gait, b: &dyn Gait) -> (f64, f64) {
    let n = 180;
    let pa: Vec<[f64; 2]> = (0..n).map(|k| a.shape(TAU * k as f64 / n as f64)).collect();
    let pb: Vec<[f64; 2]> = (0..n).map(|k| b.shape(TAU * k as f64 / n as f64)).collect();
    let d = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
    let rms = (0..n)
        .map(|s| {
            ((0..n)
                .map(|k| d(pa[(k + s) % n], pb[k]).powi(2))
                .sum::<f64>()
                / n as f64)
                .sqrt()
        })
        .fold(f64::INFINITY, f64::min);
    let one_way = |x: &[[f64; 2]], y: &[[f64; 2]]| {
        x.iter()
            .map(|&p| y.iter().map(|&q| d(p, q)).fold(f64::INFINITY, f64::min))
            .fold(0.0, f64::max)
    };
    (rms, one_way(&pa, &pb).max(one_way(&pb, &pa)))
}

/// Evenly spaced phases over one period (endpoint excluded).
pub fn phases(gait: &dyn Gait, samples: usize) -> Vec<f64> {
    let h = gait.period() / samples as f64;
    (0..samples).map(|k| k as f64 * h).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_runs_clockwise_from_the_top() {
        let c = Circle::new(5.0, 1.0).unwrap();
        let p0 = c.shape(0.0);
        let p1 = c.shape(0.1);
        assert!((p0[0] - 1.0).abs() < 1e-12 && (p0[1] - 4.0).abs() < 1e-12);
        assert!(p1[0] > p0[0], "moves towards +w1 from the top: clockwise");
    }

    #[test]
    fn velocity_is_the_derivative() {
        let c = Circle::new(3.0, -0.5).unwrap().reversed();
        let h = 1e-6;
        let (a, b) = (c.shape(1.0 - h), c.shape(1.0 + h));
        let v = c.shape_velocity(1.0);
        for i in 0..2 {
            assert!(((b[i] - a[i]) / (2.0 * h) - v[i]).abs() < 1e-8);
        }
    }

    #[test]
    fn new_gaits_have_consistent_velocity_and_area() {
        let f = Fourier::new(
            [0.5, 0.0],
            vec![[0.3, 2.0], [0.1, 0.0]],
            vec![[2.0, 0.2], [0.0, 0.3]],
        )
        .unwrap();
        let e = Ellipse::new([1.0, -1.0], 3.0, 1.0, 0.4).unwrap();
        let p = Polyline::new(vec![
            [0.0, 0.0],
            [0.0, 2.0],
            [1.0, 1.0],
            [2.0, 2.0],
            [2.0, 0.0],
        ])
        .unwrap();
        let gaits: [&dyn Gait; 3] = [&f, &e, &p];
        for g in gaits {
            for t in [0.3, 2.0, 5.1] {
                let h = 1e-6;
                let (a, b, v) = (g.shape(t - h), g.shape(t + h), g.shape_velocity(t));
                for i in 0..2 {
                    assert!(((b[i] - a[i]) / (2.0 * h) - v[i]).abs() < 1e-6, "{g:?}");
                }
            }
        }
        assert!((signed_area(&e) + 3.0 * std::f64::consts::PI).abs() < 1e-10);
        assert!(
            (signed_area(&p) + 3.0).abs() < 1e-12,
            "non-convex polygon, clockwise"
        );
        assert_eq!(orientation(&Circle::new(2.0, 0.0).unwrap()), "clockwise");
        let c = Circle::new(3.0, 1.0).unwrap();
        let fc = Fourier::from_circle(&c, 2).unwrap();
        assert!((fc.shape(0.7)[0] - c.shape(0.7)[0]).abs() < 1e-12);
        assert!((fc.shape(0.7)[1] - c.shape(0.7)[1]).abs() < 1e-12);
        assert!(Polyline::new(vec![[0.0, 0.0], [1.0, 1.0]]).is_err());
    }

    #[test]
    fn rejects_offsets_beyond_the_amplitude() {
        assert!(Circle::new(2.0, 2.0).is_err());
        assert!(Circle::new(-1.0, 0.0).is_err());
    }
}
