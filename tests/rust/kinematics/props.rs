//! Property tests (native only): curvature and PCA are invariant under rotating,
//! translating and scaling a midline, and under re-sampling its input points; garbage input
//! gives errors, never panics.

use geophase::kinematics::curvature;
use geophase::kinematics::midline::{Format, RawFrame, Trial};
use geophase::kinematics::resample;
use geophase::kinematics::serpenoid;
use geophase::kinematics::{analyze, analyze_trials, PcaOptions};
use proptest::prelude::*;

fn transform(p: &[[f64; 2]], angle: f64, shift: [f64; 2], scale: f64) -> Vec<[f64; 2]> {
    let (s, c) = angle.sin_cos();
    p.iter()
        .map(|q| {
            [
                scale * (c * q[0] - s * q[1]) + shift[0],
                scale * (s * q[0] + c * q[1]) + shift[1],
            ]
        })
        .collect()
}

/// κ·L of a midline after resampling to 100 points.
fn kappa_l(p: &[[f64; 2]]) -> Vec<f64> {
    let r = resample(p, 100).expect("serpenoid resamples");
    curvature(&r.points).iter().map(|k| k * r.length).collect()
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

fn trial(frames: Vec<Vec<[f64; 2]>>) -> Trial {
    let frames = frames
        .into_iter()
        .enumerate()
        .map(|(k, p)| RawFrame {
            frame: k as f64,
            t: None,
            line: k + 1,
            points: p.into_iter().map(Some).collect(),
        })
        .collect();
    Trial {
        file: "prop".into(),
        name: "prop".into(),
        frames,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn curvature_is_rigid_and_scale_invariant(
        w1 in -8.0..8.0f64, w2 in -8.0..8.0f64, n in 0.5..2.5f64, m in 20usize..80,
        angle in -3.2..3.2f64, dx in -100.0..100.0f64, dy in -100.0..100.0f64, scale in 0.01..100.0f64,
    ) {
        let body = serpenoid(w1, w2, n, 0.0, 1.0, m);
        let a = kappa_l(&body);
        let b = kappa_l(&transform(&body, angle, [dx, dy], scale));
        // The chord-length spline commutes with similarity transforms, so only round-off
        // differs: 1e-7 of the largest κL (coordinates up to ~1e2 lose ~1e-14 relative
        // precision, amplified by the 1/ds² ≈ 1e4 of a second derivative).
        let tol = 1e-7 * max_abs(&a).max(1.0);
        for (x, y) in a.iter().zip(&b) {
            prop_assert!((x - y).abs() < tol, "{x} vs {y}");
        }
    }

    #[test]
    fn curvature_survives_resampling(w1 in -6.0..6.0f64, w2 in -6.0..6.0f64, n in 0.5..2.0f64, m1 in 60usize..90, m2 in 90usize..150) {
        let a = kappa_l(&serpenoid(w1, w2, n, 0.0, 1.0, m1));
        let b = kappa_l(&serpenoid(w1, w2, n, 0.0, 1.0, m2));
        // Both are spline estimates of the same smooth curve. The not-a-knot spline's second
        // derivative errs by O(h²κ'') in the end segments, ≈ (2πn/m)² relative: 4.4 % for
        // n = 2, m = 60; inside it is O(h⁴), below 0.1 %. So 6 % of the largest |κL| for the
        // 3 points at each end (they share the end segment), 1 % inside, +0.05 absolute for
        // near-straight bodies.
        let big = max_abs(&a);
        for (j, (x, y)) in a.iter().zip(&b).enumerate() {
            let tol = if (3..97).contains(&j) { 0.01 } else { 0.06 } * big + 0.05;
            prop_assert!((x - y).abs() < tol, "point {j}: {x} vs {y} (tol {tol})");
        }
    }

    #[test]
    fn pca_is_invariant_per_frame(seed in 0u64..1000, scale in 0.05..20.0f64) {
        // Every frame gets its own rotation and translation, each trial its own scale.
        let frames = 24;
        let gait = |k: usize| { let t = 2.0 * std::f64::consts::PI * k as f64 / frames as f64; (6.0 * t.sin(), 3.0 * t.cos()) };
        let plain: Vec<Vec<[f64; 2]>> = (0..frames).map(|k| { let (a, b) = gait(k); serpenoid(a, b, 1.0, 0.3, 1.0, 50) }).collect();
        let mut h = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        let mut rnd = || { h ^= h << 13; h ^= h >> 7; h ^= h << 17; (h >> 11) as f64 / (1u64 << 53) as f64 };
        let moved: Vec<Vec<[f64; 2]>> = plain
            .iter()
            .map(|p| transform(p, 6.3 * rnd(), [200.0 * rnd() - 100.0, 200.0 * rnd() - 100.0], scale))
            .collect();
        let a = analyze_trials(vec![trial(plain)], &PcaOptions::default(), "a").unwrap();
        let b = analyze_trials(vec![trial(moved)], &PcaOptions::default(), "b").unwrap();
        // κλ_s is dimensionless, so fractions, modes and fits agree to round-off (1e-6
        // leaves room for the 1/ds² amplification noted above).
        for (x, y) in a.variance_fraction.iter().zip(&b.variance_fraction).take(4) {
            prop_assert!((x - y).abs() < 1e-6, "{x} vs {y}");
        }
        for (u, v) in a.modes.iter().zip(&b.modes) {
            prop_assert!(u.iter().zip(v).all(|(x, y)| (x - y).abs() < 1e-5));
        }
        prop_assert!((b.lambda_s / a.lambda_s / scale - 1.0).abs() < 1e-6);
        prop_assert!((b.body_length / a.body_length / scale - 1.0).abs() < 1e-9);
    }

    #[test]
    fn pca_survives_resampling(m1 in 40usize..60, m2 in 60usize..120, n in 0.8..2.0f64) {
        let frames = |m: usize| -> Vec<Vec<[f64; 2]>> {
            (0..30).map(|k| { let t = 0.2 * k as f64; serpenoid(6.0 * t.sin(), 3.0 * t.cos(), n, 0.0, 1.0, m) }).collect()
        };
        let a = analyze_trials(vec![trial(frames(m1))], &PcaOptions::default(), "a").unwrap();
        let b = analyze_trials(vec![trial(frames(m2))], &PcaOptions::default(), "b").unwrap();
        // Same midlines through different raw samplings: the curvature estimates differ by
        // the spline error (≲ 1 %, see above), the variance fractions by its square-ish
        // share of the variance; 5e-3 is a generous bound, and the fitted n agree to 1 %.
        for (x, y) in a.variance_fraction.iter().zip(&b.variance_fraction).take(3) {
            prop_assert!((x - y).abs() < 5e-3, "{x} vs {y}");
        }
        for (f, g) in a.fit.iter().zip(&b.fit) {
            prop_assert!((f.waves / g.waves - 1.0).abs() < 0.01, "{} vs {}", f.waves, g.waves);
        }
    }

    #[test]
    fn garbage_never_panics(body in "[0-9a-zA-Z,.;\"\\-\\n ]{0,300}", head in prop::sample::select(vec![
        "frame,point,x,y\n", "t,point,x,y,trial\n", "scorer,a,a\nbodyparts,b,b\ncoords,x,y\n", "{\"units\":", ""
    ])) {
        let text = format!("{head}{body}");
        for (name, format) in Format::CHOICES {
            let opts = PcaOptions { format, ..Default::default() };
            // Garbage is refused as bad input (exit 2 in the CLI), never as an internal error.
            if let Err(e) = analyze(&[("g".into(), text.clone())], &opts) {
                prop_assert!(e.is_input_error(), "{name}: internal error on garbage: {e}");
            }
        }
    }
}
