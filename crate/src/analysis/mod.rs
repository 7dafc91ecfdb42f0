//! Layer 5, analysis: what the commands compute from a model's connection and the geometry on
//! it, each from its parameters (every field optional) to a serialisable result.
//!
//! 1. `options`: the grid, range, steps, bracket, mpc and force settings shared by every
//!    command ([`AnalysisOptions`]); `budget`: the work estimate (grid² × directions ×
//!    segments) every sampling is checked against; `sampled`: a model's connection sampled
//!    once ([`SampledModel`]) on that grid;
//! 2. `predict`: the geometric prediction beside direct RFT for one gait;
//! 3. `maps`: the height maps and gait integrals of the `height` and `gait-integral` commands;
//! 4. `curves`: performance against amplitude, turning offset, sidewinding (Figs. 5, 6E, 9),
//!    and `sweep`, the amplitude curve reported as one prediction per amplitude;
//! 5. `optimization`: the `optimize` command, the optimal Fourier gait checked by direct RFT;
//! 6. what the paper could not show: `decomposition` (the error of the prediction split into
//!    the linearity ansatz and non-commutativity), `bands` (uncertainty bands over parameter
//!    ranges), `track` (the sidewinding track angle) and `patches` (the track angle measured
//!    from the contact patches of direct RFT);
//! 7. `calibrate`: the substrate parameter at which direct RFT of a measured template moves
//!    the body as far per cycle as the animal did.
//!
//! Units: w dimensionless (κλ_s); x, y in BL and θ in rad per cycle. Fields are row-major,
//! index i·m + j with i the w₁ index.

pub(crate) mod bands;
pub(crate) mod budget;
pub(crate) mod calibrate;
pub(crate) mod curves;
pub(crate) mod decomposition;
pub(crate) mod maps;
pub(crate) mod optimization;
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
    directional_work, mean_residual, Decomposition, DirectionalCost, ErrorBudget, Estimate,
};
pub use maps::{
    gait_integral, height_map, GaitIntegral, GaitIntegralParams, GaitSpec, HeightMap, HeightParams,
};
pub use optimization::{optimize, Optimization, OptimizeParams};
pub use options::{AnalysisOptions, DEFAULT_GRID, RANGE_MARGIN};
pub use patches::{measure as measure_track, world_body, MeasuredTrack, WorldBody};
pub use predict::{predict, predict_on, Displacement, PredictParams, Prediction};
pub use sampled::{FlaggedNodes, SampledModel};
pub use sweep::{sweep, Sweep, SweepParams};
pub use track::{no_slip_displacement, track_angle, TrackAngles};
