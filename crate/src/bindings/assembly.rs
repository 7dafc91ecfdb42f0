//! Assembling a pooled grid in steps, so that the ambiguity search's cold solves run in the
//! worker pool and not in the thread that holds the [`Analysis`] (the page's main thread,
//! issue 9: no task over 50 ms; bare sidewinding's flood on 41 × 41 is ~2.6 s of cold solves).
//!
//! Protocol (after `connection_rows`, see [`super::analysis`]):
//! 1. `const a = new Assembly({..model, range, grid, mpc, force}, bands)` assembles the bands
//!    ([`ConnectionField::from_rows`]) and refuses a grid where most nodes failed;
//! 2. `a.pending()` → `Uint32Array` of the nodes (row-major i·m + j) whose cold solve the search
//!    needs next ([`Flood::pending`]); empty once it is complete;
//! 3. workers: `cold_probes({..model, range, grid, force}, nodes)` → `{probes, solver}` for any
//!    split of those nodes, `probes` in the layout of `connection_rows` (8 values per node: the
//!    node, A's six entries from the viscous start, 1 if that failed); `a.feed(result)` for
//!    each; back to 2;
//! 4. `a.finish()` → the [`Analysis`] (the assembly is consumed): bit for bit
//!    `new Analysis(params, bands)`, with the same solver counts.

use super::analysis::{grid_params, Analysis, GridParams};
use super::{js_error, to_js};
use crate::analysis::budget::Work;
use crate::physics::ambiguity::Flood;
use crate::physics::ambiguity::SampleReport;
use crate::physics::branches::{cold_probes as solve_cold, Probe};
use crate::physics::connection::{ConnectionField, ConnectionRows};
use crate::physics::model::Swimmer;
use crate::physics::solve::SolverStats;
use crate::shape::grid::Grid;
use js_sys::{Array, Float64Array, Reflect};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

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
fn probes_of(value: &JsValue, what: &str) -> Result<Vec<Probe>, JsError> {
    let flat: Float64Array = field(value, what, "probes")?
        .dyn_into()
        .map_err(|_| JsError::new(&format!("invalid {what}: `probes` is not a Float64Array")))?;
    let flat = flat.to_vec();
    if flat.len() % Probe::ENTRIES != 0 {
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
fn stats_of(value: &JsValue, what: &str) -> Result<SolverStats, JsError> {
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

/// One `connection_rows` result.
fn band(value: &JsValue) -> Result<(ConnectionRows, SolverStats), JsError> {
    let index = |k: &str| -> Result<usize, JsError> {
        field(value, "band", k)?
            .as_f64()
            .filter(|v| v.fract() == 0.0 && *v >= 0.0)
            .map(|v| v as usize)
            .ok_or_else(|| JsError::new(&format!("invalid band: `{k}` is not a row index")))
    };
    let values: Float64Array = field(value, "band", "values")?
        .dyn_into()
        .map_err(|_| JsError::new("invalid band: `values` is not a Float64Array"))?;
    let rows = ConnectionRows {
        rows: index("start")?..index("end")?,
        values: values.to_vec(),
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

/// `cold_probes({..model, range, grid, force}, nodes)` → `{probes, solver}`: the cold solves
/// (from the viscous start) at `nodes` for [`Assembly::pending`].
#[wasm_bindgen]
pub fn cold_probes(params: JsValue, nodes: Vec<u32>) -> Result<JsValue, JsError> {
    let (swimmer, grid) = worker_model(params)?;
    let nodes: Vec<usize> = nodes.into_iter().map(|n| n as usize).collect();
    let mut stats = SolverStats::default();
    let probes = solve_cold(&swimmer, &grid.axis(), &nodes, &mut stats).map_err(js_error)?;
    worker_result(Vec::new(), &probes, &stats)
}

/// A pooled grid being assembled: the field, its failed nodes and the ambiguity search.
#[wasm_bindgen]
pub struct Assembly {
    params: GridParams,
    swimmer: Swimmer,
    field: ConnectionField,
    failed: Vec<usize>,
    flood: Flood,
    stats: SolverStats,
}

#[wasm_bindgen]
impl Assembly {
    /// Assembles `bands` (`connection_rows` results covering the `sampled_rows` once) on the grid of
    /// `{..model, range, grid, mpc}`.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue, bands: Array) -> Result<Assembly, JsError> {
        let (params, grid) = grid_params(params)?;
        let (rows, stats) = bands_of(&bands)?;
        let probes: Vec<Probe> = rows.iter().flat_map(|r| r.probes.iter().copied()).collect();
        let swimmer = params.model.build().map_err(js_error)?;
        let field = ConnectionField::from_rows(&swimmer, grid, &rows).map_err(js_error)?;
        let failed = field.failed_nodes(&swimmer).map_err(js_error)?;
        let flood = Flood::new(&swimmer, &field, &probes);
        Ok(Assembly {
            params,
            swimmer,
            field,
            failed,
            flood,
            stats,
        })
    }

    /// The nodes whose cold solves the ambiguity search needs next (empty: complete).
    pub fn pending(&mut self) -> Vec<u32> {
        self.flood
            .pending(&self.field)
            .into_iter()
            .map(|n| n as u32)
            .collect()
    }

    /// Hands back one `cold_probes` result.
    pub fn feed(&mut self, result: JsValue) -> Result<(), JsError> {
        let probes = probes_of(&result, "cold probes")?;
        let stats = stats_of(&result, "cold probes")?;
        self.flood.feed(&probes).map_err(js_error)?;
        self.stats.merge(stats);
        Ok(())
    }

    /// The [`Analysis`]; refused while nodes are pending.
    pub fn finish(self) -> Result<Analysis, JsError> {
        let Assembly {
            params,
            swimmer,
            field,
            failed,
            flood,
            stats,
        } = self;
        let ambiguous = flood.finish(&field).map_err(js_error)?;
        Analysis::from_parts(
            swimmer,
            (field, SampleReport { failed, ambiguous }),
            stats,
            &params.mpc,
        )
    }
}
