// What the page keeps of a loaded file, in headless Chromium (playwright-core): the file's text
// in localStorage (`geophase.files`, so that a reload keeps the data), never its name in the
// link unless "include file names in links" is ticked, and "forget loaded files" removes both
// at once, for good (a reload does not bring them back). Loads a real file through the file
// input as page.test.mjs does. Needs `make build` and ../shared/data.
// Run: node --test tests/e2e/privacy.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, startServer } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const FILE = path.join(ROOT, '..', 'shared', 'data', 'lamprey_midline_tytell', 'lampreydata.csv');
const NAME = path.basename(FILE);
const skip = fs.existsSync(FILE) ? false : `shared data not found at ${FILE}`;
const SETTLE_MS = 240_000;

let server;
let url;
let browser;
let page;
const pageErrors = [];
/** A line of the file's data with both coordinates (not its header, not a missing point):
 *  what must leave the browser's storage. */
const DATA_LINE = skip ? '' : fs.readFileSync(FILE, 'utf8').split(/\r?\n/).find((l) => /^[\d.]+,\d+,\d+,-?[\d.]+,-?[\d.]+$/.test(l));
/** The view is written to the hash 200 ms after a change (view.js `save`). */
const HASH_MS = 15_000;

/** Wait until every job has ended and the page shows no error. */
async function settle() {
  await page.waitForFunction(() => {
    const b = document.body.dataset;
    return Number(b.started) > 0 && b.done === b.started && b.state !== 'busy';
  }, null, { timeout: SETTLE_MS, polling: 100 });
  assert.equal(await page.$eval('#errors', (el) => el.textContent), '', 'page shows errors');
}

/** Runs `fn` and waits until the jobs it started have ended. */
async function act(fn) {
  const started = await page.evaluate(() => Number(document.body.dataset.started));
  await fn();
  await page.waitForFunction((n) => Number(document.body.dataset.started) > n, started, { timeout: SETTLE_MS });
  await settle();
}

/** Everything this origin keeps in localStorage, as one string. */
const stored = () => page.evaluate(() => Object.keys(localStorage).map((k) => `${k}=${localStorage.getItem(k)}`).join('\n'));
/** The view in the URL hash, decoded (what a copied link carries). */
const link = () => page.evaluate(() => decodeURIComponent(location.hash));
const source = () => page.$eval('#data-source', (el) => el.textContent);

before(async () => {
  if (skip) return;
  ({ child: server, url } = await startServer(ROOT));
  browser = await launchChromium();
  page = await (await browser.newContext({ viewport: { width: 1280, height: 800 } })).newPage();
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });
  await page.goto(url);
  await settle();
});

after(async () => {
  await browser?.close();
  server?.kill();
});

test('a loaded file is kept in localStorage for a reload, and the link does not name it', { skip }, async () => {
  assert.ok(DATA_LINE.length > 10, `a data line of ${NAME}`);
  await act(() => page.setInputFiles('#file-input', FILE));
  assert.equal(await source(), NAME);
  const frames = await page.$eval('#frames-total', (el) => el.textContent);
  const kept = await stored();
  assert.ok(kept.includes('geophase.files=') && kept.includes(NAME) && kept.includes(DATA_LINE), 'the file text is in localStorage');
  // The hash is written shortly after a change: wait for this load's view.
  await page.waitForFunction(() => decodeURIComponent(location.hash).includes('"source":"loaded files"'), null, { timeout: HASH_MS });
  assert.ok(!(await link()).includes(NAME), `a link made without the option names no file: ${await link()}`);
  // The kept file comes back on a reload, although the link does not name it.
  await page.reload();
  await settle();
  assert.equal(await source(), NAME);
  assert.equal(await page.$eval('#frames-total', (el) => el.textContent), frames);
  assert.ok(!(await link()).includes(NAME));
});

test('"include file names in links" puts the names in the link, and unticking takes them out', { skip }, async () => {
  await page.check('#link-names');
  await page.waitForFunction((n) => decodeURIComponent(location.hash).includes(n), NAME, { timeout: HASH_MS });
  await page.uncheck('#link-names');
  await page.waitForFunction((n) => !decodeURIComponent(location.hash).includes(n), NAME, { timeout: HASH_MS });
  assert.match(await link(), /"source":"loaded files"/);
});

test('"forget loaded files" removes the text and the name from storage and link at once, for good', { skip }, async () => {
  // With the names in the link, so that forgetting must take them out of it too.
  await page.check('#link-names');
  await page.waitForFunction((n) => decodeURIComponent(location.hash).includes(n), NAME, { timeout: HASH_MS });
  await act(async () => {
    await page.click('#forget-files');
    // At once: before the built-in example it goes back to has been analysed.
    const kept = await stored();
    assert.ok(!kept.includes(NAME) && !kept.includes(DATA_LINE) && !kept.includes('geophase.files'), `localStorage still holds the file: ${kept.slice(0, 200)}`);
    assert.ok(!(await link()).includes(NAME), `the link still names the file: ${await link()}`);
  });
  assert.match(await page.$eval('#forget-note', (el) => el.textContent), /^forgotten: this browser keeps no loaded file and the link names none/);
  assert.equal(await source(), 'built-in example');
  await page.reload();
  await settle();
  assert.equal(await source(), 'built-in example');
  const kept = await stored();
  assert.ok(!kept.includes(NAME) && !kept.includes(DATA_LINE), 'nothing of the file after a reload');
  assert.ok(!(await link()).includes(NAME));
  assert.deepEqual(pageErrors, []);
});
