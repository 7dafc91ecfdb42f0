//! Cost of one local-connection evaluation A(α) (one grid point of a height function) per law.
//!
//! Linear laws: 2 exact solves. Nonlinear laws: K = 8 Newton solves started from viscous. Native
//! only (criterion); run `cargo bench -p geophase --bench connection`.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use geophase::physics::ModelParams;
use geophase::physics::SolverStats;
use geophase::physics::Substrate;
use geophase::physics::{local_connection, ConnectionField};
use geophase::shape::Grid;
use std::time::Duration;

fn connection(c: &mut Criterion) {
    let d = ModelParams::default;
    let cases = [
        ("viscous", d()),
        (
            "granular-subsurface",
            ModelParams {
                substrate: Some(Substrate::GranularSubsurface),
                ..d()
            },
        ),
        (
            "granular-surface",
            ModelParams {
                substrate: Some(Substrate::GranularSurface),
                ..d()
            },
        ),
        (
            "coulomb",
            ModelParams {
                substrate: Some(Substrate::Coulomb),
                ..d()
            },
        ),
        (
            "sidewinding",
            ModelParams {
                preset: Some("sidewinder".into()),
                ..d()
            },
        ),
    ];
    let mut group = c.benchmark_group("connection");
    group
        .sample_size(30)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1));
    for (name, params) in cases {
        let swimmer = params.build().expect("benchmark parameters are valid");
        // A grid point of moderate curvature, off the symmetry axes.
        let alpha = [4.0, -3.0];
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut st = SolverStats::default();
                black_box(local_connection(&swimmer, black_box(alpha), &mut st).expect("solve"))
            })
        });
    }
    group.finish();
}

/// Whole grids per law (warm starts along rows, ambiguity probes included, image rows for the
/// laws without handedness): divide by m² for the cost per grid point as a height function sees
/// it. 21 × 21 for every law; 51 × 51 and 101 × 101 (the page's
/// finest grids) for the granular laws.
fn grids(c: &mut Criterion) {
    let d = ModelParams::default;
    let subsurface = (
        "granular-subsurface",
        ModelParams {
            substrate: Some(Substrate::GranularSubsurface),
            ..d()
        },
    );
    let surface = (
        "granular-surface",
        ModelParams {
            substrate: Some(Substrate::GranularSurface),
            ..d()
        },
    );
    let sidewinding = (
        "sidewinding",
        ModelParams {
            preset: Some("sidewinder".into()),
            ..d()
        },
    );
    let sizes = [
        (21, vec![subsurface.clone(), surface.clone(), sidewinding]),
        (51, vec![subsurface.clone(), surface]),
        (101, vec![subsurface]),
    ];
    for (m, cases) in sizes {
        let mut group = c.benchmark_group(format!("grid{m}"));
        group
            .sample_size(10)
            .measurement_time(Duration::from_secs(5))
            .warm_up_time(Duration::from_secs(1));
        let g = Grid::symmetric(8.0, m).expect("grid");
        for (name, params) in cases {
            let swimmer = params.build().expect("benchmark parameters are valid");
            group.bench_function(name, |b| {
                b.iter(|| {
                    let mut st = SolverStats::default();
                    black_box(
                        ConnectionField::sample(&swimmer, g, &mut st, &mut |_, _| {})
                            .expect("grid"),
                    )
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, connection, grids);
criterion_main!(benches);
