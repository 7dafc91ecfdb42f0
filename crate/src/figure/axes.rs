//! The one set of axes of every figure: the plot box laid out inside an outer box (title
//! above, tick labels and axis names below and left, sized by [`super::text`]), linear maps
//! from data to CSS px, optional equal aspect (one data unit the same number of pixels on both
//! axes: a circle in shape space is drawn as a circle), and tick values at the finest 1-2-5
//! step whose labels do not collide ([`super::ticks`]).

use super::pen::{Anchor, Pen, Rect};
use super::text::{widest, width, LINE};
use super::ticks::{at, steps, tick};
use super::{palette, Placed};
use crate::error::Result;
use plotters::prelude::{Color, DrawingBackend};
use std::ops::Range;

/// Font sizes (CSS px): title, axis names, tick labels.
pub const TITLE: f64 = 14.0;
pub const LABEL: f64 = 12.0;
pub const TICK: f64 = 11.0;
/// Space around the figure, tick length, and the least gap between two tick labels (CSS px).
pub const PAD: f64 = 8.0;
const TICK_LEN: f64 = 4.0;
const GAP: f64 = 8.0;

/// What a chart shows on its axes.
pub struct Axes<'t> {
    pub title: &'t str,
    pub x_label: &'t str,
    pub y_label: &'t str,
    pub x: Range<f64>,
    pub y: Range<f64>,
    /// One data unit the same length on both axes.
    pub equal: bool,
    /// Light grid lines at the ticks.
    pub grid: bool,
}

/// A laid-out chart: its box in CSS px, the data ranges that span it, and its ticks.
#[derive(Clone, Debug)]
pub struct Plane {
    pub rect: Rect,
    pub x: Range<f64>,
    pub y: Range<f64>,
    pub x_ticks: Vec<f64>,
    pub y_ticks: Vec<f64>,
}

impl Plane {
    /// The pixel of data point (x, y).
    pub fn at(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let r = &self.rect;
        (
            r.left + (x - self.x.start) / (self.x.end - self.x.start) * r.width(),
            r.bottom - (y - self.y.start) / (self.y.end - self.y.start) * r.height(),
        )
    }

    /// Pixels per data unit along x and y.
    pub fn scale(&self) -> (f64, f64) {
        (
            self.rect.width() / (self.x.end - self.x.start),
            self.rect.height() / (self.y.end - self.y.start),
        )
    }

    pub fn placed(&self) -> Placed {
        Placed {
            left: self.rect.left,
            top: self.rect.top,
            width: self.rect.width(),
            height: self.rect.height(),
            x: [self.x.start, self.x.end],
            y: [self.y.start, self.y.end],
        }
    }
}

/// Tick values on `r` along `length` px whose labels, `extent(label)` px long along the axis,
/// keep [`GAP`] apart.
fn fitted(r: &Range<f64>, length: f64, extent: impl Fn(&str) -> f64) -> Vec<f64> {
    let span = r.end - r.start;
    for step in steps(r.start, r.end) {
        let ticks = at(r.start, r.end, step);
        let room = step / span * length;
        let sizes: Vec<f64> = ticks
            .iter()
            .map(|&v| extent(&tick(v, r.start, r.end)))
            .collect();
        if sizes.windows(2).all(|w| room >= (w[0] + w[1]) / 2.0 + GAP) {
            return ticks;
        }
    }
    Vec::new()
}

fn x_ticks(r: &Range<f64>, length: f64) -> Vec<f64> {
    fitted(r, length, |t| width(t, TICK))
}

fn y_ticks(r: &Range<f64>, length: f64) -> Vec<f64> {
    fitted(r, length, |_| TICK * LINE)
}

/// The widest tick label of `ticks` on `r`.
fn widest_tick(ticks: &[f64], r: &Range<f64>) -> f64 {
    let labels: Vec<String> = ticks.iter().map(|&v| tick(v, r.start, r.end)).collect();
    widest(labels.iter().map(String::as_str), TICK)
}

/// Lays `axes` out inside `outer` (CSS px).
pub fn layout(axes: &Axes, outer: Rect) -> Plane {
    let top = outer.top
        + PAD
        + if axes.title.is_empty() {
            0.0
        } else {
            TITLE * LINE + 4.0
        };
    let bottom = outer.bottom - PAD - TICK_LEN - 2.0 - TICK * LINE - 2.0 - LABEL * LINE;
    let y0 = y_ticks(&axes.y, bottom - top);
    let left = outer.left + PAD + LABEL * LINE + 4.0 + widest_tick(&y0, &axes.y) + 3.0 + TICK_LEN;
    // Room for half of the last x tick label past the box.
    let right = outer.right - PAD - 0.5 * width("-0.000", TICK);
    let mut rect = Rect {
        left,
        top,
        right: right.max(left + 10.0),
        bottom: bottom.max(top + 10.0),
    };
    if axes.equal {
        let (xs, ys) = (axes.x.end - axes.x.start, axes.y.end - axes.y.start);
        let ppu = (rect.width() / xs).min(rect.height() / ys);
        let (w, h) = (xs * ppu, ys * ppu);
        let left = rect.left + (rect.width() - w) / 2.0;
        rect = Rect {
            left,
            top: rect.top,
            right: left + w,
            bottom: rect.top + h,
        };
    }
    Plane {
        x_ticks: x_ticks(&axes.x, rect.width()),
        y_ticks: y_ticks(&axes.y, rect.height()),
        rect,
        x: axes.x.clone(),
        y: axes.y.clone(),
    }
}

/// Draws the box, ticks, tick labels, grid, axis names and title of a laid-out chart.
pub fn draw<DB: DrawingBackend>(pen: &Pen<DB>, axes: &Axes, p: &Plane, outer: Rect) -> Result<()> {
    let r = p.rect;
    let ink = palette::BLACK;
    let grid = pen.stroke(palette::BLACK.mix(0.12), 1.0);
    for &v in &p.x_ticks {
        let (x, _) = p.at((v, p.y.start));
        if axes.grid {
            pen.path([(x, r.top), (x, r.bottom)], grid)?;
        }
        pen.path(
            [(x, r.bottom), (x, r.bottom + TICK_LEN)],
            pen.stroke(ink, 1.0),
        )?;
        let label = tick(v, p.x.start, p.x.end);
        pen.text(
            &label,
            (x, r.bottom + TICK_LEN + 2.0),
            TICK,
            Anchor::Top,
            ink,
            false,
        )?;
    }
    for &v in &p.y_ticks {
        let (_, y) = p.at((p.x.start, v));
        if axes.grid {
            pen.path([(r.left, y), (r.right, y)], grid)?;
        }
        pen.path([(r.left - TICK_LEN, y), (r.left, y)], pen.stroke(ink, 1.0))?;
        let label = tick(v, p.y.start, p.y.end);
        pen.text(
            &label,
            (r.left - TICK_LEN - 3.0, y),
            TICK,
            Anchor::Right,
            ink,
            false,
        )?;
    }
    pen.rect(r, pen.stroke(ink, 1.0))?;
    let mid = (r.left + r.right) / 2.0;
    if !axes.title.is_empty() {
        pen.text(
            axes.title,
            (mid, outer.top + PAD),
            TITLE,
            Anchor::Top,
            ink,
            false,
        )?;
    }
    let below = r.bottom + TICK_LEN + 2.0 + TICK * LINE + 2.0;
    pen.text(axes.x_label, (mid, below), LABEL, Anchor::Top, ink, false)?;
    let side = (outer.left + PAD, (r.top + r.bottom) / 2.0);
    pen.text(axes.y_label, side, LABEL, Anchor::Top, ink, true)
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    fn outer(w: f64, h: f64) -> Rect {
        Rect {
            left: 0.0,
            top: 0.0,
            right: w,
            bottom: h,
        }
    }

    fn axes(x: Range<f64>, y: Range<f64>, equal: bool) -> Axes<'static> {
        Axes {
            title: "t",
            x_label: "w1",
            y_label: "w2",
            x,
            y,
            equal,
            grid: false,
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn equal_aspect_gives_both_axes_the_same_pixels_per_unit() {
        for (w, h) in [(600.0, 300.0), (300.0, 600.0), (500.0, 500.0)] {
            let p = layout(&axes(-8.0..8.0, -4.0..4.0, true), outer(w, h));
            let (sx, sy) = p.scale();
            assert!((sx / sy - 1.0).abs() < 1e-12, "{w}×{h}: {sx} vs {sy}");
        }
        let free = layout(&axes(-8.0..8.0, -8.0..8.0, false), outer(600.0, 300.0));
        let (sx, sy) = free.scale();
        assert!(sx > 1.5 * sy, "without equal aspect the box fills the area");
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn no_two_tick_labels_collide_on_a_narrow_axis() {
        // 120 px for 0..12345.6: the labels are five digits wide, so few fit.
        let p = layout(&axes(0.0..12345.6, 0.0..1.0, false), outer(200.0, 200.0));
        assert!(p.x_ticks.len() >= 2, "{:?}", p.x_ticks);
        let px: Vec<f64> = p.x_ticks.iter().map(|&v| p.at((v, 0.0)).0).collect();
        for (k, pair) in px.windows(2).enumerate() {
            let a = width(&tick(p.x_ticks[k], 0.0, 12345.6), TICK);
            let b = width(&tick(p.x_ticks[k + 1], 0.0, 12345.6), TICK);
            assert!(pair[1] - pair[0] >= (a + b) / 2.0, "{pair:?}");
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_data_point_maps_into_the_box_linearly() {
        let p = layout(&axes(0.0..10.0, -1.0..1.0, false), outer(400.0, 300.0));
        let close = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() + (a.1 - b.1).abs() < 1e-9;
        assert!(close(p.at((0.0, -1.0)), (p.rect.left, p.rect.bottom)));
        assert!(close(p.at((10.0, 1.0)), (p.rect.right, p.rect.top)));
        let (x, y) = p.at((5.0, 0.0));
        assert!((x - (p.rect.left + p.rect.right) / 2.0).abs() < 1e-9);
        assert!((y - (p.rect.top + p.rect.bottom) / 2.0).abs() < 1e-9);
    }
}
