//! The PCA curvature modes v_k(s) against s/L, labelled with their variance fractions (SI
//! "Principal components analysis"; the `pca` report's `modes` and `variance_fraction`).

use super::{chart, drawn, legend, read, render, Axes, Plot, Scale, PALETTE};
use crate::error::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;
use wasm_bindgen::prelude::*;

#[derive(Deserialize)]
pub(crate) struct Modes {
    pub modes: Vec<Vec<f64>>,
    pub variance_fraction: Vec<f64>,
}

impl Plot for Modes {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, s: Scale) -> Result<()> {
        let ymax = self
            .modes
            .iter()
            .flatten()
            .fold(0.0f64, |a, v| a.max(v.abs()))
            .max(1e-9)
            * 1.15;
        let axes = Axes {
            title: "Curvature modes",
            x_desc: "s / L (head → tail)",
            y_desc: "mode value (κλs per unit w)",
            y_area: 48.0,
        };
        let mut c = chart(root, s, &axes, 0f64..1f64, -ymax..ymax, true)?;
        for (i, mode) in self.modes.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let last = mode.len().saturating_sub(1).max(1) as f64;
            let pts = mode.iter().enumerate().map(|(j, v)| (j as f64 / last, *v));
            let share = self.variance_fraction.get(i).copied().unwrap_or(f64::NAN);
            c.draw_series(LineSeries::new(pts, color.stroke_width(s.px(2.0))))
                .map_err(drawn)?
                .label(format!("v{} ({:.1}%)", i + 1, 100.0 * share))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(3))
                });
        }
        legend(&mut c, s, SeriesLabelPosition::UpperLeft)
    }
}

/// `plot_modes(target, pca)`: the curvature modes of a `pca` report.
#[wasm_bindgen]
pub fn plot_modes(target: JsValue, pca: JsValue) -> std::result::Result<JsValue, JsError> {
    let p: Modes = read(pca, "pca report")?;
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
    fn draws_one_line_per_mode() {
        if !has_dom() {
            return;
        }
        let m = Modes {
            modes: vec![vec![0.0, 1.0, 0.0], vec![1.0, 0.0, -1.0]],
            variance_fraction: vec![0.6, 0.4],
        };
        let out = svg(&m, 400, 300).unwrap();
        // One polyline per mode plus one per legend entry.
        assert!(count(&out, "polyline") >= 2, "{out}");
        assert!(out.contains("v1 (60.0%)"));
    }
}
