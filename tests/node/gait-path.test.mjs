// The gait bindings the page draws and sizes its grid with (bindings/geometry.rs
// `gait_path`, `gait_extent`, calling crate/src/shape/gait.rs and shape/extent.rs),
// through the node build of the wasm. Expected values from the gaits' own definitions:
//   offset circle  w = (ρ sin t + x_c, ρ cos t), ρ = r − |x_c|   (extent r, at t = π/2)
//   ellipse        w = c + R(φ)(a sin t, b cos t)
//   polyline       its vertices, in order.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { ROOT } from './helpers.mjs';

const g = createRequire(import.meta.url)(path.join(ROOT, 'pkg-node', 'geophase.js'));
const pairs = (flat) => Array.from({ length: flat.length / 2 }, (_, k) => [flat[2 * k], flat[2 * k + 1]]);
// Round-off of a few operations on numbers of order 10.
const EXACT = 1e-12;

test('an offset circle: points on the circle, from the top, clockwise; extent r', () => {
  const [r, xc] = [6, 1.5];
  const rho = r - xc;
  const path = pairs(g.gait_path({ kind: 'offset', amplitude: r, offset: xc }, 160));
  assert.equal(path.length, 160);
  for (const [w1, w2] of path) assert.ok(Math.abs(Math.hypot(w1 - xc, w2) - rho) < EXACT, `(${w1}, ${w2}) off the circle`);
  assert.ok(Math.abs(path[0][0] - xc) < EXACT && Math.abs(path[0][1] - rho) < EXACT, 't = 0 is the top of the circle');
  assert.ok(path[1][0] > path[0][0], 'it moves towards +w1 from the top: clockwise');
  // 720 phases (maps.rs) include t = π/2, where w1 = ρ + x_c = r.
  assert.ok(Math.abs(g.gait_extent({ kind: 'offset', amplitude: r, offset: xc }) - r) < EXACT);
  assert.ok(Math.abs(g.gait_extent('circle:4') - 4) < EXACT, 'the CLI form too');
});

test('an ellipse: its parametric points; extent the farthest coordinate', () => {
  const e = { kind: 'ellipse', a: 5, b: 3, phi: 0.4, center: [1, -2] };
  const path = pairs(g.gait_path(e, 8));
  path.forEach(([w1, w2], k) => {
    const t = (2 * Math.PI * k) / 8;
    const [x, y] = [e.a * Math.sin(t), e.b * Math.cos(t)];
    assert.ok(Math.abs(w1 - (e.center[0] + Math.cos(e.phi) * x - Math.sin(e.phi) * y)) < EXACT);
    assert.ok(Math.abs(w2 - (e.center[1] + Math.sin(e.phi) * x + Math.cos(e.phi) * y)) < EXACT);
  });
  // max |w1| = |c1| + √(a² cos²φ + b² sin²φ), max |w2| = |c2| + √(a² sin²φ + b² cos²φ); the
  // extent samples 720 phases, so it is below the exact maximum by at most
  // R (1 − cos(π/720)) < 5 × 1e-5 (R ≤ 5, the phase step 2π/720).
  const exact = Math.max(1 + Math.hypot(5 * Math.cos(0.4), 3 * Math.sin(0.4)), 2 + Math.hypot(5 * Math.sin(0.4), 3 * Math.cos(0.4)));
  const got = g.gait_extent(e);
  assert.ok(got <= exact + EXACT && got > exact - 5e-5, `extent ${got}, exact ${exact}`);
});

test('a polyline is its own vertices; extent its largest |coordinate|', () => {
  const points = [[0, 0], [3, 1], [2, -4], [-1, 2]];
  assert.deepEqual(pairs(g.gait_path({ kind: 'polyline', points }, 160)), points);
  assert.equal(g.gait_extent({ kind: 'polyline', points }), 4);
});

test('invalid gaits and sample counts are refused with a message', () => {
  assert.throws(() => g.gait_path({ kind: 'offset', amplitude: 2, offset: 3 }, 160), /offset|amplitude/);
  assert.throws(() => g.gait_path('circle:5', 2), /samples/);
  assert.throws(() => g.gait_extent({ kind: 'nonsense' }), /invalid gait/);
});
