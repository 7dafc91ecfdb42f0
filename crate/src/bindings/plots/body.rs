//! One frame of the body animation (the `animation` export): the backbone at step n in the
//! world (BL, equal scales on both axes), the path of the body-frame origin traced up to n
//! (the whole cycle faint), the starting posture as a ghost and, where the model has contact
//! (sidewinding), the nodes on the ground drawn dark and thick and those lifted light.
//! Layout: `positions[(n * nodes + k) * 2 + {0, 1}]`, `contact[n * nodes + k]`, `poses[n * 3 + {0, 1, 2}]`.

use super::{bad_input, chart, drawn, get_array, Axes, Plot, Scale, PALETTE};
use crate::error::Result;
use js_sys::Reflect;
use plotters::coord::Shift;
use plotters::prelude::*;
use wasm_bindgen::prelude::*;

pub(crate) struct BodyFrame {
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

    /// A square-celled view of every position of the cycle, fitted to `w` × `h` pixels.
    fn view(&self, w: f64, h: f64) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        let span = |first: usize| {
            let it = self
                .positions
                .iter()
                .skip(first)
                .step_by(2)
                .filter(|v| v.is_finite());
            let (a, b) = it.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(*v), b.max(*v))
            });
            if a.is_finite() {
                (a, b)
            } else {
                (-1.0, 1.0)
            }
        };
        let ((x0, x1), (y0, y1)) = (span(0), span(1));
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let per_px = ((x1 - x0) / w).max((y1 - y0) / h).max(1e-9) * 1.1;
        (
            cx - per_px * w / 2.0..cx + per_px * w / 2.0,
            cy - per_px * h / 2.0..cy + per_px * h / 2.0,
        )
    }
}

impl Plot for BodyFrame {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, s: Scale) -> Result<()> {
        self.check()?;
        let (w, h) = root.dim_in_pixel();
        // Plot area after margins and label areas (see `chart`).
        let (pw, ph) = (
            (w as f64 - s.0 * 70.0).max(10.0),
            (h as f64 - s.0 * 76.0).max(10.0),
        );
        let (xr, yr) = self.view(pw, ph);
        let title = format!(
            "Body through one cycle: step {} of {}",
            self.step,
            self.frames() - 1
        );
        let axes = Axes {
            title: &title,
            x_desc: "x (BL)",
            y_desc: "y (BL)",
            y_area: 44.0,
        };
        let mut c = chart(root, s, &axes, xr, yr, true)?;
        let origin = |n: usize| (self.poses[3 * n], self.poses[3 * n + 1]);
        let whole: Vec<(f64, f64)> = (0..self.frames()).map(origin).collect();
        c.draw_series(LineSeries::new(
            whole,
            PALETTE[0].mix(0.3).stroke_width(s.px(1.0)),
        ))
        .map_err(drawn)?;
        let traced: Vec<(f64, f64)> = (0..=self.step).map(origin).collect();
        c.draw_series(LineSeries::new(traced, PALETTE[0].stroke_width(s.px(2.0))))
            .map_err(drawn)?
            .label("body-frame origin")
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], PALETTE[0].stroke_width(3))
            });
        let ghost: Vec<(f64, f64)> = (0..self.nodes).map(|k| self.node(0, k)).collect();
        c.draw_series(LineSeries::new(
            ghost,
            BLACK.mix(0.2).stroke_width(s.px(3.0)),
        ))
        .map_err(drawn)?;
        let n = self.step;
        let lifted = self.contact[n * self.nodes..(n + 1) * self.nodes]
            .iter()
            .any(|&c| c < 1.0);
        let segments = (1..self.nodes).map(|k| {
            let on =
                0.5 * (self.contact[n * self.nodes + k - 1] + self.contact[n * self.nodes + k]);
            let style = if !lifted {
                BLACK.stroke_width(s.px(4.0))
            } else if on >= 0.5 {
                PALETTE[1].stroke_width(s.px(5.0))
            } else {
                PALETTE[1].mix(0.3).stroke_width(s.px(2.0))
            };
            PathElement::new(vec![self.node(n, k - 1), self.node(n, k)], style)
        });
        c.draw_series(segments).map_err(drawn)?;
        c.draw_series(std::iter::once(Circle::new(
            self.node(n, 0),
            s.px(5.0),
            BLACK.filled(),
        )))
        .map_err(drawn)?
        .label("head")
        .legend(|(x, y)| Circle::new((x + 8, y), 4, BLACK.filled()));
        if lifted {
            let red = PALETTE[1];
            c.draw_series(std::iter::empty::<Circle<(f64, f64), u32>>())
                .map_err(drawn)?
                .label("on the ground (c ≥ ½)")
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], red.stroke_width(5))
                });
        }
        super::legend(&mut c, s, SeriesLabelPosition::UpperLeft)
    }
}

fn get_u32(obj: &JsValue, key: &str) -> std::result::Result<usize, JsError> {
    Reflect::get(obj, &key.into())
        .ok()
        .and_then(|v| v.as_f64())
        .filter(|v| v.is_finite() && *v >= 0.0 && v.fract() == 0.0)
        .map(|v| v as usize)
        .ok_or_else(|| {
            JsError::new(&format!(
                "invalid parameter `plot input`: `{key}` must be a whole number"
            ))
        })
}

/// `plot_body(target, animation, step)`: frame `step` (0..=steps) of an `animation` result.
#[wasm_bindgen]
pub fn plot_body(
    target: JsValue,
    animation: JsValue,
    step: u32,
) -> std::result::Result<JsValue, JsError> {
    let frame = BodyFrame {
        nodes: get_u32(&animation, "nodes")?,
        positions: get_array(&animation, "positions")?,
        contact: get_array(&animation, "contact")?,
        poses: get_array(&animation, "poses")?,
        step: step as usize,
    };
    super::render(target, &frame)
}

#[cfg(test)]
mod tests {
    use super::super::{
        svg,
        testing::{count, has_dom},
    };
    use super::*;
    use crate::bindings::animation::frames;
    use crate::physics::ModelParams;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test]
    fn sidewinding_frames_show_the_contact_pattern() {
        if !has_dom() {
            return;
        }
        let model = ModelParams {
            substrate: Some(crate::physics::Substrate::Sidewinding),
            ..Default::default()
        };
        let f = frames(&model, 6.0, 0.0, 20).unwrap();
        let frame = BodyFrame {
            nodes: f.nodes,
            positions: f.positions,
            contact: f.contact,
            poses: f.poses,
            step: 5,
        };
        let out = svg(&frame, 500, 400).unwrap();
        assert!(
            out.contains("on the ground"),
            "sidewinding lifts part of the body"
        );
        assert!(count(&out, "polyline") > f.nodes);
    }

    #[wasm_bindgen_test]
    fn a_step_past_the_cycle_is_refused() {
        if !has_dom() {
            return;
        }
        let f = frames(&ModelParams::default(), 6.0, 0.0, 8).unwrap();
        let frame = BodyFrame {
            nodes: f.nodes,
            positions: f.positions,
            contact: f.contact,
            poses: f.poses,
            step: 9,
        };
        assert!(svg(&frame, 300, 300).is_err());
    }
}
