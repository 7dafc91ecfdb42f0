//! Calibration: the value of one substrate parameter at which direct RFT of the measured
//! template moves the body as far per cycle as the animal did.
//!
//! f(p) = Δx_RFT(p) − D_obs, with Δx_RFT the forward net displacement per cycle (along the
//! body axis at the cycle's start) of the circle gait (n, κ_mλ_s, x_c) by
//! [`crate::physics::simulate`] and D_obs the observed forward displacement per cycle (BL,
//! [`crate::kinematics::observe`]); signed, so that a law that swims backwards in part of
//! the range (a drag ratio below 1) cannot give a second root. f is sampled at [`SAMPLES`] points over the
//! parameter's range (the catalogue's, or the one given; log-spaced when it spans more than a
//! decade), the first sign change is bracketed and refined by the Illinois variant of
//! regula falsi to |Δp| ≤ 1e-6 · p. The interval is the parameter at D_obs ∓ sd (clamped to the
//! range when beyond it). The geometric prediction (height-function integral, [`predict`])
//! is reported at the fitted value. A D_obs outside the sampled |Δ_RFT| is refused, with the
//! reachable range (f is not assumed monotonic: the first sign change from the low end is
//! taken). Units: BL per cycle; the parameter in its catalogue unit.

use crate::analysis::predict::{predict, Displacement, PredictParams};
use crate::error::{Error, Result};
use crate::physics::params::ModelParams;
use crate::physics::simulate::{simulate, DEFAULT_STEPS};
use crate::physics::solve::SolverStats;
use crate::physics::substrate::{param_of, Param};
use crate::shape::gait::Circle;

/// Samples of f over the range before the root is bracketed.
pub const SAMPLES: usize = 9;
/// Fraction of the catalogue range by which the search starts inside an open lower bound
/// (a parameter that must be > 0 is not evaluated at 0; 10⁻⁶ of the range changes no result
/// beyond the root tolerance).
const OPEN_BOUND_NUDGE: f64 = 1e-6;
/// hi/lo above which the samples are spaced logarithmically (evenly spaced samples of a range
/// over several decades would leave all but one of them in the top decade).
const LOG_SPACING_RATIO: f64 = 10.0;
/// Relative bracket width at which the regula falsi stops (10⁻⁶: far below the spread of any
/// measured displacement, which the interval reports).
const ROOT_TOLERANCE: f64 = 1e-6;
/// Regula falsi iterations before giving up: a cap against a misbehaving f, not a tolerance
/// (the Illinois variant converges superlinearly on a bracketed root).
const ROOT_ITERATIONS: usize = 100;

/// Inputs of `calibrate`.
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(default)]
pub struct CalibrateParams {
    /// Substrate, other parameters and body.
    #[serde(flatten)]
    pub model: ModelParams,
    /// The parameter to fit (a catalogue key of the substrate, e.g. `drag_ratio`).
    pub fit: String,
    /// Search range [lo, hi] (default: the catalogue's).
    pub range: Option<[f64; 2]>,
    /// κ_mλ_s of the measured template.
    pub amplitude: f64,
    /// x_c of the measured template.
    pub offset: f64,
    /// Observed forward displacement per cycle, BL.
    pub observed: f64,
    /// Its sd over cycles, BL.
    pub observed_sd: f64,
}

impl Default for CalibrateParams {
    fn default() -> Self {
        CalibrateParams {
            model: ModelParams::default(),
            fit: String::new(),
            range: None,
            amplitude: 0.0,
            offset: 0.0,
            observed: f64::NAN,
            observed_sd: 0.0,
        }
    }
}

/// Result of `calibrate`.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Calibration {
    /// `{PARAM: value}`.
    pub fitted: std::collections::BTreeMap<String, f64>,
    /// The parameter at observed ∓ sd.
    pub interval: [f64; 2],
    /// `{mean, sd}` observed, BL per cycle.
    pub observed: [f64; 2],
    /// Direct RFT at the fitted value.
    pub rft: Displacement,
    /// Height-function prediction at the fitted value.
    pub geometric: Displacement,
    /// Δx_RFT over the search range (min, max of the samples).
    pub reachable: [f64; 2],
    /// The search range.
    pub range: [f64; 2],
    /// Direct RFT runs.
    pub evaluations: usize,
}

fn with(model: &ModelParams, key: &str, value: f64) -> Result<ModelParams> {
    let mut v = serde_json::to_value(model).map_err(|e| Error::Internal(e.to_string()))?;
    v[key] = serde_json::Value::from(value);
    serde_json::from_value(v).map_err(|e| Error::param(key, e.to_string()))
}

impl CalibrateParams {
    /// Every check [`calibrate`] makes before its first direct-RFT run: the fitted parameter
    /// (its catalogue entry), the observation, the template's circle and the search range.
    pub fn checked(&self) -> Result<(&'static Param, Circle, [f64; 2])> {
        let substrate = self.model.substrate();
        let spec = param_of(substrate, &self.fit).map_err(|_| {
            let keys: Vec<&str> = substrate.spec().params.iter().map(|q| q.key).collect();
            Error::param(
                "fit",
                format!(
                    "`{}` is not a parameter of {} (its parameters: {})",
                    self.fit,
                    substrate.name(),
                    keys.join(", ")
                ),
            )
        })?;
        if matches!(self.fit.as_str(), "segments" | "directions") {
            return Err(Error::param(
                "fit",
                format!("`{}` is a count, not a value to fit", self.fit),
            ));
        }
        if !self.observed.is_finite() {
            return Err(Error::param(
                "observed",
                format!(
                    "must be a forward displacement per cycle in BL, got {}",
                    self.observed
                ),
            ));
        }
        if !(self.observed_sd.is_finite() && self.observed_sd >= 0.0) {
            return Err(Error::param(
                "observed_sd",
                format!("must be ≥ 0, got {}", self.observed_sd),
            ));
        }
        let gait = Circle::new(self.amplitude, self.offset)?;
        let lowest = if spec.min_exclusive {
            spec.min + (spec.max - spec.min) * OPEN_BOUND_NUDGE
        } else {
            spec.min
        };
        let [lo, hi] = self.range.unwrap_or([lowest, spec.max]);
        for x in [lo, hi] {
            // A given range is refused under its own name, not the parameter's.
            spec.check(x).map_err(|e| match e {
                Error::Parameter { message, .. } if self.range.is_some() => {
                    Error::param("range", format!("{lo}:{hi}: each end {message}"))
                }
                e => e,
            })?;
        }
        // Both ends are finite here (`check` refuses NaN and infinities).
        if lo >= hi {
            return Err(Error::param(
                "range",
                format!("needs lo < hi, got {lo}:{hi}"),
            ));
        }
        Ok((spec, gait, [lo, hi]))
    }
}

/// Fits `p.fit` (see the module doc).
pub fn calibrate(p: &CalibrateParams) -> Result<Calibration> {
    let (_, gait, [lo, hi]) = p.checked()?;
    let mut evaluations = 0;
    let mut f = |x: f64| -> Result<f64> {
        evaluations += 1;
        let swimmer = with(&p.model, &p.fit, x)?.build()?;
        let net = simulate(&swimmer, &gait, DEFAULT_STEPS, &mut SolverStats::default())?.net;
        Ok(net[0])
    };
    let log = lo > 0.0 && hi / lo > LOG_SPACING_RATIO;
    let at = |k: usize| {
        let u = k as f64 / (SAMPLES - 1) as f64;
        if log {
            lo * (hi / lo).powf(u)
        } else {
            lo + u * (hi - lo)
        }
    };
    let xs: Vec<f64> = (0..SAMPLES).map(at).collect();
    let ys: Vec<f64> = xs.iter().map(|&x| f(x)).collect::<Result<_>>()?;
    let (ymin, ymax) = ys.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, &y| {
        (a.0.min(y), a.1.max(y))
    });
    let root = |target: f64, f: &mut dyn FnMut(f64) -> Result<f64>| -> Result<Option<f64>> {
        let Some(k) = (0..SAMPLES - 1).find(|&k| (ys[k] - target) * (ys[k + 1] - target) <= 0.0)
        else {
            return Ok(None);
        };
        let (mut a, mut b, mut fa, mut fb) = (xs[k], xs[k + 1], ys[k] - target, ys[k + 1] - target);
        let mut side = 0;
        for _ in 0..ROOT_ITERATIONS {
            if fa == 0.0 {
                return Ok(Some(a));
            }
            let c = (a * fb - b * fa) / (fb - fa);
            if !c.is_finite() || (b - a).abs() <= ROOT_TOLERANCE * c.abs().max(1e-12) {
                return Ok(Some(if c.is_finite() { c } else { 0.5 * (a + b) }));
            }
            let fc = f(c)? - target;
            if fc * fb < 0.0 {
                (a, fa) = (b, fb);
                side = 0;
            } else {
                // Illinois: halve the kept end's value when it is kept twice.
                side += 1;
                if side >= 2 {
                    fa *= 0.5;
                }
            }
            (b, fb) = (c, fc);
            if fb == 0.0 {
                return Ok(Some(b));
            }
        }
        Ok(Some(b))
    };
    let value = root(p.observed, &mut f)?.ok_or_else(|| {
        Error::param(
            "fit",
            format!(
                "{} in [{lo}, {hi}] cannot reach {} BL per cycle: direct RFT of this template moves it {ymin:.4} to {ymax:.4} BL per cycle forward",
                p.fit, p.observed
            ),
        )
    })?;
    let edge = |target: f64| {
        if (target - ys[0]).abs() < (target - ys[SAMPLES - 1]).abs() {
            lo
        } else {
            hi
        }
    };
    let bound = |t: f64, f: &mut dyn FnMut(f64) -> Result<f64>| -> Result<f64> {
        Ok(root(t, f)?.unwrap_or_else(|| edge(t)))
    };
    let a = bound(p.observed - p.observed_sd, &mut f)?;
    let b = bound(p.observed + p.observed_sd, &mut f)?;
    let model = with(&p.model, &p.fit, value)?;
    let prediction = predict(&PredictParams {
        model,
        amplitude: p.amplitude,
        offset: p.offset,
        ..Default::default()
    })?;
    Ok(Calibration {
        fitted: [(p.fit.clone(), value)].into_iter().collect(),
        interval: [a.min(b), a.max(b)],
        observed: [p.observed, p.observed_sd],
        rft: prediction.rft,
        geometric: prediction.geometric,
        reachable: [ymin, ymax],
        range: [lo, hi],
        evaluations: evaluations + 1,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn worm(observed: f64) -> CalibrateParams {
        CalibrateParams {
            model: ModelParams {
                waves: Some(0.73),
                ..Default::default()
            },
            fit: "drag_ratio".into(),
            amplitude: 7.9,
            observed,
            observed_sd: 0.02,
            ..Default::default()
        }
    }

    #[test]
    fn the_fit_recovers_the_drag_ratio_that_made_the_displacement() {
        let swimmer = ModelParams {
            waves: Some(0.73),
            drag_ratio: Some(2.0),
            ..Default::default()
        }
        .build()
        .unwrap();
        let net = simulate(
            &swimmer,
            &Circle::new(7.9, 0.0).unwrap(),
            DEFAULT_STEPS,
            &mut SolverStats::default(),
        )
        .unwrap()
        .net;
        let c = calibrate(&worm(net[0])).unwrap();
        // Same integrator at the root: only the root finder's 1e-6 tolerance separates them.
        assert!((c.fitted["drag_ratio"] - 2.0).abs() < 1e-4, "{c:?}");
        assert!(c.interval[0] < 2.0 && 2.0 < c.interval[1], "{c:?}");
        assert!((c.geometric.bl / c.rft.bl - 1.0).abs() < 0.05, "{c:?}");
    }

    #[test]
    fn an_unreachable_displacement_names_the_reachable_range() {
        let e = calibrate(&worm(5.0)).unwrap_err().to_string();
        assert!(
            e.contains("cannot reach 5 BL") && e.contains("forward"),
            "{e}"
        );
        let e = calibrate(&CalibrateParams {
            fit: "depth".into(),
            ..worm(0.1)
        })
        .unwrap_err()
        .to_string();
        assert!(e.contains("not a parameter of viscous"), "{e}");
    }
}
