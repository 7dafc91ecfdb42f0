//! Gait templates from the mode projections (paper: "the gait is approximated by a circle
//! of radius κ_mλ_s in the (w₁, w₂) plane", compared with Tables S1/S2).
//!
//! Cycles: the phase ψ = unwrap(atan2(w₂, w₁)) of each run of consecutive frames is cut
//! every time it has turned by 2π from the cycle start; the crossing time is interpolated
//! linearly between frames. Per cycle, a least-squares (Kåsa) circle through its (w₁, w₂)
//! gives the radius r = κ_mλ_s and the centre (x_c, y_c); ψ decreasing is clockwise (the
//! head-to-tail wave of the foundation convention). Periods are in seconds when every frame
//! has a time, else in frames. The density is a normalised 2-D histogram of (w₁, w₂), rows
//! indexed by w₁. All w are non-dimensional (serpenoid amplitudes, see [`crate::kinematics::pca`]).

use crate::kinematics::curvature::unwrap;
use nalgebra::{Matrix3, Vector3};

/// Mean and standard deviation (n − 1 denominator; 0 for one value).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MeanSd {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation.
    pub sd: f64,
}

impl MeanSd {
    /// Of a non-empty slice, else `None`.
    pub fn of(v: &[f64]) -> Option<MeanSd> {
        let n = v.len();
        if n == 0 {
            return None;
        }
        let mean = v.iter().sum::<f64>() / n as f64;
        let var = if n > 1 {
            v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64
        } else {
            0.0
        };
        Some(MeanSd {
            mean,
            sd: var.sqrt(),
        })
    }
}

/// One gait cycle.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Cycle {
    /// Trial name.
    pub trial: String,
    /// Frame number where the cycle starts (the frame just before the crossing).
    pub start_frame: f64,
    /// Frame number where it ends.
    pub end_frame: f64,
    /// Duration, in `period_unit`.
    pub period: f64,
    /// `s` or `frames`.
    pub period_unit: String,
    /// Circle radius κ_mλ_s.
    pub radius: f64,
    /// Circle centre along w₁.
    pub x_c: f64,
    /// Circle centre along w₂.
    pub y_c: f64,
    /// `clockwise` or `counter-clockwise`.
    pub direction: String,
}

/// Summary over all cycles of all trials.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Template {
    /// Number of cycles.
    pub cycles: usize,
    /// κ_mλ_s.
    pub radius: MeanSd,
    /// x_c.
    pub x_c: MeanSd,
    /// y_c.
    pub y_c: MeanSd,
    /// Period, in `period_unit` (cycles of the other unit are left out).
    pub period: MeanSd,
    /// `s` if any cycle is timed, else `frames`.
    pub period_unit: String,
    /// Clockwise cycles.
    pub clockwise: usize,
    /// Counter-clockwise cycles.
    pub counter_clockwise: usize,
}

/// Least-squares circle (Kåsa): returns (x_c, y_c, r), or `None` for < 3 or collinear points.
pub fn circle_fit(p: &[[f64; 2]]) -> Option<(f64, f64, f64)> {
    if p.len() < 3 {
        return None;
    }
    // Centre the points first so that the normal equations stay well conditioned.
    let m = p.len() as f64;
    let (mx, my) = p
        .iter()
        .fold((0.0, 0.0), |a, q| (a.0 + q[0] / m, a.1 + q[1] / m));
    let mut a = Matrix3::<f64>::zeros();
    let mut b = Vector3::<f64>::zeros();
    for q in p {
        let (x, y) = (q[0] - mx, q[1] - my);
        let row = Vector3::new(x, y, 1.0);
        a += row * row.transpose();
        b -= row * (x * x + y * y);
    }
    let s = a.lu().solve(&b)?;
    let (xc, yc) = (-s[0] / 2.0, -s[1] / 2.0);
    let r2 = xc * xc + yc * yc - s[2];
    (r2 > 0.0 && r2.is_finite()).then(|| (xc + mx, yc + my, r2.sqrt()))
}

/// Cuts one trial's projections into cycles. `frames`, `t` and `w` are per used frame.
pub fn segment_cycles(
    trial: &str,
    frames: &[f64],
    t: &[Option<f64>],
    w: &[[f64; 2]],
) -> Vec<Cycle> {
    let n = w.len();
    let mut out = Vec::new();
    if n < 3 {
        return out;
    }
    let mut steps: Vec<f64> = frames.windows(2).map(|p| p[1] - p[0]).collect();
    steps.sort_by(f64::total_cmp);
    let step = steps[steps.len() / 2];
    let timed = t.iter().all(Option::is_some);
    let time = |k: usize| {
        if timed {
            t[k].unwrap_or(frames[k])
        } else {
            frames[k]
        }
    };
    let mut start = 0;
    while start + 2 < n {
        // A run ends where frames were skipped.
        let mut end = start + 1;
        while end < n && frames[end] - frames[end - 1] <= 1.5 * step {
            end += 1;
        }
        let mut psi: Vec<f64> = w[start..end].iter().map(|q| q[1].atan2(q[0])).collect();
        unwrap(&mut psi);
        let (mut reference, mut k0, mut tau0) = (psi[0], 0, time(start));
        for k in 1..psi.len() {
            let turned = psi[k] - reference;
            if turned.abs() < 2.0 * std::f64::consts::PI {
                continue;
            }
            let level = reference + 2.0 * std::f64::consts::PI * turned.signum();
            let f = ((level - psi[k - 1]) / (psi[k] - psi[k - 1])).clamp(0.0, 1.0);
            let tau = time(start + k - 1) + f * (time(start + k) - time(start + k - 1));
            if let Some((x_c, y_c, radius)) = circle_fit(&w[start + k0..=start + k]) {
                out.push(Cycle {
                    trial: trial.to_string(),
                    start_frame: frames[start + k0],
                    end_frame: frames[start + k],
                    period: tau - tau0,
                    period_unit: if timed { "s" } else { "frames" }.to_string(),
                    radius,
                    x_c,
                    y_c,
                    direction: if turned < 0.0 {
                        "clockwise"
                    } else {
                        "counter-clockwise"
                    }
                    .to_string(),
                });
            }
            reference = level;
            k0 = k - 1;
            tau0 = tau;
        }
        start = end;
    }
    out
}

/// Mean ± sd over cycles; `None` without cycles.
pub fn summarise(cycles: &[Cycle]) -> Option<Template> {
    let unit = if cycles.iter().any(|c| c.period_unit == "s") {
        "s"
    } else {
        "frames"
    };
    let pick = |f: fn(&Cycle) -> f64| cycles.iter().map(f).collect::<Vec<_>>();
    let periods: Vec<f64> = cycles
        .iter()
        .filter(|c| c.period_unit == unit)
        .map(|c| c.period)
        .collect();
    let cw = cycles.iter().filter(|c| c.direction == "clockwise").count();
    Some(Template {
        cycles: cycles.len(),
        radius: MeanSd::of(&pick(|c| c.radius))?,
        x_c: MeanSd::of(&pick(|c| c.x_c))?,
        y_c: MeanSd::of(&pick(|c| c.y_c))?,
        period: MeanSd::of(&periods)?,
        period_unit: unit.to_string(),
        clockwise: cw,
        counter_clockwise: cycles.len() - cw,
    })
}

/// Probability density of (w₁, w₂) on an m × m grid.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Density {
    /// Cell centres along w₁ (row index).
    pub w1: Vec<f64>,
    /// Cell centres along w₂ (column index).
    pub w2: Vec<f64>,
    /// `density[i][j]` at (`w1[i]`, `w2[j]`); Σ density × cell area = 1.
    pub density: Vec<Vec<f64>>,
}

/// Histogram over the square ±1.05 max|w|, normalised to a probability density.
pub fn density(w: &[[f64; 2]], m: usize) -> Density {
    let range = 1.05
        * w.iter()
            .fold(0.0f64, |a, q| a.max(q[0].abs()).max(q[1].abs()))
            .max(1e-12);
    let h = 2.0 * range / m as f64;
    let axis: Vec<f64> = (0..m).map(|i| -range + (i as f64 + 0.5) * h).collect();
    let mut grid = vec![vec![0.0; m]; m];
    let cell = |v: f64| (((v + range) / h).floor().max(0.0) as usize).min(m - 1);
    for q in w {
        grid[cell(q[0])][cell(q[1])] += 1.0;
    }
    let norm = 1.0 / (w.len().max(1) as f64 * h * h);
    grid.iter_mut().flatten().for_each(|v| *v *= norm);
    Density {
        w1: axis.clone(),
        w2: axis,
        density: grid,
    }
}

/// Σ w_k × w_{k+1} (twice the swept signed area): < 0 for a clockwise path.
pub fn signed_area(w: &[[f64; 2]]) -> f64 {
    w.windows(2)
        .map(|p| p[0][0] * p[1][1] - p[0][1] * p[1][0])
        .sum()
}
