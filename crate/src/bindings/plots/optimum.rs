//! The gait optimiser's result over the height function of its objective component: the
//! optimal Fourier gait (its closed path in (w1, w2)), the best centred circle and the
//! animal's circle, each labelled with its geometric value ∬ dA_c (BL or rad per cycle), so
//! that the plot says how far from the optimum the animal is.

use super::field::Field;
use super::height::{quiver_of, unit, GaitSpec};
use super::{
    abs_max, bad_input, chart, colorbar, diverging, drawn, gait_circle, get_array, legend, read,
    render, with_bar, Axes, Plot, Scale, PALETTE,
};
use crate::error::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;
use wasm_bindgen::prelude::*;

#[derive(Deserialize)]
pub(crate) struct CircleScore {
    pub amplitude: f64,
    pub value: f64,
}

#[derive(Deserialize)]
pub(crate) struct Scored {
    pub value: f64,
}

#[derive(Deserialize)]
pub(crate) struct Optimization {
    pub objective: String,
    pub optimum: Scored,
    pub path: Vec<[f64; 2]>,
    pub best_circle: CircleScore,
    pub animal_value: f64,
    pub animal_fraction: f64,
}

pub(crate) struct OptimumPlot {
    pub field: Field,
    pub result: Optimization,
    pub gait: GaitSpec,
    pub quiver: Option<(Vec<f64>, Vec<f64>)>,
}

impl Plot for OptimumPlot {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, s: Scale) -> Result<()> {
        let r = &self.result;
        let vmax = abs_max(&self.field.values);
        let (main, bar) = with_bar(root, s);
        let ext = self.field.extent();
        let title = format!(
            "Optimal gait for Δ{}",
            if r.objective == "theta" {
                "θ"
            } else {
                &r.objective
            }
        );
        let axes = Axes {
            title: &title,
            x_desc: "w1",
            y_desc: "w2",
            y_area: 44.0,
        };
        let mut c = chart(&main, s, &axes, ext.clone(), ext, false)?;
        self.field.draw(&mut c, s, vmax)?;
        if let Some((u, v)) = &self.quiver {
            self.field.draw_quiver(&mut c, s, u, v)?;
        }
        let mut path: Vec<(f64, f64)> = r.path.iter().map(|p| (p[0], p[1])).collect();
        if let Some(&first) = path.first() {
            path.push(first);
        }
        let series: [(Vec<(f64, f64)>, RGBColor, String); 3] = [
            (path, BLACK, format!("optimum: {:.4}", r.optimum.value)),
            (
                gait_circle(r.best_circle.amplitude, 0.0),
                PALETTE[2],
                format!(
                    "best circle κmλs {:.2}: {:.4}",
                    r.best_circle.amplitude, r.best_circle.value
                ),
            ),
            (
                gait_circle(self.gait.amplitude, self.gait.offset),
                PALETTE[3],
                format!(
                    "animal's gait: {:.4} ({:.0}% of optimum)",
                    r.animal_value,
                    100.0 * r.animal_fraction
                ),
            ),
        ];
        for (pts, color, label) in series {
            c.draw_series(LineSeries::new(pts, color.stroke_width(s.px(2.5))))
                .map_err(drawn)?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(3))
                });
        }
        legend(&mut c, s, SeriesLabelPosition::LowerLeft)?;
        colorbar(&bar, s, -vmax, vmax, unit(&r.objective), &|v| {
            diverging(v, vmax)
        })
    }
}

/// `plot_optimum(target, height, optimization, gait, options)`: an `optimize` result over the
/// height component it maximised (`height.{w1, x|y|theta}`), with the animal's `gait =
/// {amplitude, offset}`; `options = {quiver: true}` adds that connection row as arrows.
#[wasm_bindgen]
pub fn plot_optimum(
    target: JsValue,
    height: JsValue,
    optimization: JsValue,
    gait: JsValue,
    options: JsValue,
) -> std::result::Result<JsValue, JsError> {
    let result: Optimization = read(optimization, "optimize result")?;
    if !["x", "y", "theta"].contains(&result.objective.as_str()) {
        return Err(JsError::new(
            &bad_input(format!(
                "objective must be x, y or theta, got `{}`",
                result.objective
            ))
            .to_string(),
        ));
    }
    let field = Field::new(
        get_array(&height, "w1")?,
        get_array(&height, &result.objective)?,
    )
    .map_err(|e| JsError::new(&e.to_string()))?;
    let gait: GaitSpec = read(gait, "gait")?;
    let quiver = quiver_of(&height, &result.objective, options)?;
    render(
        target,
        &OptimumPlot {
            field,
            result,
            gait,
            quiver,
        },
    )
}
