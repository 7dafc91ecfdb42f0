//! The figures of `reproduce` and the species view, from plain objects (the `svg_line` and
//! `svg_map` exports): a [`LineFigure`] of lines (solid or dashed), shaded bands and animal
//! crosses (mean ± sd in x and y) over shared axes, and a [`MapFigure`] (in `map`), a heatmap
//! of an m × m row-major field over the square [lo, hi]² (i = w1 index, j = w2 index) with
//! serpenoid gaits (the core's circle) on top. Sizes in SVG px; `color` indexes
//! [`super::palette::SERIES`].

use super::axes::Axes;
use super::chart::curves;
use super::legend::{Legend, Marks, Swatch};
use super::palette::series;
use super::pen::Pen;
use super::shade::{Shade, OPACITY};
use super::{bad_input, finite_extent, svg, Figure, Placed};
use crate::error::Result;
use plotters::prelude::*;
use serde::Deserialize;

mod map;
pub use map::MapFigure;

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

fn width() -> u32 {
    480
}

fn height() -> u32 {
    360
}

fn padded((a, b): (f64, f64)) -> std::ops::Range<f64> {
    let pad = if b > a {
        0.06 * (b - a)
    } else {
        0.5f64.max(a.abs() * 0.1)
    };
    (a - pad)..(b + pad)
}

impl LineFigure {
    fn points(l: &Line) -> impl Iterator<Item = (f64, f64)> + '_ {
        l.x.iter().zip(&l.y).map(|(x, y)| (*x, *y))
    }

    /// The SVG text.
    pub fn svg(&self) -> Result<String> {
        svg(self, self.width, self.height)
    }
}

impl Figure for LineFigure {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
        for l in &self.lines {
            if l.x.len() != l.y.len() {
                return Err(bad_input(format!(
                    "line `{}`: x and y differ in length",
                    l.label
                )));
            }
        }
        for s in &self.shades {
            s.check()?;
        }
        let xs = self.lines.iter().flat_map(|l| l.x.iter().copied());
        let xs = xs.chain(self.shades.iter().flat_map(|s| s.x.iter().copied()));
        let xs = xs.chain(
            self.crosses
                .iter()
                .flat_map(|c| [c.x - c.x_err, c.x + c.x_err]),
        );
        let ys = self.lines.iter().flat_map(|l| l.y.iter().copied());
        let ys = ys.chain(self.shades.iter().flat_map(Shade::values));
        let ys = ys.chain(
            self.crosses
                .iter()
                .flat_map(|c| [c.y - c.y_err, c.y + c.y_err]),
        );
        let axes = Axes {
            title: &self.title,
            x_label: &self.x_label,
            y_label: &self.y_label,
            x: padded(finite_extent(xs).unwrap_or((0.0, 1.0))),
            y: padded(finite_extent(ys.chain([0.0])).unwrap_or((0.0, 1.0))),
            equal: false,
            grid: false,
        };
        let mut legend = Legend::default();
        for s in &self.shades {
            legend.push(s.label.clone(), Swatch::Band(series(s.color)));
        }
        for l in &self.lines {
            let c = series(l.color);
            legend.push(
                l.label.clone(),
                if l.dashed {
                    Swatch::Dashed(c)
                } else {
                    Swatch::Line(c)
                },
            );
        }
        for c in &self.crosses {
            legend.push(c.label.clone(), Swatch::Cross(series(c.color)));
        }
        let bars = |c: &Cross| {
            [
                [(c.x - c.x_err, c.y), (c.x + c.x_err, c.y)],
                [(c.x, c.y - c.y_err), (c.x, c.y + c.y_err)],
            ]
        };
        let marks = |plane: &_| {
            let mut m = Marks::default();
            for l in &self.lines {
                m.line(plane, Self::points(l));
            }
            for s in &self.shades {
                for o in s.outlines() {
                    m.line(plane, o.iter().copied().chain(o.first().copied()));
                }
            }
            for c in &self.crosses {
                for b in bars(c) {
                    m.line(plane, b);
                }
                m.point(plane, (c.x, c.y), 3.0);
            }
            m
        };
        curves(pen, &axes, &legend, marks, |plane| {
            for s in &self.shades {
                for o in s.outlines() {
                    pen.polygon(
                        o.into_iter().map(|p| plane.at(p)),
                        series(s.color).mix(OPACITY),
                    )?;
                }
            }
            for l in &self.lines {
                let style = pen.stroke(series(l.color), 2.0);
                let pts: Vec<(f64, f64)> = Self::points(l)
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .map(|p| plane.at(p))
                    .collect();
                if l.dashed {
                    for dash in dashes(&pts, 6.0, 4.0) {
                        pen.path(dash, style)?;
                    }
                } else {
                    pen.path(pts, style)?;
                }
            }
            for c in &self.crosses {
                for b in bars(c) {
                    pen.path(b.map(|p| plane.at(p)), pen.stroke(series(c.color), 2.0))?;
                }
            }
            Ok(())
        })
    }
}

/// The dashes (`on` px drawn, `off` px skipped) along a polyline in pixels.
fn dashes(pts: &[(f64, f64)], on: f64, off: f64) -> Vec<Vec<(f64, f64)>> {
    let (mut out, mut dash) = (Vec::new(), Vec::new());
    let (mut phase, mut drawing) = (0.0, true);
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        let mut t = 0.0;
        while t < len {
            let left = if drawing { on } else { off } - phase;
            let step = left.min(len - t);
            let at = |s: f64| (a.0 + (b.0 - a.0) * s / len, a.1 + (b.1 - a.1) * s / len);
            if drawing {
                if dash.is_empty() {
                    dash.push(at(t));
                }
                dash.push(at(t + step));
            }
            t += step;
            phase += step;
            if phase >= if drawing { on } else { off } - 1e-12 {
                phase = 0.0;
                if drawing {
                    out.push(std::mem::take(&mut dash));
                }
                drawing = !drawing;
            }
        }
    }
    if dash.len() >= 2 {
        out.push(dash);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::svg_placed;
    use super::super::testing::{paths, rects_outlined, texts};
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    fn line(label: &str, k: f64, dashed: bool) -> Line {
        Line {
            label: label.into(),
            x: (0..=10).map(f64::from).collect(),
            y: (0..=10).map(|i| k * i as f64).collect(),
            dashed,
            color: 0,
        }
    }

    fn lines() -> LineFigure {
        LineFigure {
            title: "Fig".into(),
            x_label: "κm λs".into(),
            y_label: "BL/cycle".into(),
            lines: vec![line("geometric", 0.1, false), line("RFT", 0.08, true)],
            shades: Vec::new(),
            crosses: vec![Cross {
                label: "animal".into(),
                x: 5.0,
                y: 0.45,
                x_err: 0.5,
                y_err: 0.05,
                color: 2,
            }],
            width: 480,
            height: 360,
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_legend_sits_off_every_line_and_cross() {
        let f = lines();
        let (out, placed) = svg_placed(&f, 480, 360).unwrap();
        let legend = rects_outlined(&out)
            .into_iter()
            .find(|r| r.width() < placed.width - 1.0)
            .expect("a legend box in a free corner");
        for p in paths(&out)
            .iter()
            // Every path but the legend's own swatches (wholly inside its box).
            .filter(|p| {
                !p.points.iter().all(|&(x, y)| {
                    x >= legend.left && x <= legend.right && y >= legend.top && y <= legend.bottom
                })
            })
        {
            for w in p.points.windows(2) {
                assert!(
                    !legend.crosses(w[0], w[1]),
                    "{w:?} under the legend {legend:?}"
                );
            }
        }
        let labels: Vec<String> = texts(&out).into_iter().map(|t| t.text).collect();
        for l in ["geometric", "RFT", "animal", "Fig", "κm λs", "BL/cycle"] {
            assert!(labels.iter().any(|t| t == l), "{l} in {labels:?}");
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_dashed_line_is_drawn_in_dashes_of_six_pixels() {
        let d = dashes(&[(0.0, 0.0), (25.0, 0.0)], 6.0, 4.0);
        assert_eq!(
            d,
            vec![
                vec![(0.0, 0.0), (6.0, 0.0)],
                vec![(10.0, 0.0), (16.0, 0.0)],
                vec![(20.0, 0.0), (25.0, 0.0)],
            ]
        );
    }
}
