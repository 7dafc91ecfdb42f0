//! Exports for observed locomotion: direct RFT exported as world-frame midlines, the
//! `observe` report of midline files read in chunks, and the calibration of a substrate
//! parameter ([`crate::physics::world`], [`crate::kinematics::observe`],
//! [`crate::geometry::calibrate`]).

use super::field_names;
use super::physics::keys;
use super::{from_js, js_error, to_js};
use crate::geometry::calibrate::{calibrate as fit, CalibrateParams};
use crate::geometry::predict::Displacement;
use crate::kinematics::observe::observe_inputs;
use crate::kinematics::report::{Inputs, PcaOptions};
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
    let extra: Vec<String> = ["amplitude", "offset"].iter().map(|s| s.to_string()).chain(field_names::<WorldOptions>()).collect();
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

/// `new ObserveReader(options)`: as `PcaReader` (the same options and chunked reading),
/// whose `report()` is the `observe` result: `displacement_per_cycle {mean, sd, n}`,
/// `forward_per_cycle`, `rotation_per_cycle`, `travel_angle`, `frequency`, `speed`,
/// `wave_speed`, `wave_efficiency`, `slip`, `cycle_list`, `trials`, `frame`, `template`.
#[wasm_bindgen]
pub struct ObserveReader {
    inputs: Inputs,
    opts: PcaOptions,
}

#[wasm_bindgen]
impl ObserveReader {
    /// Options as for `pca`.
    #[wasm_bindgen(constructor)]
    pub fn new(options: JsValue) -> Result<ObserveReader, JsError> {
        let opts: PcaOptions = from_js(options, &field_names::<PcaOptions>())?;
        Ok(ObserveReader { inputs: Inputs::new(&opts).map_err(js_error)?, opts })
    }

    /// Starts file `name`.
    pub fn begin(&mut self, name: &str) -> Result<(), JsError> {
        self.inputs.begin(name).map_err(js_error)
    }

    /// The next chunk of the current file.
    pub fn push(&mut self, chunk: &[u8]) -> Result<(), JsError> {
        self.inputs.push(chunk).map_err(js_error)
    }

    /// Ends the current file.
    pub fn end(&mut self) -> Result<(), JsError> {
        self.inputs.end().map_err(js_error)
    }

    /// The `observe` report of all files (the reader is used up).
    pub fn report(self) -> Result<JsValue, JsError> {
        to_js(&observe_inputs(self.inputs, &self.opts).map_err(js_error)?)
    }
}

/// `calibrate({..model, fit, range: [lo, hi], amplitude, offset, observed, observed_sd})` →
/// `{fitted: {PARAM: value}, interval, observed, rft, geometric, reachable, range, evaluations}`.
#[wasm_bindgen]
pub fn calibrate(params: JsValue) -> Result<JsValue, JsError> {
    let p: CalibrateParams = from_js(params, &keys(&["fit", "range", "amplitude", "offset", "observed", "observed_sd"]))?;
    to_js(&fit(&p).map_err(js_error)?)
}
