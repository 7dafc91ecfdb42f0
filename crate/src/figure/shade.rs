//! A shaded band between two curves over the same abscissae (an uncertainty band: min..max of
//! a curve over varied parameters, crate::analysis::bands), drawn at 20 % opacity in its
//! series colour and broken where a value is withheld.

use super::bad_input;
use crate::error::Result;
use serde::Deserialize;

/// Opacity of every band.
pub const OPACITY: f64 = 0.2;

#[derive(Debug, Deserialize, Clone)]
pub struct Shade {
    pub label: String,
    pub x: Vec<f64>,
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
    /// Series colour index ([`super::palette::series`]).
    #[serde(default)]
    pub color: usize,
}

impl Shade {
    /// Refuses a band whose `x`, `lo` and `hi` differ in length.
    pub fn check(&self) -> Result<()> {
        if self.x.len() != self.lo.len() || self.x.len() != self.hi.len() {
            return Err(bad_input(format!(
                "band `{}`: x, lo and hi differ in length",
                self.label
            )));
        }
        Ok(())
    }

    /// The band's closed outlines, one per run of two or more consecutive abscissae where
    /// `lo` and `hi` are finite (a withheld value breaks the band, it is not bridged): `hi`
    /// from the run's first abscissa to its last, then `lo` back.
    pub fn outlines(&self) -> Vec<Vec<(f64, f64)>> {
        let shown =
            |k: usize| self.x[k].is_finite() && self.lo[k].is_finite() && self.hi[k].is_finite();
        let mut runs: Vec<std::ops::Range<usize>> = Vec::new();
        for k in (0..self.x.len()).filter(|&k| shown(k)) {
            match runs.last_mut() {
                Some(r) if r.end == k => r.end = k + 1,
                _ => runs.push(k..k + 1),
            }
        }
        runs.into_iter()
            .filter(|r| r.len() >= 2)
            .map(|r| {
                let upper = r.clone().map(|k| (self.x[k], self.hi[k]));
                upper
                    .chain(r.rev().map(|k| (self.x[k], self.lo[k])))
                    .collect()
            })
            .collect()
    }

    /// Every value the band spans (for axis ranges).
    pub fn values(&self) -> impl Iterator<Item = f64> + '_ {
        self.lo.iter().chain(&self.hi).copied()
    }
}
