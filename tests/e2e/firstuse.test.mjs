// The page as a first-time user meets it: every message belongs to the action that raised it
// and clears when superseded; an input outside the engine's range says so beside itself, with
// no console error; the inputs' limits are the catalogue's; a cancelled run says so; numbers
// below the solver tolerance read "≈ 0"; a gait on failed nodes shows its masked share; the
// data sets the model (the template's waves n, an animal's example its preset); the head frame
// is warned about. Serves www/ like page.test.mjs. Needs `make build`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { launchChromium, settled, startServer } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const WORMPOSE = path.join(ROOT, '..', 'shared', 'data', 'wormpose_sample_skeletons', 'skeletons_long.csv');
const TMP = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-firstuse-'));
const SETTLE_MS = 180_000;
// The engine's catalogue and presets (the node build of the same wasm): the expected limits.
const GP = createRequire(import.meta.url)(path.join(ROOT, 'pkg-node', 'geophase.js'));
const CATALOGUE = GP.substrates();
const PRESETS = GP.presets();

let server;
let browser;
let page;
const consoleErrors = [];
const pageErrors = [];

const settle = () => settled(page, SETTLE_MS);
const text = (id) => page.$eval(`#${id}`, (el) => el.textContent);
const errors = () => text('errors');
const started = () => page.evaluate(() => Number(document.body.dataset.started));

/** Sets input `id` to `v` as typing and leaving the field does, then waits for the page. */
async function change(id, v) {
  const n = await started();
  await page.$eval(`#${id}`, (el, value) => {
    el.value = value;
    el.dispatchEvent(new Event('change', { bubbles: true }));
  }, String(v));
  await page.waitForFunction((m) => Number(document.body.dataset.started) > m, n, { timeout: SETTLE_MS });
  return settle();
}

before(async () => {
  let url;
  ({ child: server, url } = await startServer(ROOT));
  browser = await launchChromium();
  page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  await page.goto(url);
  const s = await settle();
  assert.equal(s.state, 'idle', s.errors);
});

after(async () => {
  await browser?.close();
  server?.kill();
  fs.rmSync(TMP, { recursive: true, force: true });
});

test('the inputs take their limits from the catalogue', async () => {
  const waves = CATALOGUE.body.find((p) => p.key === 'waves');
  assert.deepEqual(await page.$eval('#grid', (el) => [el.min, el.max, el.step]),
    [String(CATALOGUE.grid.min), String(CATALOGUE.grid.max), '1']);
  assert.deepEqual(await page.$eval('#waves', (el) => [el.min, el.max]), [String(waves.min), String(waves.max)]);
  const drag = CATALOGUE.substrates.find((s) => s.name === 'viscous').params[0];
  assert.deepEqual(await page.$eval(`#${drag.key.replace(/_/g, '-')}`, (el) => [el.min, el.max]), [String(drag.min), String(drag.max)]);
});

test('an out-of-range grid or n = 0 says so beside the input, with no console error, and clears when fixed', async () => {
  const over = CATALOGUE.grid.max + 1;
  let s = await change('grid', over);
  assert.equal(s.state, 'error');
  assert.match(await text('grid-error'), new RegExp(`≤ ${CATALOGUE.grid.max} \\(got ${over}\\)`));
  assert.match(await errors(), /^analysis: grid: must be/);
  s = await change('grid', 31);
  assert.equal(s.state, 'idle', s.errors);
  assert.equal(await page.$('#grid-error'), null, 'the inline message is gone');
  // waves > 0 in the catalogue (min_exclusive): 0 is refused by the page, as by the engine.
  s = await change('waves', 0);
  assert.equal(s.state, 'error');
  assert.match(await text('waves-error'), /must be > 0/);
  s = await change('waves', 1);
  assert.equal(s.state, 'idle', s.errors);
  assert.equal(await errors(), '');
  assert.deepEqual(pageErrors, []);
  assert.deepEqual(consoleErrors, []);
});

test('hostile values in every input raise no page error, and a good value clears the message', async () => {
  // 100000 is beyond what the sweep accepts (amplitudes 1..T, at most 1000 points): the refusal
  // must be the analysis' own message, gone once the amplitude is back.
  for (const [id, good] of [['amplitude', 6], ['offset', 0], ['waves', 1], ['grid', 41], ['drag-ratio', 1.5]]) {
    for (const v of ['', 'abc', '1e400', '-1', '1e-320', '100000']) {
      await page.$eval(`#${id}`, (el, val) => {
        el.value = val;
        el.dispatchEvent(new Event('change', { bubbles: true }));
      }, v);
      await settle();
    }
    const s = await change(id, good);
    assert.equal(s.state, 'idle', `${id} back to ${good}: ${s.errors}`);
  }
  assert.deepEqual(pageErrors, []);
  assert.deepEqual(consoleErrors, []);
});

test('a refused file\'s error clears when the built-in example is loaded', async () => {
  const file = path.join(TMP, 'random50.csv');
  // Bytes 0..255 repeated: NULs and control bytes, which the core's sniffing calls binary.
  fs.writeFileSync(file, Buffer.from(Array.from({ length: 4096 }, (_, i) => (i * 37) % 256)));
  await page.setInputFiles('#file-input', file);
  await page.waitForFunction(() => /random50\.csv/.test(document.getElementById('errors').textContent), null, { timeout: SETTLE_MS });
  const n = await started();
  await page.click('#use-example');
  await page.waitForFunction((m) => Number(document.body.dataset.started) > m, n, { timeout: SETTLE_MS });
  const s = await settle();
  assert.equal(s.state, 'idle', `after the example: ${s.errors}`);
  assert.equal(await errors(), '');
  assert.equal(await text('data-source'), 'built-in example');
});

test('round-off reads "≈ 0" on screen and keeps its raw value', async (t) => {
  // A centred circle on a viscous body: dy and dθ are zero by symmetry, round-off in the sum.
  const raw = await page.$eval('#gm-dy', (el) => Number(el.dataset.value));
  t.diagnostic(`geometric dy ${raw}`);
  assert.ok(Math.abs(raw) < CATALOGUE.tolerance, `|dy| = ${raw} below the tolerance`);
  if (raw !== 0) assert.equal(await text('gm-dy'), '≈ 0');
  else assert.equal(await text('gm-dy'), '0');
});

test('a cancelled run says so on screen until the next action', async () => {
  const n = await started();
  await page.$eval('#grid', (el) => {
    el.value = '401';
    el.dispatchEvent(new Event('change', { bubbles: true }));
  });
  await page.waitForFunction((m) => Number(document.body.dataset.started) > m && document.body.dataset.state === 'busy', n, { timeout: SETTLE_MS });
  await page.click('#cancel');
  const s = await settle();
  assert.equal(s.state, 'idle', s.errors);
  assert.match(await text('status'), /^cancelled: /);
  assert.equal(await page.$eval('#status', (el) => el.dataset.state), 'cancelled');
  await change('grid', 21);
  assert.match(await text('status'), /^ready/);
  assert.deepEqual(pageErrors, []);
  assert.deepEqual(consoleErrors, []);
});

test('the head frame is warned about, with its reason', async () => {
  await change('frame', 'head');
  assert.match(await text('warnings'), /head frame: .*swings with the head/);
  await change('frame', 'mean');
  assert.doesNotMatch(await text('warnings'), /head frame/);
});

test('use this template sets waves n, amplitude and offset, and says so', async (t) => {
  if (!fs.existsSync(WORMPOSE)) {
    t.skip(`no ${WORMPOSE}`);
    return;
  }
  const r = spawnSync(process.execPath, [path.join(ROOT, 'cli', 'geophase.mjs'), 'pca', WORMPOSE, '--modes', '2'], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  const waves = Number(JSON.parse(r.stdout).fit[0].waves.toFixed(2));
  let n = await started();
  await page.setInputFiles('#file-input', WORMPOSE);
  await page.waitForFunction((m) => Number(document.body.dataset.started) > m, n, { timeout: SETTLE_MS });
  await settle();
  await page.waitForFunction(() => !document.getElementById('use-template').disabled, null, { timeout: SETTLE_MS });
  const want = await page.$eval('#use-template', (el) => ({ amplitude: el.dataset.amplitude, offset: el.dataset.offset }));
  n = await started();
  await page.click('#use-template');
  await page.waitForFunction((m) => Number(document.body.dataset.started) > m, n, { timeout: SETTLE_MS });
  const s = await settle();
  assert.equal(s.state, 'idle', s.errors);
  assert.equal(Number(await page.$eval('#waves', (el) => el.value)), waves, 'waves n from mode 1\'s sine fit');
  assert.equal(await page.$eval('#amplitude', (el) => el.value), want.amplitude);
  assert.equal(await page.$eval('#offset', (el) => el.value), want.offset);
  assert.match(await text('template-set'), new RegExp(`waves n = ${waves}.*amplitude\\) = ${want.amplitude}.*offset x_c = ${want.offset}`));
  assert.equal(JSON.parse(await page.evaluate(() => document.body.dataset.analysis)).waves, waves);
});

test('an animal\'s example sets its preset', async () => {
  const sidewinder = PRESETS.find((p) => p.name === 'sidewinder');
  const n = await started();
  await page.selectOption('#example-preset', 'sidewinder');
  await page.waitForFunction((m) => Number(document.body.dataset.started) > m, n, { timeout: SETTLE_MS });
  const s = await settle();
  assert.equal(s.state, 'idle', s.errors);
  assert.equal(await page.$eval('#preset', (el) => el.value), 'sidewinder');
  assert.equal(await page.$eval('#substrate', (el) => el.value), sidewinder.params.substrate);
  assert.equal(Number(await page.$eval('#waves', (el) => el.value)), sidewinder.waves);
  assert.equal(await text('data-source'), 'example: sidewinder');
});

test('a gait on failed nodes shows the engine\'s answer with its masked share', async (t) => {
  // Bare sidewinding at its defaults (the page's 21 × 21 grid, amplitude 6): the gait's area
  // touches grid nodes where the force balance failed. The geometric cells carry the share,
  // beside the engine's value from the sound part (marked †) or as the reason it is withheld.
  await page.selectOption('#preset', '');
  await change('substrate', 'sidewinding');
  await change('waves', 1);
  await change('offset', 0);
  await change('amplitude', 6);
  const masked = Number(await page.$eval('#gm-dx', (el) => el.dataset.masked || 0));
  const cell = await text('gm-dx');
  const note = await text('predict-masked');
  t.diagnostic(`masked share ${masked}: "${cell}"; ${note}`);
  assert.ok(masked > 0, 'bare sidewinding at its defaults reads failed nodes');
  assert.match(note, /%.*failed nodes/);
  const value = await page.$eval('#gm-dx', (el) => el.dataset.value);
  if (value === '') assert.match(cell, /^withheld \(.+ % masked\)$/);
  else assert.match(cell, /†$/);
  assert.match(await text('warnings'), /masked: .+ % of the gait's area lies on grid nodes where the force balance failed/);
});
