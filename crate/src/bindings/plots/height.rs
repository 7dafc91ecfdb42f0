//! A height function (SI "Geometric formulation": dA_c = ∂A_c,w2/∂w1 − ∂A_c,w1/∂w2, or a
//! related field over (w1, w2)) as filled contours with isolines and a colour bar, the
//! serpenoid gait w1 = ρ sin t + x_c, w2 = ρ cos t on top, crosses on the ambiguous nodes (the
//! force balance has another solution there), and optionally the connection row
//! (A_c,w1, A_c,w2) as a quiver. Units: x, y in BL per unit (w1, w2) area, θ in rad per unit area.

use super::field::Field;
use super::{
    abs_max, bad_input, chart, colorbar, diverging, drawn, gait_circle, get_array, read,
    render_measured, with_bar, Axes, PixelBox, Plot, Scale,
};
use crate::error::Result;
use js_sys::Reflect;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;
use std::cell::Cell;
use wasm_bindgen::prelude::*;

#[derive(Deserialize)]
pub(crate) struct GaitSpec {
    pub amplitude: f64,
    #[serde(default)]
    pub offset: f64,
}

pub(crate) struct HeightPlot {
    pub field: Field,
    pub quiver: Option<(Vec<f64>, Vec<f64>)>,
    /// Nodes [w1, w2] where the force balance has another solution than the one the field
    /// follows (`height.ambiguous_nodes`), marked with a cross.
    pub ambiguous: Vec<[f64; 2]>,
    /// `None`: no gait (the page draws its own gait overlay).
    pub gait: Option<GaitSpec>,
    pub title: String,
    pub unit: &'static str,
    /// Where the plot area landed, set by `draw`.
    pub area: Cell<Option<PlotArea>>,
}

/// Where a height plot's area sits on its canvas, so that JS can map pointer positions to
/// shape coordinates: `{left, top, width, height}` in CSS pixels of the canvas, and the
/// shape ranges `w1`, `w2` ([min, max]) that span it.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq)]
pub(crate) struct PlotArea {
    #[serde(flatten)]
    pixels: PixelBox,
    w1: [f64; 2],
    w2: [f64; 2],
}

/// The colour-bar unit of a component.
pub(crate) fn unit(component: &str) -> &'static str {
    if component == "theta" {
        "rad / w²"
    } else {
        "BL / w²"
    }
}

impl Plot for HeightPlot {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, s: Scale) -> Result<()> {
        let vmax = abs_max(&self.field.values);
        let (main, bar) = with_bar(root, s);
        let ext = self.field.extent();
        let axes = Axes {
            title: &self.title,
            x_desc: "w1",
            y_desc: "w2",
            y_area: 44.0,
        };
        let mut c = chart(&main, s, &axes, ext.clone(), ext.clone(), false)?;
        self.field.draw(&mut c, s, vmax)?;
        if let Some((u, v)) = &self.quiver {
            self.field.draw_quiver(&mut c, s, u, v)?;
        }
        // A cross over a third of the cell: visible on any grid, never hiding its neighbours.
        let (d, cross) = (
            self.field.step() / 3.0,
            BLACK.mix(0.8).stroke_width(s.px(1.0)),
        );
        let strokes = self.ambiguous.iter().flat_map(|&[a, b]| {
            [
                [(a - d, b - d), (a + d, b + d)],
                [(a - d, b + d), (a + d, b - d)],
            ]
        });
        c.draw_series(strokes.map(|ends| PathElement::new(ends.to_vec(), cross)))
            .map_err(drawn)?;
        if let Some(g) = &self.gait {
            c.draw_series(LineSeries::new(
                gait_circle(g.amplitude, g.offset),
                BLACK.stroke_width(s.px(2.0)),
            ))
            .map_err(drawn)?;
            let start = (g.offset, g.amplitude - g.offset.abs());
            c.draw_series(std::iter::once(Circle::new(
                start,
                s.px(4.0),
                BLACK.filled(),
            )))
            .map_err(drawn)?;
        }
        let range = [ext.start, ext.end];
        self.area.set(Some(PlotArea {
            pixels: PixelBox::of(&c, s),
            w1: range,
            w2: range,
        }));
        colorbar(&bar, s, -vmax, vmax, self.unit, &|v| diverging(v, vmax))
    }
}

#[derive(Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
struct HeightOptions {
    quiver: bool,
}

/// `height.ambiguous_nodes` (absent: none).
fn ambiguous_of(height: &JsValue) -> std::result::Result<Vec<[f64; 2]>, JsError> {
    let nodes = Reflect::get(height, &"ambiguous_nodes".into()).unwrap_or(JsValue::UNDEFINED);
    if nodes.is_undefined() || nodes.is_null() {
        return Ok(Vec::new());
    }
    read(nodes, "ambiguous_nodes")
}

/// The connection row `height.connection.{c}_w1, {c}_w2` when `options.quiver` is set.
pub(crate) fn quiver_of(
    height: &JsValue,
    component: &str,
    options: JsValue,
) -> std::result::Result<Option<(Vec<f64>, Vec<f64>)>, JsError> {
    let opts: HeightOptions = if options.is_undefined() || options.is_null() {
        HeightOptions::default()
    } else {
        read(options, "options")?
    };
    if !opts.quiver {
        return Ok(None);
    }
    let conn = Reflect::get(height, &"connection".into()).map_err(|_| {
        JsError::new("invalid parameter `plot input`: quiver needs `height.connection`")
    })?;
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
) -> std::result::Result<JsValue, JsError> {
    if !["x", "y", "theta"].contains(&component) {
        return Err(JsError::new(
            &bad_input(format!(
                "component must be x, y or theta, got `{component}`"
            ))
            .to_string(),
        ));
    }
    let field = Field::new(get_array(&height, "w1")?, get_array(&height, component)?)
        .map_err(|e| JsError::new(&e.to_string()))?;
    let quiver = quiver_of(&height, component, options)?;
    let gait: Option<GaitSpec> = read(gait, "gait")?;
    let title = title.unwrap_or_else(|| format!("Height function dA_{component}"));
    let ambiguous = ambiguous_of(&height)?;
    let plot = HeightPlot {
        field,
        quiver,
        ambiguous,
        gait,
        title,
        unit: unit(component),
        area: Cell::new(None),
    };
    render_measured(target, &plot, &plot.area)
}

#[cfg(test)]
mod tests {
    use super::super::{
        svg,
        testing::{count, has_dom},
    };
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    fn plot(values: impl Fn(f64, f64) -> f64, m: usize, quiver: bool) -> HeightPlot {
        let axis: Vec<f64> = (0..m)
            .map(|i| -8.0 + 16.0 * i as f64 / (m - 1) as f64)
            .collect();
        let vals = (0..m * m)
            .map(|k| values(axis[k / m], axis[k % m]))
            .collect();
        let q = quiver.then(|| (vec![1.0; m * m], vec![0.5; m * m]));
        HeightPlot {
            field: Field::new(axis, vals).unwrap(),
            quiver: q,
            ambiguous: Vec::new(),
            gait: Some(GaitSpec {
                amplitude: 6.0,
                offset: 0.0,
            }),
            title: "t".into(),
            unit: "BL / w²",
            area: Cell::new(None),
        }
    }

    #[wasm_bindgen_test]
    fn a_gaussian_bump_gives_nested_filled_contours_and_isolines() {
        if !has_dom() {
            return;
        }
        let p = plot(|a, b| (-(a * a + b * b) / 20.0).exp(), 21, false);
        let out = svg(&p, 500, 400).unwrap();
        let area = p.area.get().expect("draw records the plot area");
        assert!(
            area.pixels.width > 100.0 && area.pixels.left > 0.0 && area.w1 == [-8.4, 8.4],
            "{area:?}"
        );
        // Values in 0..1 of vmax 1 fill the upper 8 of 16 bands: at least 7 nested rings.
        assert!(count(&out, "polygon") >= 7, "{}", count(&out, "polygon"));
        assert!(count(&out, "polyline") >= 7);
    }

    #[wasm_bindgen_test]
    fn nan_nodes_are_masked_grey_and_the_rest_still_draws() {
        if !has_dom() {
            return;
        }
        let out = svg(
            &plot(
                |a, b| if a > 4.0 && b > 4.0 { f64::NAN } else { a * b },
                17,
                false,
            ),
            500,
            400,
        )
        .unwrap();
        assert!(out.contains("#AAAAAA"), "masked cells missing");
        assert!(count(&out, "polygon") > 4);
    }

    #[wasm_bindgen_test]
    fn the_quiver_adds_two_paths_per_arrow() {
        if !has_dom() {
            return;
        }
        let f = |a: f64, b: f64| a - b;
        let without = count(&svg(&plot(f, 15, false), 500, 400).unwrap(), "polyline");
        let with = count(&svg(&plot(f, 15, true), 500, 400).unwrap(), "polyline");
        // 15 nodes per axis at stride 1: 225 arrows of two paths each.
        assert_eq!(with - without, 2 * 225);
    }

    #[wasm_bindgen_test]
    fn masked_nodes_get_no_arrow() {
        if !has_dom() {
            return;
        }
        // Three failed nodes (NaN values) whose connection row is still finite.
        let masked = |quiver: bool| {
            let mut p = plot(|a, b| a - b, 15, quiver);
            for k in [0, 7, 200] {
                p.field.values[k] = f64::NAN;
            }
            count(&svg(&p, 500, 400).unwrap(), "polyline")
        };
        // 15 nodes per axis at stride 1, less the three masked: two paths per arrow.
        assert_eq!(masked(true) - masked(false), 2 * (225 - 3));
    }

    #[wasm_bindgen_test]
    fn ambiguous_nodes_are_crossed() {
        if !has_dom() {
            return;
        }
        let f = |a: f64, b: f64| a - b;
        let lines = |ambiguous: Vec<[f64; 2]>| {
            let mut p = plot(f, 15, false);
            p.ambiguous = ambiguous;
            count(&svg(&p, 500, 400).unwrap(), "polyline")
        };
        // A cross is two strokes.
        assert_eq!(
            lines(vec![[0.0, 0.0], [2.0, -4.0], [-8.0, 8.0]]) - lines(Vec::new()),
            2 * 3
        );
    }

    #[wasm_bindgen_test]
    fn a_hole_is_cut_not_filled() {
        let ring = |r: f64, sense: f64| {
            (0..=8).map(move |k| {
                let t = sense * std::f64::consts::TAU * k as f64 / 8.0;
                geo_types::Coord {
                    x: r * t.cos(),
                    y: r * t.sin(),
                }
            })
        };
        let poly =
            geo_types::Polygon::new(ring(2.0, 1.0).collect(), vec![ring(1.0, -1.0).collect()]);
        let k = super::super::field::keyhole(&poly);
        // The exterior, the hole, back to the hole's start, back to the exterior's start.
        assert_eq!(
            k.len(),
            poly.exterior().0.len() + poly.interiors()[0].0.len() + 2
        );
        assert_eq!(
            k[poly.exterior().0.len()],
            (1.0, 0.0),
            "the cut enters the hole at its start"
        );
        assert_eq!(k[0], *k.last().unwrap());
    }
}
