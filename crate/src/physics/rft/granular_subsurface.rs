//! Granular resistive forces on a body moving *inside* dry sand (subsurface swimming).
//!
//! Empirical fit of Maladen et al. (Science 2009, sandfish in ≈ 0.3 mm glass beads), used by
//! Rieser, Chong et al. 2024 (Table S1, "subsurface granular") for *S. scincus* and the
//! subsurface *Ch. occipitalis*. With ψ ∈ [0, π/2] the attack angle between v and t:
//!
//! - F_⊥ = C_S sin β₀, tan β₀ = γ sin ψ  (so sin β₀ = γ sin ψ / √(1 + γ² sin² ψ));
//! - F_∥ = C_F cos ψ + C_L (1 − sin ψ);
//! - each component opposes its velocity component: f = −sgn(v·t) F_∥ t − sgn(v·n) F_⊥ n.
//!
//! Maladen's fit C_S = 3.21, C_F = 1.34, C_L = −0.82, γ = 2.79 (the defaults of
//! [`crate::physics::substrates`]) is in force per unit length at the
//! reference depth [`REFERENCE_DEPTH`] = 7.6 cm (only force *ratios* matter for ξ). Granular
//! stress is hydrostatic-like (∝ depth) and the body is fully buried, so forces scale linearly
//! with depth. Validity: slow (quasi-static, rate-independent) intrusion of loosely packed
//! ≈ 0.3 mm beads, far from boundaries; no memory of previously disturbed material.
//!
//! Signs are folded in without a discontinuity: sgn(v·t) cos ψ = ĉ, sgn(v·n) sin ψ = ŝ and
//! sgn(v·t)(1 − sin ψ) = ĉ|ĉ| / (1 + |ŝ|) (exact on the unit circle, since 1 − sin ψ =
//! cos²ψ / (1 + sin ψ)), with ĉ, ŝ the regularised cosines of `super::direction`. The fit's own
//! kink at ψ = 0 (dF_∥/dψ = −C_L ≠ 0) is rounded over |ŝ| ≲ ε by `super::smooth_abs`, so that
//! Newton's Jacobian is continuous.

use super::dual::D;
use super::{
    direction, opposing, require_force_unit, require_regularization, smooth_abs, ForceLaw,
    NodeContext, SegmentForce,
};
use crate::error::{require_finite, require_positive, Error, Result};

/// Depth (cm) at which the default coefficients were measured.
pub const REFERENCE_DEPTH: f64 = 7.6;

/// Maladen-form subsurface granular RFT.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GranularSubsurface {
    c_s: f64,
    c_f: f64,
    c_l: f64,
    gamma: f64,
    depth_factor: f64,
    eps: f64,
}

impl GranularSubsurface {
    /// A fit with explicit coefficients. Requires C_S, C_F, γ > 0 and C_F + C_L ≥ 0 (otherwise
    /// the drag along the body would push the segment forwards at ψ = 0).
    pub fn with_coefficients(
        c_s: f64,
        c_f: f64,
        c_l: f64,
        gamma: f64,
        depth: f64,
        eps: f64,
    ) -> Result<Self> {
        require_positive("c_s", c_s)?;
        require_positive("c_f", c_f)?;
        require_finite("c_l", c_l)?;
        require_positive("gamma", gamma)?;
        if c_f + c_l < 0.0 {
            return Err(Error::param(
                "c_l",
                format!(
                    "`c_f` + `c_l` must be >= 0 (drag must oppose motion), got {}",
                    c_f + c_l
                ),
            ));
        }
        let depth = require_positive("depth", depth)?;
        let law = GranularSubsurface {
            c_s,
            c_f,
            c_l,
            gamma,
            depth_factor: depth / REFERENCE_DEPTH,
            eps: require_regularization(eps)?,
        };
        require_force_unit(
            "depth",
            law.force_unit(),
            &format!(
                "forces scale as depth / {REFERENCE_DEPTH} cm, {:e} at depth {depth} cm",
                law.depth_factor
            ),
        )?;
        Ok(law)
    }
}

impl ForceLaw for GranularSubsurface {
    fn force(&self, v: [f64; 2], t: [f64; 2], ctx: NodeContext) -> SegmentForce {
        let (c, s) = direction(v, t, self.eps);
        let k = ctx.contact * self.depth_factor;
        let e = self.eps;
        let par: D = self.c_f * c + self.c_l * (c * smooth_abs(c, e) / (1.0 + smooth_abs(s, e)));
        let g = self.gamma * s;
        let perp: D = self.c_s * (g / (1.0 + g * g).sqrt());
        opposing(par * k, perp * k, t)
    }

    fn rate_independent(&self) -> bool {
        true
    }

    /// P is built from ĉ (even under the mirror image) and Q from ŝ times even functions.
    fn is_mirror_symmetric(&self) -> bool {
        true
    }

    /// ĉ, ŝ are odd in v and the fit uses them through odd products with even |ĉ|, |ŝ|.
    fn is_odd(&self) -> bool {
        true
    }

    fn force_parameter(&self) -> Option<&'static str> {
        Some("depth")
    }

    /// The larger of the drag across (C_S) and along (C_F + |C_L|) the body, times depth / 7.6 cm.
    fn force_unit(&self) -> f64 {
        self.depth_factor * self.c_s.max(self.c_f + self.c_l.abs())
    }
}

#[cfg(test)]
mod tests {
    use super::super::check_rate_independent;
    use super::*;

    /// The published fit of Maladen et al. 2009 (the catalogue's defaults).
    fn maladen(depth: f64, eps: f64) -> Result<GranularSubsurface> {
        GranularSubsurface::with_coefficients(3.21, 1.34, -0.82, 2.79, depth, eps)
    }

    #[test]
    fn reproduces_the_fit_away_from_the_regularisation() {
        let law = maladen(REFERENCE_DEPTH, 1e-9).unwrap();
        let t = [1.0, 0.0];
        for psi in [0.2f64, 0.7, 1.3] {
            let f = law.force([psi.cos(), psi.sin()], t, NodeContext::FULL).f;
            let par = 1.34 * psi.cos() - 0.82 * (1.0 - psi.sin());
            let perp = 3.21 * (2.79 * psi.sin()).atan().sin();
            assert!(
                (f[0] + par).abs() < 1e-9 && (f[1] + perp).abs() < 1e-9,
                "{psi} {f:?}"
            );
        }
    }

    #[test]
    fn is_a_dissipative_odd_rate_independent_law() {
        check_rate_independent(&maladen(5.0, 1e-3).unwrap(), true);
    }

    #[test]
    fn scales_linearly_with_depth() {
        let a = maladen(7.6, 1e-3)
            .unwrap()
            .force([0.3, 1.0], [1.0, 0.0], NodeContext::FULL);
        let b = maladen(15.2, 1e-3)
            .unwrap()
            .force([0.3, 1.0], [1.0, 0.0], NodeContext::FULL);
        assert!((b.f[1] - 2.0 * a.f[1]).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_parameters() {
        assert!(maladen(-1.0, 1e-3).is_err());
        assert!(maladen(7.6, 0.0).is_err());
        assert!(GranularSubsurface::with_coefficients(3.2, 1.0, -1.5, 2.8, 7.6, 1e-3).is_err());
        assert!(GranularSubsurface::with_coefficients(-3.2, 1.3, -0.8, 2.8, 7.6, 1e-3).is_err());
    }
}
