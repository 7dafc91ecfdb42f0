//! The catalogue as data: every law's parameters (key, label, unit, default, valid range,
//! description, source) and one [`SubstrateSpec`] per substrate, in the order listed to users.
//! Units as in [`super`]: depth in cm, lengths in body lengths (BL), forces per unit length in
//! each law's own units; friction coefficients are bounded by `MU_MAX`.

use super::{Param, Substrate, SubstrateSpec, REGULARIZATION};
use crate::physics::rft::{granular_subsurface, granular_surface};

pub(super) const fn param(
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

pub(super) const fn about(p: Param, description: &'static str, source: &'static str) -> Param {
    Param {
        description,
        source,
        ..p
    }
}

/// Friction coefficients above 5 are not kinetic friction of skin on any natural ground.
const MU_MAX: f64 = 5.0;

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
        positive("mu_transverse", "μ transverse", "", 0.19, MU_MAX),
        "kinetic friction sliding sideways (> 0: else nothing resists it and the balance has no unique solution)",
        "Hu et al. 2009 (milk snake)",
    ),
    about(
        positive("weight", "weight", "W", 1.0, 1e3),
        "weight per unit length, in units of W (ξ does not depend on it; > 0: without a load there is no friction)",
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

pub(super) static CATALOGUE: [SubstrateSpec; 5] = [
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
