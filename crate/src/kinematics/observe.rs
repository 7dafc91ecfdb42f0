//! Observed locomotion: what the animal did, measured from midlines in the world frame, per
//! gait cycle (the quantity the paper's prediction is compared with, Tables S1/S2).
//!
//! - Pose of a frame: the mean body frame, as in the physics layer (centroid of the resampled
//!   midline with trapezoid weights, mean tangent angle pointing to the head), so that the
//!   observed net pose of a cycle is the quantity direct RFT and the height functions predict.
//! - Cycles: the phase ψ = atan2(w₂, w₁) of each run of consecutive frames is cut every 2π,
//!   as in `crate::kinematics::template`, at the interpolated fractional frame where ψ
//!   crosses the level; the pose there is interpolated linearly between the two frames.
//! - Per cycle: Δg = g(start)⁻¹ g(end) = (dx, dy, dθ) in the start's body frame, dx, dy in
//!   body lengths (the trial's median length L); displacement |Δ| = √(dx² + dy²) BL per cycle;
//!   rotation dθ rad; direction of travel atan2(dy, dx) against the body axis (0 = forward,
//!   towards the head); frequency f = 1 / period; wave speed along the body c = (λ_s / L) f
//!   (the wave advances one λ_s per cycle); speed V = |Δ| f; wave efficiency V / c and slip
//!   1 − V / c (Gray's slip: 1 for a wave travelling in place, 0 for no slip).
//! - Mean ± sd over all cycles of all trials, and per trial.
//! - Body-frame files: a file whose centroid and heading stay fixed in every frame (centred)
//!   or whose head point and head tangent stay fixed (head frame) holds no world motion; it is
//!   said so and no displacement is reported.
//!
//! Units: BL, rad; times in s when every frame has a time (from the file or `fps`), else in
//! frames.

use crate::kinematics::curvature::unwrap;
use crate::kinematics::report::TrialMotion;
use crate::kinematics::template::MeanSd;
use crate::se2::{compose, inverse};
use std::f64::consts::PI;

/// Relative size (of the body length) below which a motion is exactly none: rounding, not
/// an animal (a tracker's pixel is ≳ 10⁻³ L).
pub const STILL: f64 = 1e-9;
/// A centroid (or head) that stays within this many body lengths (and a heading within as
/// many rad) over the whole file is fixed: a body frame, centred by whatever centroid its
/// maker used (the plain mean of the points differs from the trapezoid one by ~0.5/N L), or
/// an animal that did not move.
pub const FIXED: f64 = 1e-2;

/// Mean, sd and count.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Stat {
    /// Mean.
    pub mean: f64,
    /// Sample sd (0 for one value).
    pub sd: f64,
    /// Values.
    pub n: usize,
}

impl Stat {
    /// Of `v`; `None` when empty or any value is not finite.
    pub fn of(v: &[f64]) -> Option<Stat> {
        if v.iter().any(|x| !x.is_finite()) {
            return None;
        }
        MeanSd::of(v).map(|m| Stat {
            mean: m.mean,
            sd: m.sd,
            n: v.len(),
        })
    }
}

/// One observed cycle.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ObservedCycle {
    /// Trial name.
    pub trial: String,
    /// Fractional frame number where the cycle starts and ends.
    pub start: f64,
    /// End.
    pub end: f64,
    /// Period, in `time_unit`.
    pub period: f64,
    /// Net pose in the start's body frame: forward, lateral (BL), rotation (rad).
    pub dx: f64,
    /// Lateral.
    pub dy: f64,
    /// Rotation.
    pub dtheta: f64,
    /// √(dx² + dy²), BL.
    pub displacement: f64,
    /// atan2(dy, dx), rad.
    pub travel_angle: f64,
    /// V, BL per time unit.
    pub speed: f64,
    /// c = (λ_s / L) / period, BL per time unit.
    pub wave_speed: f64,
    /// 1 − V / c.
    pub slip: f64,
}

/// Summary over cycles.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Observed {
    /// Cycles.
    pub cycles: usize,
    /// BL per cycle.
    pub displacement_per_cycle: Option<Stat>,
    /// Forward component dx, BL per cycle.
    pub forward_per_cycle: Option<Stat>,
    /// Lateral component dy, BL per cycle.
    pub lateral_per_cycle: Option<Stat>,
    /// rad per cycle.
    pub rotation_per_cycle: Option<Stat>,
    /// Direction of travel against the body axis, rad.
    pub travel_angle: Option<Stat>,
    /// 1 / period.
    pub frequency: Option<Stat>,
    /// BL per time unit.
    pub speed: Option<Stat>,
    /// BL per time unit.
    pub wave_speed: Option<Stat>,
    /// V / c.
    pub wave_efficiency: Option<Stat>,
    /// 1 − V / c.
    pub slip: Option<Stat>,
}

impl Observed {
    fn of(c: &[ObservedCycle]) -> Observed {
        let pick = |f: fn(&ObservedCycle) -> f64| Stat::of(&c.iter().map(f).collect::<Vec<_>>());
        Observed {
            cycles: c.len(),
            displacement_per_cycle: pick(|c| c.displacement),
            forward_per_cycle: pick(|c| c.dx),
            lateral_per_cycle: pick(|c| c.dy),
            rotation_per_cycle: pick(|c| c.dtheta),
            travel_angle: pick(|c| c.travel_angle),
            frequency: pick(|c| 1.0 / c.period),
            speed: pick(|c| c.speed),
            wave_speed: pick(|c| c.wave_speed),
            wave_efficiency: pick(|c| 1.0 - c.slip),
            slip: pick(|c| c.slip),
        }
    }
}

/// One trial's summary.
#[derive(Debug, Clone, serde::Serialize)]
pub struct TrialObserved {
    /// Trial name.
    pub trial: String,
    /// `world`, `centred` or `head-fixed` (see the module doc).
    pub frame: String,
    /// Median body length, file units.
    pub body_length: f64,
    /// λ_s / L.
    pub wave_length: f64,
    /// Its cycles' summary.
    #[serde(flatten)]
    pub observed: Observed,
}

/// What `observe` measures.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Motion {
    /// `world`, `body` (every trial centred or head-fixed) or `mixed`.
    pub frame: String,
    /// What the frame means for the values, when it is not `world`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// `s` or `frames`.
    pub time_unit: String,
    /// Summary over the cycles of the world-frame trials.
    #[serde(flatten)]
    pub observed: Observed,
    /// Per trial.
    pub trials: Vec<TrialObserved>,
    /// Every cycle.
    pub cycle_list: Vec<ObservedCycle>,
}

/// Within [`FIXED`] × L of the first in every frame?
fn fixed(v: impl Iterator<Item = [f64; 2]> + Clone, l: f64) -> bool {
    let first = v.clone().next();
    first.is_some_and(|a| {
        v.into_iter()
            .all(|b| (b[0] - a[0]).hypot(b[1] - a[1]) <= FIXED * l)
    })
}

fn classify(m: &TrialMotion, l: f64) -> &'static str {
    let angles_fixed = |a: &[f64]| {
        a.iter()
            .all(|t| (crate::kinematics::pca::wrap(t - a[0])).abs() <= FIXED)
    };
    let th: Vec<f64> = m.poses.iter().map(|p| p[2]).collect();
    if fixed(m.poses.iter().map(|p| [p[0], p[1]]), l) && angles_fixed(&th) {
        "centred"
    } else if fixed(m.heads.iter().copied(), l) {
        "head-fixed"
    } else {
        "world"
    }
}

/// Cycles of one trial: fractional cut positions (index space) of consecutive runs.
fn cuts(m: &TrialMotion) -> Vec<(f64, f64)> {
    let n = m.w.len();
    let mut out = Vec::new();
    if n < 3 {
        return out;
    }
    let mut steps: Vec<f64> = m.frames.windows(2).map(|p| p[1] - p[0]).collect();
    steps.sort_by(f64::total_cmp);
    let step = steps[steps.len() / 2];
    let mut start = 0;
    while start + 2 < n {
        let mut end = start + 1;
        while end < n && m.frames[end] - m.frames[end - 1] <= 1.5 * step {
            end += 1;
        }
        let mut psi: Vec<f64> = m.w[start..end].iter().map(|q| q[1].atan2(q[0])).collect();
        unwrap(&mut psi);
        let (mut reference, mut from) = (psi[0], start as f64);
        for k in 1..psi.len() {
            let turned = psi[k] - reference;
            if turned.abs() < 2.0 * PI {
                continue;
            }
            let level = reference + 2.0 * PI * turned.signum();
            let f = ((level - psi[k - 1]) / (psi[k] - psi[k - 1])).clamp(0.0, 1.0);
            let at = (start + k - 1) as f64 + f;
            out.push((from, at));
            reference = level;
            from = at;
        }
        start = end;
    }
    out
}

/// Linear interpolation of a per-frame sequence at fractional index `x`.
fn lerp<const D: usize>(v: &[[f64; D]], x: f64) -> [f64; D] {
    let i = (x.floor() as usize).min(v.len() - 1);
    let j = (i + 1).min(v.len() - 1);
    let f = x - i as f64;
    std::array::from_fn(|d| v[i][d] + f * (v[j][d] - v[i][d]))
}

/// Measures the motion of every trial.
pub fn observe(motions: &[TrialMotion]) -> Motion {
    let timed = motions.iter().all(|m| m.t.iter().all(Option::is_some));
    let mut trials = Vec::new();
    let mut all = Vec::new();
    for m in motions.iter().filter(|m| m.poses.len() >= 3) {
        let mut lengths = m.lengths.clone();
        let l = crate::kinematics::pooling::median(&mut lengths);
        let frame = classify(m, l);
        let mut poses = m.poses.clone();
        let mut th: Vec<f64> = poses.iter().map(|p| p[2]).collect();
        unwrap(&mut th);
        poses.iter_mut().zip(&th).for_each(|(p, t)| p[2] = *t);
        let time: Vec<[f64; 1]> = (0..poses.len())
            .map(|k| {
                [if timed {
                    m.t[k].unwrap_or(m.frames[k])
                } else {
                    m.frames[k]
                }]
            })
            .collect();
        let frames: Vec<[f64; 1]> = m.frames.iter().map(|&f| [f]).collect();
        let wave_length = m.lambda_s / l;
        let cycles: Vec<ObservedCycle> = if frame == "world" {
            cuts(m)
                .into_iter()
                .map(|(a, b)| {
                    let d = compose(inverse(lerp(&poses, a)), lerp(&poses, b));
                    let (dx, dy) = (d[0] / l, d[1] / l);
                    let period = lerp(&time, b)[0] - lerp(&time, a)[0];
                    let displacement = dx.hypot(dy);
                    let wave_speed = wave_length / period;
                    ObservedCycle {
                        trial: m.trial.clone(),
                        start: lerp(&frames, a)[0],
                        end: lerp(&frames, b)[0],
                        period,
                        dx,
                        dy,
                        dtheta: d[2],
                        displacement,
                        travel_angle: dy.atan2(dx),
                        speed: displacement / period,
                        wave_speed,
                        slip: 1.0 - displacement / wave_length,
                    }
                })
                .collect()
        } else {
            Vec::new()
        };
        trials.push(TrialObserved {
            trial: m.trial.clone(),
            frame: frame.into(),
            body_length: l,
            wave_length,
            observed: Observed::of(&cycles),
        });
        all.extend(cycles);
    }
    let world = trials.iter().filter(|t| t.frame == "world").count();
    let (frame, note) = match world {
        _ if trials.is_empty() => ("none", Some("no trial has 3 or more used frames".to_string())),
        w if w == trials.len() => ("world", None),
        0 => ("body", Some("the midlines are in a body frame (centred, or with the head fixed, in every frame): they hold no motion through the world, so no displacement is reported".to_string())),
        _ => ("mixed", Some("some trials are in a body frame and hold no motion; the values are from the world-frame trials".to_string())),
    };
    let still = !all.is_empty()
        && all
            .iter()
            .all(|c| c.displacement <= STILL && c.dtheta.abs() <= STILL);
    let note = note.or_else(|| {
        still.then(|| "no net motion in any cycle: a wave travelling in place (slip 1), or midlines re-centred once per cycle".to_string())
    });
    Motion {
        frame: frame.into(),
        note,
        time_unit: if timed { "s" } else { "frames" }.into(),
        observed: Observed::of(&all),
        trials,
        cycle_list: all,
    }
}

/// The measured template: what the prediction is run with.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct Measured {
    /// n, waves on the body (sine fit of mode 1).
    pub waves: f64,
    /// κ_mλ_s (mean circle radius over cycles).
    pub amplitude: f64,
    /// x_c (mean circle centre along w₁).
    pub offset: f64,
    /// Template cycles.
    pub cycles: usize,
}

/// The `observe` command's result.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ObserveReport {
    /// Frames used.
    pub frames_used: usize,
    /// Trials.
    pub trials_used: usize,
    /// Median body length, file units.
    pub body_length: f64,
    /// The files' length unit (`null` when they name none or differ).
    pub length_unit: Option<String>,
    /// λ_s / L.
    pub wave_length: f64,
    /// The gait template of the PCA (`null` without a full cycle).
    pub template: Option<Measured>,
    /// Variance fraction of the two modes.
    pub two_modes: f64,
    /// The smoothing the PCA used.
    pub smoothing: crate::kinematics::smoothing::SmoothingReport,
    /// The observed motion.
    #[serde(flatten)]
    pub motion: Motion,
    /// Re in water (`crate::kinematics::reynolds`): files with a length unit and times only.
    pub reynolds: Option<crate::kinematics::reynolds::Reynolds>,
    /// The PCA's plausibility warnings, then the Reynolds number's note.
    pub warnings: Vec<String>,
}

/// Runs `observe` on files read by [`crate::kinematics::Inputs`].
pub fn observe_inputs(
    inputs: crate::kinematics::Inputs,
    opts: &crate::kinematics::PcaOptions,
) -> crate::Result<ObserveReport> {
    let opts = crate::kinematics::PcaOptions {
        include_template: true,
        ..opts.clone()
    };
    let (names, trials, facts) = inputs.finish()?;
    let (pca, motions) =
        crate::kinematics::report::analyze_motion(trials, &facts, &opts, &names.join(", "))?;
    Ok(report(pca, &motions))
}

/// Runs `observe` on `(file name, bytes)` pairs.
pub fn observe_files<B: AsRef<[u8]>>(
    files: &[(String, B)],
    opts: &crate::kinematics::PcaOptions,
) -> crate::Result<ObserveReport> {
    if files.is_empty() {
        return Err(crate::Error::param("files", "no input file"));
    }
    observe_inputs(crate::kinematics::Inputs::whole(files, opts)?, opts)
}

fn report(pca: crate::kinematics::PcaReport, motions: &[TrialMotion]) -> ObserveReport {
    let template = pca.template.flatten().map(|t| Measured {
        waves: pca.fit[0].waves,
        amplitude: t.radius.mean,
        offset: t.x_c.mean,
        cycles: t.cycles,
    });
    let motion = observe(motions);
    let unit = pca.sources.first().and_then(|s| s.units.clone());
    let unit = unit.filter(|u| pca.sources.iter().all(|s| s.units.as_ref() == Some(u)));
    let reynolds = match (&unit, &motion.observed.speed) {
        (Some(u), Some(v)) if motion.time_unit == "s" => {
            crate::kinematics::reynolds::reynolds(v.mean, pca.body_length, u)
        }
        _ => None,
    };
    let mut warnings = pca.warnings;
    warnings.extend(reynolds.as_ref().and_then(|r| r.note.clone()));
    ObserveReport {
        frames_used: pca.frames_used,
        trials_used: pca.trials,
        body_length: pca.body_length,
        length_unit: unit,
        wave_length: pca.lambda_s / pca.body_length,
        template,
        two_modes: pca.variance_fraction.iter().take(2).sum(),
        smoothing: pca.smoothing,
        motion,
        reynolds,
        warnings,
    }
}
