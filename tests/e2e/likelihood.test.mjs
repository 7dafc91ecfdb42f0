// The DeepLabCut min-likelihood threshold on the page, in headless Chromium (playwright-core):
// its default and range come from the bindings' catalogue (`substrates().min_likelihood`, the
// same value the CLI's `--min-likelihood` defaults to), and changing it changes the frames the
// page uses of a real DeepLabCut network output exactly as the CLI's flag does. The reference
// is the CLI run here on the same file (the node build of the same wasm), so page and CLI must
// agree exactly (integer counts). Needs `make build` and ../shared/data.
// Run: node --test tests/e2e/likelihood.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, startServer } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
// A DeepLabCut network output (README of ../shared/data): 12 frames of 4 body parts with a
// likelihood each. Every frame has a point below the default threshold (the first test checks
// it with the CLI), so lower thresholds keep some or all of the frames.
const FILE = path.join(ROOT, '..', 'shared', 'data', 'dlc_format_examples', 'reachingvideo1shortDLC_resnet50_TESTNov4shuffle1_10.csv');
const skip = fs.existsSync(FILE) ? false : `shared data not found at ${FILE}`;
const SETTLE_MS = 240_000;

let server;
let browser;
let page;
const pageErrors = [];

/** The CLI's output for `args`: {status, json (stdout parsed, on exit 0), stderr}. */
function cli(...args) {
  const r = spawnSync(process.execPath, [path.join(ROOT, 'cli', 'geophase.mjs'), ...args], { encoding: 'utf8' });
  return { status: r.status, json: r.status === 0 ? JSON.parse(r.stdout) : null, stderr: r.stderr.trim() };
}
const counts = (pca) => ({
  frames_total: pca.frames_total, frames_used: pca.frames_used, frames_skipped: pca.frames_skipped,
  points_dropped_low_likelihood: pca.points_dropped_low_likelihood,
});
const shownCounts = () => page.evaluate(() => {
  const v = (id) => Number(document.getElementById(id).dataset.value);
  return { frames_total: v('frames-total'), frames_used: v('frames-used'), frames_skipped: v('frames-skipped'), points_dropped_low_likelihood: v('points-dropped') };
});

/** Wait until every job has ended; the page's state (`idle` or `error`) and its errors. */
async function settle() {
  await page.waitForFunction(() => {
    const b = document.body.dataset;
    return Number(b.started) > 0 && b.done === b.started && b.state !== 'busy';
  }, null, { timeout: SETTLE_MS, polling: 100 });
  return { state: await page.evaluate(() => document.body.dataset.state), errors: await page.$eval('#errors', (el) => el.textContent) };
}

/** Runs `fn` and waits until the jobs it started have ended. */
async function act(fn) {
  const started = await page.evaluate(() => Number(document.body.dataset.started));
  await fn();
  await page.waitForFunction((n) => Number(document.body.dataset.started) > n, started, { timeout: SETTLE_MS });
  return settle();
}

/** Types `value` into the min-likelihood input and commits it (a change event). */
const setThreshold = (value) => page.fill('#min-likelihood', String(value))
  .then(() => page.$eval('#min-likelihood', (el) => el.dispatchEvent(new Event('change', { bubbles: true }))));

before(async () => {
  if (skip) return;
  let url;
  ({ child: server, url } = await startServer(ROOT));
  browser = await launchChromium();
  page = await (await browser.newContext({ viewport: { width: 1280, height: 800 } })).newPage();
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  await page.goto(url);
  assert.equal((await settle()).state, 'idle');
});

after(async () => {
  await browser?.close();
  server?.kill();
});

test('the threshold input has the catalogue\'s default and range', { skip }, async () => {
  const { min_likelihood: spec } = cli('substrates').json;
  const input = await page.$eval('#min-likelihood', (el) => ({ value: el.value, min: el.min, max: el.max }));
  assert.deepEqual(input, { value: String(spec.default), min: String(spec.min), max: String(spec.max) });
  // The CLI without the flag reads the file at that default: it is refused, every frame has a
  // point below it.
  const atDefault = cli('pca', FILE);
  assert.equal(atDefault.status, 2);
  assert.match(atDefault.stderr, new RegExp(`below min_likelihood ${spec.default}`));
});

test('changing the threshold changes the frames used as the CLI\'s --min-likelihood does', { skip }, async () => {
  // Below the default first, so that the file is read (at the default it is refused).
  assert.equal((await act(() => setThreshold(0.5))).state, 'idle');
  assert.equal((await act(() => page.setInputFiles('#file-input', FILE))).state, 'idle');
  const half = cli('pca', FILE, '--min-likelihood', '0.5');
  assert.equal(half.status, 0, half.stderr);
  assert.deepEqual(await shownCounts(), counts(half.json));
  assert.ok(half.json.frames_used < half.json.frames_total, 'at 0.5 some frames are dropped (else the check below shows nothing)');

  assert.equal((await act(() => setThreshold(0))).state, 'idle');
  const all = cli('pca', FILE, '--min-likelihood', '0');
  assert.deepEqual(await shownCounts(), counts(all.json));
  assert.ok(all.json.frames_used > half.json.frames_used, 'a lower threshold keeps more frames');

  // Back at the default the page refuses the file with the CLI's reason.
  const spec = cli('substrates').json.min_likelihood;
  const refused = await act(() => setThreshold(spec.default));
  assert.equal(refused.state, 'error');
  const reason = cli('pca', FILE).stderr.replace(/^geophase: /, '').split(': ').slice(1).join(': ');
  assert.ok(refused.errors.includes(reason), `page: ${refused.errors}\nCLI: ${reason}`);
  assert.deepEqual(pageErrors, []);
});

test('a threshold outside the catalogue\'s range is refused beside the input, nothing computed', { skip }, async () => {
  const spec = cli('substrates').json.min_likelihood;
  const started = await page.evaluate(() => Number(document.body.dataset.started));
  const out = await act(() => setThreshold(spec.max + 0.5));
  assert.equal(out.state, 'error');
  assert.match(await page.$eval('#min-likelihood-error', (el) => el.textContent), new RegExp(`must be ≥ ${spec.min} and ≤ ${spec.max}`));
  // The refused PCA is the only job started: the reading stopped at the field.
  assert.equal(await page.evaluate(() => Number(document.body.dataset.started)), started + 1);
  assert.equal(cli('pca', FILE, '--min-likelihood', String(spec.max + 0.5)).status, 2);
});
