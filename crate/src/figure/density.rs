//! The loaded data in shape space: the density of (w1, w2) over all used frames (a histogram
//! normalised so that Σ density × cell area = 1, in 1/w²), each trial's trajectory over it
//! coloured by time (start dark, end bright), and the fitted template circle (mean x_c, y_c
//! and κ_mλ_s over cycles, SI "Gait template", drawn as the core's [`Ellipse`] with equal
//! semi-axes). Inputs from `pca` with `include_density`, `include_projections` and
//! `include_template`.

use super::chart::{map, Map};
use super::colorbar::Colorbar;
use super::field::cell;
use super::legend::{Legend, Swatch};
use super::palette::{sequential, time, GREEN, WHITE};
use super::pen::Pen;
use super::{bad_input, gait_path, Figure, Placed};
use crate::error::Result;
use crate::shape::gait::Ellipse;
use plotters::prelude::*;
use serde::Deserialize;

#[derive(Deserialize)]
pub struct Density {
    pub w1: Vec<f64>,
    pub w2: Vec<f64>,
    pub density: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
pub struct Projection {
    pub w: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
pub struct Mean {
    pub mean: f64,
}

#[derive(Deserialize)]
pub struct Template {
    pub radius: Mean,
    pub x_c: Mean,
    pub y_c: Mean,
}

#[derive(Deserialize)]
pub struct ShapeSpace {
    pub density: Density,
    #[serde(default)]
    pub projections: Vec<Projection>,
    #[serde(default)]
    pub template: Option<Template>,
}

impl Figure for ShapeSpace {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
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
        let shade = |v: f64| sequential(0.15 + 0.85 * v / dmax);
        let template = match &self.template {
            Some(t) => Some((
                Ellipse::new([t.x_c.mean, t.y_c.mean], t.radius.mean, t.radius.mean, 0.0)
                    .map_err(|e| bad_input(format!("template: {e}")))?,
                t.radius.mean,
            )),
            None => None,
        };
        let mut legend = Legend::default();
        if let Some((_, r)) = &template {
            legend.push(
                format!("template circle κmλs = {r:.2}"),
                Swatch::Line(GREEN),
            );
        }
        let chart = Map {
            title: "Shape space: density and trajectories",
            range: lo..hi,
            bar: Colorbar {
                lo: 0.0,
                hi: dmax,
                unit: "density (1/w²)",
                color: &shade,
            },
            legend: &legend,
        };
        map(pen, &chart, |plane| {
            for (i, row) in d.density.iter().enumerate() {
                for (j, &v) in row.iter().enumerate() {
                    let (a, b) = (d.w1[i], d.w2[j]);
                    let color = if v > 0.0 { shade(v) } else { WHITE };
                    let r = cell(
                        plane,
                        (a - h / 2.0, b - h / 2.0),
                        (a + h / 2.0, b + h / 2.0),
                    );
                    pen.rect(r, color.filled())?;
                }
            }
            for p in &self.projections {
                let pts: Vec<(f64, f64)> =
                    p.w.iter()
                        .filter(|w| w.len() >= 2 && w[0].is_finite() && w[1].is_finite())
                        .map(|w| (w[0], w[1]))
                        .collect();
                let last = pts.len().saturating_sub(1).max(1) as f64;
                for (k, w) in pts.windows(2).enumerate() {
                    let style = pen.stroke(time(0.9 * k as f64 / last), 1.0);
                    pen.path([plane.at(w[0]), plane.at(w[1])], style)?;
                }
            }
            if let Some((t, _)) = &template {
                let path = gait_path(t).into_iter().map(|p| plane.at(p));
                pen.path(path, pen.stroke(GREEN, 2.5))?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::svg_placed;
    use super::super::testing::{paths, rects_outlined, texts};
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    fn space(template: bool) -> ShapeSpace {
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
        ShapeSpace {
            density,
            projections: vec![Projection { w }],
            template: template.then_some(Template {
                radius: Mean { mean: 1.2 },
                x_c: Mean { mean: 0.1 },
                y_c: Mean { mean: -0.2 },
            }),
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn trajectories_draw_one_segment_per_frame_step() {
        let (out, _) = svg_placed(&space(false), 400, 300).unwrap();
        assert_eq!(
            // Two-point paths not black (the ticks are): the trajectory's segments.
            paths(&out)
                .iter()
                .filter(|p| p.points.len() == 2 && p.stroke != "#000000")
                .count(),
            10
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_template_is_a_round_circle_and_its_legend_outside_the_map() {
        let (out, placed) = svg_placed(&space(true), 500, 400).unwrap();
        let circle = paths(&out)
            .into_iter()
            .find(|p| p.points.len() == 201)
            .expect("the template circle");
        let xs = circle.points.iter().map(|p| p.0);
        let ys = circle.points.iter().map(|p| p.1);
        let w = xs.clone().fold(f64::MIN, f64::max) - xs.fold(f64::MAX, f64::min);
        let h = ys.clone().fold(f64::MIN, f64::max) - ys.fold(f64::MAX, f64::min);
        // Drawn width / height of a circle: 1 to within 2 % (pixel rounding on ~100 px).
        assert!((w / h - 1.0).abs() < 0.02, "{w} × {h}");
        let label = texts(&out)
            .into_iter()
            .find(|t| t.text.starts_with("template circle"))
            .unwrap();
        assert!(
            label.y > placed.top + placed.height,
            "legend below the map: {label:?}"
        );
        assert!(rects_outlined(&out).len() >= 2);
    }
}
