//! The PCA curvature modes v_k(s) against s/L, labelled with their variance fractions (SI
//! "Principal components analysis"; the `pca` report's `modes` and `variance_fraction`).
//! Units: s/L and κλ_s per unit w (both dimensionless).

use super::axes::Axes;
use super::chart::curves;
use super::legend::{Legend, Marks, Swatch};
use super::palette::series;
use super::pen::Pen;
use super::{Figure, Placed};
use crate::error::Result;
use plotters::prelude::DrawingBackend;
use serde::Deserialize;

#[derive(Deserialize)]
pub struct Modes {
    pub modes: Vec<Vec<f64>>,
    pub variance_fraction: Vec<f64>,
}

impl Modes {
    fn line(mode: &[f64]) -> impl Iterator<Item = (f64, f64)> + '_ {
        let last = mode.len().saturating_sub(1).max(1) as f64;
        mode.iter()
            .enumerate()
            .map(move |(j, v)| (j as f64 / last, *v))
    }
}

impl Figure for Modes {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
        let ymax = super::abs_max(&self.modes.concat()).max(1e-9) * 1.15;
        let axes = Axes {
            title: "Curvature modes",
            x_label: "s / L (head → tail)",
            y_label: "mode value (κλs per unit w)",
            x: 0.0..1.0,
            y: -ymax..ymax,
            equal: false,
            grid: true,
        };
        let mut legend = Legend::default();
        for (i, _) in self.modes.iter().enumerate() {
            let share = self.variance_fraction.get(i).copied().unwrap_or(f64::NAN);
            legend.push(
                format!("v{} ({:.1}%)", i + 1, 100.0 * share),
                Swatch::Line(series(i)),
            );
        }
        let marks = |plane: &_| {
            let mut m = Marks::default();
            for mode in &self.modes {
                m.line(plane, Self::line(mode));
            }
            m
        };
        curves(pen, &axes, &legend, marks, |plane| {
            for (i, mode) in self.modes.iter().enumerate() {
                let pts = Self::line(mode).map(|p| plane.at(p));
                pen.path(pts, pen.stroke(series(i), 2.0))?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::svg;
    use super::super::testing::{paths, texts};
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test(unsupported = test)]
    fn one_line_per_mode_and_its_share_in_the_legend() {
        let m = Modes {
            modes: vec![vec![0.0, 1.0, 0.0], vec![1.0, 0.0, -1.0]],
            variance_fraction: vec![0.6, 0.4],
        };
        let out = svg(&m, 400, 300).unwrap();
        let three = paths(&out).iter().filter(|p| p.points.len() == 3).count();
        assert_eq!(three, 2, "one 3-point line per mode");
        assert!(texts(&out).iter().any(|t| t.text == "v1 (60.0%)"));
    }
}
