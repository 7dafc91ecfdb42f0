//! Layer 3, physics: a body in a medium → body velocity ξ(α, α̇) → local connection A(α).
//!
//! 1. `body`: the backbone of the serpenoid shape basis κλ_s = w₁ cos 2πns + w₂ sin 2πns at a
//!    shape α = (w₁, w₂), in the head or mean body frame (SI "Geometric formulation");
//! 2. [`rft`]: resistive force laws f(v) per unit length: viscous (Gray & Hancock 1955),
//!    granular subsurface (Maladen et al. 2009), granular surface (Schiebel et al. 2020) and
//!    anisotropic Coulomb friction (Hu et al. 2009);
//! 3. `contact`: the sidewinding contact weights c(s) (SI "Changing substrate contact");
//!    `contact_fraction`: the share of the body on the ground over a gait, and the contact
//!    offset that gives a chosen share;
//! 4. `solve`: the force/torque balance ∫ f ds = 0, ∫ r × f ds = 0 solved for ξ;
//! 5. `substrate`: the catalogue of substrates and their parameters (defaults, units,
//!    ranges, sources); `params`: what a user gives ([`ModelParams`], every field optional);
//!    `presets`: the paper's five systems (Tables S1/S2), filling what is not given;
//!    `examples`: one synthetic data set per preset (its n and κ_mλ_s);
//!    `model`: the resolved parameters built into a [`Swimmer`];
//! 6. the connection ξ = −A(α) α̇, in four steps each using only the ones before it: `node`
//!    solves one shape (regressed over shape-velocity directions for nonlinear laws);
//!    `branches` sweeps a grid row by continuation and masks failed nodes; `connection`
//!    samples the grid ([`ConnectionField`], in bands of rows); `ambiguity` checks it (the
//!    refusal of a mostly failed grid, the nodes with a second solution);
//!    `mirror`: A(−α) = −diag(1, −1, −1) A(α) without handedness, so grids solve half their rows;
//!    `directional`: ξ(α, φ) over the whole circle of shape-velocity directions, beyond A;
//! 7. `simulate`: direct RFT, ġ = g ξ integrated over one gait cycle (the check on the geometric prediction);
//!    `world`: that motion over several cycles placed in the world and written as midlines.
//!
//! Units: lengths in body lengths (BL), angles in rad, velocities per unit time of the gait.

pub(crate) mod ambiguity;
pub(crate) mod body;
pub(crate) mod branches;
pub mod coiling;
pub(crate) mod connection;
pub(crate) mod contact;
pub(crate) mod contact_fraction;
pub(crate) mod directional;
pub(crate) mod examples;
pub mod mirror;
pub(crate) mod model;
pub(crate) mod node;
pub(crate) mod params;
pub(crate) mod presets;
pub mod rft;
pub(crate) mod simulate;
pub(crate) mod solve;
pub(crate) mod substrate;
pub(crate) mod world;

pub use ambiguity::{Flood, SampleReport};
pub use body::{posture, Frame, Posture, ShapeBasis};
pub use branches::{cold_probes, Probe};
pub use connection::ConnectionField;
pub use contact::{offset_for_mean_contact, SidewindingContact};
pub use contact_fraction::{mean_contact_fraction, ContactFraction};
pub use directional::{
    DirectionalField, DirectionalRows, Origin, Representation, DEFAULT_DIRECTIONS,
};
pub use examples::{example_names, preset_example, preset_example_csv};
pub use model::Swimmer;
pub use node::{local_connection, LocalConnection};
pub use params::ModelParams;
pub use presets::{preset, presets, Preset};
pub use rft::{Coulomb, ForceLaw, GranularSubsurface, GranularSurface, NodeContext, Viscous};
pub use simulate::{simulate, Trajectory, DEFAULT_STEPS};
pub use solve::{body_velocity, residual, solve, Solution, SolverStats, TOLERANCE};
pub use substrate::{substrates, Param, Substrate, SubstrateSpec};
pub use world::{world_midlines, WorldOptions, WorldRun};
