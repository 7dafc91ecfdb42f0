// The node build of the wasm (pkg-node), loaded once. The CLI's substrate flags and help
// are built from its catalogue, so a missing build is reported when the CLI starts.
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);

let bindings = null;
let loadError = null;
try {
  bindings = require('../pkg-node/geophase.js');
} catch (e) {
  loadError = e;
}

/** The bindings, or an internal error saying how to build them. */
export function load() {
  if (bindings) return bindings;
  throw new Error(`internal error: cannot load the wasm build pkg-node (run \`make build\`): ${loadError?.message}`);
}

/** The catalogue of substrates (crate/src/physics/substrate.rs), or null without a build. */
export const CATALOGUE = bindings ? bindings.substrates() : null;

/** The shared analysis options' defaults and the work limit (crate/src/analysis/options.rs,
 *  budget.rs), or null without a build. */
export const OPTIONS = bindings ? bindings.analysis_options() : null;

/** The names the `pca` options format, head and lambda_s_mode accept
 *  (crate/src/kinematics: midline Format, prep Head, curvature LambdaSMode), or null without a build. */
export const PCA_CHOICES = bindings ? bindings.pca_choices() : null;
