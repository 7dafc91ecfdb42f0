// CLI tests of the reliability contract: force scales that underflow are solved or refused,
// every check runs before the first solve, gaits on which the body crosses itself are refused,
// and refusals name the flag the user wrote with its real range. Needs `make build`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import os from 'node:os';
import path from 'node:path';
import { fails, json } from './helpers.mjs';
import { run } from '../../cli/main.mjs';
import { load, OPTIONS } from '../../cli/bindings.mjs';

test('Coulomb friction: the connection does not depend on the weight down to 1e-300', () => {
  // The balance is homogeneous in W (coulomb.rs), so A is the same at every weight; before the
  // solver measured forces in the law's unit, W = 1e-200 returned the viscous start with
  // failures 0. Tolerance: the solves converge to a relative residual of 1e-10.
  const at = (w) => json('connection', '--substrate', 'coulomb', '--weight', String(w), '--w1', '3', '--w2', '-2');
  const ref = at(1);
  for (const w of [1e-100, 1e-200, 1e-300]) {
    const r = at(w);
    assert.equal(r.solver.failures, 0, `weight ${w}`);
    r.A.flat().forEach((a, k) => assert.ok(Math.abs(a - ref.A.flat()[k]) <= 1e-8 * Math.abs(ref.A.flat()[k]) + 1e-12, `weight ${w}: ${r.A} vs ${ref.A}`));
  }
});

test('a law with no force left is refused naming its parameter, not solved', () => {
  assert.match(fails(2, 'connection', '--substrate', 'granular-surface', '--depth', '1e-300', '--weight', '0', '--w1', '1', '--w2', '1'), /--depth.*no force/);
  assert.match(fails(2, 'connection', '--substrate', 'coulomb', '--weight', '0', '--w1', '1', '--w2', '1'), /--weight: 0 \(must be in \(0, 1000\] W/);
});

/** Runs a command line in-process with every solving binding counted; returns {code, err, solves}. */
async function counted(...argv) {
  const g = load();
  const names = ['predict', 'predict_band', 'sweep', 'curve', 'curve_band', 'height', 'decompose', 'optimize', 'connection'];
  const saved = Object.fromEntries(names.map((n) => [n, g[n]]));
  let solves = 0;
  for (const n of names) g[n] = (...a) => { solves++; return saved[n](...a); };
  const out = [];
  const io = { stdout: { write: (s) => out.push(s) }, stderr: { write: (s) => out.push(s) } };
  try {
    const code = await run(argv, io);
    return { code, err: out.join(''), solves };
  } finally {
    Object.assign(g, saved);
  }
}

test('a band beyond the work budget is refused before the base prediction is solved', async () => {
  // Sidewinder on its default 51 x 51 grid: 51² x 8 directions x 100 segments = 2.1e6 work
  // units, within the 5e7 limit; 25 runs of it are 5.2e7, beyond.
  const r = await counted('predict', '--preset', 'sidewinder', '--vary', 'mu=0.15:0.25:25');
  assert.equal(r.code, 2, r.err);
  assert.match(r.err, /work|limit/);
  assert.equal(r.solves, 0, 'no binding that solves was called');
});

test('--amplitude 1e5 is refused: the body crosses itself, with the limit in the message', () => {
  const line = fails(2, 'predict', '--substrate', 'viscous', '--amplitude', '1e5');
  assert.match(line, /--amplitude: 100000 puts the body through itself.*coils above about 13\.\d/);
  // 13.3 for one wave (coiling.rs); 12 is the curve's default end and must still work.
  assert.match(fails(2, 'curve', '--kind', 'amplitude', '--substrate', 'viscous', '--to', '14', '--grid', '9'), /--to: 14 puts the body through itself/);
  assert.match(fails(2, 'optimize', '--objective', 'x', '--substrate', 'viscous', '--bound', '20', '--grid', '9'), /--bound: 20 puts the body through itself/);
  assert.match(fails(2, 'sweep', '--substrate', 'viscous', '--amplitudes', '2:20:2', '--grid', '9'), /--amplitudes: 20 puts the body through itself/);
  // A single shape too: the larger coordinate is named.
  assert.match(fails(2, 'connection', '--substrate', 'viscous', '--w1', '1e308', '--w2', '0'), /--w1: 1e\+?308 puts the body through itself/);
  assert.match(fails(2, 'connection', '--substrate', 'viscous', '--w1', '1', '--w2', '-30'), /--w2: -30 puts the body through itself/);
});

test('simulate refuses an export past its point limit before it solves (10^6 frames ran the wasm out of memory)', () => {
  // 1000 cycles x 1000 frames x 101 body points (100 segments) = 1.01e8 points > 5e6.
  const line = fails(2, 'simulate', '--substrate', 'viscous', '--amplitude', '6', '--num-cycles', '1000',
    '--frames-per-cycle', '1000', '--export-midlines', path.join(os.tmpdir(), 'geophase-never-written.json'));
  assert.match(line, /--num-cycles: 1000 cycles of 1000 frames of 101 body points are 101000000 points, more than the 5000000/);
});

test('refusals name the flag the user wrote and its real range', () => {
  const [lo, hi] = OPTIONS.grid_nodes;
  assert.match(fails(2, 'predict', '--substrate', 'viscous', '--amplitude', '4', '--grid', '0'), new RegExp(`--grid.*${lo}\\.\\.${hi}`));
  assert.match(fails(2, 'predict', '--substrate', 'viscous', '--amplitude', '4', '--grid', String(hi + 1)), new RegExp(`--grid.*${lo}\\.\\.${hi}`));
  assert.match(fails(2, 'predict', '--preset', 'c-elegans', '--vary', 'grid=21:41:4'), /--vary: .*--grid takes whole numbers/);
  assert.match(fails(2, 'curve', '--kind', 'amplitude', '--substrate', 'viscous', '--to', '0'), /--to: 0 must be above --from 1 for an amplitude curve/);
  assert.match(fails(2, 'curve', '--kind', 'amplitude', '--substrate', 'viscous', '--samples', '1'), /--samples/);
  assert.match(fails(2, 'sweep', '--substrate', 'viscous', '--amplitudes', '1:3:0.001'), /--amplitudes: 1:3:0.001 \(more than 1000 values\)/);
});
