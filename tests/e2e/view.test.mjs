// End-to-end test of the view layer in headless Chromium (playwright-core):
// the new plots draw for the built-in example and the worm file, every export kind downloads
// contents that match the numbers shown, the view survives a reload and a copied link, and
// the body animation advances and ends where the direct RFT table says. Saves the README's
// screenshots view-default.png, view-worm.png and view-animation.png (see docImage).
// Needs `make build`. Run: node --test tests/e2e/view.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { docImage, launchChromium, startServer } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const WORMPOSE = path.join(ROOT, '..', 'shared', 'data', 'wormpose_sample_skeletons', 'skeletons_long.csv');
const DPR = 2;
const SETTLE_MS = 240_000;
// Panel -> its canvases. The panels compute and draw when scrolled into view.
const NEW_PLOTS = {
  'shape-panel': ['variance-canvas', 'covariance-canvas', 'density-canvas'],
  'curves-panel': ['turning-canvas', 'sidewinding-canvas'],
  'optimum-panel': ['optimum-canvas'],
  'animation-panel': ['body-canvas'],
};

let server;
let url;
let browser;
let context;
let page;
const pageErrors = [];

async function newPage(ctx) {
  const p = await ctx.newPage();
  p.on('pageerror', (e) => pageErrors.push(String(e)));
  return p;
}

/** Wait until every job has ended and the page shows no error. */
async function settle(p = page) {
  await p.waitForFunction(() => {
    const b = document.body.dataset;
    return Number(b.started) > 0 && b.done === b.started && (b.state === 'idle' || b.state === 'error');
  }, null, { timeout: SETTLE_MS, polling: 100 });
  const errors = await p.$eval('#errors', (el) => el.textContent);
  assert.equal(await p.evaluate(() => document.body.dataset.state), 'idle', `page shows errors: ${errors}`);
}

/** Waits for the status to settle after an action that starts jobs. */
async function act(fn, p = page) {
  const before = await p.evaluate(() => Number(document.body.dataset.started));
  await fn();
  await p.waitForFunction((n) => Number(document.body.dataset.started) > n, before, { timeout: SETTLE_MS });
  await settle(p);
}

const drawCounts = (p = page) => p.evaluate(() => Object.fromEntries(
  [...document.querySelectorAll('canvas')].map((c) => [c.id, Number(c.dataset.drawn ?? 0)])));

/** Scrolls `panel` into view and waits until its canvases are drawn after `since` (counts). */
async function reveal(panel, since = {}, p = page) {
  await p.$eval(`#${panel}`, (el) => el.scrollIntoView());
  await p.waitForFunction(([ids, before]) => ids.every((id) => Number(document.getElementById(id).dataset.drawn ?? 0) > (before[id] ?? 0)),
    [NEW_PLOTS[panel], since], { timeout: SETTLE_MS, polling: 100 });
  await settle(p);
}

const value = (id, p = page) => p.$eval(`#${id}`, (el) => Number(el.dataset.value));

async function assertDrawn(id) {
  const r = await page.evaluate((canvasId) => {
    const c = document.getElementById(canvasId);
    const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let inked = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - 255) + Math.abs(data[i + 1] - 255) + Math.abs(data[i + 2] - 255) > 24) inked++;
    }
    return { inked, total: c.width * c.height, width: c.width };
  }, id);
  assert.ok(r.width > 100, `${id} has a size`);
  assert.ok(r.inked > 0.02 * r.total, `${id} has drawn pixels: ${r.inked} of ${r.total}`);
}

/** Clicks an export control and returns the downloaded file's contents (Buffer). */
async function download(testid) {
  const [d] = await Promise.all([page.waitForEvent('download'), page.click(`[data-testid="${testid}"]`)]);
  const file = await d.path();
  return fs.readFileSync(file);
}

/** CSV text → {meta, header, rows} (numbers parsed). */
function parseCsv(text) {
  const lines = text.trim().split('\n');
  const meta = lines.filter((l) => l.startsWith('# '));
  const body = lines.filter((l) => !l.startsWith('# '));
  const header = body[0].split(',');
  const rows = body.slice(1).map((l) => l.split(',').map(Number));
  return { meta, header, rows };
}

before(async () => {
  ({ child: server, url } = await startServer(ROOT));
  browser = await launchChromium();
  context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: DPR, acceptDownloads: true });
  page = await newPage(context);
});

after(async () => {
  await browser?.close();
  server?.kill();
});

test('the default example draws every new plot', async () => {
  await page.goto(url);
  await settle();
  for (const [panel, ids] of Object.entries(NEW_PLOTS)) {
    await reveal(panel);
    for (const id of ids) await assertDrawn(id);
  }
  await page.screenshot({ path: docImage(ROOT, 'view-default.png'), fullPage: true });
});

test('exports match the numbers shown', async () => {
  // PNG: the canvas's own pixels (device resolution).
  const png = await download('export-height-png');
  const canvas = await page.$eval('#height-canvas', (c) => [c.width, c.height]);
  assert.equal(png.toString('ascii', 1, 4), 'PNG');
  assert.deepEqual([png.readUInt32BE(16), png.readUInt32BE(20)], canvas, 'PNG size = canvas pixels');
  // SVG: the same plot as vectors, at the CSS size.
  const svg = (await download('export-density-svg')).toString();
  assert.match(svg, /^<svg[^>]*width="\d+"/);
  assert.ok((svg.match(/<rect/g) ?? []).length > 100, 'density cells are in the SVG');
  // CSV of the variance: the shown fraction of mode 1.
  const variance = parseCsv((await download('export-variance-csv')).toString());
  assert.deepEqual(variance.header, ['mode', 'variance_fraction', 'cumulative']);
  assert.equal(variance.rows[0][1], await value('variance-1'));
  // CSV and JSON of the performance panel: the direct RFT Δx of the table.
  const perf = parseCsv((await download('export-performance-csv')).toString());
  assert.equal(perf.rows[0][perf.header.indexOf('rft_dx')], await value('rft-dx'));
  const perfJson = JSON.parse(await download('export-performance-json'));
  assert.equal(perfJson.prediction.rft.dx, await value('rft-dx'));
  assert.equal(perfJson.prediction.solver.failures, 0);
  assert.equal(perfJson.params.substrate, 'viscous');
  assert.ok(perfJson.version);
  // JSON of the optimiser and the animation: their shown values and their parameters.
  const opt = JSON.parse(await download('export-optimum-json'));
  assert.equal(opt.optimum.value, await value('optimum-value'));
  assert.equal(opt.params.objective, 'x');
  const anim = JSON.parse(await download('export-animation-json'));
  assert.equal(anim.net.dx, await value('anim-dx'));
  assert.equal(anim.positions.length, (anim.steps + 1) * anim.nodes * 2);
  const animCsv = parseCsv((await download('export-animation-csv')).toString());
  assert.equal(animCsv.rows.length, (anim.steps + 1) * anim.nodes);
});

test('the animation advances and ends at the direct RFT displacement', async () => {
  const step0 = await page.evaluate(() => Number(document.body.dataset.animStep));
  await page.click('[data-testid="anim-play"]');
  await page.waitForFunction((s) => Number(document.body.dataset.animStep) > s + 5, step0, { timeout: 30_000 });
  await page.click('[data-testid="anim-play"]');
  // Same integrator and steps per cycle as predict in frame mean: equal to rounding.
  assert.ok(Math.abs((await value('anim-dx')) - (await value('rft-dx'))) < 1e-12);
  assert.ok(Math.abs((await value('anim-dy')) - (await value('rft-dy'))) < 1e-12);
  assert.ok(Math.abs((await value('anim-dtheta')) - (await value('rft-dtheta'))) < 1e-12);
  await page.$eval('#animation-panel', (el) => el.scrollIntoView());
  await page.screenshot({ path: docImage(ROOT, 'view-animation.png') });
});

test('in frame mpc the animation ends at the mpc table Δ (conjugated by β), not the mean frame\'s', async () => {
  // An offset circle: β_θ(α₀) ≠ 0 there (a centred circle starts on the symmetry axis, where
  // β_θ = 0 and the mpc Δ is the mean frame's), so the mpc net pose is the mean one rotated.
  await act(() => page.fill('#offset', '2').then(() => page.$eval('#offset', (el) => el.dispatchEvent(new Event('change', { bubbles: true })))));
  // Panels compute only in view: bring the animation back after the controls scrolled away.
  const showAnimation = () => page.$eval('#animation-panel', (el) => el.scrollIntoView());
  await showAnimation();
  await page.waitForFunction(() => {
    const v = (id) => Number(document.getElementById(id).dataset.value);
    return ['dx', 'dy'].every((k) => Math.abs(v(`anim-${k}`) - v(`rft-${k}`)) < 1e-12);
  }, null, { timeout: SETTLE_MS, polling: 100 });
  const mean = { dx: await value('anim-dx'), dy: await value('anim-dy') };
  await act(() => page.selectOption('#frame', 'mpc'));
  await showAnimation();
  // The animation re-runs for the new model and is put in the analysis' mpc frame.
  await page.waitForFunction(() => {
    const v = (id) => Number(document.getElementById(id).dataset.value);
    return ['dx', 'dy', 'dtheta'].every((k) => Math.abs(v(`anim-${k}`) - v(`rft-${k}`)) < 1e-9);
  }, null, { timeout: SETTLE_MS, polling: 100 });
  const mpc = { dx: await value('anim-dx'), dy: await value('anim-dy') };
  assert.ok(Math.hypot(mpc.dx - mean.dx, mpc.dy - mean.dy) > 1e-6, `the frames differ: ${JSON.stringify({ mean, mpc })}`);
  await act(() => page.selectOption('#frame', 'mean'));
  await act(() => page.fill('#offset', '0').then(() => page.$eval('#offset', (el) => el.dispatchEvent(new Event('change', { bubbles: true })))));
});

test('a reload keeps the view, and a copied link reproduces its numbers', async () => {
  const c0 = await drawCounts();
  await act(() => page.fill('#amplitude', '5').then(() => page.$eval('#amplitude', (el) => el.dispatchEvent(new Event('change', { bubbles: true })))));
  await reveal('optimum-panel', c0);
  const c1 = await drawCounts();
  await act(() => page.selectOption('#objective', 'theta'));
  await reveal('optimum-panel', c1);
  const rft = await value('rft-dx');
  const optimumValue = await value('optimum-value');
  await page.waitForFunction(() => location.hash.includes('theta'));
  await page.reload();
  await settle();
  await reveal('optimum-panel');
  assert.equal(await page.$eval('#amplitude', (el) => el.value), '5');
  assert.equal(await page.$eval('#objective', (el) => el.value), 'theta');
  assert.equal(await value('rft-dx'), rft);
  const link = page.url();
  const fresh = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const other = await newPage(fresh);
  await other.goto(link);
  await settle(other);
  await reveal('optimum-panel', {}, other);
  assert.equal(await value('rft-dx', other), rft);
  assert.equal(await value('optimum-value', other), optimumValue);
  assert.equal(await value('variance-1', other), await value('variance-1'));
  await fresh.close();
});

test('the worm file draws every shape-space plot and says whether it is kept', async () => {
  const before = await drawCounts();
  await act(() => page.setInputFiles('#file-input', WORMPOSE));
  await reveal('shape-panel', before);
  for (const id of NEW_PLOTS['shape-panel']) await assertDrawn(id);
  assert.match(await page.$eval('#state-note', (el) => el.textContent), /skeletons_long\.csv: (kept|too large)/);
  const density = JSON.parse(await download('export-density-json'));
  assert.equal(density.variance_fraction[0], await value('variance-1'));
  await page.$eval('#data-panel', (el) => el.scrollIntoView());
  await page.screenshot({ path: docImage(ROOT, 'view-worm.png'), fullPage: true });
  assert.deepEqual(pageErrors, []);
});
