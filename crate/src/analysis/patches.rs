//! The sidewinding track angle measured as the paper measures it (SI "Sidewinding track
//! angles", Rieser, Chong et al. 2024): the angle between the lines through the static contact
//! patches and the line of centre-of-mass motion.
//!
//! From a direct-RFT trajectory ([`crate::physics::simulate`]) the body is put in the world at
//! every step, over [`CYCLES`] cycles (cycle j is cycle 0 moved by the net pose to the j-th
//! power: the motion is periodic, so no further solves). A node is *static* when it is on the
//! ground, c(s) ≥ [`CONTACT`] ([`crate::physics::contact`]; 1 without a contact model), and its
//! world speed (central differences between steps) is below [`STATIC_FRACTION`] of the mean
//! world speed of the body's nodes over the cycles (weights: the body quadrature). At every step
//! the static nodes form patches (runs of neighbouring nodes); a patch continues the track of
//! the previous step's patch whose node range it overlaps or touches, else it starts a new
//! track. Each track's points (world positions of its static nodes through time) are fitted with
//! a line by total least squares (principal axis of their covariance); the tracks' axes are
//! averaged as lines (doubled angles, weighted by their point counts). The centre of mass (the
//! weighted mean of the nodes) at every step is fitted with a line the same way, and the track
//! angle φ ∈ [0°, 90°] is the angle between the two lines. Positions in BL, speeds in BL per unit
//! of gait phase, angles in degrees (world frame, x axis of the initial body frame).

use crate::error::{Error, Result};
use crate::physics::model::Swimmer;
use crate::se2::compose;
use crate::shape::gait::Gait;
use serde::Serialize;

/// Contact weight from which a node is on the ground.
pub const CONTACT: f64 = 0.5;
/// Static: world speed below this fraction of the body's mean node speed.
pub const STATIC_FRACTION: f64 = 0.1;
/// Cycles laid down (more tracks for the fit; the centre-of-mass line over several cycles is
/// less tilted by its oscillation within one).
pub const CYCLES: usize = 3;

/// The body in the world: node positions and contact weights at equally spaced steps.
#[derive(Debug, Clone, PartialEq)]
pub struct WorldBody {
    /// Step length in gait phase.
    pub h: f64,
    /// `positions[k][i]`: node i at step k (BL, world).
    pub positions: Vec<Vec<[f64; 2]>>,
    /// `contact[k][i]`: c(s) of node i at step k.
    pub contact: Vec<Vec<f64>>,
    /// Quadrature weight of each node (BL).
    pub weights: Vec<f64>,
}

/// The measured track angle and what it was measured from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeasuredTrack {
    /// φ between the tracks and the centre-of-mass line (degrees; NaN without static nodes).
    pub angle: f64,
    /// The tracks' mean axis in the world (degrees, modulo 180).
    pub track_axis: f64,
    /// The centre-of-mass line in the world (degrees, modulo 180).
    pub com_axis: f64,
    /// Tracks found.
    pub tracks: usize,
    /// Static node positions fitted.
    pub static_points: usize,
    /// The speed threshold (BL per unit of gait phase).
    pub threshold: f64,
}

/// The body of `swimmer` along `gait` in the world, from the trajectory `poses` of one cycle
/// (steps + 1 poses of the posture frame, the first the identity), repeated over `cycles`.
pub fn world_body(
    swimmer: &Swimmer,
    gait: &dyn Gait,
    poses: &[[f64; 3]],
    cycles: usize,
) -> Result<WorldBody> {
    let steps = poses
        .len()
        .checked_sub(1)
        .filter(|&s| s > 0)
        .ok_or_else(|| Error::param("poses", "need at least two poses"))?;
    let h = gait.period() / steps as f64;
    let net = poses[steps];
    let mut shapes = Vec::with_capacity(steps);
    for k in 0..steps {
        let alpha = gait.shape(k as f64 * h);
        let posture = swimmer.posture(alpha)?;
        let contact: Vec<f64> = swimmer
            .contact(alpha, &posture)?
            .iter()
            .map(|c| c.contact)
            .collect();
        shapes.push((posture, contact));
    }
    let weights = shapes[0].0.weights.clone();
    let (mut positions, mut contact) = (Vec::new(), Vec::new());
    let mut start = [0.0; 3];
    for _ in 0..cycles.max(1) {
        for (k, (posture, c)) in shapes.iter().enumerate() {
            let g = compose(start, poses[k]);
            let (s, co) = g[2].sin_cos();
            positions.push(
                posture
                    .pos
                    .iter()
                    .map(|p| [g[0] + co * p[0] - s * p[1], g[1] + s * p[0] + co * p[1]])
                    .collect(),
            );
            contact.push(c.clone());
        }
        start = compose(start, net);
    }
    Ok(WorldBody {
        h,
        positions,
        contact,
        weights,
    })
}

/// Principal axis (radians, modulo π) of a point set, and the point count.
fn axis(points: &[[f64; 2]]) -> Option<f64> {
    if points.len() < 2 {
        return None;
    }
    let n = points.len() as f64;
    let (mx, my) = (
        points.iter().map(|p| p[0]).sum::<f64>() / n,
        points.iter().map(|p| p[1]).sum::<f64>() / n,
    );
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for p in points {
        let (dx, dy) = (p[0] - mx, p[1] - my);
        sxx += dx * dx;
        syy += dy * dy;
        sxy += dx * dy;
    }
    (sxx + syy > 0.0).then(|| 0.5 * (2.0 * sxy).atan2(sxx - syy))
}

/// The angle between two lines given by their directions (radians), in degrees in [0, 90].
fn between(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::PI);
    d.min(std::f64::consts::PI - d).to_degrees()
}

/// A track being laid: its points, and the node range of its patch at the previous step
/// (`None` once the patch has lifted).
type Track = (Vec<[f64; 2]>, Option<(usize, usize)>);

/// The track angle of a body in the world (module doc).
pub fn measure(body: &WorldBody) -> MeasuredTrack {
    let steps = body.positions.len();
    let total: f64 = body.weights.iter().sum();
    let speed = |k: usize, i: usize| {
        let (a, b) = (k.saturating_sub(1), (k + 1).min(steps - 1));
        let (p, q) = (body.positions[a][i], body.positions[b][i]);
        (q[0] - p[0]).hypot(q[1] - p[1]) / ((b - a).max(1) as f64 * body.h)
    };
    let nodes = body.weights.len();
    let mean_speed = (0..steps)
        .map(|k| {
            (0..nodes)
                .map(|i| body.weights[i] * speed(k, i))
                .sum::<f64>()
                / total
        })
        .sum::<f64>()
        / steps.max(1) as f64;
    let threshold = STATIC_FRACTION * mean_speed;
    // Tracks: points, and the node range of their patch at the previous step.
    let mut tracks: Vec<Track> = Vec::new();
    for k in 0..steps {
        let is_static = |i: usize| body.contact[k][i] >= CONTACT && speed(k, i) < threshold;
        let mut patches = Vec::new();
        let mut i = 0;
        while i < nodes {
            if is_static(i) {
                let lo = i;
                while i + 1 < nodes && is_static(i + 1) {
                    i += 1;
                }
                patches.push((lo, i));
            }
            i += 1;
        }
        let previous: Vec<Option<(usize, usize)>> = tracks.iter_mut().map(|t| t.1.take()).collect();
        for (lo, hi) in patches {
            let points = (lo..=hi).map(|i| body.positions[k][i]);
            let joined = previous
                .iter()
                .position(|p| p.is_some_and(|(a, b)| lo <= b + 1 && a <= hi + 1));
            match joined.filter(|&t| tracks[t].1.is_none()) {
                Some(t) => {
                    tracks[t].0.extend(points);
                    tracks[t].1 = Some((lo, hi));
                }
                None => tracks.push((points.collect(), Some((lo, hi)))),
            }
        }
    }
    let (mut c, mut s, mut count, mut fitted) = (0.0, 0.0, 0, 0);
    for (points, _) in &tracks {
        if let Some(a) = axis(points) {
            let w = points.len() as f64;
            c += w * (2.0 * a).cos();
            s += w * (2.0 * a).sin();
            count += points.len();
            fitted += 1;
        }
    }
    let com: Vec<[f64; 2]> = body
        .positions
        .iter()
        .map(|p| {
            let x = p
                .iter()
                .zip(&body.weights)
                .map(|(q, w)| w * q[0])
                .sum::<f64>()
                / total;
            let y = p
                .iter()
                .zip(&body.weights)
                .map(|(q, w)| w * q[1])
                .sum::<f64>()
                / total;
            [x, y]
        })
        .collect();
    let com_axis = axis(&com).unwrap_or(f64::NAN);
    let track_axis = if fitted > 0 {
        0.5 * s.atan2(c)
    } else {
        f64::NAN
    };
    let deg = |a: f64| a.to_degrees().rem_euclid(180.0);
    MeasuredTrack {
        angle: if fitted > 0 {
            between(track_axis, com_axis)
        } else {
            f64::NAN
        },
        track_axis: deg(track_axis),
        com_axis: deg(com_axis),
        tracks: fitted,
        static_points: count,
        threshold,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A straight body of `n` nodes on the line of direction `psi` through the origin, stepping
    /// forward along it by one node spacing every `every` steps (static in between): it lays
    /// its track along its own path.
    fn stepping(n: usize, psi: f64, every: usize, steps: usize) -> WorldBody {
        let d = 1.0 / (n - 1) as f64;
        let e = [psi.cos(), psi.sin()];
        let positions = (0..steps)
            .map(|k| {
                (0..n)
                    .map(|i| (i + k / every) as f64 * d)
                    .map(|u| [u * e[0], u * e[1]])
                    .collect()
            })
            .collect();
        WorldBody {
            h: 0.1,
            positions,
            contact: vec![vec![1.0; n]; steps],
            weights: vec![d; n],
        }
    }

    #[test]
    fn a_straight_translating_body_has_track_angle_zero() {
        for psi in [0.0, 0.5, -2.0] {
            let t = measure(&stepping(21, psi, 10, 200));
            assert!(t.angle.abs() < 1e-9, "{psi}: {t:?}");
            assert!(t.tracks >= 1 && t.static_points > 0);
            assert!(
                (t.track_axis - psi.to_degrees().rem_euclid(180.0)).abs() < 1e-6,
                "{t:?}"
            );
        }
    }

    #[test]
    fn lines_meet_at_their_angle_folded_to_ninety_degrees() {
        assert!((between(0.0, 38f64.to_radians()) - 38.0).abs() < 1e-12);
        assert!((between(0.0, (180.0f64 - 30.0).to_radians()) - 30.0).abs() < 1e-12);
        assert!((between(1.0, 1.0 + std::f64::consts::FRAC_PI_2) - 90.0).abs() < 1e-12);
        let pts: Vec<[f64; 2]> = (0..10)
            .map(|k| [k as f64 * 0.5f64.cos(), k as f64 * 0.5f64.sin()])
            .collect();
        assert!((axis(&pts).unwrap() - 0.5).abs() < 1e-12);
    }

    #[test]
    fn a_body_always_moving_has_no_static_patches() {
        // Every node moves at the same speed: none is below a tenth of the mean.
        let n = 11;
        let positions = (0..50)
            .map(|k| {
                (0..n)
                    .map(|i| [i as f64 * 0.1 + 0.01 * k as f64, 0.0])
                    .collect()
            })
            .collect();
        let t = measure(&WorldBody {
            h: 0.1,
            positions,
            contact: vec![vec![1.0; n]; 50],
            weights: vec![0.1; n],
        });
        assert_eq!((t.tracks, t.static_points), (0, 0));
        assert!(t.angle.is_nan());
    }
}
