//! Every figure of the page and of the SVG exports, in plain Rust: each figure is a struct of
//! plain data whose [`Figure::draw`] lays it out and draws it on any plotters
//! `DrawingBackend` (the page's canvases through the bindings, SVG here and in the exports).
//!
//! One of each building block, shared by all figures: the palette ([`palette`]), the axes
//! ([`axes`], tick labels from [`ticks`]), the legend ([`legend`], placed off the data), the
//! colour bar ([`colorbar`]), filled contours and quivers of a field over shape space
//! ([`field`]). Text is laid out with Helvetica's advance widths ([`text`]) and written as
//! anchored text, so nothing asks a DOM to measure it: a figure lays out the same natively,
//! in node and in the browser. Gaits are drawn by sampling the core's [`Gait`] paths.
//!
//! Units: layout in CSS px (the pen scales to backend pixels); data in the units each figure
//! names. Bulk fields are row-major `values[i * m + j]` at (`axis[i]`, `axis[j]`), i = w1 index.

pub mod axes;
pub mod chart;
pub mod colorbar;
pub mod field;
pub mod legend;
pub mod palette;
pub mod pen;
pub mod text;
pub mod ticks;

pub mod body;
pub mod covariance;
pub mod curves;
pub mod density;
pub mod height;
pub mod modes;
pub mod optimum;
pub mod performance;
pub mod shade;
pub mod species;
pub mod variance;

#[cfg(test)]
pub(crate) mod testing;

use crate::error::{Error, Result};
use crate::shape::gait::Gait;
use pen::{drawn, Pen};
use plotters::prelude::{DrawingBackend, IntoDrawingArea, SVGBackend};

/// Where a figure's plot box landed, in CSS px of its area, and the data ranges `x`, `y`
/// ([min, max]) that span it, so that a caller can map values to pixels and back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placed {
    pub left: f64,
    pub top: f64,
    pub width: f64,
    pub height: f64,
    pub x: [f64; 2],
    pub y: [f64; 2],
}

/// A figure that draws itself with a [`Pen`].
pub trait Figure {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed>;
}

/// Draws `figure` with `pen` on a white background.
pub fn render<DB: DrawingBackend>(figure: &impl Figure, pen: &Pen<DB>) -> Result<Placed> {
    pen.area().fill(&palette::WHITE).map_err(drawn)?;
    let placed = figure.draw(pen)?;
    pen.area().present().map_err(drawn)?;
    Ok(placed)
}

/// The SVG text of `figure` at `width` × `height` px, and where its plot box landed.
pub fn svg_placed(figure: &impl Figure, width: u32, height: u32) -> Result<(String, Placed)> {
    if !(16..=8192).contains(&width) || !(16..=8192).contains(&height) {
        return Err(bad_input(format!(
            "figure size must be 16..8192 px, got {width}×{height}"
        )));
    }
    let mut out = String::new();
    let placed = {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        render(figure, &Pen::svg(&root))?
    };
    Ok((out, placed))
}

/// The SVG text of `figure` at `width` × `height` px.
pub fn svg(figure: &impl Figure, width: u32, height: u32) -> Result<String> {
    svg_placed(figure, width, height).map(|(s, _)| s)
}

pub(crate) fn bad_input(message: impl std::fmt::Display) -> Error {
    Error::param("plot input", message.to_string())
}

/// Phases per drawn gait: 200 chords keep a circle within 0.01 % of its radius.
pub const GAIT_SAMPLES: usize = 200;

/// `gait` sampled at [`GAIT_SAMPLES`] phases over one period, closed (first point repeated).
pub fn gait_path(gait: &dyn Gait) -> Vec<(f64, f64)> {
    let n = GAIT_SAMPLES;
    (0..=n)
        .map(|k| {
            let [a, b] = gait.shape(gait.period() * k as f64 / n as f64);
            (a, b)
        })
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

/// The least and greatest finite values, if any.
pub(crate) fn finite_extent(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((a, b)) => Some((a.min(v), b.max(v))),
        })
}

/// Reads a number that JSON may carry as null (a withheld value, NaN in Rust).
pub(crate) fn nullable<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> std::result::Result<f64, D::Error> {
    Ok(<Option<f64> as serde::Deserialize>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// The runs of consecutive finite points: a curve is broken, not bridged, where a value is
/// withheld (a gait on masked nodes).
pub(crate) fn finite_runs(points: impl IntoIterator<Item = (f64, f64)>) -> Vec<Vec<(f64, f64)>> {
    let (mut runs, mut run) = (Vec::new(), Vec::new());
    for (x, y) in points {
        if x.is_finite() && y.is_finite() {
            run.push((x, y));
        } else if !run.is_empty() {
            runs.push(std::mem::take(&mut run));
        }
    }
    runs.push(run);
    runs.retain(|r| !r.is_empty());
    runs
}
