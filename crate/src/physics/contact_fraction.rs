//! The share of a sidewinder's body on the ground (SI "Changing substrate contact" of Rieser,
//! Chong et al. 2024: "≈ 34 % of the body on the ground"): [`mean_contact_fraction`] is ∫ c ds
//! of the contact weights of [`crate::physics::contact`] averaged over a gait's phases (a
//! fraction of the body length, 1 in full contact); the contact offset that gives a chosen
//! fraction on average is [`crate::physics::contact::offset_for_mean_contact`].

use crate::error::{require_range, Result};
use crate::physics::model::Swimmer;
use crate::shape::gait::{phases, Gait};
use serde::Serialize;

/// Mean and range of the contact fraction ∫ c ds over `samples` phases of `gait` (all 1 for a
/// swimmer in full contact).
pub fn mean_contact_fraction(
    swimmer: &Swimmer,
    gait: &dyn Gait,
    samples: usize,
) -> Result<ContactFraction> {
    require_range("samples", samples, 1, 100_000)?;
    let f: Vec<f64> = phases(gait, samples)
        .iter()
        .map(|&t| swimmer.contact_fraction(gait.shape(t)))
        .collect::<Result<_>>()?;
    Ok(ContactFraction {
        mean: f.iter().sum::<f64>() / samples as f64,
        min: f.iter().copied().fold(f64::INFINITY, f64::min),
        max: f.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    })
}

/// Contact fraction over a gait.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactFraction {
    /// Mean over the cycle.
    pub mean: f64,
    /// Smallest.
    pub min: f64,
    /// Largest.
    pub max: f64,
}
