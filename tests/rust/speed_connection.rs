//! The connection A(α) of every preset on its default `predict` grid against values saved
//! before the solver was made faster (`tests/reference/connection_presets.json`), so that no
//! speed-up can change the numbers.
//!
//! Grid: `predict`'s default, 51 × 51 nodes on [−R, R]², R = 1.2 × the preset's amplitude
//! ([`predict::RANGE_MARGIN`], [`predict::DEFAULT_GRID`]). Saved: every node with even i and
//! even j (26 × 26 = 676 per preset, to keep the file under 1 MB), all six entries A[row][col]
//! (rows x, y, θ; columns w1, w2), plus the baseline's solver tally over the whole grid and the
//! nodes where a solve fell back to viscous drag.
//!
//! Tolerance: at every compared node, |A − A_ref| ≤ 10⁻⁸ · max|A_ref| (the node's largest
//! entry). Newton stops at a relative force residual of 10⁻¹⁰ ([`solve::TOLERANCE`]) and the
//! balance's Jacobian is well conditioned away from the failures, so two converged solves from
//! different starts agree far below 10⁻⁸; a larger difference means a different answer, not
//! rounding. Nodes that failed in the baseline (viscous fallback, not a solution) are not
//! compared; nodes that fail now must be a subset of them (failure counts never grow).
//!
//! Regenerate (only when the physics is meant to change) with
//! `GEOPHASE_WRITE_CONNECTION_REFERENCE=1 cargo test -p geophase --test speed_connection`.

use geophase::analysis::{DEFAULT_GRID, RANGE_MARGIN};
use geophase::physics::local_connection;
use geophase::physics::presets;
use geophase::physics::ConnectionField;
use geophase::physics::ModelParams;
use geophase::physics::SolverStats;
use geophase::physics::Substrate;
use geophase::physics::Swimmer;
use geophase::shape::Grid;
use serde_json::{json, Value};

const FILE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../tests/reference/connection_presets.json"
);
/// Saved nodes: every `STRIDE`-th along both axes.
const STRIDE: usize = 2;
const TOLERANCE: f64 = 1e-8;

/// One preset's swimmer and default grid.
fn setup(name: &str) -> (Swimmer, Grid) {
    let preset = presets()
        .iter()
        .find(|p| p.name == name)
        .expect("preset exists");
    // The baseline was recorded before the sidewinder's contact offset was derived from the
    // paper's 34 % mean contact: it holds the model with the printed b = 0.5.
    let contact_b = (name == "sidewinder").then_some(0.5);
    let swimmer = ModelParams {
        preset: Some(name.into()),
        contact_b,
        ..Default::default()
    }
    .build()
    .expect("preset builds");
    let grid =
        Grid::symmetric(RANGE_MARGIN * preset.amplitude, DEFAULT_GRID).expect("default grid");
    (swimmer, grid)
}

/// The baseline's way: every node solved on its own from the viscous start; per node the six
/// entries and the number of failed solves (row-major i * m + j).
fn sample_cold(name: &str) -> (Grid, Vec<([f64; 6], u64)>) {
    let (swimmer, grid) = setup(name);
    let axis = grid.axis();
    let mut out = Vec::with_capacity(axis.len() * axis.len());
    for &w1 in &axis {
        for &w2 in &axis {
            let mut st = SolverStats::default();
            let a = local_connection(&swimmer, [w1, w2], &mut st)
                .expect("connection")
                .a;
            out.push((
                [a[0][0], a[0][1], a[1][0], a[1][1], a[2][0], a[2][1]],
                st.failures,
            ));
        }
    }
    (grid, out)
}

fn write_reference() {
    let mut all = serde_json::Map::new();
    for p in presets() {
        let (grid, nodes) = sample_cold(p.name);
        let m = grid.m();
        let failed: Vec<[usize; 2]> = (0..m * m)
            .filter(|&k| nodes[k].1 > 0)
            .map(|k| [k / m, k % m])
            .collect();
        let saved: Vec<Value> = (0..m * m)
            .filter(|&k| (k / m) % STRIDE == 0 && (k % m) % STRIDE == 0)
            .map(|k| json!([k / m, k % m, nodes[k].0]))
            .collect();
        all.insert(
            p.name.into(),
            json!({
                "range": grid.bounds().1,
                "m": m,
                "failed_solves": nodes.iter().map(|n| n.1).sum::<u64>(),
                "failed_nodes": failed,
                "nodes": saved,
            }),
        );
    }
    std::fs::create_dir_all(std::path::Path::new(FILE).parent().expect("dir")).expect("mkdir");
    std::fs::write(
        FILE,
        serde_json::to_string(&Value::Object(all)).expect("json"),
    )
    .expect("write reference");
}

#[test]
fn connection_matches_the_pre_speed_baseline_on_every_preset_grid() {
    if std::env::var_os("GEOPHASE_WRITE_CONNECTION_REFERENCE").is_some() {
        write_reference();
    }
    let text = std::fs::read_to_string(FILE).expect("reference file");
    let reference: Value = serde_json::from_str(&text).expect("reference json");
    // Presets added after the baseline (the oak-board sidewinders) have no saved values.
    for p in presets().iter().filter(|p| !reference[p.name].is_null()) {
        let r = &reference[p.name];
        let (swimmer, grid) = setup(p.name);
        let mut stats = SolverStats::default();
        let (field, report) =
            ConnectionField::sample_with_report(&swimmer, grid, &mut stats, &mut |_, _| {})
                .expect("grid");
        let m = grid.m();
        assert_eq!(r["m"].as_u64(), Some(m as u64), "{}", p.name);
        assert!(
            (r["range"].as_f64().expect("range") - grid.bounds().1).abs() < 1e-12,
            "{}",
            p.name
        );
        let was_failed: Vec<[usize; 2]> =
            serde_json::from_value(r["failed_nodes"].clone()).expect("failed");
        let now_failed: Vec<[usize; 2]> = report.failed.iter().map(|&k| [k / m, k % m]).collect();
        assert_eq!(
            field.masked(),
            report.failed,
            "{}: failed nodes are exactly the masked ones",
            p.name
        );
        assert!(
            now_failed.len() <= was_failed.len(),
            "{}: failures grew: {now_failed:?} (baseline {was_failed:?})",
            p.name
        );
        assert!(
            stats.failures <= r["failed_solves"].as_u64().expect("count"),
            "{}: {} failed solves",
            p.name,
            stats.failures
        );
        let mut worst = 0.0f64;
        for node in r["nodes"].as_array().expect("nodes") {
            let (i, j) = (
                node[0].as_u64().expect("i") as usize,
                node[1].as_u64().expect("j") as usize,
            );
            let k = i * m + j;
            if was_failed.contains(&[i, j])
                || report.failed.contains(&k)
                || report.ambiguous.contains(&k)
            {
                continue;
            }
            let want: [f64; 6] = serde_json::from_value(node[2].clone()).expect("entries");
            let e = &field.entries;
            let got = [0, 1, 2, 3, 4, 5].map(|n| e[n / 2][n % 2].values()[k]);
            let scale = want
                .iter()
                .fold(0.0f64, |a, v| a.max(v.abs()))
                .max(f64::MIN_POSITIVE);
            let err = want
                .iter()
                .zip(&got)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
                / scale;
            assert!(
                err <= TOLERANCE,
                "{} node ({i}, {j}): {got:?} vs {want:?} (rel {err:.2e})",
                p.name
            );
            worst = worst.max(err);
        }
        eprintln!(
            "{}: worst relative difference {worst:.2e}; failed nodes {} (baseline {}), failed solves {} (baseline {}), ambiguous nodes {}; {} solves, {} evaluations, {} rejected",
            p.name,
            now_failed.len(),
            was_failed.len(),
            stats.failures,
            r["failed_solves"],
            report.ambiguous.len(),
            stats.solves,
            stats.evaluations,
            stats.rejected
        );
    }
}

/// For an odd law (f(−v) = −f(v) exactly) the connection solves K/2 directions and mirrors the
/// rest; the full regression over all K solved directions (`Swimmer::body_velocities`, every
/// direction from the viscous start) must give the same A. Tolerance 10⁻⁹ relative: the mirrored
/// ξ(−α̇) = −ξ(α̇) is exact, the solved one converges to a force residual of 10⁻¹⁰, so the two
/// fits differ by the solver's convergence error only.
#[test]
fn halved_regression_of_odd_laws_equals_the_full_one() {
    for name in ["sandfish", "sidewinder"] {
        let swimmer = ModelParams {
            preset: Some(name.into()),
            ..Default::default()
        }
        .build()
        .expect("preset");
        assert!(swimmer.law().is_odd(), "{name} uses an odd law");
        let k = swimmer.directions();
        let dirs: Vec<[f64; 2]> = (0..k)
            .map(|d| {
                let phi = std::f64::consts::TAU * d as f64 / k as f64;
                [phi.cos(), phi.sin()]
            })
            .collect();
        for alpha in [[3.0, -2.0], [-1.5, 4.0]] {
            let mut halved_stats = SolverStats::default();
            let halved = local_connection(&swimmer, alpha, &mut halved_stats).expect("connection");
            assert_eq!(
                halved_stats.solves as usize,
                k / 2,
                "{name}: half of the directions solved"
            );
            let mut st = SolverStats::default();
            let xis = swimmer
                .body_velocities(alpha, &dirs, &mut st)
                .expect("solves");
            assert_eq!(st.failures, 0);
            let mut full = [[0.0; 2]; 3];
            for (dir, xi) in dirs.iter().zip(&xis) {
                for (row, x) in full.iter_mut().zip(xi) {
                    for (entry, d) in row.iter_mut().zip(dir) {
                        *entry += 2.0 / k as f64 * x * d;
                    }
                }
            }
            let scale = full.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
            for (r, row) in full.iter().enumerate() {
                for (c, &want) in row.iter().enumerate() {
                    let err = (halved.a[r][c] - want).abs() / scale;
                    assert!(
                        err < 1e-9,
                        "{name} {alpha:?} A[{r}][{c}]: {} vs {want} ({err:.1e})",
                        halved.a[r][c],
                    );
                }
            }
        }
    }
}

/// `predict --substrate granular-subsurface --depth 1e308 --amplitude 5 --grid 11`
/// overflows every force, so every solve fails; the grid must be refused naming `depth`, not
/// returned with viscous numbers.
#[test]
fn a_grid_where_most_solves_fail_is_refused_naming_the_parameter() {
    let params = ModelParams {
        substrate: Some(Substrate::GranularSubsurface),
        depth: Some(1e308),
        ..Default::default()
    };
    let swimmer = match params.build() {
        Ok(s) => s,
        // A catalogue range on depth refusing 1e308 up front is just as good.
        Err(e) => return assert!(e.to_string().contains("depth"), "{e}"),
    };
    let grid = Grid::symmetric(6.0, 11).expect("grid");
    let mut st = SolverStats::default();
    let err =
        ConnectionField::sample(&swimmer, grid, &mut st, &mut |_, _| {}).expect_err("refused");
    assert!(
        err.is_input_error() && err.to_string().contains("`depth`"),
        "{err}"
    );
}
