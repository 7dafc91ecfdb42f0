//! Direct RFT in the world frame, written out as midlines: closure data with a known answer.
//!
//! One cycle of ġ = g ξ is integrated by [`simulate`] (RKMK4, `substeps` steps per frame);
//! since ξ depends on the shape only and the gait is periodic, cycle c starts at the pose
//! g(T)^c and g(cT + t) = g(T)^c · g(t). The backbone at shape α(t) (in the swimmer's body
//! frame, [`crate::physics::body`]) is placed by x_world = h · g(t) · x_body, h the initial
//! pose (heading θ₀, origin at 0). Gaussian noise of sd `noise` BL may be added to every
//! coordinate (splitmix64 + Box–Muller, reproducible from `seed`).
//! Units: BL and rad; times t_k = k / fps s with `frames_per_cycle` frames per cycle, so the
//! frequency is fps / frames_per_cycle Hz. Output: the `geophase-midlines/1` JSON that
//! [`crate::kinematics::midline`] reads, one trial, frames head first.

use crate::error::{
    require_finite, require_non_negative, require_positive, require_range, Error, Result,
};
use crate::kinematics::synthetic::SplitMix;
use crate::physics::model::Swimmer;
use crate::physics::simulate::{simulate, STEPS};
use crate::physics::solve::SolverStats;
use crate::se2::compose;
use crate::shape::gait::{Circle, Gait};

/// Options of the export.
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(default)]
pub struct WorldOptions {
    /// Gait cycles.
    pub cycles: usize,
    /// Frames per cycle.
    pub frames_per_cycle: usize,
    /// RK steps between two frames.
    pub substeps: usize,
    /// Frame rate (Hz) written to the file.
    pub fps: f64,
    /// Initial heading θ₀ of the body frame (rad).
    pub heading: f64,
    /// Gaussian position noise, sd in BL.
    pub noise: f64,
    /// Seed of the noise.
    pub seed: u64,
}

impl Default for WorldOptions {
    fn default() -> Self {
        WorldOptions {
            cycles: 3,
            frames_per_cycle: 50,
            substeps: 4,
            fps: 50.0,
            heading: 0.0,
            noise: 0.0,
            seed: 1,
        }
    }
}

/// Most points (frames × backbone nodes) of one export. The document takes up to 48 bytes
/// of text per point beside the 16 of the frames, so 5·10⁶ points (e.g. 3 cycles of 16 500
/// frames of the default 101 nodes) stay under 330 MB of wasm memory and a 240 MB string,
/// below V8's 512 MiB string limit; 10⁶ frames of 101 nodes ran the wasm out of memory.
pub const MAX_POINTS: usize = 5_000_000;

/// The midlines of a world-frame run.
#[derive(Debug, Clone)]
pub struct WorldRun {
    /// `frames[k][j]` = (x, y) of node j (head = 0) at frame k, BL.
    pub frames: Vec<Vec<[f64; 2]>>,
    /// Time of each frame, s.
    pub t: Vec<f64>,
    /// Net pose per cycle (dx, dy, dθ) in the body frame at the cycle's start.
    pub net: [f64; 3],
    /// Body-velocity solves.
    pub stats: SolverStats,
}

/// Accepted gait cycles of one run.
pub const CYCLES: (usize, usize) = (1, 10_000);
/// Accepted frames per cycle.
pub const FRAMES_PER_CYCLE: (usize, usize) = (4, 100_000);
/// Accepted RK steps between two frames.
pub const SUBSTEPS: (usize, usize) = (1, 1000);

fn check(o: &WorldOptions) -> Result<()> {
    require_range("cycles", o.cycles, CYCLES.0, CYCLES.1)?;
    require_range(
        "frames_per_cycle",
        o.frames_per_cycle,
        FRAMES_PER_CYCLE.0,
        FRAMES_PER_CYCLE.1,
    )?;
    require_range("substeps", o.substeps, SUBSTEPS.0, SUBSTEPS.1)?;
    require_positive("fps", o.fps)?;
    require_finite("heading", o.heading)?;
    require_non_negative("noise", o.noise)?;
    if o.noise > 1.0 {
        return Err(Error::param(
            "noise",
            format!("must be ≤ 1 body length, got {}", o.noise),
        ));
    }
    let steps = o.frames_per_cycle * o.substeps;
    if steps > STEPS.1 {
        return Err(Error::param(
            "substeps",
            format!(
                "frames_per_cycle × substeps must be ≤ {} RK steps per cycle",
                STEPS.1
            ),
        ));
    }
    Ok(())
}

/// Runs the circle gait (`amplitude`, `offset`) of `swimmer` for `o.cycles` cycles.
pub fn world_midlines(
    swimmer: &Swimmer,
    amplitude: f64,
    offset: f64,
    o: &WorldOptions,
) -> Result<WorldRun> {
    check(o)?;
    let gait = Circle::new(amplitude, offset)?;
    let nodes = swimmer.posture(gait.shape(0.0))?.pos.len();
    let points = o.cycles * o.frames_per_cycle * nodes;
    if points > MAX_POINTS {
        return Err(Error::param(
            "cycles",
            format!(
                "{} cycles of {} frames of {nodes} body points are {points} points, more than \
                 the {MAX_POINTS} one export holds (about 240 MB of text): fewer cycles or \
                 frames per cycle",
                o.cycles, o.frames_per_cycle
            ),
        ));
    }
    let steps = o.frames_per_cycle * o.substeps;
    let mut stats = SolverStats::default();
    let trajectory = simulate(swimmer, &gait, steps, &mut stats)?;
    let h = gait.period() / o.frames_per_cycle as f64;
    let postures: Vec<Vec<[f64; 2]>> = (0..o.frames_per_cycle)
        .map(|k| swimmer.posture(gait.shape(k as f64 * h)).map(|p| p.pos))
        .collect::<Result<_>>()?;
    let mut rng = SplitMix::new(o.seed);
    let mut start = [0.0, 0.0, o.heading];
    let (mut frames, mut t) = (Vec::new(), Vec::new());
    for c in 0..o.cycles {
        for (k, posture) in postures.iter().enumerate() {
            let g = compose(start, trajectory.poses[k * o.substeps]);
            let pts = posture
                .iter()
                .map(|p| {
                    let w = compose(g, [p[0], p[1], 0.0]);
                    if o.noise > 0.0 {
                        [w[0] + o.noise * rng.normal(), w[1] + o.noise * rng.normal()]
                    } else {
                        [w[0], w[1]]
                    }
                })
                .collect();
            frames.push(pts);
            t.push((c * o.frames_per_cycle + k) as f64 / o.fps);
        }
        start = compose(start, trajectory.net);
    }
    Ok(WorldRun {
        frames,
        t,
        net: trajectory.net,
        stats,
    })
}

impl WorldRun {
    /// The run as a `geophase-midlines/1` document (units `BL`, the frame rate and times).
    pub fn to_json(&self, fps: f64, name: &str) -> String {
        let mut out = String::with_capacity(
            self.frames.len() * self.frames.first().map_or(0, Vec::len) * 48 + 256,
        );
        out.push_str(&format!(
            "{{\"format\":\"{}\",\"units\":\"BL\",\"fps\":{},\"trials\":[{{\"name\":{},\"t\":[",
            crate::kinematics::midline::json::FORMAT,
            fps,
            serde_json::Value::from(name)
        ));
        for (k, t) in self.t.iter().enumerate() {
            out.push_str(if k > 0 { "," } else { "" });
            out.push_str(&format!("{t}"));
        }
        out.push_str("],\"frames\":[");
        for (k, f) in self.frames.iter().enumerate() {
            out.push_str(if k > 0 { ",[" } else { "[" });
            for (j, p) in f.iter().enumerate() {
                out.push_str(&format!(
                    "{}[{},{}]",
                    if j > 0 { "," } else { "" },
                    p[0],
                    p[1]
                ));
            }
            out.push(']');
        }
        out.push_str("]}]}\n");
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::ModelParams;
    use crate::se2::inverse;

    fn swimmer() -> Swimmer {
        ModelParams {
            drag_ratio: Some(2.0),
            waves: Some(0.73),
            ..Default::default()
        }
        .build()
        .unwrap()
    }

    /// The mean-frame pose (trapezoid centroid, mean tangent angle) of a midline, as
    /// [`crate::physics::body`] defines the frame; tangents point towards the head.
    fn mean_pose(p: &[[f64; 2]]) -> [f64; 3] {
        let n = p.len() - 1;
        let w = |j: usize| if j == 0 || j == n { 0.5 } else { 1.0 } / n as f64;
        let c = (0..=n).fold([0.0, 0.0], |a, j| {
            [a[0] + w(j) * p[j][0], a[1] + w(j) * p[j][1]]
        });
        let mut th: Vec<f64> = p
            .windows(2)
            .map(|q| (q[0][1] - q[1][1]).atan2(q[0][0] - q[1][0]))
            .collect();
        crate::kinematics::curvature::unwrap(&mut th);
        [c[0], c[1], th.iter().sum::<f64>() / th.len() as f64]
    }

    #[test]
    fn each_cycle_moves_the_body_frame_by_the_net_pose_from_the_heading() {
        let o = WorldOptions {
            cycles: 3,
            frames_per_cycle: 20,
            heading: 0.7,
            ..Default::default()
        };
        let run = world_midlines(&swimmer(), 7.9, 0.0, &o).unwrap();
        assert_eq!(run.frames.len(), 60);
        // The mean frame at the cycle starts: g₀ = (0, 0, 0.7) up to the chord-angle mean's
        // O(ds²) difference from the trapezoid mean of θ (101 nodes: ~1e-4).
        let g0 = mean_pose(&run.frames[0]);
        assert!(
            g0[0].abs() < 1e-12 && g0[1].abs() < 1e-12 && (g0[2] - 0.7).abs() < 1e-3,
            "{g0:?}"
        );
        let g2 = mean_pose(&run.frames[40]);
        let rel = compose(inverse(mean_pose(&run.frames[20])), g2);
        // Same shape at both ends: the relative pose is the net pose exactly (the angle's
        // O(ds²) error is the same at both ends and cancels).
        for i in 0..3 {
            assert!((rel[i] - run.net[i]).abs() < 1e-9, "{rel:?} {:?}", run.net);
        }
        assert!(
            run.net[0] > 0.05,
            "a head-to-tail wave swims forward: {:?}",
            run.net
        );
        assert!((run.t[20] - 20.0 / o.fps).abs() < 1e-15);
    }

    #[test]
    fn the_json_reads_back_as_the_same_midlines() {
        let o = WorldOptions {
            cycles: 1,
            frames_per_cycle: 8,
            noise: 1e-3,
            ..Default::default()
        };
        let run = world_midlines(&swimmer(), 6.0, 1.0, &o).unwrap();
        let trials =
            crate::kinematics::midline::json::read("run.json", &run.to_json(o.fps, "rft")).unwrap();
        assert_eq!(trials.len(), 1);
        let f = &trials[0].frames;
        assert_eq!(f.len(), 8);
        // Rust prints the shortest decimal that reads back as the same f64.
        assert_eq!(f[3].points[5], Some(run.frames[3][5]));
        assert_eq!(f[7].t, Some(7.0 / 50.0));
    }

    #[test]
    fn bad_options_are_refused_with_their_name() {
        let bad = |o: WorldOptions, key: &str| {
            let e = world_midlines(&swimmer(), 6.0, 0.0, &o)
                .unwrap_err()
                .to_string();
            assert!(e.contains(key), "{e}");
        };
        bad(
            WorldOptions {
                cycles: 0,
                ..Default::default()
            },
            "cycles",
        );
        bad(
            WorldOptions {
                fps: f64::NAN,
                ..Default::default()
            },
            "fps",
        );
        bad(
            WorldOptions {
                noise: -1.0,
                ..Default::default()
            },
            "noise",
        );
        bad(
            WorldOptions {
                frames_per_cycle: 100_000,
                substeps: 2,
                ..Default::default()
            },
            "substeps",
        );
    }

    #[test]
    fn an_export_past_the_point_limit_is_refused() {
        let s = swimmer();
        let nodes = s.posture([0.0, 0.0]).unwrap().pos.len();
        let frames = MAX_POINTS / nodes;
        let at = |cycles: usize, frames_per_cycle: usize| WorldOptions {
            cycles,
            frames_per_cycle,
            substeps: 1,
            ..Default::default()
        };
        // One frame past the limit is refused (and 10⁶ frames, which ran out of memory).
        for o in [at(1, frames + 1), at(1000, 1000)] {
            let e = world_midlines(&s, 6.0, 0.0, &o).unwrap_err().to_string();
            assert!(
                e.contains("cycles") && e.contains(&MAX_POINTS.to_string()),
                "{e}"
            );
        }
    }
}
