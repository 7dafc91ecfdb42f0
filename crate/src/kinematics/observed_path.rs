//! The observed gait: the data's cycle-averaged trajectory in shape space (w₁, w₂), the path
//! the animal actually drew, to integrate over the height functions like any other gait.
//!
//! From the `pca` report's projections (per trial, w at every used frame with its frame
//! number) and cycles (per cycle, its trial and its start and end frame, cut as in
//! [`crate::kinematics::template`]): every cycle is resampled at [`PHASES`] equally spaced
//! phases φ_k = k / PHASES of its frame span (linear interpolation in the frame number), shifted
//! so that it starts at its highest w₂ (the serpenoid's t = 0 point (x_c, y_c + ρ), since
//! trials start their cycles at different phases), and the cycles are averaged phase by phase:
//! mean and sample sd of w₁ and w₂ at each phase ([`MeanSd`]).
//!
//! Units: w dimensionless (κλ_s), frames in the file's frame numbers. Layout: `points[k]` and
//! `sd[k]` are (w₁, w₂) at phase k, the first the highest-w₂ point; the path is closed (the
//! last point joins the first).

use crate::kinematics::report::Projection;
use crate::kinematics::template::{Cycle, MeanSd};
use serde::{Deserialize, Serialize};

/// Phases per cycle of the averaged path.
pub const PHASES: usize = 64;

/// Where a cycle lies in its trial's projection.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct CycleSpan {
    /// Trial name (a `Projection::trial`).
    pub trial: String,
    /// Fractional frame number where the cycle starts.
    pub start_frame: f64,
    /// Where it ends.
    pub end_frame: f64,
}

impl From<&Cycle> for CycleSpan {
    fn from(c: &Cycle) -> Self {
        CycleSpan {
            trial: c.trial.clone(),
            start_frame: c.start_frame,
            end_frame: c.end_frame,
        }
    }
}

/// The cycle-averaged path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObservedPath {
    /// Mean (w₁, w₂) at each phase.
    pub points: Vec<[f64; 2]>,
    /// Sample sd of w₁ and w₂ at each phase (0 for one cycle).
    pub sd: Vec<[f64; 2]>,
    /// Cycles averaged.
    pub cycles: usize,
}

/// (w₁, w₂) of `p` at the fractional frame number `f`, linear between the frames around it;
/// `None` outside the projection's frames or where it has fewer than two modes.
fn at(p: &Projection, f: f64) -> Option<[f64; 2]> {
    let hi = p.frame.iter().position(|&x| x >= f)?;
    let w = |k: usize| p.w.get(k).filter(|w| w.len() >= 2).map(|w| [w[0], w[1]]);
    if p.frame[hi] == f {
        return w(hi);
    }
    if hi == 0 {
        return None;
    }
    let (lo, a, b) = (hi - 1, w(hi - 1)?, w(hi)?);
    let u = (f - p.frame[lo]) / (p.frame[hi] - p.frame[lo]);
    Some([0, 1].map(|c| a[c] + u * (b[c] - a[c])))
}

/// One cycle at the [`PHASES`] phases, starting at its highest w₂; `None` when a phase falls
/// outside its trial's frames.
fn resampled(p: &Projection, c: &CycleSpan) -> Option<Vec<[f64; 2]>> {
    let span = c.end_frame - c.start_frame;
    let pts = (0..PHASES)
        .map(|k| at(p, c.start_frame + (k as f64 / PHASES as f64) * span))
        .collect::<Option<Vec<_>>>()?;
    let top = (1..PHASES).fold(0, |best, k| if pts[k][1] > pts[best][1] { k } else { best });
    Some((0..PHASES).map(|k| pts[(top + k) % PHASES]).collect())
}

/// The average of `cycles` over their trials' `projections`, or `None` without a cycle that
/// lies wholly inside its trial's frames (cycles of unknown trials are skipped).
pub fn observed_path(projections: &[Projection], cycles: &[CycleSpan]) -> Option<ObservedPath> {
    let shifted: Vec<Vec<[f64; 2]>> = cycles
        .iter()
        .filter_map(|c| {
            let p = projections.iter().rev().find(|p| p.trial == c.trial)?;
            resampled(p, c)
        })
        .collect();
    if shifted.is_empty() {
        return None;
    }
    let stat = |k: usize, c: usize| {
        let v: Vec<f64> = shifted.iter().map(|pts| pts[k][c]).collect();
        MeanSd::of(&v)
    };
    let mut points = Vec::with_capacity(PHASES);
    let mut sd = Vec::with_capacity(PHASES);
    for k in 0..PHASES {
        let (a, b) = (stat(k, 0)?, stat(k, 1)?);
        points.push([a.mean, b.mean]);
        sd.push([a.sd, b.sd]);
    }
    Some(ObservedPath {
        points,
        sd,
        cycles: shifted.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::TAU;

    /// Frames per cycle: a multiple of [`PHASES`], so every phase falls on a frame and the
    /// resampling reads the circle exactly.
    const PERIOD: f64 = 64.0;
    const CENTRE: [f64; 2] = [1.5, -0.5];

    /// A trial drawing the circle of radius `rho` about [`CENTRE`], at its top (highest w₂)
    /// at frame 0, for `cycles` cycles (a third mode the averaging ignores).
    fn circle(trial: &str, rho: f64, cycles: usize) -> Projection {
        let frames: Vec<f64> = (0..=(cycles * PERIOD as usize)).map(|f| f as f64).collect();
        let w = frames
            .iter()
            .map(|f| {
                let phi = TAU * f / PERIOD;
                vec![
                    CENTRE[0] + rho * phi.sin(),
                    CENTRE[1] + rho * phi.cos(),
                    7.0,
                ]
            })
            .collect();
        Projection {
            trial: trial.into(),
            t: vec![None; frames.len()],
            frame: frames,
            w,
        }
    }

    fn span(trial: &str, start: f64) -> CycleSpan {
        CycleSpan {
            trial: trial.into(),
            start_frame: start,
            end_frame: start + PERIOD,
        }
    }

    #[test]
    fn two_circles_average_to_the_mean_circle_with_the_sample_sd() {
        // Radii 2 and 4, the second cycle cut a quarter period after its top: once both start
        // at their top, phase k of each is the circle at φ = 2πk/64, so the mean is the circle
        // of radius 3 and the sd of the two values ρ·(sin φ, cos φ) is |4 − 2|·(|sin φ|, |cos φ|)/√2.
        let p = [circle("a", 2.0, 1), circle("b", 4.0, 2)];
        let path = observed_path(&p, &[span("a", 0.0), span("b", 16.0)]).unwrap();
        assert_eq!(path.cycles, 2);
        assert_eq!(path.points.len(), PHASES);
        for k in 0..PHASES {
            let phi = TAU * k as f64 / PHASES as f64;
            // Tolerance: rounding of sin/cos near 2π (a few ulps of ρ).
            assert_relative_eq!(
                path.points[k][0],
                CENTRE[0] + 3.0 * phi.sin(),
                epsilon = 1e-12
            );
            assert_relative_eq!(
                path.points[k][1],
                CENTRE[1] + 3.0 * phi.cos(),
                epsilon = 1e-12
            );
            let sd = 2.0 / 2f64.sqrt();
            assert_relative_eq!(path.sd[k][0], sd * phi.sin().abs(), epsilon = 1e-12);
            assert_relative_eq!(path.sd[k][1], sd * phi.cos().abs(), epsilon = 1e-12);
        }
    }

    #[test]
    fn one_cycle_is_its_own_mean_with_zero_sd() {
        let p = [circle("a", 2.0, 1)];
        let path = observed_path(&p, &[span("a", 0.0)]).unwrap();
        assert_eq!(path.cycles, 1);
        assert_eq!(path.points[0], [CENTRE[0], CENTRE[1] + 2.0]);
        assert!(path.sd.iter().all(|s| *s == [0.0, 0.0]));
    }

    #[test]
    fn between_frames_the_path_is_linear_in_the_frame_number() {
        // w linear in the frame number is read exactly at any fractional frame.
        let p = Projection {
            trial: "a".into(),
            frame: vec![0.0, 2.0, 4.0],
            t: vec![None; 3],
            w: vec![vec![0.0, 0.0], vec![2.0, -4.0], vec![4.0, -8.0]],
        };
        assert_eq!(at(&p, 1.0), Some([1.0, -2.0]));
        assert_eq!(at(&p, 3.5), Some([3.5, -7.0]));
        assert_eq!(at(&p, 4.0), Some([4.0, -8.0]));
        assert_eq!(at(&p, -0.5), None);
        assert_eq!(at(&p, 4.5), None);
    }

    #[test]
    fn cycles_outside_their_trial_or_of_unknown_trials_are_skipped() {
        // Phases run from the start to one step before the end: a cycle starting 1.5 frames
        // in reads its last phase at frame 64.5, past the trial's last frame 64.
        let p = [circle("a", 2.0, 1)];
        assert_eq!(observed_path(&p, &[span("a", 1.5)]), None);
        assert_eq!(observed_path(&p, &[span("b", 0.0)]), None);
        assert_eq!(observed_path(&p, &[]), None);
        let one = observed_path(&p, &[span("a", 0.0), span("a", 1.5), span("c", 0.0)]).unwrap();
        assert_eq!(one.cycles, 1);
        // A projection with one mode, or with fewer w rows than frames, has no path.
        let mut short = circle("a", 2.0, 1);
        short.w.iter_mut().for_each(|w| w.truncate(1));
        assert_eq!(observed_path(&[short], &[span("a", 0.0)]), None);
        let mut cut = circle("a", 2.0, 1);
        cut.w.truncate(10);
        assert_eq!(observed_path(&[cut], &[span("a", 0.0)]), None);
    }
}
