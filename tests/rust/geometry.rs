//! Geometry tests on synthetic connections: integrals over any closed path, Stokes, the DA
//! bracket sign, gaits leaving the grid, and mpc removing pure-gauge fields. Swimmer models
//! (frames against direct RFT, curves, the optimiser) are in `swimmers.rs`.
//!
//! Every tolerance says where it comes from. Printed numbers (run with `--nocapture`) are the
//! ones quoted in the README's tables.

use geophase::geometry::{line_integral, minimum_perturbation, HeightFunction, MpcParams};
use geophase::physics::ConnectionField;
use geophase::se2::{compose, exp};
use geophase::shape::signed_area;
use geophase::shape::{Circle, Ellipse, Gait, Grid, Polyline, ScalarField};
use geophase::Error;
use std::f64::consts::{PI, TAU};

type Conn = fn(f64, f64) -> [[f64; 2]; 3];

fn field_from(grid: Grid, f: Conn) -> ConnectionField {
    let e = |r: usize, c: usize| ScalarField::from_fn(grid, |a, b| f(a, b)[r][c]);
    ConnectionField {
        entries: [[e(0, 0), e(0, 1)], [e(1, 0), e(1, 1)], [e(2, 0), e(2, 1)]],
        residual: ScalarField::from_fn(grid, |_, _| 0.0),
    }
}

/// Curl 1 (x row), 3 (y row), 0 (θ row).
fn constant_curl(a: f64, b: f64) -> [[f64; 2]; 3] {
    [[-b / 2.0, a / 2.0], [0.0, 3.0 * a], [0.0, 0.0]]
}

fn gaits() -> Vec<(Box<dyn Gait>, &'static str)> {
    vec![
        (Box::new(Circle::new(3.5, 1.0).unwrap()), "offset circle"),
        (
            Box::new(Ellipse::new([0.5, -0.3], 3.0, 1.5, 0.7).unwrap()),
            "rotated ellipse",
        ),
        (
            Box::new(Ellipse::new([0.0, 0.0], -2.0, 3.9, 0.0).unwrap()),
            "ellipse reaching the edge",
        ),
        (
            // A non-convex "C" polygon, counter-clockwise, touching the grid edge at w1 = −4.
            Box::new(
                Polyline::new(vec![
                    [-4.0, -3.0],
                    [3.0, -3.0],
                    [3.0, -1.0],
                    [-1.0, -1.0],
                    [-1.0, 1.0],
                    [3.0, 1.0],
                    [3.0, 3.0],
                    [-4.0, 3.0],
                ])
                .unwrap(),
            ),
            "non-convex polygon",
        ),
    ]
}

#[test]
fn constant_curl_integrates_to_curl_times_signed_area() {
    // The test field is linear, which the bicubic interpolant and the central-difference curl
    // reproduce exactly (ghost nodes are linear extrapolations), so the only error is the
    // quadrature: exact for polygons, periodic trapezoid (spectral) for smooth gaits.
    let grid = Grid::symmetric(4.0, 41).unwrap();
    let hf = HeightFunction::curl(&field_from(grid, constant_curl));
    for (gait, name) in gaits() {
        let area = signed_area(gait.as_ref());
        let d = hf.integrate(gait.as_ref()).unwrap();
        assert!(
            (d[0] - area).abs() < 1e-9 * area.abs(),
            "{name}: {d:?} vs area {area}"
        );
        assert!((d[1] - 3.0 * area).abs() < 1e-9 * area.abs(), "{name}");
        assert!(d[2].abs() < 1e-12, "{name}");
    }
    // Exact areas: πab for the ellipses (clockwise ⇒ negative), 7·6 − 4·2 for the "C".
    let g = gaits();
    assert!((signed_area(g[1].0.as_ref()) + PI * 4.5).abs() < 1e-10);
    assert!(
        (signed_area(g[2].0.as_ref()) - PI * 7.8).abs() < 1e-10,
        "a < 0 reverses"
    );
    assert!((signed_area(g[3].0.as_ref()) - 34.0).abs() < 1e-12);
}

#[test]
fn gaits_leaving_the_grid_are_refused() {
    let grid = Grid::symmetric(4.0, 21).unwrap();
    let field = field_from(grid, constant_curl);
    let hf = HeightFunction::curl(&field);
    let out: [Box<dyn Gait>; 2] = [
        Box::new(Ellipse::new([0.5, 0.0], 3.6, 1.0, 0.0).unwrap()),
        Box::new(Polyline::new(vec![[0.0, 0.0], [4.01, 0.0], [0.0, 1.0]]).unwrap()),
    ];
    for g in out {
        assert!(
            matches!(hf.integrate(g.as_ref()), Err(Error::OutOfGrid(_))),
            "{g:?}"
        );
        assert!(matches!(
            line_integral(&field, g.as_ref()),
            Err(Error::OutOfGrid(_))
        ));
    }
}

/// Smooth test connection and its analytic curl.
fn smooth(a: f64, b: f64) -> [[f64; 2]; 3] {
    let g = (-(a * a + b * b) / 8.0).exp();
    [
        [(0.3 * a * b).sin(), (0.4 * (a - b)).cos()],
        [b * b * b / 10.0, a * a * b / 5.0],
        [0.0, a * g],
    ]
}

fn smooth_curl(a: f64, b: f64) -> [f64; 3] {
    let g = (-(a * a + b * b) / 8.0).exp();
    [
        -0.4 * (0.4 * (a - b)).sin() - 0.3 * a * (0.3 * a * b).cos(),
        2.0 * a * b / 5.0 - 3.0 * b * b / 10.0,
        g * (1.0 - a * a / 4.0),
    ]
}

/// ∮ A·dα of the analytic field: periodic trapezoid with 4000 phases (spectral for smooth
/// gaits) or the midpoint rule on 4000 subintervals per polygon edge (error ~1e-8 relative).
fn exact_line(gait: &dyn Gait) -> [f64; 3] {
    let mut out = [0.0; 3];
    let n = 4000;
    let mut add = |p: [f64; 2], v: [f64; 2], w: f64| {
        let a = smooth(p[0], p[1]);
        (0..3).for_each(|r| out[r] += w * (a[r][0] * v[0] + a[r][1] * v[1]));
    };
    match gait.vertices() {
        Some(pts) => {
            for k in 0..pts.len() {
                let (p, q) = (pts[k], pts[(k + 1) % pts.len()]);
                let d = [q[0] - p[0], q[1] - p[1]];
                for i in 0..n {
                    let u = (i as f64 + 0.5) / n as f64;
                    add([p[0] + u * d[0], p[1] + u * d[1]], d, 1.0 / n as f64);
                }
            }
        }
        None => (0..n).for_each(|i| {
            let t = TAU * i as f64 / n as f64;
            add(gait.shape(t), gait.shape_velocity(t), TAU / n as f64);
        }),
    }
    out
}

#[test]
fn line_and_surface_integrals_agree_on_smooth_fields() {
    // Stokes: ∬ curl A = ∮ A·dα. To test the surface integral itself (not the finite-
    // difference curl, whose O(h²) error is tested in height.rs), the height function here is
    // the analytic curl sampled on a 201 × 201 grid; the remaining error is the bicubic
    // interpolant's O(h⁴) area quadrature plus the boundary quadrature.
    let grid = Grid::symmetric(4.0, 201).unwrap();
    let components = [0, 1, 2].map(|r| ScalarField::from_fn(grid, |a, b| smooth_curl(a, b)[r]));
    let hf = HeightFunction { components };
    for (gait, name) in gaits() {
        let s = hf.integrate(gait.as_ref()).unwrap();
        let l = exact_line(gait.as_ref());
        let scale = l.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
        let err = (0..3).map(|r| (s[r] - l[r]).abs()).fold(0.0, f64::max) / scale;
        println!("Stokes {name}: surface {s:?} line {l:?} rel {err:.2e}");
        assert!(err < 1e-6, "{name}: {err:e}");
    }
}

#[test]
fn bracket_term_has_the_integrators_sign() {
    // A constant connection has dA = 0, so every net motion is the bracket: a "car" that drives
    // forward with w1 (A₁ = (1, 0, 0)) and steers with w2 (A₂ = (0, 0, 1)) parallel-parks
    // sideways, [A₁, A₂]_y = A₁^θ A₂^x − A₁^x A₂^θ = −1. Integrating ġ = g ξ exactly (SE(2)
    // exponential of the midpoint twist, 20 000 steps) around a small counter-clockwise circle
    // of radius ε must give Δy = −πε² (1 + O(ε²)).
    let grid = Grid::symmetric(1.0, 11).unwrap();
    let field = field_from(grid, |_, _| [[1.0, 0.0], [0.0, 0.0], [0.0, 1.0]]);
    let eps = 0.05;
    let gait = Circle::new(eps, 0.0).unwrap().reversed();
    let (n, mut g) = (20_000, [0.0; 3]);
    for k in 0..n {
        let t = TAU * (k as f64 + 0.5) / n as f64;
        let v = gait.shape_velocity(t);
        let h = TAU / n as f64;
        g = compose(g, exp([v[0] * h, 0.0, v[1] * h]));
    }
    let curl = HeightFunction::curl(&field).integrate(&gait).unwrap();
    let total = HeightFunction::total(&field).integrate(&gait).unwrap();
    let area = PI * eps * eps;
    assert!(curl[1].abs() < 1e-12);
    assert!((total[1] + area).abs() < 1e-9 * area, "{total:?}");
    assert!(
        (g[1] / total[1] - 1.0).abs() < 1e-2,
        "exact {g:?} vs DA {total:?}"
    );
}

#[test]
fn mpc_removes_pure_gauge_connections() {
    // A connection that is a pure frame change (A_θ = ∇φ, or A_x,y = ∇ψ, ∇χ with A_θ = 0) has
    // an mpc in which it vanishes. The potentials are quadratic, for which the edge
    // discretisation and the central differences are exact: only the CG tolerance remains.
    let grid = Grid::symmetric(3.0, 41).unwrap();
    let cases: [(Conn, &str); 2] = [
        (
            |a, b| [[0.0; 2], [0.0; 2], [0.1 * a - 0.05 * b, -0.05 * a + 0.1]],
            "rotation",
        ),
        (
            |a, b| [[0.1 * b + 0.04 * a, 0.1 * a], [-0.05, 0.06 * b], [0.0; 2]],
            "translation",
        ),
    ];
    for (f, name) in cases {
        let field = field_from(grid, f);
        let mpc = minimum_perturbation(&field, &MpcParams::default()).unwrap();
        let worst = mpc
            .connection
            .entries
            .iter()
            .flatten()
            .flat_map(|e| e.values().to_vec())
            .fold(0.0, |m: f64, v| m.max(v.abs()));
        assert!(worst < 1e-7, "{name}: A' up to {worst:e}, {:?}", mpc.stats);
    }
    // The rotation's β_θ is −φ up to the zero-mean constant, φ = 0.05 a² − 0.05 ab + 0.1 b.
    let field = field_from(grid, cases[0].0);
    let mpc = minimum_perturbation(&field, &MpcParams::default()).unwrap();
    let phi = |a: f64, b: f64| 0.05 * a * a - 0.05 * a * b + 0.1 * b;
    let shift = mpc.beta_at([0.0, 0.0])[2] + phi(0.0, 0.0);
    let p = [1.3, -2.1];
    assert!((mpc.beta_at(p)[2] + phi(p[0], p[1]) - shift).abs() < 1e-7);
}
