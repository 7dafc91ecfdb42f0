//! The wire format of the worker pool: what crosses between the workers and the thread that
//! assembles an [`super::analysis::Analysis`] (page `www/pool.js`, CLI `www/cli/pool.mjs`).
//!
//! - `{..model, range, grid, mpc, force}` ([`GridParams`]): one model on one grid;
//! - a band, the result of `connection_rows`: `{start, end, values, probes, solver}`, `values`
//!   a `Float64Array((end − start) · m · 7)` row-major over (i, j, entry) with the entries
//!   A_x,w1, A_x,w2, A_y,w1, A_y,w2, A_θ,w1, A_θ,w2, residual ([`ConnectionRows`]);
//! - `probes` (in bands and in `cold_probes` results): a `Float64Array(k · 8)`, per ambiguity
//!   probe the node index i·m + j, A's six entries from the viscous start and 1 if that failed
//!   ([`Probe`]);
//! - `solver`: the [`SolverStats`] tally of the worker's solves, summed on assembly.
//!
//! Both `analysis` (serial assembly) and `assembly` (assembly in steps) read and write it here.

use super::physics::keys;
use super::{from_json, js_error, to_js, to_json};
use crate::analysis::budget::Work;
use crate::geometry::minimum_perturbation::MpcParams;
use crate::physics::branches::Probe;
use crate::physics::connection::ConnectionRows;
use crate::physics::model::Swimmer;
use crate::physics::params::ModelParams;
use crate::physics::solve::SolverStats;
use crate::shape::grid::Grid;
use js_sys::{Array, Float64Array, Reflect};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

/// `{..model, range, grid, mpc, force}`: one model on one grid.
#[derive(Deserialize)]
pub(super) struct GridParams {
    #[serde(flatten)]
    pub(super) model: ModelParams,
    range: f64,
    grid: usize,
    #[serde(default)]
    pub(super) mpc: MpcParams,
    #[serde(default)]
    pub(super) force: bool,
}

/// Keys of [`GridParams`] besides the model's.
const GRID_KEYS: [&str; 4] = ["range", "grid", "mpc", "force"];

pub(super) fn grid_params(params: JsValue) -> Result<(GridParams, Grid), JsError> {
    grid_params_json(to_json(params)?)
}

pub(super) fn grid_params_json(json: serde_json::Value) -> Result<(GridParams, Grid), JsError> {
    let p: GridParams = from_json(json, &keys(&GRID_KEYS))?;
    let grid = Grid::symmetric(p.range, p.grid).map_err(js_error)?;
    Ok((p, grid))
}

/// Probes as a flat `Float64Array`: per probe the node, A's six entries, failed (0 or 1).
fn probes_array(probes: &[Probe]) -> Float64Array {
    let flat: Vec<f64> = probes
        .iter()
        .flat_map(|p| {
            std::iter::once(p.node as f64)
                .chain(p.a)
                .chain([f64::from(u8::from(p.failed))])
        })
        .collect();
    Float64Array::from(flat.as_slice())
}

fn field(value: &JsValue, what: &str, k: &str) -> Result<JsValue, JsError> {
    Reflect::get(value, &k.into()).map_err(|_| JsError::new(&format!("invalid {what}: no `{k}`")))
}

/// The `probes` of a `connection_rows` or `cold_probes` result.
pub(super) fn probes_of(value: &JsValue, what: &str) -> Result<Vec<Probe>, JsError> {
    let flat: Float64Array = field(value, what, "probes")?
        .dyn_into()
        .map_err(|_| JsError::new(&format!("invalid {what}: `probes` is not a Float64Array")))?;
    let flat = flat.to_vec();
    if !flat.len().is_multiple_of(Probe::ENTRIES) {
        return Err(JsError::new(&format!(
            "invalid {what}: `probes` is not a whole number of probes"
        )));
    }
    flat.chunks_exact(Probe::ENTRIES)
        .map(|c| {
            let node = Some(c[0])
                .filter(|v| v.fract() == 0.0 && *v >= 0.0)
                .ok_or_else(|| {
                    JsError::new(&format!("invalid {what}: a probe node is not an index"))
                })?;
            Ok(Probe {
                node: node as usize,
                a: [c[1], c[2], c[3], c[4], c[5], c[6]],
                failed: c[7] != 0.0,
            })
        })
        .collect()
}

/// The `solver` tally of a worker's result.
pub(super) fn stats_of(value: &JsValue, what: &str) -> Result<SolverStats, JsError> {
    #[derive(Deserialize)]
    struct Stats {
        solves: u64,
        failures: u64,
        evaluations: u64,
        rejected: u64,
    }
    let s: Stats = serde_wasm_bindgen::from_value(field(value, what, "solver")?)
        .map_err(|e| JsError::new(&format!("invalid {what} solver: {e}")))?;
    Ok(SolverStats {
        solves: s.solves,
        failures: s.failures,
        evaluations: s.evaluations,
        rejected: s.rejected,
    })
}

/// The count `k` (a row index, a tally) of a band.
pub(super) fn band_index(value: &JsValue, k: &str) -> Result<usize, JsError> {
    field(value, "band", k)?
        .as_f64()
        .filter(|v| v.fract() == 0.0 && *v >= 0.0)
        .map(|v| v as usize)
        .ok_or_else(|| {
            JsError::new(&format!(
                "invalid band: `{k}` is not a non-negative integer"
            ))
        })
}

/// The `values` of a band.
pub(super) fn band_values(value: &JsValue) -> Result<Vec<f64>, JsError> {
    let values: Float64Array = field(value, "band", "values")?
        .dyn_into()
        .map_err(|_| JsError::new("invalid band: `values` is not a Float64Array"))?;
    Ok(values.to_vec())
}

/// One `connection_rows` result.
fn band(value: &JsValue) -> Result<(ConnectionRows, SolverStats), JsError> {
    let rows = ConnectionRows {
        rows: band_index(value, "start")?..band_index(value, "end")?,
        values: band_values(value)?,
        probes: probes_of(value, "band")?,
    };
    Ok((rows, stats_of(value, "band")?))
}

/// Every band of `bands` and their summed solver tally.
pub(super) fn bands_of(bands: &Array) -> Result<(Vec<ConnectionRows>, SolverStats), JsError> {
    let mut stats = SolverStats::default();
    let mut rows = Vec::with_capacity(bands.length() as usize);
    for value in bands.iter() {
        let (r, s) = band(&value)?;
        stats.merge(s);
        rows.push(r);
    }
    Ok((rows, stats))
}

/// The model and grid of a worker call (`connection_rows`, `cold_probes`): refused, like
/// `plan`, when the whole grid's work exceeds the budget without `force`.
pub(super) fn worker_model(params: JsValue) -> Result<(Swimmer, Grid), JsError> {
    let (p, grid) = grid_params(params)?;
    let swimmer = p.model.build().map_err(js_error)?;
    Work::of(&swimmer, &grid).check(p.force).map_err(js_error)?;
    Ok((swimmer, grid))
}

/// A worker call's result: `fields`, then the `probes` (flat, [`probes_array`]) and the
/// `solver` tally that [`bands_of`] and [`Assembly::feed`] read back.
pub(super) fn worker_result(
    fields: Vec<(&str, JsValue)>,
    probes: &[Probe],
    stats: &SolverStats,
) -> Result<JsValue, JsError> {
    let obj = js_sys::Object::new();
    let tail = [
        ("probes", probes_array(probes).into()),
        ("solver", to_js(stats)?),
    ];
    for (k, v) in fields.into_iter().chain(tail) {
        Reflect::set(&obj, &k.into(), &v)
            .map_err(|_| JsError::new("internal error: cannot build the worker's result"))?;
    }
    Ok(obj.into())
}
