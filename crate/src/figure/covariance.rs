//! The N × N covariance matrix C(s, s') of κλ_s pooled over all frames (SI "Principal
//! components analysis": its eigenvectors are the modes) as an image, s/L on both axes, with
//! a diverging colour bar (κλ_s is dimensionless, so C is too).

use super::axes::{self, Axes};
use super::colorbar::Colorbar;
use super::field::cell;
use super::palette::diverging;
use super::pen::{Pen, Rect};
use super::{abs_max, bad_input, Figure, Placed};
use crate::error::Result;
use plotters::prelude::*;
use serde::Deserialize;

#[derive(Deserialize)]
pub struct Covariance {
    pub covariance: Vec<Vec<f64>>,
}

impl Figure for Covariance {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
        let n = self.covariance.len();
        if n == 0 || self.covariance.iter().any(|r| r.len() != n) {
            return Err(bad_input("covariance must be N rows of N"));
        }
        let vmax = abs_max(&self.covariance.concat());
        let color = |v: f64| diverging(v, vmax);
        let bar = Colorbar {
            lo: -vmax,
            hi: vmax,
            unit: "C (1)",
            color: &color,
        };
        let bounds = pen.bounds();
        let outer = Rect {
            right: bounds.right - bar.width(bounds.height() - 80.0),
            ..bounds
        };
        let axes = Axes {
            title: "Covariance of κλs",
            x_label: "s / L",
            y_label: "s' / L",
            x: 0.0..1.0,
            y: 0.0..1.0,
            equal: true,
            grid: false,
        };
        let plane = axes::layout(&axes, outer);
        let h = 1.0 / n as f64;
        for (i, row) in self.covariance.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                let (x, y) = (i as f64 * h, j as f64 * h);
                pen.rect(
                    cell(&plane, (x, y), (x + h, y + h)),
                    diverging(*v, vmax).filled(),
                )?;
            }
        }
        axes::draw(pen, &axes, &plane, outer)?;
        bar.draw(pen, plane.rect)?;
        Ok(plane.placed())
    }
}

#[cfg(test)]
mod tests {
    use super::super::svg;
    use super::super::testing::rects_filled;
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test(unsupported = test)]
    fn one_cell_per_entry_and_a_ragged_matrix_refused() {
        let c = Covariance {
            covariance: vec![vec![1.0, -0.5, 0.0]; 3],
        };
        // 9 cells and the 64 steps of the colour bar.
        assert_eq!(rects_filled(&svg(&c, 400, 300).unwrap()).len(), 9 + 64);
        let ragged = Covariance {
            covariance: vec![vec![1.0, 0.0], vec![0.0]],
        };
        assert!(svg(&ragged, 300, 300).is_err());
    }
}
