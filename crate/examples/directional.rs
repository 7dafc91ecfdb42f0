//! The measurement that chooses the directional connection's representation and K
//! (`crate/src/physics/directional.rs`): for every preset at its animal's amplitude, the line
//! integral of the sampled directional field along the gait against the body-velocity integral
//! with the true ξ (relative vector error |Δ(dx, dy)| / bl), for K solved directions and each
//! representation, and the solves per node against the linear connection's sampling.
//! `cargo run -p geophase --example directional -- [grid] [K,K,...] [preset,...]`
//! (defaults 31, 8,12,16,24,32, every preset). Prints one markdown table.

use geophase::analysis::{
    body_velocity_integral, directional_integral, SampledModel, RANGE_MARGIN,
};
use geophase::geometry::MpcParams;
use geophase::physics::{presets, DirectionalField, ModelParams, Representation, SolverStats};
use geophase::shape::{Circle, Grid};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let m: usize = args.first().map_or(31, |a| a.parse().expect("grid"));
    let ks: Vec<usize> = args.get(1).map_or(vec![8, 12, 16, 24, 32], |a| {
        a.split(',').map(|k| k.parse().expect("K")).collect()
    });
    let names: Vec<String> = match args.get(2) {
        Some(a) => a.split(',').map(String::from).collect(),
        None => presets().iter().map(|p| p.name.to_string()).collect(),
    };
    let reps = [Representation::PiecewiseLinear, Representation::LocalCubic];
    let mut head = vec!["preset".to_string(), "linear fit".to_string()];
    for k in &ks {
        head.push(format!("K = {k} linear / cubic (solves ×)"));
    }
    println!("| {} |", head.join(" | "));
    println!(
        "|{}|",
        head.iter().map(|_| "---").collect::<Vec<_>>().join("|")
    );
    for name in names {
        let preset = presets().iter().find(|p| p.name == name).expect("preset");
        let params = ModelParams {
            preset: Some(name.clone()),
            ..Default::default()
        };
        let grid = Grid::symmetric(RANGE_MARGIN * preset.amplitude, m).expect("grid");
        let model = SampledModel::new(&params, grid, &MpcParams::default()).expect("model");
        let gait = Circle::new(preset.amplitude, 0.0).expect("gait");
        let mut st = SolverStats::default();
        let bvi = body_velocity_integral(&model, &gait, 200, &mut st).expect("bvi");
        let err = |d: [f64; 3]| 100.0 * (d[0] - bvi[0]).hypot(d[1] - bvi[1]) / bvi[0].hypot(bvi[1]);
        let line = geophase::geometry::line_integral(model.connection(), &gait).expect("line");
        let mut row = vec![name.clone(), format!("{:.1}%", err(line))];
        for &k in &ks {
            let mut field =
                DirectionalField::sample(&model.swimmer, grid, k, reps[0]).expect("field");
            let ratio = field.stats.solves as f64 / model.stats.solves as f64;
            let mut cells = Vec::new();
            for rep in reps {
                field = field.with_representation(rep);
                let masked = format!("masked ({} of {} nodes)", field.failed.len(), m * m);
                cells.push(
                    directional_integral(&model, &field, &gait, 200)
                        .map(err)
                        .map_or(masked, |e| format!("{e:.1}%")),
                );
            }
            row.push(format!("{} ({ratio:.1})", cells.join(" / ")));
        }
        println!("| {} |", row.join(" | "));
    }
}
