//! A scalar field over the (w1, w2) shape space drawn as filled contours with isolines
//! (marching squares with linear interpolation, the `contour` crate), so that it is smooth at
//! any grid size; nodes whose value is not finite (failed solves) are drawn as grey cells; an
//! optional vector field (e.g. a row (A_c,w1, A_c,w2) of the local connection) as a quiver.
//! Layout: `values[i * m + j]` at (`axis[i]`, `axis[j]`), i = w1 index, as in the bindings.

use super::axes::Plane;
use super::palette::{diverging, BLACK, MASKED};
use super::pen::{drawn, Pen, Rect};
use super::{abs_max, bad_input};
use crate::error::Result;
use contour::ContourBuilder;
use plotters::prelude::*;

/// Filled contour levels between −vmax and vmax (an even number keeps 0 on a level).
const BANDS: usize = 16;
/// Quiver arrows per axis at most.
const ARROWS: usize = 15;

/// An m × m field on the square grid `axis` × `axis`.
#[derive(Clone, Debug)]
pub struct Field {
    pub axis: Vec<f64>,
    pub values: Vec<f64>,
}

impl Field {
    pub fn new(axis: Vec<f64>, values: Vec<f64>) -> Result<Self> {
        let m = axis.len();
        if m < 2 || values.len() != m * m {
            return Err(bad_input(format!(
                "field: {} values do not form a {m}×{m} grid",
                values.len()
            )));
        }
        if axis.iter().any(|a| !a.is_finite()) || axis.windows(2).any(|w| w[1] <= w[0]) {
            return Err(bad_input("field: the axis must be finite and increasing"));
        }
        Ok(Field { axis, values })
    }

    /// Largest |value| over the finite nodes: the colour scale runs over −vmax..vmax.
    pub fn vmax(&self) -> f64 {
        abs_max(&self.values)
    }

    pub fn step(&self) -> f64 {
        (self.axis[self.axis.len() - 1] - self.axis[0]) / (self.axis.len() - 1) as f64
    }

    /// The plotted range of either axis: the grid plus half a cell on each side.
    pub fn extent(&self) -> std::ops::Range<f64> {
        let h = self.step();
        self.axis[0] - h / 2.0..self.axis[self.axis.len() - 1] + h / 2.0
    }

    /// Draws the filled contours, the isolines and the masked cells on `chart`, coloured
    /// by [`diverging`] over −vmax..vmax.
    pub fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>, plane: &Plane, vmax: f64) -> Result<()> {
        let m = self.axis.len();
        let h = self.step();
        // The contour crate wants row-major in y (w2) with the value of index x at x + ½.
        let mut grid = vec![0.0; m * m];
        for i in 0..m {
            for j in 0..m {
                let v = self.values[i * m + j];
                grid[j * m + i] = if v.is_finite() { v } else { 0.0 };
            }
        }
        let builder = ContourBuilder::new(m, m, true)
            .x_origin(self.axis[0] - h / 2.0)
            .y_origin(self.axis[0] - h / 2.0)
            .x_step(h)
            .y_step(h);
        let dv = 2.0 * vmax / BANDS as f64;
        let thresholds: Vec<f64> = (1..BANDS).map(|k| -vmax + dv * k as f64).collect();
        let ext = self.extent();
        pen.rect(
            cell(plane, (ext.start, ext.start), (ext.end, ext.end)),
            diverging(-vmax + dv / 2.0, vmax).filled(),
        )?;
        // Superlevel sets painted in ascending order; holes are cut as keyholes, so that they
        // keep the lower levels painted before.
        let contours = builder.contours(&grid, &thresholds).map_err(drawn)?;
        for contour in &contours {
            let color = diverging(contour.threshold() + dv / 2.0, vmax);
            for ring in contour.geometry().0.iter().map(keyhole) {
                pen.polygon(ring.into_iter().map(|p| plane.at(p)), color)?;
            }
        }
        let lines = builder.lines(&grid, &thresholds).map_err(drawn)?;
        for line in &lines {
            let zero = line.threshold().abs() < dv / 4.0;
            let style = pen.stroke(
                BLACK.mix(if zero { 0.8 } else { 0.35 }),
                if zero { 1.5 } else { 0.75 },
            );
            for ls in &line.geometry().0 {
                pen.path(ls.0.iter().map(|c| plane.at((c.x, c.y))), style)?;
            }
        }
        for k in (0..m * m).filter(|&k| !self.values[k].is_finite()) {
            let (a, b) = (self.axis[k / m], self.axis[k % m]);
            let r = cell(
                plane,
                (a - h / 2.0, b - h / 2.0),
                (a + h / 2.0, b + h / 2.0),
            );
            pen.rect(r, MASKED.filled())?;
        }
        Ok(())
    }

    /// Draws the vector field (u, v) (same layout as the values) as arrows on a subsampled
    /// grid, the longest one cell of the subsampled grid long; masked nodes (value not
    /// finite: a failed solve) get no arrow.
    pub fn draw_quiver<DB: DrawingBackend>(
        &self,
        pen: &Pen<DB>,
        plane: &Plane,
        u: &[f64],
        v: &[f64],
    ) -> Result<()> {
        let m = self.axis.len();
        if u.len() != m * m || v.len() != m * m {
            return Err(bad_input(
                "quiver: the vector field does not match the grid",
            ));
        }
        let stride = m.div_ceil(ARROWS).max(1);
        let mut nodes: Vec<usize> = (0..m)
            .step_by(stride)
            .flat_map(|i| (0..m).step_by(stride).map(move |j| i * m + j))
            .collect();
        let shown = |k: usize| self.values[k].is_finite() && u[k].is_finite() && v[k].is_finite();
        nodes.retain(|&k| shown(k));
        let longest = nodes
            .iter()
            .map(|&k| u[k].hypot(v[k]))
            .fold(0.0f64, f64::max);
        if longest == 0.0 {
            return Ok(());
        }
        let scale = 0.9 * stride as f64 * self.step() / longest;
        let style = pen.stroke(BLACK.mix(0.75), 1.0);
        for &k in &nodes {
            let (x, y) = (self.axis[k / m], self.axis[k % m]);
            let (dx, dy) = (u[k] * scale, v[k] * scale);
            let tip = (x + dx, y + dy);
            // Arrowhead: two strokes at ±25° back from the tip, a third of the shaft long.
            let head = |sign: f64| {
                let (c, sn) = (0.906f64, sign * 0.423f64);
                (
                    tip.0 - (c * dx - sn * dy) / 3.0,
                    tip.1 - (sn * dx + c * dy) / 3.0,
                )
            };
            pen.path([(x, y), tip].map(|p| plane.at(p)), style)?;
            pen.path([head(1.0), tip, head(-1.0)].map(|p| plane.at(p)), style)?;
        }
        Ok(())
    }
}

/// The pixel box of the data box with corners `a`, `b`.
pub(crate) fn cell(plane: &Plane, a: (f64, f64), b: (f64, f64)) -> Rect {
    let (p, q) = (plane.at(a), plane.at(b));
    Rect {
        left: p.0.min(q.0),
        top: p.1.min(q.1),
        right: p.0.max(q.0),
        bottom: p.1.max(q.1),
    }
}

/// One ring for a polygon with holes: the exterior, then each hole entered and left along a
/// zero-width cut from the exterior's first point (holes run the other way round, so the
/// non-zero fill rule leaves them empty).
pub(crate) fn keyhole(polygon: &geo_types::Polygon<f64>) -> Vec<(f64, f64)> {
    let pt = |c: &geo_types::Coord<f64>| (c.x, c.y);
    let mut ring: Vec<(f64, f64)> = polygon.exterior().0.iter().map(pt).collect();
    let Some(&start) = ring.first() else {
        return ring;
    };
    for hole in polygon.interiors() {
        ring.extend(hole.0.iter().map(pt));
        if let Some(first) = hole.0.first() {
            ring.push(pt(first));
        }
        ring.push(start);
    }
    ring
}
