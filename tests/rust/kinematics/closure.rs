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
    for (noise, two, tol) in [(0.0, 0.999, 0.01), (0.001, 0.97, 0.03), (0.005, 0.95, 0.05), (0.01, 0.9, 0.10)] {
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
        assert!((lambda * WAVES - 1.0).abs() < tol, "noise {noise}: lambda_s/L {lambda}");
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
        assert!((d.mean / truth - 1.0).abs() < 0.03, "noise {noise}: {} vs {truth}", d.mean);
        let f = r.motion.observed.frequency.unwrap();
        // 60 frames per cycle at 50 fps.
        assert!((f.mean - 50.0 / 60.0).abs() < 0.01 * 50.0 / 60.0, "{f:?}");
    }
}
