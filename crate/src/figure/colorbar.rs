//! The one colour bar: a vertical bar of the colour map over lo..hi beside the plot box,
//! its tick labels to the right of the bar (never on it) at the finest 1-2-5 step whose
//! labels keep apart, and the unit under it. The strip's width is measured from its labels
//! ([`super::text`]) before the chart is laid out.

use super::axes::{PAD, TICK};
use super::palette::BLACK;
use super::pen::{Anchor, Pen, Rect};
use super::text::{widest, width, LINE};
use super::ticks::{at, steps, tick};
use crate::error::Result;
use plotters::prelude::*;

/// Gap between the plot box and the bar, the bar's width and its tick length (CSS px).
const GAP: f64 = 12.0;
const BAR: f64 = 14.0;
const TICK_LEN: f64 = 3.0;
/// Colour steps of the bar.
const STEPS: usize = 64;

/// A colour bar for values lo..hi.
pub struct Colorbar<'a> {
    pub lo: f64,
    pub hi: f64,
    pub unit: &'a str,
    pub color: &'a dyn Fn(f64) -> RGBColor,
}

impl Colorbar<'_> {
    /// The value range, widened to a hair when flat so that it maps.
    fn range(&self) -> (f64, f64) {
        let hi = if self.hi > self.lo {
            self.hi
        } else {
            self.lo + 1e-300_f64.max(self.lo.abs() * 1e-12)
        };
        (self.lo, hi)
    }

    /// Tick values on a bar `length` px long, one label height and 4 px apart at least.
    fn ticks(&self, length: f64) -> Vec<f64> {
        let (lo, hi) = self.range();
        steps(lo, hi)
            .into_iter()
            .find(|&s| s / (hi - lo) * length >= TICK * LINE + 4.0)
            .map(|s| at(lo, hi, s))
            .unwrap_or_default()
    }

    fn labels(&self, length: f64) -> Vec<(f64, String)> {
        let (lo, hi) = self.range();
        self.ticks(length)
            .into_iter()
            .map(|v| (v, tick(v, lo, hi)))
            .collect()
    }

    /// The strip's width for a bar `length` px long: gap, bar, ticks, labels and padding, or
    /// the unit's width if wider.
    pub fn width(&self, length: f64) -> f64 {
        let labels = self.labels(length);
        let text = widest(labels.iter().map(|(_, t)| t.as_str()), TICK);
        (GAP + BAR + TICK_LEN + 2.0 + text).max(GAP + width(self.unit, TICK)) + PAD
    }

    /// Draws the bar beside `plot` (its top to bottom), starting `GAP` right of it; returns
    /// the boxes of the bar and of each tick label.
    pub fn draw<DB: DrawingBackend>(&self, pen: &Pen<DB>, plot: Rect) -> Result<(Rect, Vec<Rect>)> {
        let (lo, hi) = self.range();
        let bar = Rect {
            left: plot.right + GAP,
            top: plot.top,
            right: plot.right + GAP + BAR,
            bottom: plot.bottom,
        };
        let y = |v: f64| bar.bottom - (v - lo) / (hi - lo) * bar.height();
        let dv = (hi - lo) / STEPS as f64;
        for k in 0..STEPS {
            let v0 = lo + dv * k as f64;
            let cell = Rect {
                top: y(v0 + dv),
                bottom: y(v0),
                ..bar
            };
            pen.rect(cell, (self.color)(v0 + dv / 2.0).filled())?;
        }
        pen.rect(bar, pen.stroke(BLACK, 1.0))?;
        let mut boxes = Vec::new();
        for (v, label) in self.labels(bar.height()) {
            let py = y(v);
            pen.path(
                [(bar.right, py), (bar.right + TICK_LEN, py)],
                pen.stroke(BLACK, 1.0),
            )?;
            let x = bar.right + TICK_LEN + 2.0;
            pen.text(&label, (x, py), TICK, Anchor::Left, BLACK, false)?;
            boxes.push(Rect {
                left: x,
                top: py - TICK * LINE / 2.0,
                right: x + width(&label, TICK),
                bottom: py + TICK * LINE / 2.0,
            });
        }
        pen.text(
            self.unit,
            (bar.left, bar.bottom + 6.0),
            TICK,
            Anchor::TopLeft,
            BLACK,
            false,
        )?;
        Ok((bar, boxes))
    }
}
