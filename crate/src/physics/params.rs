//! What a user gives to describe the analysed system: [`ModelParams`], flat so that every field
//! maps one-to-one onto a CLI flag (`drag_ratio` ↔ `--drag-ratio`) and a key of the bindings'
//! parameter objects.
//!
//! Every field is optional, so that "given" and "not given" differ: a preset
//! ([`crate::physics::presets`]) fills exactly the fields that are not given, and the catalogue
//! ([`crate::physics::substrate`]) supplies the defaults of whatever is still unset when the
//! swimmer is built ([`crate::physics::model`]). An explicit value always wins, even when it
//! equals a default.

use crate::error::{Error, Result};
use crate::physics::body::Frame;
use crate::physics::substrate::{param_of, substrates, Substrate, BODY, MU};

/// Keys the `mu` shorthand fills when they are not given.
const MU_KEYS: [&str; 4] = ["mu_skin", "mu_forward", "mu_backward", "mu_transverse"];
use serde::{Deserialize, Serialize};

/// Substrate, law parameters, body and frame, as given.
#[derive(Debug, Clone, Default, Deserialize, Serialize, PartialEq)]
#[serde(default)]
pub struct ModelParams {
    /// The substrate (default `viscous`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub substrate: Option<Substrate>,
    /// Viscous drag ratio c⊥/c∥.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub drag_ratio: Option<f64>,
    /// Granular depth in cm (burial depth below the surface, or track depth on it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub depth: Option<f64>,
    /// Subsurface C_S.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c_s: Option<f64>,
    /// Subsurface C_F.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c_f: Option<f64>,
    /// Subsurface C_L.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c_l: Option<f64>,
    /// Subsurface γ.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gamma: Option<f64>,
    /// Shorthand for every friction coefficient not given explicitly.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu: Option<f64>,
    /// Friction moving towards the head (+t).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu_forward: Option<f64>,
    /// Friction moving towards the tail.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu_backward: Option<f64>,
    /// Friction sliding sideways (Coulomb law).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu_transverse: Option<f64>,
    /// Skin–grain friction of the surface law's track walls.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu_skin: Option<f64>,
    /// Weight per unit length for belly or Coulomb friction.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub weight: Option<f64>,
    /// Regularisation ε of rate-independent laws.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub regularization: Option<f64>,
    /// Sidewinding vertical-wave amplitude a.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_a: Option<f64>,
    /// Sidewinding contact offset b.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_b: Option<f64>,
    /// Law under the sidewinding contact.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub base_substrate: Option<Substrate>,
    /// A preset whose values fill the fields not given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// Waves on the body, n.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub waves: Option<f64>,
    /// Body segments.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub segments: Option<usize>,
    /// Body frame.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frame: Option<Frame>,
    /// Shape-velocity directions of the connection regression (nonlinear laws).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub directions: Option<usize>,
}

/// Keeps `mine` when given, else takes `theirs`.
fn or<T: Clone>(mine: &Option<T>, theirs: &Option<T>) -> Option<T> {
    mine.clone().or_else(|| theirs.clone())
}

impl ModelParams {
    /// Nothing given (the same as `default()`, usable in constants such as the preset table).
    pub const EMPTY: ModelParams = ModelParams {
        substrate: None,
        drag_ratio: None,
        depth: None,
        c_s: None,
        c_f: None,
        c_l: None,
        gamma: None,
        mu: None,
        mu_forward: None,
        mu_backward: None,
        mu_transverse: None,
        mu_skin: None,
        weight: None,
        regularization: None,
        contact_a: None,
        contact_b: None,
        base_substrate: None,
        preset: None,
        waves: None,
        segments: None,
        frame: None,
        directions: None,
    };

    /// These parameters with every field that is not given taken from `base`.
    pub fn over(&self, base: &ModelParams) -> ModelParams {
        ModelParams {
            substrate: or(&self.substrate, &base.substrate),
            drag_ratio: or(&self.drag_ratio, &base.drag_ratio),
            depth: or(&self.depth, &base.depth),
            c_s: or(&self.c_s, &base.c_s),
            c_f: or(&self.c_f, &base.c_f),
            c_l: or(&self.c_l, &base.c_l),
            gamma: or(&self.gamma, &base.gamma),
            mu: or(&self.mu, &base.mu),
            mu_forward: or(&self.mu_forward, &base.mu_forward),
            mu_backward: or(&self.mu_backward, &base.mu_backward),
            mu_transverse: or(&self.mu_transverse, &base.mu_transverse),
            mu_skin: or(&self.mu_skin, &base.mu_skin),
            weight: or(&self.weight, &base.weight),
            regularization: or(&self.regularization, &base.regularization),
            contact_a: or(&self.contact_a, &base.contact_a),
            contact_b: or(&self.contact_b, &base.contact_b),
            base_substrate: or(&self.base_substrate, &base.base_substrate),
            preset: or(&self.preset, &base.preset),
            waves: or(&self.waves, &base.waves),
            segments: or(&self.segments, &base.segments),
            frame: or(&self.frame, &base.frame),
            directions: or(&self.directions, &base.directions),
        }
    }

    /// The given value of the numeric field `key` of the catalogue (`None` if not given).
    pub fn value(&self, key: &str) -> Option<f64> {
        match key {
            "drag_ratio" => self.drag_ratio,
            "depth" => self.depth,
            "c_s" => self.c_s,
            "c_f" => self.c_f,
            "c_l" => self.c_l,
            "gamma" => self.gamma,
            "mu" => self.mu,
            "mu_forward" => self.mu_forward,
            "mu_backward" => self.mu_backward,
            "mu_transverse" => self.mu_transverse,
            "mu_skin" => self.mu_skin,
            "weight" => self.weight,
            "regularization" => self.regularization,
            "contact_a" => self.contact_a,
            "contact_b" => self.contact_b,
            "waves" => self.waves,
            "segments" => self.segments.map(|v| v as f64),
            "directions" => self.directions.map(|v| v as f64),
            _ => None,
        }
    }

    /// The value of `key` for `substrate`: given (or filled by `mu`), else the default; in range.
    pub fn resolved_value(&self, substrate: Substrate, key: &str) -> Result<f64> {
        let spec = param_of(substrate, key)?;
        let given = match self.value(key) {
            None if MU_KEYS.contains(&key) => self.mu.map(|m| MU.check(m)).transpose()?,
            v => v,
        };
        match spec.resolve(given) {
            // A coefficient filled by the shorthand is refused under the name the caller gave.
            Err(Error::Parameter { message, .. })
                if MU_KEYS.contains(&key) && self.value(key).is_none() && self.mu.is_some() =>
            {
                Err(Error::param("mu", format!("sets `{key}`, which {message}")))
            }
            r => r,
        }
    }

    /// The substrate (viscous unless given).
    pub fn substrate(&self) -> Substrate {
        self.substrate.unwrap_or(Substrate::Viscous)
    }

    /// The body frame (mean unless given).
    pub fn frame(&self) -> Frame {
        self.frame.unwrap_or(Frame::Mean)
    }

    /// Checks every given value against the catalogue, whichever law reads it: a value must
    /// lie in the range of at least one law that has the parameter.
    pub fn validate(&self) -> Result<()> {
        let all: Vec<_> = substrates()
            .iter()
            .flat_map(|s| s.params)
            .chain(BODY)
            .chain([&MU])
            .collect();
        for p in &all {
            let Some(v) = self.value(p.key) else { continue };
            let verdict = all
                .iter()
                .filter(|q| q.key == p.key)
                .map(|q| q.check(v))
                .reduce(|a, b| a.or(b));
            if let Some(Err(e)) = verdict {
                return Err(e);
            }
        }
        if self.base_substrate == Some(Substrate::Sidewinding) {
            return Err(Error::param(
                "base_substrate",
                "must be a force law, not `sidewinding`",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_is_the_default() {
        assert_eq!(ModelParams::EMPTY, ModelParams::default());
    }

    #[test]
    fn given_values_win_over_the_base_even_when_they_equal_a_default() {
        let base = ModelParams {
            waves: Some(0.73),
            drag_ratio: Some(1.5),
            ..Default::default()
        };
        let mine = ModelParams {
            waves: Some(1.0),
            ..Default::default()
        };
        let m = mine.over(&base);
        assert_eq!((m.waves, m.drag_ratio), (Some(1.0), Some(1.5)));
    }

    #[test]
    fn parses_from_json_and_checks_ranges() {
        let p: ModelParams =
            serde_json::from_str(r#"{"drag_ratio": 2, "frame": "head", "substrate": "coulomb"}"#)
                .unwrap();
        assert_eq!(
            (p.frame(), p.substrate(), p.segments),
            (Frame::Head, Substrate::Coulomb, None)
        );
        assert!(p.validate().is_ok());
        let deep = ModelParams {
            depth: Some(1e308),
            ..Default::default()
        };
        assert!(deep.validate().unwrap_err().to_string().contains("depth"));
        // 50 cm is beyond the surface law's range but a fine burial depth.
        assert!(ModelParams {
            depth: Some(50.0),
            ..Default::default()
        }
        .validate()
        .is_ok());
        assert!(ModelParams {
            waves: Some(1e6),
            ..Default::default()
        }
        .validate()
        .is_err());
    }
}
