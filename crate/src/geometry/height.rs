//! Height functions and the Stokes surface integral over a gait.
//!
//! The height function of row r (x, y or θ) is the curl of that row of the local connection,
//! dA_r = ∂A_{r,w2}/∂w1 − ∂A_{r,w1}/∂w2 (main text Eq. "Δ ≈ ∬ ∇×A dα"; Hatton & Choset 2011).
//! Derivatives are finite differences of A on the grid (central inside, second-order one-sided
//! at the edges, see [`ScalarField::derivative`]), so the error is O(h²) in the grid step.
//!
//! The geometric prediction is Δ_GM = ∬_γ dA dα with the orientation of the gait γ: by Green's
//! theorem it equals ∮_γ H dw2 with H the row primitive of the interpolated height function,
//! so clockwise gaits (the serpenoid circle of [`crate::shape::gait`]) come out with the sign of the
//! line integral ∮_γ A·dα, and no pixel mask is involved. Boundary integrals use the periodic
//! trapezoid rule over [`BOUNDARY_SAMPLES`] phases. A gait that leaves the grid is refused.
//! Displacements are in BL (x, y) and rad (θ) per cycle, in the chosen body frame.
//!
//! Total constraint curvature (Hatton & Choset 2015, Eq. "DA"): with A₁, A₂ the columns of A
//! (twists (x, y, θ) per unit of w1 and w2), DA = dA + [A₁, A₂], where the se(2) bracket is the
//! matrix commutator used by [`crate::se2::bracket`]:
//!
//!   [A₁, A₂]_x = A₁^y A₂^θ − A₁^θ A₂^y,  [A₁, A₂]_y = A₁^θ A₂^x − A₁^x A₂^θ,  [A₁, A₂]_θ = 0.
//!
//! Sign check: for ġ = g ξ, ξ = A α̇ and g = exp Ω, Ω̇ = ξ + ½[Ω, ξ] + …, so on a small
//! counter-clockwise loop Ω(T) = ∬ dA + ½∮[Ω, ξ] dt = ∬ (dA + [A₁, A₂]) dw1 dw2 to second order
//! (tested against the integrated connection in `tests/rust/geometry.rs`).
//!
//! Polylines ([`Gait::vertices`]) are integrated exactly for the interpolant: each segment is
//! split where it crosses grid lines, and inside one cell the integrand (H along the segment, a
//! polynomial of degree ≤ 7 in the segment parameter) is integrated by 4-point Gauss–Legendre.
//! Masked nodes (NaN, failed solves) are never integrated silently: a gait whose integral
//! reads one is refused with the fraction of its area that is masked
//! ([`HeightFunction::masked_fraction`]) when that share is above
//! [`crate::geometry::MAX_FILLED_SHARE`], and below it integrated over the field filled
//! from the sound nodes, with the share reported.
//! [`exp_corrected`] is the SI's e^{ξ̄T}: the displacement reached by moving with the constant
//! cycle-averaged body velocity ξ̄ = Δ_GM / T for one period.

use crate::error::{Error, Result};
use crate::geometry::fill::{fill_masked, MAX_FILLED_SHARE};
use crate::physics::connection::ConnectionField;
use crate::se2::{bracket, exp};
use crate::shape::gait::{phases, Gait};
use crate::shape::grid::{Grid, ScalarField};

/// 4-point Gauss–Legendre nodes on [0, 1] and weights (summing to 1).
const GAUSS4: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_87, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// Masked-area fractions below this are rounding of cancelling row integrals, not area.
const MASK_ROUNDING: f64 = 1e-9;
/// A segment whose extent along an axis is below this (in w, κλ_s) crosses no grid line of
/// that axis: it is parallel to them up to rounding, and dividing by its extent would give
/// meaningless crossing parameters (grid steps are ≥ 10⁻⁶ in practice).
const PARALLEL: f64 = 1e-14;

/// Phases used for boundary integrals.
pub const BOUNDARY_SAMPLES: usize = 720;

/// The three height functions dA_x, dA_y, dA_θ on a grid.
#[derive(Debug, Clone)]
pub struct HeightFunction {
    /// x, y, θ components.
    pub components: [ScalarField; 3],
}

impl HeightFunction {
    /// Curl of every row of a connection field.
    pub fn curl(field: &ConnectionField) -> Self {
        let e = &field.entries;
        let components = [0, 1, 2].map(|r| e[r][1].derivative(0).minus(&e[r][0].derivative(1)));
        HeightFunction { components }
    }

    /// Total constraint curvature DA = dA + [A₁, A₂] of every row (see the module doc).
    pub fn total(field: &ConnectionField) -> Self {
        let curl = Self::curl(field);
        let e = &field.entries;
        let col = |c: usize, k: usize| [0, 1, 2].map(|r| e[r][c].values()[k]);
        let n = curl.components[0].values().len();
        let br: Vec<[f64; 3]> = (0..n).map(|k| bracket(col(0, k), col(1, k))).collect();
        let components = [0, 1, 2].map(|r| {
            let v = curl.components[r]
                .values()
                .iter()
                .zip(&br)
                .map(|(c, b)| c + b[r])
                .collect();
            // Same grid and length by construction, so `new` cannot fail; fall back to dA anyway.
            ScalarField::new(*curl.grid(), v).unwrap_or_else(|_| curl.components[r].clone())
        });
        HeightFunction { components }
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        self.components[0].grid()
    }

    /// Δ_GM = ∬ dA over the region the gait encloses, signed by its orientation. Refuses a
    /// gait whose integral reads a masked node (see [`HeightFunction::masked_fraction`]).
    pub fn integrate(&self, gait: &dyn Gait) -> Result<[f64; 3]> {
        Ok(self.integrate_sound(gait)?.0)
    }

    /// [`HeightFunction::integrate`] and the masked share of the gait's area: up to
    /// [`crate::geometry::MAX_FILLED_SHARE`] the masked nodes are filled from the sound ones
    /// (`geometry/fill.rs`), beyond it the gait is refused.
    pub fn integrate_sound(&self, gait: &dyn Gait) -> Result<([f64; 3], f64)> {
        self.integrate_filled(gait)?.map_err(|share| {
            Error::param(
                "gait",
                format!(
                    "{} of the gait's area lies on grid nodes where the force balance failed (masked; at most {} is filled from the sound nodes); move the gait or change the model",
                    percent(share),
                    percent(MAX_FILLED_SHARE)
                ),
            )
        })
    }

    /// The integral over the field with its masked nodes filled and the masked share, when that
    /// share is at most [`crate::geometry::MAX_FILLED_SHARE`]; else the share as `Err`.
    pub fn integrate_filled(
        &self,
        gait: &dyn Gait,
    ) -> Result<std::result::Result<([f64; 3], f64), f64>> {
        let share = self.masked_fraction(gait)?;
        if share > MAX_FILLED_SHARE {
            return Ok(Err(share));
        }
        let value = match share > 0.0 {
            true => self.filled()?.integrate_unmasked(gait)?,
            false => self.integrate_unmasked(gait)?,
        };
        Ok(value.map(|v| (v, share)))
    }

    /// Every component with its NaN nodes filled ([`fill_masked`]).
    fn filled(&self) -> Result<HeightFunction> {
        let [a, b, c] = &self.components;
        Ok(HeightFunction {
            components: [fill_masked(a)?, fill_masked(b)?, fill_masked(c)?],
        })
    }

    /// [`HeightFunction::integrate`], with the masked share ([`HeightFunction::masked_fraction`])
    /// as `Err` instead of a refusal when the gait reads a masked node, for families of gaits
    /// (curves, sweeps) where the others still count and for the page's read-out.
    pub fn integrate_unmasked(
        &self,
        gait: &dyn Gait,
    ) -> Result<std::result::Result<[f64; 3], f64>> {
        let share = self.masked_fraction(gait)?;
        if share > 0.0 {
            return Ok(Err(share));
        }
        let [a, b, c] = &self.components;
        let grid = *self.grid();
        boundary_integral(&grid, gait, &|p: [f64; 2], d: [f64; 2]| {
            let s = grid.stencil(p);
            [a, b, c].map(|f| f.row_primitive_stencil(&s) * d[1])
        })
        .map(Ok)
    }
}

impl HeightFunction {
    /// Fraction of the area the gait encloses that depends on masked (NaN) nodes: ∬ χ / ∬ 1,
    /// with χ the interpolant of the indicator of nodes within one node of a masked one (the
    /// reach of the bicubic stencil). 0 when no node is masked.
    pub fn masked_fraction(&self, gait: &dyn Gait) -> Result<f64> {
        let grid = *self.grid();
        let m = grid.m();
        let nan = |k: usize| self.components.iter().any(|f| f.values()[k].is_nan());
        if !(0..m * m).any(nan) {
            return Ok(0.0);
        }
        let near = |i: usize, j: usize| {
            let (lo, hi) = (
                |x: usize| x.saturating_sub(1),
                |x: usize| (x + 1).min(m - 1),
            );
            (lo(i)..=hi(i)).any(|a| (lo(j)..=hi(j)).any(|b| nan(a * m + b)))
        };
        let chi = ScalarField::from_fn_indexed(grid, |i, j| if near(i, j) { 1.0 } else { 0.0 });
        let one = ScalarField::from_fn_indexed(grid, |_, _| 1.0);
        let both = boundary_integral(&grid, gait, &|p: [f64; 2], d: [f64; 2]| {
            let s = grid.stencil(p);
            [
                chi.row_primitive_stencil(&s) * d[1],
                one.row_primitive_stencil(&s) * d[1],
                0.0,
            ]
        })?;
        let fraction = if both[1] != 0.0 {
            (both[0] / both[1]).clamp(0.0, 1.0)
        } else {
            0.0
        };
        // The parts of χ outside the gait cancel only to rounding (~10⁻¹⁵ of the row integrals).
        Ok(if fraction < MASK_ROUNDING {
            0.0
        } else {
            fraction
        })
    }
}

/// A share as a percentage with one decimal, "< 0.1 %" for the smallest non-zero shares (a
/// gait that only grazes a masked node must not read "0.0 %").
fn percent(share: f64) -> String {
    if share > 0.0 && share < 1e-3 {
        "< 0.1 %".into()
    } else {
        format!("{:.1} %", 100.0 * share)
    }
}

/// ∮_γ F(α, dα) with F linear in dα: exact per-cell Gauss–Legendre for polylines, the periodic
/// trapezoid rule over [`BOUNDARY_SAMPLES`] phases otherwise. Refuses gaits leaving `grid`.
fn boundary_integral(
    grid: &Grid,
    gait: &dyn Gait,
    f: &dyn Fn([f64; 2], [f64; 2]) -> [f64; 3],
) -> Result<[f64; 3]> {
    let mut out = [0.0; 3];
    let mut add = |v: [f64; 3], w: f64| (0..3).for_each(|r| out[r] += w * v[r]);
    if let Some(points) = gait.vertices() {
        for p in points {
            inside(grid, *p)?;
        }
        let n = points.len();
        for k in 0..n {
            let (p, q) = (points[k], points[(k + 1) % n]);
            let d = [q[0] - p[0], q[1] - p[1]];
            let cuts = crossings(grid, p, q);
            for w in cuts.windows(2) {
                let len = w[1] - w[0];
                for (s, g) in GAUSS4 {
                    let u = w[0] + s * len;
                    add(f([p[0] + u * d[0], p[1] + u * d[1]], d), g * len);
                }
            }
        }
        return Ok(out);
    }
    let ts = phases(gait, BOUNDARY_SAMPLES);
    let h = gait.period() / BOUNDARY_SAMPLES as f64;
    for &t in &ts {
        inside(grid, gait.shape(t))?;
    }
    for &t in &ts {
        add(f(gait.shape(t), gait.shape_velocity(t)), h);
    }
    Ok(out)
}

/// Sorted segment parameters in [0, 1] where p→q crosses grid lines (ends included).
fn crossings(grid: &Grid, p: [f64; 2], q: [f64; 2]) -> Vec<f64> {
    let (lo, _) = grid.bounds();
    let h = grid.step();
    let mut cuts = vec![0.0, 1.0];
    for axis in 0..2 {
        let (a, b) = (p[axis], q[axis]);
        if (b - a).abs() < PARALLEL {
            continue;
        }
        let (k0, k1) = ((a.min(b) - lo) / h, (a.max(b) - lo) / h);
        for k in (k0.floor() as i64 + 1)..=(k1.ceil() as i64 - 1) {
            cuts.push((lo + k as f64 * h - a) / (b - a));
        }
    }
    cuts.retain(|u| (0.0..=1.0).contains(u));
    cuts.sort_by(f64::total_cmp);
    cuts
}

/// The SI's e^{ξ̄T}: the SE(2) exponential of the cycle-averaged body velocity times the
/// period, i.e. of the geometric prediction Δ = ξ̄T (x, y in BL, θ in rad).
pub fn exp_corrected(delta: [f64; 3]) -> [f64; 3] {
    exp(delta)
}

/// Refuses points outside the grid.
fn inside(grid: &Grid, p: [f64; 2]) -> Result<()> {
    if grid.contains(p) {
        return Ok(());
    }
    let (lo, hi) = grid.bounds();
    Err(Error::OutOfGrid(format!(
        "point ({:.4}, {:.4}) is outside [{lo}, {hi}]²; enlarge `range`",
        p[0], p[1]
    )))
}

/// The line integral ∮_γ A·dα of the interpolated connection (the Stokes cross-check).
pub fn line_integral(field: &ConnectionField, gait: &dyn Gait) -> Result<[f64; 3]> {
    let grid = *field.grid();
    let e = &field.entries;
    boundary_integral(&grid, gait, &|p: [f64; 2], v: [f64; 2]| {
        let s = grid.stencil(p);
        [0, 1, 2].map(|r| e[r][0].at_stencil(&s) * v[0] + e[r][1].at_stencil(&s) * v[1])
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::gait::Circle;
    use approx::assert_relative_eq;
    use std::f64::consts::PI;

    fn field_from(grid: Grid, f: impl Fn(f64, f64) -> [[f64; 2]; 3]) -> ConnectionField {
        let e = |r: usize, c: usize| ScalarField::from_fn(grid, |a, b| f(a, b)[r][c]);
        ConnectionField {
            entries: [[e(0, 0), e(0, 1)], [e(1, 0), e(1, 1)], [e(2, 0), e(2, 1)]],
            residual: ScalarField::from_fn(grid, |_, _| 0.0),
        }
    }

    #[test]
    fn constant_curl_integrates_to_curl_times_area() {
        // A_x = (−w2, w1)/2 has curl 1; A_y = (0, 3 w1) has curl 3. The serpenoid circle runs
        // clockwise, so the signed integral is −curl·πρ².
        let grid = Grid::symmetric(4.0, 41).unwrap();
        let field = field_from(grid, |a, b| {
            [[-b / 2.0, a / 2.0], [0.0, 3.0 * a], [0.0, 0.0]]
        });
        let hf = HeightFunction::curl(&field);
        let gait = Circle::new(3.5, 1.0).unwrap();
        let area = PI * 2.5 * 2.5;
        let d = hf.integrate(&gait).unwrap();
        assert_relative_eq!(d[0], -area, max_relative = 1e-9);
        assert_relative_eq!(d[1], -3.0 * area, max_relative = 1e-9);
        assert!(d[2].abs() < 1e-12);
        let rev = hf.integrate(&gait.reversed()).unwrap();
        assert_relative_eq!(rev[0], area, max_relative = 1e-9);
    }

    #[test]
    fn surface_and_line_integrals_agree_and_converge_at_second_order() {
        // The height function is a central-difference curl, so Stokes holds up to O(h²):
        // doubling the grid density must cut the mismatch about fourfold.
        let mismatch = |m: usize| {
            let grid = Grid::symmetric(3.0, m).unwrap();
            let field = field_from(grid, |a, b| {
                [
                    [(a * b).sin(), (a - b).cos()],
                    [a * a * b, -b * b],
                    [0.1 * a, 0.2 * b * a],
                ]
            });
            let gait = Circle::new(2.5, 0.5).unwrap();
            let s = HeightFunction::curl(&field).integrate(&gait).unwrap();
            let l = line_integral(&field, &gait).unwrap();
            (0..3)
                .map(|r| (s[r] - l[r]).abs() / l[r].abs().max(1.0))
                .fold(0.0, f64::max)
        };
        let (coarse, fine) = (mismatch(61), mismatch(121));
        assert!(coarse < 1e-2 && fine < coarse / 3.0, "{coarse} {fine}");
    }

    #[test]
    fn refuses_gaits_outside_the_grid() {
        let grid = Grid::symmetric(2.0, 11).unwrap();
        let field = field_from(grid, |_, _| [[0.0; 2]; 3]);
        let hf = HeightFunction::curl(&field);
        let err = hf.integrate(&Circle::new(2.5, 0.0).unwrap()).unwrap_err();
        assert!(matches!(err, Error::OutOfGrid(_)));
    }

    #[test]
    fn masked_nodes_inside_a_gait_refuse_it_and_outside_do_not_change_it() {
        // A_x = (−w2, w1)/2 (curl 1): a NaN node far outside the circle must leave the integral
        // exact (its row cancels between the crossings); one inside must refuse the gait.
        let grid = Grid::symmetric(4.0, 41).unwrap();
        let gait = Circle::new(2.0, 0.0).unwrap();
        let with_nan = |w: [f64; 2]| {
            field_from(grid, move |a, b| {
                let hole = (a - w[0]).abs() < 1e-9 && (b - w[1]).abs() < 1e-9;
                if hole {
                    [[f64::NAN; 2]; 3]
                } else {
                    [[-b / 2.0, a / 2.0], [0.0, 0.0], [0.0, 0.0]]
                }
            })
        };
        let outside = HeightFunction::curl(&with_nan([-3.8, 0.0]));
        assert_eq!(outside.masked_fraction(&gait).unwrap(), 0.0);
        assert_relative_eq!(
            outside.integrate(&gait).unwrap()[0],
            -PI * 4.0,
            max_relative = 1e-9
        );
        let inside = HeightFunction::curl(&with_nan([0.6, 0.4]));
        let f = inside.masked_fraction(&gait).unwrap();
        assert!(f > 0.0 && f < 0.2, "{f}");
        assert!(matches!(
            inside.integrate(&gait),
            Err(Error::Parameter { .. })
        ));
        // The family form says the same without refusing: the share where integrate refuses.
        assert_eq!(inside.integrate_unmasked(&gait).unwrap(), Err(f));
        assert_eq!(
            outside.integrate_unmasked(&gait).unwrap(),
            Ok(outside.integrate(&gait).unwrap())
        );
    }
}
