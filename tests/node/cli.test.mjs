// Tests of the node CLI cli/geophase.mjs, run as a subprocess exactly as a user would.
// Needs `make build` (pkg-node). Run: node --test tests/node/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { ROOT, cli, fails, finite, json } from './helpers.mjs';
// Real C. elegans skeletons (wormpose sample data, BSD-3; see ../shared/data/README.md):
// 1000 frames x 52 points, 280 frames all-missing (coiled worm).
const WORMPOSE = path.join(ROOT, '..', 'shared', 'data', 'wormpose_sample_skeletons', 'skeletons_long.csv');

const VISCOUS = ['--substrate', 'viscous'];

test('--help prints the synopsis of every command', () => {
  const r = cli('--help');
  assert.equal(r.code, 0);
  for (const c of ['pca FILE', 'connection', 'height', 'predict', 'sweep', '--drag-ratio', '--amplitudes a:b:step']) {
    assert.ok(r.stdout.includes(c), `help mentions ${c}`);
  }
});

test('version returns the crate version', () => {
  const v = json('version');
  assert.match(v.version, /^\d+\.\d+\.\d+/);
});

test('isotropic drag (ratio 1) gives zero net displacement', () => {
  // Equal normal and tangential drag: RFT thrust vanishes identically, so a closed gait
  // cannot move the body (Gray & Hancock 1955; Rieser, Chong et al. PNAS 2024, viscous case).
  const p = json('predict', ...VISCOUS, '--drag-ratio', '1', '--waves', '1', '--amplitude', '6');
  for (const which of ['geometric', 'rft']) {
    for (const k of ['dx', 'dy', 'dtheta', 'bl']) {
      assert.ok(finite(p[which][k]), `${which}.${k} finite`);
      assert.ok(Math.abs(p[which][k]) < 1e-9, `${which}.${k} = ${p[which][k]} should be ~0`);
    }
  }
});

test('predict at drag ratio 2, 1 wave, amplitude 6: forward, GM within 10% of RFT', () => {
  const p = json('predict', ...VISCOUS, '--drag-ratio', '2', '--waves', '1', '--amplitude', '6');
  assert.equal(p.amplitude, 6);
  assert.equal(p.offset, 0);
  const { geometric: gm, rft } = p;
  // Head-to-tail wave with c_perp > c_par swims head first: +x in the body frame.
  assert.ok(rft.dx > 0, `rft.dx = ${rft.dx} > 0`);
  assert.ok(gm.dx > 0, `geometric.dx = ${gm.dx} > 0`);
  // Height functions approximate the direct integration (PNAS 2024, Fig. 2): a few percent.
  const rel = Math.abs(gm.dx - rft.dx) / rft.dx;
  assert.ok(rel < 0.1, `|gm.dx - rft.dx| / rft.dx = ${rel} < 0.1 (gm ${gm.dx}, rft ${rft.dx})`);
  for (const d of [gm, rft]) {
    assert.ok(Math.abs(d.bl - Math.hypot(d.dx, d.dy)) < 1e-12, 'bl = sqrt(dx^2 + dy^2)');
    assert.ok(d.bl < 1, 'less than one body length per cycle');
  }
  assert.ok(Number.isInteger(p.solver.solves) && p.solver.solves > 0, 'solver.solves > 0');
  assert.equal(p.solver.failures, 0, 'no solver failures');
});

test('connection: A is a finite 3x2 matrix', () => {
  const c = json('connection', ...VISCOUS, '--drag-ratio', '2', '--waves', '1', '--w1', '3', '--w2', '-2');
  assert.equal(c.A.length, 3, 'rows x, y, theta');
  for (const row of c.A) {
    assert.equal(row.length, 2, 'columns w1, w2');
    for (const v of row) assert.ok(finite(v), `A entry ${v} finite`);
  }
  assert.ok(c.A.flat().some((v) => Math.abs(v) > 1e-6), 'A is not all zero for an anisotropic drag');
  assert.ok(finite(c.residual) && c.residual < 1e-6, `residual ${c.residual} small`);
});

test('connection: isotropic drag at the straight shape gives A = 0 translation coupling', () => {
  const c = json('connection', ...VISCOUS, '--drag-ratio', '1', '--w1', '0', '--w2', '0');
  for (const v of c.A[0].concat(c.A[1])) assert.ok(Math.abs(v) < 1e-9, `A translation entry ${v} ~ 0`);
});

test('height: m x m arrays of x, y, theta over the w1, w2 axes', () => {
  const m = 9;
  const h = json('height', ...VISCOUS, '--drag-ratio', '2', '--waves', '1', '--range', '8', '--grid', String(m));
  assert.equal(h.w1.length, m);
  assert.equal(h.w2.length, m);
  for (const ax of [h.w1, h.w2]) {
    for (let i = 1; i < m; i++) assert.ok(ax[i] > ax[i - 1], 'axes increase');
    assert.ok(Math.abs(ax[0] + 8) < 1e-9 && Math.abs(ax[m - 1] - 8) < 1e-9, `axis spans [-8, 8]: ${ax[0]}..${ax[m - 1]}`);
  }
  for (const k of ['x', 'y', 'theta']) {
    assert.equal(h[k].length, m, `${k} has m rows`);
    for (const row of h[k]) {
      assert.equal(row.length, m, `${k} rows have m columns`);
      for (const v of row) assert.ok(finite(v), `${k} finite`);
    }
  }
  assert.ok(h.x.flat().some((v) => Math.abs(v) > 1e-9), 'height x is not identically zero');
  assert.equal(h.m, m);
  if (h.residual !== undefined) {
    assert.equal(h.residual.length, m, 'per-node residual is nested too');
    for (const row of h.residual) assert.equal(row.length, m);
  }
  // Symmetry (integer n): (w1, w2) -> (w1, -w2) is the same body read tail to head, i.e.
  // kappa'(s) = -kappa(1 - s). That flips the body x axis and the orientation of shape
  // space, two sign changes, so the x height function is even in w2.
  for (let i = 0; i < m; i++) {
    for (let j = 0; j < m; j++) {
      const a = h.x[i][j];
      const b = h.x[i][m - 1 - j];
      assert.ok(Math.abs(a - b) <= 1e-9 * (1 + Math.abs(a)), `x[${i}][${j}] = ${a} vs mirrored ${b}`);
    }
  }
});

test('sweep returns one predict result per amplitude, in order', () => {
  const s = json('sweep', ...VISCOUS, '--drag-ratio', '2', '--amplitudes', '2:6:2');
  assert.ok(Array.isArray(s));
  assert.deepEqual(s.map((p) => p.amplitude), [2, 4, 6]);
  for (const p of s) assert.ok(p.rft.dx > 0 && p.geometric.dx > 0);
  // Larger circles enclose more of the (positive) x height function near the origin.
  assert.ok(s[0].rft.dx < s[1].rft.dx, 'displacement grows with amplitude at small amplitude');
});

test('bad parameter values are usage errors (exit 2, one line)', () => {
  const line = fails(2, 'predict', ...VISCOUS, '--drag-ratio', '-1', '--amplitude', '6');
  assert.match(line, /drag.ratio/);
  fails(2, 'predict', ...VISCOUS, '--drag-ratio', '0', '--amplitude', '6');
  fails(2, 'predict', ...VISCOUS, '--drag-ratio', 'abc', '--amplitude', '6');
  fails(2, 'height', ...VISCOUS, '--range', '4', '--grid', '0');
  fails(2, 'sweep', ...VISCOUS, '--amplitudes', '5:1:1');
  fails(2, 'predict', '--substrate', 'honey', '--amplitude', '6');
});

test('unknown flags, missing values, unknown commands are usage errors', () => {
  assert.match(fails(2, 'predict', ...VISCOUS, '--amplitude', '6', '--bogus', '1'), /--bogus/);
  assert.match(fails(2, 'predict', ...VISCOUS, '--amplitude'), /--amplitude/);
  assert.match(fails(2, 'predict', ...VISCOUS, '--drag-ratio', '--amplitude', '6'), /--drag-ratio/);
  assert.match(fails(2, 'predict', ...VISCOUS), /--amplitude/); // required flag
  assert.match(fails(2, 'predict', '--amplitude', '6'), /--substrate/);
  fails(2, 'frobnicate');
  fails(2);
  fails(2, 'pca'); // no FILE
});

test('a missing file is an input error naming the file', () => {
  const missing = path.join(os.tmpdir(), `geophase-no-such-file-${process.pid}.csv`);
  const line = fails(2, 'pca', missing);
  assert.ok(line.includes(missing), `message names the file: ${line}`);
});

test('a malformed CSV is an input error naming the file and the line', (t) => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-cli-'));
  t.after(() => fs.rmSync(dir, { recursive: true, force: true }));
  const file = path.join(dir, 'broken.csv');
  // Line 1 header, lines 2-4 good, line 5 has a non-numeric x.
  fs.writeFileSync(file, 'frame,point,x,y\n0,0,0.0,0.0\n0,1,0.1,0.0\n0,2,0.2,0.0\n1,0,zebra,0.0\n');
  const line = fails(2, 'pca', file);
  assert.ok(line.includes('broken.csv'), `message names the file: ${line}`);
  assert.match(line, /(:|line )5\b/, `message names line 5: ${line}`);
});

test('pca on real wormpose skeletons: 1000 frames, >= 280 skipped, variance sums to 1', (t) => {
  if (!fs.existsSync(WORMPOSE)) {
    t.skip(`shared data not found at ${WORMPOSE}`);
    return;
  }
  const r = json('pca', path.relative(ROOT, WORMPOSE), '--modes', '4');
  assert.equal(r.frames_total, 1000);
  assert.ok(r.frames_skipped >= 280, `frames_skipped ${r.frames_skipped} >= 280 (all-missing frames)`);
  assert.equal(r.frames_used + r.frames_skipped, r.frames_total);
  assert.ok(r.frames_used > 0);
  const vf = r.variance_fraction;
  const sum = vf.reduce((a, b) => a + b, 0);
  assert.ok(Math.abs(sum - 1) < 1e-9, `variance_fraction sums to ${sum}`);
  for (let i = 1; i < vf.length; i++) assert.ok(vf[i] <= vf[i - 1] + 1e-15, 'descending');
  for (const v of vf) assert.ok(v >= -1e-12, 'non-negative');
  assert.equal(r.modes.length, 4);
  for (const m of r.modes) assert.equal(m.length, r.points);
  assert.equal(r.fit.length, 4);
  for (const f of r.fit) assert.ok(finite(f.waves) && finite(f.phase) && finite(f.r2));
  // Median body length about 89 px (../shared/data/README.md).
  assert.ok(r.body_length > 60 && r.body_length < 120, `body_length ${r.body_length} px`);
  // Worm curvature: the first two modes carry most of the variance (Stephens et al. 2008).
  assert.ok(vf[0] + vf[1] > 0.5, `two leading modes explain ${vf[0] + vf[1]}`);
  assert.ok(finite(r.lambda_s) && r.lambda_s > 0);
});

test('pca options: --points and column overrides', (t) => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-cli-'));
  t.after(() => fs.rmSync(dir, { recursive: true, force: true }));
  // A synthetic serpenoid (2 trials x 30 frames x 40 points) under unusual column names.
  const rows = ['id,when,idx,px,py'];
  for (let trial = 0; trial < 2; trial++) {
    for (let f = 0; f < 30; f++) {
      let x = 0, y = 0, th = 0;
      for (let i = 0; i < 40; i++) {
        rows.push(`${trial},${f},${i},${x.toFixed(6)},${y.toFixed(6)}`);
        const s = i / 39;
        th = 0.8 * Math.sin(2 * Math.PI * (s - f / 30));
        x += Math.cos(th) / 39;
        y += Math.sin(th) / 39;
      }
    }
  }
  const file = path.join(dir, 'renamed.csv');
  fs.writeFileSync(file, rows.join('\n') + '\n');
  const r = json('pca', file, '--points', '50', '--modes', '2', '--frame-col', 'when', '--point-col', 'idx', '--x-col', 'px', '--y-col', 'py');
  assert.equal(r.frames_total, 60);
  assert.equal(r.frames_skipped, 0);
  assert.equal(r.points, 50);
  assert.equal(r.modes.length, 2);
  assert.ok(r.variance_fraction[0] + r.variance_fraction[1] > 0.95, 'a travelling wave is two modes');
});
