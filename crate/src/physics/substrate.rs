//! The substrate catalogue: every force law, each parameter with its default, unit, valid
//! range, one-line description and literature source. The one source of truth: the page's
//! forms, the CLI's `--help` and `substrates` command and the README table are built from
//! [`substrates`] and [`BODY`] (through the `substrates()` binding).
//!
//! Ranges are physical bounds, not numerical conveniences: a depth of 10³⁰⁸ cm or 10⁶ waves
//! on a 100-segment body is refused with the range in the message instead of producing
//! numbers. Units: lengths of the body in body lengths (BL); depth in
//! cm; forces per unit length in the units of each law (only ratios matter for ξ).

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

mod table;
use table::{about, param, CATALOGUE};
pub use table::{BODY, DEFAULT_BASE, DRAG_RATIO, MU};

/// The substrates of the paper (main text and SI "Resistive force theory").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Substrate {
    /// Viscous fluid at low Reynolds number.
    Viscous,
    /// Dry granular media, body fully buried.
    GranularSubsurface,
    /// Granular media, body crawling on the surface in its own track.
    GranularSurface,
    /// Anisotropic kinetic Coulomb friction on a hard surface.
    Coulomb,
    /// A force law weighted by the sidewinding contact pattern.
    Sidewinding,
}

impl Substrate {
    /// Every substrate, in the catalogue's order.
    pub const ALL: [Substrate; 5] = [
        Substrate::Viscous,
        Substrate::GranularSubsurface,
        Substrate::GranularSurface,
        Substrate::Coulomb,
        Substrate::Sidewinding,
    ];

    /// The kebab-case name used by the CLI and the bindings.
    pub fn name(self) -> &'static str {
        self.spec().name
    }

    /// The substrate called `name`.
    pub fn from_name(name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|s| s.name() == name)
            .ok_or_else(|| {
                let names: Vec<_> = Self::ALL.iter().map(|s| s.name()).collect();
                Error::param(
                    "substrate",
                    format!("unknown substrate `{name}` (one of: {})", names.join(", ")),
                )
            })
    }

    /// Its catalogue entry.
    pub fn spec(self) -> &'static SubstrateSpec {
        let i = Self::ALL.iter().position(|&s| s == self).unwrap_or(0);
        &CATALOGUE[i]
    }
}

/// One numeric parameter: default, unit, inclusive range [min, max] (`min_exclusive` makes
/// it (min, max]), what it means and where its default comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Param {
    /// Field of `ModelParams` (snake_case); the CLI flag is the kebab-case form.
    pub key: &'static str,
    /// Short label for forms.
    pub label: &'static str,
    /// Unit ("" when dimensionless).
    pub unit: &'static str,
    /// Default value.
    pub default: f64,
    /// Smallest accepted value.
    pub min: f64,
    /// Whether `min` itself is refused.
    pub min_exclusive: bool,
    /// Largest accepted value.
    pub max: f64,
    /// One line on what it is.
    pub description: &'static str,
    /// Literature source of the default.
    pub source: &'static str,
}

impl Param {
    /// `value` if it lies in the range, else a parameter error naming the key and the range.
    pub fn check(&self, value: f64) -> Result<f64> {
        let low_ok = if self.min_exclusive {
            value > self.min
        } else {
            value >= self.min
        };
        if value.is_finite() && low_ok && value <= self.max {
            return Ok(value);
        }
        let open = if self.min_exclusive { "(" } else { "[" };
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        Err(Error::param(
            self.key,
            format!(
                "must be in {open}{}, {}]{unit} ({}), got {value}",
                self.min, self.max, self.description
            ),
        ))
    }

    /// The given value (checked) or the default.
    pub fn resolve(&self, given: Option<f64>) -> Result<f64> {
        given.map_or(Ok(self.default), |v| self.check(v))
    }
}

/// A substrate's catalogue entry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SubstrateSpec {
    /// Kebab-case name.
    pub name: &'static str,
    /// Label for forms.
    pub label: &'static str,
    /// One line on the law.
    pub description: &'static str,
    /// Where the law comes from.
    pub source: &'static str,
    /// Grid nodes per axis the page starts with (the law's cost per node decides it).
    pub interactive_grid: usize,
    /// Its parameters (for sidewinding: the contact's; the base law's follow the base).
    pub params: &'static [Param],
}

/// Sign regularisation ε of the rate-independent laws (see [`crate::physics::rft`]).
pub const REGULARIZATION: Param = Param {
    min_exclusive: true,
    ..about(
        param("regularization", "regularisation ε", "", 1e-2, (0.0, 0.1)),
        "width of the smoothed sign of rate-independent laws, relative to the RMS segment speed",
        "this implementation: predictions change < 0.1 % for ε = 1e-4 … 1e-2",
    )
};

/// Every substrate's entry, in order.
pub fn substrates() -> &'static [SubstrateSpec] {
    &CATALOGUE
}

/// The parameter `key` of `substrate` (for sidewinding, the contact's).
pub fn param_of(substrate: Substrate, key: &str) -> Result<&'static Param> {
    substrate
        .spec()
        .params
        .iter()
        .chain(BODY)
        .find(|p| p.key == key)
        .ok_or_else(|| {
            Error::Internal(format!(
                "catalogue: `{}` has no parameter `{key}`",
                substrate.name()
            ))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_default_lies_in_its_range_and_is_documented() {
        for p in CATALOGUE.iter().flat_map(|s| s.params).chain(BODY) {
            assert_eq!(p.check(p.default), Ok(p.default), "{}", p.key);
            assert!(
                !p.description.is_empty() && !p.source.is_empty() && !p.label.is_empty(),
                "{}",
                p.key
            );
        }
        for s in Substrate::ALL {
            assert_eq!(Substrate::from_name(s.name()), Ok(s));
            assert_eq!(
                serde_json::to_string(&s).unwrap(),
                format!("\"{}\"", s.name())
            );
        }
        assert!(Substrate::from_name("honey").is_err());
    }

    #[test]
    fn out_of_range_values_name_the_key_and_range() {
        let err = DRAG_RATIO.check(0.0).unwrap_err().to_string();
        assert!(
            err.contains("drag_ratio") && err.contains("(0, 100]"),
            "{err}"
        );
        assert!(param_of(Substrate::GranularSubsurface, "depth")
            .unwrap()
            .check(1e308)
            .is_err());
        assert!(DRAG_RATIO.check(f64::NAN).is_err());
        assert_eq!(param_of(Substrate::Viscous, "waves").unwrap().default, 1.0);
    }
}
