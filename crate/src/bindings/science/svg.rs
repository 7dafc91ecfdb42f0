//! SVG figures for `reproduce` and the species view, drawn with plotters' SVG backend into a
//! `String` (no canvas: the same code runs in node and in a worker).
//!
//! Two figure kinds, each deserialised from a plain object:
//! - [`LineFigure`]: lines (solid or dashed), shaded bands between `lo` and `hi`, and animal
//!   crosses (mean ± sd in x and y) over shared axes;
//! - [`MapFigure`]: a diverging heatmap of an m × m row-major field over the square
//!   [lo, hi]² (i = w1 index, j = w2 index), with serpenoid gaits (amplitude, offset) on top.
//!
//! Sizes are in SVG px; colours are a fixed palette indexed by `color`.
//!
//! Text: on wasm32 plotters measures text through the DOM (`document.body`), which exists
//! neither in node nor in a worker, so nothing here asks plotters to lay text out (no caption,
//! mesh labels or series legend). Titles, ticks and legends are placed by [`Frame`] and written
//! by the SVG backend's `draw_text`, which only emits `<text>` with an anchor.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Deserialize;

const PALETTE: [RGBColor; 5] = [
    RGBColor(0, 0, 0),
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

/// Series colour `k` of the figures (black, red, blue, green, purple, cyclic).
pub(crate) fn color(k: usize) -> RGBColor {
    PALETTE[k % PALETTE.len()]
}

/// One polyline.
#[derive(Debug, Deserialize)]
pub struct Line {
    pub label: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    #[serde(default)]
    pub dashed: bool,
    #[serde(default)]
    pub color: usize,
}

/// A shaded band between two curves over the same abscissae.
#[derive(Debug, Deserialize)]
pub struct Shade {
    pub label: String,
    pub x: Vec<f64>,
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
    #[serde(default)]
    pub color: usize,
}

impl Shade {
    /// Refuses a band whose `x`, `lo` and `hi` differ in length.
    pub fn check(&self) -> DrawResult<()> {
        if self.x.len() != self.lo.len() || self.x.len() != self.hi.len() {
            return Err(format!(
                "band `{}`: x, lo and hi differ in length",
                self.label
            ));
        }
        Ok(())
    }

    /// The band's closed outlines, one per run of two or more consecutive abscissae where
    /// `lo` and `hi` are finite (a withheld value breaks the band, it is not bridged): `hi`
    /// from the run's first abscissa to its last, then `lo` back.
    pub fn outlines(&self) -> Vec<Vec<(f64, f64)>> {
        let shown =
            |k: usize| self.x[k].is_finite() && self.lo[k].is_finite() && self.hi[k].is_finite();
        let mut runs: Vec<std::ops::Range<usize>> = Vec::new();
        for k in (0..self.x.len()).filter(|&k| shown(k)) {
            match runs.last_mut() {
                Some(r) if r.end == k => r.end = k + 1,
                _ => runs.push(k..k + 1),
            }
        }
        runs.into_iter()
            .filter(|r| r.len() >= 2)
            .map(|r| {
                let upper = r.clone().map(|k| (self.x[k], self.hi[k]));
                upper
                    .chain(r.rev().map(|k| (self.x[k], self.lo[k])))
                    .collect()
            })
            .collect()
    }
}

/// A data point with error bars (the animal's mean ± sd).
#[derive(Debug, Deserialize)]
pub struct Cross {
    pub label: String,
    pub x: f64,
    pub y: f64,
    #[serde(default)]
    pub x_err: f64,
    #[serde(default)]
    pub y_err: f64,
    #[serde(default = "cross_color")]
    pub color: usize,
}

fn cross_color() -> usize {
    2
}

/// A line chart.
#[derive(Debug, Deserialize)]
pub struct LineFigure {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    #[serde(default)]
    pub lines: Vec<Line>,
    #[serde(default)]
    pub shades: Vec<Shade>,
    #[serde(default)]
    pub crosses: Vec<Cross>,
    #[serde(default = "width")]
    pub width: u32,
    #[serde(default = "height")]
    pub height: u32,
}

/// A serpenoid circle drawn on a map.
#[derive(Debug, Deserialize)]
pub struct GaitCircle {
    pub amplitude: f64,
    #[serde(default)]
    pub offset: f64,
}

/// A heatmap over shape space.
#[derive(Debug, Deserialize)]
pub struct MapFigure {
    pub title: String,
    pub m: usize,
    pub lo: f64,
    pub hi: f64,
    pub values: Vec<f64>,
    #[serde(default)]
    pub gaits: Vec<GaitCircle>,
    /// Colour range [0, vmax] instead of the symmetric [−vmax, vmax] (for residuals).
    #[serde(default)]
    pub sequential: bool,
    #[serde(default = "width")]
    pub width: u32,
    #[serde(default = "height")]
    pub height: u32,
}

fn width() -> u32 {
    480
}

fn height() -> u32 {
    360
}

type DrawResult<T> = Result<T, String>;

fn err(e: impl std::fmt::Debug) -> String {
    format!("drawing failed: {e:?}")
}

fn finite_extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((a, b)) => Some((a.min(v), b.max(v))),
        })
}

fn padded((a, b): (f64, f64)) -> std::ops::Range<f64> {
    let pad = if b > a {
        0.06 * (b - a)
    } else {
        0.5f64.max(a.abs() * 0.1)
    };
    (a - pad)..(b + pad)
}

/// Draws a [`LineFigure`].
pub fn line_figure(f: &LineFigure) -> DrawResult<String> {
    for l in &f.lines {
        if l.x.len() != l.y.len() {
            return Err(format!("line `{}`: x and y differ in length", l.label));
        }
    }
    for s in &f.shades {
        s.check()?;
    }
    let xs = f
        .lines
        .iter()
        .flat_map(|l| l.x.clone())
        .chain(f.shades.iter().flat_map(|s| s.x.clone()));
    let xs = xs.chain(
        f.crosses
            .iter()
            .flat_map(|c| [c.x - c.x_err, c.x + c.x_err]),
    );
    let ys = f.lines.iter().flat_map(|l| l.y.clone());
    let ys = ys.chain(
        f.shades
            .iter()
            .flat_map(|s| s.lo.iter().chain(&s.hi).copied().collect::<Vec<_>>()),
    );
    let ys = ys.chain(
        f.crosses
            .iter()
            .flat_map(|c| [c.y - c.y_err, c.y + c.y_err]),
    );
    let x = padded(finite_extent(xs).unwrap_or((0.0, 1.0)));
    let y = padded(finite_extent(ys.chain([0.0])).unwrap_or((0.0, 1.0)));
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (f.width, f.height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let frame = Frame {
            left: 60,
            right: 12,
            top: 30,
            bottom: 44,
        };
        let mut chart = frame.chart(&root, x.clone(), y.clone())?;
        frame.axes(&root, &chart, (x, y), &f.title, &f.x_label, &f.y_label)?;
        let mut legend: Vec<(String, RGBColor, bool)> = Vec::new();
        for s in &f.shades {
            let c = color(s.color);
            chart
                .draw_series(
                    s.outlines()
                        .into_iter()
                        .map(|o| Polygon::new(o, c.mix(0.2).filled())),
                )
                .map_err(err)?;
            legend.push((s.label.clone(), c, true));
        }
        for l in &f.lines {
            let c = color(l.color);
            let pts: Vec<(f64, f64)> =
                l.x.iter()
                    .zip(&l.y)
                    .map(|(x, y)| (*x, *y))
                    .filter(|p| p.1.is_finite())
                    .collect();
            if l.dashed {
                chart
                    .draw_series(DashedLineSeries::new(pts, 6, 4, c.stroke_width(2)))
                    .map_err(err)?;
            } else {
                chart
                    .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                    .map_err(err)?;
            }
            legend.push((l.label.clone(), c, false));
        }
        for cr in &f.crosses {
            let c = color(cr.color);
            let bars = vec![
                PathElement::new(
                    vec![(cr.x - cr.x_err, cr.y), (cr.x + cr.x_err, cr.y)],
                    c.stroke_width(2),
                ),
                PathElement::new(
                    vec![(cr.x, cr.y - cr.y_err), (cr.x, cr.y + cr.y_err)],
                    c.stroke_width(2),
                ),
            ];
            chart.draw_series(bars).map_err(err)?;
            legend.push((cr.label.clone(), c, false));
        }
        frame.legend(&root, &legend)?;
        root.present().map_err(err)?;
    }
    Ok(out)
}

/// Draws a [`MapFigure`].
pub fn map_figure(f: &MapFigure) -> DrawResult<String> {
    let m = f.m;
    if m < 2 || f.values.len() != m * m || !(f.hi > f.lo) {
        return Err("map values do not form an m×m grid over lo < hi".into());
    }
    let h = (f.hi - f.lo) / (m - 1) as f64;
    let vmax = f
        .values
        .iter()
        .filter(|v| v.is_finite())
        .fold(0.0f64, |a, v| a.max(v.abs()))
        .max(1e-300);
    let shade = |v: f64| {
        let t = if f.sequential {
            1.0 - (v / vmax).clamp(0.0, 1.0) * 0.5
        } else {
            (0.5 - 0.5 * v / vmax).clamp(0.0, 1.0)
        };
        let c = colorous::RED_BLUE.eval_continuous(t);
        RGBColor(c.r, c.g, c.b)
    };
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (f.width, f.height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (main, bar) = root.split_horizontally(f.width as i32 - 70);
        let (lo, hi) = (f.lo - h / 2.0, f.hi + h / 2.0);
        let frame = Frame {
            left: 50,
            right: 8,
            top: 30,
            bottom: 40,
        };
        let mut chart = frame.chart(&main, lo..hi, lo..hi)?;
        frame.axes(&main, &chart, (lo..hi, lo..hi), &f.title, "w1", "w2")?;
        let at = |i: usize| f.lo + h * i as f64;
        let cells = (0..m).flat_map(|i| (0..m).map(move |j| (i, j)));
        chart
            .draw_series(cells.map(|(i, j)| {
                let (a, b) = (at(i), at(j));
                Rectangle::new(
                    [(a - h / 2.0, b - h / 2.0), (a + h / 2.0, b + h / 2.0)],
                    shade(f.values[i * m + j]).filled(),
                )
            }))
            .map_err(err)?;
        for g in &f.gaits {
            let rho = g.amplitude - g.offset.abs();
            let path = (0..=200).map(|k| {
                let t = std::f64::consts::TAU * k as f64 / 200.0;
                (rho * t.sin() + g.offset, rho * t.cos())
            });
            chart
                .draw_series(LineSeries::new(path, BLACK.stroke_width(2)))
                .map_err(err)?;
        }
        colorbar(&bar, if f.sequential { 0.0 } else { -vmax }, vmax, &shade)?;
        root.present().map_err(err)?;
    }
    Ok(out)
}

fn colorbar(
    bar: &DrawingArea<SVGBackend, Shift>,
    vmin: f64,
    vmax: f64,
    shade: &dyn Fn(f64) -> RGBColor,
) -> DrawResult<()> {
    let frame = Frame {
        left: 4,
        right: 40,
        top: 30,
        bottom: 40,
    };
    let chart = frame.chart(bar, 0f64..1f64, vmin..vmax)?;
    let steps = 48;
    let dv = (vmax - vmin) / steps as f64;
    let mut chart = chart;
    chart
        .draw_series((0..steps).map(|k| {
            let v0 = vmin + dv * k as f64;
            Rectangle::new([(0.0, v0), (1.0, v0 + dv)], shade(v0 + dv / 2.0).filled())
        }))
        .map_err(err)?;
    for k in 0..=4 {
        let v = vmin + (vmax - vmin) * k as f64 / 4.0;
        let (px, py) = local(bar, chart.backend_coord(&(1.0, v)));
        bar.draw_text(
            &format!("{v:.1e}"),
            &text(9, HPos::Left, VPos::Center),
            (px + 3, py),
        )
        .map_err(err)?;
    }
    Ok(())
}

/// A backend pixel (what `backend_coord` returns) in the coordinates of `area`, where drawing
/// adds the area's origin back.
fn local(area: &DrawingArea<SVGBackend, Shift>, (x, y): (i32, i32)) -> (i32, i32) {
    let (bx, by) = area.get_base_pixel();
    (x - bx, y - by)
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

fn text(size: u32, h: HPos, v: VPos) -> TextStyle<'static> {
    TextStyle::from(("sans-serif", size).into_font()).pos(Pos::new(h, v))
}

/// Margins (px) of a plot inside its drawing area, and the axes, title and legend around it.
struct Frame {
    left: u32,
    right: u32,
    top: u32,
    bottom: u32,
}

impl Frame {
    fn chart<'a, 'b>(
        &self,
        area: &'a DrawingArea<SVGBackend<'b>, Shift>,
        x: std::ops::Range<f64>,
        y: std::ops::Range<f64>,
    ) -> DrawResult<Chart<'a, 'b>> {
        ChartBuilder::on(area)
            .margin_left(self.left)
            .margin_right(self.right)
            .margin_top(self.top)
            .margin_bottom(self.bottom)
            .build_cartesian_2d(x, y)
            .map_err(err)
    }

    /// Border, ticks with labels, axis names and the title.
    fn axes(
        &self,
        area: &DrawingArea<SVGBackend, Shift>,
        chart: &Chart,
        (x, y): (std::ops::Range<f64>, std::ops::Range<f64>),
        title: &str,
        x_label: &str,
        y_label: &str,
    ) -> DrawResult<()> {
        let (x0, y0) = local(area, chart.backend_coord(&(x.start, y.start)));
        let (x1, y1) = local(area, chart.backend_coord(&(x.end, y.end)));
        area.draw(&Rectangle::new([(x0, y1), (x1, y0)], BLACK.stroke_width(1)))
            .map_err(err)?;
        for t in ticks(x.start, x.end) {
            let (px, _) = local(area, chart.backend_coord(&(t, y.start)));
            area.draw(&PathElement::new(vec![(px, y0), (px, y0 + 4)], BLACK))
                .map_err(err)?;
            area.draw_text(
                &tick_label(t),
                &text(10, HPos::Center, VPos::Top),
                (px, y0 + 6),
            )
            .map_err(err)?;
        }
        for t in ticks(y.start, y.end) {
            let (_, py) = local(area, chart.backend_coord(&(x.start, t)));
            area.draw(&PathElement::new(vec![(x0 - 4, py), (x0, py)], BLACK))
                .map_err(err)?;
            area.draw_text(
                &tick_label(t),
                &text(10, HPos::Right, VPos::Center),
                (x0 - 6, py),
            )
            .map_err(err)?;
        }
        let (w, _) = area.dim_in_pixel();
        area.draw_text(title, &text(13, HPos::Center, VPos::Top), (w as i32 / 2, 6))
            .map_err(err)?;
        area.draw_text(
            x_label,
            &text(11, HPos::Center, VPos::Top),
            ((x0 + x1) / 2, y0 + 22),
        )
        .map_err(err)?;
        let vertical = text(11, HPos::Center, VPos::Top).transform(FontTransform::Rotate270);
        area.draw_text(y_label, &vertical, (4, (y0 + y1) / 2))
            .map_err(err)?;
        Ok(())
    }

    /// Legend entries (label, colour, filled box or line) stacked in the top-left corner.
    fn legend(
        &self,
        area: &DrawingArea<SVGBackend, Shift>,
        entries: &[(String, RGBColor, bool)],
    ) -> DrawResult<()> {
        let (x, mut y) = (self.left as i32 + 8, self.top as i32 + 10);
        for (label, c, filled) in entries {
            if *filled {
                area.draw(&Rectangle::new(
                    [(x, y - 5), (x + 16, y + 5)],
                    c.mix(0.2).filled(),
                ))
                .map_err(err)?;
            } else {
                area.draw(&PathElement::new(
                    vec![(x, y), (x + 16, y)],
                    c.stroke_width(2),
                ))
                .map_err(err)?;
            }
            area.draw_text(label, &text(10, HPos::Left, VPos::Center), (x + 20, y))
                .map_err(err)?;
            y += 14;
        }
        Ok(())
    }
}

/// About five round tick values inside [a, b].
fn ticks(a: f64, b: f64) -> Vec<f64> {
    if !(b > a) || !a.is_finite() || !b.is_finite() {
        return Vec::new();
    }
    let raw = (b - a) / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (a / step).ceil() as i64;
    let last = (b / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

fn tick_label(v: f64) -> String {
    let v = if v.abs() < 1e-12 { 0.0 } else { v };
    if v.abs() >= 1e4 || (v != 0.0 && v.abs() < 1e-2) {
        format!("{v:.1e}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}
