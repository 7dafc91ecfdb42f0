// A pool of compute workers (worker.js, each with its own wasm instance): samples one model's
// connection grid (and its directional connection) in bands of rows, and runs direct-RFT integrations (the gait's, and the
// runs of the calibration search: panels/fit.js), spread over the pool.
// No SharedArrayBuffer: bands travel back as transferred Float64Arrays, so any static host
// works (no COOP/COEP headers).
//
// Bands: rows [start, end) of the grid's sampled rows (w1 index; bindings `sampled_rows`),
// about eight per worker, so that the last band to finish idles the other workers for an
// eighth of their share at most, the progress bar moves in steps of a few rows and a cancel
// waits for at most one band. The bands come back in any order; bindings `Assembly`
// (assemble.js) joins them bit for bit as the serial field (ConnectionField::from_rows).
import { Compute } from './rpc.js';
import { chunks, rowBands } from './assemble.js';
import { throwIfAborted, untilAborted } from './protocol.js';

/** Workers to start: one per core, at most `cap` (four already saturate a laptop). */
export function poolSize(cap = 4) {
  const requested = Number(new URLSearchParams(location.search).get('workers'));
  if (Number.isInteger(requested) && requested >= 1) return requested;
  return Math.max(1, Math.min(cap, navigator.hardwareConcurrency || 2));
}

const BANDS_PER_WORKER = 8;

export class Pool {
  /** `size` workers, each started from the page's compiled `wasmModule`. */
  constructor(wasmModule, size = poolSize()) {
    this.workers = Array.from({ length: size }, () => ({ compute: new Compute(wasmModule, 'pool'), load: 0 }));
  }

  get size() {
    return this.workers.length;
  }

  /** Run one call on the least loaded worker; rejects with `.cancelled` once `signal` aborts. */
  async run(method, payload, signal) {
    throwIfAborted(signal);
    const w = this.workers.reduce((a, b) => (b.load < a.load ? b : a));
    w.load++;
    // The worker stays loaded until the call has ended there, even once `signal` has
    // stopped the waiting for it.
    const call = w.compute.call(method, payload);
    const release = () => w.load--;
    call.then(release, release);
    return untilAborted(call, signal);
  }

  /** The cold solves at `nodes` (a Uint32Array) for the ambiguity search, spread over the
   *  pool: resolves to the `cold_probes` results. */
  coldProbes(params, nodes, signal) {
    return Promise.all(chunks(nodes, 2 * this.size).map((part) => this.run('cold_probes', { params, nodes: part }, signal)));
  }

  /** `job(item)` for every item of `items`, at most one call per worker at a time (so that a
   *  cancel waits for the calls already running, one per worker, and the pool is free again
   *  after them): resolves to the results in the order of `items`; `onDone(item)` after each. */
  async each(items, job, { onDone, signal } = {}) {
    const results = new Array(items.length);
    let next = 0;
    const drain = async () => {
      while (next < items.length) {
        throwIfAborted(signal);
        const i = next++;
        results[i] = await job(items[i]);
        onDone?.(items[i]);
      }
    };
    await Promise.all(this.workers.map(drain));
    return results;
  }

  /** Sample the connection of `params` ({..model, range, grid}) on the `rows` [start, end)
   *  (bindings `sampled_rows`): resolves to the `connection_rows` results;
   *  `onProgress(rowsDone, rowsTotal)` after each band. */
  sampleGrid(params, rows, options = {}) {
    return this.sampleBands('connection_rows', params, rows, options);
  }

  /** `method` ({params, start, end} → a band: `connection_rows`, `directional_band`) on bands
   *  of `rows` [start, end) over the pool: resolves to the bands in row order;
   *  `onProgress(rowsDone, rowsTotal)` after each. */
  async sampleBands(method, params, rows, { onProgress, signal } = {}) {
    const total = rows[1] - rows[0];
    let done = 0;
    return this.each(rowBands(rows, BANDS_PER_WORKER * this.size), ([start, end]) => this.run(method, { params, start, end }, signal), {
      signal,
      onDone: ([start, end]) => {
        done += end - start;
        onProgress?.(done, total);
      },
    });
  }
}
