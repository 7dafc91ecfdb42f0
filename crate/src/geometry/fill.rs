//! Filling the masked (NaN) nodes of a height function from its sound neighbours.
//!
//! A node where the force balance failed is NaN in the connection, and so are the height
//! functions wherever their finite differences read it. When such nodes cover a small share of
//! a gait's area ([`MAX_FILLED_SHARE`]), the gait is integrated over the field with every NaN
//! replaced by the discrete harmonic interpolant of the sound values around it: Laplace's
//! equation on the masked nodes (5-point stencil, Jacobi sweeps) with the sound nodes as
//! boundary values, started from a fill in rings from the sound side. A harmonic interpolant
//! reproduces linear fields exactly and is bounded by the sound values around the hole, so the
//! integral's error is at most the share times the field's variation across the hole.
//! Layout: row-major m × m, as [`crate::shape::grid::ScalarField`].

use crate::error::Result;
use crate::shape::grid::ScalarField;

/// Largest share of a gait's area on masked nodes that is filled instead of refused. The
/// interpolated part changes the integral by at most about this share of it where dA varies
/// smoothly; 2 % is below the geometric method's own error against direct RFT for every preset
/// (3–22 %, README "What the numbers are"), and covers the sidewinder preset's 0.6–1.6 % on its
/// finer grids (61–101 nodes), where a user checks the convergence in the grid.
pub const MAX_FILLED_SHARE: f64 = 0.02;

/// Jacobi sweeps after the ring fill (holes of a few nodes converge in far fewer).
const SWEEPS: usize = 200;

/// `field` with every NaN node replaced by the harmonic interpolant of its sound neighbours
/// (unchanged when it has no NaN, or when no node is sound).
pub fn fill_masked(field: &ScalarField) -> Result<ScalarField> {
    let m = field.grid().m();
    let mut v = field.values().to_vec();
    let holes: Vec<usize> = (0..v.len()).filter(|&k| v[k].is_nan()).collect();
    if holes.is_empty() || holes.len() == v.len() {
        return Ok(field.clone());
    }
    let neighbours = |k: usize| {
        let (i, j) = (k / m, k % m);
        let mut out = Vec::with_capacity(4);
        if i > 0 {
            out.push(k - m);
        }
        if i + 1 < m {
            out.push(k + m);
        }
        if j > 0 {
            out.push(k - 1);
        }
        if j + 1 < m {
            out.push(k + 1);
        }
        out
    };
    // Rings: each pass fills the holes that touch a filled node, with their mean.
    let mut open = holes.clone();
    while !open.is_empty() {
        let fills: Vec<(usize, f64)> = open
            .iter()
            .filter_map(|&k| {
                let known: Vec<f64> = neighbours(k)
                    .into_iter()
                    .map(|n| v[n])
                    .filter(|x| !x.is_nan())
                    .collect();
                (!known.is_empty()).then(|| (k, known.iter().sum::<f64>() / known.len() as f64))
            })
            .collect();
        for &(k, x) in &fills {
            v[k] = x;
        }
        open.retain(|&k| v[k].is_nan());
    }
    for _ in 0..SWEEPS {
        let next: Vec<f64> = holes
            .iter()
            .map(|&k| {
                let n = neighbours(k);
                n.iter().map(|&q| v[q]).sum::<f64>() / n.len() as f64
            })
            .collect();
        for (&k, x) in holes.iter().zip(next) {
            v[k] = x;
        }
    }
    ScalarField::new(*field.grid(), v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::grid::Grid;

    #[test]
    fn a_hole_in_a_linear_field_is_filled_exactly() {
        // A linear field is harmonic, so its discrete harmonic interpolant is itself.
        let grid = Grid::symmetric(4.0, 21).unwrap();
        let exact = ScalarField::from_fn(grid, |a, b| 0.3 * a - 1.7 * b + 2.0);
        let holed = ScalarField::from_fn_indexed(grid, |i, j| {
            if (8..11).contains(&i) && (5..9).contains(&j) {
                f64::NAN
            } else {
                exact.values()[i * 21 + j]
            }
        });
        let filled = fill_masked(&holed).unwrap();
        for (a, b) in filled.values().iter().zip(exact.values()) {
            assert!((a - b).abs() < 1e-9, "{a} {b}");
        }
    }
}
