//! Plots drawn by Rust with plotters, on the page's canvases (plotters-canvas, main thread
//! only) or into an SVG string (plotters' SVG backend), one file per plot.
//!
//! Every plot export takes a `target` first: an `HTMLCanvasElement` (drawn at the canvas's
//! current pixel size; the page sizes canvases for the device pixel ratio first, and fonts and
//! strokes scale with `devicePixelRatio`; returns `undefined`) or `{width, height}` in CSS px
//! (returns the SVG text of the same plot at scale 1). Inputs are the plain objects the compute
//! exports return; bulk grids are `Float64Array`s, row-major with i = w1 index (see
//! [`super`]). Plot structs are plain Rust, so the SVG output is testable natively.

mod body;
mod covariance;
mod curves;
mod density;
mod field;
mod height;
mod modes;
mod optimum;
mod performance;
mod ticks;
mod variance;

pub use body::plot_body;
pub use covariance::plot_covariance;
pub use curves::plot_curve;
pub use density::plot_density;
pub use height::plot_height;
pub use modes::plot_modes;
pub use optimum::plot_optimum;
pub use performance::plot_performance;
pub use variance::plot_variance;

use crate::error::{Error, Result};
use js_sys::{Float64Array, Reflect};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::HtmlCanvasElement;

/// Line colours of the series (matplotlib's tab10 start, as in the paper's figures).
pub(crate) const PALETTE: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

/// Colour of masked cells (failed solves, NaN values).
pub(crate) const MASKED: RGBColor = RGBColor(170, 170, 170);

/// A plot that draws itself on any plotters backend.
pub(crate) trait Plot {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, s: Scale) -> Result<()>;
}

/// Backend pixels per CSS pixel: `devicePixelRatio` on a canvas, 1 for SVG.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Scale(pub f64);

impl Scale {
    pub fn px(self, size: f64) -> u32 {
        (size * self.0).round().max(1.0) as u32
    }
    pub fn font(self, size: f64) -> TextStyle<'static> {
        TextStyle::from(("sans-serif", size * self.0).into_font())
    }
}

pub(crate) fn drawn<E: std::fmt::Debug>(e: E) -> Error {
    Error::Internal(format!("drawing failed: {e:?}"))
}

pub(crate) fn bad_input(message: impl std::fmt::Display) -> Error {
    Error::param("plot input", message.to_string())
}

fn to_js_error(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

/// Draws `plot` on `target` (see the module doc).
pub(crate) fn render(target: JsValue, plot: &impl Plot) -> std::result::Result<JsValue, JsError> {
    if let Some(canvas) = target.dyn_ref::<HtmlCanvasElement>() {
        let dpr = web_sys::window()
            .map(|w| w.device_pixel_ratio())
            .unwrap_or(1.0)
            .max(1.0);
        let backend = plotters_canvas::CanvasBackend::with_canvas_object(canvas.clone())
            .ok_or_else(|| JsError::new("internal error: canvas has no 2d context"))?;
        let root = backend.into_drawing_area();
        root.fill(&WHITE).map_err(drawn).map_err(to_js_error)?;
        plot.draw(&root, Scale(dpr)).map_err(to_js_error)?;
        root.present().map_err(drawn).map_err(to_js_error)?;
        return Ok(JsValue::UNDEFINED);
    }
    let size = |key: &str| {
        Reflect::get(&target, &key.into())
            .ok()
            .and_then(|v| v.as_f64())
            .filter(|v| v.is_finite() && *v >= 16.0 && *v <= 8192.0)
            .ok_or_else(|| {
                to_js_error(bad_input(format!(
                    "target must be a canvas or {{width, height}} with `{key}` in 16..8192"
                )))
            })
    };
    let (w, h) = (size("width")?, size("height")?);
    Ok(JsValue::from(
        svg(plot, w as u32, h as u32).map_err(to_js_error)?,
    ))
}

/// [`render`], and on a canvas the plot area that `draw` recorded in `area` instead of
/// `undefined`, so that JS can map values to pixels.
pub(crate) fn render_measured<A: serde::Serialize + Copy>(
    target: JsValue,
    plot: &impl Plot,
    area: &std::cell::Cell<Option<A>>,
) -> std::result::Result<JsValue, JsError> {
    let out = render(target, plot)?;
    match area.get() {
        Some(a) if out.is_undefined() => crate::bindings::to_js(&a),
        _ => Ok(out),
    }
}

/// Where a chart's plotting area sits on its canvas, in CSS pixels.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq)]
pub(crate) struct PixelBox {
    pub left: f64,
    pub top: f64,
    pub width: f64,
    pub height: f64,
}

impl PixelBox {
    pub fn of<DB: DrawingBackend>(chart: &Chart<DB>, s: Scale) -> PixelBox {
        let (xs, ys) = chart.plotting_area().get_pixel_range();
        let css = |v: i32| v as f64 / s.0;
        PixelBox {
            left: css(xs.start),
            top: css(ys.start),
            width: css(xs.end - xs.start),
            height: css(ys.end - ys.start),
        }
    }
}

/// The SVG text of `plot` at `width` × `height` px.
pub(crate) fn svg(plot: &impl Plot, width: u32, height: u32) -> Result<String> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(drawn)?;
        plot.draw(&root, Scale(1.0))?;
        root.present().map_err(drawn)?;
    }
    Ok(out)
}

/// Reads a plain object with serde (small inputs).
pub(crate) fn read<T: serde::de::DeserializeOwned>(
    value: JsValue,
    what: &str,
) -> std::result::Result<T, JsError> {
    serde_wasm_bindgen::from_value(value)
        .map_err(|e| to_js_error(bad_input(format!("{what}: {e}"))))
}

/// Reads `obj[key]` as a `Float64Array`.
pub(crate) fn get_array(obj: &JsValue, key: &str) -> std::result::Result<Vec<f64>, JsError> {
    let v = Reflect::get(obj, &key.into())
        .map_err(|_| to_js_error(bad_input(format!("missing `{key}`"))))?;
    let arr: Float64Array = v
        .dyn_into()
        .map_err(|_| to_js_error(bad_input(format!("`{key}` is not a Float64Array"))))?;
    Ok(arr.to_vec())
}

pub(crate) type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Title, axis names and the width of the y label area (CSS px) of a chart.
pub(crate) struct Axes<'t> {
    pub title: &'t str,
    pub x_desc: &'t str,
    pub y_desc: &'t str,
    pub y_area: f64,
}

/// A captioned chart with a labelled mesh over `x` × `y` (`mesh`: draw grid lines).
pub(crate) fn chart<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    s: Scale,
    axes: &Axes,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    mesh: bool,
) -> Result<Chart<'a, DB>> {
    let ((x0, x1), (y0, y1)) = ((x.start, x.end), (y.start, y.end));
    let mut chart = ChartBuilder::on(root)
        .margin(s.px(10.0))
        .caption(axes.title, s.font(15.0))
        .x_label_area_size(s.px(36.0))
        .y_label_area_size(s.px(axes.y_area))
        .build_cartesian_2d(x, y)
        .map_err(drawn)?;
    let mut m = chart.configure_mesh();
    if !mesh {
        m.disable_mesh();
    }
    m.x_desc(axes.x_desc)
        .y_desc(axes.y_desc)
        .label_style(s.font(11.0))
        .x_label_formatter(&|v| ticks::tick(*v, x0, x1))
        .y_label_formatter(&|v| ticks::tick(*v, y0, y1))
        .draw()
        .map_err(drawn)?;
    Ok(chart)
}

/// Draws the legend of the labelled series.
pub(crate) fn legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    s: Scale,
    at: SeriesLabelPosition,
) -> Result<()> {
    chart
        .configure_series_labels()
        .position(at)
        .label_font(s.font(11.0))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(drawn)
}

/// A vertical colour bar for values `lo..hi`, labelled `label` (units).
pub(crate) fn colorbar<DB: DrawingBackend>(
    bar: &DrawingArea<DB, Shift>,
    s: Scale,
    lo: f64,
    hi: f64,
    label: &str,
    color: &dyn Fn(f64) -> RGBColor,
) -> Result<()> {
    let hi = if hi > lo {
        hi
    } else {
        lo + 1e-300_f64.max(lo.abs() * 1e-12)
    };
    let mut chart = ChartBuilder::on(bar)
        .margin_top(s.px(40.0))
        .margin_bottom(s.px(46.0))
        .margin_right(s.px(8.0))
        .y_label_area_size(s.px(46.0))
        .build_cartesian_2d(0f64..1f64, lo..hi)
        .map_err(drawn)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(5)
        .y_label_formatter(&|v| ticks::tick(*v, lo, hi))
        .label_style(s.font(9.0))
        .draw()
        .map_err(drawn)?;
    let steps = 64;
    let dv = (hi - lo) / steps as f64;
    chart
        .draw_series((0..steps).map(|k| {
            let v0 = lo + dv * k as f64;
            Rectangle::new([(0.0, v0), (1.0, v0 + dv)], color(v0 + 0.5 * dv).filled())
        }))
        .map_err(drawn)?;
    let (w, _) = bar.dim_in_pixel();
    let style = s.font(10.0).pos(Pos::new(HPos::Center, VPos::Top));
    bar.draw(&Text::new(
        label.to_string(),
        (w as i32 / 2, s.px(20.0) as i32),
        style,
    ))
    .map_err(drawn)?;
    Ok(())
}

/// Diverging red–blue colour for `v` in −vmax..vmax (red positive, as in the paper).
pub(crate) fn diverging(v: f64, vmax: f64) -> RGBColor {
    let c = colorous::RED_BLUE.eval_continuous((0.5 - 0.5 * v / vmax).clamp(0.0, 1.0));
    RGBColor(c.r, c.g, c.b)
}

/// Sequential colour for `t` in 0..1 (viridis: densities, time).
pub(crate) fn sequential(t: f64) -> RGBColor {
    let c = colorous::VIRIDIS.eval_continuous(t.clamp(0.0, 1.0));
    RGBColor(c.r, c.g, c.b)
}

/// Reads a number that JSON may carry as null (a withheld value, NaN in Rust).
pub(crate) fn nullable<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> std::result::Result<f64, D::Error> {
    Ok(<Option<f64> as serde::Deserialize>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// The runs of consecutive finite points, as paths: a curve is broken, not bridged, where a
/// value is withheld (a gait on masked nodes).
pub(crate) fn finite_runs(
    points: impl Iterator<Item = (f64, f64)>,
    style: ShapeStyle,
) -> Vec<PathElement<(f64, f64)>> {
    let (mut runs, mut run) = (Vec::new(), Vec::new());
    for (x, y) in points {
        if x.is_finite() && y.is_finite() {
            run.push((x, y));
        } else if !run.is_empty() {
            runs.push(std::mem::take(&mut run));
        }
    }
    runs.push(run);
    runs.into_iter()
        .filter(|r| !r.is_empty())
        .map(|r| PathElement::new(r, style))
        .collect()
}

/// Largest |v| over the finite values (1e-300 if none).
pub(crate) fn abs_max(values: &[f64]) -> f64 {
    values
        .iter()
        .filter(|v| v.is_finite())
        .fold(0.0f64, |a, v| a.max(v.abs()))
        .max(1e-300)
}

/// Splits `root` into the plot and a colour-bar strip of 72 CSS px on the right.
pub(crate) fn with_bar<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: Scale,
) -> (DrawingArea<DB, Shift>, DrawingArea<DB, Shift>) {
    root.split_horizontally(root.dim_in_pixel().0 as i32 - s.px(72.0) as i32)
}

/// The serpenoid circle w1 = ρ sin t + x_c, w2 = ρ cos t with ρ = amplitude − |x_c| (200 points).
pub(crate) fn gait_circle(amplitude: f64, offset: f64) -> Vec<(f64, f64)> {
    let rho = amplitude - offset.abs();
    (0..=200)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / 200.0;
            (rho * t.sin() + offset, rho * t.cos())
        })
        .collect()
}

#[cfg(test)]
pub(crate) mod testing {
    /// Whether a DOM exists: plotters measures text through it, so the plot tests run in
    /// headless Chromium (the wasm-browser and wasm-pack steps) and return early in node.
    pub fn has_dom() -> bool {
        web_sys::window().and_then(|w| w.document()).is_some()
    }

    /// Counts SVG elements of `tag` (e.g. `polygon`, `polyline`, `rect`) in `svg`.
    pub fn count(svg: &str, tag: &str) -> usize {
        svg.matches(&format!("<{tag}")).count()
    }
}
