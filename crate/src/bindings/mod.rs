//! wasm-bindgen exports: the only module that touches JavaScript.
//!
//! Small structured inputs and results cross the boundary through serde-wasm-bindgen as plain
//! objects with snake_case keys; bulk grids cross as `Float64Array`s in row-major order (index
//! `i * m + j`, i = w1 index, j = w2 index). Every export returns `Result<_, JsError>`, so JS
//! receives a real `Error` whose message is the core's one-line [`crate::Error`] text
//! (messages of internal errors start with `internal error`).
//!
//! Sub-modules mirror the page's panels: `kinematics` (data, PCA), `physics` (connection,
//! height function, predictions), `geometry` (gait integrals, curves, the optimiser),
//! `animation` (the body along the direct RFT trajectory), `directional` (the directional
//! connection sampled by the pool, read while a gait is dragged) and `plots` (the figures of
//! [`crate::figure`] on the page's canvases on the main thread, or to SVG).

mod analysis;
mod animation;
mod assembly;
mod directional;
mod geometry;
mod kinematics;
mod locomotion;
mod physics;
#[cfg(feature = "figures")]
mod plots;
mod science;
mod wire;
mod work;

pub use analysis::{connection_rows, plan, rft_net, sampled_rows, Analysis};
pub use animation::animation;
pub use assembly::{cold_probes, Assembly};
pub use directional::{compare, directional_band, directional_rows, DirectionalField};
pub use geometry::{analysis_options, curve, gait_integral, optimize, sweep, HeightField};
pub use kinematics::{
    example_csv, midline_kind, observed_path, pca, preset_example, reader_limits, PcaReader,
};
pub use physics::{connection, height, predict, presets, substrates};
#[cfg(feature = "figures")]
pub use plots::{
    plot_body, plot_covariance, plot_curve, plot_density, plot_height, plot_modes, plot_optimum,
    plot_performance, plot_variance,
};
pub use work::work;

use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The crate version, for bug reports.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// Turns a core error into a JS `Error`.
pub(crate) fn js_error(e: crate::Error) -> JsError {
    JsError::new(&e.to_string())
}

/// Reads a parameter object (undefined or null = all defaults) as JSON.
pub(crate) fn to_json(value: JsValue) -> Result<serde_json::Value, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(serde_json::Value::Object(Default::default()));
    }
    serde_wasm_bindgen::from_value(value)
        .map_err(|e| JsError::new(&format!("invalid parameters: {e}")))
}

/// Reads a parameter object, refusing keys outside `allowed` (typos must not silently fall
/// back to defaults).
pub(crate) fn from_js<T: DeserializeOwned>(
    value: JsValue,
    allowed: &[String],
) -> Result<T, JsError> {
    from_json(to_json(value)?, allowed)
}

/// [`from_js`] for a value already converted to JSON.
pub(crate) fn from_json<T: DeserializeOwned>(
    json: serde_json::Value,
    allowed: &[String],
) -> Result<T, JsError> {
    if let Some(obj) = json.as_object() {
        if let Some(key) = obj.keys().find(|k| !allowed.contains(k)) {
            return Err(JsError::new(&format!(
                "invalid parameter `{key}`: unknown (expected one of: {})",
                allowed.join(", ")
            )));
        }
    } else {
        return Err(JsError::new("invalid parameters: expected an object"));
    }
    serde_json::from_value(json.clone()).map_err(|e| {
        JsError::new(&match culprit::<T>(&json, &e.to_string()) {
            Some(key) => format!("invalid parameter `{key}`: {e}"),
            None => format!("invalid parameters: {e}"),
        })
    })
}

/// The key whose value `T` refuses with `error` (serde's messages name the type, not the key
/// of a flattened struct): the first key without which the object reads, or fails otherwise
/// than for a missing field. Only run on the error path.
fn culprit<T: DeserializeOwned>(json: &serde_json::Value, error: &str) -> Option<String> {
    let obj = json.as_object()?;
    obj.keys()
        .find(|k| {
            let mut rest = obj.clone();
            rest.remove(k.as_str());
            match serde_json::from_value::<T>(serde_json::Value::Object(rest)) {
                Ok(_) => true,
                Err(e) => {
                    let e = e.to_string();
                    e != error && !e.starts_with("missing field")
                }
            }
        })
        .cloned()
}

/// The field names a struct's `Deserialize` impl expects (serde passes them to
/// `deserialize_struct`), so that the accepted keys can never drift from the struct.
pub(crate) fn field_names<T: DeserializeOwned>() -> Vec<String> {
    struct Probe(Vec<String>);
    #[derive(Debug)]
    struct Stop;
    impl std::fmt::Display for Stop {
        fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("field probe")
        }
    }
    impl std::error::Error for Stop {}
    impl serde::de::Error for Stop {
        fn custom<M: std::fmt::Display>(_: M) -> Self {
            Stop
        }
    }
    impl<'de> serde::Deserializer<'de> for &mut Probe {
        type Error = Stop;
        fn deserialize_any<V: serde::de::Visitor<'de>>(self, _: V) -> Result<V::Value, Stop> {
            Err(Stop)
        }
        fn deserialize_struct<V: serde::de::Visitor<'de>>(
            self,
            _: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> Result<V::Value, Stop> {
            self.0 = fields.iter().map(|f| f.to_string()).collect();
            Err(Stop)
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
            option unit unit_struct newtype_struct seq tuple tuple_struct map enum identifier
            ignored_any
        }
    }
    let mut probe = Probe(Vec::new());
    let _ = T::deserialize(&mut probe);
    probe.0
}

/// Serialises a result as a plain JS object.
pub(crate) fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("internal error: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    /// The dual numbers' SIMD pair (`crate::physics::rft::dual`) is wasm's v128 here: its
    /// rules must be the scalar ones bit for bit in node and in Chromium too.
    #[wasm_bindgen_test]
    fn gradient_pairs_are_the_scalar_rules_bit_for_bit_in_wasm() {
        crate::physics::rft::dual::check_gradient_pairs_bit_for_bit();
    }

    #[wasm_bindgen_test]
    fn field_names_lists_every_model_parameter_even_unset_options() {
        let names = field_names::<crate::physics::params::ModelParams>();
        for key in [
            "substrate",
            "drag_ratio",
            "depth",
            "mu",
            "waves",
            "segments",
            "frame",
            "preset",
        ] {
            assert!(
                names.iter().any(|n| n == key),
                "{key} missing from {names:?}"
            );
        }
    }
}
