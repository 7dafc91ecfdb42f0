//! Variance explained by each PCA mode (the eigenvalue fractions λ_k / Σλ of the pooled
//! covariance of κλ_s, SI "Principal components analysis") as bars, with the cumulative share
//! as a line; the first `shown` modes (the rest are summed in the cumulative line).

use super::{chart, drawn, legend, read, render, Axes, Plot, Scale, PALETTE};
use crate::error::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;
use wasm_bindgen::prelude::*;

/// Bars shown at most.
const SHOWN: usize = 8;

#[derive(Deserialize)]
pub(crate) struct Variance {
    pub variance_fraction: Vec<f64>,
}

impl Plot for Variance {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, s: Scale) -> Result<()> {
        let n = self.variance_fraction.len().min(SHOWN);
        let axes = Axes {
            title: "Variance explained",
            x_desc: "mode k",
            y_desc: "share of variance (%)",
            y_area: 44.0,
        };
        let mut c = chart(root, s, &axes, 0.4f64..n as f64 + 0.6, 0f64..105f64, true)?;
        let bars = self
            .variance_fraction
            .iter()
            .take(n)
            .enumerate()
            .map(|(k, v)| {
                let x = k as f64 + 1.0;
                Rectangle::new(
                    [(x - 0.35, 0.0), (x + 0.35, 100.0 * v)],
                    PALETTE[0].filled(),
                )
            });
        let blue = PALETTE[0];
        c.draw_series(bars)
            .map_err(drawn)?
            .label("mode")
            .legend(move |(x, y)| Rectangle::new([(x, y - 4), (x + 12, y + 4)], blue.filled()));
        let mut total = 0.0;
        let cumulative: Vec<(f64, f64)> = self
            .variance_fraction
            .iter()
            .take(n)
            .enumerate()
            .map(|(k, v)| {
                total += v;
                (k as f64 + 1.0, 100.0 * total)
            })
            .collect();
        let red = PALETTE[1];
        c.draw_series(LineSeries::new(
            cumulative.clone(),
            red.stroke_width(s.px(2.0)),
        ))
        .map_err(drawn)?
        .label("cumulative")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], red.stroke_width(3)));
        c.draw_series(
            cumulative
                .into_iter()
                .map(|p| Circle::new(p, s.px(3.0), red.filled())),
        )
        .map_err(drawn)?;
        legend(&mut c, s, SeriesLabelPosition::MiddleRight)
    }
}

/// `plot_variance(target, pca)`: the variance fractions of a `pca` report as bars.
#[wasm_bindgen]
pub fn plot_variance(target: JsValue, pca: JsValue) -> std::result::Result<JsValue, JsError> {
    let p: Variance = read(pca, "pca report")?;
    if p.variance_fraction.is_empty() {
        return Err(JsError::new(
            "invalid parameter `plot input`: no variance fractions",
        ));
    }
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
    fn one_bar_per_mode_up_to_eight() {
        if !has_dom() {
            return;
        }
        let fractions: Vec<f64> = (0..12).map(|k| 0.5f64.powi(k + 1)).collect();
        let out = svg(
            &Variance {
                variance_fraction: fractions,
            },
            400,
            300,
        )
        .unwrap();
        // 8 bars + the legend swatch + the white background and legend box rectangles.
        assert!(count(&out, "rect") >= 9, "{}", count(&out, "rect"));
    }
}
