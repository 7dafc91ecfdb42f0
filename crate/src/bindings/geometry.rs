//! Exports for gait analysis: gait integrals, performance/turning curves, gait optimisation.

use super::physics::{height_analysis, with_options};
use super::{from_json, js_error, to_js, to_json};
use crate::analysis::curves::{curve as curve_core, CurveParams};
use crate::analysis::maps::{gait_integral as gait_integral_core, GaitIntegralParams, GaitSpec};
use crate::analysis::optimization::{optimize as optimize_core, OptimizeParams};
use crate::analysis::sweep::SweepParams;
use serde::Deserialize;
use wasm_bindgen::prelude::*;

#[derive(Deserialize)]
struct GaitFile {
    name: String,
    text: String,
}

/// Turns the `gait` key into a [`GaitSpec`] object: a string `circle:r`, `offset:r,xc` or
/// `ellipse:a,b,phi`, an object `{kind, ...}`, or `gait_file: {name, text}` (one `w1 w2` pair
/// per line, `#` comments) for a drawn or measured polyline.
fn resolve_gait(json: &mut serde_json::Value) -> Result<(), JsError> {
    let Some(obj) = json.as_object_mut() else {
        return Ok(());
    };
    let spec = match (obj.remove("gait_file"), obj.get("gait")) {
        (Some(file), _) => {
            let f: GaitFile = serde_json::from_value(file).map_err(|e| {
                JsError::new(&format!("invalid gait_file: expected {{name, text}}: {e}"))
            })?;
            Some(GaitSpec::from_points_text(&f.text, &f.name).map_err(js_error)?)
        }
        (None, Some(serde_json::Value::String(text))) => {
            Some(GaitSpec::parse(text).map_err(js_error)?)
        }
        _ => None,
    };
    if let Some(spec) = spec {
        let value = serde_json::to_value(spec)
            .map_err(|e| JsError::new(&format!("internal error: {e}")))?;
        obj.insert("gait".into(), value);
    }
    Ok(())
}

/// `gait_integral({..model, gait, gait_file, grid, range, rft, steps, mpc})` → `{frame, range,
/// area, orientation, curl, total, line, exp_map, rft, mpc}` (each displacement
/// `{dx, dy, dtheta, bl}`): the Stokes integrals of dA and DA over the gait, the line-integral
/// cross-check, the exp-map corrected displacement and, with `rft: true`, direct RFT.
#[wasm_bindgen]
pub fn gait_integral(params: JsValue) -> Result<JsValue, JsError> {
    to_js(&gait_integral_core(&gait_integral_params(to_json(params)?)?).map_err(js_error)?)
}

/// The `gait_integral` parameters, the gait resolved (a file's points parsed).
pub(crate) fn gait_integral_params(
    mut json: serde_json::Value,
) -> Result<GaitIntegralParams, JsError> {
    resolve_gait(&mut json)?;
    from_json(json, &with_options(&["gait", "rft"]))
}

/// Keys of `curve` besides the model's and the shared options.
pub(crate) const CURVE_KEYS: [&str; 8] = [
    "kind",
    "from",
    "to",
    "points",
    "amplitude",
    "offset",
    "drag_ratios",
    "rft",
];

/// The `curve` parameters.
pub(crate) fn curve_params(json: serde_json::Value) -> Result<CurveParams, JsError> {
    from_json(json, &with_options(&CURVE_KEYS))
}

/// The `sweep` parameters.
pub(crate) fn sweep_params(json: serde_json::Value) -> Result<SweepParams, JsError> {
    from_json(
        json,
        &with_options(&["amplitudes", "offset", "sidewinding"]),
    )
}

/// The `optimize` parameters.
pub(crate) fn optimize_params(json: serde_json::Value) -> Result<OptimizeParams, JsError> {
    from_json(
        json,
        &with_options(&[
            "objective",
            "order",
            "bound",
            "amplitude",
            "offset",
            "iterations",
        ]),
    )
}

/// `analysis_options()` → the defaults of the options every geometric call shares, `{grid,
/// range, steps, bracket, mpc, force}`, `range_margin`, the grid half-width per unit of gait
/// extent used when no range is given, and `work_limit`, the work a run may take without
/// `force` ([`crate::analysis::budget::WORK_LIMIT`]), `grid_nodes` and `ranges` (the `Ranges` table below).
#[wasm_bindgen]
pub fn analysis_options() -> Result<JsValue, JsError> {
    use crate::analysis::budget::WORK_LIMIT;
    use crate::analysis::options::{AnalysisOptions, RANGE_MARGIN};
    #[derive(serde::Serialize)]
    struct Defaults {
        #[serde(flatten)]
        options: AnalysisOptions,
        range_margin: f64,
        work_limit: u64,
        grid_nodes: (usize, usize),
        ranges: Ranges,
    }
    let grid_nodes = crate::shape::grid::GRID_NODES;
    to_js(&Defaults {
        options: AnalysisOptions::default(),
        range_margin: RANGE_MARGIN,
        work_limit: WORK_LIMIT,
        grid_nodes,
        ranges: Ranges::default(),
    })
}

/// The accepted `[lo, hi]` (inclusive) of every bounded option outside the substrate
/// catalogue, each from the constant its check reads, by the binding whose parameter it is
/// (`steps` for every command that integrates direct RFT; `vary_runs` the runs of one band).
#[derive(serde::Serialize)]
struct Ranges {
    steps: (usize, usize),
    pca: PcaRanges,
    curve_points: (usize, usize),
    sweep_amplitudes: (usize, usize),
    optimize: OptimizeRanges,
    world: WorldRanges,
    vary_runs: (usize, usize),
}

#[derive(serde::Serialize)]
struct PcaRanges {
    points: (usize, usize),
    modes: (usize, usize),
    density_grid: (usize, usize),
    fill_gaps: (usize, usize),
    smooth: (f64, f64),
}

#[derive(serde::Serialize)]
struct OptimizeRanges {
    order: (usize, usize),
    iterations: (usize, usize),
}

#[derive(serde::Serialize)]
struct WorldRanges {
    cycles: (usize, usize),
    frames_per_cycle: (usize, usize),
    substeps: (usize, usize),
}

impl Default for Ranges {
    fn default() -> Self {
        use crate::kinematics::options as pca;
        use crate::physics::world;
        Ranges {
            steps: crate::physics::simulate::STEPS,
            pca: PcaRanges {
                points: pca::POINTS,
                modes: pca::MODES,
                density_grid: pca::DENSITY_GRID,
                fill_gaps: pca::FILL_GAPS,
                smooth: pca::SMOOTH,
            },
            curve_points: crate::analysis::curves::POINTS,
            sweep_amplitudes: (2, crate::analysis::sweep::MAX_AMPLITUDES),
            optimize: OptimizeRanges {
                order: (1, crate::geometry::optimize::MAX_ORDER),
                iterations: crate::analysis::optimization::ITERATIONS,
            },
            world: WorldRanges {
                cycles: world::CYCLES,
                frames_per_cycle: world::FRAMES_PER_CYCLE,
                substeps: world::SUBSTEPS,
            },
            vary_runs: (1, crate::analysis::bands::MAX_RUNS),
        }
    }
}

/// `sweep({..model, amplitudes, offset, sidewinding, grid, range, steps, bracket, mpc})` →
/// `{points: [predict result per amplitude], solver, optimum}`: every amplitude on one grid,
/// the same numbers as the `amplitude` curve.
#[wasm_bindgen]
pub fn sweep(params: JsValue) -> Result<JsValue, JsError> {
    to_js(&crate::analysis::sweep::sweep(&sweep_params(to_json(params)?)?).map_err(js_error)?)
}

/// `curve({..model, kind: amplitude|offset|sidewinding, from, to, points, amplitude,
/// drag_ratios, grid, bracket, rft, steps, mpc})` → `{kind, series: [{drag_ratio, points:
/// [{x, geometric, rft}], optimum, solver}]}`.
#[wasm_bindgen]
pub fn curve(params: JsValue) -> Result<JsValue, JsError> {
    to_js(&curve_core(&curve_params(to_json(params)?)?).map_err(js_error)?)
}

/// `optimize({..model, objective: x|y|theta, order, bound, amplitude, offset, bracket, grid,
/// iterations, steps, mpc})` → the optimal Fourier gait, its value, its direct-RFT check, the
/// best centred circle and the distance of the animal's circle (`amplitude`, `offset`) from it.
#[wasm_bindgen]
pub fn optimize(params: JsValue) -> Result<JsValue, JsError> {
    to_js(&optimize_core(&optimize_params(to_json(params)?)?).map_err(js_error)?)
}

/// A height function sampled once, for interactive gait editing: build it with
/// `new HeightField({..model, range, grid, mpc})` (the expensive part: one connection per
/// grid node, and the mpc solve), then call `integrate(gait, bracket)` as often as the gait
/// changes (a fraction of a millisecond each, see `make bench`).
#[wasm_bindgen]
pub struct HeightField {
    curl: crate::geometry::height::HeightFunction,
    total: crate::geometry::height::HeightFunction,
}

#[wasm_bindgen]
impl HeightField {
    /// Samples the connection and both height functions (dA and DA) on the grid.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue) -> Result<HeightField, JsError> {
        let analysis = height_analysis(params)?;
        Ok(HeightField {
            curl: analysis.height(false),
            total: analysis.height(true),
        })
    }

    /// `integrate(gait, bracket)` → `{dx, dy, dtheta, bl}` per cycle: ∬ dA (or ∬ DA with
    /// `bracket`) over a gait given as `circle:r`, `offset:r,xc`, `ellipse:a,b,phi` or a
    /// `{kind, ...}` object (`polyline` with `points: [[w1, w2], ...]` for a drawn path).
    pub fn integrate(&self, gait: JsValue, bracket: bool) -> Result<JsValue, JsError> {
        let gait = gait_of(gait)?;
        let field = if bracket { &self.total } else { &self.curl };
        let d = field.integrate(gait.as_ref()).map_err(js_error)?;
        to_js(&crate::analysis::predict::Displacement::from(d))
    }
}

/// `gait_extent(gait)` → the largest |w1|, |w2| the gait reaches (κλ_s), the extent the CLI
/// takes for its default grid range ([`crate::analysis::maps::extent`]); the page sizes its
/// grid and tells a gait that left the grid by it.
#[wasm_bindgen]
pub fn gait_extent(gait: JsValue) -> Result<f64, JsError> {
    Ok(crate::shape::extent::extent(gait_of(gait)?.as_ref()))
}

/// `gait_path(gait, samples)` → `Float64Array(2 · n)`, the gait's points (w1, w2) interleaved
/// (row-major, one row per point): α(t) at `samples` evenly spaced phases of one cycle
/// ([`crate::shape::gait::phases`]), or a polyline's own vertices. The page draws the gait
/// with it, so that the drawn path is the integrated one.
#[wasm_bindgen]
pub fn gait_path(gait: JsValue, samples: usize) -> Result<js_sys::Float64Array, JsError> {
    let gait = gait_of(gait)?;
    if samples < 3 {
        return Err(JsError::new(&format!(
            "invalid samples: {samples} (a closed path needs at least 3)"
        )));
    }
    let points: Vec<f64> = match gait.vertices() {
        Some(v) => v.iter().flatten().copied().collect(),
        None => crate::shape::gait::phases(gait.as_ref(), samples)
            .into_iter()
            .flat_map(|t| gait.shape(t))
            .collect(),
    };
    Ok(js_sys::Float64Array::from(points.as_slice()))
}

/// A gait given as `circle:r`, `offset:r,xc`, `ellipse:a,b,phi` or a `{kind, ...}` object.
pub(crate) fn gait_of(gait: JsValue) -> Result<Box<dyn crate::shape::gait::Gait>, JsError> {
    let spec: GaitSpec = match gait.as_string() {
        Some(text) => GaitSpec::parse(&text).map_err(js_error)?,
        None => serde_json::from_value(to_json(gait)?)
            .map_err(|e| JsError::new(&format!("invalid gait: {e}")))?,
    };
    spec.build().map_err(js_error)
}
