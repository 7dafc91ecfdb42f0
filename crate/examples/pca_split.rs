//! Where the `pca` command's time goes, natively: reading the long CSV, choosing the smoothing,
//! resampling with curvature, and the pooled PCA, on the synthetic example (4 trials × frames/4, 100 raw
//! points per frame). `cargo run --release -p geophase --example pca_split -- 20000`
//! (the argument is the total frame count). Wall time per stage, one run each.

use geophase::kinematics::midline::{self, ReadOptions};
use geophase::kinematics::{
    analyze, curvatures, example_csv, pool, ExampleOptions, PcaOptions, Smoother,
};
use std::time::Instant;

fn main() {
    let frames: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(20_000);
    let ex = ExampleOptions {
        trials: 4,
        frames: frames / 4,
        points: 100,
        ..Default::default()
    };
    let t = Instant::now();
    let csv = example_csv(&ex).expect("example");
    println!(
        "example_csv        {:8.0} ms  ({} MB of text)",
        t.elapsed().as_secs_f64() * 1e3,
        csv.len() / 1_000_000
    );
    let opts = PcaOptions::default();
    let t = Instant::now();
    let trials = midline::read("bench.csv", &csv, None, &ReadOptions::default()).expect("read");
    let read_ms = t.elapsed().as_secs_f64() * 1e3;
    println!("read (parse+frames){read_ms:8.0} ms");
    let t = Instant::now();
    let smoother = Smoother::of(opts.smooth, &trials);
    let (mut tcs, _) = curvatures(trials, opts.points, &smoother);
    println!(
        "resample+curvature {:8.0} ms",
        t.elapsed().as_secs_f64() * 1e3
    );
    let t = Instant::now();
    pool(&mut tcs, opts.points, &opts, "bench").expect("pool");
    println!(
        "lambda_s + PCA     {:8.0} ms",
        t.elapsed().as_secs_f64() * 1e3
    );
    let t = Instant::now();
    analyze(&[("bench.csv".to_string(), csv.as_bytes())], &opts).expect("analyze");
    println!(
        "whole analyze      {:8.0} ms",
        t.elapsed().as_secs_f64() * 1e3
    );
}
