//! A model sampled once: the swimmer, its local connection on a grid, and (for the mpc frame)
//! the gauge, from which every geometric result of that model follows without new solves.
//!
//! The connection A is sampled in the posture frame (mean for mpc, see
//! [`crate::physics::body`]); [`SampledModel::connection`] and [`SampledModel::height`] give A,
//! dA and DA in the requested frame, and [`SampledModel::rft`] the direct-RFT net pose per cycle
//! in that frame (conjugated by β(α₀) for mpc, [`crate::geometry::frame_change`]). Fields are row-major
//! like every [`crate::shape::grid::ScalarField`]. [`SampledModel::flagged`] lists the nodes
//! where the force balance failed (masked) or has a second solution (ambiguous), as (w1, w2).

use crate::error::Result;
use crate::geometry::frame_change::net_in_frame;
use crate::geometry::height::HeightFunction;
use crate::geometry::minimum_perturbation::{minimum_perturbation, Mpc, MpcParams};
use crate::physics::ambiguity::SampleReport;
use crate::physics::body::Frame;
use crate::physics::connection::ConnectionField;
use crate::physics::model::Swimmer;
use crate::physics::params::ModelParams;
use crate::physics::simulate::simulate;
use crate::physics::solve::SolverStats;
use crate::shape::gait::Gait;
use crate::shape::grid::Grid;
use serde::Serialize;

/// A swimmer with its connection sampled on a grid, in one frame.
#[derive(Debug)]
pub struct SampledModel {
    /// The swimmer (postures in the head or mean frame; mean for mpc).
    pub swimmer: Swimmer,
    /// The requested frame.
    pub frame: Frame,
    /// A in the posture frame (mean for mpc).
    pub base: ConnectionField,
    /// The mpc solution (mpc frame only).
    pub mpc: Option<Mpc>,
    /// Body-velocity solves used to sample A.
    pub stats: SolverStats,
    /// The failed and ambiguous nodes of the sampling.
    pub report: SampleReport,
}

/// Flagged grid nodes as `[w1, w2]` coordinates, in row-major node order (i = w1 index).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct FlaggedNodes {
    /// Nodes where the force balance failed: NaN in every field (masked).
    pub masked_nodes: Vec<[f64; 2]>,
    /// Nodes where the balance has a second solution; the field keeps the branch continued
    /// from the row centre (`physics::branches`).
    pub ambiguous_nodes: Vec<[f64; 2]>,
}

impl SampledModel {
    /// Builds the swimmer, samples A on `grid` and, for `frame = mpc`, solves the gauge (no
    /// work budget: the commands go through [`crate::analysis::options::AnalysisOptions`]).
    pub fn new(model: &ModelParams, grid: Grid, mpc: &MpcParams) -> Result<Self> {
        Self::from_swimmer(model.build()?, grid, mpc)
    }

    /// [`SampledModel::new`] for a swimmer already built.
    pub fn from_swimmer(swimmer: Swimmer, grid: Grid, mpc: &MpcParams) -> Result<Self> {
        let mut stats = SolverStats::default();
        let (base, report) =
            ConnectionField::sample_with_report(&swimmer, grid, &mut stats, &mut |_, _| {})?;
        let frame = swimmer.frame();
        Self::from_parts(swimmer, frame, (base, report), stats, mpc)
    }

    /// Wraps an already sampled and checked connection ([`ConnectionField::checked`]; `base`
    /// in the swimmer's posture frame).
    pub fn from_parts(
        swimmer: Swimmer,
        frame: Frame,
        (base, report): (ConnectionField, SampleReport),
        stats: SolverStats,
        mpc: &MpcParams,
    ) -> Result<Self> {
        let mpc = match frame {
            Frame::Mpc => Some(minimum_perturbation(&base, mpc)?),
            _ => None,
        };
        Ok(SampledModel {
            swimmer,
            frame,
            base,
            mpc,
            stats,
            report,
        })
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        self.base.grid()
    }

    /// The failed and ambiguous nodes as coordinates.
    pub fn flagged(&self) -> FlaggedNodes {
        let axis = self.grid().axis();
        let at = |nodes: &[usize]| {
            nodes
                .iter()
                .map(|&k| [axis[k / axis.len()], axis[k % axis.len()]])
                .collect()
        };
        FlaggedNodes {
            masked_nodes: at(&self.report.failed),
            ambiguous_nodes: at(&self.report.ambiguous),
        }
    }

    /// A in the requested frame.
    pub fn connection(&self) -> &ConnectionField {
        self.mpc.as_ref().map_or(&self.base, |m| &m.connection)
    }

    /// dA (or DA with `bracket`) in the requested frame.
    pub fn height(&self, bracket: bool) -> HeightFunction {
        if bracket {
            HeightFunction::total(self.connection())
        } else {
            HeightFunction::curl(self.connection())
        }
    }

    /// Direct-RFT net pose per cycle of `gait`, in the requested frame.
    pub fn rft(&self, gait: &dyn Gait, steps: usize, stats: &mut SolverStats) -> Result<[f64; 3]> {
        let net = simulate(&self.swimmer, gait, steps, stats)?.net;
        Ok(self.in_frame(gait, net))
    }

    /// A net pose per cycle of `gait` in the posture frame (a direct-RFT `net`), in the
    /// requested frame: itself, or conjugated by β(α₀) for mpc ([`net_in_frame`]).
    pub fn in_frame(&self, gait: &dyn Gait, net: [f64; 3]) -> [f64; 3] {
        match &self.mpc {
            Some(m) => net_in_frame(&|a| m.beta_at(a), gait, net),
            None => net,
        }
    }
}
