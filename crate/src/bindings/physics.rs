//! Exports for the physics panel: local connection, height functions, predictions.

use super::{from_json, js_error, to_js, to_json};
use crate::analysis::maps::{sample_height, HeightMap, HeightParams};
use crate::analysis::options::AnalysisOptions;
use crate::analysis::predict::PredictParams;
use crate::analysis::sampled::SampledModel;
use crate::physics::model::Swimmer;
use crate::physics::node::local_connection;
use crate::physics::params::ModelParams;
use crate::physics::solve::SolverStats;
use js_sys::{Float64Array, Object, Reflect};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

/// Keys a call accepts: every field of [`ModelParams`] plus the call's own `extra` keys.
pub(crate) fn keys<S: AsRef<str>>(extra: &[S]) -> Vec<String> {
    super::field_names::<ModelParams>()
        .into_iter()
        .chain(extra.iter().map(|k| k.as_ref().to_string()))
        .collect()
}

/// [`keys`] plus every field of the shared [`AnalysisOptions`].
pub(crate) fn with_options(extra: &[&str]) -> Vec<String> {
    let options = super::field_names::<AnalysisOptions>();
    keys(
        &options
            .iter()
            .map(String::as_str)
            .chain(extra.iter().copied())
            .collect::<Vec<_>>(),
    )
}

/// `connection`'s parameters: the model and the shape.
#[derive(Deserialize)]
pub(crate) struct ConnectionParams {
    #[serde(flatten)]
    pub(crate) model: ModelParams,
    pub(crate) w1: f64,
    pub(crate) w2: f64,
}

impl ConnectionParams {
    /// Reads the parameters and builds the swimmer: every check before the solve.
    pub(crate) fn checked(json: serde_json::Value) -> Result<(Swimmer, [f64; 2]), JsError> {
        let p: ConnectionParams = from_json(json, &keys(&["w1", "w2"]))?;
        let swimmer = p.model.build().map_err(js_error)?;
        let finite = |k: &str, v: f64| crate::error::require_finite(k, v).map_err(js_error);
        let alpha = [finite("w1", p.w1)?, finite("w2", p.w2)?];
        // The refusal names the larger coordinate, the one that bent the body through itself.
        let (flag, value) = if alpha[0].abs() >= alpha[1].abs() {
            ("w1", alpha[0])
        } else {
            ("w2", alpha[1])
        };
        crate::physics::coiling::require_uncoiled(swimmer.basis(), [alpha], flag, value)
            .map_err(js_error)?;
        Ok((swimmer, alpha))
    }
}

/// `connection({substrate, drag_ratio, waves, w1, w2, segments, frame})` →
/// `{A: [[Ax_w1, Ax_w2], [Ay_w1, Ay_w2], [Aθ_w1, Aθ_w2]], residual, solver}`.
#[wasm_bindgen]
pub fn connection(params: JsValue) -> Result<JsValue, JsError> {
    let (swimmer, alpha) = ConnectionParams::checked(to_json(params)?)?;
    let mut stats = SolverStats::default();
    let lc = local_connection(&swimmer, alpha, &mut stats).map_err(js_error)?;
    #[derive(serde::Serialize)]
    struct Out {
        #[serde(rename = "A")]
        a: [[f64; 2]; 3],
        residual: f64,
        solver: SolverStats,
    }
    to_js(&Out {
        a: lc.a,
        residual: lc.residual,
        solver: stats,
    })
}

/// Reads `{..model, range, grid, mpc}` and samples the connection on that grid (shared by
/// `height` and `HeightField`).
pub(crate) fn height_analysis(params: JsValue) -> Result<SampledModel, JsError> {
    sample_height(&height_params(to_json(params)?)?).map_err(js_error)
}

/// The `height` parameters: the model and the shared options.
pub(crate) fn height_params(json: serde_json::Value) -> Result<HeightParams, JsError> {
    from_json(json, &keys(&super::field_names::<AnalysisOptions>()))
}

/// The `predict` (and `decompose`) parameters: the model, the circle and the shared options.
pub(crate) fn predict_params(json: serde_json::Value) -> Result<PredictParams, JsError> {
    from_json(json, &with_options(&PREDICT_KEYS))
}

/// Keys of `predict` besides the model's and the shared options.
pub(crate) const PREDICT_KEYS: [&str; 2] = ["amplitude", "offset"];

fn set(obj: &Object, key: &str, value: &JsValue) -> Result<(), JsError> {
    Reflect::set(obj, &key.into(), value)
        .map(|_| ())
        .map_err(|_| JsError::new("internal error: cannot build the result object"))
}

/// `{x, y, theta}` of three row-major fields.
fn xyz(fields: &[Vec<f64>; 3]) -> Result<Object, JsError> {
    let obj = Object::new();
    for (name, f) in ["x", "y", "theta"].iter().zip(fields) {
        set(&obj, name, &Float64Array::from(f.as_slice()))?;
    }
    Ok(obj)
}

/// `height({..model, range, grid, mpc, force})` → `{m, w1, w2, x, y, theta, total, connection,
/// beta, residual, frame, mpc, solver, masked_nodes, ambiguous_nodes}`:
/// [`crate::analysis::maps::HeightMap`] with its fields as
/// `Float64Array`s. `w1`, `w2` are the axes (`Float64Array(m)`); `x`, `y`, `theta` are the
/// curl height functions dA and `total.{x,y,theta}` the DA = dA + [A₁, A₂], all
/// `Float64Array(m*m)` row-major with i = w1 index; `connection.{x_w1, x_w2, y_w1, ...}` are
/// the entries of A (quiver plots); `beta.{x,y,theta}` is the mpc frame offset (frame `mpc`
/// only); `residual` is the linearity-ansatz residual of the connection regression.
/// `masked_nodes` and `ambiguous_nodes` are arrays of `[w1, w2]` (row-major node order): the
/// nodes where the force balance failed, NaN in `connection` (and in dA and DA wherever their
/// finite differences read such a node), and those where it has a second solution.
#[wasm_bindgen]
pub fn height(params: JsValue) -> Result<JsValue, JsError> {
    height_object(&height_analysis(params)?)
}

/// The `height` result object of a sampled model (also built from a worker pool's bands).
pub(crate) fn height_object(analysis: &SampledModel) -> Result<JsValue, JsError> {
    let map = HeightMap::of(analysis);
    let obj = xyz(&map.curl)?;
    let axis = Float64Array::from(map.axis.as_slice());
    set(&obj, "m", &JsValue::from(map.axis.len() as u32))?;
    set(&obj, "w1", &axis)?;
    set(&obj, "w2", &axis.slice(0, map.axis.len() as u32))?;
    set(&obj, "total", &xyz(&map.total)?.into())?;
    let conn = Object::new();
    for (r, row) in ["x", "y", "theta"].iter().enumerate() {
        for (c, col) in ["w1", "w2"].iter().enumerate() {
            set(
                &conn,
                &format!("{row}_{col}"),
                &Float64Array::from(map.connection[r][c].as_slice()),
            )?;
        }
    }
    set(&obj, "connection", &conn.into())?;
    if let (Some(beta), Some(mpc)) = (&map.beta, &map.mpc) {
        set(&obj, "beta", &xyz(beta)?.into())?;
        set(&obj, "mpc", &to_js(mpc)?)?;
    }
    set(
        &obj,
        "residual",
        &Float64Array::from(map.residual.as_slice()),
    )?;
    set(&obj, "frame", &to_js(&map.frame)?)?;
    set(&obj, "solver", &to_js(&map.solver)?)?;
    set(&obj, "masked_nodes", &to_js(&map.flagged.masked_nodes)?)?;
    set(
        &obj,
        "ambiguous_nodes",
        &to_js(&map.flagged.ambiguous_nodes)?,
    )?;
    Ok(obj.into())
}

/// `predict({..model, amplitude, offset, grid, range, steps, force})` →
/// `{amplitude, offset, geometric: {dx, dy, dtheta, bl}, rft: {..}, solver: {solves, failures},
/// masked_nodes, ambiguous_nodes}` (the node lists as in [`height`]).
#[wasm_bindgen]
pub fn predict(params: JsValue) -> Result<JsValue, JsError> {
    to_js(&crate::analysis::predict::predict(&predict_params(to_json(params)?)?).map_err(js_error)?)
}

/// `substrates()` → the catalogue, the one source of every default, unit and range:
/// `{substrates: [{name, label, description, source, interactive_grid, params: [{key, label,
/// unit, default, min, min_exclusive, max, description, source}]}], body: [..params],
/// mu: param, default_base, grid: {min, max}, tolerance, min_likelihood: param}`. For `sidewinding`, `params` are the
/// contact's; the base law's follow from its own entry. `grid` is the nodes per axis a grid
/// accepts; `tolerance` the force balance's relative residual (a displacement below it, in BL
/// or rad per cycle, is not told apart from zero); `min_likelihood` the reading option of
/// DeepLabCut files (`pca`'s `min_likelihood`: its default and accepted range).
#[wasm_bindgen]
pub fn substrates() -> Result<JsValue, JsError> {
    use crate::kinematics::midline::dlc::{DEFAULT_MIN_LIKELIHOOD, MIN_LIKELIHOOD_RANGE};
    use crate::physics::substrate::{self, BODY, DEFAULT_BASE, MU};
    #[derive(serde::Serialize)]
    struct Nodes {
        min: usize,
        max: usize,
    }
    #[derive(serde::Serialize)]
    struct Catalogue {
        substrates: &'static [substrate::SubstrateSpec],
        body: &'static [substrate::Param],
        mu: substrate::Param,
        default_base: substrate::Substrate,
        grid: Nodes,
        tolerance: f64,
        min_likelihood: substrate::Param,
    }
    let (min, max) = crate::shape::grid::GRID_NODES;
    to_js(&Catalogue {
        substrates: substrate::substrates(),
        body: BODY,
        mu: MU,
        default_base: DEFAULT_BASE,
        grid: Nodes { min, max },
        tolerance: crate::physics::solve::TOLERANCE,
        min_likelihood: substrate::Param {
            key: "min_likelihood",
            label: "min likelihood",
            unit: "",
            default: DEFAULT_MIN_LIKELIHOOD,
            min: MIN_LIKELIHOOD_RANGE.0,
            min_exclusive: false,
            max: MIN_LIKELIHOOD_RANGE.1,
            description: "DeepLabCut points whose likelihood is below this are missing",
            source: "DeepLabCut's pcutoff, the default of every new project's config.yaml",
        },
    })
}

/// `presets()` → the paper's systems (Tables S1/S2): `[{name, description, params, waves,
/// values, amplitude, displacement, displacement_sd, source}]`; `values` holds every parameter
/// its substrate reads, resolved (the page shows one input per parameter).
#[wasm_bindgen]
pub fn presets() -> Result<JsValue, JsError> {
    to_js(&crate::physics::presets::presets())
}
