// The user's animal through the CLI: `simulate --export-midlines` writes direct RFT's world-frame
// midlines (the ground truth), `observe` measures them back, `calibrate` recovers the drag ratio
// they were made with, and `--per-file` / `--manifest` / `--shard` split an archive into rows.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { cli, json, fails } from './helpers.mjs';

const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-observe-'));
const worm = path.join(dir, 'worm.json');
const still = path.join(dir, 'still.csv');
// Viscous swimmer, drag ratio 2 (Gray & Hancock; the paper brackets C. elegans in 1.5-2.5),
// n = 0.73 and kappa_m lambda_s = 7.9 of Table S1, 4 cycles at a heading of 2.1 rad, and
// Gaussian point noise of 0.5 % of the body length (a tracker's half pixel on a 100 px worm).
const made = json('simulate', '--substrate', 'viscous', '--drag-ratio', '2', '--waves', '0.73',
  '--amplitude', '7.9', '--export-midlines', worm, '--num-cycles', '4', '--heading', '2.1',
  '--noise', '0.005', '--seed', '3');

test('observe measures the displacement per cycle that direct RFT simulated', () => {
  assert.equal(made.frames, 200);
  const o = json('observe', worm);
  assert.equal(o.frame, 'world');
  // The net motion per cycle is one pose of SE(2) in the body frame; its length is invariant,
  // so the measured centroid displacement must match it up to the noise and the cycle
  // detection (3 %: noise and cycle detection each cost about 1 %).
  const rel = Math.abs(o.displacement_per_cycle.mean / made.net.bl - 1);
  assert.ok(rel < 0.03, `${o.displacement_per_cycle.mean} against ${made.net.bl}`);
  assert.ok(o.displacement_per_cycle.n >= 3, `${o.displacement_per_cycle.n} cycles`);
  // The gait's period is one cycle per 50 frames at 50 fps: 1 Hz.
  assert.ok(Math.abs(o.frequency.mean - 1) < 0.02, `${o.frequency.mean} Hz`);
  // A forward swimmer slips: its body moves slower than its wave, 0 < slip < 1.
  assert.ok(o.slip.mean > 0 && o.slip.mean < 1, `slip ${o.slip.mean}`);
  assert.equal(o.smoothing.method, 'penalised');
  assert.ok(Math.abs(o.smoothing.noise / 0.005 - 1) < 0.25, `noise estimate ${o.smoothing.noise}`);
});

test('calibrate recovers the drag ratio the midlines were simulated with', () => {
  const c = json('calibrate', worm, '--substrate', 'viscous', '--fit', 'drag_ratio');
  // Closure: within 5 % of 2 (the template is measured from noisy
  // midlines, so kappa_m lambda_s and n carry a few per cent of error into the fit).
  assert.ok(Math.abs(c.fitted.drag_ratio / 2 - 1) < 0.05, `${c.fitted.drag_ratio}`);
  assert.ok(c.interval[0] <= c.fitted.drag_ratio && c.fitted.drag_ratio <= c.interval[1]);
  // At the fitted value direct RFT moves forward as far as observed (the root's definition).
  assert.ok(Math.abs(c.rft.dx - c.observed[0]) < 1e-6, `${c.rft.dx} vs ${c.observed[0]}`);
});

// A frictional closure: dry Coulomb friction (Hu et al. 2009's snake coefficients, the
// catalogue's defaults), n = 1.5 and kappa_m lambda_s = 6, 3 cycles at a heading of 0.7 rad,
// noise 0.2 % of the body length. Friction makes the body velocity depend on the shape
// velocity's direction only, not its size, so this is the case far from viscous linearity.
test('a frictional closure: observe and calibrate recover a Coulomb swimmer', () => {
  const coulomb = json('substrates').substrates.find((s) => s.name === 'coulomb');
  const mu = coulomb.params.find((p) => p.key === 'mu_transverse').default;
  const file = path.join(dir, 'coulomb.json');
  const sim = json('simulate', '--substrate', 'coulomb', '--waves', '1.5', '--amplitude', '6',
    '--export-midlines', file, '--num-cycles', '3', '--heading', '0.7', '--noise', '0.002', '--seed', '3');
  const o = json('observe', file);
  // 3 %: as for the viscous swimmer (noise and cycle detection).
  assert.ok(Math.abs(o.forward_per_cycle.mean / sim.net.dx - 1) < 0.03, `${o.forward_per_cycle.mean} against ${sim.net.dx}`);
  const c = json('calibrate', file, '--substrate', 'coulomb', '--fit', 'mu_transverse');
  // 5 %: the measured template carries the noise into the fit, as for the drag ratio.
  assert.ok(Math.abs(c.fitted.mu_transverse / mu - 1) < 0.05, `${c.fitted.mu_transverse} against ${mu}`);
  assert.ok(Math.abs(c.rft.dx - c.observed[0]) < 1e-6, `${c.rft.dx} vs ${c.observed[0]}`);
});

test('a displacement no drag ratio reaches is refused with the reachable range', () => {
  const line = fails(2, 'calibrate', '--substrate', 'viscous', '--fit', 'drag_ratio', '--waves', '0.73',
    '--amplitude', '7.9', '--observed', '5');
  assert.match(line, /reach/i);
});

test('a file centred every frame is called a body-frame file, not a speed of zero', () => {
  // One serpenoid-like wave travelling along a body whose centroid never moves.
  const rows = ['frame,point,x,y'];
  for (let f = 0; f < 120; f++) {
    for (let p = 0; p < 30; p++) {
      const s = p / 29;
      rows.push(`${f},${p},${(s - 0.5).toFixed(6)},${(0.08 * Math.sin(2 * Math.PI * (s - f / 30))).toFixed(6)}`);
    }
  }
  fs.writeFileSync(still, rows.join('\n') + '\n');
  const o = json('observe', still, '--fps', '30');
  assert.equal(o.frame, 'body');
});

test('--per-file with a manifest and shards: one row per file, refused files reported', () => {
  const bad = path.join(dir, 'bad.csv');
  fs.writeFileSync(bad, 'not,a\nmidline,file\n');
  const manifest = path.join(dir, 'list.txt');
  fs.writeFileSync(manifest, [worm, bad, still].join('\n') + '\n');
  const rows = (r) => r.stdout.split('\n').filter(Boolean).map((l) => JSON.parse(l));
  const all = cli('observe', '--per-file', '--manifest', manifest, '--fps', '50');
  const got = rows(all);
  assert.equal(got.length, 3, all.stdout);
  assert.ok(got.some((r) => r.refused && r.file.endsWith('bad.csv')), all.stdout);
  // Two shards partition the files: together they are the whole table, in some order.
  const parts = [1, 2].flatMap((i) => rows(cli('observe', '--per-file', '--manifest', manifest, '--fps', '50', '--shard', `${i}/2`)));
  assert.deepEqual(parts.map((r) => r.file).sort(), got.map((r) => r.file).sort());
});
