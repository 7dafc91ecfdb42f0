//! geophase: geometric-phase analysis of undulatory locomotion.
//!
//! The pipeline of Rieser, Chong et al., *Geometric phase predicts locomotion performance in
//! undulating living systems across scales* (PNAS 2024), one module per layer, bottom to top;
//! a module imports only from its own layer and the ones below (`tests/rust/layout.rs` checks it):
//!
//! 0. [`error`]: the one error type; [`se2`]: the group operations every layer shares;
//! 1. [`shape`]: shape space itself: the grid, gaits α(t) and their extent;
//! 2. [`kinematics`]: midlines → curvature κλ_s → PCA → shape variables (w₁, w₂) and templates;
//!    observed locomotion;
//! 3. [`physics`]: resistive force theory → body velocity ξ(α, α̇) → local connection A(α),
//!    and direct RFT integration;
//! 4. [`geometry`]: the mathematics on A: height functions (curl of A, in a chosen body
//!    frame), Stokes integrals over gaits, the minimum-perturbation frame, gait optimisation;
//! 5. [`analysis`]: what the commands compute from it: predicted displacement per cycle beside
//!    direct RFT, curves, maps, bands, the error decomposition, calibration.
//!
//! Everything but `bindings` is pure Rust; `bindings`, compiled for wasm32 only (with its JS
//! dependencies), is the only module that touches JavaScript.
//!
//! ```
//! use geophase::analysis::{predict, AnalysisOptions, PredictParams};
//! use geophase::physics::ModelParams;
//!
//! let model = ModelParams { preset: Some("c-elegans".into()), ..Default::default() };
//! let options = AnalysisOptions { grid: 21, ..Default::default() };
//! let p = predict(&PredictParams { model, amplitude: 6.0, options, ..Default::default() })?;
//! assert!(p.geometric.dx > 0.0 && (p.geometric.bl / p.rft.bl - 1.0).abs() < 0.05);
//! # Ok::<(), geophase::Error>(())
//! ```

pub mod error;
pub mod se2;

pub mod analysis;
pub mod geometry;
pub mod kinematics;
pub mod physics;
pub mod shape;

#[cfg(feature = "figures")]
pub mod figure;

#[cfg(target_arch = "wasm32")]
pub mod bindings;

pub use error::{Error, Result};
