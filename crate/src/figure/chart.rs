//! The two chart layouts every figure uses: a chart of curves (axes, grid, a legend off the
//! data) and a map over shape space (equal aspect, no grid, a colour bar, the legend below).
//! Each takes a closure that draws the data on the laid-out [`Plane`] before the axes go on
//! top, and returns where the plot box landed.

use super::axes::{self, Axes, Plane};
use super::colorbar::Colorbar;
use super::legend::{place, Legend, Marks};
use super::pen::{Pen, Rect};
use super::Placed;
use crate::error::Result;
use plotters::prelude::DrawingBackend;
use std::ops::Range;

/// Draws a chart of `axes` filling the pen's area, with `legend` in a corner free of the
/// data `marks` (else below), the data drawn by `data`.
pub fn curves<DB: DrawingBackend>(
    pen: &Pen<DB>,
    axes: &Axes,
    legend: &Legend,
    marks: impl Fn(&Plane) -> Marks,
    data: impl FnOnce(&Plane) -> Result<()>,
) -> Result<Placed> {
    let outer = pen.bounds();
    let placement = place(axes, outer, legend, false, marks);
    let plane = placement.plane;
    data(&plane)?;
    axes::draw(pen, axes, &plane, outer)?;
    if let Some((r, boxed)) = placement.legend {
        legend.draw(pen, r, boxed)?;
    }
    Ok(plane.placed())
}

/// The pieces of a map over shape space.
pub struct Map<'a> {
    pub title: &'a str,
    /// The same range on w1 and w2.
    pub range: Range<f64>,
    pub bar: Colorbar<'a>,
    pub legend: &'a Legend,
}

/// Draws a map: equal aspect over `range`², the colour bar right of the box and the legend
/// below it, the data drawn by `data`.
pub fn map<DB: DrawingBackend>(
    pen: &Pen<DB>,
    m: &Map,
    data: impl FnOnce(&Plane) -> Result<()>,
) -> Result<Placed> {
    let bounds = pen.bounds();
    // The bar spans the plot box, about the area less title and axis labels.
    let strip = m.bar.width(bounds.height() - 80.0);
    let outer = Rect {
        right: bounds.right - strip,
        ..bounds
    };
    let axes = Axes {
        title: m.title,
        x_label: "w1",
        y_label: "w2",
        x: m.range.clone(),
        y: m.range.clone(),
        equal: true,
        grid: false,
    };
    let placement = place(&axes, outer, m.legend, true, |_| Marks::default());
    let plane = placement.plane;
    data(&plane)?;
    axes::draw(pen, &axes, &plane, outer)?;
    m.bar.draw(pen, plane.rect)?;
    if let Some((r, boxed)) = placement.legend {
        m.legend.draw(pen, r, boxed)?;
    }
    Ok(plane.placed())
}
