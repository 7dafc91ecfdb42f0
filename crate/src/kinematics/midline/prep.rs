//! Preprocessing of raw midlines before resampling: head-to-tail order, gap filling in time,
//! bridging of single missing points along the body, and times. Layout as in [`super`]: `trial.frames[k].points[j]`, point j from the head.

use super::Trial;

/// Which end of the point list is the head; read from its name (`first`, `last`, `auto`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize)]
#[serde(try_from = "String")]
pub enum Head {
    /// The first point (all readers' convention).
    First,
    /// The last point: the list is reversed.
    Last,
    /// Per trial, the end that leads the motion: the sign of Σ (centroid velocity) ·
    /// (first point − last point) over consecutive complete frames.
    Auto,
}

impl Head {
    /// Every choice with its name, in the order listed to users.
    pub const CHOICES: [(&'static str, Head); 3] = [
        ("first", Head::First),
        ("last", Head::Last),
        ("auto", Head::Auto),
    ];

    /// Parses `first`, `last` or `auto`.
    pub fn parse(s: &str) -> Option<Head> {
        Head::CHOICES.iter().find(|c| c.0 == s).map(|c| c.1)
    }
}

impl TryFrom<String> for Head {
    type Error = String;
    fn try_from(s: String) -> Result<Head, String> {
        Head::parse(&s).ok_or_else(|| {
            let names = Head::CHOICES.map(|c| c.0);
            format!("`{s}` is not {}", crate::error::alternatives(&names))
        })
    }
}

fn complete(points: &[Option<[f64; 2]>]) -> Option<Vec<[f64; 2]>> {
    if points.is_empty() {
        return None;
    }
    points.iter().copied().collect()
}

/// Orders the points of every frame head to tail; returns true if the trial was reversed.
pub fn orient(trial: &mut Trial, head: Head) -> bool {
    let reverse = match head {
        Head::First => false,
        Head::Last => true,
        Head::Auto => {
            let mut score = 0.0;
            let mut prev: Option<[f64; 2]> = None;
            for f in &trial.frames {
                let Some(p) = complete(&f.points) else {
                    prev = None;
                    continue;
                };
                let m = p.len() as f64;
                let c = p
                    .iter()
                    .fold([0.0, 0.0], |a, q| [a[0] + q[0] / m, a[1] + q[1] / m]);
                if let Some(c0) = prev {
                    let d = [p[0][0] - p[p.len() - 1][0], p[0][1] - p[p.len() - 1][1]];
                    score += (c[0] - c0[0]) * d[0] + (c[1] - c0[1]) * d[1];
                }
                prev = Some(c);
            }
            score < 0.0
        }
    };
    if reverse {
        trial.frames.iter_mut().for_each(|f| f.points.reverse());
    }
    reverse
}

/// Fills runs of at most `max_gap` missing frames of each point by linear interpolation
/// in time (frame number when there is no time), between the present values on both sides.
/// Returns the number of point values filled.
pub fn fill_gaps(trial: &mut Trial, max_gap: usize) -> usize {
    let n = trial
        .frames
        .iter()
        .map(|f| f.points.len())
        .max()
        .unwrap_or(0);
    if max_gap == 0 || n == 0 {
        return 0;
    }
    for f in trial.frames.iter_mut().filter(|f| f.points.is_empty()) {
        f.points = vec![None; n];
    }
    let time: Vec<f64> = trial
        .frames
        .iter()
        .map(|f| f.t.unwrap_or(f.frame))
        .collect();
    let mut filled = 0;
    for j in 0..n {
        let mut last: Option<usize> = None;
        for k in 0..trial.frames.len() {
            if trial.frames[k].points.get(j).copied().flatten().is_none() {
                continue;
            }
            if let Some(a) = last {
                let gap = k - a - 1;
                if (1..=max_gap).contains(&gap) {
                    let (pa, pb) = (trial.frames[a].points[j], trial.frames[k].points[j]);
                    let (Some(pa), Some(pb)) = (pa, pb) else {
                        continue;
                    };
                    let span = time[k] - time[a];
                    for i in a + 1..k {
                        let w = if span.abs() > 0.0 {
                            (time[i] - time[a]) / span
                        } else {
                            0.5
                        };
                        if let Some(slot) = trial.frames[i].points.get_mut(j) {
                            *slot =
                                Some([pa[0] + w * (pb[0] - pa[0]), pa[1] + w * (pb[1] - pa[1])]);
                            filled += 1;
                        }
                    }
                }
            }
            last = Some(k);
        }
    }
    filled
}

/// Points filled by [`bridge`], and the frames that had one.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Bridged {
    /// Points filled.
    pub points: usize,
    /// Frames with at least one filled point.
    pub frames: usize,
}

/// Fills each missing interior point whose two neighbours along the body are present with
/// their midpoint, so that a frame with one low-likelihood body part still enters the PCA.
/// A frame is bridged whole or not at all: only frames whose every gap is such a point, so
/// the count is of points in frames that become complete.
///
/// Only single points: resampling follows the chord between present points, and a chord of
/// length h departs from a body of curvature κ by its sagitta κh²/8. One missing point
/// doubles h (4× the sagitta of the frame's own spacing); a run of k missing points gives
/// (k + 1)², so longer runs, and missing end points (which would shorten the body), leave the
/// frame out as before. `fill_gaps` (in time) runs first and sees the real points only.
pub fn bridge(trial: &mut Trial) -> Bridged {
    let mut out = Bridged::default();
    for f in &mut trial.frames {
        let p = &mut f.points;
        let m = p.len();
        let isolated = |j: usize| j > 0 && j + 1 < m && p[j - 1].is_some() && p[j + 1].is_some();
        let gaps = p.iter().filter(|q| q.is_none()).count();
        if gaps == 0 || !(0..m).all(|j| p[j].is_some() || isolated(j)) {
            continue;
        }
        for j in 1..m.saturating_sub(1) {
            if let (Some(a), None, Some(b)) = (p[j - 1], p[j], p[j + 1]) {
                p[j] = Some([(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]);
            }
        }
        out.points += gaps;
        out.frames += 1;
    }
    out
}

/// Sets t = frame / fps on frames that have no time.
pub fn set_times(trial: &mut Trial, fps: f64) {
    for f in trial.frames.iter_mut().filter(|f| f.t.is_none()) {
        f.t = Some(f.frame / fps);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::midline::RawFrame;

    fn trial(frames: Vec<Vec<Option<[f64; 2]>>>) -> Trial {
        Trial {
            file: "t".into(),
            name: "t".into(),
            frames: frames
                .into_iter()
                .enumerate()
                .map(|(k, points)| RawFrame {
                    frame: k as f64,
                    t: None,
                    line: k + 1,
                    points,
                })
                .collect(),
        }
    }

    #[test]
    fn a_single_interior_gap_is_the_midpoint_of_its_neighbours() {
        let mut t = trial(vec![vec![
            Some([0.0, 0.0]),
            None,
            Some([2.0, 4.0]),
            Some([3.0, 4.0]),
        ]]);
        assert_eq!(
            bridge(&mut t),
            Bridged {
                points: 1,
                frames: 1
            }
        );
        assert_eq!(t.frames[0].points[1], Some([1.0, 2.0]));
    }

    #[test]
    fn runs_and_missing_ends_stay_missing() {
        let p = Some([1.0, 1.0]);
        let run = vec![p, None, None, p, p];
        let ends = vec![None, p, p, p, None];
        // A single gap beside a missing end stays too: the frame would not become complete.
        let both = vec![p, None, p, p, None];
        let mut t = trial(vec![run.clone(), ends.clone(), both.clone()]);
        assert_eq!(bridge(&mut t), Bridged::default());
        assert_eq!(t.frames[0].points, run);
        assert_eq!(t.frames[1].points, ends);
        assert_eq!(t.frames[2].points, both);
    }

    #[test]
    fn two_separate_gaps_in_one_frame_count_once_as_a_frame() {
        let p = Some([1.0, 1.0]);
        let q = Some([3.0, 1.0]);
        let mut t = trial(vec![vec![p, None, q, None, p], vec![]]);
        assert_eq!(
            bridge(&mut t),
            Bridged {
                points: 2,
                frames: 1
            }
        );
        assert_eq!(
            t.frames[0].points,
            vec![p, Some([2.0, 1.0]), q, Some([2.0, 1.0]), p]
        );
    }
}
