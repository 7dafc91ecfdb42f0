//! Error decomposition of the geometric prediction for one gait: where the gap to direct RFT
//! comes from.
//!
//! Seven estimates of the net displacement per cycle, side by side (BL and rad per cycle, in the
//! model's frame, `mpc` included):
//! - `linear_curl`: Δ ≈ ∬_γ dA (main text Eq. "Δ ≈ ∬ ∇×A dα", the classic prediction);
//! - `linear_total`: the same with DA = dA + [A₁, A₂] (Hatton & Choset 2015);
//! - `exp_map`: e^{Δ_curl}, the SI's e^{ξ̄T} ([`crate::geometry::height::exp_corrected`]);
//! - `body_velocity_integral`: ∮ ξ(α, α̇) dt with the *true* nonlinear body velocity of the
//!   force balance along the gait, integrated component-wise in the body frame (no group
//!   composition): the linear approximation of main text Eq. "Δ ≈ ∫ A α̇ dt" without the
//!   linearity ansatz ξ = A α̇;
//! - `directional`: the same integral with ξ from the sampled directional connection
//!   ([`crate::physics::directional`]: interpolated in α and in the direction of α̇, no solves
//!   along the gait), the geometric prediction without the linearity ansatz;
//! - `next_order`: exp(Ω₁ + Ω₂) of the directional ξ, the second-order Magnus estimate of what
//!   composition on SE(2) adds ([`crate::geometry::magnus`]);
//! - `rft`: direct RFT, ġ = g ξ over one cycle ([`crate::physics::simulate`]), from the start
//!   phase t = 0 (as `predict`), and `rft_start_mean`, the same cycle seen from every start phase
//!   of its steps and averaged (the integrals are start-independent, a net pose is not).
//!
//! **Vectors.** Every estimate carries its direction, atan2(dy, dx) from the body axis in
//! degrees, and its errors against the reference named in [`Decomposition::reference`]
//! (`rft_start_mean`): `vector_error` = |(dx, dy) − (dx, dy)_ref| / bl_ref and `length_error` =
//! bl / bl_ref − 1. A length can agree while the direction is off by tens of degrees
//! (sidewinding), which only the vector error shows.
//!
//! So `linear_curl − body_velocity_integral` is the linearity-ansatz error (zero for linear laws
//! up to the O(h²) grid error) and `body_velocity_integral − rft` the non-commutativity error
//! (the parallel-parking effect). The ansatz error is reported with the mean regression residual
//! √(Σ|ξ_k − Aα̇_k|²/Σ|ξ_k|²) of the connection along the gait (Figs. S1–S4).
//!
//! In mpc the true body velocity is moved to the new frame exactly as the connection is
//! ([`crate::geometry::minimum_perturbation`]): ξ' = Ad_{β⁻¹} ξ + β⁻¹β̇ with β̇ = ∇β · α̇ from
//! the same central differences, so for a linear law ξ' = A'α̇ node for node.
//! The integral is the periodic trapezoid rule over `steps` phases (spectrally accurate for
//! smooth gaits; one body-velocity solve per phase).

use crate::analysis::budget::Work;
use crate::analysis::patches::{measure as measure_track, world_body, MeasuredTrack, CYCLES};
use crate::analysis::predict::{Displacement, PredictParams};
use crate::analysis::sampled::SampledModel;
use crate::error::Result;
use crate::geometry::family::family_height;
use crate::geometry::height::exp_corrected;
use crate::geometry::magnus::{magnus, start_average};
use crate::physics::directional::{DirectionalField, Origin, Representation, DEFAULT_DIRECTIONS};
use crate::physics::simulate::simulate;
use crate::physics::solve::SolverStats;
use crate::shape::gait::{phases, Gait};
use serde::Serialize;

mod integrals;
pub use integrals::{body_velocity_integral, directional_integral, mean_residual};
use integrals::{directional_velocities, frame_velocities, sum};

/// One estimate of the net displacement per cycle, with its direction and its errors against
/// the decomposition's reference.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    /// Forward (BL).
    pub dx: f64,
    /// Lateral (BL).
    pub dy: f64,
    /// Rotation (rad).
    pub dtheta: f64,
    /// √(dx² + dy²) (BL).
    pub bl: f64,
    /// atan2(dy, dx) in degrees, from the body frame's x axis.
    pub direction: f64,
    /// |(dx, dy) − reference| / bl of the reference.
    pub vector_error: f64,
    /// bl / bl of the reference − 1.
    pub length_error: f64,
}

impl Estimate {
    /// `d` with its direction and its errors against `reference` (both `[dx, dy, dθ]`).
    pub fn new(d: [f64; 3], reference: [f64; 3]) -> Self {
        let Displacement { dx, dy, dtheta, bl } = Displacement::from(d);
        let ref_bl = reference[0].hypot(reference[1]);
        let rel = |x: f64| if ref_bl > 0.0 { x / ref_bl } else { f64::NAN };
        Estimate {
            dx,
            dy,
            dtheta,
            bl,
            direction: dy.atan2(dx).to_degrees(),
            vector_error: rel((dx - reference[0]).hypot(dy - reference[1])),
            length_error: rel(bl - ref_bl),
        }
    }

    /// The displacement without the comparison.
    pub fn displacement(&self) -> Displacement {
        Displacement {
            dx: self.dx,
            dy: self.dy,
            dtheta: self.dtheta,
            bl: self.bl,
        }
    }
}

/// What the directional field cost against the linear connection's sampling.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DirectionalCost {
    /// Solved directions per node K (2 for a linear law).
    pub directions: usize,
    /// Representation between them.
    pub representation: Representation,
    /// Where each node's directions start.
    pub origin: Origin,
    /// Solves of the linear connection's sampling (its probes included).
    pub linear_solves: u64,
    /// Solves of the directional field.
    pub directional_solves: u64,
    /// directional / linear solves.
    pub ratio: f64,
    /// Mean representation-error estimate of the field along the gait
    /// ([`DirectionalField::error`]).
    pub mean_error: f64,
    /// Directions that failed to converge and were filled in φ ([`DirectionalField::filled`]).
    pub filled: usize,
    /// Nodes masked in the directional field.
    pub masked_nodes: usize,
}

/// The estimates of one gait's net displacement per cycle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Decomposition {
    /// ∬ dA.
    pub linear_curl: Estimate,
    /// ∬ DA.
    pub linear_total: Estimate,
    /// e^{∬ dA}.
    pub exp_map: Estimate,
    /// ∮ ξ dt with ξ from the directional connection.
    pub directional: Estimate,
    /// exp(Ω₁ + Ω₂) of the directional ξ, averaged over start phases.
    pub next_order: Estimate,
    /// ∮ ξ(α, α̇) dt with the nonlinear ξ.
    pub body_velocity_integral: Estimate,
    /// Direct RFT from the start phase t = 0.
    pub rft: Estimate,
    /// Direct RFT averaged over the start phases.
    pub rft_start_mean: Estimate,
    /// The largest distance (BL) of one start phase's net displacement from `rft_start_mean`.
    pub rft_start_spread: f64,
    /// The estimate every error is measured against: `rft_start_mean`.
    pub reference: &'static str,
    /// The directional field's cost.
    pub cost: DirectionalCost,
    /// For a circular gait (and not in mpc): its family's height function checked against the
    /// directional line integral (`crate::geometry::family`).
    pub family: Option<FamilyCheck>,
    /// With a contact model (sidewinding): the track angle measured from direct RFT's static
    /// contact patches (`crate::analysis::patches`).
    pub track: Option<MeasuredTrack>,
}

/// ∬ curl B of the gait's family of circles against the directional line integral ∮ B·dα.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FamilyCheck {
    /// The family's centre c.
    pub centre: [f64; 2],
    /// ∬ curl B over the gait.
    pub curl: Displacement,
    /// ∮ ξ dt of the directional field along the gait (= `directional`).
    pub line: Displacement,
}

/// The error sources in BL per cycle and which one dominates.
///
/// `ansatz` and `noncommutativity` are differences of `bl`; the `_vector` norms
/// |(dx, dy) − (dx', dy')| also count errors in direction, which `bl` hides (for sidewinding
/// the body-velocity integral and RFT can agree in `bl` but not in heading). `dominant` is
/// decided on the vector norms. RFT here is the start-phase mean.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ErrorBudget {
    /// bl(linear_curl) − bl(body_velocity_integral): the linearity ansatz.
    pub ansatz: f64,
    /// bl(body_velocity_integral) − bl(rft): non-commutativity.
    pub noncommutativity: f64,
    /// |linear_curl − body_velocity_integral| in the plane (BL).
    pub ansatz_vector: f64,
    /// |body_velocity_integral − rft| in the plane (BL).
    pub noncommutativity_vector: f64,
    /// |directional − body_velocity_integral| in the plane (BL): what the directional field's
    /// representation leaves of the ansatz error.
    pub directional_vector: f64,
    /// |next_order − rft| in the plane (BL): what the second-order Magnus estimate leaves of
    /// non-commutativity.
    pub next_order_vector: f64,
    /// Mean regression residual of the connection along the gait (0 for linear laws).
    pub ansatz_residual: f64,
    /// `ansatz` or `noncommutativity`, whichever is larger in magnitude.
    pub dominant: &'static str,
    /// One sentence for the page and the reproduction report.
    pub summary: String,
}

impl Decomposition {
    /// The error budget; `ansatz_residual` comes from [`mean_residual`].
    pub fn budget(&self, ansatz_residual: f64) -> ErrorBudget {
        let rft = &self.rft_start_mean;
        let ansatz = self.linear_curl.bl - self.body_velocity_integral.bl;
        let noncommutativity = self.body_velocity_integral.bl - rft.bl;
        let apart = |a: &Estimate, b: &Estimate| (a.dx - b.dx).hypot(a.dy - b.dy);
        let ansatz_vector = apart(&self.linear_curl, &self.body_velocity_integral);
        let noncommutativity_vector = apart(&self.body_velocity_integral, rft);
        let directional_vector = apart(&self.directional, &self.body_velocity_integral);
        let next_order_vector = apart(&self.next_order, rft);
        let dominant = if ansatz_vector >= noncommutativity_vector {
            "ansatz"
        } else {
            "noncommutativity"
        };
        let pct = |d: f64| {
            if rft.bl > 0.0 {
                100.0 * d / rft.bl
            } else {
                0.0
            }
        };
        let summary = format!(
            "against direct RFT averaged over the start phase: the linearity ansatz moves the prediction by {ansatz:+.3} BL in length ({:+.1}% of RFT; {ansatz_vector:.3} BL as a vector; mean residual {:.1}%), non-commutativity by {noncommutativity:+.3} BL ({:+.1}%; {noncommutativity_vector:.3} BL as a vector): {} dominates; the directional connection is {directional_vector:.3} BL from the body-velocity integral and its next-order estimate {next_order_vector:.3} BL from RFT",
            pct(ansatz),
            100.0 * ansatz_residual,
            pct(noncommutativity),
            if dominant == "ansatz" { "the ansatz" } else { "non-commutativity" },
        );
        ErrorBudget {
            ansatz,
            noncommutativity,
            ansatz_vector,
            noncommutativity_vector,
            directional_vector,
            next_order_vector,
            ansatz_residual,
            dominant,
            summary,
        }
    }
}

/// The estimates for `gait` on a sampled model (`steps` RK steps and quadrature phases), with
/// the directional field sampled here ([`DEFAULT_DIRECTIONS`], the default [`Representation`],
/// the swimmer's [`Origin::of`]).
pub fn decompose(
    model: &SampledModel,
    gait: &dyn Gait,
    steps: usize,
    stats: &mut SolverStats,
) -> Result<Decomposition> {
    let field = DirectionalField::sample(
        &model.swimmer,
        *model.grid(),
        DEFAULT_DIRECTIONS,
        Representation::default(),
    )?;
    stats.merge(field.stats);
    decompose_with(model, &field, gait, steps, stats)
}

/// [`decompose`] with a directional field already sampled on the model's grid.
pub fn decompose_with(
    model: &SampledModel,
    field: &DirectionalField,
    gait: &dyn Gait,
    steps: usize,
    stats: &mut SolverStats,
) -> Result<Decomposition> {
    let curl = model.height(false).integrate(gait)?;
    let total = model.height(true).integrate(gait)?;
    let h = gait.period() / crate::physics::simulate::require_steps(steps)? as f64;
    let bvi = sum(
        &frame_velocities(model, gait, steps, &mut |a, v| {
            model.swimmer.body_velocity(a, v, stats)
        })?,
        h,
    );
    let dir_xi = directional_velocities(model, field, gait, steps)?;
    let trajectory = simulate(&model.swimmer, gait, steps, stats)?;
    let offset = |k: usize| {
        model
            .mpc
            .as_ref()
            .map_or([0.0; 3], |m| m.beta_at(gait.shape(k as f64 * h)))
    };
    let rft = crate::se2::conjugate(offset(0), trajectory.net);
    let (mean, spread) = start_average(&trajectory.poses, trajectory.net, &offset);
    let e = |d: [f64; 3]| Estimate::new(d, mean);
    let samples = phases(gait, steps);
    let mean_error = samples
        .iter()
        .map(|&t| field.error.at(gait.shape(t)))
        .sum::<f64>()
        / steps as f64;
    let linear_solves = model.stats.solves;
    let directional = sum(&dir_xi, h);
    let family = match (&model.mpc, circle_centre(gait, &samples)) {
        (None, Some(centre)) => {
            let curl = family_height(field, centre)?.integrate(gait)?;
            Some(FamilyCheck {
                centre,
                curl: curl.into(),
                line: directional.into(),
            })
        }
        _ => None,
    };
    let track = match model.swimmer.contact_model() {
        Some(_) => Some(measure_track(&world_body(
            &model.swimmer,
            gait,
            &trajectory.poses,
            CYCLES,
        )?)),
        None => None,
    };
    Ok(Decomposition {
        linear_curl: e(curl),
        linear_total: e(total),
        exp_map: e(exp_corrected(curl)),
        directional: e(directional),
        next_order: e(magnus(&dir_xi, h)),
        body_velocity_integral: e(bvi),
        rft: e(rft),
        rft_start_mean: e(mean),
        rft_start_spread: spread,
        reference: "rft_start_mean",
        cost: DirectionalCost {
            directions: field.directions(),
            representation: field.representation(),
            origin: field.origin(),
            linear_solves,
            directional_solves: field.stats.solves,
            ratio: if linear_solves > 0 {
                field.stats.solves as f64 / linear_solves as f64
            } else {
                f64::NAN
            },
            mean_error,
            filled: field.filled,
            masked_nodes: field.failed.len(),
        },
        family,
        track,
    })
}

/// The centre of `gait` when it is a circle (every sampled shape at one distance from the mean
/// shape, to 10⁻⁹ relative), else `None`.
fn circle_centre(gait: &dyn Gait, samples: &[f64]) -> Option<[f64; 2]> {
    let n = samples.len() as f64;
    let pts: Vec<[f64; 2]> = samples.iter().map(|&t| gait.shape(t)).collect();
    let c = [
        pts.iter().map(|p| p[0]).sum::<f64>() / n,
        pts.iter().map(|p| p[1]).sum::<f64>() / n,
    ];
    let r: Vec<f64> = pts
        .iter()
        .map(|p| (p[0] - c[0]).hypot(p[1] - c[1]))
        .collect();
    let (lo, hi) = r
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    (hi > 0.0 && hi - lo <= 1e-9 * hi).then_some(c)
}

/// The work of a decomposition (`crate::analysis::budget`): the prediction's and the
/// directional field's, grid² × K × segments with K = [`DEFAULT_DIRECTIONS`] (2 for a linear
/// law).
pub fn decompose_work(p: &PredictParams) -> Result<Work> {
    let swimmer = p.model.build()?;
    Ok(p.work()?
        .plus(directional_work(&swimmer, &p.sample_grid()?)))
}

/// The work of sampling the directional field of `swimmer` on `grid`: grid² × K × segments with
/// K = [`DEFAULT_DIRECTIONS`] (2 for a linear law).
pub fn directional_work(
    swimmer: &crate::physics::model::Swimmer,
    grid: &crate::shape::grid::Grid,
) -> Work {
    let k = if swimmer.law().is_linear() {
        2
    } else {
        DEFAULT_DIRECTIONS
    };
    let (m, n) = (grid.m() as u64, swimmer.basis().segments());
    Work {
        grids: 1,
        grid: grid.m(),
        directions: k,
        segments: n,
        estimate: (m * m).saturating_mul(k as u64).saturating_mul(n as u64),
    }
}
