//! Export for the body animation: the backbone's world positions through one gait cycle
//! along the direct RFT trajectory (main text Eq. "ġ = R(θ) ξ", integrated by
//! [`crate::physics::simulate`]): node k of the posture at shape α(t_n) (in the body frame,
//! [`crate::physics::model::Swimmer::posture`]) placed by the world pose g(t_n),
//! x_world = g · x_body. Lengths in BL, angles in rad, t_n = n T / steps.

use super::physics::keys;
use super::{from_js, js_error, to_js};
use crate::analysis::predict::{Displacement, PredictParams};
use crate::physics::simulate::simulate;
use crate::physics::solve::SolverStats;
use crate::physics::ModelParams;
use crate::se2::compose;
use crate::shape::gait::{Circle, Gait};
use js_sys::{Float64Array, Object, Reflect};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

#[derive(Deserialize)]
#[serde(default)]
struct AnimationParams {
    #[serde(flatten)]
    model: ModelParams,
    amplitude: f64,
    offset: f64,
    steps: usize,
}

impl Default for AnimationParams {
    fn default() -> Self {
        let p = PredictParams::default();
        AnimationParams {
            model: p.model,
            amplitude: p.amplitude,
            offset: p.offset,
            steps: p.options.steps,
        }
    }
}

/// World positions of the nodes, contact weights and poses at every step.
pub(crate) struct Frames {
    pub nodes: usize,
    /// `[step][node][x, y]`, (steps + 1) × nodes × 2.
    pub positions: Vec<f64>,
    /// `[step][node]` contact weight c(s) ∈ [0, 1] (1 everywhere without a contact model).
    pub contact: Vec<f64>,
    /// `[step][x, y, θ]` pose of the body frame.
    pub poses: Vec<f64>,
    pub net: [f64; 3],
    pub stats: SolverStats,
}

/// Simulates one cycle of the circle gait and places the posture at every step.
pub(crate) fn frames(
    model: &ModelParams,
    amplitude: f64,
    offset: f64,
    steps: usize,
) -> crate::Result<Frames> {
    let swimmer = model.build()?;
    let gait = Circle::new(amplitude, offset)?;
    let mut stats = SolverStats::default();
    let trajectory = simulate(&swimmer, &gait, steps, &mut stats)?;
    let h = gait.period() / steps as f64;
    let (mut positions, mut contact, mut poses) = (Vec::new(), Vec::new(), Vec::new());
    let mut nodes = 0;
    for (n, g) in trajectory.poses.iter().enumerate() {
        let alpha = gait.shape(n as f64 * h);
        let posture = swimmer.posture(alpha)?;
        nodes = posture.pos.len();
        for p in &posture.pos {
            let w = compose(*g, [p[0], p[1], 0.0]);
            positions.extend([w[0], w[1]]);
        }
        contact.extend(swimmer.contact(alpha, &posture)?.iter().map(|c| c.contact));
        poses.extend(g);
    }
    Ok(Frames {
        nodes,
        positions,
        contact,
        poses,
        net: trajectory.net,
        stats,
    })
}

fn set(obj: &Object, key: &str, value: &JsValue) -> Result<(), JsError> {
    Reflect::set(obj, &key.into(), value)
        .map(|_| ())
        .map_err(|_| JsError::new("internal error: cannot build the result object"))
}

/// `animation({..model, amplitude, offset, steps})` → `{steps, nodes, positions, contact,
/// poses, net, solver}`: `positions` is `Float64Array((steps + 1) * nodes * 2)` row-major
/// `[step][node][x, y]` (world, BL, head = node 0); `contact` is `Float64Array((steps + 1) *
/// nodes)` `[step][node]` contact weights c(s) ∈ [0, 1]; `poses` is `Float64Array((steps + 1)
/// * 3)` `[step][x, y, θ]` of the body frame, starting at the identity; `net = {dx, dy,
/// dtheta, bl}` is the pose after one cycle (the direct RFT Δ of `predict` in frames mean and
/// head; for frame mpc the poses are of the mean frame: `Analysis.in_frame` re-expresses them,
/// [`crate::geometry::frame_change::trajectory_in_frame`]).
#[wasm_bindgen]
pub fn animation(params: JsValue) -> Result<JsValue, JsError> {
    let p: AnimationParams = from_js(params, &keys(&["amplitude", "offset", "steps"]))?;
    let f = frames(&p.model, p.amplitude, p.offset, p.steps).map_err(js_error)?;
    let obj = Object::new();
    set(&obj, "steps", &JsValue::from(p.steps as u32))?;
    set(&obj, "nodes", &JsValue::from(f.nodes as u32))?;
    set(
        &obj,
        "positions",
        &Float64Array::from(f.positions.as_slice()),
    )?;
    set(&obj, "contact", &Float64Array::from(f.contact.as_slice()))?;
    set(&obj, "poses", &Float64Array::from(f.poses.as_slice()))?;
    set(&obj, "net", &to_js(&Displacement::from(f.net))?)?;
    set(&obj, "solver", &to_js(&f.stats)?)?;
    Ok(obj.into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::predict::predict;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test]
    fn the_last_frame_sits_at_the_direct_rft_net_pose() {
        let model = ModelParams {
            drag_ratio: Some(2.0),
            ..Default::default()
        };
        let f = frames(&model, 6.0, 0.0, 100).unwrap();
        let options = crate::analysis::options::AnalysisOptions {
            grid: 11,
            steps: 100,
            ..Default::default()
        };
        let p = predict(&PredictParams {
            model,
            options,
            ..Default::default()
        })
        .unwrap();
        // Same integrator, same steps: the net pose is the predict rft result to rounding.
        assert!(
            (f.net[0] - p.rft.dx).abs() < 1e-12 && (f.net[1] - p.rft.dy).abs() < 1e-12,
            "{:?} {:?}",
            f.net,
            p.rft
        );
        let last = &f.poses[f.poses.len() - 3..];
        assert_eq!(last, &f.net);
        assert_eq!(f.positions.len(), 101 * f.nodes * 2);
        assert_eq!(f.contact.len(), 101 * f.nodes);
        // Without a contact model every node is in full contact.
        assert!(f.contact.iter().all(|&c| c == 1.0));
    }
}
