//! `work(command, params, vary)`: the work W = grid² × directions × segments of a command
//! ([`crate::analysis::budget`]) before anything runs, after every check that command makes
//! before its first solve, so that a refusal reads exactly as the command's would.
//!
//! The page asks before a run beyond the budget (`www/budget.js`); the CLI's flag fuzzer
//! (`scripts/fuzz-cli.mjs`) validates every generated command line through it without
//! solving. `command` is a binding's name: `calibrate`, `connection`, `height`, `predict`, `decompose`,
//! `sweep`, `curve`, `gait_integral` or `optimize`, with that binding's parameter object;
//! with `vary` (`["NAME=lo:hi[:k]", ...]`) it is the band over those runs (`predict_band`,
//! `curve_band` of `predict` or `curve`): the work of every run together.
//!
//! Result `{grids, grid, directions, segments, estimate, limit, seconds, within, summary}`:
//! the factors of the largest grid, W summed over every grid, the limit, `seconds` at the
//! costliest measured rate and `summary` the sentence of the budget's refusal. Beyond the
//! limit the estimate is still returned (`within` false); `force` is not read here.

use super::geometry::{
    curve_params, gait_integral_params, optimize_params, sweep_params, CURVE_KEYS,
};
use super::physics::{height_params, predict_params, with_options, ConnectionParams, PREDICT_KEYS};
use super::science::parse_vary;
use super::{js_error, to_js, to_json};
use crate::analysis::bands::runs;
use crate::analysis::budget::{Work, WORK_LIMIT};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The commands `work` knows.
const COMMANDS: [&str; 9] = [
    "calibrate",
    "connection",
    "height",
    "predict",
    "decompose",
    "sweep",
    "curve",
    "gait_integral",
    "optimize",
];

/// The work of `command` with `json`, or the refusal that command gives before any solve.
fn checked(command: &str, json: serde_json::Value) -> Result<Work, JsError> {
    let work = match command {
        "connection" => {
            return ConnectionParams::checked(json).map(|(swimmer, _)| Work::at_shape(&swimmer))
        }
        "calibrate" => {
            // Its direct-RFT runs sample no grid: the work of one shape's balance.
            let p = super::locomotion::calibrate_params(json)?;
            p.checked()
                .and_then(|_| p.model.build())
                .map(|swimmer| Work::at_shape(&swimmer))
        }
        "height" => {
            let p = height_params(json)?;
            p.grid().and_then(|grid| Work::of_model(&p.model, &grid))
        }
        "predict" => predict_params(json)?.work(),
        "decompose" => crate::analysis::decomposition::decompose_work(&predict_params(json)?),
        "sweep" => sweep_params(json)?.curve_params().and_then(|c| c.work()),
        "curve" => curve_params(json)?.work(),
        "gait_integral" => {
            let p = gait_integral_params(json)?;
            p.sampled_on()
                .and_then(|(_, grid)| Work::of_model(&p.model, &grid))
        }
        "optimize" => {
            let p = optimize_params(json)?;
            p.checked()
                .and_then(|(_, _, grid)| Work::of_model(&p.model, &grid))
        }
        other => {
            return Err(JsError::new(&format!(
                "invalid command `{other}`: expected one of {}",
                COMMANDS.join(", ")
            )))
        }
    };
    work.map_err(js_error)
}

/// The work of the band of `command` over `vary`: every run checked, their work added.
fn band(command: &str, json: serde_json::Value, vary: Vec<String>) -> Result<Work, JsError> {
    let allowed = match command {
        "predict" => with_options(&PREDICT_KEYS),
        "curve" => with_options(&CURVE_KEYS),
        other => {
            return Err(JsError::new(&format!(
                "invalid command `{other}` with `vary`: a band is over predict or curve"
            )))
        }
    };
    let vary = parse_vary(vary)?;
    runs(&json, &vary, &allowed)
        .map_err(js_error)?
        .into_iter()
        .try_fold(Work::default(), |w, (_, run)| {
            Ok(w.plus(checked(command, run)?))
        })
}

/// `work(command, params, vary)` → `{grids, grid, directions, segments, estimate, limit,
/// seconds, within, summary}` (see the module doc).
#[wasm_bindgen]
pub fn work(command: &str, params: JsValue, vary: Option<Vec<String>>) -> Result<JsValue, JsError> {
    let json = to_json(params)?;
    let w = match vary {
        Some(vary) => band(command, json, vary)?,
        None => checked(command, json)?,
    };
    // Counts as f64: JS numbers, exact below 2⁵³ (a refused run may be beyond that).
    #[derive(Serialize)]
    struct Out {
        grids: usize,
        grid: usize,
        directions: usize,
        segments: usize,
        estimate: f64,
        limit: f64,
        seconds: f64,
        within: bool,
        summary: String,
    }
    to_js(&Out {
        grids: w.grids,
        grid: w.grid,
        directions: w.directions,
        segments: w.segments,
        estimate: w.estimate as f64,
        limit: WORK_LIMIT as f64,
        seconds: w.seconds(),
        within: w.within(),
        summary: w.summary(),
    })
}
