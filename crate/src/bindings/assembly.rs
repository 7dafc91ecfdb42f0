//! Assembling a pooled grid in steps, so that the ambiguity search's cold solves run in the
//! worker pool and not in the thread that holds the [`Analysis`] (the page's main thread,
//! which must stay responsive; bare sidewinding's flood on 41 × 41 is ~2.6 s of cold solves).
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

use super::analysis::Analysis;
use super::js_error;
use super::wire::{
    bands_of, grid_params, probes_of, stats_of, worker_model, worker_result, GridParams,
};
use crate::physics::ambiguity::{Flood, SampleReport};
use crate::physics::branches::{cold_probes as solve_cold, Probe};
use crate::physics::connection::ConnectionField;
use crate::physics::model::Swimmer;
use crate::physics::solve::SolverStats;
use js_sys::Array;
use wasm_bindgen::prelude::*;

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
