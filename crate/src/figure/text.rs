//! Text layout without a DOM: label widths from the advance widths of Helvetica (Adobe's
//! public AFM metrics, in 1/1000 em; Arial and Liberation Sans share them), so that a figure
//! lays out the same natively, in node and in the browser. Every figure names the font
//! [`FAMILY`], which resolves to one of those metric-compatible faces where installed.
//! Units: CSS px.

/// The CSS font family of every label: Arial/Helvetica metrics first, a sans-serif fallback.
pub const FAMILY: &str = "Arial, Helvetica, sans-serif";

/// Line height as a multiple of the font size.
pub const LINE: f64 = 1.2;

/// Advance widths of ASCII 32..=126 in Helvetica (AFM `WX`, 1/1000 em).
const ASCII: [u16; 95] = [
    278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278,
    278, // ' '..'/'
    556, 556, 556, 556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584,
    556, // '0'..'?'
    1015, 667, 667, 722, 722, 667, 611, 778, 722, 278, 500, 667, 556, 833, 722,
    778, // '@'..'O'
    667, 778, 722, 667, 611, 722, 667, 944, 667, 667, 611, 278, 278, 278, 469,
    556, // 'P'..'_'
    333, 556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500, 222, 833, 556,
    556, // '`'..'o'
    556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584, // 'p'..'~'
];

/// Widths of the non-ASCII characters the figures write (Arial's advance widths).
fn other(c: char) -> u16 {
    match c {
        'κ' | 'λ' | 'θ' | 'μ' | 'ξ' | 'ρ' | 'σ' | 'α' | 'β' => 556,
        'Δ' => 668,
        '√' => 549,
        '²' | '³' | '¹' => 333,
        '→' | '—' => 1000,
        '≥' | '≤' => 549,
        '½' => 834,
        '±' | '−' | '×' => 584,
        '–' => 556,
        '·' => 278,
        '′' => 191,
        '°' => 400,
        '∬' | '∫' => 600,
        _ => 556,
    }
}

/// The width of `text` at `size` px.
pub fn width(text: &str, size: f64) -> f64 {
    let em: u32 = text
        .chars()
        .map(|c| match c as u32 {
            32..=126 => u32::from(ASCII[c as usize - 32]),
            _ => u32::from(other(c)),
        })
        .sum();
    em as f64 * size / 1000.0
}

/// The widest of `texts` at `size` px (0 for none).
pub fn widest<'a>(texts: impl IntoIterator<Item = &'a str>, size: f64) -> f64 {
    texts
        .into_iter()
        .map(|t| width(t, size))
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test(unsupported = test)]
    fn digits_are_half_an_em_and_a_little_more() {
        // Helvetica's figures are tabular at 556/1000 em: "0.25" = 3 × 556 + 278 (period).
        assert!((width("0.25", 10.0) - 19.46).abs() < 1e-9);
        assert!((width("-1", 11.0) - 11.0 * (333.0 + 556.0) / 1000.0).abs() < 1e-9);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn widths_add_and_scale_with_the_size() {
        let (a, b) = (width("w1", 12.0), width("Δθ (rad)", 12.0));
        assert!((width("w1Δθ (rad)", 12.0) - a - b).abs() < 1e-9);
        assert!((width("Δθ (rad)", 24.0) - 2.0 * b).abs() < 1e-9);
        assert_eq!(widest(["a", "mm", ""], 10.0), width("mm", 10.0));
    }
}
