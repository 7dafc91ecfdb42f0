//! One frame of the body animation (the `animation` export): the backbone at step n in the
//! world (BL, equal aspect), the path of the body-frame origin traced up to n (the whole
//! cycle faint), the starting posture as a ghost and, where the model has contact
//! (sidewinding), the nodes on the ground drawn dark and thick and those lifted light.
//! Layout: `positions[(n * nodes + k) * 2 + {0, 1}]`, `contact[n * nodes + k]`,
//! `poses[n * 3 + {0, 1, 2}]`.

use super::axes::Axes;
use super::chart::curves;
use super::legend::{Legend, Marks, Swatch};
use super::palette::{BLACK, BLUE, RED};
use super::pen::Pen;
use super::{bad_input, finite_extent, Figure, Placed};
use crate::error::Result;
use plotters::prelude::*;

pub struct BodyFrame {
    pub nodes: usize,
    pub positions: Vec<f64>,
    pub contact: Vec<f64>,
    pub poses: Vec<f64>,
    pub step: usize,
}

impl BodyFrame {
    fn frames(&self) -> usize {
        self.poses.len() / 3
    }

    fn check(&self) -> Result<()> {
        let n = self.frames();
        if self.nodes < 2
            || n < 2
            || self.positions.len() != n * self.nodes * 2
            || self.contact.len() != n * self.nodes
        {
            return Err(bad_input(
                "animation arrays do not match (steps + 1) frames of `nodes` nodes",
            ));
        }
        if self.step >= n {
            return Err(bad_input(format!("step must be < {n}, got {}", self.step)));
        }
        Ok(())
    }

    fn node(&self, n: usize, k: usize) -> (f64, f64) {
        let i = (n * self.nodes + k) * 2;
        (self.positions[i], self.positions[i + 1])
    }

    fn origin(&self, n: usize) -> (f64, f64) {
        (self.poses[3 * n], self.poses[3 * n + 1])
    }

    /// The extent of every position of the cycle, padded by 5 % on each side.
    fn view(&self) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        let span = |first: usize| {
            let (a, b) = finite_extent(self.positions.iter().skip(first).step_by(2).copied())
                .unwrap_or((-1.0, 1.0));
            let pad = ((b - a) * 0.05).max(1e-3);
            a - pad..b + pad
        };
        (span(0), span(1))
    }
}

impl Figure for BodyFrame {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
        self.check()?;
        let (x, y) = self.view();
        let title = format!(
            "Body through one cycle: step {} of {}",
            self.step,
            self.frames() - 1
        );
        let axes = Axes {
            title: &title,
            x_label: "x (BL)",
            y_label: "y (BL)",
            x,
            y,
            equal: true,
            grid: true,
        };
        let n = self.step;
        let contact = &self.contact[n * self.nodes..(n + 1) * self.nodes];
        let lifted = contact.iter().any(|&c| c < 1.0);
        let mut legend = Legend::default();
        legend.push("body-frame origin", Swatch::Line(BLUE));
        legend.push("head", Swatch::Dot(BLACK));
        if lifted {
            legend.push("on the ground (c ≥ ½)", Swatch::Line(RED));
        }
        let marks = |plane: &_| {
            let mut m = Marks::default();
            m.line(plane, (0..self.frames()).map(|k| self.origin(k)));
            m.line(plane, (0..self.nodes).map(|k| self.node(0, k)));
            m.line(plane, (0..self.nodes).map(|k| self.node(n, k)));
            m
        };
        curves(pen, &axes, &legend, marks, |plane| {
            let whole = (0..self.frames()).map(|k| plane.at(self.origin(k)));
            pen.path(whole, pen.stroke(BLUE.mix(0.3), 1.0))?;
            let traced = (0..=n).map(|k| plane.at(self.origin(k)));
            pen.path(traced, pen.stroke(BLUE, 2.0))?;
            let ghost = (0..self.nodes).map(|k| plane.at(self.node(0, k)));
            pen.path(ghost, pen.stroke(BLACK.mix(0.2), 3.0))?;
            for k in 1..self.nodes {
                let on = 0.5 * (contact[k - 1] + contact[k]);
                let style = if !lifted {
                    pen.stroke(BLACK, 4.0)
                } else if on >= 0.5 {
                    pen.stroke(RED, 5.0)
                } else {
                    pen.stroke(RED.mix(0.3), 2.0)
                };
                pen.path(
                    [plane.at(self.node(n, k - 1)), plane.at(self.node(n, k))],
                    style,
                )?;
            }
            pen.circle(plane.at(self.node(n, 0)), 5.0, BLACK.filled())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::svg_placed;
    use super::super::testing::texts;
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    /// A straight body of 5 nodes along x sliding in y: frame n at y = n / 10.
    fn frame(step: usize, contact: f64) -> BodyFrame {
        let (nodes, frames) = (5, 4);
        let positions = (0..frames)
            .flat_map(|n| (0..nodes).flat_map(move |k| [k as f64 * 0.25, n as f64 / 10.0]))
            .collect();
        let poses = (0..frames)
            .flat_map(|n| [0.5, n as f64 / 10.0, 0.0])
            .collect();
        BodyFrame {
            nodes,
            positions,
            contact: vec![contact; nodes * frames],
            poses,
            step,
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn world_axes_have_equal_scales_and_a_step_past_the_cycle_is_refused() {
        let (out, placed) = svg_placed(&frame(2, 1.0), 500, 400).unwrap();
        let sx = placed.width / (placed.x[1] - placed.x[0]);
        let sy = placed.height / (placed.y[1] - placed.y[0]);
        assert!((sx / sy - 1.0).abs() < 1e-9, "{sx} vs {sy}");
        assert!(!texts(&out)
            .iter()
            .any(|t| t.text.starts_with("on the ground")));
        assert!(svg_placed(&frame(4, 1.0), 300, 300).is_err());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn partial_contact_is_named_in_the_legend() {
        let (out, _) = svg_placed(&frame(1, 0.5), 500, 400).unwrap();
        assert!(texts(&out)
            .iter()
            .any(|t| t.text.starts_with("on the ground")));
    }
}
