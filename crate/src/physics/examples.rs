//! Built-in example data sets, one per preset (the paper's systems, Tables S1/S2 of Rieser,
//! Chong et al. 2024): synthetic serpenoid midlines ([`crate::kinematics::synthetic`]) with the preset's
//! number of waves n and gait amplitude κ_mλ_s, and a tracking noise and number of cycles per
//! trial chosen per animal (below). Positions in body lengths; long CSV `trial,frame,point,x,y`.

use crate::error::Result;
use crate::kinematics::synthetic::{example_csv, ExampleOptions};
use crate::physics::presets::preset;

/// Per animal: (preset, trials, cycles per trial, position noise in L, midline points).
/// Not measured values: the noise is the largest that keeps the two serpenoid modes above
/// 90 % of the variance at that point count (curvature noise grows as σ/ds², see
/// [`ExampleOptions`]), and the cycles are what a typical recording of the animal shows
/// (long swims for the worm, short bursts for the sand swimmers).
const ANIMALS: [(&str, usize, f64, f64, usize); 7] = [
    ("c-elegans", 3, 4.0, 1e-4, 60),
    ("sandfish", 3, 2.0, 5e-5, 60),
    ("shovelnose-subsurface", 3, 2.0, 2e-5, 120),
    ("shovelnose-surface", 3, 3.0, 5e-5, 80),
    ("sidewinder", 3, 3.0, 5e-5, 80),
    // The same animal on the oak boards: recorded like the sand trials.
    ("sidewinder-smooth-board", 3, 3.0, 5e-5, 80),
    ("sidewinder-rough-board", 3, 3.0, 5e-5, 80),
];

/// The example options of preset `name`.
pub fn preset_example(name: &str) -> Result<ExampleOptions> {
    let p = preset(name)?;
    let (_, trials, cycles, noise, points) = ANIMALS
        .iter()
        .copied()
        .find(|a| a.0 == name)
        .ok_or_else(|| {
            crate::Error::param(
                "example",
                format!("no built-in example for preset `{name}`"),
            )
        })?;
    Ok(ExampleOptions {
        trials,
        cycles,
        noise,
        points,
        frames: (40.0 * cycles) as usize,
        waves: p.waves,
        amplitude: p.amplitude,
        ..ExampleOptions::default()
    })
}

/// The example of preset `name` as a long CSV.
pub fn preset_example_csv(name: &str) -> Result<String> {
    example_csv(&preset_example(name)?)
}

/// Names of the presets that have an example (all of them).
pub fn example_names() -> Vec<&'static str> {
    ANIMALS.iter().map(|a| a.0).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::options::PcaOptions;
    use crate::kinematics::report::analyze;

    #[test]
    fn every_preset_has_an_example_whose_pca_finds_its_waves() {
        let names: Vec<&str> = crate::physics::presets::presets()
            .iter()
            .map(|p| p.name)
            .collect();
        assert_eq!(names, example_names());
        for name in names {
            let csv = preset_example_csv(name).unwrap();
            let r = analyze(&[(format!("{name}.csv"), csv)], &PcaOptions::default()).unwrap();
            let two = r.variance_fraction[0] + r.variance_fraction[1];
            // The noise levels above were chosen to keep the serpenoid pair above 90 %.
            assert!(two > 0.9, "{name}: {two}");
            // The sine fit of mode 1 recovers n: a 2 % tolerance, the fit's resolution at 100 points.
            let n = preset(name).unwrap().waves;
            assert!(
                (r.fit[0].waves - n).abs() < 0.02 * n.max(1.0),
                "{name}: {} vs {n}",
                r.fit[0].waves
            );
        }
    }
}
