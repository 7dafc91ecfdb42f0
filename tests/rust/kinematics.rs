//! Kinematics tests: readers, resampling, curvature, PCA, on synthetic and real data.
//!
//! Real files are read from the shared data folder next to the repository
//! (`<repo>/../shared/data`, see its README for the facts used below).

use geophase::kinematics::curvature;
use geophase::kinematics::resample;
use geophase::kinematics::{analyze, analyze_trials, PcaOptions};
use geophase::kinematics::{example_csv, serpenoid_midlines, ExampleOptions};
use std::f64::consts::PI;

#[path = "kinematics/bad_input.rs"]
mod bad_input;
#[cfg(not(target_arch = "wasm32"))]
#[path = "kinematics/chunks.rs"]
mod chunks;
#[path = "kinematics/closure.rs"]
mod closure;
#[cfg(all(shared_data, not(target_arch = "wasm32")))]
#[path = "kinematics/foreign.rs"]
mod foreign;
#[path = "kinematics/hostile.rs"]
mod hostile;
#[cfg(not(target_arch = "wasm32"))]
#[path = "kinematics/limits.rs"]
mod limits;
#[cfg(not(target_arch = "wasm32"))]
#[path = "kinematics/props.rs"]
mod props;
#[cfg(shared_data)]
#[path = "kinematics/readers.rs"]
mod readers;
#[cfg(not(target_arch = "wasm32"))]
#[path = "kinematics/regressions.rs"]
mod regressions;
#[path = "kinematics/strict_readers.rs"]
mod strict_readers;
#[path = "kinematics/templates.rs"]
mod templates;

/// (name, text) of a file in the shared data folder.
#[cfg(shared_data)]
pub fn data(rel: &str) -> (String, String) {
    let path = format!("{}/../../shared/data/{rel}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {path}: {e}"));
    (rel.to_string(), text)
}

fn arc(r: f64, m: usize, warp: f64) -> Vec<[f64; 2]> {
    // m points on 3/4 of a circle, counter-clockwise; `warp` > 0 spaces them unevenly.
    (0..m)
        .map(|j| {
            let u = j as f64 / (m - 1) as f64;
            let a = 1.5 * PI * (u + warp * (PI * u).sin());
            [3.0 + r * a.cos(), -1.0 + r * a.sin()]
        })
        .collect()
}

#[test]
fn circle_has_curvature_one_over_radius() {
    let r = 2.5;
    // Evenly spaced points: chord angles step by exactly Δφ, and the chord/arc length ratio
    // 1 − Δφ²/24 ≈ 1 − 9.4e-5 (Δφ = 1.5π/99) is the only error.
    for (j, kj) in curvature(&arc(r, 100, 0.0)).iter().enumerate() {
        assert!(
            (kj * r - 1.0).abs() < 1.5e-4,
            "even, point {j}: κR = {}",
            kj * r
        );
    }
    // Through the spline from 50 uneven raw points (h/R ≈ 0.1 rad): the spline's second
    // derivative is O((h/R)²) ≈ 1e-2 off at the two end segments, O(h⁴) inside.
    let res = resample(&arc(r, 50, 0.03), 100).expect("circle resamples");
    // Arc length 3/4·2πR; the spline's position error is O((h/R)⁴) ≈ 1e-4 relative at most.
    assert!(
        (res.length / (1.5 * PI * r) - 1.0).abs() < 1e-5,
        "length {}",
        res.length
    );
    let k = curvature(&res.points);
    for (j, kj) in k.iter().enumerate() {
        let tol = if (5..95).contains(&j) { 1e-3 } else { 1e-2 };
        assert!(
            (kj * r - 1.0).abs() < tol,
            "spline, point {j}: κR = {}",
            kj * r
        );
    }
    // Walking the same circle clockwise flips the sign of κ.
    let mut cw = arc(r, 100, 0.0);
    cw.reverse();
    assert!(curvature(&cw).iter().all(|k| (k * r + 1.0).abs() < 1.5e-4));
}

#[test]
fn noise_free_serpenoid_gives_sin_cos_pair() {
    for &waves in &[1.0, 1.5] {
        let opts = ExampleOptions {
            noise: 0.0,
            waves,
            ..Default::default()
        };
        let trials = serpenoid_midlines(&opts).unwrap();
        let rep = analyze_trials(trials, &PcaOptions::default(), "synthetic").unwrap();
        let vf = &rep.variance_fraction;
        eprintln!(
            "n={waves}: vf {:?} fit {:?} lambda {} {}",
            &vf[..4],
            rep.fit,
            rep.lambda_s,
            rep.lambda_s_source
        );
        // Noise-free serpenoid data → two modes with > 99 % of the variance.
        assert!(vf[0] + vf[1] > 0.99);
        for f in &rep.fit {
            // Fitted n within 2 % of the generating n (brief), with r² near 1.
            assert!((f.waves / waves - 1.0).abs() < 0.02, "n = {}", f.waves);
            assert!(f.r2 > 0.99);
        }
        let d = geophase::kinematics::wrap(rep.fit[1].phase - rep.fit[0].phase);
        // The sign convention makes mode 2 lead mode 1 by +π/2 (a sin/cos pair).
        assert!((d - PI / 2.0).abs() < 0.05, "phase difference {d}");
    }
}

#[test]
fn example_csv_round_trips() {
    let csv = example_csv(&ExampleOptions::default()).unwrap();
    let rep = analyze(&[("example.csv".into(), csv)], &PcaOptions::default()).unwrap();
    eprintln!(
        "example: vf {:?} fit {:?} lambda {}",
        &rep.variance_fraction[..4],
        rep.fit,
        rep.lambda_s
    );
    // Defaults: 3 trials × 120 frames, no missing values.
    assert_eq!(rep.frames_total, 360);
    assert_eq!(rep.frames_used, 360);
    assert_eq!(rep.trials, 3);
    // Noise 1e-4 L: measured 0.933 for the first two modes; > 0.9 leaves room for seeds.
    assert!(rep.variance_fraction[0] + rep.variance_fraction[1] > 0.9);
    // λ_s = L/n = 1 with the hysteresis on the zero crossings; measured 0.94 at this noise.
    assert!((rep.lambda_s - 1.0).abs() < 0.1, "λ_s {}", rep.lambda_s);
}

#[cfg(shared_data)]
#[test]
fn wormpose_csv_frame_counts() {
    let f = data("wormpose_sample_skeletons/skeletons_long.csv");
    let rep = analyze(&[f], &PcaOptions::default()).unwrap();
    eprintln!(
        "wormpose: total {} used {} miss {} deg {} L {} lambda {} {} vf {:?} fit {:?}",
        rep.frames_total,
        rep.frames_used,
        rep.frames_missing,
        rep.frames_degenerate,
        rep.body_length,
        rep.lambda_s,
        rep.lambda_s_source,
        &rep.variance_fraction[..4],
        rep.fit
    );
    // shared/data/README.md: 1000 frames, 280 of them all-missing (coiled worm).
    assert_eq!(rep.frames_total, 1000);
    assert_eq!(rep.frames_missing, 280);
    assert_eq!(rep.frames_used, 720);
    assert_eq!(rep.frames_degenerate, 0);
    // README: median body length about 89 px; the spline length is within 1 px of that.
    assert!(
        (rep.body_length - 89.0).abs() < 1.0,
        "L = {}",
        rep.body_length
    );
    let vf = &rep.variance_fraction;
    // Paper (SI "Principal components analysis"): more than half of the variance lies in
    // the first two modes for every animal. Measured here: 0.393 + 0.288 = 0.681; ±0.02
    // allows for changes of the spline/curvature estimator, not for a different method.
    assert!(vf[0] + vf[1] > 0.5);
    assert!((vf[0] + vf[1] - 0.681).abs() < 0.02, "vf {:?}", &vf[..2]);
    // A crawling worm shows 1–2 waves on its body in both modes (measured 1.43 and 1.35).
    assert!(rep.fit.iter().all(|f| (1.0..2.0).contains(&f.waves)));
}

#[cfg(shared_data)]
#[test]
fn lamprey_csv() {
    let f = data("lamprey_midline_tytell/lampreydata.csv");
    // Exact interpolation (`smooth` 0): the values below were measured without smoothing;
    // the default's smoothing and noise removal are measured in `closure.rs`.
    let rep = analyze(
        &[f],
        &PcaOptions {
            smooth: Some(0.0),
            ..Default::default()
        },
    )
    .unwrap();
    eprintln!(
        "lamprey: total {} used {} miss {} deg {} L {} lambda {} {} vf {:?} fit {:?}",
        rep.frames_total,
        rep.frames_used,
        rep.frames_missing,
        rep.frames_degenerate,
        rep.body_length,
        rep.lambda_s,
        rep.lambda_s_source,
        &rep.variance_fraction[..4],
        rep.fit
    );
    // README: 80 frames at 50 Hz, 20 points; the first two frames have no coordinates.
    assert_eq!(rep.frames_total, 80);
    assert_eq!(rep.frames_missing, 2);
    assert_eq!(rep.frames_used, 78);
    // README: body about 154 mm.
    assert!(
        (rep.body_length - 154.0).abs() < 2.0,
        "L = {}",
        rep.body_length
    );
    let vf = &rep.variance_fraction;
    // Measured 0.498 + 0.360 = 0.858 (a steady swimmer: a clean travelling wave); same
    // ±0.02 estimator allowance as for the worm, and the paper's > 0.5.
    assert!((vf[0] + vf[1] - 0.858).abs() < 0.02, "vf {:?}", &vf[..2]);
}
#[cfg(all(shared_data, not(target_arch = "wasm32")))]
#[path = "kinematics/hdf5.rs"]
mod hdf5;
