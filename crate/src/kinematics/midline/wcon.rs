//! WCON reader (Worm tracker Commons Object Notation, openworm/tracker-commons
//! WCON_format.md): `units` and `data` records with `id`, `t`, `x`, `y`.
//!
//! Handled: `data` as one record or an array; `t` single or arrayed (x/y then arrays of
//! arrays); several records per `id` (merged into one trial, sorted by time); several worms
//! (one trial per `id`); `ox`/`oy` origin offsets (arrayed or constant) added to every point;
//! `null` = missing; `head` `"L"` (first point is the head, the default), `"R"` (last point
//! is the head: reversed) or `"?"`, constant or arrayed. Units of `t`, `x`, `y`, `ox`, `oy`
//! convert to seconds and millimetres ([`super::units`]), so the report's lengths are in mm.
//! Errors name the file and the value as a JSON path, 0-based as in every JSON tool
//! (`data[2].x[5][17]`: record 2, time 5, point 17; `data.x[5]` when `data` is one record).

use super::duplicate_keys::{first_duplicate, lines_before};
use super::sniff::snippet;
use super::units::{self, Unit};
use super::{coordinate_value, RawFrame, Trial};
use crate::error::{Error, Result};
use serde_json::Value;

fn err(file: &str, message: String) -> Error {
    Error::Parse {
        file: file.to_string(),
        line: None,
        message,
    }
}

/// Parses JSON text, turning syntax errors into a [`Error::Parse`] with the line.
/// The line (CR, LF and CRLF each end one) and 1-based byte column of `serde_json`'s error
/// position, which counts only LFs: its `line` and `column` give the offset, recounted here.
fn position(text: &str, line: usize, column: usize) -> (usize, usize) {
    let start = match line.checked_sub(2) {
        Some(n) => text
            .match_indices('\n')
            .nth(n)
            .map_or(text.len(), |(i, _)| i + 1),
        None => 0,
    };
    let at = (start + column.saturating_sub(1)).min(text.len());
    let bytes = text.as_bytes();
    let line_start = bytes[..at]
        .iter()
        .rposition(|&b| b == b'\n' || b == b'\r')
        .map_or(0, |i| i + 1);
    (lines_before(bytes, at), at - line_start + 1)
}

/// A key repeated within one object is refused too (`duplicate_keys`): `serde_json`
/// would keep the last.
pub fn parse_json(file: &str, text: &str) -> Result<Value> {
    let value = serde_json::from_str(text).map_err(|e| {
        let (line, column) = position(text, e.line(), e.column());
        let what = e.to_string();
        // serde_json ends its message with its own (LF-only) position; ours replaces it.
        let what = what.split(" at line ").next().unwrap_or(&what);
        Error::Parse {
            file: file.to_string(),
            line: Some(line),
            message: format!("invalid JSON (column {column}): {what}"),
        }
    })?;
    match first_duplicate(text) {
        None => Ok(value),
        Some(d) => Err(Error::Parse {
            file: file.to_string(),
            line: Some(d.second),
            message: format!(
                "duplicate key `{}` in one object (first on line {}): the second would silently replace the first",
                snippet(&d.key),
                d.first
            ),
        }),
    }
}

fn unit(
    file: &str,
    units: &serde_json::Map<String, Value>,
    key: &str,
    length: i32,
    time: i32,
) -> Result<f64> {
    let Some(v) = units.get(key) else {
        return if key.starts_with('o') {
            Ok(1.0)
        } else {
            Err(err(
                file,
                format!("`units` has no entry for `{key}` (WCON gives the units of t, x and y)"),
            ))
        };
    };
    let s = v
        .as_str()
        .ok_or_else(|| err(file, format!("units.{key}: {} is not a string", shown(v))))?;
    match units::parse(s) {
        Some(Unit {
            factor,
            length: l,
            time: t,
        }) if l == length && t == time => Ok(factor),
        Some(_) => Err(err(
            file,
            format!(
                "units.{key}: `{}` is not a unit of {}",
                snippet(s),
                if time == 1 { "time" } else { "length" }
            ),
        )),
        None => Err(err(
            file,
            format!("units.{key}: unknown unit `{}`", snippet(s)),
        )),
    }
}

/// A JSON value as the user wrote it, cut to a snippet: for messages.
fn shown(v: &Value) -> String {
    snippet(&v.to_string())
}

fn num(v: &Value) -> std::result::Result<Option<f64>, String> {
    match v {
        Value::Null => Ok(None),
        Value::Number(n) => n
            .as_f64()
            .filter(|x| x.is_finite())
            .map(Some)
            .ok_or_else(|| format!("{} is not a finite number", shown(v))),
        _ => Err(format!("{} is not a number or null", shown(v))),
    }
}

/// Per-time values of a field: an array of length `n` (arrayed) or one value for all.
fn per_time(v: &Value, n: usize, arrayed: bool) -> std::result::Result<Vec<&Value>, String> {
    match v {
        Value::Array(a) if arrayed => {
            if a.len() == n {
                Ok(a.iter().collect())
            } else {
                let entries = if a.len() == 1 { "entry" } else { "entries" };
                Err(format!("has {} {entries} but `t` has {n}", a.len()))
            }
        }
        other => Ok(vec![other; n]),
    }
}

/// The coordinates of one time: an array (one per point) or one value; the error names the
/// point when there is an array.
fn coords(v: &Value) -> std::result::Result<Vec<Option<f64>>, (Option<usize>, String)> {
    match v {
        Value::Array(a) => a
            .iter()
            .enumerate()
            .map(|(j, v)| num(v).map_err(|m| (Some(j), m)))
            .collect(),
        other => num(other).map(|x| vec![x]).map_err(|m| (None, m)),
    }
}

/// JSON paths of one data record's values: `data[r].field[i][j]`, without `[r]` when `data`
/// is one record and without `[i]` when its `t` is one value.
struct Place {
    record: String,
    arrayed: bool,
}

impl Place {
    fn field(&self, name: &str) -> String {
        format!("{}.{name}", self.record)
    }

    fn time(&self, name: &str, i: usize) -> String {
        if self.arrayed {
            format!("{}.{name}[{i}]", self.record)
        } else {
            self.field(name)
        }
    }

    fn point(&self, name: &str, i: usize, j: Option<usize>) -> String {
        match j {
            Some(j) => format!("{}[{j}]", self.time(name, i)),
            None => self.time(name, i),
        }
    }
}

/// Reads a WCON file into one trial per worm `id`.
pub fn read(file: &str, text: &str) -> Result<Vec<Trial>> {
    let root = parse_json(file, text)?;
    let obj = root
        .as_object()
        .ok_or_else(|| err(file, "the top level is not a JSON object".into()))?;
    let units = obj
        .get("units")
        .and_then(Value::as_object)
        .ok_or_else(|| err(file, "no `units` object".into()))?;
    let data = obj
        .get("data")
        .ok_or_else(|| err(file, "no `data` field".into()))?;
    let records: Vec<&Value> = match data {
        Value::Array(a) => a.iter().collect(),
        one => vec![one],
    };
    let ft = unit(file, units, "t", 0, 1)?;
    let (fx, fy) = (unit(file, units, "x", 1, 0)?, unit(file, units, "y", 1, 0)?);
    let (fox, foy) = (
        unit(file, units, "ox", 1, 0)?,
        unit(file, units, "oy", 1, 0)?,
    );
    let mut ids: Vec<String> = Vec::new();
    let mut trials: Vec<Vec<RawFrame>> = Vec::new();
    let one = !data.is_array();
    for (r, rec) in records.iter().enumerate() {
        let mut place = Place {
            record: if one {
                "data".to_string()
            } else {
                format!("data[{r}]")
            },
            arrayed: false,
        };
        let at = |path: String, m: String| err(file, format!("{path}: {m}"));
        let rec = rec.as_object().ok_or_else(|| {
            at(
                place.record.clone(),
                format!(
                    "{} is not an object (a record holds id, t, x and y)",
                    shown(rec)
                ),
            )
        })?;
        let id = match rec.get("id") {
            Some(Value::String(s)) => s.clone(),
            Some(Value::Number(n)) => n.to_string(),
            Some(v) => {
                let why = format!("{} is not a string or a number", shown(v));
                return Err(at(place.field("id"), why));
            }
            None => {
                return Err(at(
                    place.field("id"),
                    "missing (every record names its worm)".into(),
                ))
            }
        };
        let tv = rec
            .get("t")
            .ok_or_else(|| at(place.field("t"), "missing".into()))?;
        place.arrayed = tv.is_array();
        let ts: Vec<Option<f64>> = match tv {
            Value::Array(a) => a
                .iter()
                .enumerate()
                .map(|(i, v)| num(v).map_err(|m| at(place.time("t", i), m)))
                .collect::<Result<_>>()?,
            one => vec![num(one).map_err(|m| at(place.field("t"), m))?],
        };
        if ts.is_empty() {
            return Err(at(place.field("t"), "empty".into()));
        }
        let n = ts.len();
        let field = |name: &str| -> Result<Option<Vec<&Value>>> {
            rec.get(name)
                .map(|v| per_time(v, n, place.arrayed).map_err(|m| at(place.field(name), m)))
                .transpose()
        };
        let xs = field("x")?.ok_or_else(|| at(place.field("x"), "missing".into()))?;
        let ys = field("y")?.ok_or_else(|| at(place.field("y"), "missing".into()))?;
        let (ox, oy) = (field("ox")?, field("oy")?);
        if ox.is_some() != oy.is_some() {
            let (has, lacks) = if ox.is_some() {
                ("ox", "oy")
            } else {
                ("oy", "ox")
            };
            return Err(at(
                place.field(lacks),
                format!("missing, but `{has}` is given: origins come in pairs"),
            ));
        }
        let heads = field("head")?;
        let ti = match ids.iter().position(|i| *i == id) {
            Some(i) => i,
            None => {
                ids.push(id);
                trials.push(Vec::new());
                ids.len() - 1
            }
        };
        for i in 0..n {
            let read =
                |name: &str, v: &Value| coords(v).map_err(|(j, m)| at(place.point(name, i, j), m));
            let (x, y) = (read("x", xs[i])?, read("y", ys[i])?);
            if x.len() != y.len() {
                return Err(at(
                    place.time("y", i),
                    format!("{} values, but `x` has {}", y.len(), x.len()),
                ));
            }
            let o = |f: &Option<Vec<&Value>>, name: &str| -> Result<Option<f64>> {
                match f {
                    None => Ok(Some(0.0)),
                    Some(v) => num(v[i]).map_err(|m| at(place.time(name, i), m)),
                }
            };
            let (dx, dy) = (o(&ox, "ox")?, o(&oy, "oy")?);
            let mut points: Vec<Option<[f64; 2]>> = x
                .iter()
                .zip(&y)
                .enumerate()
                .map(|(j, (x, y))| match (x, y, dx, dy) {
                    (Some(x), Some(y), Some(dx), Some(dy)) => {
                        let check = |name: &str, v: f64| {
                            coordinate_value(v).map_err(|m| at(place.point(name, i, Some(j)), m))
                        };
                        Ok(Some([
                            check("x", x * fx + dx * fox)?,
                            check("y", y * fy + dy * foy)?,
                        ]))
                    }
                    _ => Ok(None),
                })
                .collect::<Result<_>>()?;
            match heads.as_ref().map(|h| h[i]) {
                Some(Value::String(h)) if h == "R" => points.reverse(),
                Some(Value::String(h)) if h == "L" || h == "?" => {}
                None => {}
                Some(v) => {
                    let why = format!("{} is not \"L\", \"R\" or \"?\"", shown(v));
                    return Err(at(place.time("head", i), why));
                }
            }
            let t = ts[i].map(|t| t * ft);
            trials[ti].push(RawFrame {
                frame: t.unwrap_or(f64::NAN),
                t,
                line: r + 1,
                points,
            });
        }
    }
    if trials.is_empty() {
        return Err(Error::Data {
            file: file.to_string(),
            message: "`data` holds no records".into(),
        });
    }
    Ok(ids
        .into_iter()
        .zip(trials)
        .map(|(id, mut frames)| {
            frames.sort_by(|a, b| a.frame.total_cmp(&b.frame));
            Trial {
                file: file.to_string(),
                name: format!("{file}:{id}"),
                frames,
            }
        })
        .collect())
}
