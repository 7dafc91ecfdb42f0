//! Reference-value tests: the viscous slice against independent theory.
//!
//! Every constant says where it comes from and why its tolerance is what it is.

use geophase::analysis::AnalysisOptions;
use geophase::analysis::{predict, PredictParams};
use geophase::physics::{simulate, ModelParams, SolverStats};
use geophase::shape::{Circle, Gait};
use std::f64::consts::PI;

fn viscous(drag_ratio: f64, waves: f64, amplitude: f64) -> PredictParams {
    PredictParams {
        model: ModelParams {
            drag_ratio: Some(drag_ratio),
            waves: Some(waves),
            ..Default::default()
        },
        amplitude,
        ..Default::default()
    }
}

/// Gray & Hancock (1955) / Taylor (1951) small-amplitude limit for an infinitely long body:
/// U/V = (r − 1)(bk)²/2 with bk = κ_mλ_s/(2π); per cycle the wave travels λ = λ_s = 1/n, so
/// Δx = U/V · λ. The formula neglects O((bk)²) relative terms and the recoil of a finite body.
fn gray_hancock(drag_ratio: f64, waves: f64, amplitude: f64) -> f64 {
    let bk = amplitude / (2.0 * PI);
    (drag_ratio - 1.0) * bk * bk / 2.0 / waves
}

#[test]
fn isotropic_drag_gives_zero_net_displacement() {
    // Drag ratio 1: f = −v, so ∫ f ds = 0 pins the centroid (the mean frame origin) in the
    // world. Round-off only: 1e-12 BL.
    for amplitude in [2.0, 6.0, 10.0] {
        let out = predict(&PredictParams {
            options: AnalysisOptions {
                grid: 21,
                ..Default::default()
            },
            ..viscous(1.0, 1.0, amplitude)
        })
        .unwrap();
        assert!(out.rft.bl < 1e-12, "{out:?}");
        assert!(out.rft.dtheta.abs() < 1e-12, "{out:?}");
        assert!(out.geometric.bl < 1e-10, "{out:?}");
    }
}

#[test]
fn long_body_small_amplitude_matches_gray_hancock() {
    // 5 waves, κ_mλ_s = 0.5 (bk = 0.08): the neglected O((bk)²) term is ~1% and the finite
    // body's recoil ~1-2% (measured here: 2.0% low), hence 3%. Halving the amplitude must move
    // the ratio closer to 1, showing the limit is approached rather than matched by chance.
    let run = |a: f64| {
        let mut p = viscous(2.0, 5.0, a);
        p.model.segments = Some(400);
        predict(&p).unwrap().rft.dx / gray_hancock(2.0, 5.0, a)
    };
    let (small, larger) = (run(0.5), run(1.0));
    assert!((small - 1.0).abs() < 0.03, "ratio {small}");
    assert!(
        (small - 1.0).abs() < (larger - 1.0).abs(),
        "{small} vs {larger}"
    );
}

#[test]
fn height_function_prediction_agrees_with_direct_rft_for_forward_gaits() {
    // The paper's claim for viscous forward swimming (Fig. 5A): GM within a few percent of RFT.
    // In the mean frame the measured gap is ≤ 2% for these gaits; 4% leaves room for the grid.
    for (ratio, waves, amplitude) in [
        (1.5, 0.73, 7.9),
        (2.0, 1.0, 6.0),
        (2.5, 1.5, 4.0),
        (1.5, 1.0, 9.0),
    ] {
        let out = predict(&viscous(ratio, waves, amplitude)).unwrap();
        let gap = (out.geometric.dx - out.rft.dx).abs() / out.rft.dx;
        assert!(
            out.rft.dx > 0.0 && gap < 0.04,
            "{ratio} {waves} {amplitude}: {out:?}"
        );
        assert_eq!(out.solver.failures, 0);
    }
}

/// A reciprocal gait: back and forth along one line of shape space, enclosing no area.
#[derive(Debug)]
struct Reciprocal;

impl Gait for Reciprocal {
    fn shape(&self, t: f64) -> [f64; 2] {
        [4.0 * t.sin(), 1.0 + 2.0 * t.sin()]
    }
    fn shape_velocity(&self, t: f64) -> [f64; 2] {
        [4.0 * t.cos(), 2.0 * t.cos()]
    }
}

#[test]
fn reciprocal_gait_gives_zero_net_displacement() {
    // Purcell's scallop theorem: with a linear, rate-independent-in-time Stokes law, retracing a
    // path undoes every displacement. RK round-off only.
    let s = viscous(2.0, 1.0, 6.0).model.build().unwrap();
    let mut st = SolverStats::default();
    let net = simulate(&s, &Reciprocal, 400, &mut st).unwrap().net;
    assert!(net.iter().all(|d| d.abs() < 1e-9), "{net:?}");
}

#[test]
fn reversing_the_gait_reverses_the_displacement() {
    // t → −t traverses the same loop backwards: in the mean frame the net motion is exactly
    // reversed for a centred circle (the x displacement changes sign, to RK accuracy 1e-9).
    let s = viscous(2.0, 1.0, 6.0).model.build().unwrap();
    let gait = Circle::new(6.0, 0.0).unwrap();
    let mut st = SolverStats::default();
    let fwd = simulate(&s, &gait, 200, &mut st).unwrap().net;
    let back = simulate(&s, &gait.reversed(), 200, &mut st).unwrap().net;
    assert!(
        (fwd[0] + back[0]).abs() < 1e-9 * fwd[0].abs().max(1.0),
        "{fwd:?} {back:?}"
    );
}
