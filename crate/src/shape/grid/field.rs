//! Scalar fields on a [`Grid`]: one value per node, row-major (index `i * m + j`, i the w1
//! index, j the w2 index), NaN marking a masked node (a failed solve). Between nodes the
//! field is the bicubic Catmull–Rom interpolant (Keys 1981, a = −½) with linear ghost nodes
//! beyond the edges; [`ScalarField::row_primitive`] is H(w1, w2) = ∫_lo^{w1} f(u, w2) du of
//! that interpolant in closed form, for the Green's-theorem integrals ∬_Ω f = ∮_∂Ω H dw2 of
//! the layer above (module doc of [`super`]). Units: those of the values; w in shape units.

use super::{weight_integrals, Grid, Stencil};
use crate::error::{Error, Result};
use std::sync::OnceLock;

/// A masked (NaN) node read as 0 by the row primitive: in ∮ H dw2 the cells outside the
/// region cancel between the two crossings of every w2 line, whatever their value, so a masked
/// node outside a gait must not poison the sum; gaits over masked nodes are refused by
/// the height function's integral (geometry layer).
fn unmasked(v: f64) -> f64 {
    if v.is_nan() {
        0.0
    } else {
        v
    }
}

/// Values on a grid with a bicubic interpolant.
#[derive(Debug, Clone)]
pub struct ScalarField {
    grid: Grid,
    values: Vec<f64>,
    /// Cumulative whole-cell row integrals, `(m) × (m + 2)` (see [`ScalarField::row_primitive`]).
    primitive: OnceLock<Vec<f64>>,
}

impl PartialEq for ScalarField {
    // The cache is derived data: two fields are equal when their samples are.
    fn eq(&self, other: &Self) -> bool {
        self.grid == other.grid && self.values == other.values
    }
}

impl ScalarField {
    /// Wraps row-major `values` (`m * m`, i = w1 index).
    pub fn new(grid: Grid, values: Vec<f64>) -> Result<Self> {
        if values.len() != grid.m * grid.m {
            return Err(Error::Internal(format!(
                "field has {} values for a {0}×{0} grid",
                values.len()
            )));
        }
        Ok(ScalarField {
            grid,
            values,
            primitive: OnceLock::new(),
        })
    }

    /// Samples `f(w1, w2)` at every node.
    pub fn from_fn(grid: Grid, f: impl Fn(f64, f64) -> f64) -> Self {
        let axis = grid.axis();
        let values = axis.iter().flat_map(|&a| axis.iter().map(move |&b| (a, b)));
        let values = values.map(|(a, b)| f(a, b)).collect();
        ScalarField {
            grid,
            values,
            primitive: OnceLock::new(),
        }
    }

    /// Samples `f(i, j)` at every node by index.
    pub fn from_fn_indexed(grid: Grid, f: impl Fn(usize, usize) -> f64) -> Self {
        let values = (0..grid.m)
            .flat_map(|i| (0..grid.m).map(move |j| (i, j)))
            .map(|(i, j)| f(i, j))
            .collect();
        ScalarField {
            grid,
            values,
            primitive: OnceLock::new(),
        }
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Row-major node values.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Node value with linear ghost extrapolation for indices −1 and m.
    fn node(&self, i: isize, j: isize) -> f64 {
        let m = self.grid.m as isize;
        let ext = |k: isize| -> (isize, isize, f64) {
            if k < 0 {
                (0, 1, -1.0)
            } else if k >= m {
                (m - 1, m - 2, -1.0)
            } else {
                (k, k, 0.0)
            }
        };
        let (i0, i1, ai) = ext(i);
        let (j0, j1, aj) = ext(j);
        let at = |a: isize, b: isize| self.values[(a * m + b) as usize];
        // 2 f(edge) − f(neighbour) in each extrapolated direction.
        let fi = |b: isize| {
            if ai != 0.0 {
                2.0 * at(i0, b) - at(i1, b)
            } else {
                at(i0, b)
            }
        };
        if aj != 0.0 {
            2.0 * fi(j0) - fi(j1)
        } else {
            fi(j0)
        }
    }

    /// The 4 × 4 node block around cell (i, j), rows i−1..=i+2, columns j−1..=j+2 (direct
    /// reads inside, ghost extrapolation only for cells on the edge).
    fn block(&self, i: usize, j: usize) -> [[f64; 4]; 4] {
        let m = self.grid.m;
        let mut out = [[0.0; 4]; 4];
        if i >= 1 && j >= 1 && i + 2 < m && j + 2 < m {
            for (a, row) in out.iter_mut().enumerate() {
                let base = (i + a - 1) * m + j - 1;
                row.copy_from_slice(&self.values[base..base + 4]);
            }
        } else {
            for (a, row) in out.iter_mut().enumerate() {
                for (b, v) in row.iter_mut().enumerate() {
                    *v = self.node(i as isize + a as isize - 1, j as isize + b as isize - 1);
                }
            }
        }
        out
    }

    /// Interpolant at a prepared stencil.
    pub fn at_stencil(&self, s: &Stencil) -> f64 {
        let blk = self.block(s.i, s.j);
        (0..4)
            .map(|a| s.wi[a] * (0..4).map(|b| s.wj[b] * blk[a][b]).sum::<f64>())
            .sum()
    }

    /// The interpolant at `p` (clamped to the grid).
    pub fn at(&self, p: [f64; 2]) -> f64 {
        self.at_stencil(&self.grid.stencil(p))
    }

    /// H(w1, w2) = ∫_lo^{w1} f(u, w2) du of the interpolant (clamped to the grid).
    ///
    /// The w2 interpolation is linear in the node values, so the sum over the whole cells left
    /// of w1 commutes with it: H = h (Σ_b W_b(τ₂) `P[i][j+b−1]` + ∫₀^τ₁ of cell i), with P the
    /// cumulative table of whole-cell integrals at every w2 node (ghost columns included).
    pub fn row_primitive(&self, p: [f64; 2]) -> f64 {
        self.row_primitive_stencil(&self.grid.stencil(p))
    }

    /// [`ScalarField::row_primitive`] at a prepared stencil.
    pub fn row_primitive_stencil(&self, s: &Stencil) -> f64 {
        let table = self.primitive.get_or_init(|| self.primitive_table());
        let row = &table[s.i * (self.grid.m + 2)..];
        let whole: f64 = (0..4).map(|b| s.wj[b] * row[s.j + b]).sum();
        let blk = self.block(s.i, s.j).map(|r| r.map(unmasked));
        let cell: f64 = (0..4)
            .map(|a| s.part[a] * (0..4).map(|b| s.wj[b] * blk[a][b]).sum::<f64>())
            .sum();
        self.grid.step() * (whole + cell)
    }

    /// P[i][jj + 1] = Σ_{c < i} ∫₀¹ (cell c at w2 node jj) dτ for jj = −1..=m.
    fn primitive_table(&self) -> Vec<f64> {
        let m = self.grid.m;
        let full = weight_integrals(1.0);
        let mut table = vec![0.0; m * (m + 2)];
        for jj in 0..m + 2 {
            let col = jj as isize - 1;
            let mut acc = 0.0;
            for i in 0..m {
                table[i * (m + 2) + jj] = acc;
                let c = i as isize;
                acc += (0..4)
                    .map(|a| full[a] * unmasked(self.node(c + a as isize - 1, col)))
                    .sum::<f64>();
            }
        }
        table
    }

    /// Finite-difference partial derivative along w1 (`axis` 0) or w2 (`axis` 1): central in
    /// the interior, second-order one-sided at the edges.
    pub fn derivative(&self, axis: usize) -> ScalarField {
        let m = self.grid.m;
        let h = self.grid.step();
        let v = |i: usize, j: usize| self.values[i * m + j];
        let along = |i: usize, j: usize, k: usize| if axis == 0 { v(k, j) } else { v(i, k) };
        let mut out = vec![0.0; m * m];
        for i in 0..m {
            for j in 0..m {
                let k = if axis == 0 { i } else { j };
                out[i * m + j] = if k == 0 {
                    (-3.0 * along(i, j, 0) + 4.0 * along(i, j, 1) - along(i, j, 2)) / (2.0 * h)
                } else if k == m - 1 {
                    (3.0 * along(i, j, m - 1) - 4.0 * along(i, j, m - 2) + along(i, j, m - 3))
                        / (2.0 * h)
                } else {
                    (along(i, j, k + 1) - along(i, j, k - 1)) / (2.0 * h)
                };
            }
        }
        ScalarField {
            grid: self.grid,
            values: out,
            primitive: OnceLock::new(),
        }
    }

    /// `self − other` node by node.
    pub fn minus(&self, other: &ScalarField) -> ScalarField {
        self.zip(other, |a, b| a - b)
    }

    /// `f(self, other)` node by node (both on the same grid).
    pub fn zip(&self, other: &ScalarField, f: impl Fn(f64, f64) -> f64) -> ScalarField {
        let values = self
            .values
            .iter()
            .zip(&other.values)
            .map(|(&a, &b)| f(a, b))
            .collect();
        ScalarField {
            grid: self.grid,
            values,
            primitive: OnceLock::new(),
        }
    }

    /// `f(value)` node by node.
    pub fn map(&self, f: impl Fn(f64) -> f64) -> ScalarField {
        let values = self.values.iter().map(|&a| f(a)).collect();
        ScalarField {
            grid: self.grid,
            values,
            primitive: OnceLock::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn interpolant_reproduces_quadratics_inside_and_linears_everywhere() {
        let g = Grid::symmetric(2.0, 11).unwrap();
        let lin = ScalarField::from_fn(g, |a, b| 1.0 + 2.0 * a - 3.0 * b);
        let quad = ScalarField::from_fn(g, |a, b| a * a - a * b + 0.5 * b * b);
        for p in [[0.13, -0.71], [1.99, -1.95], [-2.0, 2.0]] {
            assert_relative_eq!(lin.at(p), 1.0 + 2.0 * p[0] - 3.0 * p[1], epsilon = 1e-12);
        }
        let p = [0.37, -0.52];
        assert_relative_eq!(
            quad.at(p),
            p[0] * p[0] - p[0] * p[1] + 0.5 * p[1] * p[1],
            epsilon = 1e-12
        );
    }

    #[test]
    fn row_primitive_integrates_exactly() {
        let g = Grid::symmetric(1.0, 21).unwrap();
        let f = ScalarField::from_fn(g, |a, b| 3.0 + a + 2.0 * b);
        let (w1, w2) = (0.42, -0.3);
        let exact = 3.0 * (w1 + 1.0) + (w1 * w1 - 1.0) / 2.0 + 2.0 * w2 * (w1 + 1.0);
        assert_relative_eq!(f.row_primitive([w1, w2]), exact, epsilon = 1e-12);
    }

    #[test]
    fn derivatives_are_exact_for_quadratics() {
        let g = Grid::symmetric(1.0, 9).unwrap();
        let f = ScalarField::from_fn(g, |a, b| a * a + 3.0 * a * b);
        let d1 = f.derivative(0);
        let d2 = f.derivative(1);
        for (k, &a) in g.axis().iter().enumerate() {
            for (l, &b) in g.axis().iter().enumerate() {
                assert_relative_eq!(d1.values()[k * 9 + l], 2.0 * a + 3.0 * b, epsilon = 1e-12);
                assert_relative_eq!(d2.values()[k * 9 + l], 3.0 * a, epsilon = 1e-12);
            }
        }
    }
}
