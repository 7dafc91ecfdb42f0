//! The species view's heatmap over shape space ([`MapFigure`], the `svg_map` export): an
//! m × m field, row-major (`values[i·m + j]` at w1 = lo + i·h, w2 = lo + j·h, h = (hi − lo)/(m − 1)),
//! drawn as cells over the square [lo − h/2, hi + h/2]², diverging colours on [−vmax, vmax] or
//! sequential on [0, vmax] (residuals), with serpenoid gaits (the core's circle) on top.
//! Sizes in SVG px.

use crate::error::Result;
use crate::figure::chart::{map, Map};
use crate::figure::colorbar::Colorbar;
use crate::figure::field::cell;
use crate::figure::height::GaitSpec;
use crate::figure::legend::Legend;
use crate::figure::palette::{diverging, magnitude, BLACK};
use crate::figure::pen::Pen;
use crate::figure::{abs_max, bad_input, gait_path, svg, Figure, Placed};
use plotters::prelude::*;
use serde::Deserialize;

/// A heatmap over shape space.
#[derive(Debug, Deserialize)]
pub struct MapFigure {
    pub title: String,
    pub m: usize,
    pub lo: f64,
    pub hi: f64,
    pub values: Vec<f64>,
    #[serde(default)]
    pub gaits: Vec<GaitSpec>,
    /// Colour range [0, vmax] instead of the symmetric [−vmax, vmax] (for residuals).
    #[serde(default)]
    pub sequential: bool,
    #[serde(default = "super::width")]
    pub width: u32,
    #[serde(default = "super::height")]
    pub height: u32,
}

impl MapFigure {
    /// The SVG text.
    pub fn svg(&self) -> Result<String> {
        svg(self, self.width, self.height)
    }
}

impl Figure for MapFigure {
    fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>) -> Result<Placed> {
        let m = self.m;
        if m < 2
            || self.values.len() != m * m
            || self.hi.partial_cmp(&self.lo) != Some(std::cmp::Ordering::Greater)
        {
            return Err(bad_input("map values do not form an m×m grid over lo < hi"));
        }
        let gaits = self
            .gaits
            .iter()
            .map(GaitSpec::circle)
            .collect::<Result<Vec<_>>>()?;
        let h = (self.hi - self.lo) / (m - 1) as f64;
        let vmax = abs_max(&self.values);
        let shade = |v: f64| {
            if self.sequential {
                magnitude(v, vmax)
            } else {
                diverging(v, vmax)
            }
        };
        let chart = Map {
            title: &self.title,
            range: self.lo - h / 2.0..self.hi + h / 2.0,
            bar: Colorbar {
                lo: if self.sequential { 0.0 } else { -vmax },
                hi: vmax,
                unit: "",
                color: &shade,
            },
            legend: &Legend::default(),
        };
        map(pen, &chart, |plane| {
            let at = |i: usize| self.lo + h * i as f64;
            for (k, &v) in self.values.iter().enumerate() {
                let (a, b) = (at(k / m), at(k % m));
                let r = cell(
                    plane,
                    (a - h / 2.0, b - h / 2.0),
                    (a + h / 2.0, b + h / 2.0),
                );
                pen.rect(r, shade(v).filled())?;
            }
            for g in &gaits {
                pen.path(
                    gait_path(g).into_iter().map(|p| plane.at(p)),
                    pen.stroke(BLACK, 2.0),
                )?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure::svg_placed;
    use crate::figure::testing::paths;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test(unsupported = test)]
    fn a_map_draws_its_cells_and_round_gaits() {
        let m = 9;
        let f = MapFigure {
            title: "map".into(),
            m,
            lo: -8.0,
            hi: 8.0,
            values: (0..m * m).map(|k| (k % m) as f64 - 4.0).collect(),
            gaits: vec![GaitSpec {
                amplitude: 6.0,
                offset: 0.0,
            }],
            sequential: false,
            width: 480,
            height: 360,
        };
        let (out, placed) = svg_placed(&f, 480, 360).unwrap();
        let gait = paths(&out)
            .into_iter()
            .find(|p| p.points.len() == 201)
            .unwrap();
        let xs: Vec<f64> = gait.points.iter().map(|p| p.0).collect();
        let ys: Vec<f64> = gait.points.iter().map(|p| p.1).collect();
        let span = |v: &[f64]| {
            v.iter().fold(f64::MIN, |a, b| a.max(*b)) - v.iter().fold(f64::MAX, |a, b| a.min(*b))
        };
        // Diameter 12 of the 18-wide range, the same in pixels on both axes (± 2 %).
        assert!((span(&xs) / span(&ys) - 1.0).abs() < 0.02);
        assert!((span(&xs) / placed.width - 12.0 / 18.0).abs() < 0.02);
        let bad = MapFigure {
            values: vec![0.0; 3],
            ..f
        };
        assert!(svg_placed(&bad, 480, 360).is_err());
    }
}
