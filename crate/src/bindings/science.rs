//! Exports for the science tools: error decomposition, uncertainty bands and SVG figures
//! (`predict --decompose`, `--vary`, `reproduce`, the species view).
//!
//! Results are plain objects (serde-wasm-bindgen); figures are SVG strings of
//! [`crate::figure::species`], so node and workers draw without a canvas.

use super::geometry::CURVE_KEYS;
use super::physics::{predict_params, with_options, PREDICT_KEYS};
use super::{from_json, js_error, to_js, to_json};
use crate::analysis::bands::{runs, Band, Vary};
use crate::analysis::budget::Work;
use crate::analysis::curves::{curve as curve_core, CurveParams};
use crate::analysis::decomposition::{
    decompose as decompose_core, mean_residual, Decomposition, ErrorBudget,
};
use crate::analysis::predict::{predict as predict_core, Displacement, PredictParams};
use crate::analysis::track::TrackAngles;
use crate::physics::body::Frame;
use crate::physics::contact_fraction::{mean_contact_fraction, ContactFraction};
use crate::shape::gait::Circle;
use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Phases at which the residual and the contact fraction are averaged along a gait.
const GAIT_SAMPLES: usize = 180;

#[derive(Serialize)]
struct DecomposeOut {
    amplitude: f64,
    offset: f64,
    frame: Frame,
    decomposition: Decomposition,
    error_budget: ErrorBudget,
    contact: ContactFraction,
    track_angle: Option<TrackAngles>,
}

/// `decompose({..predict params})` → `{amplitude, offset, frame, decomposition: {linear_curl,
/// linear_total, exp_map, directional, next_order, body_velocity_integral, rft, rft_start_mean}
/// (each {dx, dy, dtheta, bl, direction, vector_error, length_error}), rft_start_spread,
/// reference, cost, family, track}, error_budget: {ansatz, noncommutativity, ansatz_residual,
/// dominant, summary, ...}, contact: {mean, min, max}, track_angle: {geometric, directional, rft,
/// measured} (degrees, sidewinding only)}`.
#[wasm_bindgen]
pub fn decompose(params: JsValue) -> Result<JsValue, JsError> {
    let p = predict_params(to_json(params)?)?;
    let gait = Circle::new(p.amplitude, p.offset).map_err(js_error)?;
    crate::analysis::decomposition::decompose_work(&p)
        .and_then(|w| w.check(p.options.force))
        .map_err(js_error)?;
    let model = p
        .sample_grid()
        .and_then(|grid| p.options.sample_on(&p.model, grid))
        .map_err(js_error)?;
    let mut stats = model.stats;
    let d = decompose_core(&model, &gait, p.options.steps, &mut stats).map_err(js_error)?;
    let contact = mean_contact_fraction(&model.swimmer, &gait, GAIT_SAMPLES).map_err(js_error)?;
    let sidewinding = model.swimmer.contact_model().is_some();
    to_js(&DecomposeOut {
        amplitude: gait.amplitude(),
        offset: gait.offset(),
        frame: model.frame,
        error_budget: d.budget(mean_residual(&model, &gait, GAIT_SAMPLES)),
        track_angle: sidewinding.then(|| {
            let measured = d.track.map_or(f64::NAN, |t| t.angle);
            TrackAngles::of(
                &d.linear_curl.displacement(),
                &d.directional.displacement(),
                &d.rft_start_mean.displacement(),
                measured,
            )
        }),
        decomposition: d,
        contact,
    })
}

pub(crate) fn parse_vary(vary: Vec<String>) -> Result<Vec<Vary>, JsError> {
    if vary.is_empty() {
        return Err(JsError::new(
            "invalid parameter `vary`: give at least one NAME=lo:hi[:k]",
        ));
    }
    vary.iter()
        .map(|s| Vary::parse(s).map_err(js_error))
        .collect()
}

/// The runs of a band parsed, refused before any of them when their work together exceeds
/// the budget ([`crate::analysis::budget`]) without `force`.
fn band_runs<T: DeserializeOwned>(
    base: serde_json::Value,
    vary: &[Vary],
    allowed: &[String],
    work: impl Fn(&T) -> crate::Result<(Work, bool)>,
) -> Result<Vec<(Vec<f64>, T)>, JsError> {
    let mut parsed = Vec::new();
    let (mut total, mut force) = (Work::default(), false);
    for (v, json) in runs(&base, vary, allowed).map_err(js_error)? {
        let p: T = from_json(json, allowed)?;
        let (w, f) = work(&p).map_err(js_error)?;
        (total, force) = (total.plus(w), f);
        parsed.push((v, p));
    }
    total.check(force).map_err(js_error)?;
    Ok(parsed)
}

/// `predict_band({..predict params}, ["NAME=lo:hi[:k]", ...])` → `{parameters, values,
/// geometric: {bl, dx, dtheta}, rft: {bl, dx, dtheta}}` with each `{min, median, max}`.
#[wasm_bindgen]
pub fn predict_band(params: JsValue, vary: Vec<String>) -> Result<JsValue, JsError> {
    let vary = parse_vary(vary)?;
    let allowed = with_options(&PREDICT_KEYS);
    let mut values = Vec::new();
    let mut results = Vec::new();
    let work = |p: &PredictParams| Ok((p.work()?, p.options.force));
    for (v, p) in band_runs(to_json(params)?, &vary, &allowed, work)? {
        let r = predict_core(&p).map_err(js_error)?;
        values.push(v);
        results.push((r.geometric, Some(r.rft)));
    }
    to_js(&Band::new(&vary, values, &results).map_err(js_error)?)
}

#[derive(Serialize)]
struct CurveBandPoint {
    x: f64,
    band: Band,
}

/// `curve_band({..curve params}, ["NAME=lo:hi[:k]", ...])` → `{points: [{x, band}]}`: the band
/// of the first series at every abscissa of the curve.
#[wasm_bindgen]
pub fn curve_band(params: JsValue, vary: Vec<String>) -> Result<JsValue, JsError> {
    let vary = parse_vary(vary)?;
    let allowed = with_options(&CURVE_KEYS);
    let mut values = Vec::new();
    let mut per_run: Vec<Vec<(f64, Displacement, Option<Displacement>)>> = Vec::new();
    let work = |p: &CurveParams| Ok((p.work()?, p.options.force));
    for (v, p) in band_runs(to_json(params)?, &vary, &allowed, work)? {
        let c = curve_core(&p).map_err(js_error)?;
        let series = c
            .series
            .first()
            .ok_or_else(|| JsError::new("internal error: a curve without series"))?;
        per_run.push(
            series
                .points
                .iter()
                .map(|pt| (pt.x, pt.geometric, pt.rft))
                .collect(),
        );
        values.push(v);
    }
    let n = per_run.first().map_or(0, Vec::len);
    let mut points = Vec::with_capacity(n);
    for k in 0..n {
        let results: Vec<_> = per_run.iter().map(|r| (r[k].1, r[k].2)).collect();
        let band = Band::new(&vary, values.clone(), &results).map_err(js_error)?;
        points.push(CurveBandPoint {
            x: per_run[0][k].0,
            band,
        });
    }
    #[derive(Serialize)]
    struct Out {
        points: Vec<CurveBandPoint>,
    }
    to_js(&Out { points })
}

/// `svg_line({title, x_label, y_label, lines: [{label, x, y, dashed, color}], shades: [{label,
/// x, lo, hi, color}], crosses: [{label, x, y, x_err, y_err, color}], width, height})` → SVG text.
#[cfg(feature = "figures")]
#[wasm_bindgen]
pub fn svg_line(figure: JsValue) -> Result<String, JsError> {
    let f: crate::figure::species::LineFigure = serde_wasm_bindgen::from_value(figure)
        .map_err(|e| JsError::new(&format!("invalid figure: {e}")))?;
    f.svg()
        .map_err(|e| JsError::new(&format!("invalid figure: {e}")))
}

/// `svg_map({title, m, lo, hi, values (m*m row-major, i = w1), gaits: [{amplitude, offset}],
/// sequential, width, height})` → SVG text.
#[cfg(feature = "figures")]
#[wasm_bindgen]
pub fn svg_map(figure: JsValue) -> Result<String, JsError> {
    let f: crate::figure::species::MapFigure = serde_wasm_bindgen::from_value(figure)
        .map_err(|e| JsError::new(&format!("invalid figure: {e}")))?;
    f.svg()
        .map_err(|e| JsError::new(&format!("invalid figure: {e}")))
}
