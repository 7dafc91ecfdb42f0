//! Synthetic serpenoid midlines: the built-in example and the ground truth of the tests.
//!
//! Convention (the same in every module): body length L, s from the head (0) to the tail (L),
//! κ(s,t)·λ_s = w₁ sin(2πns/L + φ) + w₂ cos(2πns/L + φ) with λ_s = L/n, and the gait
//! w₁ = r sin t + x_c, w₂ = r₂ cos t (r₂ = r unless set), which sends the wave from head to tail. The tangent
//! angle is integrated in closed form and the positions by Simpson's rule on 4 sub-steps per
//! point (error ≲ 1e-10 L for κλ_s ≤ 10), from the head at the origin; each trial is then rotated and translated at random,
//! starts at a random gait phase, and gets Gaussian position noise of sd `noise`·L.
//! Units: positions in the unit of `body_length`; frames are numbered from 0.
//! A small splitmix64 generator with Box–Muller makes the output depend on `seed` only.

use crate::error::{require_finite, require_non_negative, require_positive, require_range, Result};
use crate::kinematics::midline::{RawFrame, Trial};
use std::f64::consts::PI;

/// Parameters of the synthetic example.
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(default)]
pub struct ExampleOptions {
    /// Number of trials (animals).
    pub trials: usize,
    /// Frames per trial.
    pub frames: usize,
    /// Raw midline points per frame.
    pub points: usize,
    /// n: waves along the body.
    pub waves: f64,
    /// r = κ_m λ_s, the gait radius.
    pub amplitude: f64,
    /// Gaussian position noise, in body lengths.
    pub noise: f64,
    /// PRNG seed.
    pub seed: u64,
    /// L, in the output's length unit.
    pub body_length: f64,
    /// Gait cycles per trial.
    pub cycles: f64,
    /// φ, spatial phase of the modes (radians).
    pub phase: f64,
    /// x_c, offset of the gait circle along w₁ (a turning bias).
    pub offset: f64,
    /// Amplitude of w₂ if it differs from w₁'s (an elliptic gait, which fixes the modes).
    pub amplitude2: Option<f64>,
}

impl Default for ExampleOptions {
    fn default() -> Self {
        ExampleOptions {
            trials: 3,
            frames: 120,
            points: 60,
            waves: 1.0,
            amplitude: 6.0,
            // The brief suggested 0.01 L, but curvature is a second derivative: at 60 points
            // (ds ≈ L/59) noise σ adds ≈ √6·σ/ds² ≈ 85/L to κ, swamping a κλ_s = 6 wave. At
            // 1e-4 L (0.1 px on a 1000 px animal) the two modes keep > 90 % of the variance.
            noise: 1e-4,
            seed: 1,
            body_length: 1.0,
            cycles: 2.0,
            phase: 0.0,
            offset: 0.0,
            amplitude2: None,
        }
    }
}

/// splitmix64 (Steele, Lea & Flood 2014): tiny, fast, and good enough for test data.
pub struct SplitMix(u64);

impl SplitMix {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        SplitMix(seed)
    }
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
    }
}

fn check(o: &ExampleOptions) -> Result<()> {
    require_range("trials", o.trials, 1, 1000)?;
    require_range("frames", o.frames, 2, 1_000_000)?;
    require_range("points", o.points, 4, 10_000)?;
    require_positive("waves", o.waves)?;
    require_non_negative("amplitude", o.amplitude)?;
    require_non_negative("noise", o.noise)?;
    require_positive("body_length", o.body_length)?;
    require_non_negative("cycles", o.cycles)?;
    require_finite("phase", o.phase)?;
    require_finite("offset", o.offset)?;
    if let Some(a) = o.amplitude2 {
        require_non_negative("amplitude2", a)?;
    }
    if o.trials * o.frames * o.points > 50_000_000 {
        return Err(crate::error::Error::param(
            "frames",
            "trials × frames × points must be ≤ 5·10⁷",
        ));
    }
    Ok(())
}

/// One noise-free serpenoid midline with gait weights (w₁, w₂), head at the origin,
/// initial tangent along +x; `m` points over length `l`.
pub fn serpenoid(w1: f64, w2: f64, waves: f64, phase: f64, l: f64, m: usize) -> Vec<[f64; 2]> {
    let k = 2.0 * PI * waves / l;
    let lambda = l / waves;
    // θ(s) = ∫₀ˢ κ, in closed form.
    let theta = |s: f64| {
        let x = k * s + phase;
        (w1 * (phase.cos() - x.cos()) + w2 * (x.sin() - phase.sin())) / (k * lambda)
    };
    let sub = 4;
    let h = l / ((m - 1) * sub) as f64;
    let mut p = [0.0, 0.0];
    let mut out = Vec::with_capacity(m);
    out.push(p);
    let mut t0 = theta(0.0);
    for j in 0..(m - 1) * sub {
        let s0 = j as f64 * h;
        let (t1, t2) = (theta(s0 + 0.5 * h), theta(s0 + h));
        p[0] += h / 6.0 * (t0.cos() + 4.0 * t1.cos() + t2.cos());
        p[1] += h / 6.0 * (t0.sin() + 4.0 * t1.sin() + t2.sin());
        if (j + 1) % sub == 0 {
            out.push(p);
        }
        t0 = t2;
    }
    out
}

/// Generates the trials (one [`Trial`] per animal, file name `synthetic`).
pub fn serpenoid_midlines(opts: &ExampleOptions) -> Result<Vec<Trial>> {
    check(opts)?;
    let mut rng = SplitMix::new(opts.seed);
    let l = opts.body_length;
    let mut trials = Vec::with_capacity(opts.trials);
    for tr in 0..opts.trials {
        let rot = 2.0 * PI * rng.uniform();
        let (sr, cr) = rot.sin_cos();
        let shift = [
            (rng.uniform() - 0.5) * 4.0 * l,
            (rng.uniform() - 0.5) * 4.0 * l,
        ];
        let t0 = 2.0 * PI * rng.uniform();
        let mut frames = Vec::with_capacity(opts.frames);
        for f in 0..opts.frames {
            let t = t0 + 2.0 * PI * opts.cycles * f as f64 / opts.frames as f64;
            let w1 = opts.amplitude * t.sin() + opts.offset;
            let w2 = opts.amplitude2.unwrap_or(opts.amplitude) * t.cos();
            let body = serpenoid(w1, w2, opts.waves, opts.phase, l, opts.points);
            let points = body
                .iter()
                .map(|p| {
                    let x = cr * p[0] - sr * p[1] + shift[0] + opts.noise * l * rng.normal();
                    let y = sr * p[0] + cr * p[1] + shift[1] + opts.noise * l * rng.normal();
                    Some([x, y])
                })
                .collect();
            frames.push(RawFrame {
                frame: f as f64,
                t: None,
                line: f + 1,
                points,
            });
        }
        trials.push(Trial {
            file: "synthetic".into(),
            name: format!("synthetic:{}", tr + 1),
            frames,
        });
    }
    Ok(trials)
}

/// The example as a long CSV `trial,frame,point,x,y`, head first (point 0 = head), with
/// about 7 significant digits relative to the body length.
pub fn example_csv(opts: &ExampleOptions) -> Result<String> {
    let trials = serpenoid_midlines(opts)?;
    let digits = (6.0 - opts.body_length.log10().floor()).clamp(0.0, 17.0) as usize;
    let mut out = String::from("trial,frame,point,x,y\n");
    for (ti, trial) in trials.iter().enumerate() {
        for f in &trial.frames {
            for (j, p) in f.points.iter().enumerate() {
                let [x, y] = p.unwrap_or([f64::NAN, f64::NAN]);
                out.push_str(&format!(
                    "{},{},{j},{x:.digits$},{y:.digits$}\n",
                    ti + 1,
                    f.frame
                ));
            }
        }
    }
    Ok(out)
}
