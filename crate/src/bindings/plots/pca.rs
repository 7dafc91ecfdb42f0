//! `plot_modes`, `plot_variance`, `plot_covariance` and `plot_density`: the figures of a
//! `pca` report ([`crate::figure::modes`], [`crate::figure::variance`],
//! [`crate::figure::covariance`], [`crate::figure::density`]).

use super::{read, render};
use crate::figure::covariance::Covariance;
use crate::figure::density::ShapeSpace;
use crate::figure::modes::Modes;
use crate::figure::variance::Variance;
use wasm_bindgen::prelude::*;

/// `plot_modes(target, pca)`: the curvature modes of a `pca` report.
#[wasm_bindgen]
pub fn plot_modes(target: JsValue, pca: JsValue) -> Result<JsValue, JsError> {
    render(target, &read::<Modes>(pca, "pca report")?)
}

/// `plot_variance(target, pca)`: the variance fractions of a `pca` report as bars.
#[wasm_bindgen]
pub fn plot_variance(target: JsValue, pca: JsValue) -> Result<JsValue, JsError> {
    render(target, &read::<Variance>(pca, "pca report")?)
}

/// `plot_covariance(target, pca)`: the `covariance` of a `pca` report (`include_covariance`).
#[wasm_bindgen]
pub fn plot_covariance(target: JsValue, pca: JsValue) -> Result<JsValue, JsError> {
    render(
        target,
        &read::<Covariance>(pca, "pca report (with include_covariance)")?,
    )
}

/// `plot_density(target, pca)`: `density`, `projections` and `template` of a `pca` report.
#[wasm_bindgen]
pub fn plot_density(target: JsValue, pca: JsValue) -> Result<JsValue, JsError> {
    render(
        target,
        &read::<ShapeSpace>(pca, "pca report (with include_density)")?,
    )
}
