//! Mirror symmetry of the connection: A(−α) = −M A(α), M = diag(1, −1, −1).
//!
//! The curvature is linear in the shape, κλ_s = w₁ v₁(s) + w₂ v₂(s) (SI "Geometric
//! formulation"), so the shape −α has the tangent angle −θ(s): its backbone is the mirror
//! image of α's across the body frame's x axis (head and mean frames alike, both defined from
//! the backbone), and the shape velocity −α̇ there moves every node as the mirror image of α̇
//! at α. A medium without handedness ([`ForceLaw::is_mirror_symmetric`]) then answers with the
//! mirror image of the body velocity: ξ(−α, −α̇) = M ξ(α, α̇), x kept, y and θ reversed. With
//! ξ = A α̇ this is A(−α) = −M A(α): A's x row changes sign, its y and θ rows do not. For the
//! fit of nonlinear laws over K directions the identity holds when −α̇_k is among the
//! directions, i.e. for even K. The relative residual of the fit is the same at both shapes.
//!
//! The sidewinding contact breaks the symmetry: its lifting wave δ(s) is locked to the phase
//! atan2(w₂, w₁) of the in-plane wave, so −α lifts the body where α puts it down (sidewinding
//! has a handedness). Swimmers with such a contact model sample every row.
//!
//! On the grid (symmetric by construction, [`crate::shape::Grid::symmetric`]: axis values ±w
//! at indices i and m − 1 − i) node (i, j) mirrors to
//! (m − 1 − i, m − 1 − j). A mirror-symmetric swimmer samples the rows from the centre
//! upwards ([`sampled_rows`]) and the others are their images ([`mirror_node`],
//! [`mirror_entries`]): half of the solves. The rows are swept from their centre nodes, so the
//! image of a row's continuation is the continuation of the image row (for odd m).

use crate::physics::model::Swimmer;
use crate::physics::rft::ForceLaw;
use std::ops::Range;

/// True when `swimmer`'s connection obeys A(−α) = −M A(α): a law without handedness, no
/// contact model, and shape-velocity directions closed under α̇ → −α̇ (two for linear laws,
/// an even K otherwise).
pub fn is_mirror_symmetric(swimmer: &Swimmer) -> bool {
    let law: &dyn ForceLaw = swimmer.law();
    law.is_mirror_symmetric()
        && swimmer.contact_model().is_none()
        && (law.is_linear() || swimmer.directions().is_multiple_of(2))
}

/// The rows (w₁ indices) of an m × m grid that are solved: from the centre row up for a
/// mirror-symmetric swimmer (the rest are images), else all.
pub fn sampled_rows(swimmer: &Swimmer, m: usize) -> Range<usize> {
    if is_mirror_symmetric(swimmer) {
        m / 2..m
    } else {
        0..m
    }
}

/// The node (m − 1 − i, m − 1 − j) at −α of node n = i·m + j (row-major) at α.
pub fn mirror_node(m: usize, n: usize) -> usize {
    let (i, j) = (n / m, n % m);
    (m - 1 - i) * m + (m - 1 - j)
}

/// The node whose solves give node `n`'s values: `n` itself when its row is sampled, else
/// its mirror image.
pub fn source_node(rows: &Range<usize>, m: usize, n: usize) -> usize {
    if rows.contains(&(n / m)) {
        n
    } else {
        mirror_node(m, n)
    }
}

/// Turns the values of a node at α into those at −α in place: the entries start with
/// A_x,w1, A_x,w2, which change sign; the y and θ rows (and any residual after them) stay.
pub fn mirror_entries(values: &mut [f64]) {
    for v in values.iter_mut().take(2) {
        *v = -*v;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::ModelParams;
    use crate::physics::substrate::Substrate;

    #[test]
    fn odd_direction_counts_sample_every_row() {
        let swimmer = ModelParams {
            substrate: Some(Substrate::GranularSubsurface),
            directions: Some(7),
            ..Default::default()
        }
        .build()
        .unwrap();
        assert!(!is_mirror_symmetric(&swimmer));
        let even = ModelParams {
            substrate: Some(Substrate::GranularSubsurface),
            ..Default::default()
        }
        .build()
        .unwrap();
        assert_eq!(sampled_rows(&even, 21), 10..21);
        assert_eq!(sampled_rows(&even, 20), 10..20);
    }

    #[test]
    fn nodes_mirror_through_the_grid_centre() {
        assert_eq!(mirror_node(5, 0), 24);
        assert_eq!(mirror_node(5, 12), 12);
        // Row 1, column 3 of a 4 × 4 grid goes to row 2, column 0.
        let m = 4;
        assert_eq!(mirror_node(m, m + 3), 2 * m);
        assert_eq!(source_node(&(2..5), 5, 3), 21);
        assert_eq!(source_node(&(2..5), 5, 13), 13);
        let mut v = [1.0, -2.0, 3.0, 4.0, 5.0, 6.0, 0.1];
        mirror_entries(&mut v);
        assert_eq!(v, [-1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 0.1]);
    }
}
