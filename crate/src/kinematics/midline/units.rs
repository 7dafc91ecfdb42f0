//! WCON unit strings (WCON_format.md, "Units"): SI prefixes, the length and time units a
//! midline needs, plural and abbreviated names, and compound expressions with `*`, `/`,
//! `^` and numeric factors (`"0.04*s"`, `"in/72"`). Values convert to millimetres and seconds.

/// A parsed unit: `factor` × mm^length × s^time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Multiplier to the internal unit (mm, s).
    pub factor: f64,
    /// Power of length.
    pub length: i32,
    /// Power of time.
    pub time: i32,
}

/// One SI prefix: its full name, its symbols and its factor. Full prefixes combine with the
/// full unit names (`millimetre`), symbols with the unit symbols (`mm`, `µm`).
struct Prefix {
    full: &'static str,
    short: &'static [&'static str],
    factor: f64,
}

const PREFIXES: [Prefix; 7] = [
    Prefix {
        full: "centi",
        short: &["c"],
        factor: 1e-2,
    },
    Prefix {
        full: "milli",
        short: &["m"],
        factor: 1e-3,
    },
    Prefix {
        full: "micro",
        short: &["u", "µ", "μ"],
        factor: 1e-6,
    },
    Prefix {
        full: "nano",
        short: &["n"],
        factor: 1e-9,
    },
    Prefix {
        full: "kilo",
        short: &["k"],
        factor: 1e3,
    },
    Prefix {
        full: "mega",
        short: &["M"],
        factor: 1e6,
    },
    Prefix {
        full: "giga",
        short: &["G"],
        factor: 1e9,
    },
];

/// One unit a midline needs: its full names (also in the plural), its symbols, and its value
/// in mm^length × s^time.
struct Base {
    full: &'static [&'static str],
    short: &'static [&'static str],
    unit: Unit,
}

const fn unit(factor: f64, length: i32, time: i32) -> Unit {
    Unit {
        factor,
        length,
        time,
    }
}

const BASES: [Base; 6] = [
    Base {
        full: &["metre", "meter"],
        short: &["m"],
        unit: unit(1e3, 1, 0),
    },
    Base {
        full: &["inch"],
        short: &["in"],
        unit: unit(25.4, 1, 0),
    },
    Base {
        full: &["second"],
        short: &["s", "sec"],
        unit: unit(1.0, 0, 1),
    },
    Base {
        full: &["minute"],
        short: &["min"],
        unit: unit(60.0, 0, 1),
    },
    Base {
        full: &["hour"],
        short: &["h"],
        unit: unit(3600.0, 0, 1),
    },
    Base {
        full: &["day"],
        short: &["d"],
        unit: unit(86400.0, 0, 1),
    },
];

/// A full unit name, singular or plural (`inches`, `metres`).
fn full_base(w: &str) -> Option<Unit> {
    let w = w
        .strip_suffix("es")
        .filter(|s| *s == "inch")
        .or_else(|| w.strip_suffix('s'))
        .unwrap_or(w);
    BASES.iter().find(|b| b.full.contains(&w)).map(|b| b.unit)
}

/// A unit symbol (`m`, `s`, `min`).
fn short_base(w: &str) -> Option<Unit> {
    BASES.iter().find(|b| b.short.contains(&w)).map(|b| b.unit)
}

fn word(w: &str) -> Option<Unit> {
    if let Ok(v) = w.parse::<f64>() {
        return v.is_finite().then_some(Unit {
            factor: v,
            length: 0,
            time: 0,
        });
    }
    if w == "micron" || w == "microns" {
        return Some(Unit {
            factor: 1e-3,
            length: 1,
            time: 0,
        });
    }
    if w == "%" {
        return Some(Unit {
            factor: 0.01,
            length: 0,
            time: 0,
        });
    }
    if let Some(u) = short_base(w).or_else(|| full_base(w)) {
        return Some(u);
    }
    let scaled = |u: Unit, p: f64| Unit {
        factor: u.factor * p,
        ..u
    };
    for p in &PREFIXES {
        if let Some(u) = w.strip_prefix(p.full).and_then(full_base) {
            return Some(scaled(u, p.factor));
        }
    }
    for p in &PREFIXES {
        for s in p.short {
            if let Some(u) = w.strip_prefix(s).and_then(short_base) {
                return Some(scaled(u, p.factor));
            }
        }
    }
    None
}

/// Parses a WCON unit expression; `None` if any part is not understood.
pub fn parse(expr: &str) -> Option<Unit> {
    let e = expr.trim();
    let mut acc = Unit {
        factor: 1.0,
        length: 0,
        time: 0,
    };
    if e.is_empty() || e == "1" {
        return Some(acc);
    }
    let mut divide = false;
    let mut rest = e;
    loop {
        let end = rest.find(['*', '/']).unwrap_or(rest.len());
        let term = rest[..end].trim();
        let (base, pow) = match term.split_once('^') {
            Some((b, p)) => (b.trim(), p.trim().parse::<i32>().ok()?),
            None => (term, 1),
        };
        let u = word(base)?;
        let pow = if divide { -pow } else { pow };
        acc.factor *= u.factor.powi(pow);
        acc.length += u.length * pow;
        acc.time += u.time * pow;
        if end == rest.len() {
            break;
        }
        divide = rest[end..].starts_with('/');
        rest = &rest[end + 1..];
    }
    Some(acc)
}
