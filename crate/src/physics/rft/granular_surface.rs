//! Granular resistive forces on a body crawling *on* sand, plus kinetic belly friction.
//!
//! SI "RFT modifications for surface movement" of Rieser, Chong et al. 2024: the lateral surfaces
//! of the snake push on the walls of its track (Schiebel et al., eLife 2020: a partially
//! submerged plate dragged through ≈ 0.3 mm glass beads at 8 mm depth), and its ventral surface
//! slides on the sand with kinetic Coulomb friction. With ψ ∈ [0, π/2] the attack angle:
//!
//! - normal: f_n = A (1 + C / √(tan²γ₀ + sin²ψ)) sin ψ, A = 0.15, C = 0.198, tan²γ₀ = 0.00389;
//! - tangential: f_t(ψ) = a₀ + a₁ cos wψ + b₁ sin wψ + a₂ cos 2wψ + b₂ sin 2wψ (a₀ 0.00593,
//!   a₁ 0.01974, b₁ −0.001129, a₂ −0.008861, b₂ 0.004105, w 1.232), scaled by μ_skin / 0.2
//!   (the fit was measured for a plate of skin-like friction 0.2);
//! - belly: −μ(v) W ℓ c v̂, kinetic friction opposing the segment velocity, with
//!   μ = μ_forward when the segment moves towards the head (+t) and μ_backward otherwise
//!   (Sharpe et al. 2015: 0.109 and 0.137), W the weight per unit length and ℓ the node's
//!   normal-load share ([`NodeContext::load`]).
//!
//! f = −c [sgn(v·t) f_t t + sgn(v·n) f_n n] (c = contact) − belly. **Units:** the fit gives the
//! force (N) on the measured plate at 8 mm depth; we use it as the force per plate length ℓ_p,
//! and W (default 0.016 N in [`crate::physics::substrates`]) is the weight on the same length, W = m g ℓ_p / L. The paper does
//! not give ℓ_p; we estimate ℓ_p ≈ 3.8 cm ≈ L/10 for *Ch. occipitalis* from granular
//! RFT, where a wall of depth d in glass beads feels α d²/2 ≈ 0.048 N/cm (α ≈ 0.15 N/cm³) against
//! the fit's 0.18 N at ψ = π/2. The belly force is then ≈ 2 % of the wall force, consistent with
//! Schiebel et al.'s finding that it barely changes RFT predictions (with W = m g, i.e. ℓ_p = L,
//! it would cut the shovel-nosed snake's displacement by a quarter). Only this ratio matters
//! for ξ. **Depth:** stress in granular media grows linearly with depth and the track wall is
//! submerged over the whole depth d, so wall forces scale as (d / 0.8 cm)². Validity: quasi-static, speed-independent
//! (the measured speed dependence is weak in the animals' range), no track memory.
//!
//! The sign of f_t at ψ = π/2 (where f_t(π/2) ≈ 0.0017 ≠ 0) and the forward/backward switch of
//! μ use the smooth sign ĉ / √(ĉ² + ε²), ĉ the regularised cos ψ of `super::direction`; ψ
//! itself is atan2 of smoothed |ŝ|, |ĉ| (`super::smooth_abs`), rounding the fit's kinks at
//! ψ = 0 and π/2 over a width ε so that Newton's Jacobian is continuous.

use super::dual::D;
use super::{
    direction, opposing, require_force_unit, require_regularization, smooth_abs, smooth_sign,
    ForceLaw, NodeContext, SegmentForce,
};
use crate::error::{require_non_negative, require_positive, Result};

/// Depth (cm) of the fitted plate measurements.
pub const REFERENCE_DEPTH: f64 = 0.8;
/// Skin friction of the plate the tangential fit was measured with.
pub const REFERENCE_SKIN_FRICTION: f64 = 0.2;

const A: f64 = 0.15;
const C: f64 = 0.198;
const TAN2_GAMMA0: f64 = 0.00389;
const FOURIER: [f64; 5] = [0.00593, 0.01974, -0.001129, -0.008861, 0.004105];
const W: f64 = 1.232;

/// Surface granular RFT (Schiebel et al. 2020) with kinetic belly friction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GranularSurface {
    depth_factor: f64,
    skin_factor: f64,
    mu_forward: f64,
    mu_backward: f64,
    weight: f64,
    eps: f64,
}

impl GranularSurface {
    /// Surface RFT at `depth` (cm) with skin friction `mu_skin`, belly friction `mu_forward` /
    /// `mu_backward`, weight per unit length `weight` and regularisation `eps`.
    pub fn new(
        depth: f64,
        mu_skin: f64,
        mu_forward: f64,
        mu_backward: f64,
        weight: f64,
        eps: f64,
    ) -> Result<Self> {
        let d = require_positive("depth", depth)? / REFERENCE_DEPTH;
        let law = GranularSurface {
            depth_factor: d * d,
            skin_factor: require_non_negative("mu_skin", mu_skin)? / REFERENCE_SKIN_FRICTION,
            mu_forward: require_non_negative("mu_forward", mu_forward)?,
            mu_backward: require_non_negative("mu_backward", mu_backward)?,
            weight: require_non_negative("weight", weight)?,
            eps: require_regularization(eps)?,
        };
        // Wall forces scale as (depth / 0.8 cm)², which underflows below depth ≈ 1e-154 cm; with
        // no belly force left either, nothing balances the body.
        let why = format!("wall forces scale as (depth / {REFERENCE_DEPTH} cm)², {:e} at depth {depth} cm, and the belly force is weight {weight} times friction {}", law.depth_factor, law.belly_mu());
        let name = if law.weight * law.belly_mu() == 0.0 {
            "depth"
        } else {
            "weight"
        };
        require_force_unit(name, law.force_unit(), &why)?;
        Ok(law)
    }

    fn belly_mu(&self) -> f64 {
        self.mu_forward.max(self.mu_backward)
    }

    /// The fitted tangential force f_t(ψ) (unscaled). The second harmonic comes from the
    /// double-angle formulas (sin 2x = 2 sin x cos x, cos 2x = 1 − 2 sin² x): one `sin_cos`
    /// per node instead of four sines and four cosines, the law's main cost.
    fn tangential(psi: D) -> D {
        let [a0, a1, b1, a2, b2] = FOURIER;
        let (sin, cos) = (psi * W).sin_cos();
        let sin2 = sin * cos * 2.0;
        let cos2 = (sin * sin) * -2.0 + 1.0;
        a0 + a1 * cos + b1 * sin + a2 * cos2 + b2 * sin2
    }
}

impl ForceLaw for GranularSurface {
    fn force(&self, v: [f64; 2], t: [f64; 2], ctx: NodeContext) -> SegmentForce {
        let (c, s) = direction(v, t, self.eps);
        let sign_t = smooth_sign(c, self.eps);
        let psi = smooth_abs(s, self.eps).atan2(smooth_abs(c, self.eps));
        let wall = ctx.contact * self.depth_factor;
        let normal = A * (1.0 + C / (s * s + TAN2_GAMMA0).sqrt()) * s;
        let tangential = sign_t * Self::tangential(psi) * self.skin_factor;
        let mu = self.mu_backward + (self.mu_forward - self.mu_backward) * 0.5 * (sign_t + 1.0);
        let belly = mu * (ctx.contact * ctx.load * self.weight);
        opposing(tangential * wall + belly * c, normal * wall + belly * s, t)
    }

    fn rate_independent(&self) -> bool {
        true
    }

    /// P is built from ĉ (even under the mirror image) and Q from ŝ times even functions.
    fn is_mirror_symmetric(&self) -> bool {
        true
    }

    /// The wall terms are odd (sgn ĉ · f_t(ψ(|ŝ|, |ĉ|)) and ŝ · g(ŝ²)); the belly friction
    /// switches μ_f ↔ μ_b under v → −v, so only equal μ_f, μ_b keep f odd.
    fn is_odd(&self) -> bool {
        self.mu_forward == self.mu_backward
    }

    fn force_parameter(&self) -> Option<&'static str> {
        Some("depth")
    }

    /// The larger of the wall force at ψ = π/2 (A (1 + C/√(tan²γ₀ + 1)) ≈ 0.18 at 0.8 cm,
    /// times (depth / 0.8 cm)²) and the belly friction W μ.
    fn force_unit(&self) -> f64 {
        (self.depth_factor * A * (1.0 + C)).max(self.weight * self.belly_mu())
    }
}

#[cfg(test)]
mod tests {
    use super::super::check_rate_independent;
    use super::*;

    fn law(mu_f: f64, mu_b: f64) -> GranularSurface {
        GranularSurface::new(1.2, 0.109, mu_f, mu_b, 0.5, 1e-3).unwrap()
    }

    #[test]
    fn reproduces_the_fit_without_belly_friction() {
        let g = GranularSurface::new(REFERENCE_DEPTH, 0.2, 0.0, 0.0, 0.0, 1e-9).unwrap();
        let psi = 0.6f64;
        let f = g
            .force([psi.cos(), psi.sin()], [1.0, 0.0], NodeContext::FULL)
            .f;
        let fn_ = 0.15 * (1.0 + 0.198 / (0.00389 + psi.sin().powi(2)).sqrt()) * psi.sin();
        let x = 1.232 * psi;
        let ft = 0.00593 + 0.01974 * x.cos() - 0.001129 * x.sin() - 0.008861 * (2.0 * x).cos()
            + 0.004105 * (2.0 * x).sin();
        assert!(
            (f[0] + ft).abs() < 1e-9 && (f[1] + fn_).abs() < 1e-9,
            "{f:?} {ft} {fn_}"
        );
    }

    #[test]
    fn is_a_dissipative_rate_independent_law() {
        check_rate_independent(&law(0.15, 0.15), true);
        check_rate_independent(&law(0.109, 0.137), false);
    }

    #[test]
    fn belly_friction_is_direction_dependent_and_load_weighted() {
        let g = GranularSurface::new(0.8, 0.0, 0.1, 0.3, 1.0, 1e-6).unwrap();
        let ctx = NodeContext {
            contact: 1.0,
            load: 2.0,
        };
        let fwd = g.force([1.0, 0.0], [1.0, 0.0], ctx).f[0];
        let back = g.force([-1.0, 0.0], [1.0, 0.0], ctx).f[0];
        // The wall term along the body vanishes with mu_skin = 0: only belly friction remains.
        assert!(
            (fwd + 0.2).abs() < 1e-6 && (back - 0.6).abs() < 1e-6,
            "{fwd} {back}"
        );
    }

    #[test]
    fn rejects_negative_friction() {
        assert!(GranularSurface::new(0.8, -0.1, 0.1, 0.1, 1.0, 1e-3).is_err());
        assert!(GranularSurface::new(0.8, 0.1, -0.1, 0.1, 1.0, 1e-3).is_err());
        assert!(GranularSurface::new(0.0, 0.1, 0.1, 0.1, 1.0, 1e-3).is_err());
    }
}
