//! Where the model stops applying: shapes at which the backbone crosses itself.
//!
//! RFT sums independent segment forces on a body that moves through the medium; a backbone
//! that passes through itself is no body (for one serpenoid wave it happens above
//! κ_mλ_s ≈ 2π², the plausibility limit of `crate::kinematics::plausibility`). The test is
//! geometric: the polyline of the backbone nodes ([`crate::physics::body::Posture::pos`],
//! BL, any body frame) has two non-adjacent segments that intersect. A gait is checked at
//! [`GAIT_SAMPLES`] shapes along it; the refusal names the flag that set the gait and the
//! limit, the smallest amplitude of a centred circle whose shapes cross
//! ([`coiling_amplitude`], by bisection).

use crate::error::{Error, Result};
use crate::physics::body::{posture, Frame, ShapeBasis};

/// Shapes checked along a gait (the crossing first appears over a phase interval of about
/// 1/8 of the cycle at the limit amplitude, so 64 samples cannot miss it by more than a few
/// per cent in amplitude).
pub const GAIT_SAMPLES: usize = 64;

/// First amplitude of [`coiling_amplitude`]'s doubling search. Any positive value brackets the
/// limit (one that already coils leaves the bisection on [0, it]); 4 is below the one-wave
/// limit 2π² ≈ 19.7, which three doublings then bracket.
const FIRST_AMPLITUDE: f64 = 4.0;
/// Amplitude beyond which [`coiling_amplitude`] stops: far above any undulating animal
/// (κ_mλ_s ≤ 10 in Tables S1/S2), so a body that has not coiled by then cannot.
const LARGEST_AMPLITUDE: f64 = 1e4;
/// Relative width of the bisection's final bracket (0.1 %: the limit is quoted with 3
/// significant digits, and [`GAIT_SAMPLES`] already leaves a few per cent of slack).
const BISECTION_TOLERANCE: f64 = 1e-3;

/// Twice the signed area of the triangle (a, b, c).
fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// True when the segments pq and rs cross properly (each separates the other's ends).
fn cross(p: [f64; 2], q: [f64; 2], r: [f64; 2], s: [f64; 2]) -> bool {
    let (d1, d2) = (orient(p, q, r), orient(p, q, s));
    let (d3, d4) = (orient(r, s, p), orient(r, s, q));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

/// The first pair of non-adjacent segments (indices of their first nodes) of the polyline
/// `pos` that cross, if any. O(N²) in the node count.
pub fn crossing(pos: &[[f64; 2]]) -> Option<(usize, usize)> {
    let n = pos.len();
    for i in 0..n.saturating_sub(1) {
        // Bounding-box rejection keeps the quadratic loop cheap for uncoiled bodies.
        let (p, q) = (pos[i], pos[i + 1]);
        for j in i + 2..n - 1 {
            let (r, s) = (pos[j], pos[j + 1]);
            if p[0].max(q[0]) < r[0].min(s[0]) || r[0].max(s[0]) < p[0].min(q[0]) {
                continue;
            }
            if cross(p, q, r, s) {
                return Some((i, j));
            }
        }
    }
    None
}

/// True when the backbone of `basis` at shape `alpha` crosses itself.
pub fn coils(basis: &ShapeBasis, alpha: [f64; 2]) -> Result<bool> {
    Ok(crossing(&posture(basis, alpha, Frame::Head)?.pos).is_some())
}

/// True when some shape of the centred circle of radius `r` crosses itself.
fn circle_coils(basis: &ShapeBasis, r: f64) -> Result<bool> {
    for k in 0..GAIT_SAMPLES {
        let t = std::f64::consts::TAU * k as f64 / GAIT_SAMPLES as f64;
        if coils(basis, [r * t.sin(), r * t.cos()])? {
            return Ok(true);
        }
    }
    Ok(false)
}

/// The smallest amplitude κ_mλ_s of a centred circular gait with a self-crossing shape, to
/// `BISECTION_TOLERANCE` (`None` when none below `LARGEST_AMPLITUDE` does: a body too
/// short to coil).
pub fn coiling_amplitude(basis: &ShapeBasis) -> Result<Option<f64>> {
    let (mut lo, mut hi) = (0.0, FIRST_AMPLITUDE);
    while !circle_coils(basis, hi)? {
        lo = hi;
        hi *= 2.0;
        if hi > LARGEST_AMPLITUDE {
            return Ok(None);
        }
    }
    while hi - lo > BISECTION_TOLERANCE * hi {
        let mid = 0.5 * (lo + hi);
        if circle_coils(basis, mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(Some(hi))
}

/// Refuses a gait (given by its shapes) on which the body crosses itself, naming `flag`
/// (what the user set: `amplitude`, `to`, `bound`, ...) with its `value` and the limit.
pub fn require_uncoiled(
    basis: &ShapeBasis,
    shapes: impl IntoIterator<Item = [f64; 2]>,
    flag: &str,
    value: f64,
) -> Result<()> {
    for alpha in shapes {
        if coils(basis, alpha)? {
            let limit = match coiling_amplitude(basis)? {
                Some(r) => format!("a centred circular gait coils above about {r:.3}"),
                None => "this body coils only on such shapes".to_string(),
            };
            return Err(Error::param(
                flag,
                format!(
                    "{} puts the body through itself at (w1, w2) = ({}, {}); RFT does not apply to a self-crossing backbone ({limit})",
                    short(value, None),
                    short(alpha[0], Some(3)),
                    short(alpha[1], Some(3))
                ),
            ));
        }
    }
    Ok(())
}

/// Magnitudes from which a number in a message is written in exponent form.
const EXPONENT_FORM: (f64, f64) = (1e-4, 1e6);

/// `v` for a message: as written (`digits` decimals) between the [`EXPONENT_FORM`] bounds,
/// else in exponent form (`1e300`, not 301 digits).
fn short(v: f64, digits: Option<usize>) -> String {
    let plain = v == 0.0 || (EXPONENT_FORM.0..EXPONENT_FORM.1).contains(&v.abs()) || !v.is_finite();
    match (plain, digits) {
        (true, None) => format!("{v}"),
        (true, Some(d)) => format!("{v:.d$}"),
        (false, None) => format!("{v:e}"),
        (false, Some(d)) => format!("{v:.d$e}"),
    }
}

/// The shapes of the circular gait of `amplitude` and `offset` checked by [`require_uncoiled`].
pub fn circle_shapes(amplitude: f64, offset: f64) -> impl Iterator<Item = [f64; 2]> {
    let r = amplitude - offset.abs();
    (0..GAIT_SAMPLES).map(move |k| {
        let t = std::f64::consts::TAU * k as f64 / GAIT_SAMPLES as f64;
        [r * t.sin() + offset, r * t.cos()]
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_or_gently_bent_body_does_not_cross_and_a_loop_does() {
        let basis = ShapeBasis::serpenoid(1.0, 100).unwrap();
        assert!(!coils(&basis, [0.0, 0.0]).unwrap());
        assert!(!coils(&basis, [6.0, 0.0]).unwrap());
        // A constant curvature 2π·1.5 per BL turns 1.5 times: a closed loop and more.
        let circle = ShapeBasis::from_modes(vec![1.0; 101], vec![0.0; 101], 1.0).unwrap();
        assert!(coils(&circle, [1.5 * std::f64::consts::TAU, 0.0]).unwrap());
        assert!(!coils(&circle, [0.9 * std::f64::consts::TAU, 0.0]).unwrap());
    }

    #[test]
    fn huge_or_tiny_numbers_are_written_in_exponent_form() {
        assert_eq!(short(1e300, None), "1e300");
        assert_eq!(short(-2.5e-7, None), "-2.5e-7");
        assert_eq!(short(100000.0, None), "100000");
        assert_eq!(short(12.25, Some(3)), "12.250");
        assert_eq!(short(0.0, Some(3)), "0.000");
        assert_eq!(short(-1e300, Some(3)), "-1.000e300");
        let basis = ShapeBasis::serpenoid(1.0, 100).unwrap();
        let err = require_uncoiled(&basis, circle_shapes(1e300, 0.0), "amplitude", 1e300)
            .unwrap_err()
            .to_string();
        assert!(err.contains("`amplitude`: 1e300 puts"), "{err}");
        assert!(err.len() < 300, "{err}");
    }

    #[test]
    fn one_wave_coils_near_two_pi_squared() {
        // The plausibility limit κ_mλ_s ≈ 2π² ≈ 19.7 for one wave (kinematics/plausibility.rs)
        // comes from the same geometry; the crossing itself sets in somewhat below it.
        let basis = ShapeBasis::serpenoid(1.0, 100).unwrap();
        let r = coiling_amplitude(&basis).unwrap().unwrap();
        assert!(
            r > 8.0 && r < 2.0 * std::f64::consts::PI.powi(2) * 1.2,
            "{r}"
        );
        let err = require_uncoiled(&basis, circle_shapes(1e5, 0.0), "amplitude", 1e5)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("`amplitude`") && err.contains("coils above"),
            "{err}"
        );
        assert!(
            require_uncoiled(&basis, circle_shapes(0.9 * r, 0.0), "amplitude", 0.9 * r).is_ok()
        );
    }
}
