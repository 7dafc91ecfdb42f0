//! Layer 4, geometry: the mathematics on a local connection A(α) → height functions →
//! displacement per cycle.
//!
//! 1. `minimum_perturbation`: the body frame that makes A small (Hodge–Helmholtz gauge
//!    change; SI "Minimum perturbation coordinates", Hatton & Choset 2015);
//! 2. `height`: height functions dA = ∇ × A and DA = dA + [A₁, A₂], and the Stokes integral
//!    Δ ≈ ∬_γ dA dα over a gait (main text Eq. "Δ ≈ ∬ ∇×A dα"); `fill`: masked (failed)
//!    nodes of a height field filled from the sound ones, up to [`MAX_FILLED_SHARE`];
//! 3. `magnus`: the next-order (Magnus) estimate of the net motion from body velocities;
//! 4. `family`: one height function for a family of circles about one centre;
//! 5. `optimize`: soap-bubble ascent to Fourier gaits (Ramasamy & Hatton 2019);
//! 6. `frame_change`: net poses and trajectories re-expressed in a frame offset by β(α).
//!
//! Units: w dimensionless (κλ_s); x, y in BL and θ in rad per cycle. Fields are row-major,
//! index i·m + j with i the w₁ index.

pub(crate) mod family;
pub(crate) mod fill;
pub(crate) mod frame_change;
pub(crate) mod height;
pub(crate) mod magnus;
pub(crate) mod minimum_perturbation;
pub(crate) mod optimize;

pub use family::{family_connection, family_height};
pub use fill::MAX_FILLED_SHARE;
pub use frame_change::{net_in_frame, trajectory_in_frame};
pub use height::{exp_corrected, line_integral, HeightFunction};
pub use magnus::{magnus, magnus_from, start_average};
pub use minimum_perturbation::{minimum_perturbation, Mpc, MpcParams};
pub use optimize::Objective;
