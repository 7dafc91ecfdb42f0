// The directional prediction on the page (issue #23): the table's `directional` row, read
// from the directional connection that the pool samples once per model, live while the gait
// is dragged, with the direction and the vector error against direct RFT of every row; and the
// decomposition panel's directional and next-order bars.
//
// Expectations, from theory or an independent computation:
// - viscous (a linear law): the directional connection is the linear one (native test
//   `for_a_viscous_law_the_directional_connection_is_the_linear_one`, 1e-10), so the line
//   integral equals the area integral of dA up to the grid's quadrature (the 1 % of the native
//   `viscous_gait_five_entries_agree_within_one_percent`);
// - granular subsurface: the CLI's `predict --decompose` on the page's grid samples the same
//   field (the bands join bit for bit), so its `directional` is the page's to the JSON round
//   trip, and its `body_velocity_integral` (the force balance solved at every phase, no field)
//   is within 2 % as a vector (the bar of the issue);
// - the direction and the vector error are recomputed here from the cells' own dx, dy.
// Needs `make build`. Run: node --test tests/e2e/directional.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { openPage, startBrowser } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const SETTLE_MS = 600_000;

let session;
let page;
let pageErrors;

/** Every job ended, the directional row ready and direct RFT of the gait in. */
async function settle() {
  await page.waitForFunction(() => {
    const b = document.body.dataset;
    return Number(b.started) > 0 && b.done === b.started && b.state !== 'busy'
      && document.getElementById('dir-row').dataset.state === 'ready'
      && document.getElementById('rft-dx').dataset.value !== '';
  }, null, { timeout: SETTLE_MS, polling: 100 });
  assert.equal(await page.$eval('#errors', (el) => el.textContent), '', 'page shows errors');
}

const value = (id) => page.$eval(`#${id}`, (el) => Number(el.dataset.value));
const row = async (prefix) => ({ dx: await value(`${prefix}-dx`), dy: await value(`${prefix}-dy`), dtheta: await value(`${prefix}-dtheta`) });
const apart = (a, b) => Math.hypot(a.dx - b.dx, a.dy - b.dy);
const length = (a) => Math.hypot(a.dx, a.dy);

/** `predict --decompose` of the circle `spec` on the analysis on screen. */
function cliDecompose(spec) {
  const params = JSON.parse(spec.analysis);
  const args = ['predict', '--decompose', '--amplitude', String(spec.amplitude), '--offset', String(spec.offset ?? 0)];
  for (const [k, v] of Object.entries(params)) args.push(`--${k.replace(/_/g, '-')}`, String(v));
  const r = spawnSync(process.execPath, [path.join(ROOT, 'cli', 'geophase.mjs'), ...args], { encoding: 'utf8', maxBuffer: 1 << 26 });
  assert.equal(r.status, 0, r.stderr);
  return JSON.parse(r.stdout).decomposition;
}

/** The gait on screen and the analysis it was integrated on. */
const shownGait = () => page.evaluate(() => ({
  ...JSON.parse(document.getElementById('height-canvas').dataset.gait),
  analysis: document.body.dataset.analysis,
}));

/** Direction and vector-error cells against the independent formulas on the cells' values. */
async function assertEstimates(prefix) {
  const d = await row(prefix);
  const rft = await row('rft');
  const direction = await value(`${prefix}-direction`);
  assert.ok(Math.abs(direction - (Math.atan2(d.dy, d.dx) * 180) / Math.PI) < 1e-9, `${prefix} direction ${direction}`);
  const vector = await value(`${prefix}-vector`);
  assert.ok(Math.abs(vector - apart(d, rft) / length(rft)) < 1e-12, `${prefix} vector error ${vector}`);
  return vector;
}

before(async () => {
  session = await startBrowser(ROOT);
  ({ page, errors: pageErrors } = await openPage(session, { context: { viewport: { width: 1280, height: 1000 } } }));
  await settle();
});

after(() => session?.close());

test('viscous: the directional prediction is the linear one', async () => {
  assert.equal(await page.$eval('#substrate', (el) => el.value), 'viscous');
  const gm = await row('gm');
  const dir = await row('dir');
  assert.ok(length(gm) > 0.01, `a circle moves: ${JSON.stringify(gm)}`);
  assert.ok(apart(dir, gm) < 0.01 * length(gm), `directional ${JSON.stringify(dir)} vs geometric ${JSON.stringify(gm)}`);
  assert.ok(Math.abs(dir.dtheta - gm.dtheta) < 1e-6, 'a centred circle: no rotation either way');
  await assertEstimates('gm');
  await assertEstimates('dir');
});

test('granular subsurface: the dragged gait\'s directional prediction follows it and matches the body-velocity integral', async () => {
  await page.selectOption('#substrate', 'granular-subsurface');
  await settle();
  const start = await row('dir');
  const box = await page.$eval('#height-canvas', (el) => {
    el.scrollIntoView({ block: 'center' });
    const r = el.getBoundingClientRect();
    return { x: r.left, y: r.top, handles: JSON.parse(el.dataset.handles || '{}') };
  });
  const [cx, cy] = box.handles.centre;
  await page.mouse.move(box.x + cx, box.y + cy);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(box.x + cx + 4 * k, box.y + cy);
  // Still held: the row follows the drag from the sampled field (no solves, no RFT yet).
  await page.waitForFunction((x0) => {
    const v = Number(document.getElementById('dir-dx').dataset.value);
    return Number.isFinite(v) && v !== x0;
  }, start.dx, { timeout: 10_000, polling: 20 });
  const held = await row('dir');
  assert.ok(apart(held, start) > 1e-4 * length(start), `moved: ${JSON.stringify(held)} from ${JSON.stringify(start)}`);
  await page.mouse.up();
  await settle();
  const spec = await shownGait();
  assert.equal(spec.kind, 'offset');
  const dir = await row('dir');
  const d = cliDecompose(spec);
  for (const k of ['dx', 'dy', 'dtheta']) {
    assert.ok(Math.abs(dir[k] - d.directional[k]) < 1e-6, `${k}: page ${dir[k]}, CLI directional ${d.directional[k]}`);
  }
  const bvi = d.body_velocity_integral;
  assert.ok(apart(dir, bvi) < 0.02 * bvi.bl, `directional ${JSON.stringify(dir)} vs ∮ξdt ${JSON.stringify(bvi)}`);
  const dirError = await assertEstimates('dir');
  const gmError = await assertEstimates('gm');
  console.log(`granular subsurface offset:${spec.amplitude},${spec.offset}: directional ${apart(dir, bvi) / bvi.bl * 100}% off ∮ξdt; vs RFT directional ${dirError * 100}%, linear ${gmError * 100}%`);
});

test('the family height function: its area integral over the circle equals the circle\'s directional line integral', async () => {
  // Stokes for the family connection B (crate/src/geometry/family.rs): ∬ curl B = ∮ ξ dt for
  // every circle about the centre, up to the grid's differences of B near the centre, where
  // curl B ~ 1/r; the gap relative to the integral scales with (h/ρ)². The native test
  // `the_family_height_function_integrates_to_the_directional_line_integral` measured at most
  // 3 % on 41 nodes, h/ρ from 0.067 to 0.2: the page's circle must sit in that range.
  const spec = await shownGait();
  assert.equal(spec.kind, 'offset');
  const { range, grid } = JSON.parse(spec.analysis);
  const rho = spec.amplitude - Math.abs(spec.offset);
  const hOverRho = (2 * range) / (grid - 1) / rho;
  assert.ok(hOverRho > 0.067 && hOverRho <= 0.2 * (1 + 1e-9), `h/ρ = ${hOverRho} (grid ${grid}, range ${range}, ρ ${rho})`);
  const before = await page.$eval('#height-label', (el) => el.textContent);
  await page.check('#height-family');
  await page.waitForFunction(() => document.getElementById('height-label').textContent.startsWith('family height function')
    && document.getElementById('family-dx').dataset.value !== '', null, { timeout: 60_000, polling: 50 });
  const label = await page.$eval('#height-label', (el) => el.textContent);
  assert.notEqual(label, before);
  assert.ok(label.includes(`(${Number(spec.offset.toPrecision(3))}, 0)`), `about the gait's centre: ${label}`);
  const area = await row('family');
  const line = await row('dir');
  const scale = Math.max(length(line), Math.abs(line.dtheta));
  const gap = Math.max(...['dx', 'dy', 'dtheta'].map((k) => Math.abs(area[k] - line[k]))) / scale;
  console.log(`family height function, h/ρ = ${hOverRho.toFixed(3)}: area ${JSON.stringify(area)}, line ${JSON.stringify(line)}, gap ${(100 * gap).toFixed(2)} %`);
  assert.ok(gap < 0.03, `gap ${gap}`);
  assert.match(await page.$eval('#family-note', (el) => el.textContent), /a circle of the family/);
  await page.uncheck('#height-family');
  await page.waitForFunction(() => !document.getElementById('height-label').textContent.startsWith('family'), null, { timeout: 60_000, polling: 50 });
  assert.ok(await page.$eval('#family-numbers', (el) => el.hidden));
});

test('the decomposition panel shows the directional and next-order bars with direction and vector error', async () => {
  await page.click('#decomposition-run');
  await page.waitForFunction(() => document.getElementById('decomposition-run').dataset.state === 'done', null, { timeout: SETTLE_MS, polling: 100 });
  const bars = await page.$$eval('#decomposition-bars .decomposition-row', (rows) => rows.map((r) => {
    const v = r.querySelector('.decomposition-vector');
    return { key: r.dataset.testid.replace('decomposition-', ''), direction: Number(v.dataset.direction), vector: Number(v.dataset.vectorError) };
  }));
  const keys = bars.map((b) => b.key);
  for (const k of ['directional', 'next_order', 'body_velocity_integral', 'linear_curl']) assert.ok(keys.includes(k), `${k} in ${keys}`);
  for (const b of bars) assert.ok(Number.isFinite(b.direction) && Number.isFinite(b.vector), JSON.stringify(b));
  const help = await page.$$eval('#decomposition-bars .help-text', (els) => els.length);
  assert.equal(help, bars.length, 'one explanation per bar');
  assert.deepEqual(pageErrors, []);
});
