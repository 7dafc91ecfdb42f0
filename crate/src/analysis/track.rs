//! Track angle φ of a sidewinding gait (Table S2 of Rieser, Chong et al. 2024: 38.1° on sand,
//! 29.7° and 28.6° on the smooth and roughened oak boards).
//!
//! The paper measures φ as the angle between the straight tracks left by the static contact
//! patches and the line of centre-of-mass motion (SI "Sidewinding track angles"); that
//! measurement, from direct RFT, is [`crate::analysis::patches`]. What this module gives besides
//! it is the heading of a net displacement (dx, dy) against the x axis of the model's body frame
//! (the mean orientation in the `mean` frame), folded to [0°, 90°] because a track is a line,
//! not a direction: φ = atan(|dy| / |dx|). The two agree only if the tracks run along the mean
//! body axis.
//!
//! Without slip each cycle lays one wave of track, so Δ = λ_s cos φ (Fig. 8D); with λ_s = 1/n
//! BL, [`no_slip_displacement`] gives that reference in BL per cycle.

use crate::analysis::predict::Displacement;
use crate::error::{require_positive, Result};
use serde::Serialize;

/// φ in degrees, in [0, 90], of a net displacement (0 for no motion).
pub fn track_angle(d: &Displacement) -> f64 {
    if d.bl == 0.0 {
        return 0.0;
    }
    d.dy.abs().atan2(d.dx.abs()).to_degrees()
}

/// λ_s cos φ in BL per cycle for a body with `waves` waves (λ_s = 1/n BL).
pub fn no_slip_displacement(waves: f64, phi_deg: f64) -> Result<f64> {
    Ok(phi_deg.to_radians().cos() / require_positive("waves", waves)?)
}

/// Track angles of one gait: the headings of its geometric, directional and direct-RFT
/// displacements against the body axis, and the angle measured from direct RFT's static
/// contact patches as the paper measures it (`crate::analysis::patches`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrackAngles {
    /// Heading of the height-function prediction (degrees).
    pub geometric: f64,
    /// Heading of the directional connection's prediction (degrees).
    pub directional: f64,
    /// Heading of direct RFT (degrees).
    pub rft: f64,
    /// Measured from direct RFT's static contact patches (degrees; NaN without static patches).
    pub measured: f64,
}

impl TrackAngles {
    /// φ of the three estimates and the measured one.
    pub fn of(
        geometric: &Displacement,
        directional: &Displacement,
        rft: &Displacement,
        measured: f64,
    ) -> Self {
        TrackAngles {
            geometric: track_angle(geometric),
            directional: track_angle(directional),
            rft: track_angle(rft),
            measured,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angle_is_folded_to_a_line() {
        let d = |dx: f64, dy: f64| Displacement::from([dx, dy, 0.0]);
        assert!((track_angle(&d(1.0, 1.0)) - 45.0).abs() < 1e-12);
        assert!((track_angle(&d(-1.0, -1.0)) - 45.0).abs() < 1e-12);
        assert_eq!(track_angle(&d(0.0, 0.0)), 0.0);
        assert!((track_angle(&d(0.0, -2.0)) - 90.0).abs() < 1e-12);
        // Table S2, sand: n = 1.5, φ = 38.1° → λ_s cos φ = 0.525 BL per cycle.
        assert!((no_slip_displacement(1.5, 38.1).unwrap() - 0.5249).abs() < 1e-3);
    }
}
