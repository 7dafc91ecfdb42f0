//! Exports for observed locomotion: direct RFT exported as world-frame midlines and the
//! calibration of a substrate parameter (the `observe` report of files read in chunks is
//! `PcaReader::observe`, in the kinematics bindings) ([`crate::physics::world`], [`crate::kinematics::observe`],
//! [`crate::analysis::calibrate`]).

use super::field_names;
use super::physics::keys;
use super::{from_js, js_error, to_js};
use crate::analysis::calibrate::{calibrate as fit, CalibrateParams};
use crate::analysis::predict::Displacement;
use crate::physics::world::{world_midlines as run_world, WorldOptions};
use crate::physics::ModelParams;
use wasm_bindgen::prelude::*;

#[derive(serde::Deserialize, Default)]
#[serde(default)]
struct WorldParams {
    #[serde(flatten)]
    model: ModelParams,
    amplitude: f64,
    offset: f64,
    #[serde(flatten)]
    options: WorldOptions,
}

/// `world_midlines({..model, amplitude, offset, cycles, frames_per_cycle, substeps, fps,
/// heading, noise, seed})` → `{text, frames, points, fps, net: {dx, dy, dtheta, bl}, solver}`:
/// `text` is a `geophase-midlines/1` JSON document (BL, times from fps); `net` is the pose
/// change per cycle of the mean frame in its start's body frame.
#[wasm_bindgen]
pub fn world_midlines(params: JsValue) -> Result<JsValue, JsError> {
    let extra: Vec<String> = ["amplitude", "offset"]
        .iter()
        .map(|s| s.to_string())
        .chain(field_names::<WorldOptions>())
        .collect();
    let p: WorldParams = from_js(params, &keys(&extra))?;
    let swimmer = p.model.build().map_err(js_error)?;
    let run = run_world(&swimmer, p.amplitude, p.offset, &p.options).map_err(js_error)?;
    #[derive(serde::Serialize)]
    struct Out {
        text: String,
        frames: usize,
        points: usize,
        fps: f64,
        net: Displacement,
        solver: crate::physics::solve::SolverStats,
    }
    to_js(&Out {
        text: run.to_json(p.options.fps, "direct RFT"),
        frames: run.frames.len(),
        points: run.frames.first().map_or(0, Vec::len),
        fps: p.options.fps,
        net: Displacement::from(run.net),
        solver: run.stats,
    })
}

/// `calibrate({..model, fit, range: [lo, hi], amplitude, offset, observed, observed_sd})` →
/// `{fitted: {PARAM: value}, interval, observed, rft, geometric, reachable, range, evaluations}`.
#[wasm_bindgen]
pub fn calibrate(params: JsValue) -> Result<JsValue, JsError> {
    let p: CalibrateParams = from_js(params, &keys(&CALIBRATE_KEYS))?;
    to_js(&fit(&p).map_err(js_error)?)
}

/// Keys of `calibrate` besides the model's.
const CALIBRATE_KEYS: [&str; 6] = [
    "fit",
    "range",
    "amplitude",
    "offset",
    "observed",
    "observed_sd",
];

/// The parameters of `calibrate` from JSON (for `work`).
pub(crate) fn calibrate_params(json: serde_json::Value) -> Result<CalibrateParams, JsError> {
    super::from_json(json, &keys(&CALIBRATE_KEYS))
}
