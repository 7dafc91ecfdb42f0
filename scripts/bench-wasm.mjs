// Wall-clock benchmarks of the nodejs wasm build (run `make build` first): `make bench`.
// Speed is measured here and by criterion (`cargo bench`), never asserted in tests.
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
// GEOPHASE_PKG=/path/to/pkg-node times another build (e.g. a saved baseline) with the same script.
const g = require(process.env.GEOPHASE_PKG ? `${process.env.GEOPHASE_PKG}/geophase.js` : '../pkg-node/geophase.js');
const only = process.env.GEOPHASE_BENCH_ONLY; // e.g. "height" skips the PCA figures

// Returns CPU milliseconds per run (user + system of this single-threaded process): on a
// shared, loaded machine wall time measures the other tenants, CPU time measures the work.
function time(label, fn, repeat = 3) {
  fn();
  const t0 = performance.now();
  const c0 = process.cpuUsage();
  for (let i = 0; i < repeat; i++) fn();
  const c = process.cpuUsage(c0);
  const ms = (performance.now() - t0) / repeat;
  const cpu = (c.user + c.system) / 1000 / repeat;
  console.log(`[bench-wasm] ${label.padEnd(58)} ${cpu.toFixed(2).padStart(10)} ms cpu ${ms.toFixed(2).padStart(10)} ms wall`);
  return cpu;
}

if (!only) {
// Extrapolated from 2·10⁴ frames held as one string; the real 10⁵-frame file read in chunks
// through the CLI, with peak memory: scripts/bench-pca.mjs.
const frames = 20000;
const csv = g.example_csv({ trials: 4, frames: frames / 4, points: 100 });
const pca = time(`pca, synthetic ${frames} frames x 100 points (CSV parse included)`, () => g.pca([{ name: 'bench.csv', text: csv }], {}), 1);
console.log(`[bench-wasm]   -> ${(pca / frames * 1e5 / 1000).toFixed(2)} s per 100 000 frames (linear extrapolation)`);
const heap = process.memoryUsage();
console.log(`[bench-wasm]   -> process rss ${(heap.rss / 2 ** 20).toFixed(0)} MiB, array buffers ${(heap.arrayBuffers / 2 ** 20).toFixed(0)} MiB`);
}

for (const [name, p] of [
  ['viscous', { substrate: 'viscous', drag_ratio: 2 }],
  ['granular-subsurface', { substrate: 'granular-subsurface' }],
  ['granular-surface', { substrate: 'granular-surface' }],
  ['coulomb', { substrate: 'coulomb' }],
  // n = 1.5 has a region of a second solution branch, and its ambiguity search;
  // n = 1 (the default) has none.
  ['sidewinding', { substrate: 'sidewinding', waves: 1.5 }],
  ['sidewinding n = 1', { substrate: 'sidewinding' }],
]) {
  const ms = time(`height ${name}, grid 21 (441 connections)`, () => g.height({ ...p, range: 8, grid: 21 }), 1);
  console.log(`[bench-wasm]   -> ${(ms / 441).toFixed(3)} ms per connection`);
}
for (const m of [51, 101]) {
  const ms = time(`height granular-subsurface, grid ${m}`, () => g.height({ substrate: 'granular-subsurface', range: 8, grid: m }), 1);
  console.log(`[bench-wasm]   -> ${(ms / (m * m)).toFixed(3)} ms per connection`);
}
const withMpc = time('height viscous, grid 101, frame mpc (includes the mpc solve)', () => g.height({ substrate: 'viscous', range: 10, grid: 101, frame: 'mpc' }), 1);
time('predict viscous, amplitude 6, grid 51, 200 RK steps', () => g.predict({ substrate: 'viscous', drag_ratio: 2, amplitude: 6 }));
time('gait_integral ellipse, grid 51 (grid sampling included)', () => g.gait_integral({ substrate: 'viscous', gait: 'ellipse:5,3,0.3' }));
// The mpc solve alone: the same height without it (the difference is the gauge).
const plain = time('height viscous, grid 101, frame mean (no mpc solve)', () => g.height({ substrate: 'viscous', range: 10, grid: 101 }), 1);
console.log(`[bench-wasm]   -> mpc solve on 101 x 101: ${(withMpc - plain).toFixed(1)} ms`);
// A gait integral on a ready grid: what every pointer move of the page's gait handles costs.
const field = new g.HeightField({ substrate: 'granular-subsurface', range: 8, grid: 51 });
time('integrate ellipse on a ready 51 x 51 height field (100 calls)', () => {
  for (let k = 0; k < 100; k++) field.integrate({ kind: 'ellipse', a: 5, b: 3 + k * 1e-3, phi: 0.3 }, false);
});
field.free();
for (const [name, p] of [['viscous', { substrate: 'viscous', drag_ratio: 2 }], ['granular-subsurface', { substrate: 'granular-subsurface' }], ['sidewinder preset', { preset: 'sidewinder' }]]) {
  time(`one direct RFT cycle, ${name}, circle 6, default steps`, () => g.rft_net({ ...p, gait: { kind: 'offset', amplitude: 6, offset: 0 } }));
}
for (const preset of g.presets().map((q) => q.name)) {
  time(`predict --preset ${preset} (in process, RFT included)`, () => g.predict({ preset }), 1);
}
