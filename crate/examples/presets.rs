//! Prints the paper's presets next to the predictions at the animal's amplitude:
//! `cargo run --release --example presets -p geophase`.

use geophase::analysis::{predict, PredictParams};
use geophase::physics::ModelParams;

fn main() {
    for p in geophase::physics::presets() {
        let r = predict(&PredictParams {
            model: ModelParams {
                preset: Some(p.name.into()),
                ..Default::default()
            },
            amplitude: p.amplitude,
            ..Default::default()
        })
        .unwrap();
        println!(
            "{:24} amp {:4.1}  GM bl {:.3} (dx {:.3} dy {:.3})  RFT bl {:.3} (dx {:.3} dy {:.3} dth {:.3})  animal {:.2}±{:.2}  solves {} failures {}",
            p.name, p.amplitude, r.geometric.bl, r.geometric.dx, r.geometric.dy, r.rft.bl, r.rft.dx, r.rft.dy, r.rft.dtheta,
            p.displacement, p.displacement_sd, r.solver.solves, r.solver.failures
        );
    }
}
