//! A `curve` result: rotation per cycle Δθ against the offset x_c (turning, Fig. 6E of
//! Rieser, Chong et al. 2024), or √(Δx² + Δy²) against κ_mλ_s (sidewinding, Figs. 9–10), or
//! Δx against κ_mλ_s, each series as the geometric prediction (line) and direct RFT (open
//! markers). Units: rad or BL per cycle.

use super::axes::Axes;
use super::chart::curves;
use super::legend::{Legend, Marks, Swatch};
use super::palette::series;
use super::pen::Pen;
use super::{bad_input, finite_extent, finite_runs, nullable, Figure, Placed};
use crate::error::Result;
use plotters::prelude::DrawingBackend;
use serde::Deserialize;

#[derive(Deserialize, Clone, Copy)]
pub struct Displacement {
    #[serde(deserialize_with = "nullable")]
    pub dx: f64,
    #[serde(deserialize_with = "nullable")]
    pub dtheta: f64,
    #[serde(deserialize_with = "nullable")]
    pub bl: f64,
}

#[derive(Deserialize)]
pub struct Point {
    pub x: f64,
    pub geometric: Displacement,
    #[serde(default)]
    pub rft: Option<Displacement>,
}

#[derive(Deserialize)]
pub struct Series {
    #[serde(default)]
    pub drag_ratio: Option<f64>,
    pub points: Vec<Point>,
}

#[derive(Deserialize)]
pub struct CurveFigure {
    pub kind: String,
    pub series: Vec<Series>,
}

/// Radius of the RFT markers (CSS px).
const MARKER: f64 = 4.0;

type Layout = (
    &'static str,
    &'static str,
    &'static str,
    fn(&Displacement) -> f64,
);

impl CurveFigure {
    /// (title, x label, y label, the plotted quantity).
    fn layout(&self) -> Result<Layout> {
        Ok(match self.kind.as_str() {
            "offset" => (
                "Turning: rotation per cycle",
                "offset xc",
                "Δθ (rad / cycle)",
                |d| d.dtheta,
            ),
            "sidewinding" => (
                "Sidewinding: displacement per cycle",
                "κm λs",
                "√(Δx² + Δy²) (BL / cycle)",
                |d| d.bl,
            ),
            "amplitude" => (
                "Displacement per cycle",
                "κm λs",
                "Δx (BL / cycle)",
                |d| d.dx,
            ),
            other => {
                return Err(bad_input(format!(
                    "curve kind must be amplitude, offset or sidewinding, got `{other}`"
                )))
            }
        })
    }
}

impl Figure for CurveFigure {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
        let (title, x_label, y_label, y) = self.layout()?;
        let pts = || self.series.iter().flat_map(|r| &r.points);
        let (x0, x1) = finite_extent(pts().map(|p| p.x)).unwrap_or((0.0, 0.0));
        if x1 <= x0 {
            return Err(bad_input("a curve needs at least two distinct x values"));
        }
        let ys = pts().flat_map(|p| std::iter::once(y(&p.geometric)).chain(p.rft.as_ref().map(y)));
        let (y0, y1) = finite_extent(ys.chain([0.0])).unwrap_or((0.0, 0.0));
        // A flat curve (e.g. Δθ ≡ 0 for a symmetric body) still gets readable ticks: ±0.01.
        let pad = ((y1 - y0) * 0.1).max(0.01);
        let axes = Axes {
            title,
            x_label,
            y_label,
            x: x0..x1,
            y: y0 - pad..y1 + pad,
            equal: false,
            grid: true,
        };
        let rft = |s: &Series| -> Vec<(f64, f64)> {
            s.points
                .iter()
                .filter_map(|p| p.rft.as_ref().map(|d| (p.x, y(d))))
                .filter(|q| q.1.is_finite())
                .collect()
        };
        let mut legend = Legend::default();
        for (k, s) in self.series.iter().enumerate() {
            let name = s
                .drag_ratio
                .map(|r| format!(" (drag ratio {r})"))
                .unwrap_or_default();
            legend.push(format!("geometric{name}"), Swatch::Line(series(k)));
            if !rft(s).is_empty() {
                legend.push(format!("direct RFT{name}"), Swatch::Ring(series(k)));
            }
        }
        let marks = |plane: &_| {
            let mut m = Marks::default();
            for s in &self.series {
                m.line(plane, s.points.iter().map(|p| (p.x, y(&p.geometric))));
                for q in rft(s) {
                    m.point(plane, q, MARKER + 1.0);
                }
            }
            m
        };
        curves(pen, &axes, &legend, marks, |plane| {
            for (k, s) in self.series.iter().enumerate() {
                let color = series(k);
                for run in finite_runs(s.points.iter().map(|p| (p.x, y(&p.geometric)))) {
                    pen.path(run.into_iter().map(|p| plane.at(p)), pen.stroke(color, 2.0))?;
                }
                for q in rft(s) {
                    pen.circle(plane.at(q), MARKER, pen.stroke(color, 2.0))?;
                }
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::svg_placed;
    use super::super::testing::{circles, paths, rects_outlined};
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    fn d(v: f64) -> Displacement {
        Displacement {
            dx: v,
            dtheta: v,
            bl: v,
        }
    }

    fn figure(kind: &str) -> CurveFigure {
        // A rising curve from the lower left to the upper right with RFT points on it: the
        // upper-left and lower-right corners are free.
        let points = (0..=10)
            .map(|k| Point {
                x: k as f64,
                geometric: d(0.1 * k as f64),
                rft: Some(d(0.1 * k as f64 + 0.01)),
            })
            .collect();
        CurveFigure {
            kind: kind.into(),
            series: vec![Series {
                drag_ratio: None,
                points,
            }],
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_legend_box_touches_no_curve_point_or_marker() {
        let (out, placed) = svg_placed(&figure("amplitude"), 480, 320).unwrap();
        let legend = rects_outlined(&out)
            .into_iter()
            .find(|r| r.width() < placed.width - 1.0)
            .expect("a boxed legend inside the plot");
        // 11 RFT markers and the legend's own ring swatch (5 px inset + half the 18 px swatch).
        let (swatch, marks): (Vec<_>, Vec<_>) = circles(&out)
            .into_iter()
            .partition(|((x, _), _)| (x - (legend.left + 14.0)).abs() < 1.0);
        assert_eq!((marks.len(), swatch.len()), (11, 1));
        for ((x, y), r) in marks {
            let clear = x + r < legend.left
                || x - r > legend.right
                || y + r < legend.top
                || y - r > legend.bottom;
            assert!(clear, "marker at ({x}, {y}) under the legend {legend:?}");
        }
        let line = paths(&out)
            .into_iter()
            .find(|p| p.points.len() == 11)
            .expect("the geometric curve");
        for w in line.points.windows(2) {
            assert!(
                !legend.crosses(w[0], w[1]),
                "segment {w:?} under the legend {legend:?}"
            );
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn an_unknown_kind_is_refused_with_its_name() {
        let e = svg_placed(&figure("spiral"), 400, 300)
            .unwrap_err()
            .to_string();
        assert!(e.contains("spiral"), "{e}");
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_y_range_follows_the_data_down_again() {
        let big = svg_placed(&figure("amplitude"), 400, 300).unwrap().1;
        let mut small = figure("amplitude");
        for p in &mut small.series[0].points {
            p.geometric.dx *= 0.01;
            p.rft = None;
        }
        let small = svg_placed(&small, 400, 300).unwrap().1;
        // 0..1.01 (the last RFT point) padded by 10 % of the span, then 0..0.01 padded by the
        // least pad 0.01.
        assert!((big.y[1] - 1.111).abs() < 1e-9, "{:?}", big.y);
        assert!((small.y[1] - 0.02).abs() < 1e-9, "{:?}", small.y);
    }
}
