//! A height function (SI "Geometric formulation": dA_c = ∂A_c,w2/∂w1 − ∂A_c,w1/∂w2, or a
//! related field over (w1, w2)) as filled contours with isolines and a colour bar, the
//! serpenoid gait on top (the core's [`Circle`], with a dot at its phase 0), crosses on the
//! ambiguous nodes (the force balance has another solution there), and optionally the
//! connection row (A_c,w1, A_c,w2) as a quiver. Units: x, y in BL per unit (w1, w2) area,
//! θ in rad per unit area.

use super::chart::{map, Map};
use super::colorbar::Colorbar;
use super::field::Field;
use super::legend::Legend;
use super::palette::{diverging, BLACK};
use super::pen::Pen;
use super::{bad_input, gait_path, Figure, Placed};
use crate::error::Result;
use crate::shape::gait::{Circle, Gait};
use plotters::prelude::*;
use serde::Deserialize;

/// A serpenoid circle: κ_mλ_s and the offset x_c.
#[derive(Deserialize, Clone, Copy, Debug)]
pub struct GaitSpec {
    pub amplitude: f64,
    #[serde(default)]
    pub offset: f64,
}

impl GaitSpec {
    /// The core's gait of this spec (refused as plot input if not a circle).
    pub fn circle(&self) -> Result<Circle> {
        Circle::new(self.amplitude, self.offset).map_err(|e| bad_input(format!("gait: {e}")))
    }
}

/// The colour-bar unit of a component (`x`, `y` or `theta`).
pub fn unit(component: &str) -> &'static str {
    if component == "theta" {
        "rad / w²"
    } else {
        "BL / w²"
    }
}

pub struct HeightFigure {
    pub field: Field,
    pub quiver: Option<(Vec<f64>, Vec<f64>)>,
    /// Nodes [w1, w2] where the force balance has another solution than the one the field
    /// follows (`height.ambiguous_nodes`), marked with a cross.
    pub ambiguous: Vec<[f64; 2]>,
    /// `None`: no gait (the page draws its own gait overlay).
    pub gait: Option<GaitSpec>,
    pub title: String,
    pub unit: &'static str,
}

impl Figure for HeightFigure {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
        let gait = self.gait.map(|g| g.circle()).transpose()?;
        let vmax = self.field.vmax();
        let color = |v: f64| diverging(v, vmax);
        let m = Map {
            title: &self.title,
            range: self.field.extent(),
            bar: Colorbar {
                lo: -vmax,
                hi: vmax,
                unit: self.unit,
                color: &color,
            },
            legend: &Legend::default(),
        };
        map(pen, &m, |plane| {
            self.field.draw(pen, plane, vmax)?;
            if let Some((u, v)) = &self.quiver {
                self.field.draw_quiver(pen, plane, u, v)?;
            }
            // A cross over a third of the cell: visible on any grid, never hiding its
            // neighbours.
            let (d, cross) = (self.field.step() / 3.0, pen.stroke(BLACK.mix(0.8), 1.0));
            for &[a, b] in &self.ambiguous {
                pen.path([(a - d, b - d), (a + d, b + d)].map(|p| plane.at(p)), cross)?;
                pen.path([(a - d, b + d), (a + d, b - d)].map(|p| plane.at(p)), cross)?;
            }
            if let Some(g) = &gait {
                let path = gait_path(g);
                pen.path(path.iter().map(|&p| plane.at(p)), pen.stroke(BLACK, 2.0))?;
                let [a, b] = g.shape(0.0);
                pen.circle(plane.at((a, b)), 4.0, BLACK.filled())?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::{circles, count, paths, rects_filled, texts};
    use super::super::{svg, svg_placed};
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    fn figure(values: impl Fn(f64, f64) -> f64, m: usize, quiver: bool) -> HeightFigure {
        let axis: Vec<f64> = (0..m)
            .map(|i| -8.0 + 16.0 * i as f64 / (m - 1) as f64)
            .collect();
        let vals = (0..m * m)
            .map(|k| values(axis[k / m], axis[k % m]))
            .collect();
        let q = quiver.then(|| (vec![1.0; m * m], vec![0.5; m * m]));
        HeightFigure {
            field: Field::new(axis, vals).unwrap(),
            quiver: q,
            ambiguous: Vec::new(),
            gait: Some(GaitSpec {
                amplitude: 6.0,
                offset: 1.5,
            }),
            title: "t".into(),
            unit: "BL / w²",
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_gait_is_the_core_circle_drawn_round() {
        let f = figure(|a, b| a * b, 21, false);
        let (out, placed) = svg_placed(&f, 600, 400).unwrap();
        // The plot box spans −8.4..8.4 on both axes (grid plus half a cell), equal aspect.
        assert_eq!((placed.x, placed.y), ([-8.4, 8.4], [-8.4, 8.4]));
        let (sx, sy) = (placed.width / 16.8, placed.height / 16.8);
        assert!((sx / sy - 1.0).abs() < 0.02, "aspect {sx} / {sy}");
        // The gait: the black 2 px polyline with 201 points, every one on the core circle
        // (ρ = 6 − 1.5 around (1.5, 0)) to within the pixel rounding of the backend.
        let gait = paths(&out)
            .into_iter()
            .find(|p| p.stroke == "#000000" && p.width == 2.0 && p.points.len() == 201)
            .expect("the gait path");
        let to_data = |(x, y): (f64, f64)| {
            (
                placed.x[0] + (x - placed.left) / sx,
                placed.y[1] - (y - placed.top) / sy,
            )
        };
        let core = Circle::new(6.0, 1.5).unwrap();
        for (k, &p) in gait.points.iter().enumerate() {
            let (a, b) = to_data(p);
            let [ca, cb] = core.shape(std::f64::consts::TAU * k as f64 / 200.0);
            // Half a pixel of rounding on each axis, in data units.
            assert!(
                (a - ca).hypot(b - cb) < 0.75 / sx,
                "point {k}: ({a}, {b}) vs ({ca}, {cb})"
            );
        }
        let (w1, w2) = to_data(circles(&out)[0].0);
        assert!(
            (w1 - 1.5).abs() < 0.75 / sx && (w2 - 4.5).abs() < 0.75 / sx,
            "phase 0 at (x_c, ρ)"
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn colour_bar_labels_sit_right_of_the_bar_and_never_overlap() {
        let f = figure(|a, b| 0.013 * a * b, 21, false);
        let out = svg(&f, 600, 400).unwrap();
        // The bar: the rightmost column of 64 filled cells; its right edge.
        let cells = rects_filled(&out);
        let bar_right = cells.iter().map(|r| r.right).fold(0.0, f64::max);
        let bar_left = cells
            .iter()
            .filter(|r| (r.right - bar_right).abs() < 1.0)
            .map(|r| r.left)
            .fold(f64::INFINITY, f64::min);
        let labels: Vec<_> = texts(&out)
            .into_iter()
            .filter(|t| t.x > bar_left && t.text.parse::<f64>().is_ok())
            .collect();
        assert!(labels.len() >= 3, "{labels:?}");
        for t in &labels {
            assert!(
                t.x >= bar_right && t.anchor == "start",
                "{t:?} starts at the bar's right"
            );
        }
        for w in labels.windows(2) {
            assert!(
                (w[0].y - w[1].y).abs() >= 11.0 * 1.2,
                "{:?} and {:?}",
                w[0],
                w[1]
            );
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_gaussian_bump_gives_nested_filled_contours_and_isolines() {
        let out = svg(
            &figure(|a, b| (-(a * a + b * b) / 20.0).exp(), 21, false),
            500,
            400,
        )
        .unwrap();
        // Values in 0..1 of vmax 1 fill the upper 8 of 16 bands: at least 7 nested rings.
        assert!(count(&out, "polygon") >= 7, "{}", count(&out, "polygon"));
        assert!(count(&out, "polyline") >= 7);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn nan_nodes_are_masked_grey_and_the_rest_still_draws() {
        let f = figure(
            |a, b| if a > 4.0 && b > 4.0 { f64::NAN } else { a * b },
            17,
            false,
        );
        let out = svg(&f, 500, 400).unwrap();
        assert!(out.contains("#AAAAAA"), "masked cells missing");
        assert!(count(&out, "polygon") > 4);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_quiver_adds_two_paths_per_arrow_and_none_on_masked_nodes() {
        let lines = |quiver: bool, masked: bool| {
            let mut f = figure(|a, b| a - b, 15, quiver);
            if masked {
                for k in [0, 7, 200] {
                    f.field.values[k] = f64::NAN;
                }
            }
            count(&svg(&f, 500, 400).unwrap(), "polyline")
        };
        // 15 nodes per axis at stride 1: 225 arrows of two paths each, less the masked three.
        assert_eq!(lines(true, false) - lines(false, false), 2 * 225);
        assert_eq!(lines(true, true) - lines(false, true), 2 * (225 - 3));
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn ambiguous_nodes_are_crossed_and_a_bad_gait_is_refused() {
        let lines = |ambiguous: Vec<[f64; 2]>| {
            let mut f = figure(|a, b| a - b, 15, false);
            f.ambiguous = ambiguous;
            count(&svg(&f, 500, 400).unwrap(), "polyline")
        };
        // A cross is two strokes.
        assert_eq!(
            lines(vec![[0.0, 0.0], [2.0, -4.0], [-8.0, 8.0]]) - lines(Vec::new()),
            6
        );
        let mut f = figure(|a, b| a - b, 15, false);
        f.gait = Some(GaitSpec {
            amplitude: 2.0,
            offset: 3.0,
        });
        let e = svg(&f, 500, 400).unwrap_err().to_string();
        assert!(e.contains("gait") && e.contains("offset"), "{e}");
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_hole_is_cut_not_filled() {
        let ring = |r: f64, sense: f64| {
            (0..=8).map(move |k| {
                let t = sense * std::f64::consts::TAU * k as f64 / 8.0;
                geo_types::Coord {
                    x: r * t.cos(),
                    y: r * t.sin(),
                }
            })
        };
        let poly =
            geo_types::Polygon::new(ring(2.0, 1.0).collect(), vec![ring(1.0, -1.0).collect()]);
        let k = super::super::field::keyhole(&poly);
        // The exterior, the hole, back to the hole's start, back to the exterior's start.
        assert_eq!(
            k.len(),
            poly.exterior().0.len() + poly.interiors()[0].0.len() + 2
        );
        assert_eq!(
            k[poly.exterior().0.len()],
            (1.0, 0.0),
            "the cut enters the hole at its start"
        );
        assert_eq!(k[0], *k.last().unwrap());
    }
}
