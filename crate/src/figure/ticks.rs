//! Tick labels of every axis and colour bar: plain notation with as many decimals as the
//! axis span needs, scientific notation only for spans below 10⁻³ or above 10⁵ of the
//! largest magnitude (the same exponent on every tick of the axis), and a value within
//! 10⁻⁹ of the span of zero printed as "0", so round-off never reads "3.47e-18", "0.00e0" or
//! "-0.0". Tick values sit at 1-2-5 steps no finer than a tenth of the span (what the label
//! digits assume); the axes take the finest step whose labels do not collide. Units: those of
//! the axis.

/// Below this fraction of the axis span a tick value is zero (round-off of the tick grid or
/// of a symmetric field, ~10⁻¹⁶ relative, far below one pixel of any axis).
const ZERO: f64 = 1e-9;

/// The label of tick `v` on an axis from `lo` to `hi`.
pub(crate) fn tick(v: f64, lo: f64, hi: f64) -> String {
    let span = (hi - lo).abs();
    let big = lo.abs().max(hi.abs());
    if !v.is_finite() || !big.is_finite() || big == 0.0 {
        return format!("{v}");
    }
    if v.abs() <= ZERO * span.max(f64::MIN_POSITIVE) {
        return "0".to_string();
    }
    // Plotters puts up to ten ticks on an axis at 1-2-5 steps of about span / 10: one digit
    // below that step tells every tick apart; trailing zeros go.
    let step = if span > 0.0 { span / 10.0 } else { big };
    let digits = 1 - step.log10().floor() as i32;
    let exponent = big.log10().floor() as i32;
    if (-3..5).contains(&exponent) {
        let text = trim(format!("{v:.*}", digits.clamp(0, 8) as usize));
        // "-0" after rounding a tiny negative tick is zero too.
        return if text == "-0" { "0".to_string() } else { text };
    }
    let m = v / 10f64.powi(exponent);
    format!(
        "{}e{exponent}",
        trim(format!("{m:.*}", (digits + exponent).clamp(0, 6) as usize))
    )
}

/// The 1-2-5 steps (…, 0.1, 0.2, 0.5, 1, 2, …) from the first ≥ span / 10 up to the first
/// above the span, finest first (none for an empty or non-finite span).
pub(crate) fn steps(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    if !(span > 0.0 && span.is_finite()) {
        return Vec::new();
    }
    let mut decade = 10f64.powf((span / 10.0).log10().floor());
    let mut out = Vec::new();
    loop {
        for m in [1.0, 2.0, 5.0] {
            let s = m * decade;
            if s >= span / 10.0 * (1.0 - 1e-9) {
                out.push(s);
                if s > span {
                    return out;
                }
            }
        }
        decade *= 10.0;
    }
}

/// The multiples of `step` inside lo..=hi (a hair of round-off allowed at both ends).
pub(crate) fn at(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let eps = 1e-9 * (hi - lo);
    let first = ((lo - eps) / step).ceil() as i64;
    let last = ((hi + eps) / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// "0.2500" → "0.25", "4.0" → "4".
fn trim(text: String) -> String {
    if !text.contains('.') {
        return text;
    }
    text.trim_end_matches('0').trim_end_matches('.').to_string()
}

#[cfg(test)]
mod tests {
    use super::{at, steps, tick};
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test(unsupported = test)]
    fn round_off_is_zero_and_never_negative_zero() {
        assert_eq!(tick(3.47e-18, -0.01, 0.01), "0");
        assert_eq!(tick(-1e-17, -1.0, 1.0), "0");
        assert_eq!(tick(0.0, -0.02, 0.02), "0");
        assert_eq!(tick(-0.0004, -10.0, 10.0), "0");
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn plain_notation_with_the_decimals_of_the_step() {
        assert_eq!(tick(0.01, -0.02, 0.02), "0.01");
        assert_eq!(tick(-0.005, -0.02, 0.02), "-0.005");
        assert_eq!(tick(4.0, -8.0, 8.0), "4");
        assert_eq!(tick(0.25, 0.0, 1.0), "0.25");
        assert_eq!(tick(12.0, 0.0, 100.0), "12");
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn one_exponent_for_tiny_and_huge_axes() {
        assert_eq!(tick(2e-5, -4e-5, 4e-5), "2e-5");
        assert_eq!(tick(-4e-5, -4e-5, 4e-5), "-4e-5");
        assert_eq!(tick(1.5e-5, 0.0, 4e-6 * 10.0), "1.5e-5");
        assert_eq!(tick(3e6, 0.0, 5e6), "3e6");
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn steps_run_from_a_tenth_of_the_span_past_the_span() {
        let s = steps(-8.4, 8.4);
        // span 16.8: 1.68 → first 1-2-5 step 2, then 5, 10, 20 (the first above the span).
        assert_eq!(s, vec![2.0, 5.0, 10.0, 20.0]);
        assert_eq!(at(-8.4, 8.4, 5.0), vec![-5.0, 0.0, 5.0]);
        assert_eq!(at(0.0, 1.0, 0.25 * 4.0), vec![0.0, 1.0]);
        assert!(steps(1.0, 1.0).is_empty() && steps(0.0, f64::NAN).is_empty());
    }
}
