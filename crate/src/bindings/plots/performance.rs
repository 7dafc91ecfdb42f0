//! Displacement per cycle against κ_mλ_s (Fig. 3 of Rieser, Chong et al. 2024): geometric
//! prediction (line), direct RFT (markers), for a preset the animal's mean ± sd, and
//! optionally uncertainty bands behind them: min..max of the curve over varied parameters
//! (`curve_band`, crate::analysis::bands), one shaded region per estimate, in BL per cycle.

use super::{
    bad_input, chart, drawn, finite_runs, legend, nullable, read, render_measured, Axes, PixelBox,
    Plot, Scale, PALETTE,
};
use crate::bindings::science::svg::{color, Shade};
use crate::error::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;
use std::cell::Cell;
use wasm_bindgen::prelude::*;

#[derive(Deserialize)]
pub(crate) struct Component {
    #[serde(deserialize_with = "nullable")]
    pub dx: f64,
}

#[derive(Deserialize)]
pub(crate) struct PredictionPoint {
    pub amplitude: f64,
    pub geometric: Component,
    /// Absent (or null) while the direct RFT check is still computing.
    #[serde(default)]
    pub rft: Option<Component>,
}

/// The gait being edited: a marker at its amplitude for a centred or offset circle, else (an
/// ellipse, a drawn path) a horizontal line at its value.
#[derive(Deserialize)]
pub(crate) struct CurrentGait {
    #[serde(default)]
    pub amplitude: Option<f64>,
    #[serde(deserialize_with = "nullable")]
    pub value: f64,
}

#[derive(Deserialize)]
pub(crate) struct Animal {
    pub amplitude: f64,
    pub displacement: f64,
    #[serde(default)]
    pub displacement_sd: f64,
}

pub(crate) struct Performance {
    pub points: Vec<PredictionPoint>,
    pub animal: Option<Animal>,
    pub gait: Option<CurrentGait>,
    pub y_label: String,
    /// Shaded behind the curves, in order (`color` indexes the figures' series colours).
    pub bands: Vec<Shade>,
    /// Where the plot area landed, set by `draw`.
    pub area: Cell<Option<CurveArea>>,
}

/// Where the plot area sits on its canvas, so that JS can map values to pixels:
/// `{left, top, width, height}` in CSS pixels of the canvas and the value ranges `x`
/// (κ_mλ_s) and `y` (BL per cycle) that span it, [min, max].
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq)]
pub(crate) struct CurveArea {
    #[serde(flatten)]
    pixels: PixelBox,
    x: [f64; 2],
    y: [f64; 2],
}

impl Plot for Performance {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, s: Scale) -> Result<()> {
        let pts = &self.points;
        let animal = self.animal.as_ref();
        let xmax = pts
            .iter()
            .map(|p| p.amplitude)
            .chain(animal.map(|a| a.amplitude))
            .fold(0.0f64, f64::max)
            * 1.05;
        let measured = animal.into_iter().flat_map(|a| {
            [
                a.displacement - a.displacement_sd,
                a.displacement + a.displacement_sd,
            ]
        });
        let banded = self
            .bands
            .iter()
            .flat_map(|b| b.lo.iter().chain(&b.hi).copied());
        let current = self.gait.as_ref().map(|g| g.value);
        let ys = pts
            .iter()
            .flat_map(|p| std::iter::once(p.geometric.dx).chain(p.rft.as_ref().map(|r| r.dx)));
        let ys = ys
            .chain(measured)
            .chain(banded)
            .chain(current)
            .filter(|v| v.is_finite());
        let (ymin, ymax) = ys.fold((0.0f64, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
        let pad = (ymax - ymin).max(1e-9) * 0.1;
        let axes = Axes {
            title: "Displacement per cycle",
            x_desc: "κm λs",
            y_desc: &self.y_label,
            y_area: 52.0,
        };
        let (x, y) = (0f64..xmax.max(1e-9), ymin - pad..ymax + pad);
        let mut c = chart(root, s, &axes, x.clone(), y.clone(), true)?;
        self.area.set(Some(CurveArea {
            pixels: PixelBox::of(&c, s),
            x: [x.start, x.end],
            y: [y.start, y.end],
        }));
        for band in &self.bands {
            let fill = color(band.color);
            c.draw_series(
                band.outlines()
                    .into_iter()
                    .map(|o| Polygon::new(o, fill.mix(0.2).filled())),
            )
            .map_err(drawn)?
            .label(band.label.clone())
            .legend(move |(x, y)| {
                Rectangle::new([(x, y - 5), (x + 16, y + 5)], fill.mix(0.2).filled())
            });
        }
        let gm = pts.iter().map(|p| (p.amplitude, p.geometric.dx));
        c.draw_series(finite_runs(gm, BLACK.stroke_width(s.px(2.0))))
            .map_err(drawn)?
            .label("geometric (height function)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK.stroke_width(3)));
        let red = PALETTE[1];
        c.draw_series(pts.iter().filter_map(|p| {
            Some(Circle::new(
                (p.amplitude, p.rft.as_ref()?.dx),
                s.px(4.0),
                red.filled(),
            ))
        }))
        .map_err(drawn)?
        .label("direct RFT")
        .legend(move |(x, y)| Circle::new((x + 8, y), 4, red.filled()));
        if let Some(a) = animal {
            let blue = PALETTE[0];
            let bar = [
                (a.amplitude, a.displacement - a.displacement_sd),
                (a.amplitude, a.displacement + a.displacement_sd),
            ];
            c.draw_series(LineSeries::new(bar, blue.stroke_width(s.px(2.0))))
                .map_err(drawn)?;
            c.draw_series(std::iter::once(Cross::new(
                (a.amplitude, a.displacement),
                s.px(6.0),
                blue.stroke_width(s.px(2.0)),
            )))
            .map_err(drawn)?
            .label("animal (mean ± sd)")
            .legend(move |(x, y)| Cross::new((x + 8, y), 5, blue.stroke_width(2)));
        }
        if let Some(g) = self.gait.as_ref().filter(|g| g.value.is_finite()) {
            let green = PALETTE[2];
            let style = green.stroke_width(s.px(2.0));
            let series = match g.amplitude.filter(|a| a.is_finite()) {
                Some(a) => c.draw_series(std::iter::once(TriangleMarker::new(
                    (a, g.value),
                    s.px(7.0),
                    green.filled(),
                ))),
                None => c.draw_series(std::iter::once(PathElement::new(
                    vec![(0.0, g.value), (xmax, g.value)],
                    style,
                ))),
            };
            series
                .map_err(drawn)?
                .label("current gait")
                .legend(move |(x, y)| TriangleMarker::new((x + 8, y), 5, green.filled()));
        }
        legend(&mut c, s, SeriesLabelPosition::UpperLeft)
    }
}

/// `plot_performance(target, predictions, animal, y_label, bands, gait)`: displacement per cycle against
/// κ_mλ_s for `[{amplitude, geometric: {dx}, rft: {dx} | null}]` (null: RFT still computing); `animal = {amplitude,
/// displacement, displacement_sd}` (a preset) adds the measured mean ± sd; `y_label`
/// (optional) names the plotted quantity when it is not Δx (√(Δx² + Δy²) for sidewinding);
/// `bands` (optional) `[{label, x, lo, hi, color}]` are shaded behind the curves (`color`: 0
/// grey, 1 red, as the curves; a NaN in `lo` or `hi`, a withheld value, breaks the band);
/// `gait` (optional) `{amplitude | null, value}` marks the gait being edited (a triangle at its
/// amplitude, or a line at its value for a gait that is not a circle). On a canvas it returns
/// the `CurveArea` (SVG: the SVG text).
#[wasm_bindgen]
pub fn plot_performance(
    target: JsValue,
    predictions: JsValue,
    animal: JsValue,
    y_label: Option<String>,
    bands: JsValue,
    gait: JsValue,
) -> std::result::Result<JsValue, JsError> {
    let points: Vec<PredictionPoint> = read(predictions, "predictions")?;
    if points.is_empty() {
        return Err(JsError::new(
            "invalid parameter `plot input`: no predictions to plot",
        ));
    }
    let animal = if animal.is_undefined() || animal.is_null() {
        None
    } else {
        Some(read(animal, "animal")?)
    };
    let gait = if gait.is_undefined() || gait.is_null() {
        None
    } else {
        Some(read(gait, "gait")?)
    };
    let y_label = y_label.unwrap_or_else(|| "Δx (BL / cycle)".into());
    let bands: Vec<Shade> = if bands.is_undefined() || bands.is_null() {
        Vec::new()
    } else {
        read(bands, "bands")?
    };
    for band in &bands {
        band.check()
            .map_err(|e| JsError::new(&bad_input(e).to_string()))?;
    }
    let plot = Performance {
        points,
        animal,
        gait,
        y_label,
        bands,
        area: Cell::new(None),
    };
    render_measured(target, &plot, &plot.area)
}

#[cfg(test)]
mod tests {
    use super::super::{
        svg,
        testing::{count, has_dom},
    };
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    fn curve(bands: Vec<Shade>) -> Performance {
        let points = (1..=5)
            .map(|k| PredictionPoint {
                amplitude: k as f64,
                geometric: Component {
                    dx: 0.01 * k as f64,
                },
                rft: None,
            })
            .collect();
        Performance {
            points,
            animal: None,
            gait: None,
            y_label: "Δx".into(),
            bands,
            area: Cell::new(None),
        }
    }

    fn shade(color: usize) -> Shade {
        let x: Vec<f64> = (1..=5).map(f64::from).collect();
        Shade {
            label: "band".into(),
            lo: x.iter().map(|a| 0.008 * a).collect(),
            hi: x.iter().map(|a| 0.012 * a).collect(),
            x,
            color,
        }
    }

    #[wasm_bindgen_test]
    fn each_band_is_one_shaded_polygon_in_its_colour_behind_the_curve() {
        if !has_dom() {
            return;
        }
        let plain = svg(&curve(Vec::new()), 500, 350).unwrap();
        let banded = svg(&curve(vec![shade(0), shade(1)]), 500, 350).unwrap();
        // One polygon per band, plus a legend swatch (rect) each.
        assert_eq!(count(&banded, "polygon") - count(&plain, "polygon"), 2);
        assert_eq!(count(&banded, "rect") - count(&plain, "rect"), 2);
        // color 0 is black and 1 red (the curves' colours), at 20 % opacity.
        assert!(
            banded.contains(r##"opacity="0.2" fill="#000000""##),
            "grey band missing"
        );
        assert!(
            banded.contains(r##"opacity="0.2" fill="#D62728""##),
            "red band missing"
        );
        // Behind the curve: the band polygons come before the geometric line in the SVG.
        let curve = banded
            .find(r##"stroke="#000000" stroke-width="2""##)
            .expect("the geometric curve");
        assert!(banded.find("<polygon").unwrap() < curve);
    }

    #[wasm_bindgen_test]
    fn a_withheld_point_breaks_the_band_in_two() {
        if !has_dom() {
            return;
        }
        let plain = count(&svg(&curve(Vec::new()), 500, 350).unwrap(), "polygon");
        let mut gap = shade(0);
        gap.lo[2] = f64::NAN; // point 3 of 5 on masked nodes: runs 1–2 and 4–5
        assert_eq!(
            count(&svg(&curve(vec![gap]), 500, 350).unwrap(), "polygon") - plain,
            2
        );
        let mut lone = shade(0);
        lone.hi[1] = f64::NAN; // runs 1 (a single point: no area) and 3–5
        assert_eq!(
            count(&svg(&curve(vec![lone]), 500, 350).unwrap(), "polygon") - plain,
            1
        );
    }

    #[wasm_bindgen_test]
    fn the_axes_take_in_the_band() {
        if !has_dom() {
            return;
        }
        let p = curve(vec![Shade {
            hi: vec![0.5; 5],
            ..shade(0)
        }]);
        svg(&p, 500, 350).unwrap();
        let area = p.area.get().expect("draw records the plot area");
        // The curve alone ends at 0.05; the band's top 0.5 plus 10 % of the span pad.
        assert!((area.y[1] - 0.55).abs() < 1e-12, "{area:?}");
        assert_eq!(area.x, [0.0, 5.25]);
    }
}
