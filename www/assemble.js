// Assembling a pooled grid into the bindings' Analysis (crate/src/bindings/assembly.rs), shared
// by the page (pool.js) and the CLI (cli/pool.mjs): the bands of rows are joined, then the
// ambiguity search asks, round by round, for the cold solves it needs, and `coldProbes(nodes)`
// spreads them over the pool. The result is bit for bit `new Analysis(params, bands)`, whose
// search would run all those solves in the calling thread (the page's main thread).

/** `[start, end)` in about `parts` consecutive bands: the rows a pool samples (bindings
 *  `sampled_rows`: every row, or the upper half for a mirror-symmetric model, whose other rows
 *  are images), or the indices of a list. */
export function rowBands([start, end], parts) {
  const rows = Math.max(1, Math.ceil((end - start) / parts));
  const out = [];
  for (let s = start; s < end; s += rows) out.push([s, Math.min(end, s + rows)]);
  return out;
}

/** Split `nodes` (a Uint32Array) into about `parts` chunks of consecutive nodes. */
export function chunks(nodes, parts) {
  return rowBands([0, nodes.length], parts).map(([s, e]) => nodes.slice(s, e));
}

/** The Analysis of `bands` on `params`' grid; `coldProbes(nodes)` resolves to an array of
 *  `cold_probes` results covering `nodes`; `onRound(nodes)` before each round. */
export async function assemble(gp, params, bands, coldProbes, onRound) {
  const assembly = new gp.Assembly(params, bands);
  try {
    for (let nodes = assembly.pending(); nodes.length; nodes = assembly.pending()) {
      onRound?.(nodes);
      for (const result of await coldProbes(nodes)) assembly.feed(result);
    }
  } catch (e) {
    assembly.free();
    throw e;
  }
  return assembly.finish();
}
