//! The loaded data in shape space: the density of (w1, w2) over all used frames (a histogram
//! normalised so that Σ density × cell area = 1), each trial's trajectory over it coloured by
//! time (start dark, end bright), and the fitted template circle (mean x_c, y_c and κ_mλ_s over
//! cycles, SI "Gait template"). Inputs from `pca` with `include_density`,
//! `include_projections` and `include_template`.

use super::{
    bad_input, chart, colorbar, drawn, read, render, sequential, with_bar, Axes, Plot, Scale,
    PALETTE,
};
use crate::error::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;
use wasm_bindgen::prelude::*;

#[derive(Deserialize)]
pub(crate) struct Density {
    pub w1: Vec<f64>,
    pub w2: Vec<f64>,
    pub density: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
pub(crate) struct Projection {
    pub w: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
pub(crate) struct Mean {
    pub mean: f64,
}

#[derive(Deserialize)]
pub(crate) struct Template {
    pub radius: Mean,
    pub x_c: Mean,
    pub y_c: Mean,
}

#[derive(Deserialize)]
pub(crate) struct ShapeSpace {
    pub density: Density,
    #[serde(default)]
    pub projections: Vec<Projection>,
    #[serde(default)]
    pub template: Option<Template>,
}

impl Plot for ShapeSpace {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, s: Scale) -> Result<()> {
        let d = &self.density;
        let m = d.w1.len();
        if m < 2
            || d.w2.len() != m
            || d.density.len() != m
            || d.density.iter().any(|r| r.len() != m)
        {
            return Err(bad_input(
                "density must be m rows of m with axes w1, w2 of length m",
            ));
        }
        let h = d.w1[1] - d.w1[0];
        let (lo, hi) = (d.w1[0] - h / 2.0, d.w1[m - 1] + h / 2.0);
        let dmax = d
            .density
            .iter()
            .flatten()
            .copied()
            .filter(|v| v.is_finite())
            .fold(0.0f64, f64::max)
            .max(1e-300);
        let (main, bar) = with_bar(root, s);
        let axes = Axes {
            title: "Shape space: density and trajectories",
            x_desc: "w1",
            y_desc: "w2",
            y_area: 44.0,
        };
        let mut c = chart(&main, s, &axes, lo..hi, lo..hi, false)?;
        let cells = (0..m)
            .flat_map(|i| (0..m).map(move |j| (i, j)))
            .map(|(i, j)| {
                let (a, b) = (d.w1[i], d.w2[j]);
                let v = d.density[i][j];
                let color = if v > 0.0 {
                    sequential(0.15 + 0.85 * v / dmax)
                } else {
                    WHITE
                };
                Rectangle::new(
                    [(a - h / 2.0, b - h / 2.0), (a + h / 2.0, b + h / 2.0)],
                    color.filled(),
                )
            });
        c.draw_series(cells).map_err(drawn)?;
        for p in &self.projections {
            let pts: Vec<(f64, f64)> =
                p.w.iter()
                    .filter(|w| w.len() >= 2 && w[0].is_finite() && w[1].is_finite())
                    .map(|w| (w[0], w[1]))
                    .collect();
            let last = pts.len().saturating_sub(1).max(1) as f64;
            let segments = pts.windows(2).enumerate().map(|(k, w)| {
                let color = colorous::PLASMA.eval_continuous(0.9 * k as f64 / last);
                PathElement::new(
                    vec![w[0], w[1]],
                    RGBColor(color.r, color.g, color.b).stroke_width(s.px(1.0)),
                )
            });
            c.draw_series(segments).map_err(drawn)?;
        }
        if let Some(t) = &self.template {
            let r = t.radius.mean;
            let circle = (0..=200).map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 200.0;
                (t.x_c.mean + r * a.sin(), t.y_c.mean + r * a.cos())
            });
            let green = PALETTE[2];
            c.draw_series(LineSeries::new(circle, green.stroke_width(s.px(2.5))))
                .map_err(drawn)?
                .label(format!("template circle κmλs = {r:.2}"))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], green.stroke_width(3))
                });
            super::legend(&mut c, s, SeriesLabelPosition::UpperLeft)?;
        }
        colorbar(&bar, s, 0.0, dmax, "density (1/w²)", &|v| {
            sequential(0.15 + 0.85 * v / dmax)
        })
    }
}

/// `plot_density(target, pca)`: `density`, `projections` and `template` of a `pca` report.
#[wasm_bindgen]
pub fn plot_density(target: JsValue, pca: JsValue) -> std::result::Result<JsValue, JsError> {
    let p: ShapeSpace = read(pca, "pca report (with include_density)")?;
    render(target, &p)
}

#[cfg(test)]
mod tests {
    use super::super::{
        svg,
        testing::{count, has_dom},
    };
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test]
    fn trajectories_draw_one_segment_per_frame_step() {
        if !has_dom() {
            return;
        }
        let m = 4;
        let axis: Vec<f64> = (0..m).map(|i| -1.5 + i as f64).collect();
        let density = Density {
            w1: axis.clone(),
            w2: axis,
            density: vec![vec![0.1; m]; m],
        };
        let w = (0..11)
            .map(|k| vec![(k as f64 * 0.5).sin(), (k as f64 * 0.5).cos()])
            .collect();
        let p = ShapeSpace {
            density,
            projections: vec![Projection { w }],
            template: None,
        };
        let out = svg(&p, 400, 300).unwrap();
        assert!(count(&out, "polyline") >= 10, "{}", count(&out, "polyline"));
    }
}
