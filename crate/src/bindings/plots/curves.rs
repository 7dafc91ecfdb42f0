//! A `curve` result: rotation per cycle Δθ against the offset x_c (turning, Fig. 6E of
//! Rieser, Chong et al. 2024), or √(Δx² + Δy²) against κ_mλ_s (sidewinding, Figs. 9–10), or
//! Δx against κ_mλ_s, each series as the geometric prediction (line) and direct RFT (markers).

use super::{
    bad_input, chart, drawn, finite_runs, legend, nullable, read, render, Axes, Plot, Scale,
    PALETTE,
};
use crate::error::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;
use wasm_bindgen::prelude::*;

#[derive(Deserialize, Clone, Copy)]
pub(crate) struct Displacement {
    #[serde(deserialize_with = "nullable")]
    pub dx: f64,
    #[serde(deserialize_with = "nullable")]
    pub dtheta: f64,
    #[serde(deserialize_with = "nullable")]
    pub bl: f64,
}

#[derive(Deserialize)]
pub(crate) struct Point {
    pub x: f64,
    pub geometric: Displacement,
    #[serde(default)]
    pub rft: Option<Displacement>,
}

#[derive(Deserialize)]
pub(crate) struct Series {
    #[serde(default)]
    pub drag_ratio: Option<f64>,
    pub points: Vec<Point>,
}

#[derive(Deserialize)]
pub(crate) struct CurvePlot {
    pub kind: String,
    pub series: Vec<Series>,
}

impl CurvePlot {
    /// (title, x label, y label, the plotted quantity).
    fn layout(
        &self,
    ) -> Result<(
        &'static str,
        &'static str,
        &'static str,
        fn(&Displacement) -> f64,
    )> {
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

impl Plot for CurvePlot {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, s: Scale) -> Result<()> {
        let (title, x_desc, y_desc, y) = self.layout()?;
        let pts = self.series.iter().flat_map(|r| &r.points);
        let xs = pts.clone().map(|p| p.x).filter(|v| v.is_finite());
        let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        if !x0.is_finite() || x1 <= x0 {
            return Err(bad_input("a curve needs at least two distinct x values"));
        }
        let ys = pts
            .flat_map(|p| std::iter::once(y(&p.geometric)).chain(p.rft.as_ref().map(y)))
            .filter(|v| v.is_finite());
        let (y0, y1) = ys.fold((0.0f64, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
        // A flat curve (e.g. Δθ ≡ 0 for a symmetric body) still gets readable ticks: ±0.01.
        let pad = ((y1 - y0) * 0.1).max(0.01);
        let axes = Axes {
            title,
            x_desc,
            y_desc,
            y_area: 56.0,
        };
        let mut c = chart(root, s, &axes, x0..x1, y0 - pad..y1 + pad, true)?;
        for (k, series) in self.series.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            let name = series
                .drag_ratio
                .map(|r| format!(" (drag ratio {r})"))
                .unwrap_or_default();
            let gm = series.points.iter().map(|p| (p.x, y(&p.geometric)));
            c.draw_series(finite_runs(gm, color.stroke_width(s.px(2.0))))
                .map_err(drawn)?
                .label(format!("geometric{name}"))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(3))
                });
            let rft: Vec<(f64, f64)> = series
                .points
                .iter()
                .filter_map(|p| p.rft.as_ref().map(|d| (p.x, y(d))))
                .filter(|q| q.1.is_finite())
                .collect();
            if !rft.is_empty() {
                c.draw_series(
                    rft.into_iter()
                        .map(|q| Circle::new(q, s.px(4.0), color.stroke_width(s.px(2.0)))),
                )
                .map_err(drawn)?
                .label(format!("direct RFT{name}"))
                .legend(move |(x, y)| Circle::new((x + 8, y), 4, color.stroke_width(2)));
            }
        }
        legend(&mut c, s, SeriesLabelPosition::UpperLeft)
    }
}

/// `plot_curve(target, curve)`: a result of the `curve` export (kind `amplitude`, `offset`
/// or `sidewinding`), geometric as lines and direct RFT as open markers.
#[wasm_bindgen]
pub fn plot_curve(target: JsValue, curve: JsValue) -> std::result::Result<JsValue, JsError> {
    let p: CurvePlot = read(curve, "curve result")?;
    render(target, &p)
}

#[cfg(test)]
mod tests {
    use super::super::{svg, testing::has_dom};
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test]
    fn an_unknown_kind_is_refused_with_its_name() {
        if !has_dom() {
            return;
        }
        let d = Displacement {
            dx: 0.0,
            dtheta: 0.0,
            bl: 0.0,
        };
        let pts = vec![
            Point {
                x: 0.0,
                geometric: d,
                rft: None,
            },
            Point {
                x: 1.0,
                geometric: d,
                rft: Some(d),
            },
        ];
        let p = CurvePlot {
            kind: "spiral".into(),
            series: vec![Series {
                drag_ratio: None,
                points: pts,
            }],
        };
        let e = svg(&p, 400, 300).unwrap_err().to_string();
        assert!(e.contains("spiral"), "{e}");
    }
}
