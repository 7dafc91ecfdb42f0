// End-to-end test of the page in headless Chromium (playwright-core, no browser download):
// serves www/ with scripts/serve.mjs on a free port, waits for the built-in example, checks
// the three plots, the read-outs and the controls (substrates, presets, frames, the data
// template), and saves the README's screenshot.png (docImage) of c-elegans with its overlay.
// Needs `make build`. Run: node --test tests/e2e/
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import { changedFrom, docImage, openPage, pixels, settled, startBrowser } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const WORMPOSE = path.join(ROOT, '..', 'shared', 'data', 'wormpose_sample_skeletons', 'skeletons_long.csv');
const SCREENSHOT = docImage(ROOT, 'screenshot.png');
const ARTIFACTS = path.join(ROOT, 'tests', 'e2e', 'artifacts');
const DPR = 2; // exercise the device-pixel-ratio canvas sizing
const SETTLE_MS = 180_000;
// The presets as the bindings give them (the node build of the same wasm), for expected values.
const PRESETS = createRequire(import.meta.url)(path.join(ROOT, 'pkg-node', 'geophase.js')).presets();
const SUBSTRATES = ['viscous', 'granular-subsurface', 'granular-surface', 'coulomb', 'sidewinding'];

let session;
let page;
const consoleErrors = [];
const pageErrors = [];
const badResponses = [];

/** Counters kept by www/status.js on <body>. */
const counters = () => page.evaluate(() => ({
  state: document.body.dataset.state,
  started: Number(document.body.dataset.started),
  done: Number(document.body.dataset.done),
  status: document.getElementById('status').textContent,
  errors: document.getElementById('errors').textContent,
}));

/** Wait until at least `minStarted` jobs have started and all of them have ended. */
async function settle(minStarted, { allowError = false } = {}) {
  await settled(page, SETTLE_MS, minStarted);
  const c = await counters();
  if (!allowError) assert.equal(c.state, 'idle', `page shows errors: ${c.errors}`);
  return c;
}

const value = (id) => page.$eval(`#${id}`, (el) => Number(el.dataset.value));
const inputValue = (id) => page.$eval(`#${id}`, (el) => el.value);
const updateMs = () => page.evaluate(() => Number(document.body.dataset.msUpdate));
const text = (id) => page.$eval(`#${id}`, (el) => el.textContent);

const redrawn = async (id, hash) => { await changedFrom(page, id, hash, SETTLE_MS); return assertDrawn(id); };

async function assertDrawn(id) {
  const p = await pixels(page, id);
  assert.ok(p.width > 100 && p.height > 100, `${id} has a real size: ${p.width}x${p.height}`);
  assert.ok(Math.abs(p.width - Math.round(p.cssWidth * DPR)) <= 1, `${id} backing store is CSS width x DPR (${p.width} vs ${p.cssWidth}x${DPR})`);
  assert.ok(p.inked > 0.01 * p.total, `${id} has drawn pixels: ${p.inked} of ${p.total}`);
  return p;
}

before(async () => {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  session = await startBrowser(ROOT);
  // The page loads in the first test, which checks the first view.
  ({ page } = await openPage(session, {
    context: { viewport: { width: 1440, height: 1000 }, deviceScaleFactor: DPR },
    errors: pageErrors,
    beforeGoto: (p) => {
      p.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
      p.on('response', (r) => { if (r.status() >= 400) badResponses.push(`${r.status()} ${r.url()}`); });
      p.on('requestfailed', (r) => badResponses.push(`failed ${r.url()}: ${r.failure()?.errorText}`));
    },
  }));
});

after(async () => {
  // The final state, for looking at failures (tests/e2e/artifacts is git-ignored).
  if (page) await page.screenshot({ path: path.join(ARTIFACTS, 'final.png'), fullPage: true }).catch(() => {});
  await session?.close();
});

test('first load shows the built-in example: three plots and their numbers', async () => {
  // wasm, pca, analysis, rft
  await settle(4);
  for (const id of ['modes-canvas', 'height-canvas', 'performance-canvas']) await assertDrawn(id);

  assert.match(await text('version'), /^\d+\.\d+\.\d+/);
  assert.equal(await text('data-source'), 'built-in example');
  const used = await value('frames-used');
  assert.ok(used > 0 && used === (await value('frames-total')) - (await value('frames-skipped')));
  // A serpenoid travelling wave is a sin/cos pair of curvature modes.
  const v1 = await value('variance-1');
  const v2 = await value('variance-2');
  assert.ok(v1 + v2 > 0.9, `two leading modes explain ${v1 + v2} > 0.9`);
  assert.ok(v1 >= v2 && v1 > 0.3, `mode 1 variance fraction ${v1}`);
  // Default model: viscous, drag ratio 1.5, one wave, amplitude 6 -> forward motion.
  assert.equal(await value('predict-amplitude'), 6);
  for (const k of ['gm', 'rft']) {
    const bl = await value(`${k}-bl`);
    assert.ok(bl > 0 && bl < 1, `${k} BL per cycle = ${bl}`);
    assert.ok((await value(`${k}-dx`)) > 0, `${k} dx > 0`);
  }
  assert.match(await text('predict-solver'), /\d+ solves, 0 failures/);
  assert.match(await text('sweep-solver'), /^10 amplitudes/);
  assert.match(await text('height-solver'), /\d+ solves, 0 failures/);
  assert.deepEqual(await page.$$eval('#substrate option', (os) => os.map((o) => o.value)), SUBSTRATES);
  assert.deepEqual(await page.$$eval('#preset option', (os) => os.map((o) => o.value)),
    ['', ...PRESETS.map((p) => p.name)]);
  assert.ok(PRESETS.some((p) => p.name === 'c-elegans'));
  assert.equal(await page.$eval('#preset', (el) => el.value), '', 'preset "none" by default');
  assert.ok(!(await page.isVisible('#animal-row')), 'no animal row without a preset');
  assert.deepEqual(await page.$$eval('#frame option', (os) => os.map((o) => o.value)), ['mean', 'head', 'mpc']);
  // The example's gait cycles give a template near its serpenoid amplitude.
  assert.match(await text('template-info'), /template: \d+ cycles/);
  assert.ok(await page.isEnabled('#use-template'), 'use this template is enabled');
});

test('the height component control redraws the heatmap', async () => {
  const before = await pixels(page, 'height-canvas');
  await page.selectOption('#component', 'theta');
  const afterTheta = await redrawn('height-canvas', before.hash);
  assert.notEqual(afterTheta.hash, before.hash, 'theta heatmap differs from x');
  await page.selectOption('#component', 'x');
});

test('loading a file through the file input updates the modes panel', async () => {
  const before = await value('frames-used');
  const beforeTotal = await value('frames-total');
  let file = WORMPOSE;
  let expectTotal = 1000; // wormpose sample: 1000 frames, 280 all-missing
  if (!fs.existsSync(file)) {
    // Without ../shared/data, use a synthetic file with a known frame count.
    file = path.join(ARTIFACTS, 'synthetic.csv');
    const rows = ['frame,point,x,y'];
    for (let f = 0; f < 37; f++) {
      let x = 0; let y = 0;
      for (let i = 0; i < 30; i++) {
        rows.push(`${f},${i},${x.toFixed(6)},${y.toFixed(6)}`);
        const th = 0.7 * Math.sin(2 * Math.PI * (i / 29 - f / 37));
        x += Math.cos(th) / 29; y += Math.sin(th) / 29;
      }
    }
    fs.writeFileSync(file, rows.join('\n') + '\n');
    expectTotal = 37;
  }
  const { started } = await counters();
  await page.setInputFiles('#file-input', file);
  await settle(started + 1);
  assert.equal(await text('data-source'), path.basename(file));
  assert.equal(await value('frames-total'), expectTotal);
  const used = await value('frames-used');
  assert.ok(used !== before || expectTotal !== beforeTotal, `frames_used changed (${before} -> ${used})`);
  if (file === WORMPOSE) assert.ok((await value('frames-skipped')) >= 280, 'coiled frames are skipped');
  await assertDrawn('modes-canvas');

  // Second click: the measured template becomes the gait, and the prediction follows.
  assert.match(await text('template-info'), /^template: (\d+ cycles? |no full gait cycle)/);
  if (await page.isEnabled('#use-template')) {
    const amplitude = await page.$eval('#use-template', (b) => Number(b.dataset.amplitude));
    if (file === WORMPOSE) assert.ok(amplitude > 3 && amplitude < 6, `wormpose template amplitude ${amplitude}`);
    const s = await counters();
    await page.click('#use-template');
    await settle(s.started + 1);
    assert.equal(await value('predict-amplitude'), amplitude);
    assert.ok(Number.isFinite(await value('gm-dx')) && (await value('gm-dx')) > 0, 'a predicted displacement');
  }

  // Back to the example.
  const c = await counters();
  await page.click('#use-example');
  await settle(c.started + 1);
  assert.equal(await value('frames-used'), before);
});

test('isotropic drag (ratio 1) shows zero displacement', async () => {
  const { started } = await counters();
  await page.fill('#drag-ratio', '1');
  await settle(started + 1); // the analysis, then its RFT
  for (const k of ['gm-dx', 'gm-dy', 'gm-bl', 'rft-dx', 'rft-dy', 'rft-bl']) {
    const v = await value(k);
    assert.ok(Math.abs(v) < 1e-9, `${k} = ${v} ~ 0 for isotropic drag`);
  }
  await assertDrawn('performance-canvas');
});

test('an invalid drag ratio is reported in the status area, then recovers', async () => {
  let { started } = await counters();
  await page.fill('#drag-ratio', '-1');
  const c = await settle(started + 1, { allowError: true });
  assert.equal(c.state, 'error');
  assert.ok(await page.isVisible('#errors'), 'errors are visible');
  assert.match(c.errors, /drag_ratio|drag ratio/);
  ({ started } = await counters());
  await page.fill('#drag-ratio', '2');
  await settle(started + 1);
  assert.ok(!(await page.isVisible('#errors')), 'errors cleared');
  assert.ok((await value('rft-dx')) > 0);
});

test('use this template sets the gait from the measured circle', async () => {
  const want = await page.$eval('#use-template', (b) => ({ a: Number(b.dataset.amplitude), o: Number(b.dataset.offset) }));
  assert.ok(want.a > 4 && want.a < 8, `template amplitude ${want.a} near the example's serpenoid`);
  const { started } = await counters();
  await page.click('#use-template');
  await settle(started + 1); // the gait, then its RFT
  assert.equal(Number(await inputValue('amplitude')), want.a);
  assert.equal(Number(await inputValue('offset')), want.o);
  assert.equal(await value('predict-amplitude'), want.a);
  assert.ok((await value('gm-dx')) > 0 && (await value('rft-dx')) > 0, 'forward motion at the template gait');
  // The sweep is the centred amplitude curve on the model's one grid, whatever the gait.
  assert.match(await text('sweep-solver'), /^10 amplitudes on the model's grid/);

  // A larger offset moves the gait, not the model: the same analysis, the same sweep.
  const c = await counters();
  const analysis = await page.evaluate(() => document.body.dataset.analysis);
  await page.fill('#offset', '2');
  await settle(c.started + 1);
  assert.equal(await value('predict-offset'), 2);
  assert.equal(await page.evaluate(() => document.body.dataset.analysis), analysis);
  assert.match(await text('sweep-solver'), /^10 amplitudes on the model's grid, \d+ solves, 0 failures$/);
  assert.equal(await page.$$eval('.panel[data-busy]', (ps) => ps.length), 0, 'no panel left dimmed');
});

test('preset c-elegans fills the model and shows the animal beside the predictions', async (t) => {
  const { started } = await counters();
  await page.selectOption('#preset', 'c-elegans');
  await settle(started + 1); // the analysis, then its RFT
  t.diagnostic(`c-elegans update: ${await updateMs()} ms`);
  assert.equal(await inputValue('substrate'), 'viscous');
  assert.equal(await inputValue('amplitude'), '7.9');
  assert.equal(await inputValue('waves'), '0.73');
  assert.equal(await inputValue('drag-ratio'), '1.5');
  assert.equal(await value('predict-amplitude'), 7.9);
  for (const k of ['gm-dx', 'rft-dx']) {
    const v = await value(k);
    assert.ok(v > 0 && v < 1, `${k} = ${v} > 0`);
  }
  assert.ok(await page.isVisible('#animal-row'), 'animal row shown');
  assert.equal(await value('animal-bl'), 0.2);
  assert.match(await text('animal-bl'), /^0\.2 ± 0\.06$/);
  assert.match(await text('preset-citation'), /Table S1/);
  assert.equal(await text('preset-modified'), '');
  const withAnimal = await assertDrawn('performance-canvas');

  // A blur may fire 'change' and start jobs: wait for the page to go idle after it.
  await page.evaluate(() => new Promise((resolve) => {
    document.activeElement?.blur();
    requestAnimationFrame(() => requestAnimationFrame(resolve));
  }));
  await settle((await counters()).started);
  await page.screenshot({ path: SCREENSHOT, fullPage: true, scale: 'css' });
  assert.ok(fs.statSync(SCREENSHOT).size > 10_000, 'screenshot written');

  // A change is flagged; "none" removes the overlay without recomputing.
  let c = await counters();
  await page.fill('#waves', '0.8');
  await settle(c.started + 1);
  assert.match(await text('preset-modified'), /Changed from the preset: waves/);
  c = await counters();
  await page.fill('#waves', '0.73');
  await settle(c.started + 1);
  assert.equal(await text('preset-modified'), '');
  await page.selectOption('#preset', '');
  await page.waitForSelector('#animal-row', { state: 'hidden' });
  const without = await redrawn('performance-canvas', withAnimal.hash);
  assert.notEqual(without.hash, withAnimal.hash, 'the animal overlay is gone');
});

test('frame mpc shows beta components, DA draws, and bracket reaches predict', async () => {
  let { started } = await counters();
  await page.selectOption('#frame', 'mpc');
  await settle(started + 1);
  assert.match(await text('height-mpc'), /mpc: \d+ \+ \d+ CG iterations/);
  assert.equal(await text('predict-frame'), 'mpc');
  assert.ok(await page.$eval('option[value="beta.theta"]', (o) => !o.disabled), 'beta enabled in mpc');
  const x = await pixels(page, 'height-canvas');
  for (const component of ['beta.x', 'beta.theta', 'total.theta']) {
    const shown = (await pixels(page, 'height-canvas')).hash;
    await page.selectOption('#component', component);
    const p = await redrawn('height-canvas', shown);
    assert.notEqual(p.hash, x.hash, `${component} differs from x`);
  }
  assert.match(await text('height-label'), /DA_θ/);

  ({ started } = await counters());
  await page.check('#bracket');
  await settle(started + 1); // the gait, then its RFT
  assert.equal(await text('gm-label'), 'geometric (DA)');
  assert.ok(Number.isFinite(await value('gm-dx')) && (await value('gm-dx')) > 0);

  // Back to the mean frame: beta falls back to x and is disabled.
  await page.selectOption('#component', 'beta.y');
  ({ started } = await counters());
  await page.uncheck('#bracket');
  await page.selectOption('#frame', 'mean');
  await settle(started + 1);
  assert.equal(await inputValue('component'), 'x');
  assert.ok(await page.$eval('option[value="beta.theta"]', (o) => o.disabled), 'beta disabled outside mpc');
});

test('granular-subsurface (small grid) finishes with finite numbers and solver counts', async (t) => {
  const { started } = await counters();
  await page.selectOption('#substrate', 'granular-subsurface');
  assert.ok(Number(await inputValue('grid')) <= 21, 'a smaller default grid for a nonlinear law');
  assert.equal(await inputValue('depth'), '7.6');
  assert.equal(await inputValue('c-s'), '3.21');
  await settle(started + 1);
  t.diagnostic(`granular-subsurface update: ${await updateMs()} ms`);
  for (const k of ['gm-dx', 'gm-bl', 'rft-dx', 'rft-bl']) {
    const v = await value(k);
    assert.ok(Number.isFinite(v) && v > 0, `${k} = ${v}`);
  }
  for (const id of ['height-solver', 'predict-solver']) assert.match(await text(id), /^\d+ solves, \d+ failures$/);
  assert.match(await text('sweep-solver'), /^10 amplitudes on the model's grid, \d+ solves, \d+ failures$/);
  await assertDrawn('height-canvas');
  await assertDrawn('performance-canvas');
});

test('every substrate runs in the page (one full update each), and the sidewinder preset', async (t) => {
  // A gait that reads grid nodes where the force balance failed keeps its direct RFT, and its
  // geometric cell shows the engine's value from the sound part marked †, or says "withheld",
  // with the share in the warnings (the bare sidewinding law on the worm example's large gait
  // may reach such nodes at w1 > 8).
  const check = async (name) => {
    const ms = await updateMs();
    t.diagnostic(`${name}: grid ${await inputValue('grid')}, update ${ms} ms, sweep ${await text('sweep-solver')}`);
    const rft = await value('rft-bl');
    assert.ok(Number.isFinite(rft) && rft > 0, `${name} rft-bl = ${rft}`);
    if (Number(await page.$eval('#gm-bl', (el) => el.dataset.masked || 0)) > 0) {
      t.diagnostic(`${name}: ${await text('gm-bl')}; ${await text('warnings')}`);
      assert.match(await text('gm-bl'), /^(withheld \(.+ % masked\)|.+ †)$/);
      assert.match(await text('warnings'), /masked: (< 0\.1|\d+\.\d) % of the gait's area lies on grid nodes where the force balance failed/);
    } else {
      const gm = await value('gm-bl');
      assert.ok(Number.isFinite(gm) && gm > 0, `${name} gm-bl = ${gm}`);
    }
    await assertDrawn('performance-canvas');
  };
  for (const substrate of ['granular-surface', 'coulomb', 'sidewinding']) {
    const { started } = await counters();
    await page.selectOption('#substrate', substrate);
    await settle(started + 1);
    await check(substrate);
  }
  assert.equal(await inputValue('base-substrate'), 'granular-surface');
  assert.equal(await inputValue('contact-a'), '15');

  let { started } = await counters();
  await page.selectOption('#preset', 'sidewinder');
  await settle(started + 1);
  await check('sidewinder preset');
  assert.equal(await inputValue('substrate'), 'sidewinding');
  const sidewinder = PRESETS.find((p) => p.name === 'sidewinder');
  assert.equal(Number(await inputValue('mu-forward')), sidewinder.params.mu, 'the preset mu fills every friction coefficient');
  assert.equal(Number(await inputValue('mu-skin')), sidewinder.params.mu);
  assert.equal(Number(await inputValue('weight')), sidewinder.params.weight);
  assert.equal(Number(await inputValue('depth')), sidewinder.params.depth);
  assert.equal(Number(await inputValue('amplitude')), sidewinder.amplitude);
  assert.match(await text('performance-label'), /Δ = √/);
  assert.equal(await value('animal-bl'), sidewinder.displacement);
  assert.ok((await value('gm-bl')) > 0.2, 'sidewinding moves (mostly sideways)');

  ({ started } = await counters());
  await page.selectOption('#preset', '');
  await page.selectOption('#substrate', 'viscous');
  await settle(started + 1);
  await check('viscous');
});

test('no console errors, page errors or failed requests', () => {
  assert.deepEqual(pageErrors, [], 'page errors');
  assert.deepEqual(consoleErrors, [], 'console errors');
  assert.deepEqual(badResponses, [], 'failed requests');
});

test('the page sweep and the CLI sweep give the same numbers', async () => {
  // Whatever model the tests above left: read it off the controls and ask the CLI.
  await settle((await counters()).started);
  const model = await page.evaluate(() => {
    const v = (id) => document.getElementById(id).value;
    const flags = ['--substrate', v('substrate'), '--waves', v('waves'), '--frame', v('frame'), '--grid', v('grid')];
    for (const el of document.querySelectorAll('#substrate-params [data-testid]')) flags.push(`--${el.id}`, el.value);
    if (document.getElementById('bracket').checked) flags.push('--bracket');
    // The page's sweep is the centred amplitude curve of the model, whatever the gait.
    return { flags, offset: '0' };
  });
  const shown = JSON.parse(await page.$eval('#sweep-solver', (el) => el.dataset.points));
  const step = shown[1][0] - shown[0][0];
  const run = spawnSync(process.execPath, [path.join(ROOT, 'cli', 'geophase.mjs'), 'sweep', ...model.flags,
    '--offset', model.offset, '--amplitudes', `${shown[0][0]}:${shown.at(-1)[0]}:${step}`], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  const cli = JSON.parse(run.stdout).map((q) => [q.amplitude, q.geometric.dx, q.geometric.dy, q.rft.dx, q.rft.dy]);
  assert.deepEqual(shown, cli, 'same amplitudes and the same numbers, bit for bit (one wasm, one grid)');
});
