//! Layer 1, shape space: the space of the shape variables α = (w₁, w₂) that every layer above
//! uses (physics samples its connection on a grid, geometry integrates over gaits, analysis
//! chooses the grid from a gait's extent).
//!
//! 1. `grid`: the square shape-space grid and bicubic scalar fields on it;
//! 2. `gait`: closed paths α(t) in shape space (circle, offset circle, ellipse, Fourier,
//!    polyline), clockwise = forward for the serpenoid;
//! 3. `extent`: the largest |w₁|, |w₂| a gait reaches (the default grid range).
//!
//! Units: w dimensionless (κλ_s). Fields are row-major, index i·m + j with i the w₁ index.

pub(crate) mod extent;
pub(crate) mod gait;
pub(crate) mod grid;

pub use extent::extent;
pub use gait::{signed_area, Circle, Ellipse, Fourier, Gait, Polyline};
pub use grid::{Grid, ScalarField};
