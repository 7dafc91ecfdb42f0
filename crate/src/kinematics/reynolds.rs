//! The Reynolds number of an observed swimmer in water, Re = U L / ν (U the observed speed,
//! L the body length, ν the kinematic viscosity of water), and whether resistive force theory
//! can describe it.
//!
//! Viscous RFT (Gray & Hancock 1955) neglects inertia: it assumes Re ≪ 1, which holds for
//! nematodes (C. elegans: L ≈ 1 mm, U ≈ 0.2 mm/s, Re ≈ 10⁻⁴) and fails for fish and lampreys
//! (Re ~ 10⁴). A midline file knows its length unit and, with times, its speed; it does not
//! know its medium, so the number is the one the animal would have in water: on sand or a
//! solid surface (granular or frictional RFT) it means nothing, and the note says so.
//!
//! Units: U in m/s, L in m, ν in m²/s; the file's length unit converts through
//! [`crate::kinematics::midline::units`] (mm, µm, m, …; pixels have no physical size).

use crate::kinematics::midline::units;

/// Kinematic viscosity of water at 20 °C, m²/s (1.004 × 10⁻⁶; CRC Handbook of Chemistry and
/// Physics, "Viscosity of water").
pub const WATER_NU: f64 = 1.004e-6;

/// Above this Re inertia is no longer negligible, so RFT's assumption Re ≪ 1 fails: at
/// Re = 1 inertial and viscous forces are equal by definition.
pub const RFT_LIMIT: f64 = 1.0;

/// The Reynolds number of the observed motion, in water.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Reynolds {
    /// U L / ν.
    pub value: f64,
    /// ν used, m²/s.
    pub viscosity: f64,
    /// Why RFT does not apply, when `value` exceeds [`RFT_LIMIT`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// Metres per one `unit` of length, or `None` when it is not a length (pixels, none).
pub fn metres_per(unit: &str) -> Option<f64> {
    units::parse(unit)
        .filter(|u| u.length == 1 && u.time == 0 && u.factor.is_finite() && u.factor > 0.0)
        .map(|u| u.factor * 1e-3)
}

/// Re in water of a body of length `body_length` (in `unit`) moving at `speed` body lengths
/// per second; `None` when the unit is not a length or a value is not a finite positive
/// number (a file without times gives speeds per frame, which have no Reynolds number).
pub fn reynolds(speed: f64, body_length: f64, unit: &str) -> Option<Reynolds> {
    let l = body_length * metres_per(unit)?;
    if !(l.is_finite() && l > 0.0 && speed.is_finite() && speed >= 0.0) {
        return None;
    }
    let value = speed * l * l / WATER_NU;
    let note = (value > RFT_LIMIT).then(|| {
        format!(
            "as a swimmer in water this animal has Re = UL/ν ≈ {}: inertia dominates, and \
             resistive force theory assumes Re ≪ 1, so its predictions do not apply to this \
             motion (on sand or a solid surface, water's Re means nothing)",
            significant(value)
        )
    });
    Some(Reynolds {
        value,
        viscosity: WATER_NU,
        note,
    })
}

/// `v` to 2 significant digits, as an integer when ≥ 100 (4.2e4 → "42000").
fn significant(v: f64) -> String {
    if v >= 100.0 {
        let p = 10f64.powi(v.log10().floor() as i32 - 1);
        format!("{}", (v / p).round() * p)
    } else {
        format!("{v:.2}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test(unsupported = test)]
    fn lengths_convert_and_pixels_do_not() {
        assert_eq!(metres_per("mm"), Some(1e-3));
        assert!((metres_per("µm").unwrap() - 1e-6).abs() < 1e-18);
        assert!((metres_per("m").unwrap() - 1.0).abs() < 1e-15);
        assert_eq!(metres_per("px"), None);
        assert_eq!(metres_per("s"), None);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_worm_is_viscous_and_a_lamprey_is_not() {
        // C. elegans: 1 mm, 0.2 BL/s (0.2 mm/s): Re = 2e-4 · 1e-3 / ν ≈ 2e-4, no note.
        let worm = reynolds(0.2, 1.0, "mm").unwrap();
        assert!((worm.value - 0.2 * 1e-6 / WATER_NU).abs() < 1e-15);
        assert!(worm.note.is_none());
        // A 154.8 mm lamprey at 1.75 BL/s (its observed values): U L / ν ≈ 4.2e4.
        let lamprey = reynolds(1.754, 154.8, "mm").unwrap();
        let want = 1.754 * 0.1548 * 0.1548 / WATER_NU;
        assert!((lamprey.value - want).abs() < 1e-9 * want);
        assert!(lamprey.note.unwrap().contains("≈ 42000"));
        assert!(reynolds(1.0, 10.0, "px").is_none());
        assert!(reynolds(f64::NAN, 10.0, "mm").is_none());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn two_significant_digits() {
        assert_eq!(significant(42_123.0), "42000");
        assert_eq!(significant(157.0), "160");
        assert_eq!(significant(12.3), "12.30");
    }
}
