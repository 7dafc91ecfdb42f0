//! The native half of `scripts/bench-ratio.mjs`: samples the rows of a grid that the page's
//! workers sample (`mirror::sampled_rows`, with their ambiguity probes), as the wasm's
//! `connection_rows` does, and prints the wall time of each of `calls` calls in ms.
//! `cargo run --release -p geophase --example rows -- granular-subsurface 41 8 3`
//! (substrate, grid size, range, calls). Release builds use LTO, as the wasm does.

use geophase::physics::{mirror, ConnectionField, ModelParams, SolverStats};
use geophase::shape::Grid;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, default: &str| args.get(i).cloned().unwrap_or_else(|| default.to_string());
    let params: ModelParams = serde_json::from_str(&format!(
        "{{\"substrate\": \"{}\"}}",
        arg(0, "granular-subsurface")
    ))
    .expect("substrate");
    let (m, range, calls): (usize, f64, usize) = (
        arg(1, "41").parse().expect("grid"),
        arg(2, "8").parse().expect("range"),
        arg(3, "3").parse().expect("calls"),
    );
    let swimmer = params.build().expect("model");
    let grid = Grid::symmetric(range, m).expect("grid");
    let rows = mirror::sampled_rows(&swimmer, m);
    let times: Vec<String> = (0..calls)
        .map(|_| {
            let t = Instant::now();
            let mut stats = SolverStats::default();
            ConnectionField::sample_rows(&swimmer, &grid, rows.clone(), &mut stats, &mut |_, _| {})
                .expect("rows");
            format!("{:.1}", t.elapsed().as_secs_f64() * 1e3)
        })
        .collect();
    println!("{}", times.join(" "));
}
