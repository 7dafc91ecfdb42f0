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
use crate::physics::rft::{granular_subsurface, granular_surface};
use serde::{Deserialize, Serialize};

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

const fn param(
    key: &'static str,
    label: &'static str,
    unit: &'static str,
    default: f64,
    range: (f64, f64),
) -> Param {
    Param {
        key,
        label,
        unit,
        default,
        min: range.0,
        min_exclusive: false,
        max: range.1,
        description: "",
        source: "",
    }
}

const fn positive(
    key: &'static str,
    label: &'static str,
    unit: &'static str,
    default: f64,
    max: f64,
) -> Param {
    Param {
        min_exclusive: true,
        ..param(key, label, unit, default, (0.0, max))
    }
}

const fn about(p: Param, description: &'static str, source: &'static str) -> Param {
    Param {
        description,
        source,
        ..p
    }
}

/// Friction coefficients above 5 are not kinetic friction of skin on any natural ground.
const MU_MAX: f64 = 5.0;

/// Sign regularisation ε of the rate-independent laws (see [`crate::physics::rft`]).
pub const REGULARIZATION: Param = Param {
    min_exclusive: true,
    ..about(
        param("regularization", "regularisation ε", "", 1e-2, (0.0, 0.1)),
        "width of the smoothed sign of rate-independent laws, relative to the RMS segment speed",
        "this implementation: predictions change < 0.1 % for ε = 1e-4 … 1e-2",
    )
};

/// Viscous drag ratio c⊥/c∥.
pub const DRAG_RATIO: Param = about(
    positive("drag_ratio", "drag ratio c⊥/c∥", "", 1.5, 100.0),
    "ratio of normal to tangential drag coefficients (1 = isotropic: no net motion)",
    "Rieser, Chong et al. 2024 Table S1 (C. elegans); Gray & Hancock 1955",
);

const VISCOUS: &[Param] = &[DRAG_RATIO];

const SUBSURFACE: &[Param] = &[
    about(
        positive(
            "depth",
            "depth",
            "cm",
            granular_subsurface::REFERENCE_DEPTH,
            100.0,
        ),
        "burial depth; forces scale linearly with depth (hydrostatic-like granular stress)",
        "Maladen et al. 2009 (the fit was measured at 7.6 cm)",
    ),
    about(
        positive("c_s", "C_S", "F/len", 3.21, 1e3),
        "normal force coefficient of the fit, F⊥ = C_S sin β₀",
        "Maladen et al. 2009",
    ),
    about(
        positive("c_f", "C_F", "F/len", 1.34, 1e3),
        "tangential drag coefficient, F∥ = C_F cos ψ + C_L (1 − sin ψ)",
        "Maladen et al. 2009",
    ),
    about(
        param("c_l", "C_L", "F/len", -0.82, (-1e3, 1e3)),
        "tangential correction of the fit; C_F + C_L ≥ 0",
        "Maladen et al. 2009",
    ),
    about(
        positive("gamma", "γ", "", 2.79, 100.0),
        "shape factor of the normal force, tan β₀ = γ sin ψ",
        "Maladen et al. 2009",
    ),
    REGULARIZATION,
];

const SURFACE: &[Param] = &[
    about(
        positive("depth", "depth", "cm", granular_surface::REFERENCE_DEPTH, 10.0),
        "track depth of the body in the sand; wall forces scale as (depth / 0.8 cm)²",
        "Schiebel et al. 2020 (plates dragged at 0.8 cm)",
    ),
    about(
        param("mu_skin", "μ skin", "", granular_surface::REFERENCE_SKIN_FRICTION, (0.0, MU_MAX)),
        "skin–grain friction; scales the track-wall tangential force (÷ 0.2, the fitted plate)",
        "Schiebel et al. 2020",
    ),
    about(param("mu_forward", "μ forward", "", 0.109, (0.0, MU_MAX)), "belly friction moving towards the head", "Sharpe et al. 2015"),
    about(param("mu_backward", "μ backward", "", 0.137, (0.0, MU_MAX)), "belly friction moving towards the tail", "Sharpe et al. 2015"),
    about(
        param("weight", "weight", "N", 0.016, (0.0, 1e3)),
        "belly weight on one plate length of the wall fit, m g ℓp / L (only the belly / wall ratio matters)",
        "16.4 g Ch. occipitalis, ℓp ≈ L/10 (see crate::physics::rft::granular_surface)",
    ),
    REGULARIZATION,
];

const COULOMB: &[Param] = &[
    about(
        param("mu_forward", "μ forward", "", 0.11, (0.0, MU_MAX)),
        "kinetic friction moving towards the head",
        "Hu et al. 2009 (milk snake)",
    ),
    about(
        param("mu_backward", "μ backward", "", 0.14, (0.0, MU_MAX)),
        "kinetic friction moving towards the tail",
        "Hu et al. 2009 (milk snake)",
    ),
    about(
        param("mu_transverse", "μ transverse", "", 0.19, (0.0, MU_MAX)),
        "kinetic friction sliding sideways",
        "Hu et al. 2009 (milk snake)",
    ),
    about(
        param("weight", "weight", "W", 1.0, (0.0, 1e3)),
        "weight per unit length, in units of W (ξ does not depend on it)",
        "Hu et al. 2009",
    ),
    REGULARIZATION,
];

const CONTACT: &[Param] = &[
    about(
        param("contact_a", "contact a", "", 15.0, (0.0, 1e3)),
        "amplitude of the vertical wave lifting the body, δ(s) = a sin(2πns + atan2(w2, w1) − π/2)",
        "Rieser, Chong et al. 2024 SI \"Changing substrate contact\"",
    ),
    about(
        param("contact_b", "contact b", "", 0.5, (-1e3, 1e3)),
        "contact offset: c(s) = 1 / (1 + exp(δ + b)); larger b lifts more of the body",
        "Rieser, Chong et al. 2024 SI \"Changing substrate contact\"",
    ),
];

/// The `mu` shorthand: fills every friction coefficient of the law (and μ_skin) not given.
pub const MU: Param = about(
    param("mu", "μ (all)", "", f64::NAN, (0.0, MU_MAX)),
    "shorthand for every friction coefficient of the law that is not given explicitly",
    "",
);

/// The law under the sidewinding contact when none is given.
pub const DEFAULT_BASE: Substrate = Substrate::GranularSurface;

/// The body and regression parameters every substrate shares.
pub const BODY: &[Param] = &[
    about(
        positive("waves", "waves n", "", 1.0, 10.0),
        "waves on the body, n = 1/λ_s in BL (animals: 0.5–4)",
        "Rieser, Chong et al. 2024 Tables S1/S2",
    ),
    about(
        param("segments", "segments", "", 100.0, (8.0, 2000.0)),
        "body segments of the RFT integral (at least 8 per wave)",
        "the paper resamples midlines to 100 points",
    ),
    about(
        param("directions", "directions", "", 8.0, (3.0, 360.0)),
        "shape-velocity directions of the connection regression (nonlinear laws)",
        "this implementation",
    ),
];

static CATALOGUE: [SubstrateSpec; 5] = [
    SubstrateSpec {
        name: "viscous",
        label: "viscous (low Re RFT)",
        description: "viscous resistive force theory, f = −c∥ (v·t) t − c⊥ (v·n) n",
        source: "Gray & Hancock 1955; Lighthill 1976",
        interactive_grid: 41,
        params: VISCOUS,
    },
    SubstrateSpec {
        name: "granular-subsurface",
        label: "granular, subsurface (sand swimming)",
        description: "granular RFT inside 0.3 mm glass beads, rate independent, linear in depth",
        source: "Maladen et al. 2009",
        interactive_grid: 21,
        params: SUBSURFACE,
    },
    SubstrateSpec {
        name: "granular-surface",
        label: "granular, surface (track + belly)",
        description: "granular RFT of a plate at the surface plus kinetic belly friction",
        source: "Schiebel et al. 2020; Sharpe et al. 2015",
        interactive_grid: 21,
        params: SURFACE,
    },
    SubstrateSpec {
        name: "coulomb",
        label: "Coulomb friction (hard ground)",
        description: "anisotropic kinetic Coulomb friction, smooth sign regularisation",
        source: "Hu et al. 2009",
        interactive_grid: 21,
        params: COULOMB,
    },
    SubstrateSpec {
        name: "sidewinding",
        label: "sidewinding (changing contact)",
        description:
            "a base law weighted by the contact c(s) = 1/(1 + exp(δ(s) + b)), constant total weight",
        source: "Rieser, Chong et al. 2024 SI; Astley et al. 2015",
        interactive_grid: 21,
        params: CONTACT,
    },
];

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
