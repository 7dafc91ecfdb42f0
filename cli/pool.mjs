// `--threads N` for height, predict, sweep and curve: the connection grid of each call is
// sampled in bands of rows over N worker_threads (each loads its own pkg-node wasm) and
// assembled by the bindings' `Assembly` (crate/src/bindings/assembly.rs), bit for bit the
// serial grid, so the output is byte-identical to --threads 1.
//
// The command's own `run` is replayed against a bindings object whose height/predict/curve
// answer from pooled analyses: a call not answered yet stops the replay, is sampled over the
// pool, and the replay starts again (answers are kept), so any command built from those
// three calls (a sweep of predicts, say) runs pooled without knowing about the pool.
//
// This file is also the worker: it answers {id, params, start, end} with connection_rows and
// {id, params, nodes} with cold_probes (the ambiguity search's cold solves, ../assemble.js).
import { Worker, isMainThread, parentPort } from 'node:worker_threads';
import { createRequire } from 'node:module';
import { UsageError, shown } from './types.mjs';
import { assemble, chunks, rowBands } from '../www/assemble.js';

export const POOLED = ['height', 'predict', 'sweep', 'curve'];
const CALLS = ['height', 'predict', 'curve'];
const MAX_THREADS = 64;
const NEED = Symbol('pooled call needed');

/** Removes `--threads N` (or `--threads=N`) from argv: {threads, argv}. */
export function takeThreads(argv) {
  const i = argv.findIndex((a) => a === '--threads' || a.startsWith('--threads='));
  if (i < 0) return { threads: 1, argv };
  const inline = argv[i].startsWith('--threads=');
  const raw = inline ? argv[i].slice('--threads='.length) : argv[i + 1];
  const threads = Number(raw);
  if (!Number.isInteger(threads) || threads < 1 || threads > MAX_THREADS) {
    throw new UsageError(`--threads: expected a whole number 1..${MAX_THREADS}, got ${JSON.stringify(raw ?? '')}`);
  }
  if (!POOLED.includes(argv[0])) throw new UsageError(`${shown(argv[0] ?? '')} does not take --threads (only ${POOLED.join(', ')})`);
  const rest = [...argv.slice(0, i), ...argv.slice(i + (inline ? 1 : 2))];
  if (rest.some((a) => a === '--threads' || a.startsWith('--threads='))) throw new UsageError('--threads given twice');
  return { threads, argv: rest };
}

class ThreadPool {
  constructor(n) {
    this.pending = new Map(); // id -> {resolve, reject}
    this.nextId = 1;
    this.workers = Array.from({ length: n }, () => {
      const w = new Worker(new URL(import.meta.url));
      w.on('message', (m) => {
        const p = this.pending.get(m.id);
        this.pending.delete(m.id);
        if (m.error) p?.reject(new Error(m.error));
        else p?.resolve(m.value);
      });
      w.on('error', (e) => {
        for (const p of this.pending.values()) p.reject(new Error(`internal error: worker thread failed: ${e.message}`));
        this.pending.clear();
      });
      return w;
    });
  }

  call(worker, msg) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      worker.postMessage({ id, ...msg });
    });
  }

  /** The cold solves at `nodes` for the ambiguity search, two chunks per thread. */
  coldProbes(params, nodes) {
    const parts = chunks(nodes, 2 * this.workers.length);
    return Promise.all(parts.map((part, k) => this.call(this.workers[k % this.workers.length], { params, nodes: part })));
  }

  /** The sampled `rows` [start, end) of `params`' grid (bindings `sampled_rows`), in bands
   *  of about four per thread. */
  async sample(params, rows) {
    const queue = rowBands(rows, 4 * this.workers.length);
    const bands = [];
    await Promise.all(this.workers.map(async (w) => {
      while (queue.length) {
        const [start, end] = queue.shift();
        bands.push(await this.call(w, { params, start, end }));
      }
    }));
    return bands;
  }

  close() {
    return Promise.all(this.workers.map((w) => w.terminate()));
  }
}

/** One binding call answered from a pooled analysis. */
async function pooledCall(g, pool, name, params) {
  if (name === 'curve' && params.drag_ratios?.length) return g.curve(params); // one grid per ratio
  const sample = g.plan(name, params);
  const bands = await pool.sample(sample, g.sampled_rows(sample));
  const analysis = await assemble(g, sample, bands, (nodes) => pool.coldProbes(sample, nodes));
  try {
    return name === 'height' ? analysis.maps() : analysis[name](params);
  } finally {
    analysis.free();
  }
}

/** Runs `cmd` (a command table row) with its grids sampled over `threads` threads. */
export async function runPooled(cmd, g, opts, positional, threads) {
  const pool = new ThreadPool(threads);
  const answers = new Map();
  try {
    for (;;) {
      const needed = [];
      const proxy = Object.create(g);
      for (const name of CALLS) {
        proxy[name] = (params) => {
          const key = JSON.stringify([name, params]);
          if (answers.has(key)) return answers.get(key);
          needed.push({ name, params, key });
          throw NEED;
        };
      }
      try {
        return cmd.run(proxy, opts, positional);
      } catch (e) {
        if (e !== NEED) throw e;
      }
      for (const { name, params, key } of needed) answers.set(key, await pooledCall(g, pool, name, params));
    }
  } finally {
    await pool.close();
  }
}

if (!isMainThread) {
  const g = createRequire(import.meta.url)('../pkg-node/geophase.js');
  parentPort.on('message', ({ id, params, start, end, nodes }) => {
    try {
      const value = nodes ? g.cold_probes(params, nodes) : g.connection_rows(params, start, end);
      parentPort.postMessage({ id, value });
    } catch (e) {
      parentPort.postMessage({ id, error: String(e?.message ?? e) });
    }
  });
}
