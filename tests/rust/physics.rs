//! Physics tests from theory for every force law: symmetry, reparametrisation and
//! scale invariance, exactness of the regression for linear laws, solver residuals, validation.

use geophase::analysis::{predict, AnalysisOptions, PredictParams};
use geophase::physics::rft::{ForceLaw, NodeContext, SegmentForce, Viscous};
use geophase::physics::{
    local_connection, residual, simulate, solve, Frame, ModelParams, ShapeBasis, SolverStats,
    Substrate, Swimmer, TOLERANCE,
};
use geophase::se2::compose;
use geophase::shape::{Circle, Gait};

/// Every law, with symmetric friction where `symmetric` (odd force laws).
fn laws(symmetric: bool) -> Vec<(&'static str, ModelParams)> {
    let d = ModelParams::default;
    let (mf, mb) = if symmetric {
        (0.15, 0.15)
    } else {
        (0.109, 0.137)
    };
    vec![
        (
            "viscous",
            ModelParams {
                drag_ratio: Some(2.0),
                ..d()
            },
        ),
        (
            "granular-subsurface",
            ModelParams {
                substrate: Some(Substrate::GranularSubsurface),
                ..d()
            },
        ),
        (
            "granular-surface",
            ModelParams {
                substrate: Some(Substrate::GranularSurface),
                mu_forward: Some(mf),
                mu_backward: Some(mb),
                ..d()
            },
        ),
        (
            "coulomb",
            ModelParams {
                substrate: Some(Substrate::Coulomb),
                mu_forward: Some(mf),
                mu_backward: Some(mb),
                mu_transverse: Some(0.3),
                ..d()
            },
        ),
        (
            "sidewinding",
            ModelParams {
                substrate: Some(Substrate::Sidewinding),
                mu_forward: Some(mf),
                mu_backward: Some(mb),
                waves: Some(1.5),
                ..d()
            },
        ),
    ]
}

fn norm(g: [f64; 3]) -> f64 {
    (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt()
}

/// Back and forth along a segment of shape space: encloses no area.
#[derive(Debug)]
struct Reciprocal;
impl Gait for Reciprocal {
    fn shape(&self, t: f64) -> [f64; 2] {
        [1.0 + 5.0 * t.sin(), -2.0 + 3.0 * t.sin()]
    }
    fn shape_velocity(&self, t: f64) -> [f64; 2] {
        [5.0 * t.cos(), 3.0 * t.cos()]
    }
}

/// The serpenoid circle run with a non-uniform speed: phase τ(t) = t + 0.6 sin t.
#[derive(Debug)]
struct Uneven(Circle);
impl Gait for Uneven {
    fn shape(&self, t: f64) -> [f64; 2] {
        self.0.shape(t + 0.6 * t.sin())
    }
    fn shape_velocity(&self, t: f64) -> [f64; 2] {
        let v = self.0.shape_velocity(t + 0.6 * t.sin());
        let k = 1.0 + 0.6 * t.cos();
        [v[0] * k, v[1] * k]
    }
}

/// Any law with every force multiplied by a constant.
#[derive(Debug)]
struct Scaled(Box<dyn ForceLaw>, f64);
impl ForceLaw for Scaled {
    fn force(&self, v: [f64; 2], t: [f64; 2], ctx: NodeContext) -> SegmentForce {
        let SegmentForce { f, dfdv } = self.0.force(v, t, ctx);
        let k = self.1;
        SegmentForce {
            f: f.map(|x| k * x),
            dfdv: dfdv.map(|r| r.map(|x| k * x)),
        }
    }
    fn is_linear(&self) -> bool {
        self.0.is_linear()
    }
    fn rate_independent(&self) -> bool {
        self.0.rate_independent()
    }
}

/// A linear law that pretends not to be, to force the regression path and the Newton solve.
#[derive(Debug)]
struct Disguised(Viscous);
impl ForceLaw for Disguised {
    fn force(&self, v: [f64; 2], t: [f64; 2], ctx: NodeContext) -> SegmentForce {
        self.0.force(v, t, ctx)
    }
}

#[test]
fn isotropic_viscous_drag_gives_no_net_motion() {
    let s = ModelParams {
        drag_ratio: Some(1.0),
        ..Default::default()
    }
    .build()
    .unwrap();
    let mut st = SolverStats::default();
    let net = simulate(&s, &Circle::new(7.0, 0.0).unwrap(), 100, &mut st)
        .unwrap()
        .net;
    assert!(net[0].hypot(net[1]) < 1e-12, "{net:?}");
}

#[test]
fn reciprocal_gaits_give_no_net_motion_for_every_odd_law() {
    for (name, p) in laws(true) {
        let s = p.build().unwrap();
        let mut st = SolverStats::default();
        let net = simulate(&s, &Reciprocal, 200, &mut st).unwrap().net;
        assert!(norm(net) < 1e-9, "{name}: {net:?}");
        assert_eq!(st.failures, 0, "{name}");
    }
}

#[test]
fn asymmetric_friction_breaks_the_scallop_theorem() {
    // With mu_forward != mu_backward the law is not odd, ξ(α, −α̇) ≠ −ξ(α, α̇), so a
    // reciprocal stroke can ratchet: the scallop theorem needs time-reversible forces.
    let (_, p) = laws(false).swap_remove(3);
    let mut st = SolverStats::default();
    let net = simulate(&p.build().unwrap(), &Reciprocal, 200, &mut st)
        .unwrap()
        .net;
    assert!(norm(net) > 1e-4, "{net:?}");
}

#[test]
fn reversing_a_gait_inverts_its_displacement() {
    let gait = Circle::new(6.0, 0.0).unwrap();
    for (name, p) in laws(true) {
        let s = p.build().unwrap();
        let mut st = SolverStats::default();
        let fwd = simulate(&s, &gait, 200, &mut st).unwrap().net;
        let rev = simulate(&s, &gait.reversed(), 200, &mut st).unwrap().net;
        // Running the loop backwards is the inverse group element: g_fwd · g_rev = e.
        let e = compose(fwd, rev);
        assert!(
            norm(e) < 1e-6 * norm(fwd).max(1e-3),
            "{name}: {fwd:?} {rev:?} {e:?}"
        );
        assert!(norm(fwd) > 1e-3, "{name} should move: {fwd:?}");
    }
}

#[test]
fn body_velocity_is_proportional_to_shape_speed() {
    for (name, p) in laws(false) {
        let s = p.build().unwrap();
        let mut st = SolverStats::default();
        let (alpha, dir) = ([3.0, -4.5], [0.6, -0.8]);
        let a = s.body_velocity(alpha, dir, &mut st).unwrap();
        let b = s
            .body_velocity(alpha, [dir[0] * 37.0, dir[1] * 37.0], &mut st)
            .unwrap();
        for i in 0..3 {
            assert!(
                (b[i] - 37.0 * a[i]).abs() < 1e-8 * (1.0 + b[i].abs()),
                "{name}: {a:?} {b:?}"
            );
        }
    }
}

#[test]
fn displacement_per_cycle_does_not_depend_on_gait_speed() {
    let circle = Circle::new(6.0, 0.0).unwrap();
    for (name, p) in laws(false) {
        let s = p.build().unwrap();
        let mut st = SolverStats::default();
        let even = simulate(&s, &circle, 400, &mut st).unwrap().net;
        let uneven = simulate(&s, &Uneven(circle), 400, &mut st).unwrap().net;
        let diff = norm([
            even[0] - uneven[0],
            even[1] - uneven[1],
            even[2] - uneven[2],
        ]);
        assert!(diff < 1e-4 * norm(even), "{name}: {even:?} {uneven:?}");
        assert_eq!(st.failures, 0, "{name}");
    }
}

#[test]
fn rate_independent_displacement_does_not_depend_on_force_scale() {
    let gait = Circle::new(5.0, 1.0).unwrap();
    for (name, p) in laws(false).into_iter().skip(1) {
        let a = p.build().unwrap();
        assert!(a.law().rate_independent(), "{name}");
        let b = p
            .build()
            .unwrap()
            .map_law(|law| Box::new(Scaled(law, 40.0)));
        let mut st = SolverStats::default();
        let na = simulate(&a, &gait, 100, &mut st).unwrap().net;
        let nb = simulate(&b, &gait, 100, &mut st).unwrap().net;
        let diff = norm([na[0] - nb[0], na[1] - nb[1], na[2] - nb[2]]);
        assert!(diff < 1e-8 * norm(na), "{name}: {na:?} {nb:?}");
    }
    // The physical knob: burial depth scales subsurface forces but not the displacement.
    let run = |depth: f64| {
        let s = ModelParams {
            substrate: Some(Substrate::GranularSubsurface),
            depth: Some(depth),
            ..Default::default()
        };
        simulate(&s.build().unwrap(), &gait, 100, &mut SolverStats::default())
            .unwrap()
            .net
    };
    let (a, b) = (run(2.0), run(20.0));
    assert!(
        (a[0] - b[0]).abs() < 1e-9 * a[0].abs() && a[0] > 0.0,
        "{a:?} {b:?}"
    );
}

#[test]
fn direct_rft_converges_with_steps_for_nonlinear_laws() {
    // RKMK4 on the true nonlinear ξ: the default 200 steps per cycle agree with 1600.
    let gait = Circle::new(7.0, 0.0).unwrap();
    for (name, p) in laws(false).into_iter().skip(1) {
        let s = p.build().unwrap();
        let mut st = SolverStats::default();
        let coarse = simulate(&s, &gait, geophase::physics::DEFAULT_STEPS, &mut st)
            .unwrap()
            .net;
        let fine = simulate(&s, &gait, 1600, &mut st).unwrap().net;
        let diff = norm([
            coarse[0] - fine[0],
            coarse[1] - fine[1],
            coarse[2] - fine[2],
        ]);
        assert!(diff < 1e-4 * norm(fine), "{name}: {coarse:?} {fine:?}");
    }
}

#[test]
fn viscous_regression_equals_the_exact_connection() {
    let basis = ShapeBasis::serpenoid(1.2, 100).unwrap();
    let exact = Swimmer::new(
        Box::new(Viscous::new(2.0).unwrap()),
        basis.clone(),
        Frame::Mean,
        8,
    )
    .unwrap();
    let regressed = Swimmer::new(
        Box::new(Disguised(Viscous::new(2.0).unwrap())),
        basis,
        Frame::Mean,
        8,
    )
    .unwrap();
    let mut st = SolverStats::default();
    for alpha in [[0.0, 0.0], [4.0, -2.0], [-6.5, 3.0]] {
        let a = local_connection(&exact, alpha, &mut st).unwrap();
        let b = local_connection(&regressed, alpha, &mut st).unwrap();
        for r in 0..3 {
            for c in 0..2 {
                assert!(
                    (a.a[r][c] - b.a[r][c]).abs() < 1e-10,
                    "{alpha:?}: {:?} {:?}",
                    a.a,
                    b.a
                );
            }
        }
        assert!(b.residual < 1e-10, "{}", b.residual);
    }
    assert_eq!(st.failures, 0);
}

#[test]
fn nonlinear_laws_have_a_nonzero_linearity_residual() {
    for (name, p) in laws(false).into_iter().skip(1) {
        let s = p.build().unwrap();
        let lc = local_connection(&s, [4.0, 2.0], &mut SolverStats::default()).unwrap();
        assert!(
            lc.residual > 1e-4 && lc.residual < 1.0,
            "{name}: {}",
            lc.residual
        );
    }
}

#[test]
fn solver_residuals_fall_below_the_documented_tolerance() {
    for (name, p) in laws(false) {
        let s = p.build().unwrap();
        let mut st = SolverStats::default();
        for k in 0..12 {
            let phi = 0.37 + k as f64 * 0.52;
            let alpha = [7.0 * phi.cos(), 7.0 * (1.3 * phi).sin()];
            let dir = [(2.0 * phi).cos(), (2.0 * phi).sin()];
            let xi = s.body_velocity(alpha, dir, &mut st).unwrap();
            let post = s.posture(alpha).unwrap();
            let ctx = s.contact(alpha, &post).unwrap();
            let (res, scale) = residual(s.law(), &post, &ctx, dir, xi);
            let r = (res[0] * res[0] + res[1] * res[1] + res[2] * res[2]).sqrt();
            assert!(
                r <= TOLERANCE * scale,
                "{name} at {alpha:?}: |R| = {r:e}, scale {scale:e}"
            );
        }
        assert_eq!(st.failures, 0, "{name}");
    }
}

#[test]
fn diverging_newton_is_not_mistaken_for_convergence() {
    // Here plain Newton once ran off to |ξ| ~ 1e169, where |v|² overflowed, every force read 0
    // and the residual test passed. The sharp problem now fails cleanly and the continuation
    // in ε finds the real, modest solution.
    let s = ModelParams {
        preset: Some("sidewinder".into()),
        ..Default::default()
    }
    .build()
    .unwrap();
    let mut st = SolverStats::default();
    let lc = local_connection(&s, [1.5744, 8.6592], &mut st).unwrap();
    assert!(lc.a.iter().flatten().all(|a| a.abs() < 1.0), "{:?}", lc.a);
    assert!(lc.residual.is_finite() && st.failures == 0, "{lc:?} {st:?}");
}

#[test]
fn sidewinding_contact_fraction_and_load() {
    // b = 0.5 as printed in the SI (the preset now derives b from the 34 % mean, tests/rust/science.rs).
    let s = ModelParams {
        preset: Some("sidewinder".into()),
        contact_b: Some(0.5),
        ..Default::default()
    }
    .build()
    .unwrap();
    let gait = Circle::new(8.2, 0.0).unwrap();
    let n = 32;
    let mean: f64 = (0..n)
        .map(|k| {
            s.contact_fraction(gait.shape(std::f64::consts::TAU * k as f64 / n as f64))
                .unwrap()
        })
        .sum::<f64>()
        / n as f64;
    // The paper quotes ≈ 34 % for a = 15, b = 0.5; the formula gives ≈ 49 % (see contact.rs).
    assert!((mean - 0.489).abs() < 0.03, "{mean}");
    let full = ModelParams {
        preset: Some("shovelnose-surface".into()),
        ..Default::default()
    }
    .build()
    .unwrap();
    assert_eq!(full.contact_fraction([3.0, 1.0]).unwrap(), 1.0);
}

#[test]
fn invalid_parameters_are_rejected_with_their_name() {
    let d = ModelParams::default;
    let cases = [
        (
            ModelParams {
                drag_ratio: Some(-1.0),
                ..d()
            },
            "drag_ratio",
        ),
        (
            ModelParams {
                substrate: Some(Substrate::Coulomb),
                mu: Some(-0.1),
                ..d()
            },
            "mu",
        ),
        (
            ModelParams {
                substrate: Some(Substrate::GranularSurface),
                mu_forward: Some(-0.1),
                ..d()
            },
            "mu_forward",
        ),
        (
            ModelParams {
                substrate: Some(Substrate::GranularSubsurface),
                depth: Some(0.0),
                ..d()
            },
            "depth",
        ),
        (
            ModelParams {
                substrate: Some(Substrate::Sidewinding),
                contact_b: Some(40.0),
                ..d()
            },
            "contact",
        ),
        (
            ModelParams {
                substrate: Some(Substrate::Sidewinding),
                base_substrate: Some(Substrate::Sidewinding),
                ..d()
            },
            "base_substrate",
        ),
        (
            ModelParams {
                substrate: Some(Substrate::Coulomb),
                regularization: Some(0.0),
                ..d()
            },
            "regularization",
        ),
        (
            ModelParams {
                substrate: Some(Substrate::GranularSubsurface),
                c_l: Some(-2.0),
                ..d()
            },
            "c_l",
        ),
        (
            ModelParams {
                preset: Some("eel".into()),
                ..d()
            },
            "preset",
        ),
    ];
    for (p, name) in cases {
        let err = p.build().unwrap_err();
        assert!(
            err.is_input_error() && err.to_string().contains(name),
            "{name}: {err}"
        );
    }
}

#[test]
fn granular_presets_move_forward_with_few_solver_failures() {
    for name in ["sandfish", "shovelnose-surface"] {
        let p = geophase::physics::preset(name).unwrap();
        let r = predict(&PredictParams {
            model: ModelParams {
                preset: Some(name.into()),
                ..Default::default()
            },
            amplitude: p.amplitude,
            options: AnalysisOptions {
                grid: 15,
                steps: 100,
                ..Default::default()
            },
            ..Default::default()
        })
        .unwrap();
        assert!(r.rft.dx > 0.05 && r.geometric.dx > 0.05, "{name}: {r:?}");
        assert!(
            r.solver.failures * 1000 <= r.solver.solves,
            "{name}: {:?}",
            r.solver
        );
    }
}

#[test]
fn a_sidewinding_balance_the_fixed_continuation_lost_converges_on_the_same_branch() {
    // At (w1, w2) = (9.6, −8.4), α̇ along 5/16 of a turn, the bare sidewinding model's balance
    // was reported failed (the ε-continuation in fixed gain steps lost the branch). An
    // independent route to the root: continuation in the regularisation parameter itself, from
    // ε = 0.06 (where Newton converges from the viscous start) down to the law's ε = 0.01 in
    // steps of 3 %, each started from the previous root. The solver must now converge alone and
    // land on that root (tolerance: both are converged to |R| ≤ 1e-10 ∫|f|, the roots agree to
    // the conditioning of the steep regularised law, measured ~1e-9).
    let alpha = [9.6, -8.4];
    let t = std::f64::consts::TAU * 5.0 / 16.0;
    let dir = [t.cos(), t.sin()];
    let model = |eps: f64| {
        let m = ModelParams {
            substrate: Some(Substrate::Sidewinding),
            regularization: Some(eps),
            ..Default::default()
        };
        m.build().unwrap()
    };
    let sharp = model(0.01);
    let post = sharp.posture(alpha).unwrap();
    let ctx = sharp.contact(alpha, &post).unwrap();
    let mut stats = SolverStats::default();
    let direct = solve(sharp.law(), &post, &ctx, dir, &[], &mut stats).unwrap();
    assert!(direct.converged, "{stats:?}");
    let (mut eps, mut start) = (0.06, Vec::new());
    while eps > 0.01 {
        let s = solve(
            model(eps).law(),
            &post,
            &ctx,
            dir,
            &start,
            &mut SolverStats::default(),
        )
        .unwrap();
        assert!(s.converged, "the ε path converges at ε = {eps}");
        start = vec![s.xi];
        eps = (eps * 0.97f64).max(0.01);
        if eps == 0.01 {
            let s = solve(
                sharp.law(),
                &post,
                &ctx,
                dir,
                &start,
                &mut SolverStats::default(),
            )
            .unwrap();
            let gap = (0..3)
                .map(|k| (s.xi[k] - direct.xi[k]).abs())
                .fold(0.0, f64::max);
            assert!(
                gap < 1e-6 * direct.xi[2].abs(),
                "{:?} vs {:?}",
                s.xi,
                direct.xi
            );
            break;
        }
    }
}

#[test]
fn coulomb_and_granular_surface_do_not_depend_on_their_force_scale() {
    // Coulomb friction is homogeneous of degree 1 in the weight W, so the balance R(ξ) = 0 and
    // ξ do not depend on it (Hu et al. 2009; coulomb.rs). Granular surface forces are
    // homogeneous in (depth², weight) jointly: depth × 10⁻ᵏ with weight × 10⁻²ᵏ leaves the
    // wall/belly ratio and ξ unchanged. Both over the catalogue's weight range down to 10⁻³⁰⁰.
    // Tolerance: the solves converge to a relative residual of 10⁻¹⁰ (TOLERANCE) from starts
    // that differ only in rounding, so A and the direct RFT displacement agree to ~10⁻⁹.
    let coulomb = |w: f64| ModelParams {
        substrate: Some(Substrate::Coulomb),
        weight: Some(w),
        ..Default::default()
    };
    let surface = |k: i32| ModelParams {
        substrate: Some(Substrate::GranularSurface),
        depth: Some(0.8 * 10f64.powi(-k)),
        weight: Some(0.016 * 10f64.powi(-2 * k)),
        ..Default::default()
    };
    let cases: Vec<(String, ModelParams)> = [0, 50, 100, 150, 200, 250, 300]
        .map(|e| (format!("coulomb weight 1e-{e}"), coulomb(10f64.powi(-e))))
        .into_iter()
        .chain([0, 40, 80, 120, 150].map(|k| (format!("granular-surface k = {k}"), surface(k))))
        .collect();
    let gait = Circle::new(6.0, 0.0).unwrap();
    // The first case of each law: (law, A at the probe shape, net displacement of the gait).
    type Reference = (&'static str, [[f64; 2]; 3], [f64; 3]);
    let mut reference: Option<Reference> = None;
    for (name, p) in &cases {
        let s = p.build().unwrap();
        let mut st = SolverStats::default();
        let a = local_connection(&s, [3.0, -2.0], &mut st).unwrap().a;
        let net = simulate(&s, &gait, 100, &mut st).unwrap().net;
        assert_eq!(st.failures, 0, "{name}: {st:?}");
        let law = if name.starts_with("coulomb") {
            "coulomb"
        } else {
            "surface"
        };
        match reference {
            Some((l, a0, n0)) if l == law => {
                let da = a
                    .iter()
                    .flatten()
                    .zip(a0.iter().flatten())
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, f64::max);
                let scale = a0.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
                assert!(da <= 1e-8 * scale, "{name}: A {a:?} against {a0:?}");
                let dn = norm([net[0] - n0[0], net[1] - n0[1], net[2] - n0[2]]);
                assert!(dn <= 1e-8 * norm(n0), "{name}: net {net:?} against {n0:?}");
            }
            _ => reference = Some((law, a, net)),
        }
    }
}

#[test]
fn a_law_without_force_is_refused_naming_its_scale() {
    // depth 1e-300 cm: (depth / 0.8)² underflows to 0, and with weight 0 nothing is left to
    // balance; the refusal names depth. Zero Coulomb weight names weight (not `mu`).
    let d = ModelParams::default;
    let cases = [
        (
            ModelParams {
                substrate: Some(Substrate::GranularSurface),
                depth: Some(1e-300),
                weight: Some(0.0),
                ..d()
            },
            "depth",
        ),
        (
            ModelParams {
                substrate: Some(Substrate::Coulomb),
                weight: Some(0.0),
                ..d()
            },
            "weight",
        ),
        (
            ModelParams {
                substrate: Some(Substrate::Coulomb),
                weight: Some(1e-320),
                ..d()
            },
            "weight",
        ),
        (
            ModelParams {
                substrate: Some(Substrate::GranularSubsurface),
                depth: Some(1e-320),
                ..d()
            },
            "depth",
        ),
    ];
    for (p, name) in cases {
        let err = p.build().unwrap_err();
        assert!(
            err.is_input_error() && err.to_string().contains(name),
            "{name}: {err}"
        );
    }
}
