//! The one palette of every figure: series colours (indexed by the `color` of the figure
//! inputs), the grey of masked cells, and the colour maps of fields (red positive as in the
//! paper's height functions, viridis for densities, plasma for time).

use plotters::style::RGBColor;

pub const BLACK: RGBColor = RGBColor(0, 0, 0);
pub const WHITE: RGBColor = RGBColor(255, 255, 255);
/// matplotlib's tab10 red, blue, green and purple (the paper's figures).
pub const RED: RGBColor = RGBColor(214, 39, 40);
pub const BLUE: RGBColor = RGBColor(31, 119, 180);
pub const GREEN: RGBColor = RGBColor(44, 160, 44);
pub const PURPLE: RGBColor = RGBColor(148, 103, 189);

/// Series colours in order: `color: k` of a line, band or cross is `SERIES[k % 5]`.
pub const SERIES: [RGBColor; 5] = [BLACK, RED, BLUE, GREEN, PURPLE];

/// Colour of masked cells (failed solves, NaN values).
pub const MASKED: RGBColor = RGBColor(170, 170, 170);

/// Series colour `k` (cyclic).
pub fn series(k: usize) -> RGBColor {
    SERIES[k % SERIES.len()]
}

fn rgb(c: colorous::Color) -> RGBColor {
    RGBColor(c.r, c.g, c.b)
}

/// Diverging red–blue colour for `v` in −vmax..vmax (red positive, white at 0).
pub fn diverging(v: f64, vmax: f64) -> RGBColor {
    rgb(colorous::RED_BLUE.eval_continuous((0.5 - 0.5 * v / vmax).clamp(0.0, 1.0)))
}

/// White to red for `v` in 0..vmax (a residual: only its size matters).
pub fn magnitude(v: f64, vmax: f64) -> RGBColor {
    rgb(colorous::RED_BLUE.eval_continuous(1.0 - (v / vmax).clamp(0.0, 1.0) * 0.5))
}

/// Sequential colour for `t` in 0..1 (viridis: densities).
pub fn sequential(t: f64) -> RGBColor {
    rgb(colorous::VIRIDIS.eval_continuous(t.clamp(0.0, 1.0)))
}

/// Colour of time `t` in 0..1 along a trajectory (plasma, start dark).
pub fn time(t: f64) -> RGBColor {
    rgb(colorous::PLASMA.eval_continuous(t.clamp(0.0, 1.0)))
}
