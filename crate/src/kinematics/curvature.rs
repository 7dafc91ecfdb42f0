//! Curvature κ(s) of a resampled midline, and the wave length λ_s used to make it
//! non-dimensional (SI "Curvature measurements" of Rieser, Chong et al. 2024).
//!
//! κ is the derivative of the tangent angle θ along the arc length: θ is taken on each
//! chord (θ_{j+½} = atan2(Δy, Δx), unwrapped), and κ_j = (θ_{j+½} − θ_{j−½}) / ds_j with ds_j
//! the mean of the two chord lengths; the two end values are extrapolated linearly. For
//! points evenly spaced on a circle of radius R this gives 1/R to O(ds²/R²). Units: 1/(input
//! length unit); positive κ turns counter-clockwise (left) when walking head → tail.
//! Layout: `kappa[j]` at point j of the input, head (0) to tail (N−1).
//!
//! λ_s: the paper measures λ_s/2 as the arc length between adjacent zero crossings of κ;
//! [`ZeroCrossings`] accumulates those gaps over frames and gives λ_s = 2 × mean gap,
//! ignoring sign flickers smaller than a quarter of the frame's rms curvature; [`LambdaSMode`]
//! chooses between that, L/n and the user's value.

use std::f64::consts::PI;

/// Curvature at each point of a midline (≥ 3 points, no duplicate adjacent points).
pub fn curvature(points: &[[f64; 2]]) -> Vec<f64> {
    let mut kappa = Vec::with_capacity(points.len());
    Curvature::default().curvature(points, &mut kappa);
    kappa
}

/// [`curvature`] with its buffers (chord angles and lengths) kept from one midline to the next.
#[derive(Debug, Clone, Default)]
pub struct Curvature {
    theta: Vec<f64>,
    len: Vec<f64>,
}

impl Curvature {
    /// [`curvature`] of `points`, into `kappa` (replaced).
    pub fn curvature(&mut self, points: &[[f64; 2]], kappa: &mut Vec<f64>) {
        let n = points.len();
        kappa.clear();
        kappa.resize(n, 0.0);
        if n < 3 {
            return;
        }
        let (theta, len) = (&mut self.theta, &mut self.len);
        theta.clear();
        len.clear();
        for w in points.windows(2) {
            let (dx, dy) = (w[1][0] - w[0][0], w[1][1] - w[0][1]);
            theta.push(dy.atan2(dx));
            len.push((dx * dx + dy * dy).sqrt());
        }
        unwrap(theta);
        for j in 1..n - 1 {
            let ds = 0.5 * (len[j - 1] + len[j]);
            kappa[j] = if ds > 0.0 {
                (theta[j] - theta[j - 1]) / ds
            } else {
                0.0
            };
        }
        if n >= 4 {
            kappa[0] = 2.0 * kappa[1] - kappa[2];
            kappa[n - 1] = 2.0 * kappa[n - 2] - kappa[n - 3];
        } else {
            kappa[0] = kappa[1];
            kappa[n - 1] = kappa[1];
        }
    }
}

impl Curvature {
    /// Mean of the unwrapped chord angles (head to tail) of the last midline, rad.
    pub fn mean_chord_angle(&self) -> f64 {
        self.theta.iter().sum::<f64>() / self.theta.len().max(1) as f64
    }
}

/// Removes 2π jumps so that consecutive angles differ by less than π.
pub fn unwrap(angles: &mut [f64]) {
    for j in 1..angles.len() {
        let d = angles[j] - angles[j - 1];
        angles[j] -= (2.0 * PI) * ((d + PI) / (2.0 * PI)).floor();
    }
}

/// Fraction of rms(κ) that κ must pass on the far side of zero for a crossing to count.
pub const HYSTERESIS: f64 = 0.5;

/// How λ_s is found for each trial; read from its name (`auto`, `zero_crossings`, `waves`,
/// `user`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize)]
#[serde(try_from = "String")]
pub enum LambdaSMode {
    /// The user's λ_s if one is given, else [`LambdaSMode::ZeroCrossings`].
    Auto,
    /// 2 × the mean arc length between adjacent zero crossings of κ ([`ZeroCrossings`]), L/n
    /// for a trial without crossings.
    ZeroCrossings,
    /// L/n, with n the waves of mode 1's sine fit.
    Waves,
    /// The value the user gives.
    User,
}

impl LambdaSMode {
    /// Every choice with its name, in the order listed to users.
    pub const CHOICES: [(&'static str, LambdaSMode); 4] = [
        ("auto", LambdaSMode::Auto),
        ("zero_crossings", LambdaSMode::ZeroCrossings),
        ("waves", LambdaSMode::Waves),
        ("user", LambdaSMode::User),
    ];

    /// The mode [`LambdaSMode::Auto`] stands for, given whether the user gave a λ_s.
    pub fn resolve(self, user_value: bool) -> LambdaSMode {
        match self {
            LambdaSMode::Auto if user_value => LambdaSMode::User,
            LambdaSMode::Auto => LambdaSMode::ZeroCrossings,
            mode => mode,
        }
    }
}

impl TryFrom<String> for LambdaSMode {
    type Error = String;
    fn try_from(s: String) -> Result<LambdaSMode, String> {
        let found = LambdaSMode::CHOICES.iter().find(|c| c.0 == s);
        found.map(|c| c.1).ok_or_else(|| {
            let names = LambdaSMode::CHOICES.map(|c| c.0);
            format!("unknown mode `{s}` ({})", names.join(", "))
        })
    }
}

/// Accumulates arc lengths between adjacent zero crossings of κ(s) over many frames.
#[derive(Debug, Clone, Default)]
pub struct ZeroCrossings {
    sum: f64,
    count: usize,
}

impl ZeroCrossings {
    /// Adds one frame: `kappa` sampled at arc spacing `ds`.
    ///
    /// Noise makes κ flicker around zero and would add spurious pairs of close crossings,
    /// so a sign change only counts once κ has gone past ±`HYSTERESIS` × rms(κ) on the
    /// new side (a Schmitt trigger); the crossing is placed at the last raw zero before it.
    pub fn add(&mut self, kappa: &[f64], ds: f64) {
        let m = kappa.len();
        if m < 2 {
            return;
        }
        let rms = (kappa.iter().map(|k| k * k).sum::<f64>() / m as f64).sqrt();
        let eps = HYSTERESIS * rms;
        if eps.is_nan() || eps <= 0.0 {
            return;
        }
        let mut state = 0i8;
        let mut zero: Option<f64> = None;
        let mut last: Option<f64> = None;
        for j in 0..m {
            if j > 0 {
                let (a, b) = (kappa[j - 1], kappa[j]);
                if (a < 0.0) != (b < 0.0) && a != b {
                    zero = Some(ds * ((j - 1) as f64 + a / (a - b)));
                }
            }
            let k = kappa[j];
            let new = if k > eps {
                1
            } else if k < -eps {
                -1
            } else {
                state
            };
            if new != state {
                if state != 0 {
                    if let Some(z) = zero {
                        if let Some(p) = last {
                            self.sum += z - p;
                            self.count += 1;
                        }
                        last = Some(z);
                    }
                }
                state = new;
            }
        }
    }

    /// Merges another accumulator.
    pub fn merge(&mut self, other: &ZeroCrossings) {
        self.sum += other.sum;
        self.count += other.count;
    }

    /// Number of gaps between adjacent crossings seen so far.
    pub fn count(&self) -> usize {
        self.count
    }

    /// λ_s = 2 × mean gap, or `None` if no frame had two crossings.
    pub fn lambda_s(&self) -> Option<f64> {
        (self.count > 0).then(|| 2.0 * self.sum / self.count as f64)
    }
}
