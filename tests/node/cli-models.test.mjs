// CLI tests of the commands added after the foundation: presets, nonlinear substrates, frames,
// gait integrals, curves and the optimiser. Values, not just shapes.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fails, finite, json } from './helpers.mjs';

test('presets lists the paper systems and --list-presets is the same document', () => {
  const list = json('presets');
  const names = list.map((p) => p.name);
  for (const n of ['c-elegans', 'sandfish', 'shovelnose-subsurface', 'shovelnose-surface', 'sidewinder']) assert.ok(names.includes(n), n);
  assert.deepEqual(json('--list-presets'), list);
  // Table S1: C. elegans 0.20 +- 0.06 BL/cycle at kappa lambda 7.9 with n 0.73.
  const worm = list.find((p) => p.name === 'c-elegans');
  assert.equal(worm.amplitude, 7.9);
  assert.equal(worm.displacement, 0.2);
});

test('predict --preset uses the animal amplitude and moves forward', () => {
  const r = json('predict', '--preset', 'c-elegans', '--grid', '21');
  assert.equal(r.amplitude, 7.9);
  assert.ok(r.rft.dx > 0.05 && r.geometric.dx > 0.05, JSON.stringify(r));
  assert.equal(r.solver.failures, 0);
});

test('granular subsurface is rate independent: doubling the force scale leaves the motion', () => {
  // Depth scales every granular force linearly (Maladen et al. 2009), and the balance is
  // homogeneous in force, so the displacement per cycle cannot change (to solver tolerance).
  const base = ['predict', '--substrate', 'granular-subsurface', '--amplitude', '4', '--grid', '11', '--steps', '60'];
  const a = json(...base, '--depth', '7.6');
  const b = json(...base, '--depth', '15.2');
  assert.ok(Math.abs(a.rft.dx - b.rft.dx) < 1e-6 * Math.abs(a.rft.dx), `${a.rft.dx} vs ${b.rft.dx}`);
  assert.ok(a.rft.dx > 0);
});

test('invalid physical parameters are input errors naming the parameter', () => {
  assert.match(fails(2, 'predict', '--substrate', 'coulomb', '--mu-forward', '-1', '--amplitude', '4'), /mu-forward/);
  assert.match(fails(2, 'predict', '--substrate', 'viscous', '--depth', '3', '--amplitude', '4'), /not a parameter of substrate viscous/);
  assert.match(fails(2, 'predict', '--bracket=yes', '--substrate', 'viscous', '--amplitude', '4'), /takes no value/);
});

test('gait-integral: the line integral cross-checks Stokes and an ellipse file equals the spec', () => {
  const spec = json('gait-integral', '--substrate', 'viscous', '--drag-ratio', '2', '--gait', 'ellipse:5,3,0', '--grid', '61');
  // Clockwise ellipse of semi-axes 5 and 3: signed area -15 pi.
  assert.ok(Math.abs(spec.area + 15 * Math.PI) < 1e-9, String(spec.area));
  assert.equal(spec.orientation, 'clockwise');
  // dA by finite differences vs the line integral of the interpolated A: O(h^2), h = 0.2.
  assert.ok(Math.abs(spec.curl.dx - spec.line.dx) < 0.01 * Math.abs(spec.line.dx), JSON.stringify(spec));
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-gait-'));
  const file = path.join(dir, 'ellipse.txt');
  const pts = Array.from({ length: 400 }, (_, k) => {
    const t = (2 * Math.PI * k) / 400;
    return `${5 * Math.sin(t)} ${3 * Math.cos(t)}`;
  });
  fs.writeFileSync(file, `# w1 w2\n${pts.join('\n')}\n`);
  const poly = json('gait-integral', '--substrate', 'viscous', '--drag-ratio', '2', '--gait', file, '--grid', '61', '--range', String(spec.range));
  // A 400-gon inscribed in the ellipse loses (2 pi / 400)^2 / 6 = 4e-5 of the area.
  assert.ok(Math.abs(poly.curl.dx - spec.curl.dx) < 2e-4 * Math.abs(spec.curl.dx), `${poly.curl.dx} vs ${spec.curl.dx}`);
  assert.match(fails(2, 'gait-integral', '--substrate', 'viscous', '--gait', path.join(dir, 'none.txt')), /none\.txt/);
});

test('curve --kind offset: turning rotates, and the sign follows the offset', () => {
  const c = json('curve', '--preset', 'c-elegans', '--kind', 'offset', '--from', '-3', '--to', '3', '--samples', '3', '--grid', '21');
  const pts = c.series[0].points;
  assert.equal(pts.length, 3);
  assert.ok(Math.abs(pts[1].geometric.dtheta) < 1e-9, 'no turning at zero offset');
  assert.ok(Math.sign(pts[0].geometric.dtheta) === -Math.sign(pts[2].geometric.dtheta) && pts[2].geometric.dtheta !== 0);
});

test('height --frame mpc returns beta next to the height functions', () => {
  const h = json('height', '--substrate', 'viscous', '--range', '6', '--grid', '15', '--frame', 'mpc');
  assert.equal(h.beta.theta.length, 15);
  assert.equal(h.beta.theta[0].length, 15);
  assert.ok(h.x.flat().every(finite) && h.beta.x.flat().every(finite));
});

test('a sweep whose large gaits reach failed nodes keeps them, withheld and counted, and predict refuses them', () => {
  // The bare sidewinding law on a 21-node grid of half-width 12 fails a few solves at w1 > 9
  // (4 nodes, measured; the connection residual is ~0.9 there: no linear connection fits).
  // The amplitudes whose circles reach them keep their direct RFT (no grid involved); their
  // geometric value is integrated over the field filled from the sound nodes while the masked
  // share is at most MAX_FILLED_SHARE (2 %, geometry/fill.rs), else null with its share.
  const s = json('sweep', '--substrate', 'sidewinding', '--grid', '21', '--range', '12', '--amplitudes', '1:11:1');
  assert.equal(s.length, 11);
  assert.ok(s[0].solver.failures > 0, 'this model does fail some solves');
  const masked = s.filter((p) => p.masked > 0);
  assert.ok(masked.length > 0 && masked.length < s.length, `${masked.length} masked of ${s.length}`);
  for (const p of s) {
    assert.ok(Number.isFinite(p.rft.bl) && p.rft.bl > 0, `rft at ${p.amplitude}`);
    if (p.masked > 0.02) assert.equal(p.geometric.dx, null, `withheld at ${p.amplitude}`);
    else assert.ok(Number.isFinite(p.geometric.dx), `geometric at ${p.amplitude}`);
  }
  assert.ok(masked.some((p) => p.masked <= 0.02) && masked.some((p) => p.masked > 0.02), 'both a filled and a withheld gait');
  // Small circles stay away from the failed nodes.
  assert.equal(s[0].masked, 0);
  const small = masked.find((p) => p.masked <= 0.02);
  const filled = json('predict', '--substrate', 'sidewinding', '--grid', '21', '--range', '12', '--amplitude', String(small.amplitude));
  assert.equal(filled.masked, small.masked);
  assert.equal(filled.geometric.dx, small.geometric.dx);
  const big = masked.at(-1).amplitude;
  const line = fails(2, 'predict', '--substrate', 'sidewinding', '--grid', '21', '--range', '12', '--amplitude', String(big));
  assert.match(line, /\d % of the gait's area lies on grid nodes where the force balance failed/);
});
