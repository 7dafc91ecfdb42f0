// CLI tests of the science options (cli/science.mjs, bindings/science.rs): --vary bands,
// --decompose, and the reproduce command's registration. Needs `make build`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { cli, fails, finite, json } from './helpers.mjs';

// Grid 21 keeps the viscous runs fast; the band is compared with runs on the same grid, so the
// equality below is exact whatever the grid.
const WORM = ['--preset', 'c-elegans', '--grid', '21'];

test('predict --vary drag_ratio=1.5:2.5: the band ends are the runs at 1.5 and 2.5', () => {
  const r = json('predict', ...WORM, '--vary', 'drag_ratio=1.5:2.5');
  const lo = json('predict', ...WORM, '--drag-ratio', '1.5');
  const hi = json('predict', ...WORM, '--drag-ratio', '2.5');
  assert.deepEqual(r.band.values, [[1.5], [2], [2.5]]);
  assert.equal(r.band.geometric.bl.min, lo.geometric.bl);
  assert.equal(r.band.geometric.bl.max, hi.geometric.bl);
  assert.equal(r.band.rft.bl.min, lo.rft.bl);
  assert.equal(r.band.rft.bl.max, hi.rft.bl);
  // Fig. 6E range: the worm's prediction roughly doubles from d_a = 1.5 to 2.5.
  assert.ok(hi.rft.bl > 2 * lo.rft.bl, `${lo.rft.bl} -> ${hi.rft.bl}`);
});

test('--vary is repeatable (full factorial) and refuses unknown names with exit 2', () => {
  const r = json('predict', ...WORM, '--vary', 'drag_ratio=1.5:2.5:2', '--vary', 'waves=0.63:0.83:2');
  assert.equal(r.band.values.length, 4);
  assert.match(fails(2, 'predict', ...WORM, '--vary', 'honey=1:2'), /vary.*honey/);
  assert.match(fails(2, 'predict', ...WORM, '--vary', 'drag_ratio=2:1'), /vary/);
});

test('--vary grid=15:21:2 varies an integer parameter: the band ends are the runs on 15 and 21 nodes', () => {
  // A grid-convergence check of the geometric prediction; RFT does not use the grid.
  const r = json('predict', '--preset', 'c-elegans', '--vary', 'grid=15:21:2');
  const runs = [15, 21].map((m) => json('predict', '--preset', 'c-elegans', '--grid', String(m)).geometric.bl);
  assert.deepEqual(r.band.values, [[15], [21]]);
  assert.equal(r.band.geometric.bl.min, Math.min(...runs));
  assert.equal(r.band.geometric.bl.max, Math.max(...runs));
  assert.equal(r.band.rft.bl.min, r.band.rft.bl.max);
});

test('predict --decompose gives every estimate as a vector; for a viscous law the ansatz term vanishes', () => {
  const r = json('predict', ...WORM, '--decompose');
  const keys = ['linear_curl', 'linear_total', 'exp_map', 'directional', 'next_order', 'body_velocity_integral', 'rft', 'rft_start_mean'];
  for (const k of keys) for (const c of ['dx', 'dy', 'dtheta', 'bl', 'direction', 'vector_error', 'length_error']) assert.ok(finite(r.decomposition[k][c]), `${k}.${c}`);
  assert.equal(r.decomposition.reference, 'rft_start_mean');
  assert.equal(r.error_budget.ansatz_residual, 0);
  assert.equal(r.contact.mean, 1);
  assert.equal(r.track_angle, null);
  // The decomposition's rft is the prediction's rft (same swimmer, gait and steps).
  assert.equal(r.decomposition.rft.bl, r.rft.bl);
  // A linear law's directional field is its connection: the directional line integral is the
  // Stokes pair of the curl, equal up to the O(h²) grid error (< 0.1 % at 51 nodes, so < 1 % at 21).
  const d = r.decomposition;
  assert.ok(Math.abs(d.directional.dx - d.linear_curl.dx) < 1e-2 * d.linear_curl.bl, `${d.directional.dx} vs ${d.linear_curl.dx}`);
  assert.equal(d.cost.directions, 2);
  // The circle's family height function integrates to the directional line integral.
  assert.ok(Math.abs(d.family.curl.dx - d.family.line.dx) < 1e-2 * d.family.line.bl, JSON.stringify(d.family));
});

test('curve --vary gives a band per point of the curve', () => {
  const r = json('curve', ...WORM, '--kind', 'amplitude', '--from', '2', '--to', '8', '--samples', '3', '--vary', 'drag_ratio=1.5:2.5:2');
  assert.equal(r.band.points.length, 3);
  for (const p of r.band.points) assert.ok(p.band.geometric.bl.max >= p.band.geometric.bl.min);
});

test('curve --vary withholds the geometric band where a run reads masked nodes, and keeps RFT\'s', () => {
  // Bare sidewinding (the catalogue defaults) on a coarse grid: the larger gaits of the varied
  // runs read nodes where the force balance fails (the curve says so per point, `masked` > 0;
  // if a better solver ever removes them, the last assertion says so). The band there must be
  // null, not a spread over the other runs (that would look narrower than it is), and not a
  // refusal of the whole curve.
  const args = ['--substrate', 'sidewinding', '--grid', '21', '--kind', 'sidewinding', '--from', '2', '--to', '8', '--samples', '4'];
  const ends = ['1.31', '1.69'];
  const r = json('curve', ...args, '--vary', `waves=${ends.join(':')}:2`);
  const runs = ends.map((w) => json('curve', ...args, '--waves', w).series[0].points);
  let withheld = 0;
  r.band.points.forEach((p, k) => {
    const masked = runs.some((pts) => pts[k].masked > 0);
    withheld += masked;
    const g = p.band.geometric.bl;
    if (masked) assert.deepEqual(g, { min: null, median: null, max: null }, `x = ${p.x}`);
    else assert.deepEqual([g.min, g.max], [Math.min(...runs.map((pts) => pts[k].geometric.bl)), Math.max(...runs.map((pts) => pts[k].geometric.bl))]);
    assert.ok(finite(p.band.rft.bl.min) && p.band.rft.bl.max >= p.band.rft.bl.min, `RFT band at x = ${p.x}`);
  });
  assert.ok(withheld > 0 && withheld < r.band.points.length, `some, not all, points withheld: ${withheld}`);
});

test('--units gives the worm\'s displacement in mm per cycle (Table S1: L = 1.1 mm)', () => {
  const r = json('predict', ...WORM, '--units');
  assert.equal(r.physical.unit, 'mm/cycle');
  assert.ok(Math.abs(r.physical.rft - 1.1 * r.rft.bl) < 1e-12);
  assert.equal(json('predict', '--substrate', 'viscous', '--amplitude', '6', '--grid', '11', '--units').physical, null, 'no animal, no length');
});

test('reproduce is a command', () => {
  const r = cli('reproduce', '--help');
  assert.equal(r.code, 0);
  assert.match(r.stdout, /reproduce \[--out DIR\]/);
});
