//! Drawing in CSS pixels on any plotters backend: every figure lays out in CSS px and the pen
//! scales to backend pixels (`devicePixelRatio` on a canvas, 1 in SVG), so that a figure has
//! the same layout at every resolution. Only backend primitives are used (paths, polygons,
//! rectangles, circles and anchored text), none of plotters' text measurement.

use super::text::FAMILY;
use crate::error::{Error, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// An axis-aligned box in CSS px (y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub left: f64,
    pub top: f64,
    pub right: f64,
    pub bottom: f64,
}

impl Rect {
    pub fn width(&self) -> f64 {
        self.right - self.left
    }
    pub fn height(&self) -> f64 {
        self.bottom - self.top
    }
    /// Whether the two boxes share interior points.
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.left < o.right && o.left < self.right && self.top < o.bottom && o.top < self.bottom
    }
    pub fn contains(&self, (x, y): (f64, f64)) -> bool {
        x > self.left && x < self.right && y > self.top && y < self.bottom
    }
    /// Whether the segment a–b passes through the box (Liang–Barsky clipping).
    pub fn crosses(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, a.0 - self.left),
            (dx, self.right - a.0),
            (-dy, a.1 - self.top),
            (dy, self.bottom - a.1),
        ] {
            if p == 0.0 {
                if q <= 0.0 {
                    return false;
                }
            } else {
                let t = q / p;
                if p < 0.0 {
                    t0 = t0.max(t);
                } else {
                    t1 = t1.min(t);
                }
            }
        }
        t0 < t1
    }
}

pub(crate) fn drawn<E: std::fmt::Debug>(e: E) -> Error {
    Error::Internal(format!("drawing failed: {e:?}"))
}

/// Where a text's anchor sits on it.
#[derive(Clone, Copy)]
pub enum Anchor {
    /// Left end, vertical centre.
    Left,
    /// Right end, vertical centre.
    Right,
    /// Horizontal centre, top.
    Top,
    /// Horizontal centre, vertical centre.
    Centre,
    /// Left end, top.
    TopLeft,
}

/// plotters' SVG backend writes `font-size` as the style's size / 1.24 (its canvas backend
/// writes the size itself), so SVG text is asked for 1.24 times larger.
const SVG_FONT: f64 = 1.24;

/// A drawing area, its scale (backend px per CSS px) and the backend's font-size factor.
pub struct Pen<'a, DB: DrawingBackend> {
    area: &'a DrawingArea<DB, Shift>,
    scale: f64,
    font: f64,
}

impl<'a, DB: DrawingBackend> Pen<'a, DB> {
    /// A pen on a backend that writes font sizes as given (a canvas).
    pub fn new(area: &'a DrawingArea<DB, Shift>, scale: f64) -> Self {
        Pen {
            area,
            scale,
            font: 1.0,
        }
    }

    /// A pen on plotters' SVG backend, at scale 1.
    pub fn svg(area: &'a DrawingArea<DB, Shift>) -> Self {
        Pen {
            area,
            scale: 1.0,
            font: SVG_FONT,
        }
    }

    pub(crate) fn area(&self) -> &DrawingArea<DB, Shift> {
        self.area
    }

    /// The area in CSS px.
    pub fn bounds(&self) -> Rect {
        let (w, h) = self.area.dim_in_pixel();
        Rect {
            left: 0.0,
            top: 0.0,
            right: w as f64 / self.scale,
            bottom: h as f64 / self.scale,
        }
    }

    fn px(&self, (x, y): (f64, f64)) -> (i32, i32) {
        (
            (x * self.scale).round() as i32,
            (y * self.scale).round() as i32,
        )
    }

    /// A stroke of `width` CSS px.
    pub fn stroke(&self, color: impl Color, width: f64) -> ShapeStyle {
        color.stroke_width((width * self.scale).round().max(1.0) as u32)
    }

    pub fn path(
        &self,
        points: impl IntoIterator<Item = (f64, f64)>,
        style: ShapeStyle,
    ) -> Result<()> {
        let pts: Vec<(i32, i32)> = points.into_iter().map(|p| self.px(p)).collect();
        if pts.len() < 2 {
            return Ok(());
        }
        self.area.draw(&PathElement::new(pts, style)).map_err(drawn)
    }

    pub fn polygon(
        &self,
        points: impl IntoIterator<Item = (f64, f64)>,
        color: impl Color,
    ) -> Result<()> {
        let pts: Vec<(i32, i32)> = points.into_iter().map(|p| self.px(p)).collect();
        self.area
            .draw(&Polygon::new(pts, color.filled()))
            .map_err(drawn)
    }

    /// A rectangle filled or outlined with `style`.
    pub fn rect(&self, r: Rect, style: ShapeStyle) -> Result<()> {
        let (a, b) = (self.px((r.left, r.top)), self.px((r.right, r.bottom)));
        self.area
            .draw(&Rectangle::new([a, b], style))
            .map_err(drawn)
    }

    /// A circle of `radius` CSS px.
    pub fn circle(&self, centre: (f64, f64), radius: f64, style: ShapeStyle) -> Result<()> {
        let r = (radius * self.scale).round().max(1.0) as i32;
        self.area
            .draw(&Circle::new(self.px(centre), r, style))
            .map_err(drawn)
    }

    /// `text` at `size` CSS px with its `anchor` at `at`, turned a quarter left if `vertical`.
    pub fn text(
        &self,
        text: &str,
        at: (f64, f64),
        size: f64,
        anchor: Anchor,
        color: RGBColor,
        vertical: bool,
    ) -> Result<()> {
        let pos = match anchor {
            Anchor::Left => Pos::new(HPos::Left, VPos::Center),
            Anchor::Right => Pos::new(HPos::Right, VPos::Center),
            Anchor::Top => Pos::new(HPos::Center, VPos::Top),
            Anchor::Centre => Pos::new(HPos::Center, VPos::Center),
            Anchor::TopLeft => Pos::new(HPos::Left, VPos::Top),
        };
        let mut style = TextStyle::from((FAMILY, size * self.scale * self.font).into_font())
            .color(&color)
            .pos(pos);
        if vertical {
            style = style.transform(FontTransform::Rotate270);
        }
        self.area
            .draw_text(text, &style, self.px(at))
            .map_err(drawn)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[wasm_bindgen_test(unsupported = test)]
    fn a_segment_crosses_a_box_only_through_its_inside() {
        let r = Rect {
            left: 0.0,
            top: 0.0,
            right: 10.0,
            bottom: 10.0,
        };
        assert!(r.crosses((-5.0, 5.0), (15.0, 5.0)), "straight through");
        assert!(r.crosses((5.0, 5.0), (6.0, 6.0)), "inside");
        assert!(!r.crosses((-5.0, -5.0), (-1.0, 20.0)), "left of it");
        assert!(!r.crosses((11.0, -1.0), (20.0, 5.0)), "right of it");
        assert!(!r.crosses((-1.0, 12.0), (12.0, 10.5)), "below it");
        assert!(r.crosses((-1.0, 9.0), (9.0, -1.0)), "across a corner");
    }
}
