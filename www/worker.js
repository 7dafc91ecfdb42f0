// The page's worker (module worker): loads the web build of the wasm and runs every heavy
// call off the main thread. The page starts several, all this one script: the pool's
// (pool.js: bands of the connection grid, direct RFT, the calibration's runs), one for the
// data and science panels and one for the view panels (main.js). Protocol, errors and cancellation: protocol.js.
import init, * as gp from './pkg/geophase.js';
import { pcaOf, observeOf } from './midlines.js';
import { serve } from './protocol.js';

/** Every method the page calls, by name (payload → value). */
const methods = {
  example_csv: (opts) => gp.example_csv(opts ?? {}),
  /** The PCA report of midline files: `{files: [{name, file | bytes | text}], opts}`. */
  pca: ({ files, opts }) => pcaOf(gp, files, opts),
  /** What the animal did in the files (the `observe` report): `{files, opts}` as for `pca`. */
  observe: ({ files, opts }) => observeOf(gp, files, opts),
  height: (p) => gp.height(p),
  decompose: (p) => gp.decompose(p),
  curve: (p) => gp.curve(p),
  /** The curve's uncertainty band (panels/band.js): `{points: [{x, band}]}`. */
  curve_band: ({ params, vary }) => gp.curve_band(params, vary),
  optimize: (p) => gp.optimize(p),
  animation: (p) => gp.animation(p),
  /** One band of the connection grid (pool.js): `{start, end, values, solver}`. */
  connection_rows: ({ params, start, end }) => gp.connection_rows(params, start, end),
  /** One band of the directional connection (analysis.js): `{start, end, values, filled, solver}`. */
  directional_band: ({ params, start, end }) => gp.directional_band(params, start, end),
  /** Cold solves at grid nodes for the ambiguity search (assemble.js): `{probes, solver}`. */
  cold_probes: ({ params, nodes }) => gp.cold_probes(params, nodes),
  /** Direct RFT over one cycle, in the posture frame: `{net, solver}`. */
  rft_net: (p) => gp.rft_net(p),
  /** One run of the calibration search (panels/fit.js): Δx_RFT (BL per cycle) at `value`. */
  calibration_point: ({ params, value }) => gp.calibration_point(params, value),
  /** Direct RFT and the geometric prediction at the fitted value: `{rft, geometric}`. */
  calibration_prediction: ({ params, value }) => gp.calibration_prediction(params, value),
};

serve(self, methods, (module) => init(module ? { module_or_path: module } : undefined));
