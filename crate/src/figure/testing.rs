//! Reading back what a figure drew, from its SVG text: the elements the plotters SVG backend
//! writes (`polyline`, `polygon`, `rect`, `circle`, `text`) with their attributes, in CSS px.

use super::pen::Rect;

/// Counts SVG elements of `tag` in `svg`.
pub fn count(svg: &str, tag: &str) -> usize {
    svg.matches(&format!("<{tag} ")).count()
}

/// The attributes of every `<tag …>` element and, for text, its content.
fn elements<'a>(svg: &'a str, tag: &str) -> Vec<(Vec<(&'a str, &'a str)>, &'a str)> {
    let open = format!("<{tag} ");
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find(&open) {
        rest = &rest[i + open.len()..];
        let end = rest.find('>').unwrap_or(rest.len());
        let (head, after) = rest.split_at(end);
        let mut attrs = Vec::new();
        let mut h = head;
        while let Some(eq) = h.find("=\"") {
            let key = h[..eq].trim();
            let v = &h[eq + 2..];
            let close = v.find('"').unwrap_or(v.len());
            attrs.push((key, &v[..close]));
            h = &v[(close + 1).min(v.len())..];
        }
        let body = after
            .get(1..)
            .and_then(|b| b.find('<').map(|j| &b[..j]))
            .unwrap_or("");
        out.push((attrs, body));
    }
    out
}

fn attr<'a>(attrs: &[(&'a str, &'a str)], key: &str) -> &'a str {
    attrs.iter().find(|(k, _)| *k == key).map_or("", |(_, v)| v)
}

fn num(attrs: &[(&str, &str)], key: &str) -> f64 {
    attr(attrs, key).parse().unwrap_or(f64::NAN)
}

fn points(text: &str) -> Vec<(f64, f64)> {
    text.split_whitespace()
        .filter_map(|p| {
            let (x, y) = p.split_once(',')?;
            Some((x.parse().ok()?, y.parse().ok()?))
        })
        .collect()
}

/// A drawn polyline.
#[derive(Debug)]
pub struct Path {
    pub stroke: String,
    pub width: f64,
    pub points: Vec<(f64, f64)>,
}

pub fn paths(svg: &str) -> Vec<Path> {
    elements(svg, "polyline")
        .into_iter()
        .map(|(a, _)| Path {
            stroke: attr(&a, "stroke").to_string(),
            width: num(&a, "stroke-width"),
            points: points(attr(&a, "points")),
        })
        .collect()
}

/// The vertices of every filled polygon, with its fill colour.
pub fn polygons(svg: &str) -> Vec<(String, Vec<(f64, f64)>)> {
    elements(svg, "polygon")
        .into_iter()
        .map(|(a, _)| (attr(&a, "fill").to_string(), points(attr(&a, "points"))))
        .collect()
}

/// The boxes of the filled rectangles (not the background, not outlines).
pub fn rects_filled(svg: &str) -> Vec<Rect> {
    elements(svg, "rect")
        .into_iter()
        .filter(|(a, _)| attr(a, "fill") != "none" && attr(a, "fill") != "#FFFFFF")
        .map(|(a, _)| rect(&a))
        .collect()
}

/// The boxes of the outlined (unfilled) rectangles.
pub fn rects_outlined(svg: &str) -> Vec<Rect> {
    elements(svg, "rect")
        .into_iter()
        .filter(|(a, _)| attr(a, "fill") == "none")
        .map(|(a, _)| rect(&a))
        .collect()
}

fn rect(a: &[(&str, &str)]) -> Rect {
    let (x, y) = (num(a, "x"), num(a, "y"));
    Rect {
        left: x,
        top: y,
        right: x + num(a, "width"),
        bottom: y + num(a, "height"),
    }
}

/// Circles: centre and radius.
pub fn circles(svg: &str) -> Vec<((f64, f64), f64)> {
    elements(svg, "circle")
        .into_iter()
        .map(|(a, _)| ((num(&a, "cx"), num(&a, "cy")), num(&a, "r")))
        .collect()
}

/// A drawn text: its anchor point, anchor and content.
#[derive(Debug)]
pub struct Text {
    pub x: f64,
    pub y: f64,
    pub anchor: String,
    pub text: String,
}

pub fn texts(svg: &str) -> Vec<Text> {
    elements(svg, "text")
        .into_iter()
        .map(|(a, body)| Text {
            x: num(&a, "x"),
            y: num(&a, "y"),
            anchor: attr(&a, "text-anchor").to_string(),
            text: body
                .trim()
                .replace("&apos;", "'")
                .replace("&quot;", "\"")
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&"),
        })
        .collect()
}
