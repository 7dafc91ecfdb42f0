// Worker of the view panels (issue 13): the shape-space PCA (with density, projections and
// covariance), the turning and sidewinding curves, the gait optimiser, the body animation and
// the per-preset examples, off the main thread. Same protocol as worker.js (see rpc.js):
//   in : {id, type, payload}   out: {id, type: 'result', value} | {id, type: 'error', message, internal}
import init, * as gp from './pkg/geophase.js';
import { pcaOf } from './midlines.js';

/** The wasm instance: from the page's compiled module (rpc.js sends it first), else loaded here. */
let ready = null;

const methods = {
  pca: ({ files, opts }) => pcaOf(gp, files, opts),
  curve: (p) => gp.curve(p),
  optimize: (p) => gp.optimize(p),
  animation: (p) => gp.animation(p),
  preset_example: ({ name }) => gp.preset_example(name),
};

self.onmessage = async ({ data }) => {
  if (data?.wasmModule) {
    ready = init({ module_or_path: data.wasmModule });
    return;
  }
  const { id, type, payload } = data;
  try {
    await (ready ??= init());
    const method = methods[type];
    if (!method) throw new Error(`internal error: unknown method ${type}`);
    postMessage({ id, type: 'result', value: await method(payload) });
  } catch (e) {
    const message = String(e?.message ?? e);
    postMessage({ id, type: 'error', message, internal: message.startsWith('internal error') });
  }
};
