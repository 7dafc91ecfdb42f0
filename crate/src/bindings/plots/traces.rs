//! `plot_curve`, `plot_performance` and `plot_body`: curves against a gait parameter and the
//! body animation ([`crate::figure::curves`], [`crate::figure::performance`],
//! [`crate::figure::body`]).

use super::{bad_input, draw, get_array, read, read_optional, render, Drawn};
use crate::figure::body::BodyFrame;
use crate::figure::curves::CurveFigure;
use crate::figure::performance::{Performance, PredictionPoint};
use js_sys::Reflect;
use wasm_bindgen::prelude::*;

/// Where the plot area sits on its canvas, so that JS can map values to pixels:
/// `{left, top, width, height}` in CSS pixels of the canvas and the value ranges `x`
/// (κ_mλ_s) and `y` (BL per cycle) that span it, [min, max].
#[derive(serde::Serialize)]
struct CurveArea {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    x: [f64; 2],
    y: [f64; 2],
}

/// `plot_curve(target, curve)`: a result of the `curve` export (kind `amplitude`, `offset`
/// or `sidewinding`), geometric as lines and direct RFT as open markers.
#[wasm_bindgen]
pub fn plot_curve(target: JsValue, curve: JsValue) -> Result<JsValue, JsError> {
    render(target, &read::<CurveFigure>(curve, "curve result")?)
}

/// `plot_performance(target, predictions, animal, y_label, bands, gait, observed)`: displacement per
/// cycle against κ_mλ_s for `[{amplitude, geometric: {dx}, rft: {dx} | null}]` (null: RFT
/// still computing); `animal = {amplitude, displacement, displacement_sd}` (a preset) adds the
/// measured mean ± sd; `y_label` (optional) names the plotted quantity when it is not Δx
/// (√(Δx² + Δy²) for sidewinding); `bands` (optional) `[{label, x, lo, hi, color}]` are shaded
/// behind the curves (`color`: 0 grey, 1 red, as the curves; a NaN in `lo` or `hi`, a withheld
/// value, breaks the band); `gait` (optional) `{amplitude | null, value}` marks the gait being
/// edited (a triangle at its amplitude, or a line at its value for a gait that is not a
/// circle); `observed` (optional) `{amplitude, displacement, displacement_sd}` is what loaded
/// midlines show (the `observe` report's displacement per cycle at the template's κ_mλ_s),
/// drawn as a purple dot with its sd. On a canvas it returns the `CurveArea` (SVG: the SVG text).
#[wasm_bindgen]
pub fn plot_performance(
    target: JsValue,
    predictions: JsValue,
    animal: JsValue,
    y_label: Option<String>,
    bands: JsValue,
    gait: JsValue,
    observed: JsValue,
) -> Result<JsValue, JsError> {
    let points: Vec<PredictionPoint> = read(predictions, "predictions")?;
    if points.is_empty() {
        return Err(bad_input("no predictions to plot"));
    }
    let figure = Performance {
        points,
        animal: read_optional(animal, "animal")?,
        observed: read_optional(observed, "observed")?,
        gait: read_optional(gait, "gait")?,
        y_label: y_label.unwrap_or_else(|| "Δx (BL / cycle)".into()),
        bands: read_optional(bands, "bands")?.unwrap_or_default(),
    };
    match draw(&target, &figure)? {
        Drawn::Canvas(p) => crate::bindings::to_js(&CurveArea {
            left: p.left,
            top: p.top,
            width: p.width,
            height: p.height,
            x: p.x,
            y: p.y,
        }),
        Drawn::Svg(text) => Ok(JsValue::from(text)),
    }
}

fn get_usize(obj: &JsValue, key: &str) -> Result<usize, JsError> {
    Reflect::get(obj, &key.into())
        .ok()
        .and_then(|v| v.as_f64())
        .filter(|v| v.is_finite() && *v >= 0.0 && v.fract() == 0.0)
        .map(|v| v as usize)
        .ok_or_else(|| bad_input(format!("`{key}` must be a whole number")))
}

/// `plot_body(target, animation, step)`: frame `step` (0..=steps) of an `animation` result.
#[wasm_bindgen]
pub fn plot_body(target: JsValue, animation: JsValue, step: u32) -> Result<JsValue, JsError> {
    let frame = BodyFrame {
        nodes: get_usize(&animation, "nodes")?,
        positions: get_array(&animation, "positions")?,
        contact: get_array(&animation, "contact")?,
        poses: get_array(&animation, "poses")?,
        step: step as usize,
    };
    render(target, &frame)
}

#[cfg(test)]
mod tests {
    use crate::bindings::animation::frames;
    use crate::figure::body::BodyFrame;
    use crate::physics::ModelParams;
    use wasm_bindgen_test::wasm_bindgen_test;

    /// A sidewinding animation as the export computes it: part of the body is lifted, so the
    /// frame names the ground contact.
    #[wasm_bindgen_test]
    fn sidewinding_frames_show_the_contact_pattern() {
        let model = ModelParams {
            substrate: Some(crate::physics::Substrate::Sidewinding),
            ..Default::default()
        };
        let f = frames(&model, 6.0, 0.0, 20).unwrap();
        let frame = BodyFrame {
            nodes: f.nodes,
            positions: f.positions,
            contact: f.contact,
            poses: f.poses,
            step: 5,
        };
        let out = crate::figure::svg(&frame, 500, 400).unwrap();
        assert!(
            out.contains("on the ground"),
            "sidewinding lifts part of the body"
        );
        // The body's segments, one path each, besides the traces and the legend.
        assert!(out.matches("<polyline").count() > frame.nodes);
    }
}
