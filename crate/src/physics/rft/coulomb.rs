//! Anisotropic kinetic Coulomb friction on a hard surface.
//!
//! Hu, Nirody, Scott & Shelley (PNAS 2009), used by Rieser, Chong et al. 2024 for sidewinding on
//! oak boards (Table S2): with v̂ the unit velocity,
//!
//!   f = −W ℓ c [μ_t (v̂·n) n + (μ_f H(v̂·t) + μ_b (1 − H(v̂·t))) (v̂·t) t],
//!
//! W the weight per unit length, ℓ the normal-load share ([`NodeContext::load`]), c the contact
//! weight, μ_f for motion towards the head (+t), μ_b backwards, μ_t sideways. Defaults
//! ([`crate::physics::substrates`]) are Hu et al.'s milk-snake values. Units: force per unit length in
//! units of W (ξ does not depend on W, so W = 1). Validity: dry sliding, no stiction, no
//! scale anchoring.
//!
//! **Regularisation.** v̂ → v / √(|v|² + ε²) (see `super::direction`) and the Heaviside
//! H(x) → ½ (1 + x / √(x² + ε²)), both with the same dimensionless width ε (relative to the RMS
//! shape-change speed): friction then grows smoothly from 0 over |v| ≲ ε instead of jumping, so
//! the Newton Jacobian is finite; for |v| ≫ ε the law is Coulomb's to O(ε²).

use super::{
    direction, opposing, require_force_unit, require_regularization, smooth_sign, ForceLaw,
    NodeContext, SegmentForce,
};
use crate::error::{require_non_negative, Error, Result};

/// Hu et al. 2009 anisotropic Coulomb friction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coulomb {
    mu_forward: f64,
    mu_backward: f64,
    mu_transverse: f64,
    weight: f64,
    eps: f64,
}

impl Coulomb {
    /// Friction with coefficients μ_f, μ_b, μ_t ≥ 0 (not all zero), weight W > 0 per unit
    /// length and regularisation ε.
    pub fn new(
        mu_forward: f64,
        mu_backward: f64,
        mu_transverse: f64,
        weight: f64,
        eps: f64,
    ) -> Result<Self> {
        let law = Coulomb {
            mu_forward: require_non_negative("mu_forward", mu_forward)?,
            mu_backward: require_non_negative("mu_backward", mu_backward)?,
            mu_transverse: require_non_negative("mu_transverse", mu_transverse)?,
            weight: require_non_negative("weight", weight)?,
            eps: require_regularization(eps)?,
        };
        if law.weight == 0.0 {
            return Err(Error::param("weight", "must be > 0 for Coulomb friction, got 0 (without a normal load there is no friction, and the balance has no unique solution)"));
        }
        if law.mu_transverse == 0.0 {
            return Err(Error::param("mu_transverse", "must be > 0 for Coulomb friction, got 0 (nothing resists sideways sliding, and the balance has no unique solution)"));
        }
        if law.mu_forward == 0.0 && law.mu_backward == 0.0 {
            return Err(Error::param("mu_forward", "mu_forward or mu_backward must be > 0 for Coulomb friction, both are 0 (nothing resists sliding along the body)"));
        }
        require_force_unit(
            "weight",
            law.force_unit(),
            &format!("weight {weight} times friction {}", law.mu_max()),
        )?;
        Ok(law)
    }

    fn mu_max(&self) -> f64 {
        self.mu_forward
            .max(self.mu_backward)
            .max(self.mu_transverse)
    }
}

impl ForceLaw for Coulomb {
    fn force(&self, v: [f64; 2], t: [f64; 2], ctx: NodeContext) -> SegmentForce {
        let (c, s) = direction(v, t, self.eps);
        let h = (smooth_sign(c, self.eps) + 1.0) * 0.5;
        let mu_t = self.mu_backward + (self.mu_forward - self.mu_backward) * h;
        let k = self.weight * ctx.load * ctx.contact;
        opposing(mu_t * c * k, s * (self.mu_transverse * k), t)
    }

    fn rate_independent(&self) -> bool {
        true
    }

    /// P is built from ĉ (even under the mirror image) and Q from ŝ times even functions.
    fn is_mirror_symmetric(&self) -> bool {
        true
    }

    /// The smooth Heaviside turns into 1 − H under v → −v, so only equal μ_f, μ_b keep f odd.
    fn is_odd(&self) -> bool {
        self.mu_forward == self.mu_backward
    }

    fn force_parameter(&self) -> Option<&'static str> {
        Some("weight")
    }

    /// The largest sliding friction, W μ_max.
    fn force_unit(&self) -> f64 {
        self.weight * self.mu_max()
    }
}

#[cfg(test)]
mod tests {
    use super::super::check_rate_independent;
    use super::*;

    #[test]
    fn matches_hu_et_al_away_from_zero() {
        let law = Coulomb::new(0.1, 0.3, 0.5, 2.0, 1e-6).unwrap();
        let t = [1.0, 0.0];
        let f = law.force([3.0, 4.0], t, NodeContext::FULL).f;
        assert!(
            (f[0] + 2.0 * 0.1 * 0.6).abs() < 1e-9 && (f[1] + 2.0 * 0.5 * 0.8).abs() < 1e-9,
            "{f:?}"
        );
        let b = law.force([-3.0, 4.0], t, NodeContext::FULL).f;
        assert!((b[0] - 2.0 * 0.3 * 0.6).abs() < 1e-9, "{b:?}");
    }

    #[test]
    fn is_a_dissipative_rate_independent_law() {
        check_rate_independent(&Coulomb::new(0.2, 0.2, 0.4, 1.0, 1e-3).unwrap(), true);
        check_rate_independent(&Coulomb::new(0.11, 0.14, 0.19, 1.0, 1e-3).unwrap(), false);
    }

    #[test]
    fn rejects_negative_or_degenerate_friction() {
        assert!(Coulomb::new(-0.1, 0.1, 0.1, 1.0, 1e-3).is_err());
        assert!(Coulomb::new(0.1, 0.1, 0.0, 1.0, 1e-3).is_err());
        assert!(Coulomb::new(0.1, 0.1, 0.1, 1.0, 0.5).is_err());
    }
}
