//! Sidewinding contact: which parts of the body touch the ground, and how the weight is shared.
//!
//! Main text "Sidewinding: locomotion with changing environmental contact" and SI "Changing
//! substrate contact" of Rieser, Chong et al. 2024 (after Astley et al. 2015): a vertical
//! travelling wave, phase-locked to the in-plane wave α = (w1, w2), lifts the body,
//!
//!   δ(s) = a sin(2πns/L + atan2(w2, w1) − π/2),   c(s) = 1 / (1 + exp(δ(s) + b)),
//!
//! and c ∈ [0, 1] weights every resistive force (c = 1 on the ground, 0 lifted). With the gait of
//! [`crate::shape::gait::Circle`], atan2(w2, w1) = π/2 − t, so δ = a sin(2πns − t) while κλ_s ∝
//! cos(2πns − t): the contact patches sit at the zero-curvature straights of the wave, as observed.
//! Defaults a = 15, b = 0.5. The paper says they put ≈ 34 % of the body on the ground; what they
//! give (tests, [`SidewindingContact::fraction`]) is 49 % on average over a cycle: with a ≫ 1,
//! c ≈ 1 exactly where sin(·) < −b/a, a fraction ½ − asin(b/a)/π of every wave. With n = 1.5 waves
//! the fraction swings between 33 % and 65 % over the cycle, so 34 % is its minimum, not its mean.
//!
//! **Normal load.** The weight is carried by the parts in contact only, so the normal load per
//! unit length is renormalised in every posture: ℓ = 1 / ∫ c ds, which keeps ∫ c ℓ ds = 1 (the
//! whole weight) constant (SI "we assigned a weighted local normal force ... to ensure that the
//! total normal force ... [was] constant"). Laws that use the load (Coulomb, belly friction)
//! multiply it by c; wall and viscous forces use c alone. Units: a, b dimensionless; s in BL.

use crate::error::{require_finite, require_positive, Error, Result};
use crate::physics::body::Posture;
use crate::physics::rft::NodeContext;
use std::f64::consts::{FRAC_PI_2, TAU};

/// Smallest accepted contact fraction ∫ c ds (a body in the air cannot balance forces).
pub const MIN_FRACTION: f64 = 1e-3;
/// Phases of the in-plane wave checked for the minimum contact fraction at construction.
const PHASE_SAMPLES: usize = 64;

/// The sidewinding contact model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SidewindingContact {
    a: f64,
    b: f64,
    waves: f64,
}

impl SidewindingContact {
    /// Contact with amplitude `a`, offset `b` on a body with `waves` waves. Rejects parameters
    /// for which some posture has a contact fraction below `MIN_FRACTION`.
    pub fn new(a: f64, b: f64, waves: f64) -> Result<Self> {
        let model = SidewindingContact {
            a: require_finite("contact_a", a)?,
            b: require_finite("contact_b", b)?,
            waves: require_positive("waves", waves)?,
        };
        let segments = 200;
        let w = crate::physics::body::trapezoid_weights(segments);
        let min = (0..PHASE_SAMPLES)
            .map(|k| {
                let phi = TAU * k as f64 / PHASE_SAMPLES as f64;
                let c = model.weights([phi.cos(), phi.sin()], segments);
                c.iter().zip(&w).map(|(c, w)| c * w).sum::<f64>()
            })
            .fold(f64::INFINITY, f64::min);
        if min.is_nan() || min < MIN_FRACTION {
            return Err(Error::param(
                "contact_b",
                format!("contact fraction drops to {min:.2e} (< {MIN_FRACTION}) for a = {a}, b = {b}: the body would be lifted off the ground"),
            ));
        }
        Ok(model)
    }

    /// c(s) at the `segments + 1` body nodes for shape `alpha`.
    pub fn weights(&self, alpha: [f64; 2], segments: usize) -> Vec<f64> {
        let phase = alpha[1].atan2(alpha[0]) - FRAC_PI_2;
        (0..=segments)
            .map(|k| {
                let s = k as f64 / segments as f64;
                let delta = self.a * (TAU * self.waves * s + phase).sin();
                // exp overflows to +inf for large arguments, which correctly gives c = 0.
                1.0 / (1.0 + (delta + self.b).exp())
            })
            .collect()
    }

    /// Contact fraction ∫ c ds of the body at shape `alpha` (trapezoid rule on `posture`).
    pub fn fraction(&self, alpha: [f64; 2], posture: &Posture) -> f64 {
        let c = self.weights(alpha, posture.weights.len() - 1);
        c.iter().zip(&posture.weights).map(|(c, w)| c * w).sum()
    }

    /// Node contexts: contact c(s) and the renormalised load ℓ = 1 / ∫ c ds.
    pub fn contexts(&self, alpha: [f64; 2], posture: &Posture) -> Result<Vec<NodeContext>> {
        let c = self.weights(alpha, posture.weights.len() - 1);
        let fraction: f64 = c.iter().zip(&posture.weights).map(|(c, w)| c * w).sum();
        if fraction.is_nan() || fraction < MIN_FRACTION * 0.1 {
            return Err(Error::Internal(format!(
                "contact fraction {fraction:.2e} at shape {alpha:?}"
            )));
        }
        let load = 1.0 / fraction;
        Ok(c.into_iter()
            .map(|contact| NodeContext { contact, load })
            .collect())
    }
}

/// The contact offset b that puts the fraction `fraction` of the body on the ground on average
/// for amplitude `a` ≫ 1: c ≈ 1 where sin(·) < −b/a, a share ½ − asin(b/a)/π of each wave, so
/// b = a sin(π(½ − fraction)) (SI "Changing substrate contact": 34 % with a = 15 gives 7.23).
pub fn offset_for_mean_contact(a: f64, fraction: f64) -> f64 {
    a * (std::f64::consts::PI * (0.5 - fraction)).sin()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::body::{posture, Frame, ShapeBasis};

    #[test]
    fn default_contact_fraction_is_about_half_not_a_third() {
        // The catalogue's defaults a = 15, b = 0.5 (SI "Changing substrate contact").
        let (a, b) = (15.0, 0.5);
        let model = SidewindingContact::new(a, b, 1.5).unwrap();
        let basis = ShapeBasis::serpenoid(1.5, 300).unwrap();
        let expected = 0.5 - (b / a).asin() / std::f64::consts::PI;
        let n = 64;
        let fractions: Vec<f64> = (0..n)
            .map(|k| {
                let phi = TAU * k as f64 / n as f64;
                let alpha = [8.0 * phi.cos(), 8.0 * phi.sin()];
                model.fraction(alpha, &posture(&basis, alpha, Frame::Mean).unwrap())
            })
            .collect();
        let mean = fractions.iter().sum::<f64>() / n as f64;
        // 1.5 waves: the fraction swings with where the patches fall on the body (0.333–0.646);
        // over a cycle it averages the infinite-body value.
        assert!((mean - expected).abs() < 0.01, "{mean} vs {expected}");
        let (lo, hi) = fractions
            .iter()
            .fold((1.0f64, 0.0f64), |(l, h), f| (l.min(*f), h.max(*f)));
        assert!(
            (lo - 0.333).abs() < 0.005 && (hi - 0.646).abs() < 0.005,
            "{lo} {hi}"
        );
    }

    #[test]
    fn load_keeps_the_total_weight() {
        let model = SidewindingContact::new(15.0, 0.5, 1.5).unwrap();
        let basis = ShapeBasis::serpenoid(1.5, 100).unwrap();
        let alpha = [3.0, -5.0];
        let p = posture(&basis, alpha, Frame::Mean).unwrap();
        let ctx = model.contexts(alpha, &p).unwrap();
        let total: f64 = ctx
            .iter()
            .zip(&p.weights)
            .map(|(c, w)| c.contact * c.load * w)
            .sum();
        assert!((total - 1.0).abs() < 1e-12);
        assert!(ctx.iter().all(|c| (0.0..=1.0).contains(&c.contact)));
    }

    #[test]
    fn rejects_a_body_in_the_air() {
        assert!(SidewindingContact::new(15.0, 40.0, 1.5).is_err());
        assert!(SidewindingContact::new(f64::NAN, 0.5, 1.5).is_err());
    }
}
