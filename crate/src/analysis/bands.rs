//! Uncertainty bands: the spread of a prediction over the paper's parameter ranges.
//!
//! `--vary NAME=lo:hi[:k]` samples parameter NAME (any key of the command's parameter object,
//! `waves` and `amplitude` included; `-` and `_` are the same) at k evenly spaced values from lo
//! to hi inclusive (k = [`DEFAULT_SAMPLES`] when omitted). Several `--vary` are combined as a full
//! factorial grid of at most [`MAX_RUNS`] runs. Each run is the base parameter object with the
//! sampled values set; the [`Band`] reports, for the geometric and the direct-RFT results,
//! {min, median, max} of `bl` (BL per cycle), of `dx` (BL per cycle, signed: the forward
//! displacement that the page's performance curve plots) and of `dtheta` (rad per cycle),
//! with the sampled values of every run (row-major: run r, parameter p in the order given).
//!
//! The ranges the paper gives per system (Tables S1/S2: n ± sd, μ ± sd; the worm's drag ratio
//! 1.5–2.5 of Fig. 6E) are carried by the presets; this module only samples and summarises.

use crate::analysis::predict::Displacement;
use crate::error::{require_finite, Error, Result};
use serde::Serialize;

/// Samples per varied parameter when `k` is omitted (both ends and the middle).
pub const DEFAULT_SAMPLES: usize = 3;
/// Largest number of runs a band may take.
pub const MAX_RUNS: usize = 125;

/// One `--vary NAME=lo:hi[:k]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Vary {
    /// Parameter key (snake_case).
    pub name: String,
    /// First value.
    pub lo: f64,
    /// Last value.
    pub hi: f64,
    /// Number of values.
    pub k: usize,
}

impl Vary {
    /// Parses `NAME=lo:hi[:k]`.
    pub fn parse(spec: &str) -> Result<Vary> {
        let bad =
            |why: &str| Error::param("vary", format!("`{spec}`: {why} (expected NAME=lo:hi[:k])"));
        let (name, range) = spec.split_once('=').ok_or_else(|| bad("no `=`"))?;
        let name = name.trim().replace('-', "_");
        if name.is_empty() {
            return Err(bad("empty name"));
        }
        let parts: Vec<&str> = range.split(':').collect();
        if !(2..=3).contains(&parts.len()) {
            return Err(bad("need lo:hi or lo:hi:k"));
        }
        let num = |s: &str| {
            s.trim()
                .parse::<f64>()
                .map_err(|_| bad(&format!("`{s}` is not a number")))
        };
        let lo = require_finite("vary", num(parts[0])?)?;
        let hi = require_finite("vary", num(parts[1])?)?;
        if hi < lo {
            return Err(bad("hi < lo"));
        }
        let k = match parts.get(2) {
            Some(s) => s
                .trim()
                .parse::<usize>()
                .map_err(|_| bad(&format!("`{s}` is not a count")))?,
            None => DEFAULT_SAMPLES,
        };
        let least = if hi > lo { 2 } else { 1 };
        if !(least..=MAX_RUNS).contains(&k) {
            return Err(bad(&format!("k must be in {least}..={MAX_RUNS}, got {k}")));
        }
        Ok(Vary { name, lo, hi, k })
    }

    /// The k sampled values, lo and hi exactly at the ends.
    pub fn values(&self) -> Vec<f64> {
        if self.k == 1 {
            return vec![self.lo];
        }
        (0..self.k)
            .map(|i| {
                if i + 1 == self.k {
                    self.hi
                } else {
                    self.lo + (self.hi - self.lo) * i as f64 / (self.k - 1) as f64
                }
            })
            .collect()
    }
}

/// Every combination of the sampled values (full factorial, first parameter slowest), each a
/// copy of `base` with the values set. Names must be in `allowed` and appear once.
pub fn runs(
    base: &serde_json::Value,
    vary: &[Vary],
    allowed: &[String],
) -> Result<Vec<(Vec<f64>, serde_json::Value)>> {
    let Some(obj) = base.as_object() else {
        return Err(Error::param("vary", "parameters must be an object"));
    };
    for (i, v) in vary.iter().enumerate() {
        if !allowed.contains(&v.name) {
            return Err(Error::param(
                "vary",
                format!(
                    "unknown parameter `{}` (one of: {})",
                    v.name,
                    allowed.join(", ")
                ),
            ));
        }
        if vary[..i].iter().any(|w| w.name == v.name) {
            return Err(Error::param(
                "vary",
                format!("`{}` is varied twice", v.name),
            ));
        }
    }
    for v in vary
        .iter()
        .filter(|v| INTEGER_PARAMS.contains(&v.name.as_str()))
    {
        if let Some(x) = v.values().into_iter().find(|x| x.fract() != 0.0) {
            return Err(Error::param(
                "vary",
                format!("`{}` takes whole numbers, but {}:{}:{} samples {x:.4}; choose k with (hi − lo)/(k − 1) whole", v.name, v.lo, v.hi, v.k),
            ));
        }
    }
    let total: usize = vary.iter().map(|v| v.k).product();
    if total > MAX_RUNS {
        return Err(Error::param(
            "vary",
            format!("{total} runs > {MAX_RUNS}; use fewer samples"),
        ));
    }
    let values: Vec<Vec<f64>> = vary.iter().map(Vary::values).collect();
    let mut out = Vec::with_capacity(total);
    for r in 0..total {
        let (mut rest, mut picked) = (r, vec![0.0; vary.len()]);
        for p in (0..vary.len()).rev() {
            picked[p] = values[p][rest % vary[p].k];
            rest /= vary[p].k;
        }
        let mut o = obj.clone();
        for (v, x) in vary.iter().zip(&picked) {
            o.insert(v.name.clone(), json_number(*x));
        }
        out.push((picked, serde_json::Value::Object(o)));
    }
    Ok(out)
}

/// The parameters a band can vary that are counts.
const INTEGER_PARAMS: [&str; 3] = ["grid", "segments", "directions"];

/// A sampled value as JSON: whole numbers as integers, so that the integer parameters (`grid`,
/// `segments`, `directions`) can be varied too (serde reads an integer as an f64, not an f64
/// as an integer).
fn json_number(x: f64) -> serde_json::Value {
    if x.fract() == 0.0 && x.abs() < 9.0e15 {
        serde_json::json!(x as i64)
    } else {
        serde_json::json!(x)
    }
}

/// min, median, max of a set of values; all three NaN (null in JSON) when a value is withheld
/// (a run whose gait reads masked nodes has no geometric value), since a spread over the
/// other runs would look narrower than it is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spread {
    /// Smallest.
    pub min: f64,
    /// Median (mean of the two middle values for an even count).
    pub median: f64,
    /// Largest.
    pub max: f64,
}

impl Spread {
    /// The spread of `v` (no values is an internal error; a NaN withholds it).
    pub fn of(v: &[f64]) -> Result<Spread> {
        if v.is_empty() {
            return Err(Error::Internal("band of no values".into()));
        }
        if v.iter().any(|x| x.is_nan()) {
            return Ok(Spread {
                min: f64::NAN,
                median: f64::NAN,
                max: f64::NAN,
            });
        }
        let mut s = v.to_vec();
        s.sort_by(f64::total_cmp);
        let n = s.len();
        let median = if n % 2 == 1 {
            s[n / 2]
        } else {
            0.5 * (s[n / 2 - 1] + s[n / 2])
        };
        Ok(Spread {
            min: s[0],
            median,
            max: s[n - 1],
        })
    }
}

/// The spread of one estimate over the runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BandEntry {
    /// Of `bl` (BL per cycle).
    pub bl: Spread,
    /// Of `dx` (BL per cycle, in the result's frame).
    pub dx: Spread,
    /// Of `dtheta` (rad per cycle).
    pub dtheta: Spread,
}

impl BandEntry {
    fn of(d: &[Displacement]) -> Result<BandEntry> {
        Ok(BandEntry {
            bl: Spread::of(&d.iter().map(|d| d.bl).collect::<Vec<_>>())?,
            dx: Spread::of(&d.iter().map(|d| d.dx).collect::<Vec<_>>())?,
            dtheta: Spread::of(&d.iter().map(|d| d.dtheta).collect::<Vec<_>>())?,
        })
    }
}

/// A prediction's band.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Band {
    /// The varied parameters, in the order of `values` columns.
    pub parameters: Vec<Vary>,
    /// Sampled values, one row per run.
    pub values: Vec<Vec<f64>>,
    /// Height-function prediction.
    pub geometric: BandEntry,
    /// Direct RFT (absent when the runs have none).
    pub rft: Option<BandEntry>,
}

impl Band {
    /// Summarises runs: `results[r]` = (geometric, rft) of run r with `values[r]`.
    pub fn new(
        parameters: &[Vary],
        values: Vec<Vec<f64>>,
        results: &[(Displacement, Option<Displacement>)],
    ) -> Result<Band> {
        let geometric: Vec<Displacement> = results.iter().map(|r| r.0).collect();
        let rft: Option<Vec<Displacement>> = results.iter().map(|r| r.1).collect();
        Ok(Band {
            parameters: parameters.to_vec(),
            values,
            geometric: BandEntry::of(&geometric)?,
            rft: rft.map(|r| BandEntry::of(&r)).transpose()?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_specs_and_hits_both_ends_exactly() {
        let v = Vary::parse("drag-ratio=1.5:2.5").unwrap();
        assert_eq!((v.name.as_str(), v.k), ("drag_ratio", DEFAULT_SAMPLES));
        assert_eq!(v.values(), vec![1.5, 2.0, 2.5]);
        assert_eq!(
            Vary::parse("waves=0.3:0.9:4").unwrap().values().last(),
            Some(&0.9)
        );
        for bad in [
            "waves",
            "waves=1",
            "waves=2:1",
            "waves=a:b",
            "=1:2",
            "waves=1:2:1",
            "waves=1:2:x",
        ] {
            assert!(Vary::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn runs_are_a_full_factorial_of_known_names() {
        let base = serde_json::json!({"preset": "c-elegans", "waves": 0.73});
        let allowed: Vec<String> = ["waves", "drag_ratio"].map(String::from).to_vec();
        let vary = [
            Vary::parse("waves=0.6:0.8:2").unwrap(),
            Vary::parse("drag_ratio=1.5:2.5:3").unwrap(),
        ];
        let r = runs(&base, &vary, &allowed).unwrap();
        assert_eq!(r.len(), 6);
        assert_eq!(r[5].0, vec![0.8, 2.5]);
        assert_eq!(r[5].1["drag_ratio"], 2.5);
        assert_eq!(r[0].1["preset"], "c-elegans");
        assert!(runs(&base, &[Vary::parse("honey=1:2").unwrap()], &allowed).is_err());
        assert!(runs(&base, &[vary[0].clone(), vary[0].clone()], &allowed).is_err());
    }

    #[test]
    fn whole_values_vary_integer_parameters() {
        // grid = 5, 7 must reach the model as integers (serde refuses 5.0 for a usize).
        let allowed = vec!["grid".to_string()];
        let r = runs(
            &serde_json::json!({}),
            &[Vary::parse("grid=5:7:2").unwrap()],
            &allowed,
        )
        .unwrap();
        let grids: Vec<Option<u64>> = r.iter().map(|(_, p)| p["grid"].as_u64()).collect();
        assert_eq!(grids, vec![Some(5), Some(7)]);
        // A count sampled between whole numbers is refused naming the band, not as "expected usize".
        let half = runs(
            &serde_json::json!({}),
            &[Vary::parse("grid=5:6:3").unwrap()],
            &allowed,
        )
        .unwrap_err()
        .to_string();
        assert!(
            half.contains("`vary`") && half.contains("`grid` takes whole numbers"),
            "{half}"
        );
    }

    #[test]
    fn dx_keeps_its_sign_where_bl_does_not() {
        // A backward and a forward run: bl = |Δ| is positive, the plotted Δx is not.
        let e = BandEntry::of(&[
            Displacement::from([-0.2, 0.0, 0.0]),
            Displacement::from([0.1, 0.0, 0.0]),
        ])
        .unwrap();
        assert_eq!((e.dx.min, e.dx.max), (-0.2, 0.1));
        assert_eq!((e.bl.min, e.bl.max), (0.1, 0.2));
    }

    #[test]
    fn spread_takes_the_middle_value() {
        let s = Spread::of(&[3.0, 1.0, 2.0, 10.0]).unwrap();
        assert_eq!((s.min, s.median, s.max), (1.0, 2.5, 10.0));
        assert!(Spread::of(&[]).is_err());
        let withheld = Spread::of(&[1.0, f64::NAN]).unwrap();
        assert!(withheld.min.is_nan() && withheld.median.is_nan() && withheld.max.is_nan());
    }
}
