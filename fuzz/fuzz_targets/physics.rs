//! Fuzz target: the physics entry points on arbitrary parameters. Any substrate with any
//! (possibly absent, huge, negative or NaN) law and body parameters is built; what builds is
//! asked for ξ(α, α̇) and its contact fraction at an arbitrary shape (one solve per input: A(α)
//! is eight of the same solves, too slow for 10⁶ runs). Any panic is a bug; errors and failed
//! solves (counted in the stats) are the expected answer to nonsense.
#![no_main]
use geophase::physics::{ModelParams, SolverStats, Substrate};
use libfuzzer_sys::arbitrary::{Result, Unstructured};

const SUBSTRATES: [Substrate; 5] = [
    Substrate::Viscous,
    Substrate::GranularSubsurface,
    Substrate::GranularSurface,
    Substrate::Coulomb,
    Substrate::Sidewinding,
];

fn value(u: &mut Unstructured) -> Result<Option<f64>> {
    Ok(if u.arbitrary()? {
        Some(u.arbitrary()?)
    } else {
        None
    })
}

fn model(u: &mut Unstructured) -> Result<ModelParams> {
    Ok(ModelParams {
        substrate: Some(SUBSTRATES[u.choose_index(SUBSTRATES.len())?]),
        base_substrate: if u.arbitrary()? {
            Some(SUBSTRATES[u.choose_index(SUBSTRATES.len())?])
        } else {
            None
        },
        drag_ratio: value(u)?,
        depth: value(u)?,
        c_s: value(u)?,
        c_f: value(u)?,
        c_l: value(u)?,
        gamma: value(u)?,
        mu: value(u)?,
        mu_forward: value(u)?,
        mu_backward: value(u)?,
        mu_transverse: value(u)?,
        mu_skin: value(u)?,
        weight: value(u)?,
        regularization: value(u)?,
        contact_a: value(u)?,
        contact_b: value(u)?,
        waves: value(u)?,
        ..Default::default()
    })
}

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok(params) = model(&mut u) else { return };
    let Ok(swimmer) = params.build() else { return };
    let Ok(shape) = u.arbitrary::<[f64; 4]>() else {
        return;
    };
    let mut stats = SolverStats::default();
    let _ = swimmer.body_velocity([shape[0], shape[1]], [shape[2], shape[3]], &mut stats);
    let _ = swimmer.contact_fraction([shape[0], shape[1]]);
});
