//! The worker-pool path (bindings `connection_rows` → `Analysis`) against the serial one, in
//! wasm (node and headless Chromium) and natively for the core half.
//!
//! Rows of the connection grid are computed independently (ConnectionField::sample_rows), so
//! any split into bands, assembled by ConnectionField::from_rows, must give the serial field
//! bit for bit, and every result computed from it (height maps, predict, curve) the same
//! numbers exactly: the assertions are `==`, not tolerances.

use geophase::analysis::{curve, curve_series, CurveKind, CurveParams};
use geophase::analysis::{predict, predict_on, PredictParams};
use geophase::analysis::{AnalysisOptions, SampledModel};
use geophase::geometry::MpcParams;
use geophase::physics::{mirror, ConnectionField};
use geophase::physics::{ModelParams, SolverStats};
use wasm_bindgen_test::wasm_bindgen_test;

/// A model sampled in three bands of its sampled rows (all rows, or the upper half when the
/// model is mirror-symmetric), assembled out of order.
fn pooled(model: &ModelParams, grid: geophase::shape::Grid) -> SampledModel {
    let swimmer = model.build().unwrap();
    let mut stats = SolverStats::default();
    let rows = mirror::sampled_rows(&swimmer, grid.m());
    let (a, b) = (rows.start + rows.len() / 3, rows.start + 2 * rows.len() / 3);
    let bands: Vec<_> = [b..rows.end, rows.start..a, a..b]
        .into_iter()
        .map(|r| {
            ConnectionField::sample_rows(&swimmer, &grid, r, &mut stats, &mut |_, _| {}).unwrap()
        })
        .collect();
    let base = ConnectionField::from_rows(&swimmer, grid, &bands).unwrap();
    let frame = swimmer.frame();
    let probes: Vec<_> = bands
        .iter()
        .flat_map(|b| b.probes.iter().copied())
        .collect();
    let sampled = base.checked(&swimmer, &probes, &mut stats).unwrap();
    SampledModel::from_parts(swimmer, frame, sampled, stats, &MpcParams::default()).unwrap()
}

#[wasm_bindgen_test(unsupported = test)]
fn ambiguity_probes_computed_with_the_bands_give_the_serial_report_and_counts() {
    // The sidewinder with the printed contact b = 0.5 has ambiguous nodes below w2 ≈ −4 on
    // 25 × 25 over ±10 (tests/rust/budget.rs): the probes' cold solves now travel with the
    // bands, and the flood that follows must find the same nodes with the same solve counts.
    let model = ModelParams {
        preset: Some("sidewinder".into()),
        contact_b: Some(0.5),
        ..Default::default()
    };
    let swimmer = model.build().unwrap();
    let grid = geophase::shape::Grid::symmetric(10.0, 25).unwrap();
    let mut serial_stats = SolverStats::default();
    let (_, serial) =
        ConnectionField::sample_with_report(&swimmer, grid, &mut serial_stats, &mut |_, _| {})
            .unwrap();
    let mut stats = SolverStats::default();
    let bands: Vec<_> = [13..25, 0..5, 5..13]
        .into_iter()
        .map(|r| {
            ConnectionField::sample_rows(&swimmer, &grid, r, &mut stats, &mut |_, _| {}).unwrap()
        })
        .collect();
    let probes: Vec<_> = bands
        .iter()
        .flat_map(|b| b.probes.iter().copied())
        .collect();
    assert_eq!(probes.len(), 49, "7 × 7 probe nodes, none masked");
    let (_, report) = ConnectionField::from_rows(&swimmer, grid, &bands)
        .unwrap()
        .checked(&swimmer, &probes, &mut stats)
        .unwrap();
    assert!(!report.ambiguous.is_empty());
    assert_eq!(report, serial);
    assert_eq!(stats, serial_stats);
}

#[wasm_bindgen_test(unsupported = test)]
fn predict_on_pooled_bands_is_predict() {
    let p = PredictParams {
        amplitude: 5.0,
        offset: 1.0,
        options: AnalysisOptions {
            grid: 11,
            ..Default::default()
        },
        ..Default::default()
    };
    let analysis = pooled(&p.model, p.sample_grid().unwrap());
    assert_eq!(predict_on(&analysis, &p).unwrap(), predict(&p).unwrap());
}

#[wasm_bindgen_test(unsupported = test)]
fn curve_series_on_pooled_bands_is_curve() {
    let p = CurveParams {
        kind: CurveKind::Offset,
        amplitude: 6.0,
        points: 3,
        rft: false,
        options: AnalysisOptions {
            grid: 9,
            ..Default::default()
        },
        ..Default::default()
    };
    let analysis = pooled(&p.model, p.sample_grid().unwrap());
    let serial = curve(&p).unwrap();
    let series = curve_series(&analysis, &p, None).unwrap();
    assert_eq!(format!("{:?}", series), format!("{:?}", serial.series[0]));
}

#[cfg(target_arch = "wasm32")]
mod bindings {
    use geophase::bindings;
    use js_sys::{Array, Float64Array, Reflect};
    use serde::Serialize;
    use wasm_bindgen::{JsCast, JsValue};
    use wasm_bindgen_test::wasm_bindgen_test;

    fn params(json: &str) -> JsValue {
        let v: serde_json::Value = serde_json::from_str(json).unwrap();
        v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
            .unwrap()
    }

    fn field(obj: &JsValue, key: &str) -> Vec<f64> {
        Reflect::get(obj, &key.into())
            .unwrap()
            .dyn_into::<Float64Array>()
            .unwrap()
            .to_vec()
    }

    #[wasm_bindgen_test]
    fn bands_through_the_exports_equal_the_serial_height_export_bit_for_bit() {
        // Granular subsurface has no handedness: rows 3..7 are sampled, 0..3 are their images.
        let json = r#"{"substrate": "granular-subsurface", "range": 6, "grid": 7}"#;
        let rows = bindings::sampled_rows(params(json)).unwrap();
        assert_eq!(rows, [3, 7]);
        let bands = Array::new();
        for (s, e) in [(5, 7), (3, 4), (4, 5)] {
            bands.push(&bindings::connection_rows(params(json), s, e).unwrap());
        }
        let pooled = bindings::Analysis::new(params(json), bands)
            .unwrap()
            .maps()
            .unwrap();
        let serial = bindings::height(params(json)).unwrap();
        for k in ["x", "y", "theta", "residual"] {
            let (a, b) = (field(&pooled, k), field(&serial, k));
            assert!(
                a.iter().zip(&b).all(|(p, q)| p.to_bits() == q.to_bits()),
                "{k}"
            );
        }
    }

    #[wasm_bindgen_test]
    fn directional_bands_through_the_exports_give_the_core_line_integral() {
        // The pool's way (directional_band → DirectionalField, connection_rows → Analysis) and
        // the core's serial field on the same grid: the same numbers, to rounding.
        use geophase::physics::{DirectionalField, Representation, DEFAULT_DIRECTIONS};
        let json = r#"{"substrate": "granular-subsurface", "range": 6, "grid": 7}"#;
        let rows = bindings::directional_rows(params(json)).unwrap();
        assert_eq!(rows, [3, 7], "no handedness: the upper half");
        let (dir, conn) = (Array::new(), Array::new());
        for (s, e) in [(5, 7), (3, 5)] {
            dir.push(&bindings::directional_band(params(json), s, e).unwrap());
            conn.push(&bindings::connection_rows(params(json), s, e).unwrap());
        }
        let field = bindings::DirectionalField::new(params(json), dir).unwrap();
        let analysis = bindings::Analysis::new(params(json), conn).unwrap();
        let gait = params(r#"{"kind": "offset", "amplitude": 4, "offset": 1}"#);
        let got = analysis.directional(&field, gait).unwrap();
        let model: geophase::physics::ModelParams =
            serde_json::from_str(r#"{"substrate": "granular-subsurface"}"#).unwrap();
        let grid = geophase::shape::Grid::symmetric(6.0, 7).unwrap();
        let sampled = super::pooled(&model, grid);
        let core = DirectionalField::sample(
            &sampled.swimmer,
            grid,
            DEFAULT_DIRECTIONS,
            Representation::default(),
        )
        .unwrap();
        let circle = geophase::shape::Circle::new(4.0, 1.0).unwrap();
        let want = geophase::analysis::directional_integral(&sampled, &core, &circle, 200).unwrap();
        for (k, w) in ["dx", "dy", "dtheta"].iter().zip(want) {
            let v = Reflect::get(&got, &(*k).into()).unwrap().as_f64().unwrap();
            assert!((v - w).abs() <= 1e-12 * want[0].abs(), "{k}: {v} vs {w}");
        }
        // compare: (1, 1) against (1, 0) is at 45°, |(0, 1)| / 1 = 1 off, √2 − 1 longer.
        let e = bindings::compare(
            params(r#"{"dx": 1, "dy": 1, "dtheta": 0}"#),
            params(r#"{"dx": 1, "dy": 0, "dtheta": 0}"#),
        )
        .unwrap();
        let num = |k: &str| Reflect::get(&e, &k.into()).unwrap().as_f64().unwrap();
        assert!((num("direction") - 45.0).abs() < 1e-12);
        assert!((num("vector_error") - 1.0).abs() < 1e-15);
        assert!((num("length_error") - (2f64.sqrt() - 1.0)).abs() < 1e-15);
    }

    #[wasm_bindgen_test]
    fn a_missing_or_image_band_is_a_js_error_naming_the_row() {
        let json = r#"{"drag_ratio": 2, "range": 6, "grid": 5}"#;
        let message = |band: (usize, usize)| {
            let bands =
                Array::of1(&bindings::connection_rows(params(json), band.0, band.1).unwrap());
            let err = bindings::Analysis::new(params(json), bands).err().unwrap();
            Reflect::get(&JsValue::from(err), &"message".into())
                .unwrap()
                .as_string()
                .unwrap()
        };
        let msg = message((2, 4));
        assert!(msg.contains("grid row 4 is missing"), "{msg}");
        let msg = message((0, 5));
        assert!(
            msg.contains("grid row 0 is the mirror image of row 4"),
            "{msg}"
        );
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn the_flood_fed_in_rounds_and_pieces_finds_the_serial_ambiguous_nodes() {
    // Bare sidewinding at 1.5 waves: 38 ambiguous nodes on 21 × 21 over ±12 (the serial search,
    // which the page once ran on its main thread; 32 before the rows' secant starts, which move
    // some nodes of the region to another of their solutions). The pool's path (bindings Assembly) asks the
    // Flood for its pending nodes, solves them anywhere, in any split, and feeds them back; the
    // nodes found and the solver tally must be the serial ones exactly.
    use geophase::physics::{cold_probes, Flood};
    let model = ModelParams {
        substrate: Some(geophase::physics::Substrate::Sidewinding),
        waves: Some(1.5),
        ..Default::default()
    };
    let swimmer = model.build().unwrap();
    let grid = geophase::shape::Grid::symmetric(12.0, 21).unwrap();
    let mut serial_stats = SolverStats::default();
    let (_, serial) =
        ConnectionField::sample_with_report(&swimmer, grid, &mut serial_stats, &mut |_, _| {})
            .unwrap();
    assert_eq!(serial.ambiguous.len(), 38);
    let mut stats = SolverStats::default();
    let rows =
        ConnectionField::sample_rows(&swimmer, &grid, 0..21, &mut stats, &mut |_, _| {}).unwrap();
    let field = ConnectionField::from_rows(&swimmer, grid, std::slice::from_ref(&rows)).unwrap();
    let mut flood = Flood::new(&swimmer, &field, &rows.probes);
    let (mut rounds, axis) = (0, grid.axis());
    loop {
        let need = flood.pending(&field);
        if need.is_empty() {
            break;
        }
        rounds += 1;
        let (a, b) = need.split_at(need.len() / 2);
        for part in [b, a] {
            flood
                .feed(&cold_probes(&swimmer, &axis, part, &mut stats).unwrap())
                .unwrap();
        }
    }
    assert!(rounds >= 2, "{rounds} rounds");
    assert_eq!(flood.finish(&field).unwrap(), serial.ambiguous);
    assert_eq!(stats, serial_stats);
}
