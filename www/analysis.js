// One analysis per model: the connection grid of a model is sampled once, in bands over the
// worker pool (pool.js), and assembled on the main thread into a bindings `Analysis`
// (crate/src/bindings/analysis.rs). Every geometric result of the page reads that one field:
// the height maps (x, y, θ of dA and DA, β), the prediction of the current gait, the
// amplitude (or sidewinding) sweep and the turning sweep. Direct RFT runs afterwards in the
// pool, one gait per call, and so does the directional connection (bindings `directional.rs`:
// ξ over every shape-velocity direction, in bands of rows like the grid), from which the
// dragged gait's directional prediction follows with no solves. Analyses are cached by their parameters (JSON key), so returning
// to an earlier model is instant; RFT results are cached per gait within an analysis.
//
// The grid: `plan('curve', sweep)`, i.e. the grid of `curve --kind amplitude --from 1 --to T
// --samples T` (half-width RANGE_MARGIN × T, T = max(10, ⌈gait extent⌉)), so that the page's
// sweep prints the numbers of that CLI command.

import { assemble } from './assemble.js';

const SWEEP_TO = 10;
const TURNING_POINTS = 9;
const CACHE_SIZE = 12;

/** The swept amplitudes end at T: 10, or the gait's outer extent rounded up. */
export function sweepParams(model, grid, extent, bracket) {
  const to = Math.max(SWEEP_TO, Math.ceil(extent));
  const kind = model.substrate === 'sidewinding' ? 'sidewinding' : 'amplitude';
  return { ...model, kind, from: 1, to, points: to, grid, bracket, rft: false };
}

/** Yield to the event loop, so that long main-thread work is cut into short tasks. */
export const breathe = () => new Promise((resolve) => setTimeout(resolve, 0));

export class Analyses {
  constructor(gp, pool) {
    this.gp = gp;
    this.pool = pool;
    this.cache = new Map(); // key -> entry (insertion order = age)
  }

  /** `{params, key}` of the model's analysis for a sweep description. */
  describe(sweep) {
    const params = this.gp.plan('curve', sweep);
    return { params, key: JSON.stringify(params) };
  }

  cached(key) {
    return this.cache.get(key);
  }

  /** Sample (over the pool) and assemble; `onProgress(rowsDone, rowsTotal)`, `onSampled()` once every
   *  band is in (the pool's share of the update, for the benchmark), `onChecking(nodes)` before
   *  each round of the ambiguity search's cold solves (also in the pool); rejects `.cancelled`. */
  async build({ params, key }, { onProgress, onSampled, onChecking, signal }) {
    const bands = await this.pool.sampleGrid(params, this.gp.sampled_rows(params), { onProgress, signal });
    onSampled?.();
    await breathe();
    if (signal?.aborted) throw Object.assign(new Error('cancelled'), { cancelled: true });
    const analysis = await assemble(this.gp, params, bands, (nodes) => this.pool.coldProbes(params, nodes, signal), onChecking);
    await breathe();
    const entry = { key, params, analysis, maps: analysis.maps(), sweeps: new Map(), rft: new Map() };
    this.cache.set(key, entry);
    if (this.cache.size > CACHE_SIZE) {
      const [oldKey, old] = this.cache.entries().next().value;
      this.cache.delete(oldKey);
      old.analysis.free();
    old.directionalField?.free();
    }
    return entry;
  }
}

/** The amplitude (or sidewinding) sweep and the turning sweep of an entry (memoised), each
 *  in its own main-thread task. */
export async function sweeps(entry, sweep, amplitude) {
  const key = JSON.stringify([sweep, amplitude]);
  if (!entry.sweeps.has(key)) {
    const curve = entry.analysis.curve(sweep).series[0];
    await breathe();
    const { from, to, points, kind, ...rest } = sweep;
    const turning = entry.analysis.curve({
      ...rest, kind: 'offset', amplitude, from: 0, to: 0.75 * amplitude, points: TURNING_POINTS,
    }).series[0];
    entry.sweeps.set(key, { kind, curve, turning });
  }
  return entry.sweeps.get(key);
}

/** Direct RFT of one gait spec on an entry's model, in its frame (memoised, cancellable). */
export async function rftOf(pool, entry, spec, { steps, signal }) {
  const key = JSON.stringify(spec);
  if (!entry.rft.has(key)) {
    const { range, grid, mpc, force, ...model } = entry.params;
    const r = await pool.run('rft_net', { ...model, gait: spec, ...(steps ? { steps } : {}) }, signal);
    entry.rft.set(key, { rft: entry.analysis.rft(spec, r.net), solver: r.solver });
  }
  return entry.rft.get(key);
}

/** The directional connection of an entry, sampled once in bands over the pool and joined
 *  here (memoised in `entry.directionalField`; a cancelled sampling starts again next time):
 *  `onProgress(rowsDone, rowsTotal)` after each band; rejects `.cancelled`. The directions
 *  and the representation are the bindings' defaults (those of `predict --decompose`). */
export async function directionalOf(gp, pool, entry, { onProgress, signal }) {
  if (entry.directionalField) return entry.directionalField;
  // Without the analysis' `force`: agreeing to the linear grid's work is not agreeing to the
  // directional field's (K directions per node), so beyond the budget the row says so.
  const { force, ...params } = entry.params;
  const rows = gp.directional_rows(params);
  const bands = await pool.sampleBands('directional_band', params, rows, { onProgress, signal });
  await breathe();
  if (signal?.aborted) throw Object.assign(new Error('cancelled'), { cancelled: true });
  entry.directionalField ??= new gp.DirectionalField(params, bands);
  return entry.directionalField;
}
