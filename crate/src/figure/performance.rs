//! Displacement per cycle against κ_mλ_s (Fig. 3 of Rieser, Chong et al. 2024): geometric
//! prediction (line), direct RFT (markers), for a preset the animal's mean ± sd, for loaded
//! midlines the displacement observed in them (mean ± sd over cycles, at their measured
//! κ_mλ_s), the gait being edited, and optionally uncertainty bands behind them ([`Shade`]),
//! in BL per cycle.

use super::axes::Axes;
use super::chart::curves;
use super::legend::{Legend, Marks, Swatch};
use super::palette::{series, BLACK, BLUE, GREEN, PURPLE, RED};
use super::pen::Pen;
use super::shade::{Shade, OPACITY};
use super::{finite_extent, finite_runs, nullable, Figure, Placed};
use crate::error::Result;
use plotters::prelude::*;
use serde::Deserialize;

#[derive(Deserialize)]
pub struct Component {
    #[serde(deserialize_with = "nullable")]
    pub dx: f64,
}

#[derive(Deserialize)]
pub struct PredictionPoint {
    pub amplitude: f64,
    pub geometric: Component,
    /// Absent (or null) while the direct RFT check is still computing.
    #[serde(default)]
    pub rft: Option<Component>,
}

/// The gait being edited: a marker at its amplitude for a centred or offset circle, else (an
/// ellipse, a drawn path) a horizontal line at its value.
#[derive(Deserialize)]
pub struct CurrentGait {
    #[serde(default)]
    pub amplitude: Option<f64>,
    #[serde(deserialize_with = "nullable")]
    pub value: f64,
}

/// A measured displacement per cycle, mean ± sd, at the κ_mλ_s it was measured at: a preset's
/// animal (Tables S1/S2) or what loaded midlines show.
#[derive(Deserialize)]
pub struct Animal {
    pub amplitude: f64,
    pub displacement: f64,
    #[serde(default)]
    pub displacement_sd: f64,
}

pub struct Performance {
    pub points: Vec<PredictionPoint>,
    pub animal: Option<Animal>,
    /// Observed in the loaded midlines (a filled purple dot with its sd).
    pub observed: Option<Animal>,
    pub gait: Option<CurrentGait>,
    pub y_label: String,
    /// Shaded behind the curves, in order.
    pub bands: Vec<Shade>,
}

const MARKER: f64 = 4.0;
/// Radius of the observed dot: larger than the RFT markers, so that one on the curve shows.
const OBSERVED: f64 = 6.0;

impl Figure for Performance {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
        for b in &self.bands {
            b.check()?;
        }
        let pts = &self.points;
        let animal = self.animal.as_ref();
        let observed = self
            .observed
            .as_ref()
            .filter(|o| o.amplitude.is_finite() && o.displacement.is_finite());
        let xmax = pts
            .iter()
            .map(|p| p.amplitude)
            .chain(animal.map(|a| a.amplitude))
            .chain(observed.map(|a| a.amplitude))
            .fold(0.0f64, f64::max)
            * 1.05;
        let measured = animal.into_iter().chain(observed).flat_map(|a| {
            [
                a.displacement - a.displacement_sd,
                a.displacement + a.displacement_sd,
            ]
        });
        let ys = pts
            .iter()
            .flat_map(|p| std::iter::once(p.geometric.dx).chain(p.rft.as_ref().map(|r| r.dx)))
            .chain(measured)
            .chain(self.bands.iter().flat_map(Shade::values))
            .chain(self.gait.as_ref().map(|g| g.value))
            .chain([0.0]);
        let (ymin, ymax) = finite_extent(ys).unwrap_or((0.0, 0.0));
        let pad = (ymax - ymin).max(1e-9) * 0.1;
        let axes = Axes {
            title: "Displacement per cycle",
            x_label: "κm λs",
            y_label: &self.y_label,
            x: 0.0..xmax.max(1e-9),
            y: ymin - pad..ymax + pad,
            equal: false,
            grid: true,
        };
        let rft: Vec<(f64, f64)> = pts
            .iter()
            .filter_map(|p| Some((p.amplitude, p.rft.as_ref()?.dx)))
            .filter(|q| q.1.is_finite())
            .collect();
        let gait = self.gait.as_ref().filter(|g| g.value.is_finite());
        let gait_at = gait.map(|g| (g.amplitude.filter(|a| a.is_finite()), g.value));
        let mut legend = Legend::default();
        for b in &self.bands {
            legend.push(b.label.clone(), Swatch::Band(series(b.color)));
        }
        legend.push("geometric (height function)", Swatch::Line(BLACK));
        if !rft.is_empty() {
            legend.push("direct RFT", Swatch::Dot(RED));
        }
        if animal.is_some() {
            legend.push("animal (mean ± sd)", Swatch::Cross(BLUE));
        }
        if observed.is_some() {
            legend.push("observed (mean ± sd)", Swatch::Dot(PURPLE));
        }
        if gait.is_some() {
            legend.push("current gait", Swatch::Triangle(GREEN));
        }
        let marks = |plane: &_| {
            let mut m = Marks::default();
            m.line(plane, pts.iter().map(|p| (p.amplitude, p.geometric.dx)));
            for &q in &rft {
                m.point(plane, q, MARKER);
            }
            for b in &self.bands {
                for o in b.outlines() {
                    m.line(plane, o.iter().copied().chain(o.first().copied()));
                }
            }
            if let Some(a) = animal {
                let (x, y, sd) = (a.amplitude, a.displacement, a.displacement_sd);
                m.line(plane, [(x, y - sd), (x, y + sd)]);
                m.point(plane, (x, y), 6.0);
            }
            if let Some(o) = observed {
                let (x, y, sd) = (o.amplitude, o.displacement, o.displacement_sd);
                m.line(plane, [(x, y - sd), (x, y + sd)]);
                m.point(plane, (x, y), OBSERVED);
            }
            match gait_at {
                Some((Some(a), v)) => m.point(plane, (a, v), 7.0),
                Some((None, v)) => m.line(plane, [(0.0, v), (xmax, v)]),
                None => {}
            }
            m
        };
        curves(pen, &axes, &legend, marks, |plane| {
            for b in &self.bands {
                let fill = series(b.color).mix(OPACITY);
                for o in b.outlines() {
                    pen.polygon(o.into_iter().map(|p| plane.at(p)), fill)?;
                }
            }
            for run in finite_runs(pts.iter().map(|p| (p.amplitude, p.geometric.dx))) {
                pen.path(run.into_iter().map(|p| plane.at(p)), pen.stroke(BLACK, 2.0))?;
            }
            for &q in &rft {
                pen.circle(plane.at(q), MARKER, RED.filled())?;
            }
            if let Some(a) = animal {
                let (x, y, sd) = (a.amplitude, a.displacement, a.displacement_sd);
                let style = pen.stroke(BLUE, 2.0);
                pen.path([(x, y - sd), (x, y + sd)].map(|p| plane.at(p)), style)?;
                let (px, py) = plane.at((x, y));
                pen.path([(px - 6.0, py - 6.0), (px + 6.0, py + 6.0)], style)?;
                pen.path([(px - 6.0, py + 6.0), (px + 6.0, py - 6.0)], style)?;
            }
            if let Some(o) = observed {
                let (x, y, sd) = (o.amplitude, o.displacement, o.displacement_sd);
                let bar = [(x, y - sd), (x, y + sd)].map(|p| plane.at(p));
                pen.path(bar, pen.stroke(PURPLE, 2.0))?;
                pen.circle(plane.at((x, y)), OBSERVED, PURPLE.filled())?;
            }
            match gait_at {
                Some((Some(a), v)) => {
                    let (px, py) = plane.at((a, v));
                    pen.polygon(
                        [(px, py - 7.0), (px - 6.0, py + 5.0), (px + 6.0, py + 5.0)],
                        GREEN,
                    )?
                }
                Some((None, v)) => {
                    let line = [(0.0, v), (xmax, v)].map(|p| plane.at(p));
                    pen.path(line, pen.stroke(GREEN, 2.0))?
                }
                None => {}
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::svg_placed;
    use super::super::testing::{circles, count, polygons};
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
            observed: None,
            gait: None,
            y_label: "Δx".into(),
            bands,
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

    #[wasm_bindgen_test(unsupported = test)]
    fn each_band_is_one_shaded_polygon_in_its_colour_behind_the_curve() {
        let plain = svg_placed(&curve(Vec::new()), 500, 350).unwrap().0;
        let banded = svg_placed(&curve(vec![shade(0), shade(1)]), 500, 350)
            .unwrap()
            .0;
        assert_eq!(count(&banded, "polygon") - count(&plain, "polygon"), 2);
        // color 0 is black and 1 red (the series colours), at 20 % opacity.
        assert!(
            banded.contains(r##"opacity="0.2" fill="#000000""##),
            "grey band missing"
        );
        assert!(
            banded.contains(r##"opacity="0.2" fill="#D62728""##),
            "red band missing"
        );
        // Behind the curve: the band polygons come before the geometric line in the SVG.
        let line = banded
            .find(r##"stroke="#000000" stroke-width="2""##)
            .expect("the geometric curve");
        assert!(banded.find("<polygon").unwrap() < line);
        assert_eq!(
            polygons(&banded)[0].1.len(),
            10,
            "hi out and lo back over 5 points"
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_withheld_point_breaks_the_band() {
        let plain = count(
            &svg_placed(&curve(Vec::new()), 500, 350).unwrap().0,
            "polygon",
        );
        let n = |s: Shade| count(&svg_placed(&curve(vec![s]), 500, 350).unwrap().0, "polygon");
        let mut gap = shade(0);
        gap.lo[2] = f64::NAN; // point 3 of 5 on masked nodes: runs 1–2 and 4–5
        assert_eq!(n(gap) - plain, 2);
        let mut lone = shade(0);
        lone.hi[1] = f64::NAN; // runs 1 (a single point: no area) and 3–5
        assert_eq!(n(lone) - plain, 1);
        let mut ragged = shade(0);
        ragged.lo.pop();
        assert!(svg_placed(&curve(vec![ragged]), 500, 350).is_err());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_axes_take_in_the_band() {
        let p = curve(vec![Shade {
            hi: vec![0.5; 5],
            ..shade(0)
        }]);
        let (_, area) = svg_placed(&p, 500, 350).unwrap();
        // The curve alone ends at 0.05; the band's top 0.5 plus 10 % of the span pad.
        assert!((area.y[1] - 0.55).abs() < 1e-12, "{area:?}");
        assert_eq!(area.x, [0.0, 5.25]);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_observed_dot_sits_at_its_value_and_the_axes_take_in_its_sd() {
        let mut p = curve(Vec::new());
        // Beyond the curve's last amplitude (5) and above its top (0.05): the axes must grow.
        p.observed = Some(Animal {
            amplitude: 7.0,
            displacement: 0.2,
            displacement_sd: 0.1,
        });
        let (svg, area) = svg_placed(&p, 500, 350).unwrap();
        assert!((area.x[1] - 7.0 * 1.05).abs() < 1e-12, "{area:?}");
        // Top: 0.2 + 0.1, plus 10 % of the span from 0 (the axes always hold 0).
        assert!((area.y[1] - (0.3 + 0.03)).abs() < 1e-12, "{area:?}");
        let px = area.left + (7.0 - area.x[0]) / (area.x[1] - area.x[0]) * area.width;
        let py = area.top + (area.y[1] - 0.2) / (area.y[1] - area.y[0]) * area.height;
        let dot = circles(&svg)
            .into_iter()
            .find(|&(_, r)| r == OBSERVED)
            .expect("the observed dot");
        assert!(
            (dot.0 .0 - px).abs() < 1.0 && (dot.0 .1 - py).abs() < 1.0,
            "{dot:?} vs ({px}, {py})"
        );
        assert!(svg.contains("observed (mean ± sd)"), "legend entry");
        p.observed = Some(Animal {
            amplitude: f64::NAN,
            displacement: 0.2,
            displacement_sd: 0.0,
        });
        let (svg, _) = svg_placed(&p, 500, 350).unwrap();
        assert!(
            !svg.contains("observed"),
            "no dot without a measured amplitude"
        );
    }
}
