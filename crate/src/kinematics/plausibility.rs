//! Plausibility of loaded data: warnings (never errors) for data that parsed but does not
//! look like an undulating midline, so that a mouse's body parts or a unit mix-up do not pass
//! silently as a gait.
//!
//! Checks, each with its threshold's reason:
//! - mode sine fits (v ≈ A sin(2πns/L + φ), [`crate::kinematics::pca`]) with r² < [`MIN_R2`];
//! - λ_s outside [`LAMBDA_RANGE`] body lengths;
//! - a shape amplitude κ_m λ_s above [`MAX_AMPLITUDE`];
//! - files whose length units disagree (pooled κλ_s is unit-free, but body lengths and λ_s
//!   in the report are not);
//! - missing points filled from their neighbours along the body (a note of how many, since
//!   each such point follows a chord rather than the body).

use crate::kinematics::midline::prep::Bridged;
use crate::kinematics::pca::ModeFit;
use std::f64::consts::PI;

/// A sine explains less than half of a mode's variance: the paper's serpenoid modes fit with
/// r² > 0.9 (SI, "Principal components analysis"); 0.5 leaves room for noisy tracking.
pub const MIN_R2: f64 = 0.5;

/// λ_s in body lengths: undulators carry about 0.5 to 3 waves on the body (Rieser, Chong et
/// al. 2024: sidewinders 1.5 waves, 1.2 in differential turns; worms, sandfish and shovel-nosed
/// snakes in between), so λ_s = L/n lies in [0.33, 2]; the range is widened by a factor of 3
/// each way before warning.
pub const LAMBDA_RANGE: [f64; 2] = [0.1, 6.0];

/// κ_m λ_s = 2π θ_m for a serpenoid with tangent-angle amplitude θ_m; above θ_m = π rad the
/// body turns back on itself within half a wave and crosses itself, so no real midline has it.
pub const MAX_AMPLITUDE: f64 = 2.0 * PI * PI;

/// Facts the checks look at.
pub struct Facts<'a> {
    /// Sine fits of the reported modes.
    pub fits: &'a [ModeFit],
    /// λ_s, file units.
    pub lambda_s: f64,
    /// Median body length, file units.
    pub body_length: f64,
    /// Shape amplitude κ_m λ_s (template radius, or the RMS radius of (w₁, w₂)).
    pub amplitude: f64,
    /// (file, length unit) of every file that names its unit.
    pub units: &'a [(String, String)],
    /// Missing points filled from their neighbours along the body.
    pub bridged: Bridged,
}

/// The warnings for `facts`, in a fixed order; empty when nothing looks wrong.
pub fn warnings(facts: &Facts) -> Vec<String> {
    let mut out = Vec::new();
    for (k, f) in facts.fits.iter().enumerate().take(2) {
        if f.r2.is_nan() || f.r2 < MIN_R2 {
            out.push(format!(
                "mode {} sine fit r² = {:.2} < {MIN_R2}: not an undulatory midline? (body parts of a non-undulating animal, or points out of order)",
                k + 1,
                f.r2
            ));
        }
    }
    let ratio = facts.lambda_s / facts.body_length;
    if ratio.is_finite() && !(LAMBDA_RANGE[0]..=LAMBDA_RANGE[1]).contains(&ratio) {
        out.push(format!(
            "λ_s = {:.4} is {ratio:.3} body lengths, outside the plausible {}–{}: check lambda_s or the point order",
            facts.lambda_s, LAMBDA_RANGE[0], LAMBDA_RANGE[1]
        ));
    }
    if facts.amplitude > MAX_AMPLITUDE {
        out.push(format!(
            "shape amplitude κ_m λ_s = {:.1} > {MAX_AMPLITUDE:.1} (a tangent-angle amplitude above π: the body would cross itself): not a midline?",
            facts.amplitude
        ));
    }
    let mut seen: Vec<&(String, String)> = Vec::new();
    for u in facts.units {
        if !seen.iter().any(|s| s.1.eq_ignore_ascii_case(&u.1)) {
            seen.push(u);
        }
    }
    let Bridged { points, frames } = facts.bridged;
    if points > 0 {
        out.push(format!(
            "{points} missing point{} in {frames} frame{} filled with the midpoint of {} neighbours along the body (a point between two present ones; longer gaps and missing ends leave a frame out)",
            if points == 1 { "" } else { "s" },
            if frames == 1 { "" } else { "s" },
            if points == 1 { "its" } else { "their" },
        ));
    }
    if seen.len() > 1 {
        let list: Vec<String> = seen.iter().map(|(f, u)| format!("{f} in {u}")).collect();
        out.push(format!(
            "files disagree in length units ({}): body_length and lambda_s mix them; convert the files to one unit",
            list.join(", ")
        ));
    }
    out
}
