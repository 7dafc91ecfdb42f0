//! Fuzz target: gaits from untrusted text, as the CLI's `--gait` forms (`circle:r`,
//! `offset:r,xc`, `ellipse:a,b,phi`) and as the bindings' `{kind, ...}` JSON, built and
//! integrated over a fixed height function (a constant-curl field on a ±4 grid). Any panic is
//! a bug; refusals (bad numbers, gaits leaving the grid, degenerate polygons) are expected.
#![no_main]
use geophase::analysis::GaitSpec;
use geophase::geometry::HeightFunction;
use geophase::physics::ConnectionField;
use geophase::shape::{Grid, ScalarField};
use std::sync::OnceLock;

fn height() -> &'static HeightFunction {
    static H: OnceLock<HeightFunction> = OnceLock::new();
    H.get_or_init(|| {
        let grid = Grid::symmetric(4.0, 11).expect("a fixed grid");
        let f = |r: usize, c: usize| {
            ScalarField::from_fn(grid, move |a, b| {
                [[-b / 2.0, a / 2.0], [0.0, a], [b, 0.0]][r][c]
            })
        };
        let field = ConnectionField {
            entries: [[f(0, 0), f(0, 1)], [f(1, 0), f(1, 1)], [f(2, 0), f(2, 1)]],
            residual: f(0, 0),
        };
        HeightFunction::curl(&field)
    })
}

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let specs = [
        GaitSpec::parse(text).ok(),
        serde_json::from_str::<GaitSpec>(text).ok(),
    ];
    for spec in specs.into_iter().flatten() {
        if let Ok(gait) = spec.build() {
            let _ = height().integrate(gait.as_ref());
            let _ = height().masked_fraction(gait.as_ref());
        }
    }
});
