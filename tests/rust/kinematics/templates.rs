//! Synthetic serpenoids with known n, φ, amplitude, offset: sine fits, cycles, templates,
//! and the options that shape the input (gaps, head, fps) and the output (flags).

use geophase::kinematics::midline::prep::Head;
use geophase::kinematics::{analyze_trials, LambdaSMode, PcaOptions, PcaReport};
use geophase::kinematics::{serpenoid, serpenoid_midlines, ExampleOptions};
use std::f64::consts::PI;

fn run(ex: ExampleOptions, opts: PcaOptions) -> PcaReport {
    analyze_trials(serpenoid_midlines(&ex).unwrap(), &opts, "synthetic").unwrap()
}

fn with_cycles() -> PcaOptions {
    PcaOptions {
        include_cycles: true,
        include_template: true,
        ..Default::default()
    }
}

#[test]
fn circular_gait_gives_template_radius() {
    // r = κ_mλ_s = 6 (the brief's example amplitude), noise-free, 3 cycles in 120 frames.
    let ex = ExampleOptions {
        noise: 0.0,
        cycles: 3.0,
        ..Default::default()
    };
    let rep = run(
        ex,
        PcaOptions {
            fps: Some(30.0),
            ..with_cycles()
        },
    );
    let tpl = rep.template.clone().flatten().expect("cycles found");
    // Each trial starts at a random phase and turns 6π: 2 full cycles per trial, 3 trials.
    assert_eq!(tpl.cycles, 6);
    // Template radius within 2 %. The modes are sampled sines with ‖v‖² = N/2, and
    // the spline/curvature error at 60 raw points is ~1e-4, so 2 % is a loose bound.
    assert!(
        (tpl.radius.mean / 6.0 - 1.0).abs() < 0.02,
        "radius {:?}",
        tpl.radius
    );
    // Centred gait: |x_c|, |y_c| ≪ r.
    assert!(tpl.x_c.mean.abs() < 0.05 && tpl.y_c.mean.abs() < 0.05);
    // 40 frames per cycle at 30 fps = 4/3 s; the crossing interpolation error is ≪ 1 frame.
    assert_eq!(tpl.period_unit, "s");
    assert!(
        (tpl.period.mean - 4.0 / 3.0).abs() < 1.0 / 30.0,
        "period {:?}",
        tpl.period
    );
    // The wave runs head → tail, which the sign convention makes clockwise.
    assert_eq!((tpl.clockwise, tpl.counter_clockwise), (6, 0));
    // Per trial: 2 cycles each, same radius.
    let per = rep.trial_templates.as_ref().unwrap();
    assert_eq!(per.len(), 3);
    for t in per {
        let own = t.template.as_ref().unwrap();
        assert_eq!((own.cycles, t.frames_used), (2, 120));
        assert!((own.radius.mean / 6.0 - 1.0).abs() < 0.02);
    }
    assert_eq!(rep.direction, "clockwise");
    assert!((rep.phase_relation - PI / 2.0).abs() < 0.05);
}

fn elliptic(waves: f64) -> PcaReport {
    // An elliptic gait (6 along w₁, 3 along w₂) breaks the sin/cos degeneracy, so mode 1 is
    // sin(2πns/L + φ) itself, with φ = 0.7 rad and an offset x_c = 1.5.
    let ex = ExampleOptions {
        noise: 0.0,
        waves,
        phase: 0.7,
        amplitude2: Some(3.0),
        offset: 1.5,
        cycles: 3.0,
        ..Default::default()
    };
    run(
        ex,
        PcaOptions {
            include_projections: true,
            ..with_cycles()
        },
    )
}

#[test]
fn elliptic_gait_recovers_n_and_phase() {
    for waves in [1.3, 1.5, 2.0] {
        let rep = elliptic(waves);
        let (f1, f2) = (rep.fit[0], rep.fit[1]);
        // n within 2 % (brief); φ within 0.05 rad (the sine fit is exact up to the ~1e-4
        // curvature error); mode 2 = cos = sin(· + π/2).
        assert!((f1.waves / waves - 1.0).abs() < 0.02 && (f2.waves / waves - 1.0).abs() < 0.02);
        assert!(
            (f1.phase - 0.7).abs() < 0.05,
            "n = {waves}: φ₁ = {}",
            f1.phase
        );
        assert!(
            (f2.phase - (0.7 + PI / 2.0)).abs() < 0.05,
            "n = {waves}: φ₂ = {}",
            f2.phase
        );
        // λ_s = L/n from the zero crossings of a sinusoidal κ(s).
        assert!(
            (rep.lambda_s * waves - 1.0).abs() < 0.01,
            "λ_s {}",
            rep.lambda_s
        );
    }
}

#[test]
fn elliptic_gait_recovers_amplitudes_and_offset() {
    // For n a multiple of 1/2, sin and cos over the body are orthogonal with equal norms, so
    // the projections are the generating amplitudes (for other n the serpenoid basis is not
    // orthogonal and PCA's orthogonal modes mix them: 5 % at n = 1.3).
    let rep = elliptic(1.5);
    // The projections trace the ellipse: w₁ ∈ 1.5 ± 6, w₂ ∈ ± 3, within 2 %.
    let w: Vec<&Vec<f64>> = rep
        .projections
        .as_ref()
        .unwrap()
        .iter()
        .flat_map(|p| &p.w)
        .collect();
    let (lo, hi) = w
        .iter()
        .fold((f64::MAX, f64::MIN), |a, v| (a.0.min(v[0]), a.1.max(v[0])));
    assert!(
        ((hi - lo) / 12.0 - 1.0).abs() < 0.02 && ((hi + lo) / 2.0 - 1.5).abs() < 0.12,
        "w₁ ∈ [{lo}, {hi}]"
    );
    let w2max = w.iter().fold(0.0f64, |a, v| a.max(v[1].abs()));
    assert!((w2max / 3.0 - 1.0).abs() < 0.02, "max |w₂| = {w2max}");
    // The circle fit of a centred ellipse keeps its centre: x_c = 1.5 (to 2 % of r).
    let tpl = rep.template.flatten().unwrap();
    assert!(
        (tpl.x_c.mean - 1.5).abs() < 0.12 && tpl.y_c.mean.abs() < 0.12,
        "{:?} {:?}",
        tpl.x_c,
        tpl.y_c
    );
}

#[test]
fn tail_first_input_turns_counter_clockwise_unless_reoriented() {
    let ex = ExampleOptions {
        noise: 0.0,
        ..Default::default()
    };
    let mut trials = serpenoid_midlines(&ex).unwrap();
    trials
        .iter_mut()
        .for_each(|t| t.frames.iter_mut().for_each(|f| f.points.reverse()));
    let rep = analyze_trials(trials.clone(), &PcaOptions::default(), "reversed").unwrap();
    // Read tail first, the wave runs from s = 0 backwards: the path turns the other way.
    assert_eq!(rep.direction, "counter-clockwise");
    let rep = analyze_trials(
        trials,
        &PcaOptions {
            head: Head::Last,
            ..Default::default()
        },
        "reversed",
    )
    .unwrap();
    assert_eq!(
        (rep.direction.as_str(), rep.trials_reversed),
        ("clockwise", 3)
    );
}

#[test]
fn auto_head_follows_the_motion() {
    // A body sliding toward its head (−x, since the serpenoid's head is at the origin and
    // its tail toward +x), listed tail first: `auto` must reverse it.
    let mut trials = serpenoid_midlines(&ExampleOptions {
        trials: 1,
        noise: 0.0,
        ..Default::default()
    })
    .unwrap();
    for (k, f) in trials[0].frames.iter_mut().enumerate() {
        let t = 2.0 * PI * k as f64 / 60.0;
        let body = serpenoid(6.0 * t.sin(), 6.0 * t.cos(), 1.0, 0.0, 1.0, 60);
        f.points = body
            .iter()
            .rev()
            .map(|p| Some([p[0] - 0.01 * k as f64, p[1]]))
            .collect();
    }
    let rep = analyze_trials(
        trials,
        &PcaOptions {
            head: Head::Auto,
            ..Default::default()
        },
        "auto",
    )
    .unwrap();
    assert_eq!(
        (rep.trials_reversed, rep.direction.as_str()),
        (1, "clockwise")
    );
}

#[test]
fn short_gaps_are_filled_long_ones_skipped() {
    let mut trials = serpenoid_midlines(&ExampleOptions {
        trials: 1,
        noise: 0.0,
        ..Default::default()
    })
    .unwrap();
    let frames = &mut trials[0].frames;
    // A 2-frame gap of an interior point, and a 6-frame gap of the tail tip (an end point,
    // which no neighbour along the body can bridge).
    let tail = frames[0].points.len() - 1;
    frames[10].points[5] = None;
    frames[11].points[5] = None;
    (20..26).for_each(|k| frames[k].points[tail] = None);
    let opts = PcaOptions {
        fill_gaps: 2,
        ..Default::default()
    };
    let rep = analyze_trials(trials.clone(), &opts, "gaps").unwrap();
    // The 2-frame gap is filled in time (2 values); the 6-frame one stays missing.
    assert_eq!(
        (
            rep.gaps_filled,
            rep.frames_missing,
            rep.frames_used,
            rep.points_bridged
        ),
        (2, 6, 114, 0)
    );
    // Without filling in time, the interior gap is bridged along the body instead.
    let rep = analyze_trials(trials, &PcaOptions::default(), "gaps").unwrap();
    assert_eq!(
        (rep.gaps_filled, rep.frames_missing, rep.points_bridged),
        (0, 6, 2)
    );
}

#[test]
fn optional_outputs() {
    let opts = PcaOptions {
        include_density: true,
        density_grid: 20,
        include_covariance: true,
        include_projections3: true,
        ..Default::default()
    };
    let rep = run(ExampleOptions::default(), opts);
    let d = rep.density.as_ref().unwrap();
    let h = d.w1[1] - d.w1[0];
    let mass: f64 = d.density.iter().flatten().sum::<f64>() * h * h;
    assert!((mass - 1.0).abs() < 1e-12, "density integrates to {mass}");
    let c = rep.covariance.as_ref().unwrap();
    assert_eq!((c.len(), c[0].len()), (100, 100));
    assert!((c[3][7] - c[7][3]).abs() < 1e-12);
    let p3 = rep.projections3.as_ref().unwrap();
    assert_eq!(p3.len(), 3);
    assert!(p3.iter().all(|p| p.w.iter().all(|w| w.len() == 3)));
    // Default output stays small: no optional field is serialised.
    let small =
        serde_json::to_value(run(ExampleOptions::default(), PcaOptions::default())).unwrap();
    for key in [
        "projections",
        "projections3",
        "cycles",
        "template",
        "trial_templates",
        "density",
        "covariance",
    ] {
        assert!(small.get(key).is_none(), "{key} present by default");
    }
}

#[test]
fn lambda_s_modes() {
    let ex = || ExampleOptions {
        noise: 0.0,
        waves: 1.5,
        ..Default::default()
    };
    let zc = run(ex(), PcaOptions::default());
    let waves = run(
        ex(),
        PcaOptions {
            lambda_s_mode: LambdaSMode::Waves,
            ..Default::default()
        },
    );
    let user = run(
        ex(),
        PcaOptions {
            lambda_s: Some(2.0),
            ..Default::default()
        },
    );
    // Zero crossings and L/n agree for a pure serpenoid (λ_s = 1/1.5), to the fit's 1e-4.
    assert_eq!(
        (
            zc.lambda_s_source.as_str(),
            waves.lambda_s_source.as_str(),
            user.lambda_s_source.as_str()
        ),
        ("zero_crossings", "waves", "user")
    );
    assert!((zc.lambda_s * 1.5 - 1.0).abs() < 1e-3 && (waves.lambda_s * 1.5 - 1.0).abs() < 1e-3);
    assert_eq!(user.lambda_s, 2.0);
    // λ_s only scales κλ_s: the variance fractions do not move.
    assert!((user.variance_fraction[0] - zc.variance_fraction[0]).abs() < 1e-9);
}

#[test]
fn smoothing_rescues_noisy_midlines() {
    // The brief's 0.01 L noise at 60 points: curvature (a second derivative) is mostly
    // noise unless smoothed. Measured: 0.08 of the variance in two modes unsmoothed, 0.90
    // with σ = 0.06 L (which damps an n = 1 wave by only exp(−(2π·0.06)²/2) ≈ 0.93).
    let ex = || ExampleOptions {
        noise: 0.01,
        ..Default::default()
    };
    let raw = run(
        ex(),
        PcaOptions {
            smooth: Some(0.0),
            ..Default::default()
        },
    );
    let smooth = run(
        ex(),
        PcaOptions {
            smooth: Some(0.06),
            ..Default::default()
        },
    );
    // The default chooses its smoothing from the data and removes the noise covariance.
    let auto = run(ex(), PcaOptions::default());
    eprintln!(
        "auto {:?} {:?} {:?}",
        auto.variance_fraction[..3].to_vec(),
        auto.fit,
        auto.smoothing
    );
    assert!(auto.variance_fraction[0] + auto.variance_fraction[1] > 0.9);
    assert!(raw.variance_fraction[0] + raw.variance_fraction[1] < 0.2);
    assert!(smooth.variance_fraction[0] + smooth.variance_fraction[1] > 0.85);
    assert!(smooth.fit.iter().all(|f| (f.waves - 1.0).abs() < 0.05));
}

#[cfg(shared_data)]
#[test]
fn real_gaits_turn_clockwise() {
    use super::data;
    use geophase::kinematics::analyze;
    // Exact interpolation: the values below were measured without smoothing.
    let opts = PcaOptions {
        include_template: true,
        smooth: Some(0.0),
        ..Default::default()
    };
    // Lamprey, 50 Hz with times in the file, swimming forward with the head first: every
    // cycle is clockwise (head-to-tail wave). Measured: 5 cycles, period 0.256 ± 0.017 s,
    // radius κ_mλ_s 2.45 ± 0.07; the tolerances are a tenth of the values.
    let rep = analyze(&[data("lamprey_midline_tytell/lampreydata.csv")], &opts).unwrap();
    let tpl = rep.template.clone().flatten().unwrap();
    assert_eq!(
        (
            rep.direction.as_str(),
            tpl.cycles,
            tpl.clockwise,
            tpl.period_unit.as_str()
        ),
        ("clockwise", 5, 5, "s")
    );
    assert!((tpl.period.mean - 0.256).abs() < 0.026, "{:?}", tpl.period);
    assert!((tpl.radius.mean - 2.45).abs() < 0.25, "{:?}", tpl.radius);
    // The crawling worm, head first, also goes clockwise overall (it reverses at times:
    // measured 9 of 12 cycles clockwise).
    let rep = analyze(
        &[data("wormpose_sample_skeletons/skeletons_long.csv")],
        &opts,
    )
    .unwrap();
    let tpl = rep.template.clone().flatten().unwrap();
    assert_eq!(rep.direction, "clockwise");
    assert!(tpl.clockwise > tpl.counter_clockwise, "{tpl:?}");
}
