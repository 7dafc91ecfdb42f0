//! The planar rigid-motion group SE(2) and its Lie algebra se(2).
//!
//! Poses g = (x, y, θ) (BL, BL, rad) act as g·p = R(θ) p + (x, y); twists ξ = (v_x, v_y, ω) are
//! body velocities, ġ = g ξ (right action, main text Eq. "ġ = R(θ) ξ" of Rieser, Chong et al.
//! 2024). The exponential is the exact closed form of the SI (Bass et al. 2022); the bracket is
//! the matrix commutator of the 3 × 3 homogeneous representation, used by the total constraint
//! curvature DA = dA + [A₁, A₂] (Hatton & Choset 2015) and by the RKMK4 integrator.

/// se(2) Lie bracket [a, b] for twists (v_x, v_y, ω).
pub fn bracket(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], 0.0]
}

/// SE(2) exponential of a twist, as a pose (x, y, θ).
pub fn exp(v: [f64; 3]) -> [f64; 3] {
    let w = v[2];
    // Below 1e-8 the closed form loses digits to cancellation; the series is exact there.
    let (s, c) = if w.abs() < 1e-8 {
        (1.0 - w * w / 6.0, w / 2.0 - w * w * w / 24.0)
    } else {
        (w.sin() / w, (1.0 - w.cos()) / w)
    };
    [s * v[0] - c * v[1], c * v[0] + s * v[1], w]
}

/// Group product g·h of poses.
pub fn compose(g: [f64; 3], h: [f64; 3]) -> [f64; 3] {
    let (s, c) = g[2].sin_cos();
    [
        g[0] + c * h[0] - s * h[1],
        g[1] + s * h[0] + c * h[1],
        g[2] + h[2],
    ]
}

/// Inverse of a pose: compose(g, inverse(g)) = identity.
pub fn inverse(g: [f64; 3]) -> [f64; 3] {
    let (s, c) = g[2].sin_cos();
    [-(c * g[0] + s * g[1]), s * g[0] - c * g[1], -g[2]]
}

/// β⁻¹ · Δ · β: a net pose of the base frame re-expressed for a frame offset by β.
pub fn conjugate(beta: [f64; 3], net: [f64; 3]) -> [f64; 3] {
    compose(inverse(beta), compose(net, beta))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::FRAC_PI_2;

    const G: [f64; 3] = [0.3, -0.2, 0.7];
    const H: [f64; 3] = [-1.1, 0.4, -2.3];
    const K: [f64; 3] = [0.05, 2.0, 1.3];

    fn close(a: [f64; 3], b: [f64; 3]) {
        for i in 0..3 {
            assert_relative_eq!(a[i], b[i], epsilon = 1e-14);
        }
    }

    #[test]
    fn group_laws() {
        close(compose(compose(G, H), K), compose(G, compose(H, K)));
        close(compose(G, [0.0; 3]), G);
        close(compose([0.0; 3], G), G);
        close(compose(G, inverse(G)), [0.0; 3]);
        close(compose(inverse(G), G), [0.0; 3]);
        close(inverse(compose(G, H)), compose(inverse(H), inverse(G)));
    }

    #[test]
    fn conjugation_by_identity_and_rotation() {
        assert_eq!(conjugate([0.0; 3], G), G);
        // A pure translation conjugated by a quarter turn is rotated by −π/2.
        close(
            conjugate([0.0, 0.0, FRAC_PI_2], [1.0, 0.0, 0.0]),
            [0.0, -1.0, 0.0],
        );
    }

    #[test]
    fn exponential_of_pure_motions_and_one_parameter_subgroups() {
        assert_eq!(exp([1.0, 2.0, 0.0]), [1.0, 2.0, 0.0]);
        // Driving forward at unit speed while turning 90°: a quarter circle of radius 1.
        close(exp([FRAC_PI_2, 0.0, FRAC_PI_2]), [1.0, 1.0, FRAC_PI_2]);
        // exp((s + t) v) = exp(s v) exp(t v), across the series/closed-form switch too.
        for v in [[0.7, -0.3, 1.9], [0.7, -0.3, 1e-9]] {
            let scaled = |a: f64| [a * v[0], a * v[1], a * v[2]];
            close(
                exp(scaled(0.75)),
                compose(exp(scaled(0.5)), exp(scaled(0.25))),
            );
        }
    }

    #[test]
    fn bracket_is_antisymmetric_and_satisfies_jacobi() {
        close(bracket(G, H), bracket(H, G).map(|x| -x));
        let j = [
            bracket(G, bracket(H, K)),
            bracket(H, bracket(K, G)),
            bracket(K, bracket(G, H)),
        ];
        close([0, 1, 2].map(|i| j[0][i] + j[1][i] + j[2][i]), [0.0; 3]);
    }
}
