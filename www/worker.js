// Compute worker (module worker): loads the web build of the wasm and runs every heavy
// call, so the page stays responsive; pool.js runs several. Protocol (see rpc.js):
//   in : {id, type, payload}            type = a method below (calls are short; pool.js
//                                       cancels by not sending more)
//   out: {id, type: 'result', value}
//        {id, type: 'error', message, internal}
import init, * as gp from './pkg/geophase.js';
import { pcaOf } from './midlines.js';

/** The wasm instance: from the page's compiled module (rpc.js sends it first), else loaded here. */
let ready = null;

const methods = {
  version: () => gp.version(),
  example_csv: (opts) => gp.example_csv(opts ?? {}),
  pca: ({ files, opts }) => pcaOf(gp, files, opts),
  connection: (p) => gp.connection(p),
  height: (p) => gp.height(p),
  predict: (p) => gp.predict(p),
  decompose: (p) => gp.decompose(p),
  curve: (p) => gp.curve(p),
  /** The curve's uncertainty band (panels/band.js): `{points: [{x, band}]}`. */
  curve_band: ({ params, vary }) => gp.curve_band(params, vary),
  /** The performance curve at `amplitudes` (ascending, evenly spaced) for the gait offset
   *  `offset`: the `sweep` binding (one connection grid for every amplitude, the same numbers
   *  as the CLI's `sweep`), `{method, points: [predict result], solver, optimum}`. It posts an
   *  indeterminate progress (total 0) at the start and n of n at the end. */
  async sweep({ kind = 'amplitude', ...params }, id, progress) {
    const n = params.amplitudes.length;
    progress(0, 0);
    await yieldToEvents();
    if (cancelled.has(id)) throw Object.assign(new Error('cancelled'), { cancelled: true });
    const s = gp.sweep({ ...params, sidewinding: kind === 'sidewinding' });
    progress(n, n);
    return { method: 'sweep', points: s.points, solver: s.solver, optimum: s.optimum ?? null };
  },
  /** One band of the connection grid (pool.js): `{start, end, values, solver}`. */
  connection_rows: ({ params, start, end }) => gp.connection_rows(params, start, end),
  /** Cold solves at grid nodes for the ambiguity search (assemble.js): `{probes, solver}`. */
  cold_probes: ({ params, nodes }) => gp.cold_probes(params, nodes),
  /** Direct RFT over one cycle, in the posture frame: `{net, solver}`. */
  rft_net: (p) => gp.rft_net(p),
};

/** Typed arrays travel by transfer (no copy). */
function transferables(value, list = []) {
  if (ArrayBuffer.isView(value)) list.push(value.buffer);
  else if (Array.isArray(value)) value.forEach((v) => transferables(v, list));
  else if (value && typeof value === 'object') Object.values(value).forEach((v) => transferables(v, list));
  return [...new Set(list)];
}

self.onmessage = async (event) => {
  if (event.data?.wasmModule) {
    ready = init({ module_or_path: event.data.wasmModule });
    return;
  }
  const { id, type, payload } = event.data;
  try {
    await (ready ??= init());
    const method = Object.hasOwn(methods, type) ? methods[type] : null;
    if (!method) throw new Error(`internal error: unknown worker method ${type}`);
    const value = await method(payload);
    self.postMessage({ id, type: 'result', value }, transferables(value));
  } catch (err) {
    const message = String(err?.message ?? err).replace(/\s*\n\s*/g, ' ');
    // A wasm trap (Rust panic) leaves the instance unusable: the page restarts the worker.
    const internal = err instanceof WebAssembly.RuntimeError || /^internal error/.test(message);
    self.postMessage({
      id, type: 'error', message, internal,
      fatal: err instanceof WebAssembly.RuntimeError,
    });
  }
};
