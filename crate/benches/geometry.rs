//! Geometry benchmarks: a 101 × 101 mpc solve, and gait integrals on a ready grid
//! (target ≤ 1 ms each in wasm, so dragging a gait stays interactive).
//!
//! Run with `cargo bench -p geophase --bench geometry`. The connection is sampled once
//! outside the timed loops (C. elegans viscous parameters: drag 1.5, 0.73 waves).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use geophase::geometry::minimum_perturbation;
use geophase::geometry::{HeightFunction, MpcParams};
use geophase::physics::ConnectionField;
use geophase::physics::{ModelParams, SolverStats};
use geophase::shape::{Circle, Ellipse, Gait, Grid, Polyline};
use std::f64::consts::TAU;

fn field(m: usize) -> ConnectionField {
    let swimmer = ModelParams {
        drag_ratio: Some(1.5),
        waves: Some(0.73),
        ..Default::default()
    }
    .build()
    .unwrap();
    let grid = Grid::symmetric(9.5, m).unwrap();
    ConnectionField::sample(&swimmer, grid, &mut SolverStats::default(), &mut |_, _| {}).unwrap()
}

fn benches(c: &mut Criterion) {
    let f = field(101);
    let mut g = c.benchmark_group("geometry");
    g.sample_size(10);
    g.bench_function("mpc_solve_101x101", |b| {
        b.iter(|| minimum_perturbation(black_box(&f), &MpcParams::default()).unwrap())
    });
    g.finish();
    let hf = HeightFunction::curl(&f);
    let circle = Circle::new(7.9, 0.0).unwrap();
    let ellipse = Ellipse::new([1.0, 0.5], 7.0, 4.0, 0.4).unwrap();
    let poly = Polyline::new(
        (0..200)
            .map(|k| circle.shape(TAU * k as f64 / 200.0))
            .collect(),
    )
    .unwrap();
    hf.integrate(&circle).unwrap(); // builds the cached row-primitive tables ("ready grid")
    c.bench_function("gait_integral_circle_101", |b| {
        b.iter(|| hf.integrate(black_box(&circle)).unwrap())
    });
    c.bench_function("gait_integral_ellipse_101", |b| {
        b.iter(|| hf.integrate(black_box(&ellipse)).unwrap())
    });
    c.bench_function("gait_integral_polyline200_101", |b| {
        b.iter(|| hf.integrate(black_box(&poly)).unwrap())
    });
    c.bench_function("height_curl_plus_first_integral_101", |b| {
        b.iter(|| {
            HeightFunction::curl(black_box(&f))
                .integrate(&circle)
                .unwrap()
        })
    });
}

criterion_group!(geometry, benches);
criterion_main!(geometry);
