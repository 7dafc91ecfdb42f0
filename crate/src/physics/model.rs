//! The analysed system built: substrate (force law), body (shape basis) and body frame.
//!
//! [`ModelParams::build`] resolves the preset ([`crate::physics::presets`]), fills every
//! parameter still unset from the catalogue ([`crate::physics::substrate`]), checks it against
//! its range and returns a [`Swimmer`], which evaluates the body velocity ξ(α, α̇) of SI Eq.
//! "F_total = 0" for any shape and shape velocity. The `mu` shorthand sets every friction
//! coefficient of the law (and `mu_skin`) that is not given explicitly.

use crate::error::{require_range, Error, Result};
use crate::physics::body::{posture, Frame, Posture, ShapeBasis};
use crate::physics::contact::SidewindingContact;
use crate::physics::params::ModelParams;
use crate::physics::presets;
use crate::physics::rft::{
    Coulomb, ForceLaw, GranularSubsurface, GranularSurface, NodeContext, Viscous,
};
use crate::physics::solve::{body_velocity, SolverStats};
use crate::physics::substrate::{Substrate, DEFAULT_BASE};

impl ModelParams {
    /// The force law `substrate` (not `sidewinding`) from these parameters.
    fn law(&self, substrate: Substrate) -> Result<Box<dyn ForceLaw>> {
        let v = |key: &str| self.resolved_value(substrate, key);
        Ok(match substrate {
            Substrate::Viscous => Box::new(Viscous::new(v("drag_ratio")?)?),
            Substrate::GranularSubsurface => Box::new(GranularSubsurface::with_coefficients(
                v("c_s")?,
                v("c_f")?,
                v("c_l")?,
                v("gamma")?,
                v("depth")?,
                v("regularization")?,
            )?),
            Substrate::GranularSurface => Box::new(GranularSurface::new(
                v("depth")?,
                v("mu_skin")?,
                v("mu_forward")?,
                v("mu_backward")?,
                v("weight")?,
                v("regularization")?,
            )?),
            Substrate::Coulomb => Box::new(Coulomb::new(
                v("mu_forward")?,
                v("mu_backward")?,
                v("mu_transverse")?,
                v("weight")?,
                v("regularization")?,
            )?),
            Substrate::Sidewinding => {
                return Err(Error::param(
                    "base_substrate",
                    "must be a force law, not `sidewinding`",
                ))
            }
        })
    }

    /// Resolves the preset, validates every parameter and builds the swimmer.
    pub fn build(&self) -> Result<Swimmer> {
        let p = presets::resolve(self)?;
        p.validate()?;
        let substrate = p.substrate();
        let body = |key: &str| p.resolved_value(substrate, key);
        let waves = body("waves")?;
        let segments = body("segments")? as usize;
        let directions = body("directions")? as usize;
        if waves * 8.0 > segments as f64 {
            return Err(Error::param(
                "waves",
                format!(
                    "{waves} waves need at least {} segments (8 per wave), got {segments}",
                    (waves * 8.0).ceil()
                ),
            ));
        }
        let basis = ShapeBasis::serpenoid(waves, segments)?;
        if substrate == Substrate::Sidewinding {
            let base = p.base_substrate.unwrap_or(DEFAULT_BASE);
            let law = p.law(base)?;
            let contact = SidewindingContact::new(body("contact_a")?, body("contact_b")?, waves)?;
            return Ok(Swimmer::new(law, basis, p.frame(), directions)?.with_contact(contact));
        }
        Swimmer::new(p.law(substrate)?, basis, p.frame(), directions)
    }
}

/// A body in a medium, ready to evaluate body velocities.
#[derive(Debug)]
pub struct Swimmer {
    law: Box<dyn ForceLaw>,
    basis: ShapeBasis,
    frame: Frame,
    directions: usize,
    contact: Option<SidewindingContact>,
}

impl Swimmer {
    /// A swimmer from its parts (for custom laws and PCA-derived bases), in full contact.
    pub fn new(
        law: Box<dyn ForceLaw>,
        basis: ShapeBasis,
        frame: Frame,
        directions: usize,
    ) -> Result<Self> {
        require_range("directions", directions, 3, 360)?;
        Ok(Swimmer {
            law,
            basis,
            frame,
            directions,
            contact: None,
        })
    }

    /// The same swimmer with sidewinding contact.
    pub fn with_contact(mut self, contact: SidewindingContact) -> Self {
        self.contact = Some(contact);
        self
    }

    /// The same swimmer with its law transformed by `f` (e.g. wrapped or rescaled).
    pub fn map_law(mut self, f: impl FnOnce(Box<dyn ForceLaw>) -> Box<dyn ForceLaw>) -> Self {
        self.law = f(self.law);
        self
    }

    /// The force law.
    pub fn law(&self) -> &dyn ForceLaw {
        self.law.as_ref()
    }

    /// The body's curvature modes.
    pub fn basis(&self) -> &ShapeBasis {
        &self.basis
    }

    /// The requested body frame (postures of the mpc frame are in the mean frame).
    pub fn frame(&self) -> Frame {
        self.frame
    }

    /// Regression directions for nonlinear laws.
    pub fn directions(&self) -> usize {
        self.directions
    }

    /// The backbone at shape `alpha` in the swimmer's frame.
    pub fn posture(&self, alpha: [f64; 2]) -> Result<Posture> {
        posture(&self.basis, alpha, self.frame)
    }

    /// The sidewinding contact model, if any.
    pub fn contact_model(&self) -> Option<&SidewindingContact> {
        self.contact.as_ref()
    }

    /// Contact state of every node at shape `alpha` (full contact without a contact model).
    pub fn contact(&self, alpha: [f64; 2], posture: &Posture) -> Result<Vec<NodeContext>> {
        match &self.contact {
            None => Ok(vec![NodeContext::FULL; posture.pos.len()]),
            Some(c) => c.contexts(alpha, posture),
        }
    }

    /// Fraction ∫ c ds of the body on the ground at shape `alpha` (1 without a contact model).
    pub fn contact_fraction(&self, alpha: [f64; 2]) -> Result<f64> {
        match &self.contact {
            None => Ok(1.0),
            Some(c) => Ok(c.fraction(alpha, &self.posture(alpha)?)),
        }
    }

    /// Body velocity ξ(α, α̇) from the full (possibly nonlinear) force balance.
    pub fn body_velocity(
        &self,
        alpha: [f64; 2],
        alpha_dot: [f64; 2],
        stats: &mut SolverStats,
    ) -> Result<[f64; 3]> {
        let p = self.posture(alpha)?;
        let ctx = self.contact(alpha, &p)?;
        body_velocity(self.law.as_ref(), &p, &ctx, alpha_dot, stats)
    }

    /// ξ(α, α̇) for several shape velocities at one shape (posture and contact built once).
    pub fn body_velocities(
        &self,
        alpha: [f64; 2],
        alpha_dots: &[[f64; 2]],
        stats: &mut SolverStats,
    ) -> Result<Vec<[f64; 3]>> {
        let p = self.posture(alpha)?;
        let ctx = self.contact(alpha, &p)?;
        alpha_dots
            .iter()
            .map(|&d| body_velocity(self.law.as_ref(), &p, &ctx, d, stats))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_values_naming_the_field() {
        let mut p = ModelParams {
            drag_ratio: Some(-1.0),
            ..Default::default()
        };
        let msg = p.build().unwrap_err().to_string();
        assert!(msg.contains("drag_ratio"), "{msg}");
        p.drag_ratio = Some(2.0);
        p.waves = Some(0.0);
        assert!(p.build().is_err());
        p.waves = Some(4.0);
        p.segments = Some(20);
        assert!(p.build().unwrap_err().to_string().contains("8 per wave"));
    }

    #[test]
    fn mu_fills_only_the_coefficients_not_given() {
        let p = ModelParams {
            mu: Some(0.3),
            mu_backward: Some(0.5),
            ..Default::default()
        };
        let c = Substrate::Coulomb;
        assert_eq!(p.resolved_value(c, "mu_forward"), Ok(0.3));
        assert_eq!(p.resolved_value(c, "mu_backward"), Ok(0.5));
        assert_eq!(p.resolved_value(c, "weight"), Ok(1.0));
    }
}
