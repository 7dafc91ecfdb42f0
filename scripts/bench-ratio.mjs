// wasm / native on the same work: the grid rows the page's workers sample, with their
// ambiguity probes (`sampled_rows`, then `connection_rows` in node; natively the example
// crate/examples/rows.rs, built with LTO like the wasm). wasm: CPU ms of the first call (V8
// compiles the hot functions while it runs) and of the third; native: wall ms (single-threaded
// and alone on a core: CPU time). Run `make build` first.
//
//   node scripts/bench-ratio.mjs                    # granular-subsurface and coulomb, grids 41 and 101
//   GEOPHASE_PKG=/old/pkg-node node scripts/bench-ratio.mjs    # another wasm build
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import path from 'node:path';

const require = createRequire(import.meta.url);
const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const pkg = process.env.GEOPHASE_PKG ?? path.join(root, 'pkg-node');
const cases = [['granular-subsurface', 41], ['coulomb', 41], ['granular-surface', 41], ['granular-subsurface', 101], ['coulomb', 101]];
const range = 8;

execFileSync('cargo', ['build', '--release', '-q', '-p', 'geophase', '--example', 'rows'], { cwd: root, stdio: 'inherit' });
const target = process.env.CARGO_TARGET_DIR ?? path.join(root, 'target');
const native = path.join(target, 'release/examples/rows');

// A fresh node process per case, so that every "first call" is one.
const wasmSide = (substrate, grid) => {
  const code = `
    const g = require(${JSON.stringify(path.join(pkg, 'geophase.js'))});
    const p = { substrate: ${JSON.stringify(substrate)}, range: ${range}, grid: ${grid} };
    const [s, e] = g.sampled_rows(p);
    g.connection_rows({ ...p, grid: 5 }, 2, 5);
    const ms = [];
    for (let k = 0; k < 3; k++) { const c0 = process.cpuUsage(); g.connection_rows(p, s, e); const c = process.cpuUsage(c0); ms.push((c.user + c.system) / 1000); }
    console.log(JSON.stringify(ms));`;
  return JSON.parse(execFileSync(process.execPath, ['-e', code], { encoding: 'utf8' }));
};

for (const [substrate, grid] of cases) {
  const [first, , third] = wasmSide(substrate, grid);
  const nat = Math.min(...execFileSync(native, [substrate, String(grid), String(range), '3'], { encoding: 'utf8' }).trim().split(' ').map(Number));
  const f = (x) => x.toFixed(0).padStart(5);
  console.log(`[bench-ratio] ${substrate.padEnd(20)} grid ${String(grid).padStart(3)}: wasm first ${f(first)} ms, third ${f(third)} ms; native ${f(nat)} ms; ratio first ${(first / nat).toFixed(2)}, third ${(third / nat).toFixed(2)}`);
}
