//! Criterion benchmark of the pooled PCA on 100 000 frames × 100 points (target: under
//! 2 s in wasm, memory below 300 MB, so that a long recording loads on the page). The profiles are serpenoid κλ_s = w₁ sin + w₂ cos
//! on a circular gait plus 5 % noise, generated directly (not through midlines) so that the
//! benchmark times the covariance and the eigen-decomposition only.
//!
//! Measured 2026-12-13 on the shared 2-core build machine: 198 ms native (criterion
//! median, 186–205 ms; 260 ms in an earlier, busier run). The same `Pca::fit` built for
//! wasm32-unknown-unknown (release, LTO) and run in node 20 took 550–1080 ms with 79.5 MB of linear memory (76 MB of it the data).
//! The whole `analyze_trials` on 100 000 frames of 50 raw points (resampling to 100, PCA,
//! templates) took 3.7 s native and 5.3 s in wasm, with a 259 MB peak of wasm memory.

use criterion::{criterion_group, criterion_main, Criterion};
use geophase::kinematics::Pca;
use geophase::kinematics::SplitMix;
use std::f64::consts::PI;

/// Frame-major κλ_s data, `frames` × `n`.
pub fn profiles(frames: usize, n: usize) -> Vec<f64> {
    let mut rng = SplitMix::new(7);
    let mut data = Vec::with_capacity(frames * n);
    for f in 0..frames {
        let t = 2.0 * PI * f as f64 / 50.0;
        let (w1, w2) = (6.0 * t.sin(), 6.0 * t.cos());
        for j in 0..n {
            let x = 2.0 * PI * j as f64 / (n - 1) as f64;
            data.push(w1 * x.sin() + w2 * x.cos() + 0.3 * rng.normal());
        }
    }
    data
}

fn bench(c: &mut Criterion) {
    let data = profiles(100_000, 100);
    let mut g = c.benchmark_group("pca");
    g.sample_size(10);
    g.bench_function("100k_frames_x_100_points", |b| {
        b.iter(|| Pca::fit(&data, 100, 2, "bench").expect("pca runs"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
