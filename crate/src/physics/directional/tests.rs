//! Tests of the sampled field: solved directions reproduced for every origin and
//! representation, degree-one homogeneity in the speed.

use super::*;
use crate::physics::params::ModelParams;
use crate::physics::substrate::Substrate;

#[test]
fn sampled_directions_are_reproduced_and_speed_scales_linearly() {
    // At a node and a solved direction the field returns the solve itself, whatever the
    // origin of the directions and the representation between them, and by degree-one
    // homogeneity twice the shape velocity gives twice ξ.
    let s = ModelParams {
        substrate: Some(Substrate::GranularSubsurface),
        ..Default::default()
    }
    .build()
    .unwrap();
    let grid = Grid::symmetric(4.0, 5).unwrap();
    // φ₀ = atan2(−4, 2) + π/2 ≈ 0.46 rad: the wave-phase directions are not the axis ones.
    let alpha = [2.0, -4.0];
    let mut st = SolverStats::default();
    for origin in [Origin::Axis, Origin::WavePhase] {
        let f =
            DirectionalField::sample_from(&s, grid, 8, Representation::LocalCubic, origin).unwrap();
        assert!(f.failed.is_empty());
        for rep in [
            Representation::PiecewiseLinear,
            Representation::LocalCubic,
            Representation::Weno,
        ] {
            let f = f.clone().with_representation(rep);
            for k in [0usize, 3, 6] {
                let e = direction(k, 8, origin.angle(alpha));
                let direct = s.body_velocity(alpha, e, &mut st).unwrap();
                let field = f.at(alpha, [2.0 * e[0], 2.0 * e[1]]);
                let scale = direct.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                // Both converged to a force residual of 1e-10 of the force scale.
                assert!(
                    (0..3).all(|r| (field[r] - 2.0 * direct[r]).abs() < 1e-8 * scale),
                    "{origin:?} {rep:?} {k}: {field:?} {direct:?}"
                );
            }
            assert_eq!(f.at(alpha, [0.0, 0.0]), [0.0; 3]);
        }
    }
    assert!(
        DirectionalField::sample(&s, grid, 9, Representation::LocalCubic).is_err(),
        "odd K"
    );
}

#[test]
fn bands_in_any_order_join_into_the_serial_field_bit_for_bit() {
    // Every row is swept from its own centre, so a band's solves do not depend on the other
    // bands: joined in any order they are the one-band field, and a missing or doubled row is
    // refused.
    for substrate in [Substrate::GranularSubsurface, Substrate::Viscous] {
        let s = ModelParams {
            substrate: Some(substrate),
            ..Default::default()
        }
        .build()
        .unwrap();
        let grid = Grid::symmetric(4.0, 7).unwrap();
        let (k, rep, origin) = (8, Representation::LocalCubic, Origin::of(&s));
        let serial = DirectionalField::sample_from(&s, grid, k, rep, origin).unwrap();
        let rows = DirectionalField::sampled_rows(&s, 7, k).unwrap();
        assert_eq!(
            rows,
            3..7,
            "{substrate:?}: mirror-symmetric, from the centre up"
        );
        let mut stats = SolverStats::default();
        let mut band = |r: std::ops::Range<usize>| {
            DirectionalField::sample_rows(&s, &grid, k, origin, r, &mut stats).unwrap()
        };
        let bands = [band(5..7), band(3..4), band(4..5)];
        let joined = DirectionalField::from_rows(&s, grid, k, rep, origin, &bands, stats).unwrap();
        assert_eq!(joined.stats.solves, serial.stats.solves);
        for (a, b) in joined.xi.iter().zip(&serial.xi) {
            for r in 0..3 {
                let (a, b) = (a[r].values(), b[r].values());
                assert!(
                    a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()),
                    "{substrate:?}"
                );
            }
        }
        assert_eq!(joined.error.values(), serial.error.values());
        let short = DirectionalField::from_rows(&s, grid, k, rep, origin, &bands[..2], stats);
        assert!(short.is_err(), "row 4 missing");
        let twice = [
            bands[0].clone(),
            bands[0].clone(),
            bands[1].clone(),
            bands[2].clone(),
        ];
        assert!(DirectionalField::from_rows(&s, grid, k, rep, origin, &twice, stats).is_err());
        let mut st = SolverStats::default();
        assert!(DirectionalField::sample_rows(&s, &grid, k, origin, 1..4, &mut st).is_err());
    }
}
