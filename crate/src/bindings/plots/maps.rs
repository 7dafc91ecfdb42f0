//! `plot_height` and `plot_optimum`: the height function and the optimiser's result over
//! shape space ([`crate::figure::height`], [`crate::figure::optimum`]).

use super::{bad_input, draw, get_array, read, read_optional, render, Drawn};
use crate::figure::field::Field;
use crate::figure::height::{unit, GaitSpec, HeightFigure};
use crate::figure::optimum::{Optimization, OptimumFigure};
use js_sys::Reflect;
use serde::Deserialize;
use wasm_bindgen::prelude::*;

/// Where a height plot's area sits on its canvas, so that JS can map pointer positions to
/// shape coordinates: `{left, top, width, height}` in CSS pixels of the canvas, and the
/// shape ranges `w1`, `w2` ([min, max]) that span it.
#[derive(serde::Serialize)]
struct PlotArea {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    w1: [f64; 2],
    w2: [f64; 2],
}

#[derive(Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
struct HeightOptions {
    quiver: bool,
}

/// `height.{w1, component}` as a field.
fn field_of(height: &JsValue, component: &str) -> Result<Field, JsError> {
    if !["x", "y", "theta"].contains(&component) {
        return Err(bad_input(format!(
            "component must be x, y or theta, got `{component}`"
        )));
    }
    Field::new(get_array(height, "w1")?, get_array(height, component)?)
        .map_err(|e| JsError::new(&e.to_string()))
}

/// `height.ambiguous_nodes` (absent: none).
fn ambiguous_of(height: &JsValue) -> Result<Vec<[f64; 2]>, JsError> {
    let nodes = Reflect::get(height, &"ambiguous_nodes".into()).unwrap_or(JsValue::UNDEFINED);
    Ok(read_optional(nodes, "ambiguous_nodes")?.unwrap_or_default())
}

/// The connection's two rows along w1 and w2, one value per grid node.
type QuiverRows = (Vec<f64>, Vec<f64>);

/// The connection row `height.connection.{c}_w1, {c}_w2` when `options.quiver` is set.
fn quiver_of(
    height: &JsValue,
    component: &str,
    options: JsValue,
) -> Result<Option<QuiverRows>, JsError> {
    let opts: HeightOptions = read_optional(options, "options")?.unwrap_or_default();
    if !opts.quiver {
        return Ok(None);
    }
    let conn = Reflect::get(height, &"connection".into())
        .map_err(|_| bad_input("quiver needs `height.connection`"))?;
    Ok(Some((
        get_array(&conn, &format!("{component}_w1"))?,
        get_array(&conn, &format!("{component}_w2"))?,
    )))
}

/// `plot_height(target, height, component, gait, title, options)`: one component (`x`, `y`
/// or `theta`) of `height = {w1, x, y, theta, connection?}` as filled contours over (w1, w2)
/// with the gait `{amplitude, offset}` (`null`: no gait); `title` (optional) replaces "Height
/// function dA_c"; `options = {quiver: true}` overlays `height.connection.{c}_w1, {c}_w2` as
/// arrows. Nodes of `height.ambiguous_nodes` (if any) are marked with crosses. On a canvas it
/// returns the `PlotArea` (SVG target: the SVG text).
#[wasm_bindgen]
pub fn plot_height(
    target: JsValue,
    height: JsValue,
    component: &str,
    gait: JsValue,
    title: Option<String>,
    options: JsValue,
) -> Result<JsValue, JsError> {
    let figure = HeightFigure {
        field: field_of(&height, component)?,
        quiver: quiver_of(&height, component, options)?,
        ambiguous: ambiguous_of(&height)?,
        gait: read_optional(gait, "gait")?,
        title: title.unwrap_or_else(|| format!("Height function dA_{component}")),
        unit: unit(component),
    };
    match draw(&target, &figure)? {
        Drawn::Canvas(p) => crate::bindings::to_js(&PlotArea {
            left: p.left,
            top: p.top,
            width: p.width,
            height: p.height,
            w1: p.x,
            w2: p.y,
        }),
        Drawn::Svg(text) => Ok(JsValue::from(text)),
    }
}

/// `plot_optimum(target, height, optimization, gait, options)`: an `optimize` result over the
/// height component it maximised (`height.{w1, x|y|theta}`), with the animal's `gait =
/// {amplitude, offset}`; `options = {quiver: true}` adds that connection row as arrows.
#[wasm_bindgen]
pub fn plot_optimum(
    target: JsValue,
    height: JsValue,
    optimization: JsValue,
    gait: JsValue,
    options: JsValue,
) -> Result<JsValue, JsError> {
    let result: Optimization = read(optimization, "optimize result")?;
    let figure = OptimumFigure {
        field: field_of(&height, &result.objective).map_err(|_| {
            bad_input(format!(
                "objective must be x, y or theta, got `{}`",
                result.objective
            ))
        })?,
        quiver: quiver_of(&height, &result.objective, options)?,
        gait: read::<GaitSpec>(gait, "gait")?,
        result,
    };
    render(target, &figure)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure::pen::Pen;
    use crate::shape::gait::{Circle, Gait};
    use plotters::prelude::IntoDrawingArea;
    use wasm_bindgen::JsCast;
    use wasm_bindgen_test::wasm_bindgen_test;

    fn figure() -> HeightFigure {
        let m = 21;
        let axis: Vec<f64> = (0..m)
            .map(|i| -8.0 + 16.0 * i as f64 / (m - 1) as f64)
            .collect();
        HeightFigure {
            // A flat field above every contour level: one colour, no isoline; only the gait (and
            // its phase-0 dot of 4 px radius) is black.
            field: Field::new(axis, vec![1.0; m * m]).unwrap(),
            quiver: None,
            ambiguous: Vec::new(),
            gait: Some(GaitSpec {
                amplitude: 6.0,
                offset: 1.0,
            }),
            title: "t".into(),
            unit: "BL / w²",
        }
    }

    /// The gait as drawn lies on the core's circle: in Chromium read from the canvas pixels
    /// (every dark pixel inside the plot box within 2 px of the circle), in node from the SVG
    /// the same export writes (every path vertex within a pixel).
    #[wasm_bindgen_test]
    fn the_drawn_gait_lies_on_the_core_circle() {
        let core = Circle::new(6.0, 1.0).unwrap();
        let f = figure();
        let near = |p: crate::figure::Placed, (x, y): (f64, f64)| {
            let s = p.width / (p.x[1] - p.x[0]);
            let (a, b) = (p.x[0] + (x - p.left) / s, p.y[1] - (y - p.top) / s);
            ((a - core.offset()).hypot(b) - core.radius()).abs() * s
        };
        let document = web_sys::window().and_then(|w| w.document());
        match document {
            Some(doc) => {
                let canvas: web_sys::HtmlCanvasElement =
                    doc.create_element("canvas").unwrap().dyn_into().unwrap();
                canvas.set_width(500);
                canvas.set_height(400);
                let root = plotters_canvas::CanvasBackend::with_canvas_object(canvas.clone())
                    .unwrap()
                    .into_drawing_area();
                let p = crate::figure::render(&f, &Pen::new(&root, 1.0)).unwrap();
                let ctx: web_sys::CanvasRenderingContext2d = canvas
                    .get_context("2d")
                    .unwrap()
                    .unwrap()
                    .dyn_into()
                    .unwrap();
                let data = ctx.get_image_data(0.0, 0.0, 500.0, 400.0).unwrap().data();
                let mut dark = 0;
                // One grid cell in from the frame: the filled contours of this flat field are
                // chamfered at the grid's corner cells, where their anti-aliased edges darken
                // a few pixels (the circle is more than a cell from every edge).
                let cell = (p.width / f.field.axis.len() as f64).ceil() as usize;
                for y in (p.top as usize + cell)..(p.top + p.height) as usize - cell {
                    for x in (p.left as usize + cell)..(p.left + p.width) as usize - cell {
                        let i = 4 * (y * 500 + x);
                        if data[i] < 60 && data[i + 1] < 60 && data[i + 2] < 60 {
                            dark += 1;
                            assert!(
                                near(p, (x as f64 + 0.5, y as f64 + 0.5)) < 4.5,
                                "({x}, {y})"
                            );
                        }
                    }
                }
                // The circle's circumference 2π·5 units at ≥ 10 px per unit, 2 px wide.
                assert!(
                    dark as f64 > 2.0 * std::f64::consts::TAU * 5.0 * 10.0,
                    "{dark}"
                );
            }
            None => {
                let (out, p) = crate::figure::svg_placed(&f, 500, 400).unwrap();
                let gait = out
                    .split("<polyline")
                    .find(|e| e.contains(r#"stroke-width="2""#) && e.matches(',').count() == 201)
                    .expect("the gait path");
                let pts = gait
                    .split("points=\"")
                    .nth(1)
                    .unwrap()
                    .split('"')
                    .next()
                    .unwrap();
                for xy in pts.split_whitespace() {
                    let (x, y) = xy.split_once(',').unwrap();
                    assert!(
                        near(p, (x.parse().unwrap(), y.parse().unwrap())) < 1.0,
                        "{xy}"
                    );
                }
                let [a, b] = core.shape(0.0);
                assert_eq!([a, b], [1.0, 5.0]);
            }
        }
    }
}
