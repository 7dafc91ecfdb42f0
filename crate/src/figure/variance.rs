//! Variance explained by each PCA mode (the eigenvalue fractions λ_k / Σλ of the pooled
//! covariance of κλ_s, SI "Principal components analysis") as bars, with the cumulative share
//! as a line; the first [`SHOWN`] modes. Units: % of the variance.

use super::axes::Axes;
use super::chart::curves;
use super::field::cell;
use super::legend::{Legend, Marks, Swatch};
use super::palette::{BLUE, RED};
use super::pen::Pen;
use super::{bad_input, Figure, Placed};
use crate::error::Result;
use plotters::prelude::*;
use serde::Deserialize;

/// Bars shown at most.
pub const SHOWN: usize = 8;

#[derive(Deserialize)]
pub struct Variance {
    pub variance_fraction: Vec<f64>,
}

impl Figure for Variance {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
        let n = self.variance_fraction.len().min(SHOWN);
        if n == 0 {
            return Err(bad_input("no variance fractions"));
        }
        let shares: Vec<f64> = self.variance_fraction[..n]
            .iter()
            .map(|v| 100.0 * v)
            .collect();
        let cumulative: Vec<(f64, f64)> = shares
            .iter()
            .scan(0.0, |t, v| {
                *t += v;
                Some(*t)
            })
            .enumerate()
            .map(|(k, t)| (k as f64 + 1.0, t))
            .collect();
        let axes = Axes {
            title: "Variance explained",
            x_label: "mode k",
            y_label: "share of variance (%)",
            x: 0.4..n as f64 + 0.6,
            y: 0.0..105.0,
            equal: false,
            grid: true,
        };
        let mut legend = Legend::default();
        legend.push("mode", Swatch::Band(BLUE));
        legend.push("cumulative", Swatch::Line(RED));
        let bar = |k: usize| ((k as f64 + 0.65, 0.0), (k as f64 + 1.35, shares[k]));
        let marks = |plane: &_| {
            let mut m = Marks::default();
            m.line(plane, cumulative.iter().copied());
            for k in 0..n {
                let (a, b) = bar(k);
                m.line(plane, [a, (a.0, b.1), b, (b.0, a.1)]);
            }
            m
        };
        curves(pen, &axes, &legend, marks, |plane| {
            for k in 0..n {
                let (a, b) = bar(k);
                pen.rect(cell(plane, a, b), BLUE.filled())?;
            }
            pen.path(
                cumulative.iter().map(|&p| plane.at(p)),
                pen.stroke(RED, 2.0),
            )?;
            for &p in &cumulative {
                pen.circle(plane.at(p), 3.0, RED.filled())?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::svg;
    use super::super::testing::{rects_filled, rects_outlined};
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test(unsupported = test)]
    fn one_bar_per_mode_up_to_eight_and_the_legend_off_them() {
        let fractions: Vec<f64> = (0..12).map(|k| 0.5f64.powi(k + 1)).collect();
        let out = svg(
            &Variance {
                variance_fraction: fractions,
            },
            400,
            300,
        )
        .unwrap();
        // Filled rectangles other than white: the bars, then the legend's swatch.
        let bars: Vec<_> = rects_filled(&out);
        assert_eq!(bars.len(), 8 + 1, "8 bars and one legend swatch");
        let legend = rects_outlined(&out)
            .into_iter()
            .find(|r| r.width() < 200.0)
            .expect("the legend box");
        for b in &bars[..8] {
            assert!(!legend.overlaps(b), "legend {legend:?} on bar {b:?}");
        }
        assert!(svg(
            &Variance {
                variance_fraction: vec![]
            },
            400,
            300
        )
        .is_err());
    }
}
