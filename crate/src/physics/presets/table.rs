//! The table of the paper's systems (Tables S1/S2 of Rieser, Chong et al. 2024): one [`Row`]
//! per preset with the values as printed and where each comes from; `super::preset_of` makes
//! the preset of a row. Units as in [`super`].

use super::{Length, MeanSd, Range};
use crate::physics::params::ModelParams;
use crate::physics::substrate::Substrate;

/// One system as Tables S1/S2 give it: a row of [`TABLE`].
pub(super) struct Row {
    /// Identifier (`--preset NAME`).
    pub(super) name: &'static str,
    /// Animal, substrate and data-set notes.
    pub(super) description: &'static str,
    /// The law's parameters the paper gives ("RFT relation", "RFT penetration depth", friction,
    /// mass); everything else takes the catalogue's defaults.
    pub(super) params: ModelParams,
    /// Sidewinding contact (a, and the mean fraction on the ground from which b is derived).
    pub(super) contact: Option<Contact>,
    /// "Spatial frequency, n": mean ± sd.
    pub(super) waves: MeanSd,
    /// "Average body curvatures, κ_mλ_s": mean ± sd.
    pub(super) amplitude: MeanSd,
    /// "Displacement [BL/cycle]": mean ± sd.
    pub(super) displacement: MeanSd,
    /// "Body length" (Table S1) or "Total body length" (Table S2).
    pub(super) body_length: Length,
    /// The table of n, κ_mλ_s, the displacement and every sd of the row.
    pub(super) table: &'static str,
    /// Where the numbers come from (the paper's table and the studies it cites).
    pub(super) source: &'static str,
    /// The inputs an uncertainty band varies, in the order they are offered.
    pub(super) varied: &'static [Varied],
    /// The figure panel where the paper plots this system.
    pub(super) figure: &'static str,
    /// "Average track angle, φ" in degrees (Table S2).
    pub(super) track_angle: Option<MeanSd>,
}

/// Sidewinding contact: vertical-wave amplitude a and the mean contact fraction.
#[derive(Clone, Copy)]
pub(super) struct Contact {
    pub(super) a: f64,
    pub(super) mean_fraction: f64,
}

/// An input an uncertainty band varies.
pub(super) enum Varied {
    /// The row's n ± sd.
    Waves,
    /// The row's κ_mλ_s ± sd.
    Amplitude,
    /// The row's value of a law parameter ± this sd of its table.
    Param(&'static str, f64),
    /// A range from elsewhere in the paper.
    Range(Range),
}

/// Mean ± sd.
const fn mean_sd(mean: f64, sd: f64) -> MeanSd {
    MeanSd { mean, sd }
}

/// A length in mm.
const fn mm(value: f64) -> Length {
    Length { value, unit: MM }
}

/// A length in cm.
const fn cm(value: f64) -> Length {
    Length { value, unit: CM }
}

const S1: &str = "Table S1";
const S2: &str = "Table S2";
const MM: &str = "mm";
const CM: &str = "cm";

/// The SI's sidewinding contact a = 15 with the text's 34 % of the body on the ground (module
/// doc: b derived from the mean, not the printed b = 0.5).
const SIDEWINDING: Contact = Contact {
    a: 15.0,
    mean_fraction: 0.34,
};

/// Total body length of *Cr. cerastes* (Table S2, the same on every substrate).
const SIDEWINDER_LENGTH: Length = cm(48.6);

/// A sidewinder on an oak board (Table S2): Coulomb friction with the catalogue's Hu et al. 2009
/// coefficients under the sidewinding contact (module doc).
const BOARD: ModelParams = ModelParams {
    substrate: Some(Substrate::Sidewinding),
    base_substrate: Some(Substrate::Coulomb),
    ..ModelParams::EMPTY
};

/// The paper's systems, in its order. Values from Tables S1/S2 unless a comment says otherwise.
pub(super) static TABLE: [Row; 7] = [
    Row {
        name: "c-elegans",
        description: "C. elegans swimming in buffer (viscous RFT, drag ratio 1.5)",
        // "RFT relation: viscous fluid; c⊥/c∥ = 1.5".
        params: ModelParams {
            substrate: Some(Substrate::Viscous),
            drag_ratio: Some(1.5),
            ..ModelParams::EMPTY
        },
        contact: None,
        waves: mean_sd(0.73, 0.10),
        amplitude: mean_sd(7.9, 1.1),
        displacement: mean_sd(0.20, 0.06),
        body_length: mm(1.1),
        table: S1,
        source: "Rieser, Chong et al. 2024 Table S1; Fang-Yen et al. 2010",
        varied: &[
            // Fig. 6E plots the worm's curves at three drag ratios.
            Varied::Range(Range {
                name: "drag_ratio",
                lo: 1.5,
                hi: 2.5,
                source: "Fig. 6E (d_a = 1.5, 2, 2.5)",
            }),
            Varied::Waves,
            Varied::Amplitude,
        ],
        figure: "5A",
        track_angle: None,
    },
    Row {
        name: "sandfish",
        description: "Sandfish lizard S. scincus swimming in 0.3 mm glass beads at 7.6 cm (tracked data, kappa*lambda 4.3; the Sharpe 2015 per-cycle data set has 7.5)",
        // "subsurface granular", "RFT penetration depth 7.6 cm".
        params: ModelParams {
            substrate: Some(Substrate::GranularSubsurface),
            depth: Some(7.6),
            ..ModelParams::EMPTY
        },
        contact: None,
        waves: mean_sd(1.0, 0.1),
        // The first of the two κ_mλ_s data sets (module doc).
        amplitude: mean_sd(4.3, 1.2),
        displacement: mean_sd(0.27, 0.09),
        body_length: cm(10.6),
        table: S1,
        source: "Rieser, Chong et al. 2024 Table S1; Maladen et al. 2009; Sharpe et al. 2015",
        varied: &[Varied::Waves, Varied::Amplitude],
        figure: "5B",
        track_angle: None,
    },
    Row {
        name: "shovelnose-subsurface",
        description: "Shovel-nosed snake Ch. occipitalis inside 0.3 mm glass beads at 7.6 cm (two-PC projection, kappa*lambda 4.1; previously reported 6.0)",
        params: ModelParams {
            substrate: Some(Substrate::GranularSubsurface),
            depth: Some(7.6),
            ..ModelParams::EMPTY
        },
        contact: None,
        waves: mean_sd(3.5, 0.7),
        // The first of the two κ_mλ_s data sets (module doc).
        amplitude: mean_sd(4.1, 1.7),
        displacement: mean_sd(0.16, 0.04),
        body_length: cm(31.8),
        table: S1,
        source: "Rieser, Chong et al. 2024 Table S1; Sharpe et al. 2015",
        varied: &[Varied::Waves, Varied::Amplitude],
        figure: "5C",
        track_angle: None,
    },
    Row {
        name: "shovelnose-surface",
        description: "Shovel-nosed snake Ch. occipitalis on the surface of 0.3 mm glass beads, track depth 0.8 cm, skin friction 0.109, belly friction 0.109 forward / 0.137 backward, weight 16.4 g (0.016 N per 3.8 cm plate length of a 38 cm body)",
        // "surface granular", depth 0.8 cm, skin–grain friction μ = 0.109 (Table S1); the
        // backward belly friction 0.137 from Schiebel et al. 2020; the weight per plate length
        // from the mass 16.4 g (crate::physics::rft::granular_surface).
        params: ModelParams {
            substrate: Some(Substrate::GranularSurface),
            depth: Some(0.8),
            mu: Some(0.109),
            mu_backward: Some(0.137),
            weight: Some(0.016),
            ..ModelParams::EMPTY
        },
        contact: None,
        waves: mean_sd(1.90, 0.14),
        amplitude: mean_sd(5.1, 0.7),
        displacement: mean_sd(0.44, 0.03),
        body_length: cm(38.0),
        table: S1,
        source: "Rieser, Chong et al. 2024 Table S1; Schiebel et al. 2020; Sharpe et al. 2015",
        // μ = 0.109 ± 0.016.
        varied: &[Varied::Waves, Varied::Amplitude, Varied::Param("mu", 0.016)],
        figure: "5D",
        track_angle: None,
    },
    Row {
        name: "sidewinder",
        description: "Sidewinder rattlesnake Cr. cerastes sidewinding on sand: surface granular RFT at 1.2 cm with friction 0.2, weight 98 g (0.075 N per 3.8 cm plate length of a 48.6 cm body), contact a = 15, b = 7.23 (34% mean contact as the text says; the printed b = 0.5 gives 49%)",
        // "surface granular", depth 1.2 cm (Table S2); friction 0.2 and the weight per plate
        // length of the 98 g body as for the shovel-nosed snake (Marvi et al. 2014).
        params: ModelParams {
            substrate: Some(Substrate::Sidewinding),
            base_substrate: Some(Substrate::GranularSurface),
            depth: Some(1.2),
            mu: Some(0.2),
            weight: Some(0.075),
            ..ModelParams::EMPTY
        },
        contact: Some(SIDEWINDING),
        waves: mean_sd(1.50, 0.19),
        amplitude: mean_sd(8.2, 1.8),
        displacement: mean_sd(0.49, 0.03),
        body_length: SIDEWINDER_LENGTH,
        table: S2,
        source: "Rieser, Chong et al. 2024 Table S2; Marvi et al. 2014; Astley et al. 2015",
        varied: &[Varied::Waves, Varied::Amplitude],
        figure: "9C",
        track_angle: Some(mean_sd(38.1, 8.1)),
    },
    Row {
        name: "sidewinder-smooth-board",
        description: "Sidewinder rattlesnake Cr. cerastes on a smooth oak board: Coulomb friction 0.11 forward / 0.14 backward / 0.19 transverse (Hu et al. 2009; the paper gives none), contact a = 15, b = 7.23",
        params: BOARD,
        contact: Some(SIDEWINDING),
        waves: mean_sd(1.51, 0.15),
        amplitude: mean_sd(8.8, 1.5),
        displacement: mean_sd(0.58, 0.05),
        body_length: SIDEWINDER_LENGTH,
        table: S2,
        source: "Rieser, Chong et al. 2024 Table S2; Hu et al. 2009 (friction)",
        varied: &[Varied::Waves, Varied::Amplitude],
        figure: "9C",
        track_angle: Some(mean_sd(29.7, 7.3)),
    },
    Row {
        name: "sidewinder-rough-board",
        description: "Sidewinder rattlesnake Cr. cerastes on an oak board roughened with glass beads: Coulomb friction as on the smooth board (no coefficients in the paper), contact a = 15, b = 7.23",
        params: BOARD,
        contact: Some(SIDEWINDING),
        waves: mean_sd(1.53, 0.13),
        amplitude: mean_sd(8.9, 1.4),
        displacement: mean_sd(0.58, 0.05),
        body_length: SIDEWINDER_LENGTH,
        table: S2,
        source: "Rieser, Chong et al. 2024 Table S2; Hu et al. 2009 (friction)",
        varied: &[Varied::Waves, Varied::Amplitude],
        figure: "9C",
        track_angle: Some(mean_sd(28.6, 7.3)),
    },
];
