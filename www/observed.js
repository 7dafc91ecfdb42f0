// The observed gait: the loaded data's cycle-averaged trajectory in (w1, w2), computed by the
// core (`observed_path`, crate/src/kinematics/observed_path.rs) from the pca report with
// `include_projections` and `include_cycles`: every cycle resampled at 64 phases from its
// highest w2 and averaged phase by phase (mean and sd per phase).
// The result is a closed polyline (the bindings' `polyline` gait), or null without a cycle.
import * as gp from './pkg/geophase.js';

/** One result per report: the page asks again for the same report when the gait mode changes. */
// module-state: a pure memo of observed_path over pca reports, which are never mutated once made.
const paths = new WeakMap();

/** `{points, sd, cycles}` of `pca`, or null without a complete cycle. */
export function observedPath(pca) {
  if (!pca?.projections || !pca?.cycles) return null;
  if (!paths.has(pca)) paths.set(pca, gp.observed_path(pca));
  return paths.get(pca);
}
