//! Exports for the directional connection on the page ([`crate::physics::directional`]): the
//! field sampled once per model in bands of rows by the worker pool, as the linear connection
//! is ([`super::analysis`]), then read with no solves while a gait is dragged.
//!
//! Protocol (page `www/analysis.js`):
//! 1. `directional_rows({..model, range, grid})` → `[start, end]`, the rows the pool samples;
//! 2. each worker runs `directional_band({..model, range, grid, force}, start, end)` → `{start,
//!    end, values, filled, solver}`, `values` a `Float64Array((end − start) · m · K · 3)`
//!    row-major over (i, j, direction, x|y|θ) ([`crate::physics::DirectionalRows`]), with K =
//!    [`DEFAULT_DIRECTIONS`] from the wave phase for a nonlinear law (2 columns for a linear
//!    one) and the default [`Representation`]: the defaults of `predict --decompose`, written
//!    once in the core;
//! 3. `new DirectionalField({..model, range, grid}, bands)` joins them (bit for bit the serial
//!    field); then `Analysis.directional(field, gait)` is the line integral ∮ ξ dt of the gait
//!    in the analysis frame ([`directional_integral`], [`DEFAULT_STEPS`] phases),
//!    `field.family_height(centre)` the height function of the circles about `centre`
//!    ([`family_height`], posture frame) and `field.family_integrate(centre, gait)` its area
//!    integral over a gait.
//!
//! `compare(d, reference)` gives any displacement its direction (degrees from the body axis)
//! and its vector and length errors against a reference ([`Estimate`]), the page's table.

use super::analysis::Analysis;
use super::geometry::gait_of;
use super::wire::{band_index, band_values, grid_params, stats_of};
use super::{js_error, to_js};
use crate::analysis::decomposition::{directional_integral, directional_work, Estimate};
use crate::analysis::predict::Displacement;
use crate::geometry::family::family_height;
use crate::physics::directional::{
    DirectionalField as Field, DirectionalRows, Origin, Representation, DEFAULT_DIRECTIONS,
};
use crate::physics::model::Swimmer;
use crate::physics::simulate::DEFAULT_STEPS;
use crate::physics::solve::SolverStats;
use crate::shape::grid::Grid;
use js_sys::{Array, Float64Array, Object, Reflect};
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

/// The swimmer and grid of `{..model, range, grid, force}`, refused beyond the work budget
/// of the directional field without `force`.
fn model_of(params: JsValue) -> Result<(Swimmer, Grid), JsError> {
    let (p, grid) = grid_params(params)?;
    let swimmer = p.model.build().map_err(js_error)?;
    directional_work(&swimmer, &grid)
        .check(p.force)
        .map_err(js_error)?;
    Ok((swimmer, grid))
}

/// `directional_rows({..model, range, grid})` → `[start, end]`: the rows of the directional
/// field the pool samples (from the centre up for a mirror-symmetric swimmer).
#[wasm_bindgen]
pub fn directional_rows(params: JsValue) -> Result<Vec<u32>, JsError> {
    let (swimmer, grid) = model_of(params)?;
    let rows = Field::sampled_rows(&swimmer, grid.m(), DEFAULT_DIRECTIONS).map_err(js_error)?;
    Ok(vec![rows.start as u32, rows.end as u32])
}

/// `directional_band({..model, range, grid, force}, start, end)` → `{start, end, values,
/// filled, solver}` (module doc for the layout).
#[wasm_bindgen]
pub fn directional_band(params: JsValue, start: usize, end: usize) -> Result<JsValue, JsError> {
    let (swimmer, grid) = model_of(params)?;
    let mut stats = SolverStats::default();
    let band = Field::sample_rows(
        &swimmer,
        &grid,
        DEFAULT_DIRECTIONS,
        Origin::of(&swimmer),
        start..end,
        &mut stats,
    )
    .map_err(js_error)?;
    let obj = Object::new();
    for (k, v) in [
        ("start", JsValue::from(start as u32)),
        ("end", JsValue::from(end as u32)),
        ("values", Float64Array::from(band.values.as_slice()).into()),
        ("filled", JsValue::from(band.filled as u32)),
        ("solver", to_js(&stats)?),
    ] {
        Reflect::set(&obj, &k.into(), &v)
            .map_err(|_| JsError::new("internal error: cannot build the band"))?;
    }
    Ok(obj.into())
}

/// One `directional_band` result and its solver tally.
fn band_of(value: &JsValue) -> Result<(DirectionalRows, SolverStats), JsError> {
    let rows = DirectionalRows {
        rows: band_index(value, "start")?..band_index(value, "end")?,
        values: band_values(value)?,
        filled: band_index(value, "filled")?,
    };
    Ok((rows, stats_of(value, "band")?))
}

/// The directional connection of one model, joined from the pool's bands.
#[wasm_bindgen]
pub struct DirectionalField {
    field: Field,
}

#[derive(Serialize)]
struct Info {
    directions: usize,
    representation: Representation,
    origin: Origin,
    filled: usize,
    masked_nodes: usize,
    solver: SolverStats,
}

#[wasm_bindgen]
impl DirectionalField {
    /// Joins `bands` (`directional_band` results covering `directional_rows` once, any
    /// order) on the grid of `{..model, range, grid}`.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue, bands: Array) -> Result<DirectionalField, JsError> {
        let (swimmer, grid) = model_of(params)?;
        let mut stats = SolverStats::default();
        let mut rows = Vec::with_capacity(bands.length() as usize);
        for value in bands.iter() {
            let (r, s) = band_of(&value)?;
            stats.merge(s);
            rows.push(r);
        }
        let field = Field::from_rows(
            &swimmer,
            grid,
            DEFAULT_DIRECTIONS,
            Representation::default(),
            Origin::of(&swimmer),
            &rows,
            stats,
        )
        .map_err(js_error)?;
        Ok(DirectionalField { field })
    }

    /// `info()` → `{directions, representation, origin, filled, masked_nodes, solver}`.
    pub fn info(&self) -> Result<JsValue, JsError> {
        let f = &self.field;
        to_js(&Info {
            directions: f.directions(),
            representation: f.representation(),
            origin: f.origin(),
            filled: f.filled,
            masked_nodes: f.failed.len(),
            solver: f.stats,
        })
    }

    /// `family_height(centre)` → `{m, w1, w2, x, y, theta}` (`Float64Array`s, row-major as
    /// `height`): the height function of the circles about `centre` = [w1, w2], in the posture
    /// frame.
    pub fn family_height(&self, centre: Vec<f64>) -> Result<JsValue, JsError> {
        let h = family_height(&self.field, centre_of(&centre)?).map_err(js_error)?;
        let obj = Object::new();
        let axis = Float64Array::from(self.field.grid().axis().as_slice());
        let set = |k: &str, v: &JsValue| {
            Reflect::set(&obj, &k.into(), v)
                .map(|_| ())
                .map_err(|_| JsError::new("internal error: cannot build the family height"))
        };
        set("m", &JsValue::from(self.field.grid().m() as u32))?;
        set("w1", &axis)?;
        set("w2", &axis)?;
        for (name, c) in ["x", "y", "theta"].iter().zip(&h.components) {
            set(name, &Float64Array::from(c.values()).into())?;
        }
        Ok(obj.into())
    }

    /// `family_integrate(centre, gait)` → `{dx, dy, dtheta, bl}`: the area integral of the family
    /// height function of `centre` over `gait` (the directional line integral when `gait` is a
    /// circle about `centre`, posture frame).
    pub fn family_integrate(&self, centre: Vec<f64>, gait: JsValue) -> Result<JsValue, JsError> {
        let gait = gait_of(gait)?;
        let h = family_height(&self.field, centre_of(&centre)?).map_err(js_error)?;
        to_js(&Displacement::from(
            h.integrate(gait.as_ref()).map_err(js_error)?,
        ))
    }
}

fn centre_of(c: &[f64]) -> Result<[f64; 2], JsError> {
    match c {
        [a, b] if a.is_finite() && b.is_finite() => Ok([*a, *b]),
        _ => Err(JsError::new("invalid centre: expected [w1, w2], finite")),
    }
}

#[wasm_bindgen]
impl Analysis {
    /// `directional(field, gait)` → `{dx, dy, dtheta, bl}`: ∮ ξ dt of `gait` with ξ from the
    /// sampled directional `field` (no solves), in the analysis frame; refused where the gait
    /// leaves the grid or reads nodes whose solves failed.
    pub fn directional(&self, field: &DirectionalField, gait: JsValue) -> Result<JsValue, JsError> {
        let gait = gait_of(gait)?;
        let d = directional_integral(self.model(), &field.field, gait.as_ref(), DEFAULT_STEPS)
            .map_err(js_error)?;
        to_js(&Displacement::from(d))
    }
}

#[derive(Deserialize)]
struct Pose {
    dx: f64,
    dy: f64,
    dtheta: f64,
}

/// `compare(d, reference)` → `{dx, dy, dtheta, bl, direction, vector_error, length_error}`:
/// `d` ({dx, dy, dtheta}) with its direction atan2(dy, dx) in degrees and its errors against
/// `reference`, |Δ − Δ_ref| / |Δ_ref| and |Δ| / |Δ_ref| − 1 in (dx, dy) ([`Estimate`]).
#[wasm_bindgen]
pub fn compare(d: JsValue, reference: JsValue) -> Result<JsValue, JsError> {
    let pose = |v: JsValue| -> Result<[f64; 3], JsError> {
        let p: Pose = serde_wasm_bindgen::from_value(v)
            .map_err(|e| JsError::new(&format!("invalid displacement: {e}")))?;
        Ok([p.dx, p.dy, p.dtheta])
    };
    to_js(&Estimate::new(pose(d)?, pose(reference)?))
}
