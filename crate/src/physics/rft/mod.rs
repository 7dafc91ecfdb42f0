//! Resistive force theory: force per unit length on a body segment from its velocity.
//!
//! RFT (Gray & Hancock 1955; Maladen et al. 2009 for granular media) treats every segment
//! independently: the force on a segment of unit tangent **t** and normal **n** = J**t**
//! (J = rotation by +90°) depends only on its velocity **v** relative to the medium. All vectors
//! are expressed in the body frame. One type per force law implements [`ForceLaw`]; each
//! returns the force and its Jacobian ∂f/∂v (row-major 2×2), which the Newton solve in
//! [`crate::physics::solve`] assembles into an analytic Jacobian.
//!
//! [`NodeContext`] carries the per-node contact weight c(s) ∈ [0, 1] (1 = full contact; used by
//! the sidewinding model) and the share of body weight the node carries, normalised to 1 for
//! uniform full contact.
//!
//! **Rate-independent laws** (granular, Coulomb) depend on the direction of v only. They are
//! written in the regularised direction cosines ĉ = (v·t)/|v|_ε, ŝ = (v·n)/|v|_ε with
//! |v|_ε = √(|v|² + ε²) (see `direction`), so that f is continuous at v = 0 and its Jacobian is
//! finite (≈ 1/ε there). ε is dimensionless because [`crate::physics::solve`] rescales the node
//! velocities of rate-independent laws by the body's RMS shape-change speed before calling them:
//! ε = 10⁻² (the default, `crate::physics::substrate::REGULARIZATION`) then means "one hundredth of the typical segment speed",
//! and the rescaling keeps ξ exactly proportional to α̇ (displacement per cycle independent of
//! speed). Forces change by a relative O(ε²) where |v| is of the typical speed; the predicted
//! displacements of the presets agree to 3 digits for ε = 10⁻⁴ … 10⁻². Smaller ε makes Newton
//! fail more often where segments are nearly static (sidewinding contact patches: ≈ 3 % of
//! solves at 10⁻³ against ≈ 0.5 % at 10⁻² for the sidewinder preset), and failures fall back to
//! viscous drag.

pub mod coulomb;
pub(crate) mod dual;
pub mod granular_subsurface;
pub mod granular_surface;
mod viscous;

pub use coulomb::Coulomb;
pub use granular_subsurface::GranularSubsurface;
pub use granular_surface::GranularSurface;
pub use viscous::Viscous;

use crate::error::{Error, Result};
use dual::D;

/// Contact state of one node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeContext {
    /// Fraction of the medium's force the node feels, c(s) ∈ [0, 1].
    pub contact: f64,
    /// Normal load per unit length relative to the uniform full-contact load.
    pub load: f64,
}

impl NodeContext {
    /// Full, uniform contact: every node feels the whole force and an equal weight share.
    pub const FULL: NodeContext = NodeContext {
        contact: 1.0,
        load: 1.0,
    };
}

/// Force and its Jacobian for one segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentForce {
    /// Force per unit length (body-frame components).
    pub f: [f64; 2],
    /// ∂f_i/∂v_j, row-major.
    pub dfdv: [[f64; 2]; 2],
}

/// A resistive force law.
pub trait ForceLaw: std::fmt::Debug + Send + Sync {
    /// Force per unit length on a segment with velocity `v` and unit tangent `t`.
    fn force(&self, v: [f64; 2], t: [f64; 2], ctx: NodeContext) -> SegmentForce;

    /// True when f is linear in v (then the body velocity is solved exactly).
    fn is_linear(&self) -> bool {
        false
    }

    /// True when f depends on the direction of v only (up to the regularisation); the solver
    /// then feeds the law velocities in units of the RMS shape-change speed.
    fn rate_independent(&self) -> bool {
        false
    }

    /// True when f(−v) = −f(v) exactly (in floating point too: every law builds f from odd
    /// and even functions of the velocity cosines, and IEEE negation is exact). Then reversing
    /// α̇ reverses ξ, and the connection solves only half of its directions.
    fn is_odd(&self) -> bool {
        false
    }

    /// True when the law has no handedness: for the mirror image M = diag(1, −1) of a segment
    /// and its velocity, f(Mv, Mt) = M f(v, t) exactly. Every law here builds f = −P t − Q n
    /// from v·t (unchanged by M) and v·n (negated, since n = J t turns into −M n) with P even
    /// and Q odd in v·n. Then the connection of a shape-symmetric swimmer obeys
    /// A(−α) = −diag(1, −1, −1) A(α), and a grid samples only half of its rows
    /// ([`crate::physics::mirror`]).
    fn is_mirror_symmetric(&self) -> bool {
        false
    }

    /// The parameter that scales every force of this law (named as the likely culprit when
    /// forces overflow), if there is one.
    fn force_parameter(&self) -> Option<&'static str> {
        None
    }

    /// A magnitude of the force per unit length the law produces at full contact and load
    /// (within a factor of ~10; a normal f64 > 0). The solver measures forces in this unit, so
    /// that a law scaled by a tiny weight or depth is solved as accurately as at unit scale (ξ of
    /// a law homogeneous in its scale does not depend on it) instead of its squared residuals
    /// underflowing to zero.
    fn force_unit(&self) -> f64 {
        1.0
    }
}

/// Refuses a law whose forces are not representable: `unit` (its [`ForceLaw::force_unit`])
/// must be a normal f64, else the force balance is degenerate in double precision.
pub(crate) fn require_force_unit(name: &str, unit: f64, why: &str) -> Result<f64> {
    if unit.is_normal() && unit > 0.0 {
        Ok(unit)
    } else {
        Err(Error::param(name, format!("the law produces no force in double precision ({why}): the force balance has no unique solution")))
    }
}

/// Splits `v` into its tangential and normal components (v·t, v·n) with n = J t.
pub fn components(v: [f64; 2], t: [f64; 2]) -> (f64, f64) {
    (v[0] * t[0] + v[1] * t[1], -v[0] * t[1] + v[1] * t[0])
}

/// The unit normal n = J t.
pub fn normal(t: [f64; 2]) -> [f64; 2] {
    [-t[1], t[0]]
}

/// Regularised direction cosines (ĉ, ŝ) = (v·t, v·n) / √(|v|² + ε²), differentiable in v.
pub(crate) fn direction(v: [f64; 2], t: [f64; 2], eps: f64) -> (D, D) {
    let vx = D {
        v: v[0],
        d: [1.0, 0.0],
    };
    let vy = D {
        v: v[1],
        d: [0.0, 1.0],
    };
    let vt = vx * t[0] + vy * t[1];
    let vn = vx * (-t[1]) + vy * t[0];
    // Dividing by a constant m first changes neither the cosines nor their derivatives, and
    // keeps |v|² from overflowing (which would fake f = 0) for absurd trial velocities.
    let m = vt.v.abs().max(vn.v.abs()).max(eps);
    let (a, b) = (vt * (1.0 / m), vn * (1.0 / m));
    let r = (a * a + b * b + (eps / m) * (eps / m)).sqrt();
    (a / r, b / r)
}

/// Smooth sign x/√(x² + w²) of a direction cosine, with width `w`.
pub(crate) fn smooth_sign(x: D, w: f64) -> D {
    x / (x * x + w * w).sqrt()
}

/// Smooth |x| ≈ √(x² + w²) − w: removes the kinks the fits have at ψ = 0 and ψ = π/2 (which
/// stall Newton's line search) at the cost of an O(w) change within |x| ≲ w.
pub(crate) fn smooth_abs(x: D, w: f64) -> D {
    (x * x + w * w).sqrt() + (-w)
}

/// f = −P t − Q n, with the Jacobian carried by the duals P and Q.
pub(crate) fn opposing(p: D, q: D, t: [f64; 2]) -> SegmentForce {
    let n = normal(t);
    let f = [-p.v * t[0] - q.v * n[0], -p.v * t[1] - q.v * n[1]];
    let row = |i: usize| [0, 1].map(|j| -p.d[j] * t[i] - q.d[j] * n[i]);
    SegmentForce {
        f,
        dfdv: [row(0), row(1)],
    }
}

/// Checks a regularisation width: finite, in (0, 0.1].
pub fn require_regularization(eps: f64) -> Result<f64> {
    if eps.is_finite() && eps > 0.0 && eps <= 0.1 {
        Ok(eps)
    } else {
        Err(Error::param(
            "regularization",
            format!("must be in (0, 0.1], got {eps}"),
        ))
    }
}

/// Central-difference Jacobian, for tests of the analytic ones.
#[cfg(test)]
pub(crate) fn fd_jacobian(
    law: &dyn ForceLaw,
    v: [f64; 2],
    t: [f64; 2],
    ctx: NodeContext,
) -> [[f64; 2]; 2] {
    let h = 1e-7;
    let mut j = [[0.0; 2]; 2];
    for c in 0..2 {
        let (mut vp, mut vm) = (v, v);
        vp[c] += h;
        vm[c] -= h;
        let (fp, fm) = (law.force(vp, t, ctx).f, law.force(vm, t, ctx).f);
        for r in 0..2 {
            j[r][c] = (fp[r] - fm[r]) / (2.0 * h);
        }
    }
    j
}

/// Shared checks for every rate-independent law: opposes motion, odd symmetry where the law is
/// symmetric, degree-0 homogeneity, analytic Jacobian = finite differences.
#[cfg(test)]
pub(crate) fn check_rate_independent(law: &dyn ForceLaw, odd: bool) {
    assert_eq!(
        law.is_odd(),
        odd,
        "is_odd() must say what the symmetry check tests"
    );
    let ctx = NodeContext {
        contact: 0.7,
        load: 1.3,
    };
    let t = [0.6, 0.8];
    for k in 0..24 {
        let phi = 0.1 + k as f64 * std::f64::consts::TAU / 24.0;
        let v = [phi.cos(), phi.sin()];
        let sf = law.force(v, t, ctx);
        let power = sf.f[0] * v[0] + sf.f[1] * v[1];
        assert!(power < 0.0, "force must dissipate: {sf:?} at {v:?}");
        let big = law.force([v[0] * 10.0, v[1] * 10.0], t, ctx).f;
        for i in 0..2 {
            assert!(
                (big[i] - sf.f[i]).abs() < 1e-5 * (1.0 + sf.f[i].abs()),
                "degree 0: {big:?} {sf:?}"
            );
        }
        if odd {
            // Exact, not approximate: the connection relies on ξ(−α̇) = −ξ(α̇) bit for bit.
            let neg = law.force([-v[0], -v[1]], t, ctx).f;
            assert_eq!(neg, [-sf.f[0], -sf.f[1]]);
        }
        let fd = fd_jacobian(law, v, t, ctx);
        for r in 0..2 {
            for c in 0..2 {
                assert!(
                    (fd[r][c] - sf.dfdv[r][c]).abs() < 1e-6 * (1.0 + fd[r][c].abs()),
                    "{fd:?} {sf:?}"
                );
            }
        }
    }
    check_mirror_symmetric(law);
    let zero = law.force([0.0, 0.0], t, ctx).f;
    assert!(
        zero[0].abs() < 1e-12 && zero[1].abs() < 1e-12,
        "f(0) = 0: {zero:?}"
    );
}

/// f(Mv, Mt) = M f(v, t) bit for bit, M = diag(1, −1), for a law that says it is mirror
/// symmetric (the connection's mirrored rows rely on it).
#[cfg(test)]
pub(crate) fn check_mirror_symmetric(law: &dyn ForceLaw) {
    assert!(
        law.is_mirror_symmetric(),
        "every law here has no handedness"
    );
    let ctx = NodeContext {
        contact: 0.4,
        load: 0.9,
    };
    let mirror = |a: [f64; 2]| [a[0], -a[1]];
    for k in 0..24 {
        let (phi, tau) = (0.3 + k as f64 * 0.61, 0.1 - k as f64 * 0.37);
        let (v, t) = ([2.0 * phi.cos(), 2.0 * phi.sin()], [tau.cos(), tau.sin()]);
        let f = law.force(v, t, ctx).f;
        let g = law.force(mirror(v), mirror(t), ctx).f;
        assert_eq!(g, mirror(f), "mirror image at v {v:?}, t {t:?}");
    }
}
