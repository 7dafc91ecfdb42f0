//! The page's plots: each export converts its input (plain objects through serde,
//! `Float64Array`s for bulk grids, row-major with i = w1 index, see [`super`]) into a figure
//! of [`crate::figure`] and picks the backend.
//!
//! Every plot export takes a `target` first: an `HTMLCanvasElement` (drawn at the canvas's
//! current pixel size with plotters-canvas; the page sizes canvases for the device pixel
//! ratio first, and the layout is in CSS px, scaled by `devicePixelRatio`) or `{width,
//! height}` in CSS px (returns the SVG text of the same plot at scale 1).

mod maps;
mod pca;
mod traces;

pub use maps::{plot_height, plot_optimum};
pub use pca::{plot_covariance, plot_density, plot_modes, plot_variance};
pub use traces::{plot_body, plot_curve, plot_performance};

use crate::figure::pen::Pen;
use crate::figure::{self, Figure, Placed};
use js_sys::{Float64Array, Reflect};
use plotters::prelude::IntoDrawingArea;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::HtmlCanvasElement;

pub(crate) fn bad_input(message: impl std::fmt::Display) -> JsError {
    JsError::new(&crate::figure::bad_input(message).to_string())
}

fn js(e: crate::Error) -> JsError {
    JsError::new(&e.to_string())
}

/// Where a figure went: drawn on a canvas (and where its plot box landed), or SVG text.
pub(crate) enum Drawn {
    Canvas(Placed),
    Svg(String),
}

/// Draws `figure` on `target` (see the module doc).
pub(crate) fn draw(target: &JsValue, figure: &impl Figure) -> Result<Drawn, JsError> {
    if let Some(canvas) = target.dyn_ref::<HtmlCanvasElement>() {
        let dpr = web_sys::window()
            .map(|w| w.device_pixel_ratio())
            .unwrap_or(1.0)
            .max(1.0);
        let backend = plotters_canvas::CanvasBackend::with_canvas_object(canvas.clone())
            .ok_or_else(|| JsError::new("internal error: canvas has no 2d context"))?;
        let root = backend.into_drawing_area();
        return figure::render(figure, &Pen::new(&root, dpr))
            .map(Drawn::Canvas)
            .map_err(js);
    }
    let size = |key: &str| {
        Reflect::get(target, &key.into())
            .ok()
            .and_then(|v| v.as_f64())
            .filter(|v| v.is_finite() && *v >= 16.0 && *v <= 8192.0)
            .ok_or_else(|| {
                bad_input(format!(
                    "target must be a canvas or {{width, height}} with `{key}` in 16..8192"
                ))
            })
    };
    let (w, h) = (size("width")?, size("height")?);
    figure::svg(figure, w as u32, h as u32)
        .map(Drawn::Svg)
        .map_err(js)
}

/// [`draw`], returning `undefined` on a canvas and the SVG text otherwise.
pub(crate) fn render(target: JsValue, figure: &impl Figure) -> Result<JsValue, JsError> {
    Ok(match draw(&target, figure)? {
        Drawn::Canvas(_) => JsValue::UNDEFINED,
        Drawn::Svg(text) => JsValue::from(text),
    })
}

/// Reads a plain object with serde (small inputs).
pub(crate) fn read<T: serde::de::DeserializeOwned>(
    value: JsValue,
    what: &str,
) -> Result<T, JsError> {
    serde_wasm_bindgen::from_value(value).map_err(|e| bad_input(format!("{what}: {e}")))
}

/// Reads an optional plain object (undefined or null: `None`).
pub(crate) fn read_optional<T: serde::de::DeserializeOwned>(
    value: JsValue,
    what: &str,
) -> Result<Option<T>, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(None);
    }
    read(value, what).map(Some)
}

/// Reads `obj[key]` as a `Float64Array`.
pub(crate) fn get_array(obj: &JsValue, key: &str) -> Result<Vec<f64>, JsError> {
    let v = Reflect::get(obj, &key.into()).map_err(|_| bad_input(format!("missing `{key}`")))?;
    let arr: Float64Array = v
        .dyn_into()
        .map_err(|_| bad_input(format!("`{key}` is not a Float64Array")))?;
    Ok(arr.to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    /// The exports' SVG path, in node and in Chromium alike: a target `{width, height}` gives
    /// the same text as the library's own SVG.
    #[wasm_bindgen_test]
    fn an_svg_target_is_the_library_svg() {
        let modes = crate::figure::modes::Modes {
            modes: vec![vec![0.0, 1.0, 0.0]],
            variance_fraction: vec![1.0],
        };
        let target = js_sys::Object::new();
        Reflect::set(&target, &"width".into(), &400.into()).unwrap();
        Reflect::set(&target, &"height".into(), &300.into()).unwrap();
        let out = render(target.into(), &modes)
            .ok()
            .unwrap()
            .as_string()
            .unwrap();
        assert_eq!(out, crate::figure::svg(&modes, 400, 300).unwrap());
        let texts = crate::figure::testing::texts(&out);
        assert!(texts.iter().any(|t| t.text == "v1 (100.0%)"), "{out}");
    }
}
