// Species view (www/panels/species.js) and the error decomposition (www/panels/decomposition.js)
// in headless Chromium. Species: one click draws, for each of the
// five presets, a height function and a performance curve (SVG from the wasm figure functions).
// Waits on the panel's state, never on fixed sleeps. Needs `make build`. Run: node --test tests/e2e/
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, startServer } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const TIMEOUT = 300_000;

let server;
let browser;
let page;
const errors = [];

before(async () => {
  server = await startServer(ROOT);
  browser = await launchChromium();
  page = await browser.newPage();
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(server.url);
});

after(async () => {
  await browser?.close();
  server?.child.kill();
});

test('the species view draws five height functions and five curves', { timeout: TIMEOUT }, async () => {
  await page.waitForFunction(() => document.getElementById('species-run') && !document.getElementById('species-run').disabled);
  await page.click('[data-testid=species-run]');
  await page.waitForFunction(() => ['done', 'error'].includes(document.getElementById('species-status').dataset.state), null, { timeout: TIMEOUT, polling: 200 });
  assert.equal(await page.getAttribute('[data-testid=species-status]', 'data-state'), 'done', await page.textContent('[data-testid=errors]').catch(() => ''));
  const count = (id) => page.locator(`[data-testid=${id}] svg`).count();
  assert.equal(await page.locator('[data-testid=species-card]').count(), 5);
  assert.equal(await count('species-height'), 5);
  assert.equal(await count('species-curve'), 5);
  // Every curve has the two model lines and the animal's cross drawn.
  const paths = await page.locator('[data-testid=species-curve] svg').evaluateAll((svgs) => svgs.map((s) => s.querySelectorAll('polyline, path, line').length));
  for (const n of paths) assert.ok(n >= 3, `a curve with ${n} drawn elements`);
  assert.deepEqual(errors, []);
});

test('the decomposition button draws the seven estimates and says which error dominates', { timeout: TIMEOUT }, async () => {
  await page.waitForFunction(() => document.body.dataset.state === 'idle', null, { timeout: TIMEOUT, polling: 200 });
  await page.click('[data-testid=decomposition-run]');
  await page.waitForFunction(() => ['done', 'error'].includes(document.getElementById('decomposition-run').dataset.state), null, { timeout: TIMEOUT, polling: 200 });
  assert.equal(await page.getAttribute('[data-testid=decomposition-run]', 'data-state'), 'done');
  for (const key of ['linear_curl', 'linear_total', 'exp_map', 'directional', 'next_order', 'body_velocity_integral', 'rft']) {
    assert.equal(await page.locator(`[data-testid=decomposition-${key}]`).count(), 1, key);
  }
  assert.match(await page.textContent('[data-testid=decomposition-summary]'), /dominates/);
  assert.deepEqual(errors, []);
});
