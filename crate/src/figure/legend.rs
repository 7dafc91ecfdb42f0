//! The one legend of every figure, and where it goes: in the first corner of the plot box
//! whose legend box touches no data mark (no curve segment, no marker), otherwise in a strip
//! below the chart, outside the data. A figure whose data fills its box (a field) always
//! gets the strip.

use super::axes::{layout, Axes, Plane, PAD};
use super::palette::{BLACK, WHITE};
use super::pen::{Anchor, Pen, Rect};
use super::text::{width, LINE};
use crate::error::Result;
use plotters::prelude::*;

/// Font size of the entries (CSS px).
pub const SIZE: f64 = 11.0;
const SWATCH: f64 = 18.0;
const INSET: f64 = 5.0;
/// Space between entries side by side in the strip.
const SPREAD: f64 = 14.0;

/// How an entry shows its series.
#[derive(Clone, Copy, Debug)]
pub enum Swatch {
    Line(RGBColor),
    Dashed(RGBColor),
    /// A translucent band (20 % opacity, as drawn).
    Band(RGBColor),
    Dot(RGBColor),
    Ring(RGBColor),
    Cross(RGBColor),
    Triangle(RGBColor),
}

/// Labelled entries.
#[derive(Default)]
pub struct Legend {
    pub entries: Vec<(String, Swatch)>,
}

/// The data as drawn, in CSS px: curve segments and markers (centre, radius).
#[derive(Default)]
pub struct Marks {
    pub segments: Vec<((f64, f64), (f64, f64))>,
    pub points: Vec<((f64, f64), f64)>,
}

impl Marks {
    /// Adds a polyline of data points through `plane`, broken at non-finite points.
    pub fn line(&mut self, plane: &Plane, pts: impl IntoIterator<Item = (f64, f64)>) {
        let mut last: Option<(f64, f64)> = None;
        for p in pts {
            if !(p.0.is_finite() && p.1.is_finite()) {
                last = None;
                continue;
            }
            let q = plane.at(p);
            if let Some(l) = last {
                self.segments.push((l, q));
            }
            last = Some(q);
        }
    }

    pub fn point(&mut self, plane: &Plane, p: (f64, f64), radius: f64) {
        if p.0.is_finite() && p.1.is_finite() {
            self.points.push((plane.at(p), radius));
        }
    }

    /// Whether any mark touches `r`.
    pub fn hit(&self, r: &Rect) -> bool {
        self.segments.iter().any(|&(a, b)| r.crosses(a, b))
            || self.points.iter().any(|&((x, y), d)| {
                r.overlaps(&Rect {
                    left: x - d,
                    top: y - d,
                    right: x + d,
                    bottom: y + d,
                })
            })
    }
}

impl Legend {
    pub fn push(&mut self, label: impl Into<String>, swatch: Swatch) {
        self.entries.push((label.into(), swatch));
    }

    fn entry_width(label: &str) -> f64 {
        SWATCH + 5.0 + width(label, SIZE)
    }

    fn row() -> f64 {
        SIZE * LINE + 3.0
    }

    /// Entry offsets from the legend's top-left and its size, rows no wider than `max`
    /// (0: one entry per row).
    fn arrange(&self, max: f64) -> (Vec<(f64, f64)>, (f64, f64)) {
        let (mut x, mut y, mut w) = (INSET, INSET, 0.0f64);
        let mut at = Vec::new();
        for (label, _) in &self.entries {
            let ew = Self::entry_width(label);
            if x > INSET && x + ew + INSET > max {
                (x, y) = (INSET, y + Self::row());
            }
            at.push((x, y));
            w = w.max(x + ew + INSET);
            x += ew + SPREAD;
        }
        (at, (w, y + Self::row() + INSET - 3.0))
    }

    /// Draws the entries in `r` (as placed by [`place`]), on a white box when inside a plot.
    pub fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>, r: Rect, boxed: bool) -> Result<()> {
        if boxed {
            pen.rect(r, WHITE.filled())?;
            pen.rect(r, pen.stroke(BLACK.mix(0.6), 1.0))?;
        }
        let (at, _) = self.arrange(if boxed { 0.0 } else { r.width() + 1.0 });
        for ((label, swatch), (dx, dy)) in self.entries.iter().zip(at) {
            let (x, y) = (r.left + dx, r.top + dy + Self::row() / 2.0 - 1.5);
            let mid = (x + SWATCH / 2.0, y);
            match *swatch {
                Swatch::Line(c) => pen.path([(x, y), (x + SWATCH, y)], pen.stroke(c, 2.5))?,
                Swatch::Dashed(c) => {
                    pen.path([(x, y), (x + 7.0, y)], pen.stroke(c, 2.0))?;
                    pen.path([(x + 11.0, y), (x + SWATCH, y)], pen.stroke(c, 2.0))?;
                }
                Swatch::Band(c) => pen.rect(
                    Rect {
                        left: x,
                        top: y - 5.0,
                        right: x + SWATCH,
                        bottom: y + 5.0,
                    },
                    c.mix(0.2).filled(),
                )?,
                Swatch::Dot(c) => pen.circle(mid, 4.0, c.filled())?,
                Swatch::Ring(c) => pen.circle(mid, 4.0, pen.stroke(c, 2.0))?,
                Swatch::Cross(c) => {
                    let s = pen.stroke(c, 2.0);
                    pen.path([(mid.0 - 5.0, y), (mid.0 + 5.0, y)], s)?;
                    pen.path([(mid.0, y - 5.0), (mid.0, y + 5.0)], s)?;
                }
                Swatch::Triangle(c) => pen.polygon(
                    [
                        (mid.0, y - 5.0),
                        (mid.0 - 5.0, y + 4.0),
                        (mid.0 + 5.0, y + 4.0),
                    ],
                    c,
                )?,
            }
            pen.text(
                label,
                (x + SWATCH + 5.0, y),
                SIZE,
                Anchor::Left,
                BLACK,
                false,
            )?;
        }
        Ok(())
    }
}

/// Where the legend goes.
pub struct Placement {
    pub plane: Plane,
    /// The legend's box; `inside`: in a corner of the plot box.
    pub legend: Option<(Rect, bool)>,
}

/// Lays `axes` out in `outer` with `legend`: in the first free corner of the plot box
/// (upper left, upper right, lower left, lower right, then the top and bottom middles) given
/// the data `marks` drawn on a plane, else in a strip below. `fills`: the data covers the
/// whole box, so only the strip will do.
pub fn place(
    axes: &Axes,
    outer: Rect,
    legend: &Legend,
    fills: bool,
    marks: impl Fn(&Plane) -> Marks,
) -> Placement {
    if legend.entries.is_empty() {
        return Placement {
            plane: layout(axes, outer),
            legend: None,
        };
    }
    if !fills {
        let plane = layout(axes, outer);
        let m = marks(&plane);
        let (_, (w, h)) = legend.arrange(0.0);
        let r = plane.rect;
        let (l, t) = (r.left + 6.0, r.top + 6.0);
        let (rl, bt) = (r.right - 6.0 - w, r.bottom - 6.0 - h);
        let cl = (r.left + r.right - w) / 2.0;
        for (x, y) in [(l, t), (rl, t), (l, bt), (rl, bt), (cl, t), (cl, bt)] {
            let b = Rect {
                left: x,
                top: y,
                right: x + w,
                bottom: y + h,
            };
            if x >= r.left && b.right <= r.right && !m.hit(&b) {
                return Placement {
                    plane,
                    legend: Some((b, true)),
                };
            }
        }
    }
    let (_, (w, h)) = legend.arrange(outer.width() - 2.0 * PAD);
    let above = Rect {
        bottom: outer.bottom - h,
        ..outer
    };
    let plane = layout(axes, above);
    let left = (outer.left + PAD).max((plane.rect.left + plane.rect.right - w) / 2.0);
    let strip = Rect {
        left,
        top: above.bottom - PAD / 2.0,
        right: left + w,
        bottom: above.bottom - PAD / 2.0 + h,
    };
    Placement {
        plane,
        legend: Some((strip, false)),
    }
}
