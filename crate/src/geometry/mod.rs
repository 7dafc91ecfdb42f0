//! Stage 3, geometry: local connection → height functions → displacement per cycle.
//!
//! 1. `grid`: the square shape-space grid and bicubic scalar fields on it;
//! 2. `gait`: closed paths α(t) in shape space (circle, offset circle, ellipse, Fourier,
//!    polyline), clockwise = forward for the serpenoid;
//! 3. `minimum_perturbation`: the body frame that makes A small (Hodge–Helmholtz gauge
//!    change; SI "Minimum perturbation coordinates", Hatton & Choset 2015);
//!    `frame_change` re-expresses net poses and trajectories in such an offset frame;
//! 4. `height`: height functions dA = ∇ × A and DA = dA + [A₁, A₂], and the Stokes integral
//!    Δ ≈ ∬_γ dA dα over a gait (main text Eq. "Δ ≈ ∬ ∇×A dα");
//! 5. `sampled`: a model's connection sampled once ([`SampledModel`]) on the grid of the
//!    shared `options`; `predict`: the geometric prediction beside direct RFT for one gait;
//!    `budget`: the work estimate (grid² × directions × segments) every sampling is checked
//!    against;
//! 6. `maps`: the height maps and gait integrals of the `height` and `gait-integral` commands;
//! 7. `curves`: performance against amplitude, turning offset, sidewinding (Figs. 5, 6E, 9),
//!    and `sweep`, the amplitude curve reported as one prediction per amplitude;
//! 8. `optimize`: soap-bubble optimisation of Fourier gaits (Ramasamy & Hatton 2019);
//! 9. what the paper could not show: `decomposition` (the error of the prediction split into
//!    the linearity ansatz and non-commutativity), `bands` (uncertainty bands over parameter
//!    ranges) and `track` (the sidewinding track angle and contact fraction);
//! 10. `calibrate`: the substrate parameter at which direct RFT of a measured template moves
//!    the body as far per cycle as the animal did.
//!
//! Units: w dimensionless (κλ_s); x, y in BL and θ in rad per cycle. Fields are row-major,
//! index i·m + j with i the w₁ index.

pub(crate) mod bands;
pub(crate) mod budget;
pub(crate) mod calibrate;
pub(crate) mod curves;
pub(crate) mod decomposition;
pub(crate) mod family;
pub(crate) mod fill;
pub(crate) mod frame_change;
pub(crate) mod gait;
pub(crate) mod grid;
pub(crate) mod height;
pub(crate) mod magnus;
pub(crate) mod maps;
pub(crate) mod minimum_perturbation;
pub(crate) mod optimize;
pub(crate) mod options;
pub(crate) mod patches;
pub(crate) mod predict;
pub(crate) mod sampled;
pub(crate) mod sweep;
pub(crate) mod track;

pub use bands::{runs, Band, BandEntry, Spread, Vary};
pub use budget::{Work, COSTLIEST_SECONDS_PER_UNIT, WORK_LIMIT};
pub use calibrate::{calibrate, CalibrateParams, Calibration};
pub use curves::{
    curve, curve_series, Curve, CurveKind, CurveParams, CurvePoint, CurveSeries, Optimum,
};
pub use decomposition::{
    body_velocity_integral, decompose, decompose_with, decompose_work, directional_integral,
    mean_residual, Decomposition, DirectionalCost, ErrorBudget, Estimate,
};
pub use family::{family_connection, family_height};
pub use fill::MAX_FILLED_SHARE;
pub use frame_change::{net_in_frame, trajectory_in_frame};
pub use gait::{signed_area, Circle, Ellipse, Fourier, Gait, Polyline};
pub use grid::{Grid, ScalarField};
pub use height::{exp_corrected, line_integral, HeightFunction};
pub use magnus::{magnus, magnus_from, start_average};
pub use maps::{
    gait_integral, height_map, GaitIntegral, GaitIntegralParams, GaitSpec, HeightMap, HeightParams,
};
pub use minimum_perturbation::{minimum_perturbation, Mpc, MpcParams};
pub use optimize::{optimize, Objective, Optimization, OptimizeParams};
pub use options::{AnalysisOptions, DEFAULT_GRID, RANGE_MARGIN};
pub use patches::{measure as measure_track, world_body, MeasuredTrack, WorldBody};
pub use predict::{predict, predict_on, Displacement, PredictParams, Prediction};
pub use sampled::{FlaggedNodes, SampledModel};
pub use sweep::{sweep, Sweep, SweepParams};
pub use track::{
    mean_contact_fraction, no_slip_displacement, offset_for_mean_contact, track_angle,
    ContactFraction, TrackAngles,
};
