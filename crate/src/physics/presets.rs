//! Presets for the paper's five systems, from Tables S1 and S2 of Rieser, Chong et al. 2024.
//!
//! The numbers are one table (`table.rs`): a row per preset as the paper prints it (the
//! shovel-nosed snake below and at the surface, the sidewinder on sand and on two boards), with
//! the table or figure each value comes from; `preset_of` makes a [`Preset`] of a row.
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
use table::{Row, Varied, TABLE};

mod table;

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

/// `mean ± sd` as a range.
fn spread(name: &'static str, m: MeanSd, source: &'static str) -> Range {
    Range {
        name,
        lo: m.mean - m.sd,
        hi: m.mean + m.sd,
        source,
    }
}

/// The [`Preset`] of a row: its parameters with n and the contact, the value of every
/// parameter its substrate reads, and its ranges.
fn preset_of(row: &Row) -> Preset {
    let contact = row.contact.map(|c| {
        (
            c.a,
            crate::physics::contact::offset_for_mean_contact(c.a, c.mean_fraction),
        )
    });
    let params = ModelParams {
        waves: Some(row.waves.mean),
        contact_a: contact.map(|c| c.0),
        contact_b: contact.map(|c| c.1),
        ..row.params.clone()
    };
    let substrate = params.substrate();
    let values = shown_keys(&params)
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
    let ranges = row
        .varied
        .iter()
        .filter_map(|v| match v {
            Varied::Waves => Some(spread("waves", row.waves, row.table)),
            Varied::Amplitude => Some(spread("amplitude", row.amplitude, row.table)),
            Varied::Param(key, sd) => params
                .value(key)
                .map(|mean| spread(key, MeanSd { mean, sd: *sd }, row.table)),
            Varied::Range(r) => Some(*r),
        })
        .collect();
    Preset {
        name: row.name,
        description: row.description,
        waves: row.waves.mean,
        values,
        params,
        amplitude: row.amplitude.mean,
        displacement: row.displacement.mean,
        displacement_sd: row.displacement.sd,
        source: row.source,
        amplitude_sd: row.amplitude.sd,
        body_length: row.body_length,
        ranges,
        figure: row.figure,
        track_angle: row.track_angle,
    }
}

/// Every preset, in the paper's order.
pub fn presets() -> &'static [Preset] {
    static PRESETS: OnceLock<Vec<Preset>> = OnceLock::new();
    PRESETS.get_or_init(|| TABLE.iter().map(preset_of).collect())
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

    #[test]
    fn every_varied_parameter_is_given_in_its_row() {
        for (row, p) in TABLE.iter().zip(presets()) {
            assert_eq!(row.varied.len(), p.ranges.len(), "{}", row.name);
            for r in &p.ranges {
                assert!(r.lo < r.hi, "{} {}", row.name, r.name);
            }
        }
    }
}
