//! Presets for the paper's five systems, from Tables S1 and S2 of Rieser, Chong et al. 2024.
//!
//! Each [`Preset`] carries the substrate and law parameters ([`ModelParams`]), the waves n, the
//! animal's average κ_mλ_s (the gait amplitude) and its measured displacement per cycle ± sd
//! (BL/cycle), for plotting against predictions. Where Table S1 gives two curvature data sets
//! we take, for both animals alike, the one measured frame by frame in the paper's two-mode
//! shape space (sandfish 4.3, tracked lead markers; shovel-nosed snake subsurface 4.1, the
//! projection onto the two PCs); the other value is named in the description.
//!
//! [`resolve`] is the preset merge: a preset fills exactly the fields its user did not give,
//! so an explicit value always wins, even when it equals a default (`--preset c-elegans
//! --waves 1` runs with one wave, `--preset sidewinder --substrate viscous` in viscous fluid).
//!
//! Each preset also carries the paper's spread of its inputs ([`Range`]: n ± sd, κ_mλ_s ± sd,
//! μ ± sd where the law reads μ, the worm's drag ratio 1.5–2.5 of Fig. 6E) for uncertainty bands,
//! the animal's body length (Tables S1/S2) for results in mm or cm per cycle, the figure panel
//! where the paper plots it, and for sidewinders the measured track angle φ.
//!
//! Sidewinding contact: the SI says a = 15, b = 0.5 put "approximately 34 %" of the body on the
//! ground, but with n = 1.5 that b gives 34 % only as the cycle's minimum (49 % on average,
//! `crate::physics::contact`). The sidewinder presets take the text's 34 % as the mean and
//! derive b from it ([`crate::physics::contact::offset_for_mean_contact`]: b = a sin(π(½ − 0.34)) ≈
//! 7.23), not from the displacement. (`--contact-b 0.5` gives the printed value back: on sand
//! the geometric prediction is then 0.48 BL against direct RFT's 0.35, the linearity ansatz at
//! its worst; with 7.23 they are 0.58 and 0.56.)
//!
//! Oak boards (Table S2): the paper names Coulomb friction but gives no coefficients and cites
//! no source for them; the only snake-skin Coulomb coefficients it builds on are those of Hu et
//! al. 2009 (0.11 forward, 0.14 backward, 0.19 transverse, the catalogue's Coulomb defaults),
//! so both boards use them and differ only in n and κ_mλ_s.
//!
//! Units: amplitude dimensionless (κλ_s), displacement in body lengths per cycle, depth in cm.

use crate::error::{Error, Result};
use crate::physics::params::ModelParams;
use crate::physics::substrate::{Substrate, DEFAULT_BASE};
use serde::Serialize;
use std::collections::BTreeMap;
use std::sync::OnceLock;

/// One of the paper's systems.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Preset {
    /// Identifier (`--preset NAME`).
    pub name: &'static str,
    /// Animal, substrate and data-set notes.
    pub description: &'static str,
    /// Model parameters (substrate, law parameters, waves).
    pub params: ModelParams,
    /// Waves n on the body.
    pub waves: f64,
    /// The value of every parameter its substrate reads (the `mu` shorthand and the
    /// catalogue's defaults resolved), for forms that show one input per parameter.
    pub values: BTreeMap<&'static str, f64>,
    /// Average κ_mλ_s of the animal.
    pub amplitude: f64,
    /// Measured displacement (BL/cycle).
    pub displacement: f64,
    /// Its standard deviation.
    pub displacement_sd: f64,
    /// Where the numbers come from.
    pub source: &'static str,
    /// Standard deviation of κ_mλ_s (Tables S1/S2).
    pub amplitude_sd: f64,
    /// The animal's body length, for results per cycle in its unit.
    pub body_length: Length,
    /// The paper's ranges of the uncertain inputs, for `--vary`.
    pub ranges: Vec<Range>,
    /// The figure panel where the paper plots this system (e.g. "5A", "9C").
    pub figure: &'static str,
    /// Measured track angle φ in degrees (sidewinders, Table S2).
    pub track_angle: Option<MeanSd>,
}

/// A length with its unit.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct Length {
    /// Value.
    pub value: f64,
    /// "mm" or "cm".
    pub unit: &'static str,
}

/// A parameter's range `lo..=hi` (a key of the model or gait parameters).
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct Range {
    /// Parameter key (`waves`, `amplitude`, `drag_ratio`, `mu`, ...).
    pub name: &'static str,
    /// Low end.
    pub lo: f64,
    /// High end.
    pub hi: f64,
    /// Where the range comes from.
    pub source: &'static str,
}

/// Mean ± sd.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct MeanSd {
    /// Mean.
    pub mean: f64,
    /// Standard deviation.
    pub sd: f64,
}

/// The paper's spread of a system's inputs and where it plots it.
struct Extras {
    amplitude_sd: f64,
    body_length: Length,
    ranges: Vec<Range>,
    figure: &'static str,
    track_angle: Option<MeanSd>,
}

/// `mean ± sd` of a table entry as a range.
fn sd(name: &'static str, mean: f64, sd: f64, source: &'static str) -> Range {
    Range {
        name,
        lo: mean - sd,
        hi: mean + sd,
        source,
    }
}

impl Preset {
    fn with(self, e: Extras) -> Preset {
        Preset {
            amplitude_sd: e.amplitude_sd,
            body_length: e.body_length,
            ranges: e.ranges,
            figure: e.figure,
            track_angle: e.track_angle,
            ..self
        }
    }
}

/// The displayed parameters of a substrate: its own, and for sidewinding the base law's too.
fn shown_keys(params: &ModelParams) -> Vec<&'static str> {
    let substrate = params.substrate();
    let mut specs = vec![substrate.spec()];
    if substrate == Substrate::Sidewinding {
        specs.push(params.base_substrate.unwrap_or(DEFAULT_BASE).spec());
    }
    specs
        .iter()
        .flat_map(|s| s.params.iter().map(|p| p.key))
        .collect()
}

fn make(
    name: &'static str,
    description: &'static str,
    (params, waves): (ModelParams, f64),
    amplitude: f64,
    (displacement, displacement_sd): (f64, f64),
    source: &'static str,
) -> Preset {
    let params = ModelParams {
        waves: Some(waves),
        ..params
    };
    let shown = shown_keys(&params);
    let substrate = params.substrate();
    let values = shown
        .into_iter()
        .filter_map(|key| {
            let owner = if substrate.spec().params.iter().any(|p| p.key == key) {
                substrate
            } else {
                params.base_substrate.unwrap_or(DEFAULT_BASE)
            };
            params.resolved_value(owner, key).ok().map(|v| (key, v))
        })
        .collect();
    let none = Length {
        value: 1.0,
        unit: "BL",
    };
    Preset {
        name,
        description,
        waves,
        values,
        params,
        amplitude,
        displacement,
        displacement_sd,
        source,
        amplitude_sd: 0.0,
        body_length: none,
        ranges: Vec::new(),
        figure: "",
        track_angle: None,
    }
}

const S1: &str = "Table S1";
const S2: &str = "Table S2";
const MM: &str = "mm";
const CM: &str = "cm";

/// The sidewinding contact of the sidewinder presets: a = 15 and the b of a 34 % mean contact.
fn sidewinding_contact() -> (Option<f64>, Option<f64>) {
    (
        Some(15.0),
        Some(crate::physics::contact::offset_for_mean_contact(15.0, 0.34)),
    )
}

/// A sidewinder on an oak board (Table S2): Coulomb friction with the catalogue's Hu et al. 2009
/// coefficients under the sidewinding contact.
fn board(
    name: &'static str,
    description: &'static str,
    waves: (f64, f64),
    amplitude: (f64, f64),
    phi: MeanSd,
) -> Preset {
    let (contact_a, contact_b) = sidewinding_contact();
    let params = ModelParams {
        substrate: Some(Substrate::Sidewinding),
        base_substrate: Some(Substrate::Coulomb),
        contact_a,
        contact_b,
        ..ModelParams::default()
    };
    make(
        name,
        description,
        (params, waves.0),
        amplitude.0,
        (0.58, 0.05),
        "Rieser, Chong et al. 2024 Table S2; Hu et al. 2009 (friction)",
    )
    .with(Extras {
        amplitude_sd: amplitude.1,
        body_length: Length {
            value: 48.6,
            unit: CM,
        },
        ranges: vec![
            sd("waves", waves.0, waves.1, S2),
            sd("amplitude", amplitude.0, amplitude.1, S2),
        ],
        figure: "9C",
        track_angle: Some(phi),
    })
}

fn build() -> Vec<Preset> {
    let base = ModelParams::default;
    let (contact_a, contact_b) = sidewinding_contact();
    vec![
        make(
            "c-elegans",
            "C. elegans swimming in buffer (viscous RFT, drag ratio 1.5)",
            (ModelParams { substrate: Some(Substrate::Viscous), drag_ratio: Some(1.5), ..base() }, 0.73),
            7.9,
            (0.20, 0.06),
            "Rieser, Chong et al. 2024 Table S1; Fang-Yen et al. 2010",
        )
        .with(Extras {
            amplitude_sd: 1.1,
            body_length: Length { value: 1.1, unit: MM },
            ranges: vec![
                Range { name: "drag_ratio", lo: 1.5, hi: 2.5, source: "Fig. 6E (d_a = 1.5, 2, 2.5)" },
                sd("waves", 0.73, 0.10, S1),
                sd("amplitude", 7.9, 1.1, S1),
            ],
            figure: "5A",
            track_angle: None,
        }),
        make(
            "sandfish",
            "Sandfish lizard S. scincus swimming in 0.3 mm glass beads at 7.6 cm (tracked data, kappa*lambda 4.3; the Sharpe 2015 per-cycle data set has 7.5)",
            (ModelParams { substrate: Some(Substrate::GranularSubsurface), depth: Some(7.6), ..base() }, 1.0),
            4.3,
            (0.27, 0.09),
            "Rieser, Chong et al. 2024 Table S1; Maladen et al. 2009; Sharpe et al. 2015",
        )
        .with(Extras {
            amplitude_sd: 1.2,
            body_length: Length { value: 10.6, unit: CM },
            ranges: vec![sd("waves", 1.0, 0.1, S1), sd("amplitude", 4.3, 1.2, S1)],
            figure: "5B",
            track_angle: None,
        }),
        make(
            "shovelnose-subsurface",
            "Shovel-nosed snake Ch. occipitalis inside 0.3 mm glass beads at 7.6 cm (two-PC projection, kappa*lambda 4.1; previously reported 6.0)",
            (ModelParams { substrate: Some(Substrate::GranularSubsurface), depth: Some(7.6), ..base() }, 3.5),
            4.1,
            (0.16, 0.04),
            "Rieser, Chong et al. 2024 Table S1; Sharpe et al. 2015",
        )
        .with(Extras {
            amplitude_sd: 1.7,
            body_length: Length { value: 31.8, unit: CM },
            ranges: vec![sd("waves", 3.5, 0.7, S1), sd("amplitude", 4.1, 1.7, S1)],
            figure: "5C",
            track_angle: None,
        }),
        make(
            "shovelnose-surface",
            "Shovel-nosed snake Ch. occipitalis on the surface of 0.3 mm glass beads, track depth 0.8 cm, skin friction 0.109, belly friction 0.109 forward / 0.137 backward, weight 16.4 g (0.016 N per 3.8 cm plate length of a 38 cm body)",
            (ModelParams {
                substrate: Some(Substrate::GranularSurface),
                depth: Some(0.8),
                mu: Some(0.109),
                mu_backward: Some(0.137),
                weight: Some(0.016),
                ..base()
            }, 1.9),
            5.1,
            (0.44, 0.03),
            "Rieser, Chong et al. 2024 Table S1; Schiebel et al. 2020; Sharpe et al. 2015",
        )
        .with(Extras {
            amplitude_sd: 0.7,
            body_length: Length { value: 38.0, unit: CM },
            ranges: vec![sd("waves", 1.90, 0.14, S1), sd("amplitude", 5.1, 0.7, S1), sd("mu", 0.109, 0.016, S1)],
            figure: "5D",
            track_angle: None,
        }),
        make(
            "sidewinder",
            "Sidewinder rattlesnake Cr. cerastes sidewinding on sand: surface granular RFT at 1.2 cm with friction 0.2, weight 98 g (0.075 N per 3.8 cm plate length of a 48.6 cm body), contact a = 15, b = 7.23 (34% mean contact as the text says; the printed b = 0.5 gives 49%)",
            (ModelParams {
                substrate: Some(Substrate::Sidewinding),
                base_substrate: Some(Substrate::GranularSurface),
                depth: Some(1.2),
                mu: Some(0.2),
                weight: Some(0.075),
                contact_a,
                contact_b,
                ..base()
            }, 1.5),
            8.2,
            (0.49, 0.03),
            "Rieser, Chong et al. 2024 Table S2; Marvi et al. 2014; Astley et al. 2015",
        )
        .with(Extras {
            amplitude_sd: 1.8,
            body_length: Length { value: 48.6, unit: CM },
            ranges: vec![sd("waves", 1.50, 0.19, S2), sd("amplitude", 8.2, 1.8, S2)],
            figure: "9C",
            track_angle: Some(MeanSd { mean: 38.1, sd: 8.1 }),
        }),
        board(
            "sidewinder-smooth-board",
            "Sidewinder rattlesnake Cr. cerastes on a smooth oak board: Coulomb friction 0.11 forward / 0.14 backward / 0.19 transverse (Hu et al. 2009; the paper gives none), contact a = 15, b = 7.23",
            (1.51, 0.15),
            (8.8, 1.5),
            MeanSd { mean: 29.7, sd: 7.3 },
        ),
        board(
            "sidewinder-rough-board",
            "Sidewinder rattlesnake Cr. cerastes on an oak board roughened with glass beads: Coulomb friction as on the smooth board (no coefficients in the paper), contact a = 15, b = 7.23",
            (1.53, 0.13),
            (8.9, 1.4),
            MeanSd { mean: 28.6, sd: 7.3 },
        ),
    ]
}

/// Every preset, in the paper's order.
pub fn presets() -> &'static [Preset] {
    static PRESETS: OnceLock<Vec<Preset>> = OnceLock::new();
    PRESETS.get_or_init(build)
}

/// The preset called `name`.
pub fn preset(name: &str) -> Result<&'static Preset> {
    presets().iter().find(|p| p.name == name).ok_or_else(|| {
        let names: Vec<_> = presets().iter().map(|p| p.name).collect();
        Error::param(
            "preset",
            format!("unknown preset `{name}` (one of: {})", names.join(", ")),
        )
    })
}

/// `params` with its preset (if any) filling every field not given; the preset name is kept
/// out of the result, so resolving twice changes nothing.
pub fn resolve(params: &ModelParams) -> Result<ModelParams> {
    let Some(name) = &params.preset else {
        return Ok(params.clone());
    };
    let base = &preset(name)?.params;
    Ok(ModelParams {
        preset: None,
        ..params.over(base)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_builds_and_serialises() {
        for p in presets() {
            let swimmer = ModelParams {
                preset: Some(p.name.into()),
                ..Default::default()
            }
            .build();
            assert!(swimmer.is_ok(), "{}: {swimmer:?}", p.name);
            assert_eq!(Some(p.waves), p.params.waves);
            assert!(
                p.values.len() >= p.params.substrate().spec().params.len(),
                "{}",
                p.name
            );
            let json = serde_json::to_string(p).unwrap();
            assert!(json.contains(p.name));
        }
        assert_eq!(presets().len(), 7);
        assert_eq!(
            preset("shovelnose-surface").unwrap().values["mu_forward"],
            0.109,
            "mu fills mu_forward"
        );
    }

    #[test]
    fn explicit_values_override_the_preset_even_at_the_default() {
        let given = |m: ModelParams| {
            resolve(&ModelParams {
                preset: Some("c-elegans".into()),
                ..m
            })
            .unwrap()
        };
        let r = given(ModelParams {
            waves: Some(1.0),
            ..Default::default()
        });
        assert_eq!(
            (r.substrate, r.drag_ratio, r.waves),
            (Some(Substrate::Viscous), Some(1.5), Some(1.0))
        );
        let r = resolve(&ModelParams {
            preset: Some("sidewinder".into()),
            substrate: Some(Substrate::Viscous),
            ..Default::default()
        })
        .unwrap();
        assert_eq!(r.substrate, Some(Substrate::Viscous));
        assert!(preset("eel").is_err());
    }
}
