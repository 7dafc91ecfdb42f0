//! Closure: midlines exported from direct RFT in the world frame (viscous, drag ratio 2,
//! n = 0.73, κ_mλ_s = 7.9: the paper's C. elegans shape, Table S1), with Gaussian point
//! noise, read back through the default `pca` and `observe`. The truth is what was simulated.

use geophase::kinematics::observe::observe_files;
use geophase::kinematics::{analyze, PcaOptions};
use geophase::physics::{world_midlines, ModelParams, WorldOptions, WorldRun};

const WAVES: f64 = 0.73;
const AMPLITUDE: f64 = 7.9;

/// 4 cycles of 60 frames, 49 points (48 segments), heading 2.1 rad (an arbitrary angle: the
/// results must not depend on it), noise `sd` body lengths.
fn run(noise: f64) -> (WorldRun, String) {
    let swimmer = ModelParams {
        drag_ratio: Some(2.0),
        waves: Some(WAVES),
        segments: Some(48),
        ..Default::default()
    }
    .build()
    .unwrap();
    let o = WorldOptions {
        cycles: 4,
        frames_per_cycle: 60,
        heading: 2.1,
        noise,
        seed: 7,
        ..Default::default()
    };
    let run = world_midlines(&swimmer, AMPLITUDE, 0.0, &o).unwrap();
    let json = run.to_json(o.fps, "rft");
    (run, json)
}

fn pca_of(json: &str) -> geophase::kinematics::PcaReport {
    analyze(
        &[("rft.json".to_string(), json)],
        &PcaOptions {
            include_template: true,
            ..Default::default()
        },
    )
    .unwrap()
}

#[test]
fn default_pca_recovers_the_simulated_template_through_noise() {
    // Tolerances: noise-free, the PCA of a serpenoid is exact up to the resampling and the
    // curvature's O(ds²) (~1e-3); with noise, the aim of the brief: two modes ≥ 0.95 and λ_s,
    // κ_mλ_s within 5 % at 0.5 % of the body length; 1 % is reported, with a looser bound.
    for (noise, two, tol) in [
        (0.0, 0.999, 0.01),
        (0.001, 0.97, 0.03),
        (0.005, 0.95, 0.05),
        (0.01, 0.9, 0.10),
    ] {
        let (_, json) = run(noise);
        let r = pca_of(&json);
        let t = r.template.clone().flatten().unwrap();
        let frac = r.variance_fraction[0] + r.variance_fraction[1];
        let lambda = r.lambda_s / r.body_length;
        eprintln!(
            "noise {noise}: two modes {frac:.4}, lambda_s/L {lambda:.4} (true {:.4}), kappa_m lambda_s {:.3} (true {AMPLITUDE}), waves {:.3}, smoothing {:?}",
            1.0 / WAVES,
            t.radius.mean,
            r.fit[0].waves,
            r.smoothing
        );
        assert!(frac >= two, "noise {noise}: two modes {frac}");
        assert!(
            (lambda * WAVES - 1.0).abs() < tol,
            "noise {noise}: lambda_s/L {lambda}"
        );
        assert!(
            (t.radius.mean / AMPLITUDE - 1.0).abs() < tol,
            "noise {noise}: kappa_m lambda_s {}",
            t.radius.mean
        );
    }
}

#[test]
fn observe_measures_the_simulated_displacement_per_cycle() {
    // The observed pose is the simulation's own mean frame (centroid, mean tangent angle), so
    // noise-free agreement is to the chord-angle mean's O(ds²); with noise, the brief's 3 %.
    for noise in [0.0, 0.005] {
        let (sim, json) = run(noise);
        let r = observe_files(&[("rft.json".to_string(), json)], &PcaOptions::default()).unwrap();
        let d = r.motion.observed.displacement_per_cycle.unwrap();
        let truth = sim.net[0].hypot(sim.net[1]);
        eprintln!(
            "noise {noise}: observed {d:?}, simulated {truth:.5}, rotation {:?}, slip {:?}",
            r.motion.observed.rotation_per_cycle, r.motion.observed.slip
        );
        assert_eq!(r.motion.frame, "world");
        assert!(d.n >= 3, "{d:?}");
        assert!(
            (d.mean / truth - 1.0).abs() < 0.03,
            "noise {noise}: {} vs {truth}",
            d.mean
        );
        let f = r.motion.observed.frequency.unwrap();
        // 60 frames per cycle at 50 fps.
        assert!((f.mean - 50.0 / 60.0).abs() < 0.01 * 50.0 / 60.0, "{f:?}");
    }
}

/// `frames` (each a midline, head first) as a geophase-midlines/1 document at `fps`.
fn doc(frames: &[Vec<[f64; 2]>], fps: f64) -> String {
    let f: Vec<String> = frames
        .iter()
        .map(|p| {
            format!(
                "[{}]",
                p.iter()
                    .map(|q| format!("[{},{}]", q[0], q[1]))
                    .collect::<Vec<_>>()
                    .join(",")
            )
        })
        .collect();
    format!(
        "{{\"format\":\"geophase-midlines/1\",\"fps\":{fps},\"trials\":[{{\"frames\":[{}]}}]}}",
        f.join(",")
    )
}

/// A travelling wave (n = 1, κ_mλ_s = 6, 40 frames per cycle, 3 cycles, 60 points) with each
/// frame centred on its centroid and turned to its mean chord angle (a body-frame file), then
/// placed at the world pose `pose(k)` of frame k.
fn placed(pose: impl Fn(usize) -> [f64; 3]) -> Vec<Vec<[f64; 2]>> {
    (0..120)
        .map(|k| {
            let t = 2.0 * std::f64::consts::PI * k as f64 / 40.0;
            let p =
                geophase::kinematics::serpenoid(6.0 * t.sin(), 6.0 * t.cos(), 1.0, 0.0, 1.0, 60);
            let m = p.len() as f64;
            let c = [
                p.iter().map(|q| q[0]).sum::<f64>() / m,
                p.iter().map(|q| q[1]).sum::<f64>() / m,
            ];
            // Head-ward mean direction (circular mean: the chords point near ±π).
            let chords = p
                .windows(2)
                .map(|w| (w[0][1] - w[1][1]).atan2(w[0][0] - w[1][0]));
            let th = chords
                .clone()
                .map(f64::sin)
                .sum::<f64>()
                .atan2(chords.map(f64::cos).sum::<f64>());
            let g = pose(k);
            let (s, co) = (g[2] - th).sin_cos();
            p.iter()
                .map(|q| {
                    let (x, y) = (q[0] - c[0], q[1] - c[1]);
                    [g[0] + co * x - s * y, g[1] + s * x + co * y]
                })
                .collect()
        })
        .collect()
}

fn observed(frames: &[Vec<[f64; 2]>], fps: f64) -> geophase::kinematics::observe::ObserveReport {
    observe_files(
        &[("x.json".to_string(), doc(frames, fps))],
        &PcaOptions::default(),
    )
    .unwrap()
}

#[test]
fn observed_motion_of_pure_translation_rotation_and_a_wave_in_place() {
    // Pure translation by 0.002 L per frame along the body axis: 0.08 BL per cycle forward,
    // no rotation; the cycle cuts are fractional, so the tolerance is the pose
    // interpolation's (linear in a linear motion: rounding) plus the centring's O(ds²).
    let r = observed(&placed(|k| [0.002 * k as f64, 0.0, 0.0]), 40.0);
    let (d, rot) = (
        r.motion.observed.displacement_per_cycle.unwrap(),
        r.motion.observed.rotation_per_cycle.unwrap(),
    );
    assert!(
        (d.mean - 0.08).abs() < 1e-3 && rot.mean.abs() < 1e-3,
        "{d:?} {rot:?}"
    );
    assert!(r.motion.observed.forward_per_cycle.unwrap().mean > 0.0);
    // Frequency: 40 frames per cycle at 40 fps.
    assert!((r.motion.observed.frequency.unwrap().mean - 1.0).abs() < 1e-3);
    // Pure rotation about the centroid, 0.01 rad per frame: 0.4 rad per cycle, no displacement.
    let r = observed(&placed(|k| [0.3, -0.2, 0.01 * k as f64]), 40.0);
    let (d, rot) = (
        r.motion.observed.displacement_per_cycle.unwrap(),
        r.motion.observed.rotation_per_cycle.unwrap(),
    );
    assert!(
        d.mean < 1e-3 && (rot.mean - 0.4).abs() < 1e-3,
        "{d:?} {rot:?}"
    );
    // A wave travelling in place (the centroid wobbling, no net motion): slip 1 (Gray's
    // definition 1 − V/c: all of the wave slips).
    let r = observed(
        &placed(|k| {
            [
                0.01 * (2.0 * std::f64::consts::PI * k as f64 / 40.0).sin(),
                0.0,
                0.0,
            ]
        }),
        40.0,
    );
    let slip = r.motion.observed.slip.unwrap();
    assert!((slip.mean - 1.0).abs() < 1e-3, "{slip:?}");
    // The same midlines centred every frame: a body frame, said so, no displacement.
    let r = observed(&placed(|_| [0.0, 0.0, 0.0]), 40.0);
    assert_eq!(r.motion.frame, "body");
    assert!(r.motion.observed.displacement_per_cycle.is_none() && r.motion.note.is_some());
}

#[test]
fn the_camera_changes_nothing_and_the_frame_rate_only_time() {
    // Rotating and translating the camera frame is a rigid map of every point: body-frame
    // quantities are invariant (to rounding); a doubled frame rate doubles the frequency.
    let (_, json) = run(0.0);
    let base = observe_files(&[("a.json".to_string(), json)], &PcaOptions::default()).unwrap();
    let (sim, _) = run(0.0);
    let (s, c) = 0.9f64.sin_cos();
    let moved: Vec<Vec<[f64; 2]>> = sim
        .frames
        .iter()
        .map(|p| {
            p.iter()
                .map(|q| [5.0 + c * q[0] - s * q[1], -3.0 + s * q[0] + c * q[1]])
                .collect()
        })
        .collect();
    let other = observed(&moved, 100.0);
    let (a, b) = (&base.motion.observed, &other.motion.observed);
    let close = |x: f64, y: f64| (x - y).abs() < 1e-9 * x.abs().max(1.0);
    assert!(
        close(
            a.displacement_per_cycle.unwrap().mean,
            b.displacement_per_cycle.unwrap().mean
        ),
        "{a:?} {b:?}"
    );
    assert!(close(
        a.rotation_per_cycle.unwrap().mean,
        b.rotation_per_cycle.unwrap().mean
    ));
    assert!(close(a.slip.unwrap().mean, b.slip.unwrap().mean));
    assert!(
        close(2.0 * a.frequency.unwrap().mean, b.frequency.unwrap().mean),
        "{a:?} {b:?}"
    );
}

#[test]
fn calibration_recovers_the_drag_ratio_from_noisy_midlines() {
    use geophase::analysis::{calibrate, CalibrateParams};
    // The simulated drag ratio 2 from the measured template and forward displacement of the
    // 0.5 %-noise file; the brief's 5 %.
    let (_, json) = run(0.005);
    let r = observe_files(&[("rft.json".to_string(), json)], &PcaOptions::default()).unwrap();
    let (t, fwd) = (
        r.template.unwrap(),
        r.motion.observed.forward_per_cycle.unwrap(),
    );
    let c = calibrate(&CalibrateParams {
        model: ModelParams {
            waves: Some(t.waves),
            ..Default::default()
        },
        fit: "drag_ratio".into(),
        amplitude: t.amplitude,
        offset: t.offset,
        observed: fwd.mean,
        observed_sd: fwd.sd,
        ..Default::default()
    })
    .unwrap();
    eprintln!("calibrated {c:?} from template {t:?} forward {fwd:?}");
    assert!((c.fitted["drag_ratio"] / 2.0 - 1.0).abs() < 0.05, "{c:?}");
    // The paper's worm: n 0.73, κ_mλ_s 7.9, 0.20 ± 0.06 BL per cycle (Table S1).
    let worm = calibrate(&CalibrateParams {
        model: ModelParams {
            waves: Some(0.73),
            ..Default::default()
        },
        fit: "drag_ratio".into(),
        amplitude: 7.9,
        observed: 0.20,
        observed_sd: 0.06,
        ..Default::default()
    })
    .unwrap();
    eprintln!("worm: {worm:?}");
    // Direct RFT gives 0.102 BL at drag ratio 1.5 and 0.25 at 2.5 (README), so the fit lies
    // between them.
    assert!((1.5..2.5).contains(&worm.fitted["drag_ratio"]), "{worm:?}");
}
