// The work budget on the page (www/budget.js): before sampling a grid whose work
// (grid² × directions × segments, the bindings' `work`) exceeds the limit, the page asks;
// declined, nothing starts and the previous analysis stays; agreed, the grid is sampled.
// granular-subsurface on 251 nodes is W = 251² × 8 × 100 = 5.04e7, just over the limit of
// 5e7 and the cheapest law per unit (~10 s of one core in all), so the agreed analysis is
// cancelled after its first band of rows. Every worker panel (curves, optimiser,
// decomposition, band) asks the same way, each for itself: agreed it shows its result,
// declined it says "not started". Needs `make build`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, settled, startServer } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const SETTLE_MS = 240_000;
let server;
let browser;
let page;
const dialogs = [];
let answer = false;

/** Wait until every started job has ended (status.js counters on <body>). */
const settle = () => settled(page, SETTLE_MS);

/** The questions asked so far by `who` (budget.js: "The <who> needs ..."). */
const asked = (who) => dialogs.filter((d) => d.startsWith(`The ${who} needs`));

const setValue = (id, v) => page.$eval(`#${id}`, (el, value) => {
  el.value = value;
  el.dispatchEvent(new Event('change', { bubbles: true }));
}, String(v));

const errors = () => page.$eval('#errors', (el) => el.textContent);
const drawn = (id) => page.$eval(`#${id}`, (el) => Number(el.dataset.drawn ?? 0));
const scrollTo = (id) => page.$eval(`#${id}`, (el) => el.scrollIntoView());

const setGrid = (m) => page.$eval('#grid', (el, v) => {
  el.value = v;
  el.dispatchEvent(new Event('change', { bubbles: true }));
}, String(m));

before(async () => {
  let url;
  ({ child: server, url } = await startServer(ROOT));
  browser = await launchChromium();
  page = await browser.newPage();
  page.on('dialog', (d) => {
    dialogs.push(d.message());
    return answer ? d.accept() : d.dismiss();
  });
  await page.goto(`${url}?workers=2`);
  await settle();
  await page.selectOption('#substrate', 'granular-subsurface');
  await settle();
});

after(async () => {
  await browser?.close();
  server?.kill();
});

test('beyond the budget the page asks first; declined, nothing starts and the analysis stays', async () => {
  const shown = await page.evaluate(() => document.body.dataset.analysis);
  assert.match(shown, /"grid":21/);
  await setGrid(251);
  await settle();
  assert.equal(asked('analysis').length, 1, 'asked once');
  assert.match(asked('analysis')[0], /251² grid nodes × 8 directions × 100 segments = 5\.04e7 units of work .*beyond the limit of 5\.0e\+7\. Run it anyway\?/);
  assert.match(await page.$eval('#errors', (el) => el.textContent), /analysis: not started: 251² grid nodes/);
  assert.equal(await page.evaluate(() => document.body.dataset.analysis), shown, 'the previous analysis stays');
});

test('agreed, the grid beyond the budget is sampled (cancelled after its first band)', async () => {
  answer = true;
  await setGrid(251);
  await page.waitForFunction(() => {
    const p = document.getElementById('progress').dataset;
    // 126 rows: granular subsurface has no handedness, so of the 251 rows those from the
    // centre up are sampled and the others are their mirror images (bindings sampled_rows).
    return p.total === '126' && Number(p.done) > 0;
  }, null, { timeout: SETTLE_MS, polling: 100 });
  assert.equal(asked('analysis').length, 2, 'asked again for the declined grid');
  assert.equal(await page.$eval('#errors', (el) => el.textContent), '', 'the workers accepted the forced grid');
  await page.click('#cancel');
  await settle();
});

test('agreed, each worker panel beyond the budget asks for itself and shows its result', async () => {
  answer = true;
  const before = { turning: await drawn('turning-canvas'), sidewinding: await drawn('sidewinding-canvas'), optimum: await page.$eval('#optimum-value', (el) => el.textContent) };
  // The curves and the optimiser run when their panel comes into view (on the grid of 251).
  await scrollTo('curves-panel');
  await page.waitForFunction((b) => Number(document.getElementById('turning-canvas').dataset.drawn ?? 0) > b.turning
    && Number(document.getElementById('sidewinding-canvas').dataset.drawn ?? 0) > b.sidewinding, before, { timeout: SETTLE_MS, polling: 100 });
  await scrollTo('optimum-panel');
  await page.waitForFunction((b) => document.getElementById('optimum-value').textContent !== b.optimum, before, { timeout: SETTLE_MS, polling: 100 });
  await scrollTo('decomposition');
  await page.click('#decomposition-run');
  await page.waitForFunction(() => document.getElementById('decomposition-run').dataset.state === 'done', null, { timeout: SETTLE_MS, polling: 100 });
  await settle();
  for (const who of ['turning curve', 'sidewinding curve', 'optimiser', 'decomposition']) assert.equal(asked(who).length, 1, `${who} asked once`);
  for (const who of ['turning curve', 'sidewinding curve', 'optimiser']) {
    assert.match(asked(who)[0], /251² grid nodes × 8 directions × 100 segments = 5\.04e7 units of work .*Run it anyway\?/);
  }
  // The decomposition samples the linear connection (8 directions) and the directional field
  // (24, DEFAULT_DIRECTIONS) on the same grid: 251² × 100 × (8 + 24) = 2.02e8.
  assert.match(asked('decomposition')[0], /2 grids of up to 251² grid nodes × 24 directions × 100 segments = 2\.02e8 units of work .*Run it anyway\?/);
  assert.doesNotMatch(await errors(), /curve|optimiser|decomposition/, 'the workers accepted every forced run');
  assert.equal(await page.$$eval('[data-testid^="decomposition-"].decomposition-row', (rows) => rows.length), 7, 'the seven estimates shown');
});

test('declined, each worker panel says "not started" and runs nothing', async () => {
  answer = false;
  const optimum = await page.$eval('#optimum-value', (el) => el.textContent);
  await setGrid(253); // a new amount of work: every panel asks again
  await settle();
  const refused = (kinds) => page.waitForFunction((ks) => ks.every((k) => document.getElementById('errors').textContent.includes(`${k}: not started`)),
    kinds, { timeout: SETTLE_MS, polling: 100 });
  // The curves and the optimiser run (and ask) when their panel comes into view.
  await scrollTo('curves-panel');
  await refused(['turning curve', 'sidewinding curve']);
  await scrollTo('optimum-panel');
  await refused(['optimiser']);
  await scrollTo('decomposition');
  await page.click('#decomposition-run');
  await page.waitForFunction(() => document.getElementById('decomposition-run').dataset.state === 'declined', null, { timeout: SETTLE_MS, polling: 100 });
  await settle();
  for (const who of ['analysis', 'turning curve', 'sidewinding curve', 'optimiser', 'decomposition']) {
    assert.ok(asked(who).some((d) => /^The .* needs (2 grids of up to )?253² grid nodes/.test(d)), `${who} asked for 253²`);
  }
  const shown = await errors();
  for (const kind of ['analysis', 'turning curve', 'sidewinding curve', 'optimiser', 'decomposition']) {
    assert.match(shown, new RegExp(`${kind}: not started: (2 grids of up to )?253² grid nodes`), kind);
  }
  assert.match(await page.$eval('#decomposition-summary', (el) => el.textContent), /^not started: 2 grids of up to 253² grid nodes/);
  assert.equal(await page.$eval('#optimum-value', (el) => el.textContent), optimum, 'the optimiser result stays');
});

test('the band asks before its runs together exceed the budget: declined "not started", agreed the band', async () => {
  // One grid of 145 is W = 145² × 8 × 100 = 1.68e7 (the analysis fits); a band of 3 runs is 5.05e7.
  await setGrid(145);
  await settle();
  answer = false;
  await scrollTo('band-vary');
  await page.selectOption('#band-vary', '0');
  await page.waitForFunction(() => document.getElementById('band-status').dataset.state === 'declined', null, { timeout: SETTLE_MS, polling: 100 });
  assert.match(asked('band').at(-1), /3 grids of up to 145² grid nodes × 8 directions × 100 segments = 5\.05e7 units/);
  assert.match(await page.$eval('#band-status', (el) => el.textContent), /^band over waves=.*: not started: 3 grids of up to 145²/);
  answer = true;
  const lo = await page.$eval('#band-lo', (el) => el.value);
  await setValue('band-lo', Number(lo) + 0.1); // the same work: asked again, as it was declined
  await page.waitForFunction(() => document.getElementById('band-status').dataset.state === 'done', null, { timeout: SETTLE_MS, polling: 100 });
  assert.equal(asked('band').length, 2);
  assert.match(await page.$eval('#band-status', (el) => el.textContent), /min–max of 3 runs/);
  await settle();
});
