//! Tests that run natively *and* as wasm (node and headless Chromium), asserting values.
//!
//! `#[wasm_bindgen_test(unsupported = test)]` makes each core test a plain `#[test]` natively.
//! The binding tests exercise the exact JS-facing exports (only on wasm32).

use geophase::analysis::AnalysisOptions;
use geophase::analysis::{predict, PredictParams};
use geophase::physics::ModelParams;
use wasm_bindgen_test::wasm_bindgen_test;

fn viscous(drag_ratio: f64, amplitude: f64) -> PredictParams {
    PredictParams {
        model: ModelParams {
            drag_ratio: Some(drag_ratio),
            ..Default::default()
        },
        amplitude,
        ..Default::default()
    }
}

#[wasm_bindgen_test(unsupported = test)]
fn viscous_prediction_is_the_same_number_everywhere() {
    // Reference from the native build (drag ratio 2, n = 1, κλ = 6, 100 segments, 51² grid,
    // 200 RK steps): 0.1647 BL/cycle by direct RFT. IEEE f64 arithmetic is the same in wasm, so
    // only libm differences (sin/cos/exp in the last ulp) remain: 1e-3 relative is generous.
    let out = predict(&viscous(2.0, 6.0)).unwrap();
    assert!((out.rft.dx - 0.1647).abs() < 1.7e-4, "{out:?}");
    assert!(
        (out.geometric.dx - out.rft.dx).abs() < 0.02 * out.rft.dx,
        "{out:?}"
    );
}

#[wasm_bindgen_test(unsupported = test)]
fn isotropic_drag_is_still_in_wasm_too() {
    let out = predict(&PredictParams {
        options: AnalysisOptions {
            grid: 15,
            ..Default::default()
        },
        ..viscous(1.0, 5.0)
    })
    .unwrap();
    assert!(out.rft.bl < 1e-12 && out.geometric.bl < 1e-10, "{out:?}");
}

#[cfg(target_arch = "wasm32")]
mod bindings {
    use geophase::bindings;
    use js_sys::{Float64Array, Reflect};
    use wasm_bindgen::{JsCast, JsValue};
    use wasm_bindgen_test::wasm_bindgen_test;

    fn params(json: &str) -> JsValue {
        let v: serde_json::Value = serde_json::from_str(json).unwrap();
        v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
            .unwrap()
    }

    use serde::Serialize;

    fn get(obj: &JsValue, path: &[&str]) -> JsValue {
        path.iter()
            .fold(obj.clone(), |o, k| Reflect::get(&o, &(*k).into()).unwrap())
    }

    #[wasm_bindgen_test]
    // The constant is the point: it is the build's configuration, which this test checks.
    #[allow(clippy::assertions_on_constants)]
    fn the_build_has_simd128() {
        // .cargo/config.toml turns simd128 on for wasm32 (the dual numbers' gradient pairs,
        // crate/src/physics/rft/dual.rs); a RUSTFLAGS variable would silently replace it.
        assert!(cfg!(target_feature = "simd128"), "wasm32 built without simd128: unset RUSTFLAGS, which replaces .cargo/config.toml's flags");
    }

    #[wasm_bindgen_test]
    fn predict_export_returns_the_documented_object() {
        let out = bindings::predict(params(r#"{"drag_ratio": 2, "amplitude": 6}"#)).unwrap();
        let dx = get(&out, &["rft", "dx"]).as_f64().unwrap();
        assert!((dx - 0.1647).abs() < 1.7e-4, "{dx}");
        assert!(get(&out, &["solver", "solves"]).as_f64().unwrap() > 100.0);
    }

    #[wasm_bindgen_test]
    fn bad_parameters_become_js_errors_with_a_message() {
        let err = bindings::predict(params(r#"{"drag_ratio": -1}"#)).unwrap_err();
        let msg = get(&JsValue::from(err), &["message"]).as_string().unwrap();
        assert!(msg.contains("drag_ratio"), "{msg}");
        let err = bindings::predict(params(r#"{"drag_ratoi": 2}"#)).unwrap_err();
        let msg = get(&JsValue::from(err), &["message"]).as_string().unwrap();
        assert!(msg.contains("drag_ratoi"), "{msg}");
    }

    #[wasm_bindgen_test]
    fn height_export_is_row_major_float64() {
        let out = bindings::height(params(r#"{"drag_ratio": 2, "range": 8, "grid": 11}"#)).unwrap();
        let x: Float64Array = get(&out, &["x"]).dyn_into().unwrap();
        assert_eq!(x.length(), 121);
        // A forward height function for drag ratio 2 is non-zero and finite everywhere.
        let v = x.to_vec();
        assert!(v.iter().any(|h| h.abs() > 1e-6));
        assert!(v.iter().all(|h| h.is_finite()));
    }

    #[wasm_bindgen_test]
    fn pca_of_the_built_in_example_finds_the_serpenoid_pair() {
        // The example is a noise-free-ish serpenoid: a sin/cos mode pair holds > 90 % of the
        // variance (measured 93 % at the default 1e-4 BL noise; see synthetic.rs).
        let csv = bindings::example_csv(JsValue::UNDEFINED).unwrap();
        let file = params(&serde_json::json!([{ "name": "example.csv", "text": csv }]).to_string());
        let out = bindings::pca(file, JsValue::UNDEFINED).unwrap();
        let vf: Vec<f64> =
            serde_wasm_bindgen::from_value(get(&out, &["variance_fraction"])).unwrap();
        assert!(vf[0] + vf[1] > 0.9, "{vf:?}");
        assert!((vf.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    }

    #[wasm_bindgen_test]
    fn presets_and_gait_integrals_through_the_exports() {
        let list: Vec<serde_json::Value> =
            serde_wasm_bindgen::from_value(bindings::presets().unwrap()).unwrap();
        let worm = list.iter().find(|p| p["name"] == "c-elegans").unwrap();
        assert_eq!(worm["amplitude"], 7.9);
        // Clockwise ellipse with semi-axes 5 and 3: signed area −15π exactly (closed form).
        let out = bindings::gait_integral(params(
            r#"{"drag_ratio": 2, "gait": "ellipse:5,3,0", "grid": 21}"#,
        ))
        .unwrap();
        let area = get(&out, &["area"]).as_f64().unwrap();
        assert!((area + 15.0 * std::f64::consts::PI).abs() < 1e-9, "{area}");
        assert!(get(&out, &["curl", "dx"]).as_f64().unwrap() > 0.0);
    }

    #[wasm_bindgen_test]
    fn a_ready_height_field_integrates_like_the_one_shot_export() {
        // Same grid, same gait: the stateful field must give the stateless export's number.
        let field =
            bindings::HeightField::new(params(r#"{"drag_ratio": 2, "range": 6, "grid": 31}"#))
                .unwrap();
        let fast = field
            .integrate(JsValue::from_str("offset:5,1"), false)
            .unwrap();
        let once = bindings::gait_integral(params(
            r#"{"drag_ratio": 2, "gait": "offset:5,1", "range": 6, "grid": 31}"#,
        ))
        .unwrap();
        let (a, b) = (
            get(&fast, &["dx"]).as_f64().unwrap(),
            get(&once, &["curl", "dx"]).as_f64().unwrap(),
        );
        assert!((a - b).abs() < 1e-12 * b.abs(), "{a} vs {b}");
        let drawn = params(r#"{"kind": "polyline", "points": [[0, 5], [5, 0], [0, -5], [-5, 0]]}"#);
        assert!(field.integrate(drawn, true).is_ok());
        assert!(
            field
                .integrate(JsValue::from_str("circle:9"), false)
                .is_err(),
            "leaves the grid"
        );
    }

    #[wasm_bindgen_test]
    fn plots_draw_pixels_in_a_browser() {
        // Only meaningful where a DOM exists (headless Chromium); node has no document.
        let Some(doc) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let canvas: web_sys::HtmlCanvasElement =
            doc.create_element("canvas").unwrap().dyn_into().unwrap();
        canvas.set_width(300);
        canvas.set_height(200);
        let pred =
            bindings::predict(params(r#"{"drag_ratio": 2, "amplitude": 4, "grid": 15}"#)).unwrap();
        let arr = js_sys::Array::of1(&pred);
        bindings::plot_performance(
            canvas.clone().into(),
            arr.clone().into(),
            JsValue::UNDEFINED,
            None,
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
        )
        .unwrap();
        let ctx: web_sys::CanvasRenderingContext2d = canvas
            .get_context("2d")
            .unwrap()
            .unwrap()
            .dyn_into()
            .unwrap();
        let data = ctx.get_image_data(0.0, 0.0, 300.0, 200.0).unwrap().data();
        let dark = data
            .chunks(4)
            .filter(|p| p[0] < 128 && p[1] < 128 && p[2] < 128)
            .count();
        assert!(dark > 100, "only {dark} dark pixels drawn");
        // The same plot as SVG text: a {width, height} target instead of the canvas.
        let size = params(r#"{"width": 300, "height": 200}"#);
        let svg = bindings::plot_performance(
            size,
            arr.into(),
            JsValue::UNDEFINED,
            None,
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
        )
        .unwrap()
        .as_string()
        .unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("direct RFT"),
            "{}",
            &svg[..svg.len().min(200)]
        );
    }
}
