// The live lab in headless Chromium (playwright-core): gait handles, progress and cancel,
// main-thread responsiveness, and the pooled grid against the serial one.
//
// Reference values come from the CLI (the node build of the same wasm) on the page's own
// analysis parameters (<body data-analysis>, the JSON of {..model, range, grid}), so the
// page's Δx, Δy, Δθ must equal `gait-integral`'s `curl` for the gait it shows
// (<canvas data-gait>): both integrate dA over the same gait on the same grid, so only the
// JSON round trip of the gait's numbers separates them (1e-6 is far above that).
// Needs `make build`. Run: node --test tests/e2e/lab.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, startServer } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const SETTLE_MS = 240_000;
const TOL = 1e-6;

let server;
let browser;
let page;
const pageErrors = [];

/** Wait until every started job has ended (status.js counters on <body>). */
async function settle() {
  await page.waitForFunction(() => {
    const b = document.body.dataset;
    return Number(b.started) > 0 && b.done === b.started && b.state !== 'busy';
  }, null, { timeout: SETTLE_MS, polling: 100 });
  const errors = await page.$eval('#errors', (el) => el.textContent);
  assert.equal(errors, '', 'page shows errors');
}

const value = (id) => page.$eval(`#${id}`, (el) => Number(el.dataset.value));
const shown = async () => ({ dx: await value('gm-dx'), dy: await value('gm-dy'), dtheta: await value('gm-dtheta') });

/** The current-gait mark of the performance plot once it is a circle's (`circle` true: with
 *  an amplitude) or another gait's (no amplitude); redrawn at the next animation frame. */
async function performanceMark(circle) {
  await page.waitForFunction((want) => {
    const g = JSON.parse(document.getElementById('performance-canvas').dataset.gait ?? 'null');
    return g !== null && (g.amplitude !== null) === want;
  }, circle, { timeout: SETTLE_MS, polling: 50 });
  return page.$eval('#performance-canvas', (el) => JSON.parse(el.dataset.gait));
}

/** Pixels of the current-gait colour (PALETTE[2], rgb(44, 160, 44)) on the performance canvas. */
const markPixels = () => page.$eval('#performance-canvas', (c) => {
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let k = 0; k < d.length; k += 4) if (Math.abs(d[k] - 44) < 12 && Math.abs(d[k + 1] - 160) < 12 && Math.abs(d[k + 2] - 44) < 12) n++;
  return n;
});

/** The analysis parameters on screen (<body data-analysis>). A gait mode or circle change
 *  re-samples when the gait's sweep reaches past the grid, so each test reads them afresh. */
const analysisShown = () => page.evaluate(() => document.body.dataset.analysis);

/** gait-integral's curl for a --gait argument on the analysis on screen (or `analysis`). */
async function cliCurl(gait, analysis) {
  const params = JSON.parse(analysis ?? await analysisShown());
  const args = ['gait-integral', '--gait', gait];
  for (const [k, v] of Object.entries(params)) args.push(`--${k.replace(/_/g, '-')}`, String(v));
  const r = spawnSync(process.execPath, [path.join(ROOT, 'cli', 'geophase.mjs'), ...args], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  return JSON.parse(r.stdout).curl;
}

function assertClose(got, want, what) {
  for (const k of ['dx', 'dy', 'dtheta']) {
    assert.ok(Math.abs(got[k] - want[k]) <= TOL, `${what} ${k}: page ${got[k]}, CLI ${want[k]}`);
  }
}

async function change(id, v) {
  await page.$eval(`#${id}`, (el, val) => {
    el.value = val;
    el.dispatchEvent(new Event('change', { bubbles: true }));
  }, String(v));
}

async function canvasBox() {
  const box = await page.$eval('#height-canvas', (el) => {
    el.scrollIntoView({ block: 'center' }); // the mouse reaches only what is on screen
    const r = el.getBoundingClientRect();
    return { x: r.left, y: r.top, plot: JSON.parse(el.dataset.plot), handles: JSON.parse(el.dataset.handles || '{}') };
  });
  return box;
}

before(async () => {
  server = await startServer(ROOT);
  browser = await launchChromium();
  page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(server.url);
  await settle();
  // n = 1.5 waves: an offset along w1 turns the body (for n = 1 only y_c does, by symmetry).
  await change('waves', 1.5);
  await settle();
});

after(async () => {
  await browser?.close();
  server?.child.kill();
});

test('dragging the gait centre: Δθ goes from ≈0 to the turning value of gait-integral offset:r,xc', async () => {
  const start = await shown();
  // A centred circle is symmetric under w1 → −w1: no net rotation (round-off only).
  assert.ok(Math.abs(start.dtheta) < 1e-9, `centred Δθ ${start.dtheta}`);
  const box = await canvasBox();
  const [cx, cy] = box.handles.centre;
  await page.mouse.move(box.x + cx, box.y + cy);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(box.x + cx + 4 * k, box.y + cy);
  await page.mouse.up();
  await settle();
  const spec = JSON.parse(await page.$eval('#height-canvas', (el) => el.dataset.gait));
  assert.equal(spec.kind, 'offset', 'a horizontal drag keeps y_c = 0: the offset circle');
  assert.ok(spec.offset > 1, `centre moved to x_c = ${spec.offset}`);
  const got = await shown();
  const want = await cliCurl(`offset:${spec.amplitude},${spec.offset}`);
  assertClose(got, want, 'dragged centre');
  assert.ok(Math.abs(got.dtheta) > 0.01, `an offset gait turns: Δθ ${got.dtheta}`);
  assert.equal(await page.$eval('#offset', (el) => Number(el.value)), spec.offset, 'the offset control follows');
  // The performance plot marks the dragged gait: at its amplitude, at the Δx shown.
  const mark = await performanceMark(true);
  assert.deepEqual(mark, { amplitude: spec.amplitude, value: got.dx });
  assert.ok(await markPixels() > 20, 'the green triangle of the current gait is drawn');
});

test('a drawn closed path: the prediction equals gait-integral with the same polyline file', async () => {
  await change('gait-mode', 'draw');
  const box = await canvasBox();
  const p = box.plot;
  const [mx, my] = [box.x + p.left + p.width / 2, box.y + p.top + p.height / 2];
  await page.mouse.move(mx + 60, my);
  await page.mouse.down();
  for (let k = 1; k <= 24; k++) {
    const t = (2 * Math.PI * k) / 24;
    await page.mouse.move(mx + 60 * Math.cos(t) + 15 * Math.sin(2 * t), my - 45 * Math.sin(t));
  }
  await page.mouse.up();
  await settle();
  const spec = JSON.parse(await page.$eval('#height-canvas', (el) => el.dataset.gait));
  assert.equal(spec.kind, 'polyline');
  assert.ok(spec.points.length >= 12, `${spec.points.length} points drawn`);
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-lab-')), 'drawn.txt');
  fs.writeFileSync(file, spec.points.map(([a, b]) => `${a} ${b}`).join('\n') + '\n');
  assertClose(await shown(), await cliCurl(file), 'drawn path');
  // Not a circle: the mark is a line at its value, with no amplitude.
  const mark = await performanceMark(false);
  assert.equal(mark.value, (await shown()).dx);
  await change('gait-mode', 'circle');
  await settle();
});

test('the observed path: the data\'s cycle-averaged (w1, w2) loop, integrated like gait-integral does', async () => {
  await change('gait-mode', 'observed');
  await settle();
  const spec = JSON.parse(await page.$eval('#height-canvas', (el) => el.dataset.gait));
  assert.equal(spec.kind, 'polyline');
  assert.equal(spec.points.length, 64, 'one point per phase bin (observed.js PHASES)');
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-lab-')), 'observed.txt');
  fs.writeFileSync(file, spec.points.map(([a, b]) => `${a} ${b}`).join('\n') + '\n');
  assertClose(await shown(), await cliCurl(file), 'observed path');
  await change('gait-mode', 'circle');
  await settle();
});

test('granular update: the progress bar advances by rows, and cancel leaves the previous result', async () => {
  const before = { dx: await value('gm-dx'), grid: await page.$eval('#height-grid', (el) => el.textContent), analysis: await analysisShown() };
  await page.evaluate(() => {
    window.progressSeen = [];
    const el = document.getElementById('progress');
    new MutationObserver(() => window.progressSeen.push([Number(el.dataset.done), Number(el.dataset.total)]))
      .observe(el, { attributes: true, attributeFilter: ['data-done'] });
  });
  // 151 rows (not the default 21): the cancel must land while rows are still being sampled,
  // and a 41-row grid (0.1 s of work since the SIMD build) can be done before the click lands.
  await page.evaluate(() => {
    document.getElementById('substrate').value = 'granular-subsurface';
    document.getElementById('substrate').dispatchEvent(new Event('change', { bubbles: true }));
    document.getElementById('grid').value = '151';
    document.getElementById('grid').dispatchEvent(new Event('change', { bubbles: true }));
  });
  await page.waitForFunction(() => window.progressSeen.some(([d, t]) => d > 0 && d < t), null, { timeout: SETTLE_MS, polling: 20 });
  await page.click('#cancel');
  await settle();
  const seen = await page.evaluate(() => window.progressSeen);
  const partial = seen.filter(([d, t]) => d > 0 && d < t);
  assert.ok(partial.length >= 1, `progress between 0 and all rows: ${JSON.stringify(seen)}`);
  for (let k = 1; k < partial.length; k++) assert.ok(partial[k][0] >= partial[k - 1][0], 'rows done never go back');
  assert.equal(await value('gm-dx'), before.dx, 'the previous prediction stays');
  assert.equal(await page.$eval('#height-grid', (el) => el.textContent), before.grid, 'the previous height map stays');
  assert.equal(await analysisShown(), before.analysis, 'the analysis on screen is the old one');
});

// The longest main-thread task of this update is measured by scripts/bench-page.mjs
// (bench/PAGE.md), not asserted here: a loaded machine would fail any fixed bound. What the
// update computed is: the gait's Δ on the new 21 × 21 granular field is gait-integral's.
test('a whole granular update lands on the 21 × 21 grid, with the CLI\'s numbers', async () => {
  await change('grid', 21);
  await settle();
  const analysis = await page.evaluate(() => document.body.dataset.analysis);
  assert.equal(JSON.parse(analysis).substrate, 'granular-subsurface');
  assert.equal(JSON.parse(analysis).grid, 21);
  assert.equal(await page.$eval('#height-grid', (el) => el.textContent.includes('21')), true);
  const spec = JSON.parse(await page.$eval('#height-canvas', (el) => el.dataset.gait));
  assert.equal(spec.kind, 'offset');
  assertClose(await shown(), await cliCurl(`offset:${spec.amplitude},${spec.offset}`, analysis), 'granular update');
});

test('bare sidewinding: the ambiguity search runs in the pool and finds the CLI\'s nodes', async () => {
  // 1.5 waves on the page's 21 × 21 grid: the flood's cold solves go to the workers in rounds
  // (www/assemble.js); the nodes found must be those of the CLI's serial `height` on the same
  // analysis parameters, and the page must say so.
  await change('substrate', 'sidewinding');
  await settle();
  const params = JSON.parse(await page.evaluate(() => document.body.dataset.analysis));
  assert.equal(params.substrate, 'sidewinding');
  const args = ['height'];
  for (const [k, v] of Object.entries(params)) args.push(`--${k.replace(/_/g, '-')}`, String(v));
  const r = spawnSync(process.execPath, [path.join(ROOT, 'cli', 'geophase.mjs'), ...args], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  const want = JSON.parse(r.stdout).ambiguous_nodes.length;
  assert.ok(want > 0, 'this model has ambiguous nodes');
  assert.equal(Number(await page.evaluate(() => document.body.dataset.ambiguous)), want);
  assert.match(await page.$eval('#warnings', (el) => el.textContent), new RegExp(`${want} grid nodes are ambiguous`));
});

test('the pooled grid equals the serial grid bit for bit in Chromium', async () => {
  const same = await page.evaluate(async () => {
    const gp = await import('./pkg/geophase.js');
    const params = { substrate: 'granular-subsurface', range: 6, grid: 7 };
    // No handedness: the sampled rows are 3..7, rows 0..3 their mirror images.
    const bands = [[5, 7], [3, 5]].map(([s, e]) => gp.connection_rows(params, s, e));
    const pooled = new gp.Analysis(params, bands).maps();
    const serial = gp.height(params);
    return ['x', 'y', 'theta', 'residual'].every((k) => pooled[k].every((v, i) => Object.is(v, serial[k][i])));
  });
  assert.equal(same, true);
  assert.deepEqual(pageErrors, []);
});
