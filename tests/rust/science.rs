//! Science checks: the error decomposition, uncertainty bands and sidewinding descriptors
//! (crate/src/geometry/{decomposition, bands, track}.rs) against theory and the paper.

use geophase::geometry::{runs, Band, Vary};
use geophase::geometry::{body_velocity_integral, decompose, mean_residual};
use geophase::geometry::Circle;
use geophase::geometry::Grid;
use geophase::geometry::MpcParams;
use geophase::geometry::RANGE_MARGIN;
use geophase::geometry::{predict, Displacement, PredictParams};
use geophase::geometry::{AnalysisOptions, SampledModel};
use geophase::geometry::{mean_contact_fraction, track_angle};
use geophase::physics::ModelParams;
use geophase::physics::SolverStats;

fn sampled(model: ModelParams, amplitude: f64, grid: usize) -> SampledModel {
    let grid = Grid::symmetric(RANGE_MARGIN * amplitude, grid).unwrap();
    SampledModel::new(&model, grid, &MpcParams::default()).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn viscous_gait_five_entries_agree_within_one_percent() {
    // Linear law: ξ = A α̇ exactly, so the body-velocity integral equals ∮ A·dα = ∬ dA up to the
    // O(h²) grid error (< 0.1 % at 51 nodes). For the centred forward gait dθ = 0 and dy = 0
    // by the body's fore–aft symmetry, so the bracket, the exp map and the group composition
    // only enter at third order in the amplitude; at κ_mλ_s = 3 (half the animal's) they stay
    // below 1 %, the tolerance.
    let model = ModelParams { drag_ratio: Some(1.5), waves: Some(0.73), ..Default::default() };
    let m = sampled(model, 3.0, 51);
    let gait = Circle::new(3.0, 0.0).unwrap();
    let mut st = SolverStats::default();
    let d = decompose(&m, &gait, 200, &mut st).unwrap();
    let all = [d.linear_curl, d.linear_total, d.exp_map, d.body_velocity_integral, d.rft];
    for e in &all {
        assert!(rel(e.bl, d.rft.bl) < 0.01, "{e:?} vs rft {:?}", d.rft);
    }
    assert!(rel(d.linear_curl.dx, d.body_velocity_integral.dx) < 1e-3, "no ansatz gap for a linear law: {d:?}");
    assert_eq!(mean_residual(&m, &gait, 90), 0.0);
}

#[test]
fn rate_independent_law_body_velocity_integral_matches_rft_and_the_ansatz_gap_is_reported() {
    // Sandfish (granular subsurface, Table S1, κ_mλ_s = 4.3): for a forward gait the net rotation
    // is zero by symmetry and the lateral oscillation is small, so composing the true ξ on SE(2)
    // differs from summing it component-wise only at third order (< 2 %). The regressed
    // connection, however, is not ξ: its gap is the linearity ansatz, which must show up as a
    // non-zero residual and a non-zero `ansatz` term in the budget.
    let model = ModelParams { preset: Some("sandfish".into()), ..Default::default() };
    let m = sampled(model, 4.3, 41);
    let gait = Circle::new(4.3, 0.0).unwrap();
    let mut st = SolverStats::default();
    let d = decompose(&m, &gait, 200, &mut st).unwrap();
    assert!(rel(d.body_velocity_integral.bl, d.rft.bl) < 0.02, "{d:?}");
    let residual = mean_residual(&m, &gait, 90);
    let budget = d.budget(residual);
    assert!(residual > 0.01, "a nonlinear law is not exactly linear in α̇: {residual}");
    assert!(budget.ansatz.abs() > budget.noncommutativity.abs(), "{budget:?}");
    assert!(budget.summary.contains("ansatz"), "{}", budget.summary);
    eprintln!("sandfish decomposition {d:?}\n{}", budget.summary);
}

#[test]
fn mpc_body_velocity_integral_equals_the_mpc_line_integral_for_a_linear_law() {
    // In mpc the true ξ is moved to the new frame with the same β and ∇β as the connection,
    // so for a viscous law ∮ ξ' dt = ∮ A'·dα (up to interpolation of A' against exact ξ).
    let model = ModelParams { drag_ratio: Some(2.0), frame: Some(geophase::physics::Frame::Mpc), ..Default::default() };
    let m = sampled(model, 5.0, 51);
    let gait = Circle::new(5.0, 1.0).unwrap();
    let mut st = SolverStats::default();
    let bvi = body_velocity_integral(&m, &gait, 200, &mut st).unwrap();
    let line = geophase::geometry::line_integral(m.connection(), &gait).unwrap();
    for r in 0..3 {
        assert!((bvi[r] - line[r]).abs() < 2e-3 * line[0].abs().max(line[2].abs()), "{bvi:?} vs {line:?}");
    }
}

#[test]
fn c_elegans_drag_ratio_band_ends_are_the_runs_at_its_ends() {
    // Fig. 6E: the worm's drag ratio is uncertain between 1.5 and 2.5; the band's min and max
    // must be exactly the predictions at the two ends (bl grows monotonically with anisotropy).
    let base = serde_json::json!({"preset": "c-elegans", "amplitude": 7.9, "grid": 21});
    let vary = [Vary::parse("drag_ratio=1.5:2.5").unwrap()];
    let allowed = vec!["drag_ratio".to_string()];
    let mut results = Vec::new();
    let mut values = Vec::new();
    for (v, params) in runs(&base, &vary, &allowed).unwrap() {
        let p: PredictParams = serde_json::from_value(params).unwrap();
        let r = predict(&p).unwrap();
        results.push((r.geometric, Some(r.rft)));
        values.push(v);
    }
    let band = Band::new(&vary, values, &results).unwrap();
    let at = |d: f64| {
        let model = ModelParams { preset: Some("c-elegans".into()), drag_ratio: Some(d), ..Default::default() };
        predict(&PredictParams { model, amplitude: 7.9, options: AnalysisOptions { grid: 21, ..Default::default() }, ..Default::default() }).unwrap()
    };
    let (lo, hi) = (at(1.5), at(2.5));
    assert_eq!(band.geometric.bl.min, lo.geometric.bl);
    assert_eq!(band.geometric.bl.max, hi.geometric.bl);
    let rft = band.rft.unwrap();
    assert_eq!((rft.bl.min, rft.bl.max), (lo.rft.bl, hi.rft.bl));
}

#[test]
fn track_angle_of_a_pure_lateral_and_an_oblique_motion() {
    let d = Displacement::from([0.3, -0.3 * 3f64.sqrt(), 0.0]);
    assert!((track_angle(&d) - 60.0).abs() < 1e-9);
}

#[test]
fn full_contact_swimmers_have_contact_fraction_one() {
    let s = ModelParams { drag_ratio: Some(2.0), ..Default::default() }.build().unwrap();
    let f = mean_contact_fraction(&s, &Circle::new(6.0, 0.0).unwrap(), 32).unwrap();
    assert_eq!((f.mean, f.min, f.max), (1.0, 1.0, 1.0));
}

#[test]
fn sidewinder_preset_puts_a_third_of_the_body_on_the_ground_on_average() {
    // SI "Changing substrate contact": about 34 % of the body on the ground. The preset's b is
    // derived from that mean for an infinite body; on the 1.5-wave body the phase average over
    // the animal's gait comes within 1 percentage point of it (the fraction swings ±11 points).
    let b = geophase::geometry::offset_for_mean_contact(15.0, 0.34);
    let s = ModelParams { preset: Some("sidewinder".into()), contact_b: Some(b), ..Default::default() }.build().unwrap();
    let f = mean_contact_fraction(&s, &Circle::new(8.2, 0.0).unwrap(), 360).unwrap();
    assert!((f.mean - 0.34).abs() < 0.01, "{f:?}");
    assert!(f.min < f.mean && f.mean < f.max);
    // As printed (b = 0.5), 34 % is the cycle's minimum and the mean is about 49 %.
    let printed = ModelParams { preset: Some("sidewinder".into()), contact_b: Some(0.5), ..Default::default() }.build().unwrap();
    let f = mean_contact_fraction(&printed, &Circle::new(8.2, 0.0).unwrap(), 360).unwrap();
    assert!((f.min - 0.334).abs() < 0.01 && (f.mean - 0.49).abs() < 0.01, "{f:?}");
}

#[test]
fn the_sidewinder_on_a_finer_grid_fills_its_few_masked_nodes_and_reports_the_share() {
    // On 61 nodes the sidewinder preset's gait reads failed (masked) nodes over a small share of
    // its area (0.6–1.6 % on 61–101 nodes); up to 2 % (geometry/fill.rs) they are filled from the
    // sound nodes and the share is reported, so the grid convergence can be checked. Tolerance:
    // the prediction changes by ~1 % between 51 and 61 nodes (bicubic interpolation error and
    // the filled share), far below its 7 % gap to direct RFT.
    let at = |grid: usize| {
        predict(&PredictParams {
            model: ModelParams { preset: Some("sidewinder".into()), ..Default::default() },
            amplitude: 8.2,
            options: AnalysisOptions { grid, ..Default::default() },
            ..Default::default()
        })
        .unwrap()
    };
    let (coarse, fine) = (at(51), at(61));
    assert!(fine.masked > 0.0 && fine.masked <= 0.02, "{}", fine.masked);
    let rel = (fine.geometric.bl - coarse.geometric.bl).abs() / coarse.geometric.bl;
    assert!(rel < 0.03, "{} against {}", fine.geometric.bl, coarse.geometric.bl);
}
