//! Exports for the live lab: one connection grid per model, sampled in bands of rows by a
//! pool of workers (each with its own wasm instance), assembled once into an [`Analysis`]
//! from which every geometric result follows.
//!
//! Protocol (page `www/pool.js`, CLI `cli/pool.mjs`):
//! 1. `plan(command, params)` → `{..model, mpc, force, range, grid}`: the grid the command
//!    would sample, refused when its work exceeds the budget without `force`
//!    ([`crate::analysis::budget`]; `work(command, params)` gives the estimate beforehand);
//! 2. the pool splits `sampled_rows({..model, range, grid})` into bands, and each worker
//!    computes `connection_rows({..model, range, grid}, start, end)` → `{start, end,
//!    values, probes, solver}`, `values` a `Float64Array((end − start) · m · 7)` row-major over
//!    (i, j, entry) with the entries A_x,w1, A_x,w2, A_y,w1, A_y,w2, A_θ,w1, A_θ,w2, residual
//!    ([`super::wire`]), `probes` a `Float64Array(k · 8)`: per ambiguity probe of these rows
//!    the node index i·m + j, A's six entries from the viscous start and 1 if that failed
//!    ([`Probe`]), so the pool, not the main thread, does the probes' cold solves;
//! 3. `new Analysis({..model, range, grid, mpc}, bands)` assembles the field
//!    ([`ConnectionField::from_rows`]: bit for bit the serial field), searches for ambiguous
//!    nodes in this thread and solves the mpc gauge; the pool's way to the same analysis is
//!    [`super::assembly::Assembly`], whose search hands its cold solves to the workers;
//!    `maps()`, `integrate(gait, bracket)`, `geometric(gait, bracket)`, `rft(gait, net)`,
//!    `predict(params)` and `curve(params)` then read that one field.
//!
//! Direct RFT is split the same way: a worker runs `rft_net({..model, gait, steps})` (the net
//! pose per cycle in the posture frame, [`simulate`]) and the page's `Analysis` puts it in the
//! requested frame (`rft(gait, net)`: conjugated by β(α₀) for mpc, main text "mpc").

use super::geometry::gait_of;
use super::physics::{height_object, keys, predict_params};
use super::wire::{bands_of, grid_params, grid_params_json, worker_model, worker_result};
use super::{from_js, js_error, to_js, to_json};
use crate::analysis::budget::Work;
use crate::analysis::curves::{curve_series, Curve, CurveParams};
use crate::analysis::maps::GaitSpec;
use crate::analysis::predict::{predict_on, Displacement};
use crate::analysis::sampled::SampledModel;
use crate::geometry::frame_change::trajectory_in_frame;
use crate::geometry::minimum_perturbation::MpcParams;
use crate::physics::ambiguity::SampleReport;
use crate::physics::branches::Probe;
use crate::physics::connection::ConnectionField;
use crate::physics::mirror;
use crate::physics::model::Swimmer;
use crate::physics::params::ModelParams;
use crate::physics::simulate::{simulate, DEFAULT_STEPS};
use crate::physics::solve::SolverStats;
use crate::shape::grid::Grid;
use js_sys::{Array, Float64Array, Reflect};
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

fn curve_params(json: serde_json::Value) -> Result<CurveParams, JsError> {
    let p = super::geometry::curve_params(json)?;
    if !p.drag_ratios.is_empty() {
        return Err(JsError::new(
            "invalid parameter `drag_ratios`: one pooled grid serves one model (leave it out)",
        ));
    }
    Ok(p)
}

/// The grid `command` samples with `json`, its work and whether `force` is set.
fn planned(command: &str, json: &serde_json::Value) -> Result<(Grid, Work, bool), JsError> {
    let json = json.clone();
    let (grid, work, force) = match command {
        "height" => {
            let (p, grid) = grid_params_json(json)?;
            (Ok(grid), Work::of_model(&p.model, &grid), p.force)
        }
        "predict" => {
            let p = predict_params(json)?;
            (p.sample_grid(), p.work(), p.options.force)
        }
        "curve" => {
            let p = curve_params(json)?;
            (p.sample_grid(), p.work(), p.options.force)
        }
        other => {
            return Err(JsError::new(&format!(
                "invalid command `{other}`: expected height, predict or curve"
            )))
        }
    };
    Ok((grid.map_err(js_error)?, work.map_err(js_error)?, force))
}

/// `plan(command, params)` → `{..model, mpc, force, range, grid}`: what the workers sample
/// (and `Analysis` assembles) for `height`, `predict` or `curve` with these parameters: the
/// model's keys of `params` and the grid that command samples; refused beyond the work budget
/// unless `force` is set.
#[wasm_bindgen]
pub fn plan(command: &str, params: JsValue) -> Result<JsValue, JsError> {
    let json = to_json(params)?;
    let (grid, work, force) = planned(command, &json)?;
    work.check(force).map_err(js_error)?;
    let model = keys(&["mpc", "force"]);
    let mut sample: serde_json::Map<String, serde_json::Value> = match json {
        serde_json::Value::Object(obj) => {
            obj.into_iter().filter(|(k, _)| model.contains(k)).collect()
        }
        _ => Default::default(),
    };
    sample.insert("range".into(), grid.bounds().1.into());
    sample.insert("grid".into(), grid.m().into());
    to_js(&sample)
}

/// `sampled_rows({..model, range, grid})` → `[start, end]`: the rows a pool samples (all, or
/// from the centre up when the model is mirror-symmetric: [`crate::physics::mirror`]).
#[wasm_bindgen]
pub fn sampled_rows(params: JsValue) -> Result<Vec<u32>, JsError> {
    let (p, grid) = grid_params(params)?;
    let swimmer = p.model.build().map_err(js_error)?;
    let rows = mirror::sampled_rows(&swimmer, grid.m());
    Ok(vec![rows.start as u32, rows.end as u32])
}

/// `connection_rows({..model, range, grid, force}, start, end)` → `{start, end, values,
/// solver}`: the connection on grid rows `start..end` (see the module doc for the layout);
/// refused, like `plan`, when the whole grid's work exceeds the budget without `force`.
#[wasm_bindgen]
pub fn connection_rows(params: JsValue, start: usize, end: usize) -> Result<JsValue, JsError> {
    let (swimmer, grid) = worker_model(params)?;
    let mut stats = SolverStats::default();
    let rows =
        ConnectionField::sample_rows(&swimmer, &grid, start..end, &mut stats, &mut |_, _| {})
            .map_err(js_error)?;
    let fields = vec![
        ("start", JsValue::from(start as u32)),
        ("end", JsValue::from(end as u32)),
        ("values", Float64Array::from(rows.values.as_slice()).into()),
    ];
    worker_result(fields, &rows.probes, &stats)
}

#[derive(Deserialize)]
struct RftParams {
    #[serde(flatten)]
    model: ModelParams,
    gait: GaitSpec,
    #[serde(default = "default_steps")]
    steps: usize,
}

fn default_steps() -> usize {
    DEFAULT_STEPS
}

/// `rft_net({..model, gait, steps})` → `{net: [dx, dy, dθ], solver}`: direct RFT over one
/// cycle of `gait` (a `{kind, ...}` object), in the swimmer's posture frame (pass `net` to `Analysis.rft`).
#[wasm_bindgen]
pub fn rft_net(params: JsValue) -> Result<JsValue, JsError> {
    let p: RftParams = from_js(params, &keys(&["gait", "steps"]))?;
    let swimmer = p.model.build().map_err(js_error)?;
    let gait = p.gait.build().map_err(js_error)?;
    let mut stats = SolverStats::default();
    let net = simulate(&swimmer, gait.as_ref(), p.steps, &mut stats)
        .map_err(js_error)?
        .net;
    #[derive(Serialize)]
    struct Out {
        net: [f64; 3],
        solver: SolverStats,
    }
    to_js(&Out { net, solver: stats })
}

/// One model's connection field, assembled from bands of rows.
#[wasm_bindgen]
pub struct Analysis {
    model: SampledModel,
    curl: crate::geometry::height::HeightFunction,
    total: crate::geometry::height::HeightFunction,
}

impl Analysis {
    /// The sampled model every result of this analysis reads.
    pub(super) fn model(&self) -> &SampledModel {
        &self.model
    }

    /// The analysis of a checked field (the mpc gauge solved for frame `mpc`).
    pub(super) fn from_parts(
        swimmer: Swimmer,
        sampled: (ConnectionField, SampleReport),
        stats: SolverStats,
        mpc: &MpcParams,
    ) -> Result<Analysis, JsError> {
        let frame = swimmer.frame();
        let model =
            SampledModel::from_parts(swimmer, frame, sampled, stats, mpc).map_err(js_error)?;
        Ok(Analysis {
            curl: model.height(false),
            total: model.height(true),
            model,
        })
    }
}

#[wasm_bindgen]
impl Analysis {
    /// Assembles `bands` (an array of `connection_rows` results covering the `sampled_rows`
    /// once) on
    /// the grid of `{..model, range, grid, mpc}` and solves the mpc gauge for frame `mpc`.
    /// The ambiguity search runs here, in this thread; [`super::assembly::Assembly`] gives the
    /// same analysis with its cold solves spread over the pool.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue, bands: Array) -> Result<Analysis, JsError> {
        let (p, grid) = grid_params(params)?;
        let (rows, mut stats) = bands_of(&bands)?;
        let probes: Vec<Probe> = rows.iter().flat_map(|r| r.probes.iter().copied()).collect();
        let swimmer = p.model.build().map_err(js_error)?;
        let sampled = ConnectionField::from_rows(&swimmer, grid, &rows)
            .and_then(|field| field.checked(&swimmer, &probes, &mut stats))
            .map_err(js_error)?;
        Analysis::from_parts(swimmer, sampled, stats, &p.mpc)
    }

    /// The `height` result (height maps x, y, θ of dA and DA, connection, β, residual, ...).
    pub fn maps(&self) -> Result<JsValue, JsError> {
        height_object(&self.model)
    }

    /// `integrate(gait, bracket)` → `{dx, dy, dtheta, bl}`: ∬ dA (or ∬ DA) over the gait.
    pub fn integrate(&self, gait: JsValue, bracket: bool) -> Result<JsValue, JsError> {
        let gait = gait_of(gait)?;
        let field = if bracket { &self.total } else { &self.curl };
        to_js(&Displacement::from(
            field.integrate(gait.as_ref()).map_err(js_error)?,
        ))
    }

    /// `geometric(gait, bracket)` → `{geometric, masked}`: `integrate`'s `{dx, dy, dtheta, bl}`
    /// with `masked` 0, or, for a gait reading grid nodes where the force balance failed,
    /// `geometric` null and `masked` the share of its area on them (one pass, for the page's
    /// read-out on every pointer move).
    pub fn geometric(&self, gait: JsValue, bracket: bool) -> Result<JsValue, JsError> {
        let gait = gait_of(gait)?;
        let field = if bracket { &self.total } else { &self.curl };
        #[derive(Serialize)]
        struct Out {
            geometric: Option<Displacement>,
            masked: f64,
        }
        let out = match field.integrate_unmasked(gait.as_ref()).map_err(js_error)? {
            Ok(d) => Out {
                geometric: Some(d.into()),
                masked: 0.0,
            },
            Err(share) => Out {
                geometric: None,
                masked: share,
            },
        };
        to_js(&out)
    }

    /// `rft(gait, net)` → `{dx, dy, dtheta, bl}`: a worker's `rft_net` in the analysis frame.
    pub fn rft(&self, gait: JsValue, net: Vec<f64>) -> Result<JsValue, JsError> {
        let gait = gait_of(gait)?;
        let net: [f64; 3] = net
            .try_into()
            .map_err(|_| JsError::new("invalid net pose: expected [dx, dy, dtheta]"))?;
        to_js(&Displacement::from(self.model.in_frame(gait.as_ref(), net)))
    }

    /// `in_frame(animation, amplitude, offset)` → the `animation` result of that circle with
    /// `positions`, `poses` and `net` in the analysis frame: a copy for mean and head, the mpc
    /// frame's ([`trajectory_in_frame`]) for mpc, so the animation ends at the table's Δ.
    pub fn in_frame(
        &self,
        animation: JsValue,
        amplitude: f64,
        offset: f64,
    ) -> Result<JsValue, JsError> {
        let get = |k: &str| {
            Reflect::get(&animation, &k.into())
                .map_err(|_| JsError::new(&format!("invalid animation: no `{k}`")))
        };
        let array = |k: &str| -> Result<Vec<f64>, JsError> {
            Ok(get(k)?
                .dyn_into::<Float64Array>()
                .map_err(|_| {
                    JsError::new(&format!("invalid animation: `{k}` is not a Float64Array"))
                })?
                .to_vec())
        };
        let steps = get("steps")?
            .as_f64()
            .filter(|s| s.fract() == 0.0 && *s >= 1.0)
            .ok_or_else(|| JsError::new("invalid animation: `steps`"))?
            as usize;
        let (mut positions, mut poses) = (array("positions")?, array("poses")?);
        let out = js_sys::Object::assign(&js_sys::Object::new(), &animation.unchecked_into());
        let Some(mpc) = &self.model.mpc else {
            return Ok(out.into());
        };
        let gait = crate::shape::gait::Circle::new(amplitude, offset).map_err(js_error)?;
        let beta = |a: [f64; 2]| mpc.beta_at(a);
        let net = trajectory_in_frame(&beta, &gait, steps, &mut poses, &mut positions)
            .map_err(js_error)?;
        let set = |k: &str, v: JsValue| {
            Reflect::set(&out, &k.into(), &v)
                .map(|_| ())
                .map_err(|_| JsError::new("internal error: cannot build the animation"))
        };
        set("positions", Float64Array::from(positions.as_slice()).into())?;
        set("poses", Float64Array::from(poses.as_slice()).into())?;
        set("net", to_js(&Displacement::from(net))?)?;
        Ok(out.into())
    }

    /// `predict(params)`: the CLI/binding `predict` result on this field (its grid must be
    /// `plan('predict', params)`).
    pub fn predict(&self, params: JsValue) -> Result<JsValue, JsError> {
        let p = predict_params(to_json(params)?)?;
        to_js(&predict_on(&self.model, &p).map_err(js_error)?)
    }

    /// `curve(params)`: the binding `curve` result (one series) on this field.
    pub fn curve(&self, params: JsValue) -> Result<JsValue, JsError> {
        let p = curve_params(to_json(params)?)?;
        let series = curve_series(&self.model, &p, None).map_err(js_error)?;
        to_js(&Curve {
            kind: p.kind,
            series: vec![series],
        })
    }
}
