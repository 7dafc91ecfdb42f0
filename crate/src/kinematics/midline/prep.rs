//! Preprocessing of raw midlines before resampling: head-to-tail order, gap filling and
//! times. Layout as in [`super`]: `trial.frames[k].points[j]`, point j from the head.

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

/// Sets t = frame / fps on frames that have no time.
pub fn set_times(trial: &mut Trial, fps: f64) {
    for f in trial.frames.iter_mut().filter(|f| f.t.is_none()) {
        f.t = Some(f.frame / fps);
    }
}
