//! The N × N covariance matrix C(s, s') of κλ_s pooled over all frames (SI "Principal
//! components analysis": its eigenvectors are the modes) as an image, s/L on both axes, with
//! a diverging colour bar (κλ_s is dimensionless, so C is too).

use super::{
    abs_max, bad_input, chart, colorbar, diverging, drawn, read, render, with_bar, Axes, Plot,
    Scale,
};
use crate::error::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;
use wasm_bindgen::prelude::*;

#[derive(Deserialize)]
pub(crate) struct Covariance {
    pub covariance: Vec<Vec<f64>>,
}

impl Plot for Covariance {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, s: Scale) -> Result<()> {
        let n = self.covariance.len();
        if n == 0 || self.covariance.iter().any(|r| r.len() != n) {
            return Err(bad_input("covariance must be N rows of N"));
        }
        let flat: Vec<f64> = self.covariance.iter().flatten().copied().collect();
        let vmax = abs_max(&flat);
        let (main, bar) = with_bar(root, s);
        let axes = Axes {
            title: "Covariance of κλs",
            x_desc: "s / L",
            y_desc: "s' / L",
            y_area: 44.0,
        };
        let mut c = chart(&main, s, &axes, 0f64..1f64, 0f64..1f64, false)?;
        let h = 1.0 / n as f64;
        let cells = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .map(|(i, j)| {
                let (x, y) = (i as f64 * h, j as f64 * h);
                Rectangle::new(
                    [(x, y), (x + h, y + h)],
                    diverging(self.covariance[i][j], vmax).filled(),
                )
            });
        c.draw_series(cells).map_err(drawn)?;
        colorbar(&bar, s, -vmax, vmax, "C (1)", &|v| diverging(v, vmax))
    }
}

/// `plot_covariance(target, pca)`: the `covariance` of a `pca` report (`include_covariance`).
#[wasm_bindgen]
pub fn plot_covariance(target: JsValue, pca: JsValue) -> std::result::Result<JsValue, JsError> {
    let p: Covariance = read(pca, "pca report (with include_covariance)")?;
    render(target, &p)
}

#[cfg(test)]
mod tests {
    use super::super::{svg, testing::has_dom};
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test]
    fn a_ragged_matrix_is_refused() {
        if !has_dom() {
            return;
        }
        let c = Covariance {
            covariance: vec![vec![1.0, 0.0], vec![0.0]],
        };
        assert!(svg(&c, 300, 300).is_err());
    }
}
