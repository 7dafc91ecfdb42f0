//! The project's own JSON midline format, `geophase-midlines/1`:
//!
//! ```json
//! { "format": "geophase-midlines/1",
//!   "units": "mm",
//!   "fps": 50,
//!   "trials": [
//!     { "name": "worm 1",
//!       "t": [0.0, 0.02],
//!       "frames": [ [[x, y], [x, y], ...], null, ... ] } ] }
//! ```
//!
//! `format` and `trials` are required. Each frame lists the midline points head first as
//! `[x, y]` pairs; a `null` frame, a `null` point or a `null` coordinate is missing. `t`
//! (seconds, one per frame) is optional, else the frame index divided by `fps` (optional,
//! file level) when given; `name` defaults to `trial N`. `units` is informational: lengths
//! are reported in it. Errors name the trial, the frame and the point.

use super::sniff::snippet;
use super::wcon::parse_json;
use super::{RawFrame, Trial, MAX_COORDINATE};
use crate::error::{Error, Result};
use serde_json::Value;

/// The value of the `format` key.
pub const FORMAT: &str = "geophase-midlines/1";

fn err(file: &str, message: String) -> Error {
    Error::Parse {
        file: file.to_string(),
        line: None,
        message,
    }
}

fn coord(v: &Value) -> Option<std::result::Result<f64, ()>> {
    match v {
        Value::Null => None,
        Value::Number(n) => Some(n.as_f64().filter(|x| x.abs() <= MAX_COORDINATE).ok_or(())),
        _ => Some(Err(())),
    }
}

/// Reads a `geophase-midlines/1` file.
pub fn read(file: &str, text: &str) -> Result<Vec<Trial>> {
    read_with_units(file, text).map(|r| r.0)
}

/// [`read`], plus the file's `units` (informational, used to warn when files disagree).
pub fn read_with_units(file: &str, text: &str) -> Result<(Vec<Trial>, Option<String>)> {
    let root = parse_json(file, text)?;
    let units = root.get("units").and_then(Value::as_str).map(snippet);
    Ok((trials(file, &root)?, units))
}

fn trials(file: &str, root: &Value) -> Result<Vec<Trial>> {
    let format = root.get("format").and_then(Value::as_str);
    if format != Some(FORMAT) {
        let got = format.map(snippet).unwrap_or_else(|| "nothing".into());
        return Err(err(
            file,
            format!("field `format`: expected \"{FORMAT}\", got {got:?}"),
        ));
    }
    let fps = match root.get("fps") {
        None | Some(Value::Null) => None,
        Some(v) => Some(
            v.as_f64()
                .filter(|f| *f > 0.0 && f.is_finite())
                .ok_or_else(|| err(file, "field `fps`: not a number > 0".into()))?,
        ),
    };
    let trials = root
        .get("trials")
        .and_then(Value::as_array)
        .ok_or_else(|| err(file, "field `trials`: missing or not an array".into()))?;
    let mut out = Vec::with_capacity(trials.len());
    for (ti, tr) in trials.iter().enumerate() {
        let name = tr
            .get("name")
            .and_then(Value::as_str)
            .map(snippet)
            .unwrap_or(format!("trial {}", ti + 1));
        let at = |m: String| err(file, format!("trial {} ({name}): {m}", ti + 1));
        let frames = tr
            .get("frames")
            .and_then(Value::as_array)
            .ok_or_else(|| at("field `frames`: missing or not an array".into()))?;
        let times: Option<Vec<f64>> = match tr.get("t") {
            None | Some(Value::Null) => None,
            Some(Value::Array(a)) if a.len() == frames.len() => Some(
                a.iter()
                    .map(|v| v.as_f64().filter(|x| x.is_finite()))
                    .collect::<Option<_>>()
                    .ok_or_else(|| at("field `t`: not all finite numbers".into()))?,
            ),
            Some(_) => {
                return Err(at(format!(
                    "field `t`: must be an array of {} numbers",
                    frames.len()
                )))
            }
        };
        let mut raw = Vec::with_capacity(frames.len());
        for (fi, fr) in frames.iter().enumerate() {
            let points = match fr {
                Value::Null => Vec::new(),
                Value::Array(ps) => ps
                    .iter()
                    .enumerate()
                    .map(|(pi, p)| match p {
                        Value::Null => Ok(None),
                        Value::Array(xy) if xy.len() == 2 => match (coord(&xy[0]), coord(&xy[1])) {
                            (Some(Ok(x)), Some(Ok(y))) => Ok(Some([x, y])),
                            (Some(Err(())), _) | (_, Some(Err(()))) => Err(at(format!("frame {fi}, point {pi}: a coordinate is not a number within ±1e100"))),
                            _ => Ok(None),
                        },
                        _ => Err(at(format!("frame {fi}, point {pi}: expected [x, y] or null"))),
                    })
                    .collect::<Result<_>>()?,
                _ => return Err(at(format!("frame {fi}: expected an array of points or null"))),
            };
            let t = times.as_ref().map(|t| t[fi]).or(fps.map(|f| fi as f64 / f));
            raw.push(RawFrame {
                frame: fi as f64,
                t,
                line: fi + 1,
                points,
            });
        }
        out.push(Trial {
            file: file.to_string(),
            name: format!("{file}:{name}"),
            frames: raw,
        });
    }
    Ok(out)
}
