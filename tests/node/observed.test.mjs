// The observed path (crate/src/kinematics/observed_path.rs) through the node bindings the CLI
// runs: `observed_path(pca)` on the pca report of the built-in serpenoid example. The
// example's gait is a circle in (w1, w2) (kinematics/synthetic.rs), so the cycle-averaged path
// must be that circle: about the template's centre (x_c, y_c) at its radius κ_mλ_s, starting
// at its top, with one mean and one sd per phase over the template's cycles.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { ROOT } from './helpers.mjs';

const g = createRequire(import.meta.url)(path.join(ROOT, 'pkg-node', 'geophase.js'));

const pca = g.pca([{ name: 'example.csv', text: g.example_csv({}) }], {
  include_projections: true,
  include_cycles: true,
  include_template: true,
});

test('the example\'s observed path is its template circle, from the top, with a small sd', () => {
  const path = g.observed_path(pca);
  const t = pca.template;
  assert.equal(path.cycles, pca.cycles.length);
  assert.equal(path.points.length, 64);
  assert.equal(path.sd.length, 64);
  const [xc, yc, r] = [t.x_c.mean, t.y_c.mean, t.radius.mean];
  for (const [k, [w1, w2]] of path.points.entries()) {
    // The template's circle fit and the phase average read the same frames: each point lies on
    // the fitted circle to 3 % of its radius (the fit's sd over cycles is far smaller).
    assert.ok(Math.abs(Math.hypot(w1 - xc, w2 - yc) / r - 1) < 0.03, `phase ${k}: (${w1}, ${w2})`);
  }
  // Phase 0 is the highest w2: the circle's top (x_c, y_c + r).
  assert.ok(Math.abs(path.points[0][0] - xc) < 0.1 * r && path.points[0][1] > yc + 0.95 * r);
  // Cycles of one steady serpenoid agree: the sd per phase is a small part of the radius.
  for (const [s1, s2] of path.sd) assert.ok(s1 >= 0 && s2 >= 0 && Math.max(s1, s2) < 0.1 * r);
});

test('a report without projections or cycles has no path, and a bad one is refused', () => {
  assert.equal(g.observed_path({ projections: pca.projections }), null);
  assert.equal(g.observed_path({}), null);
  assert.equal(g.observed_path({ projections: [], cycles: pca.cycles }), null);
  assert.throws(() => g.observed_path({ projections: 3, cycles: [] }), /invalid pca report/);
});
