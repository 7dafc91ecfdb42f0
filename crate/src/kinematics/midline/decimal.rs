//! Plain decimal numbers straight from a cell's bytes, bit for bit as `str::parse::<f64>`
//! reads them, without the `&str` and the general parser.
//!
//! A cell `[-]d…d[.d…d]` (digits on both sides of any point) of at most 19 digits is the
//! integer w (its digits, the point dropped) over 10^e, e the digits after the point. When
//! w ≤ 2⁵³ and e ≤ 22 both are exact f64 values, and IEEE 754 division rounds their exact
//! quotient correctly: the result is the decimal correctly rounded, which is what
//! `str::parse` returns (Clinger 1990, "How to read floating point numbers accurately", the
//! fast path that Rust's own parser takes first). Every other cell (exponents, a `+`, more
//! digits, words) gives `None`, for `str::parse` to read.

/// 10^0 … 10^22, the powers of ten that f64 holds exactly.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Digits of a decimal whose integer value always fits a u64.
const MAX_DIGITS: usize = 19;

/// The value of a plain decimal cell, or `None` when the cell is anything else.
pub(super) fn parse(cell: &[u8]) -> Option<f64> {
    let (negative, body) = match cell {
        [b'-', rest @ ..] => (true, rest),
        _ => (false, cell),
    };
    if body.len() > MAX_DIGITS + 1 {
        return None;
    }
    // At most 20 bytes, so at most 19 digits when one is a point, and wrapping arithmetic
    // only where a 20-digit w is refused below anyway.
    let (w, int) = digits(0, body);
    let (w, frac) = match &body[int..] {
        [] if int > 0 => (w, 0),
        [b'.', rest @ ..] if int > 0 && !rest.is_empty() => match digits(w, rest) {
            (w, n) if n == rest.len() => (w, n),
            _ => return None,
        },
        _ => return None,
    };
    if int + frac > MAX_DIGITS || w > 1 << 53 || frac >= POW10.len() {
        return None;
    }
    // An integer needs no division (x / 1 is x).
    let v = if frac == 0 {
        w as f64
    } else {
        w as f64 / POW10[frac]
    };
    Some(if negative { -v } else { v })
}

/// `w` extended by the leading ASCII digits of `bytes`, and how many there were.
fn digits(mut w: u64, bytes: &[u8]) -> (u64, usize) {
    let mut n = 0;
    for &b in bytes {
        let d = b.wrapping_sub(b'0');
        if d >= 10 {
            break;
        }
        w = w.wrapping_mul(10).wrapping_add(u64::from(d));
        n += 1;
    }
    (w, n)
}

#[cfg(test)]
mod tests {
    use super::parse;

    /// `parse` is `None` or `str::parse` to the bit.
    fn agrees(cell: &str) -> bool {
        parse(cell.as_bytes()).is_none_or(|v| {
            cell.parse::<f64>()
                .is_ok_and(|w| w.to_bits() == v.to_bits())
        })
    }

    #[test]
    fn plain_decimals_are_read_as_str_parse_reads_them() {
        // What long CSV files hold takes the fast path (else the test would compare nothing).
        for cell in [
            "0",
            "-0",
            "-0.0",
            "12",
            "0.983136",
            "-1.883808",
            "0.1",
            "9007199254740992",
            "1.234567890123456",
        ] {
            assert!(parse(cell.as_bytes()).is_some(), "{cell} is plain");
            assert!(agrees(cell), "{cell}");
        }
        assert_eq!(parse(b"-0").map(f64::to_bits), Some((-0.0f64).to_bits()));
        // Past the exact range (w > 2⁵³, 20 digits, 23 decimals) and other syntax: left to str::parse.
        for cell in [
            "9007199254740993",
            "1.234567890123456789",
            "12345678901234567890",
            "0.0000000000000000000001",
            "1e5",
            "+1",
            ".5",
            "5.",
            "-",
            "",
            "1.2.3",
            "NaN",
            "1,5",
            " 1",
        ] {
            assert!(parse(cell.as_bytes()).is_none(), "{cell} is not plain");
        }
        // Random decimals of 1 to 19 digits with the point anywhere, both signs: each one
        // that takes the fast path is str::parse's value to the bit.
        let mut rng = crate::kinematics::SplitMix::new(7);
        let mut fast = 0;
        for _ in 0..200_000 {
            let digits = 1 + (rng.next_u64() % 19) as usize;
            let mut cell: String = (0..digits)
                .map(|_| char::from(b'0' + (rng.next_u64() % 10) as u8))
                .collect();
            let point = (rng.next_u64() % digits as u64) as usize;
            if point > 0 {
                cell.insert(point, '.');
            }
            if rng.next_u64().is_multiple_of(2) {
                cell.insert(0, '-');
            }
            fast += usize::from(parse(cell.as_bytes()).is_some());
            assert!(agrees(&cell), "{cell}");
        }
        // Digit counts up to 15 always fit 2⁵³ (a third or more of the cases).
        assert!(fast > 60_000, "{fast} of 200000 took the fast path");
    }
}
