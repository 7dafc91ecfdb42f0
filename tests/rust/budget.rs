//! The work budget at every command that samples a connection grid, and the failed
//! (masked) and ambiguous nodes listed in the results.
//!
//! The over-budget runs below would take days; each is refused before its first solve, so a
//! regression shows up as a test that never ends, not as a wrong number.

use geophase::analysis::{
    curve, gait_integral, height_map, optimize, predict, sweep, AnalysisOptions, CurveKind,
    CurveParams, GaitIntegralParams, HeightParams, OptimizeParams, PredictParams, SweepParams,
    Work, WORK_LIMIT,
};
use geophase::physics::{ConnectionField, ModelParams, SolverStats, Substrate};
use geophase::shape::Grid;
use geophase::Error;

/// The run at the largest accepted body (`segments` ≤ 2000): granular surface, a
/// nonlinear law, so W = 401² × 360 × 2000 = 1.16 × 10¹¹, 2300 times the limit.
fn huge() -> (ModelParams, AnalysisOptions) {
    let model = ModelParams {
        substrate: Some(Substrate::GranularSurface),
        directions: Some(360),
        segments: Some(2000),
        ..Default::default()
    };
    (
        model,
        AnalysisOptions {
            grid: 401,
            range: Some(12.0),
            ..Default::default()
        },
    )
}

fn assert_refused(what: &str, r: Result<impl std::fmt::Debug, Error>) {
    let msg = r.expect_err(what).to_string();
    assert!(
        msg.contains("401² grid nodes × 360 directions × 2000 segments = 1.16e11"),
        "{what}: {msg}"
    );
    assert!(msg.contains("`force: true`"), "{what}: {msg}");
}

#[test]
fn every_grid_command_refuses_a_run_beyond_the_budget_before_solving() {
    let (model, options) = huge();
    let o = || options.clone();
    let m = || model.clone();
    assert_refused(
        "height",
        height_map(&HeightParams {
            model: m(),
            options: o(),
        }),
    );
    assert_refused(
        "predict",
        predict(&PredictParams {
            model: m(),
            amplitude: 6.0,
            offset: 0.0,
            options: o(),
        }),
    );
    assert_refused(
        "gait-integral",
        gait_integral(&GaitIntegralParams {
            model: m(),
            options: o(),
            ..Default::default()
        }),
    );
    assert_refused(
        "optimize",
        optimize(&OptimizeParams {
            model: m(),
            options: o(),
            ..Default::default()
        }),
    );
    let amplitudes = vec![2.0, 4.0, 6.0];
    assert_refused(
        "sweep",
        sweep(&SweepParams {
            model: m(),
            amplitudes,
            options: o(),
            ..Default::default()
        }),
    );
    let c = CurveParams {
        model: m(),
        kind: CurveKind::Amplitude,
        points: 3,
        options: o(),
        ..Default::default()
    };
    assert_refused("curve", curve(&c));
    // Three drag ratios are three grids: the budget counts them together.
    let viscous = ModelParams {
        substrate: Some(Substrate::Viscous),
        ..Default::default()
    };
    let series = CurveParams {
        model: viscous,
        drag_ratios: vec![1.5, 2.0, 2.5],
        options: AnalysisOptions {
            grid: 401,
            ..Default::default()
        },
        ..c
    };
    let w = series.work().unwrap();
    assert_eq!(
        (w.grids, w.estimate),
        (3, 3 * 401 * 401 * 2 * 100),
        "viscous: two columns of A, 100 segments"
    );
}

#[test]
fn force_lifts_the_refusal_and_the_estimate_is_the_commands_grid() {
    let (model, options) = huge();
    let p = PredictParams {
        model,
        amplitude: 6.0,
        offset: 0.0,
        options: AnalysisOptions {
            force: true,
            ..options
        },
    };
    let w = p.work().unwrap();
    assert_eq!(w.estimate, 401 * 401 * 360 * 2000);
    assert!(w.estimate > WORK_LIMIT && !w.within());
    assert_eq!(
        w.check(p.options.force),
        Ok(()),
        "force: the check lets it through"
    );
    assert!(w.check(false).is_err());
    // A small run is within the budget and unchanged by `force`.
    let small = |force| PredictParams {
        options: AnalysisOptions {
            grid: 11,
            force,
            ..Default::default()
        },
        ..Default::default()
    };
    assert!(small(false).work().unwrap().within());
    assert_eq!(
        predict(&small(true)).unwrap(),
        predict(&small(false)).unwrap()
    );
    assert_eq!(
        Work::of_model(
            &ModelParams::default(),
            &small(false).sample_grid().unwrap()
        )
        .unwrap()
        .estimate,
        11 * 11 * 2 * 100
    );
}

#[test]
fn height_and_predict_list_the_masked_and_ambiguous_nodes_by_coordinates() {
    // The sidewinding contact on a 21-node grid over ±12: the force balance fails at a few
    // nodes of large w1 only (measured: 8 nodes, all at w1 ≥ 9.6), and those nodes are exactly
    // the NaN nodes of the connection (the mask); dA reads them through its finite differences
    // (central: one node along each axis; one-sided at the edges: two), so its NaN nodes lie
    // on a masked node's row or column within two nodes.
    let model = ModelParams {
        substrate: Some(Substrate::Sidewinding),
        ..Default::default()
    };
    let options = AnalysisOptions {
        grid: 21,
        range: Some(12.0),
        ..Default::default()
    };
    let map = height_map(&HeightParams {
        model: model.clone(),
        options: options.clone(),
    })
    .unwrap();
    let (axis, m) = (&map.axis, map.axis.len());
    let nodes = |pred: &dyn Fn(usize) -> bool| -> Vec<[f64; 2]> {
        (0..m * m)
            .filter(|&k| pred(k))
            .map(|k| [axis[k / m], axis[k % m]])
            .collect()
    };
    let masked = &map.flagged.masked_nodes;
    assert!(!masked.is_empty(), "the sidewinder grid has failed nodes");
    assert_eq!(
        masked,
        &nodes(&|k| map.connection[0][0][k].is_nan()),
        "masked = NaN nodes of A"
    );
    assert!(masked.iter().all(|w| w[0] > 8.0), "{masked:?}");
    let step = axis[1] - axis[0];
    let reach = |a: f64, b: f64, c: f64, d: f64| (a - b).abs() < 1e-9 && (c - d).abs() < 2.5 * step;
    let near = |p: [f64; 2]| {
        masked
            .iter()
            .any(|q| reach(p[0], q[0], p[1], q[1]) || reach(p[1], q[1], p[0], q[0]))
    };
    let curl_nan = nodes(&|k| map.curl[0][k].is_nan());
    assert!(
        curl_nan.len() >= masked.len() && curl_nan.iter().all(|&p| near(p)),
        "{curl_nan:?}"
    );
    // predict on that grid lists the same nodes.
    let p = predict(&PredictParams {
        model,
        amplitude: 4.0,
        offset: 0.0,
        options,
    })
    .unwrap();
    assert_eq!(p.flagged.as_ref(), Some(&map.flagged));
}

#[test]
fn ambiguous_nodes_are_the_sampling_report_as_coordinates() {
    // The sidewinder preset with the printed contact b = 0.5 has several force-balance
    // solutions below w2 ≈ −4 (three for α̇ = ±e₂ at (−1, −8.33)); on 25 nodes over
    // ±10 the probes find that region. (With the preset's b = 7.23 of a 34 % mean contact they
    // find none on this grid.)
    let model = ModelParams {
        preset: Some("sidewinder".into()),
        contact_b: Some(0.5),
        ..Default::default()
    };
    let map = height_map(&HeightParams {
        model: model.clone(),
        options: AnalysisOptions {
            grid: 25,
            range: Some(10.0),
            ..Default::default()
        },
    })
    .unwrap();
    let grid = Grid::symmetric(10.0, 25).unwrap();
    let mut stats = SolverStats::default();
    let (_, report) = ConnectionField::sample_with_report(
        &model.build().unwrap(),
        grid,
        &mut stats,
        &mut |_, _| {},
    )
    .unwrap();
    let axis = grid.axis();
    let at = |k: &usize| [axis[k / 25], axis[k % 25]];
    let ambiguous = &map.flagged.ambiguous_nodes;
    assert!(!ambiguous.is_empty());
    assert_eq!(
        ambiguous,
        &report.ambiguous.iter().map(at).collect::<Vec<_>>()
    );
    assert_eq!(
        map.flagged.masked_nodes,
        report.failed.iter().map(at).collect::<Vec<_>>()
    );
    assert!(ambiguous.iter().all(|w| w[1] < -4.0), "{ambiguous:?}");
}
