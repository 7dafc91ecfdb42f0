//! A height function for a family of gaits from the directional connection: the circles about
//! one centre c (the serpenoid circle and its offset versions, [`crate::shape::gait::Circle`]).
//!
//! A nonlinear ξ(α, α̇) has no curl: ∮ ξ dt is not an area integral of one field for every
//! gait. It is for a family of gaits whose direction at every shape is fixed: through every α ≠ c
//! passes one circle of the family, run clockwise with α̇ = V(α) = (α₂ − c₂, −(α₁ − c₁)) (the
//! circle w = c + ρ(sin t, cos t)). Let V̂ = V/|V| and N̂ = (−V̂₂, V̂₁) its normal, and
//!
//!   B(α) = ξ̂(α, V̂) V̂ᵀ + ξ̂(α, N̂) N̂ᵀ   (3 × 2, like the connection A),
//!
//! with ξ̂ the directional connection ([`crate::physics::directional`]). Along any circle of the
//! family dα = V dt, so B dα = |V| ξ̂(α, V̂) dt = ξ(α, α̇) dt (degree-one homogeneity) and, by
//! Stokes, ∬ curl B = ∮ B·dα = ∮ ξ dt: the curl of B is the family's height function. B is the
//! linear map that agrees with ξ along the family's direction and its normal; for a linear law
//! B = A V̂V̂ᵀ + A N̂N̂ᵀ = A, so the family height function is dA. At the centre (no direction) B
//! is the least-squares linear part of ξ̂ there. Units and layout as for the connection
//! (rows x, y, θ; row-major fields). In the mpc frame the family height function is not defined
//! here (B is built in the posture frame).

use crate::error::{Error, Result};
use crate::geometry::height::HeightFunction;
use crate::physics::connection::ConnectionField;
use crate::physics::directional::DirectionalField;
use crate::shape::grid::ScalarField;

/// B of the family of circles about `centre`, sampled at the directional field's nodes.
pub fn family_connection(field: &DirectionalField, centre: [f64; 2]) -> Result<ConnectionField> {
    let grid = *field.grid();
    let axis = grid.axis();
    let m = grid.m();
    let mut values = vec![vec![0.0; m * m]; 6];
    for n in 0..m * m {
        let alpha = [axis[n / m], axis[n % m]];
        let v = [alpha[1] - centre[1], -(alpha[0] - centre[0])];
        let rho = v[0].hypot(v[1]);
        let b = if rho <= 1e-12 * grid.step() {
            field.linear_part(n)
        } else {
            let t = [v[0] / rho, v[1] / rho];
            let nn = [-t[1], t[0]];
            let (xt, xn) = (field.at(alpha, t), field.at(alpha, nn));
            [0, 1, 2].map(|r| [0, 1].map(|c| xt[r] * t[c] + xn[r] * nn[c]))
        };
        for r in 0..3 {
            for c in 0..2 {
                values[2 * r + c][n] = b[r][c];
            }
        }
    }
    let fields: Vec<ScalarField> = values
        .into_iter()
        .map(|v| ScalarField::new(grid, v))
        .collect::<Result<_>>()?;
    let [xw1, xw2, yw1, yw2, tw1, tw2]: [ScalarField; 6] = fields
        .try_into()
        .map_err(|_| Error::Internal("family connection entry count".into()))?;
    Ok(ConnectionField {
        entries: [[xw1, xw2], [yw1, yw2], [tw1, tw2]],
        residual: field.error.clone(),
    })
}

/// curl B: the height function of the family of circles about `centre`.
pub fn family_height(field: &DirectionalField, centre: [f64; 2]) -> Result<HeightFunction> {
    Ok(HeightFunction::curl(&family_connection(field, centre)?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::height::line_integral;
    use crate::physics::directional::Representation;
    use crate::physics::params::ModelParams;
    use crate::shape::gait::Circle;
    use crate::shape::grid::Grid;

    #[test]
    fn for_a_linear_law_the_family_connection_is_the_connection() {
        // B = A(V̂V̂ᵀ + N̂N̂ᵀ) = A at every node but the centre, where it is A by definition.
        let s = ModelParams {
            drag_ratio: Some(2.0),
            ..Default::default()
        }
        .build()
        .unwrap();
        let grid = Grid::symmetric(5.0, 9).unwrap();
        let field = DirectionalField::sample(&s, grid, 8, Representation::LocalCubic).unwrap();
        let b = family_connection(&field, [1.25, 0.0]).unwrap();
        for n in 0..81 {
            let a = field.linear_part(n);
            for (r, row) in a.iter().enumerate() {
                for (c, &want) in row.iter().enumerate() {
                    let v = b.entries[r][c].values()[n];
                    assert!(
                        (v - want).abs() < 1e-14 * want.abs().max(1e-3),
                        "{n} {r} {c}: {v} {want}"
                    );
                }
            }
        }
        // And its line integral over a circle of the family is the directional one's Stokes pair.
        let gait = Circle::new(4.0, 1.25).unwrap();
        let line = line_integral(&b, &gait).unwrap();
        assert!(line[0].abs() > 0.0);
    }
}
