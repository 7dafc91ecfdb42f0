//! Layer 2, kinematics: midlines → shape variables (SI "Curvature measurements" and
//! "Principal components analysis" of Rieser, Chong et al. 2024).
//!
//! 1. [`midline`]: read long CSV, WCON, DeepLabCut CSV or the project's JSON into trials of
//!    frames of (x, y) points in the file's units, head first;
//! 2. `resample`: N points evenly spaced in arc length (cubic spline), optional smoothing;
//!    `smoothing`: by default a penalised smoother of the raw points chosen from the data's
//!    noise (the bandwidth of least curvature risk), and the noise covariance the PCA removes;
//! 3. `curvature`: κ(s) = dθ/ds from the tangent angle, λ_s from zero crossings, κλ_s;
//! 4. `pca`: the pooled covariance of κλ_s over all frames and its eigenmodes; the first two
//!    give the shape variables (w₁, w₂), and each mode's sine fit;
//! 5. `template`: gait cycles in (w₁, w₂), the fitted serpenoid circle and the density;
//! 6. `options`: the options of the `pca` command ([`PcaOptions`]), read by loading, pooling
//!    and the report; `report`: the whole `pca` command, files → [`PcaReport`];
//! 7. [`observe`]: the motion through the world per gait cycle (displacement, rotation, slip);
//!    `observed_path`: the cycles' average path in (w₁, w₂), mean ± sd per phase;
//!    [`reynolds`]: the observed swimmer's Reynolds number in water, and whether RFT applies.
//!
//! `synthetic` makes serpenoid midlines (the built-in example, and ground truth for tests).
//! Layout: frame-major arrays, N values per frame; lengths in file units, κλ_s dimensionless.

pub(crate) mod curvature;
mod loading;
pub mod midline;
pub mod observe;
pub(crate) mod observed_path;
pub(crate) mod options;
pub(crate) mod pca;
pub(crate) mod plausibility;
mod pooling;
pub(crate) mod report;
pub(crate) mod resample;
pub mod reynolds;
pub(crate) mod smoothing;
pub(crate) mod synthetic;
pub(crate) mod template;

pub use curvature::{curvature, LambdaSMode, ZeroCrossings};
pub use observed_path::{observed_path, CycleSpan, ObservedPath, PHASES};
pub use options::PcaOptions;
pub use pca::{wrap, ModeFit, Pca};
pub use report::{
    analyze, analyze_inputs, analyze_motion, analyze_trials, curvatures, load_files, pool,
    read_files, Counts, FileFacts, Inputs, PcaReport, Pooled, TrialCurvature, TrialMotion,
};
pub use resample::{resample, Spline};
pub use smoothing::{Smoother, SmoothingReport};
pub use synthetic::{example_csv, serpenoid, serpenoid_midlines, ExampleOptions, SplitMix};
pub use template::{
    circle_fit, density, segment_cycles, summarise, Cycle, Density, MeanSd, Template,
};
