//! The extent of a gait in shape space: the largest |w₁|, |w₂| it reaches, in units of w
//! (κλ_s). The default grid of every command is [−R, R]² with R a margin times this extent
//! (the analysis layer's options); a polyline's extent is that of its vertices, any other gait's
//! that of 720 phases evenly spaced over the cycle.

use crate::shape::gait::{phases, Gait};

/// Largest |w1|, |w2| reached by a gait (for the default grid range).
pub fn extent(gait: &dyn Gait) -> f64 {
    let pts: Vec<[f64; 2]> = match gait.vertices() {
        Some(v) => v.to_vec(),
        None => phases(gait, 720).iter().map(|&t| gait.shape(t)).collect(),
    };
    pts.iter().flatten().fold(0.0, |m: f64, v| m.max(v.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::gait::{Circle, Ellipse, Polyline};

    /// A centred circle of radius r reaches r on both axes (exactly at t = 0 and t = π/2, which
    /// are among the 720 phases); an offset circle's outer extent is its amplitude; a polyline's
    /// is its farthest vertex coordinate.
    #[test]
    fn extent_is_the_farthest_coordinate() {
        let c = Circle::new(3.0, 0.0).unwrap();
        assert!((extent(&c) - 3.0).abs() < 1e-12);
        let o = Circle::new(5.0, 1.5).unwrap();
        assert!((extent(&o) - 5.0).abs() < 1e-12);
        let e = Ellipse::new([0.0, 0.0], 4.0, 2.0, 0.0).unwrap();
        assert!((extent(&e) - 4.0).abs() < 1e-9);
        let p = Polyline::new(vec![[0.0, 0.0], [2.0, -6.0], [1.0, 1.0]]).unwrap();
        assert_eq!(extent(&p), 6.0);
    }
}
