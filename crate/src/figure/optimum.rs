//! The gait optimiser's result over the height function of its objective component: the
//! optimal Fourier gait (its closed path in (w1, w2)), the best centred circle and the
//! animal's circle (both the core's [`Circle`]), each labelled with its geometric value ∬ dA_c
//! (BL or rad per cycle), so that the plot says how far from the optimum the animal is.

use super::chart::{map, Map};
use super::colorbar::Colorbar;
use super::field::Field;
use super::height::{unit, GaitSpec};
use super::legend::{Legend, Swatch};
use super::palette::{diverging, BLACK, GREEN, PURPLE};
use super::pen::Pen;
use super::{bad_input, gait_path, Figure, Placed};
use crate::error::Result;
use crate::shape::gait::Circle;
use plotters::prelude::DrawingBackend;
use serde::Deserialize;

#[derive(Deserialize)]
pub struct CircleScore {
    pub amplitude: f64,
    pub value: f64,
}

#[derive(Deserialize)]
pub struct Scored {
    pub value: f64,
}

#[derive(Deserialize)]
pub struct Optimization {
    pub objective: String,
    pub optimum: Scored,
    pub path: Vec<[f64; 2]>,
    pub best_circle: CircleScore,
    pub animal_value: f64,
    pub animal_fraction: f64,
}

pub struct OptimumFigure {
    pub field: Field,
    pub result: Optimization,
    pub gait: GaitSpec,
    pub quiver: Option<(Vec<f64>, Vec<f64>)>,
}

impl Figure for OptimumFigure {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
        let r = &self.result;
        if !["x", "y", "theta"].contains(&r.objective.as_str()) {
            return Err(bad_input(format!(
                "objective must be x, y or theta, got `{}`",
                r.objective
            )));
        }
        let best = Circle::new(r.best_circle.amplitude, 0.0)
            .map_err(|e| bad_input(format!("best circle: {e}")))?;
        let animal = self.gait.circle()?;
        let mut path: Vec<(f64, f64)> = r.path.iter().map(|p| (p[0], p[1])).collect();
        if let Some(&first) = path.first() {
            path.push(first);
        }
        let series = [
            (path, BLACK, format!("optimum: {:.4}", r.optimum.value)),
            (
                gait_path(&best),
                GREEN,
                format!(
                    "best circle κmλs {:.2}: {:.4}",
                    r.best_circle.amplitude, r.best_circle.value
                ),
            ),
            (
                gait_path(&animal),
                PURPLE,
                format!(
                    "animal's gait: {:.4} ({:.0}% of optimum)",
                    r.animal_value,
                    100.0 * r.animal_fraction
                ),
            ),
        ];
        let mut legend = Legend::default();
        for (_, color, label) in &series {
            legend.push(label.clone(), Swatch::Line(*color));
        }
        let vmax = self.field.vmax();
        let color = |v: f64| diverging(v, vmax);
        let title = format!(
            "Optimal gait for Δ{}",
            if r.objective == "theta" {
                "θ"
            } else {
                &r.objective
            }
        );
        let m = Map {
            title: &title,
            range: self.field.extent(),
            bar: Colorbar {
                lo: -vmax,
                hi: vmax,
                unit: unit(&r.objective),
                color: &color,
            },
            legend: &legend,
        };
        map(pen, &m, |plane| {
            self.field.draw(pen, plane, vmax)?;
            if let Some((u, v)) = &self.quiver {
                self.field.draw_quiver(pen, plane, u, v)?;
            }
            for (pts, color, _) in &series {
                pen.path(pts.iter().map(|&p| plane.at(p)), pen.stroke(*color, 2.5))?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::svg_placed;
    use super::super::testing::{paths, texts};
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test(unsupported = test)]
    fn three_gaits_on_the_map_and_their_legend_below_it() {
        let m = 11;
        let axis: Vec<f64> = (0..m).map(|i| -5.0 + i as f64).collect();
        let values = (0..m * m).map(|k| (k % m) as f64 - 5.0).collect();
        let f = OptimumFigure {
            field: Field::new(axis, values).unwrap(),
            result: Optimization {
                objective: "x".into(),
                optimum: Scored { value: 0.2 },
                path: (0..40)
                    .map(|k| {
                        let t = std::f64::consts::TAU * k as f64 / 40.0;
                        [4.0 * t.sin(), 3.0 * t.cos()]
                    })
                    .collect(),
                best_circle: CircleScore {
                    amplitude: 3.5,
                    value: 0.15,
                },
                animal_value: 0.1,
                animal_fraction: 0.5,
            },
            gait: GaitSpec {
                amplitude: 2.0,
                offset: 0.0,
            },
            quiver: None,
        };
        let (out, placed) = svg_placed(&f, 600, 450).unwrap();
        // 2.5 px strokes round to 3 backend px; the legend's swatches have two points.
        let wide = paths(&out)
            .into_iter()
            .filter(|p| p.width == 3.0 && p.points.len() > 2)
            .count();
        assert_eq!(wide, 3, "optimum, best circle, animal");
        let bottom = placed.top + placed.height;
        for label in [
            "optimum: 0.2000",
            "best circle κmλs 3.50: 0.1500",
            "animal's gait: 0.1000 (50% of optimum)",
        ] {
            let t = texts(&out)
                .into_iter()
                .find(|t| t.text == label)
                .expect(label);
            assert!(t.y > bottom, "{label} below the map");
        }
    }
}
