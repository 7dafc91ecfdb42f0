//! Viscous (Stokes) resistive force theory.
//!
//! f = −c_∥ (v·t) t − c_⊥ (v·n) n (Gray & Hancock 1955; Lighthill 1976), in units of c_∥ per unit
//! length: c_∥ = 1 and the only parameter is the drag ratio c_⊥/c_∥. Rieser et al. Table S1 use
//! 1.5 for *C. elegans* in buffer; Sznitman et al. 2010 measured about 1.4. Valid at low
//! Reynolds number for slender bodies (the ratio → 2 in the slender-body limit of
//! Lighthill). The law is linear, so [`ForceLaw::is_linear`] is true.

use super::{components, normal, ForceLaw, NodeContext, SegmentForce};
use crate::error::{require_positive, Result};

/// Linear anisotropic drag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viscous {
    drag_ratio: f64,
}

impl Viscous {
    /// Drag with ratio c_⊥/c_∥ = `drag_ratio` > 0.
    pub fn new(drag_ratio: f64) -> Result<Self> {
        Ok(Viscous {
            drag_ratio: require_positive("drag_ratio", drag_ratio)?,
        })
    }

    /// c_⊥/c_∥.
    pub fn drag_ratio(&self) -> f64 {
        self.drag_ratio
    }
}

impl ForceLaw for Viscous {
    fn force(&self, v: [f64; 2], t: [f64; 2], ctx: NodeContext) -> SegmentForce {
        let n = normal(t);
        let (vt, vn) = components(v, t);
        let (cp, cn) = (ctx.contact, ctx.contact * self.drag_ratio);
        let f = [
            -cp * vt * t[0] - cn * vn * n[0],
            -cp * vt * t[1] - cn * vn * n[1],
        ];
        let k = |i: usize, j: usize| -(cp * t[i] * t[j] + cn * n[i] * n[j]);
        SegmentForce {
            f,
            dfdv: [[k(0, 0), k(0, 1)], [k(1, 0), k(1, 1)]],
        }
    }

    fn is_linear(&self) -> bool {
        true
    }

    fn is_odd(&self) -> bool {
        true
    }

    /// Drag along t and along n, each proportional to its own velocity component.
    fn is_mirror_symmetric(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drag_opposes_motion_and_is_anisotropic() {
        let law = Viscous::new(2.0).unwrap();
        let t = [1.0, 0.0];
        let along = law.force([1.0, 0.0], t, NodeContext::FULL).f;
        let across = law.force([0.0, 1.0], t, NodeContext::FULL).f;
        assert_eq!(along, [-1.0, 0.0]);
        assert_eq!(across, [0.0, -2.0]);
    }

    #[test]
    fn has_no_handedness() {
        super::super::check_mirror_symmetric(&Viscous::new(1.3).unwrap());
    }

    #[test]
    fn jacobian_is_the_linear_map() {
        let law = Viscous::new(1.7).unwrap();
        let t = [0.6, 0.8];
        let v = [0.3, -1.1];
        let sf = law.force(v, t, NodeContext::FULL);
        for i in 0..2 {
            let lin = sf.dfdv[i][0] * v[0] + sf.dfdv[i][1] * v[1];
            assert!((lin - sf.f[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn rejects_non_positive_ratio() {
        assert!(Viscous::new(0.0).is_err());
        assert!(Viscous::new(-1.0).is_err());
        assert!(Viscous::new(f64::NAN).is_err());
    }
}
