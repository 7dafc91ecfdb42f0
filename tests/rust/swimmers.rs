//! Geometry tests on swimmer models (viscous RFT): mpc against the head and mean frames and
//! direct RFT, rotation per cycle, the turning, amplitude and sidewinding curves, the
//! optimiser, gait specs and the height maps.
//!
//! Every tolerance says where it comes from. Printed numbers (run with `--nocapture`) are the
//! ones quoted in the README's tables.

use geophase::analysis::{
    curve, gait_integral, height_map, optimize, predict, AnalysisOptions, CurveKind, CurveParams,
    GaitIntegralParams, GaitSpec, HeightParams, OptimizeParams, PredictParams,
};
use geophase::geometry::{minimum_perturbation, Mpc, MpcParams, Objective};
use geophase::physics::{ConnectionField, Frame, ModelParams};
use geophase::shape::{Circle, Fourier, Gait, Grid, Polyline};
use geophase::Error;
use std::f64::consts::TAU;

fn viscous(drag: f64, waves: f64, frame: Frame) -> ModelParams {
    ModelParams {
        drag_ratio: Some(drag),
        waves: Some(waves),
        frame: Some(frame),
        ..Default::default()
    }
}

#[test]
fn mpc_shrinks_the_connection_of_a_swimmer() {
    let grid = Grid::symmetric(9.0, 41).unwrap();
    let a = geophase::analysis::SampledModel::new(
        &viscous(1.5, 0.73, Frame::Mpc),
        grid,
        &MpcParams::default(),
    )
    .unwrap();
    let st = a.mpc.as_ref().unwrap().stats;
    println!("mpc stats (41², C. elegans): {st:?}");
    assert!(
        st.norm_after[0] < st.norm_before[0] && st.norm_after[1] < 0.1 * st.norm_before[1],
        "{st:?}"
    );
    assert!(st.residual[0] < 1e-9 && st.residual[1] < 1e-9);
    // Hodge–Helmholtz: A'_θ is divergence-free (to the O(h²) of central differences).
    let div = |c: &ConnectionField| {
        let d = c.entries[2][0]
            .derivative(0)
            .zip(&c.entries[2][1].derivative(1), |x, y| x + y);
        let m = grid.m();
        (2..m - 2)
            .flat_map(|i| (2..m - 2).map(move |j| i * m + j))
            .fold(0.0, |s: f64, k| s.max(d.values()[k].abs()))
    };
    let (before, after) = (div(&a.base), div(a.connection()));
    assert!(after < 0.05 * before, "div A_θ {before} → {after}");
}

/// |(Δx, Δy)_GM − (Δx, Δy)_RFT| / |(Δx, Δy)_RFT|.
fn relative_error(p: &geophase::analysis::Prediction) -> f64 {
    (p.geometric.dx - p.rft.dx).hypot(p.geometric.dy - p.rft.dy) / p.rft.bl
}

#[test]
fn mpc_beats_the_head_frame_against_direct_rft() {
    // C. elegans in buffer (drag ratio 1.5, 0.73 waves, κ_mλ_s = 7.9) and a second viscous
    // case (drag 2, one wave, κ_mλ_s = 6); the physics presets are not on this branch.
    for (drag, waves, amp) in [(1.5, 0.73, 7.9), (2.0, 1.0, 6.0)] {
        let mut errs = Vec::new();
        for frame in [Frame::Head, Frame::Mean, Frame::Mpc] {
            for bracket in [false, true] {
                let p = PredictParams {
                    model: viscous(drag, waves, frame),
                    amplitude: amp,
                    options: AnalysisOptions {
                        bracket,
                        ..Default::default()
                    },
                    ..Default::default()
                };
                let r = predict(&p).unwrap();
                let e = relative_error(&r);
                println!(
                    "drag {drag} n {waves} amp {amp} {frame:?}{}: GM ({:.5}, {:.5}) RFT ({:.5}, {:.5}) rel.err {:.4}",
                    if bracket { "+DA" } else { "" }, r.geometric.dx, r.geometric.dy, r.rft.dx, r.rft.dy, e
                );
                errs.push(e);
            }
        }
        let (head, mean, mpc) = (errs[0], errs[2], errs[4]);
        assert!(mpc < head / 10.0 && mpc < mean, "{errs:?}");
    }
}

#[test]
fn rotation_per_cycle_is_frame_independent_and_tracks_rft() {
    // Conjugation preserves Δθ, so direct RFT gives one rotation in every frame; dA_θ has no
    // bracket, and in every frame the θ height function predicts it within 1%.
    let mut rft = Vec::new();
    for frame in [Frame::Head, Frame::Mean, Frame::Mpc] {
        let p = PredictParams {
            model: viscous(2.0, 0.73, frame),
            amplitude: 8.0,
            offset: 2.0,
            ..Default::default()
        };
        let r = predict(&p).unwrap();
        assert!(
            (r.geometric.dtheta - r.rft.dtheta).abs() < 0.01 * r.rft.dtheta.abs(),
            "{frame:?} {r:?}"
        );
        rft.push(r.rft.dtheta);
    }
    assert!(
        (rft[0] - rft[2]).abs() < 1e-12 && (rft[1] - rft[2]).abs() < 1e-12,
        "{rft:?}"
    );
}

#[test]
fn turning_curve_for_three_drag_ratios() {
    // Paper Fig. 6E: circles of amplitude 8 offset by x_c = 0…4 along w1, drag ratio 1.5, 2,
    // 2.5. Positive offsets turn clockwise (Δθ < 0), as the paper reports for C. elegans.
    let c = curve(&CurveParams {
        model: viscous(1.5, 0.73, Frame::Mpc),
        kind: CurveKind::Offset,
        drag_ratios: vec![1.5, 2.0, 2.5],
        points: 5,
        amplitude: 8.0,
        ..Default::default()
    })
    .unwrap();
    let mut peak = Vec::new();
    for s in &c.series {
        for p in &s.points {
            let rft = p.rft.unwrap();
            println!(
                "turn drag {:?} x_c {}: GM Δθ {:.4} RFT Δθ {:.4} rad",
                s.drag_ratio, p.x, p.geometric.dtheta, rft.dtheta
            );
            if p.x == 0.0 {
                assert!(p.geometric.dtheta.abs() < 1e-9 && rft.dtheta.abs() < 1e-9);
            } else {
                assert!(
                    rft.dtheta < 0.0
                        && (p.geometric.dtheta - rft.dtheta).abs() < 0.01 * rft.dtheta.abs()
                );
            }
        }
        peak.push(
            s.points
                .iter()
                .map(|p| -p.rft.unwrap().dtheta)
                .fold(0.0, f64::max),
        );
    }
    assert!(
        peak[0] < peak[1] && peak[1] < peak[2],
        "more anisotropy, faster turns: {peak:?}"
    );
}

#[test]
fn amplitude_and_sidewinding_curves_locate_their_optimum() {
    let params = CurveParams {
        model: viscous(1.5, 0.73, Frame::Mpc),
        points: 12,
        ..Default::default()
    };
    let c = curve(&params).unwrap();
    let o = c.series[0].optimum.unwrap();
    println!("amplitude optimum (C. elegans, mpc): {o:?}");
    let best = c.series[0]
        .points
        .iter()
        .map(|p| p.geometric.dx)
        .fold(0.0, f64::max);
    assert!(o.value >= best && o.x > 1.0 && o.x < 12.0);
    assert!(
        (o.rft_x.unwrap() - o.x).abs() < 0.5,
        "GM and RFT optima agree: {o:?}"
    );
    let sw = curve(&CurveParams {
        kind: CurveKind::Sidewinding,
        rft: false,
        ..params
    })
    .unwrap();
    let p = &sw.series[0].points[5];
    assert!((p.geometric.bl - p.geometric.dx.hypot(p.geometric.dy)).abs() < 1e-15);
}

#[test]
fn optimiser_beats_the_best_centred_circle() {
    let params = OptimizeParams {
        model: viscous(1.5, 0.73, Frame::Mpc),
        objective: Objective::X,
        order: 3,
        bound: 10.0,
        amplitude: 7.9,
        ..Default::default()
    };
    let o = optimize(&params).unwrap();
    println!(
        "optimum Δx {:.5} (RFT {:.5}); best circle κλ {:.3} Δx {:.5}; animal (7.9) Δx {:.5} = {:.1}% of optimum, distance rms {:.3} / Hausdorff {:.3}",
        o.optimum.value, o.optimum_rft.dx, o.best_circle.amplitude, o.best_circle.value, o.animal_value,
        100.0 * o.animal_fraction, o.distance_rms, o.distance_hausdorff
    );
    assert!(o.optimum.value > 1.02 * o.best_circle.value, "{o:?}");
    assert!(
        o.path.iter().all(|w| w[0].hypot(w[1]) <= 10.0 + 1e-9),
        "stays in the bound"
    );
    // The direct-RFT check agrees with the geometric value, and beats RFT on the best circle.
    let circle = predict(&PredictParams {
        model: viscous(1.5, 0.73, Frame::Mpc),
        amplitude: o.best_circle.amplitude,
        options: AnalysisOptions {
            range: Some(10.5),
            ..Default::default()
        },
        ..Default::default()
    })
    .unwrap();
    assert!(
        o.optimum_rft.dx > circle.rft.dx,
        "{} vs {}",
        o.optimum_rft.dx,
        circle.rft.dx
    );
    let turn = optimize(&OptimizeParams {
        objective: Objective::Theta,
        order: 2,
        ..params
    })
    .unwrap();
    println!(
        "theta optimum {:.4} rad (RFT {:.4})",
        turn.optimum.value, turn.optimum_rft.dtheta
    );
    assert!(
        turn.optimum.value > 0.1
            && (turn.optimum_rft.dtheta - turn.optimum.value).abs() < 0.05 * turn.optimum.value
    );
}

#[test]
fn gait_specs_and_maps() {
    assert_eq!(
        GaitSpec::parse("circle:6").unwrap(),
        GaitSpec::Circle { amplitude: 6.0 }
    );
    assert_eq!(
        GaitSpec::parse("offset:8,2").unwrap(),
        GaitSpec::Offset {
            amplitude: 8.0,
            offset: 2.0
        }
    );
    assert!(matches!(
        GaitSpec::parse("ellipse:6,3,0.5").unwrap(),
        GaitSpec::Ellipse { .. }
    ));
    assert!(GaitSpec::parse("ellipse:6,3").is_err() && GaitSpec::parse("square:1").is_err());
    let text = "w1,w2\n# animal path\n0,5\n5,0\n0,-5\n-5,0\n";
    let poly = GaitSpec::from_points_text(text, "path.csv").unwrap();
    assert!(matches!(&poly, GaitSpec::Polyline { points } if points.len() == 4));
    let bad = GaitSpec::from_points_text("0,1\n1,x\n", "p.csv").unwrap_err();
    assert!(matches!(bad, Error::Parse { line: Some(2), .. }), "{bad:?}");
    let spec: GaitSpec =
        serde_json::from_str(r#"{"kind":"ellipse","a":6,"b":3,"phi":0.3}"#).unwrap();
    let r = gait_integral(&GaitIntegralParams {
        model: viscous(2.0, 1.0, Frame::Mpc),
        gait: spec,
        ..Default::default()
    })
    .unwrap();
    assert_eq!(r.orientation, "clockwise");
    assert!(
        (r.line.dx - r.curl.dx).abs() < 0.01 * r.curl.dx.abs(),
        "{r:?}"
    );
    let rft = r.rft.unwrap();
    assert!((r.curl.dx - rft.dx).abs() < 0.05 * rft.dx, "{r:?}");
    let m = height_map(&HeightParams {
        model: viscous(2.0, 1.0, Frame::Mpc),
        options: AnalysisOptions {
            grid: 21,
            range: Some(8.0),
            ..Default::default()
        },
    })
    .unwrap();
    assert_eq!(m.beta.as_ref().map(|b| b[2].len()), Some(21 * 21));
    assert_eq!(m.axis.len(), 21);
    let h = height_map(&HeightParams {
        model: viscous(2.0, 1.0, Frame::Head),
        options: AnalysisOptions {
            grid: 11,
            range: Some(10.0),
            ..Default::default()
        },
    })
    .unwrap();
    assert!(h.beta.is_none() && h.curl[0].len() == 121);
}

#[test]
fn polyline_of_an_animal_path_matches_its_smooth_circle() {
    // A 400-vertex polygon on the amplitude-6 circle encloses (1 − O(1/N²)) of its area.
    let grid = Grid::symmetric(7.2, 51).unwrap();
    let a = geophase::analysis::SampledModel::new(
        &viscous(2.0, 1.0, Frame::Mean),
        grid,
        &MpcParams::default(),
    )
    .unwrap();
    let hf = a.height(false);
    let c = Circle::new(6.0, 0.0).unwrap();
    let poly = Polyline::new((0..400).map(|k| c.shape(TAU * k as f64 / 400.0)).collect()).unwrap();
    let (s, p) = (hf.integrate(&c).unwrap(), hf.integrate(&poly).unwrap());
    assert!((s[0] - p[0]).abs() < 1e-3 * s[0].abs(), "{s:?} {p:?}");
    let f = Fourier::from_circle(&c, 3).unwrap();
    assert!((hf.integrate(&f).unwrap()[0] - s[0]).abs() < 1e-12);
}

#[test]
fn exp_map_correction_improves_turning_gaits_in_mpc() {
    // SI e^{ξ̄T}: moving with the cycle-averaged velocity along an arc instead of a straight
    // line. For the offset (turning) gaits it moves the lateral prediction towards direct RFT.
    for xc in [2.0, 4.0] {
        let p = PredictParams {
            model: viscous(2.0, 0.73, Frame::Mpc),
            amplitude: 8.0,
            offset: xc,
            ..Default::default()
        };
        let r = predict(&p).unwrap();
        let err = |d: &geophase::analysis::Displacement| (d.dx - r.rft.dx).hypot(d.dy - r.rft.dy);
        println!(
            "x_c {xc}: GM err {:.5}, exp-map err {:.5}",
            err(&r.geometric),
            err(&r.exp_map)
        );
        assert!(err(&r.exp_map) < err(&r.geometric));
    }
}

#[test]
fn mpc_does_not_depend_on_the_starting_frame() {
    // The mpc frame is a property of the system, not of the frame A was sampled in: from the
    // head and from the mean frame the solve must reach the same A'_θ and the same pointwise
    // |A'_x|² + |A'_y|² (the only freedom left is a constant rotation, which mixes x and y).
    // A_θ of the two frames differs by ∇θ̄ with θ̄ linear in α, so A'_θ agrees to the solver
    // tolerance (~2e-9). The translational part differs by the gauge of the centroid r̄(α),
    // whose finite differences are O(h²): 4.1e-2, 1.1e-2, 2.7e-3 of the scale on 31², 61²,
    // 121² (measured), hence 2e-2 on 61².
    let grid = Grid::symmetric(8.0, 61).unwrap();
    let mpc_from = |frame| {
        let a = geophase::analysis::SampledModel::new(
            &viscous(2.0, 1.0, frame),
            grid,
            &MpcParams::default(),
        )
        .unwrap();
        minimum_perturbation(&a.base, &MpcParams::default()).unwrap()
    };
    let (h, m) = (mpc_from(Frame::Head), mpc_from(Frame::Mean));
    let v = |x: &Mpc, r: usize, c: usize| x.connection.entries[r][c].values().to_vec();
    let scale = v(&m, 2, 0)
        .iter()
        .chain(&v(&m, 2, 1))
        .fold(0.0, |s: f64, a| s.max(a.abs()));
    for c in 0..2 {
        let d = v(&h, 2, c)
            .iter()
            .zip(v(&m, 2, c))
            .fold(0.0, |s: f64, (a, b)| s.max((a - b).abs()));
        println!(
            "head- vs mean-based mpc: A'_θ column {c} differs by {:.2e} of its scale",
            d / scale
        );
        assert!(d < 0.02 * scale, "A'_θ differs by {d} (scale {scale})");
    }
    let tr = |x: &Mpc, k: usize| {
        (0..2)
            .map(|c| v(x, 0, c)[k].powi(2) + v(x, 1, c)[k].powi(2))
            .sum::<f64>()
    };
    let n = grid.m() * grid.m();
    let worst = (0..n)
        .map(|k| (tr(&h, k) - tr(&m, k)).abs())
        .fold(0.0, f64::max);
    let top = (0..n).map(|k| tr(&m, k)).fold(0.0, f64::max);
    println!(
        "head- vs mean-based mpc: |A'_xy|² differs by {:.2e} of its scale",
        worst / top
    );
    assert!(worst < 0.02 * top, "{worst} vs {top}");
}
