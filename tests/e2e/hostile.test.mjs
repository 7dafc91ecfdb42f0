// Hostile files through the page's file input (Reliability issue): each is refused with the
// core's message in the status area, and the previous data and its source label stay.
// Serves www/ with scripts/serve.mjs like page.test.mjs. Needs `make build`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { openPage, settled, startBrowser } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const TMP = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-hostile-'));
let session;
let page;
const pageErrors = [];

/** Wait until the page is idle with at least `min` jobs started and ended. */
const settle = (min) => settled(page, 180_000, min);
const text = (id) => page.$eval(`#${id}`, (el) => el.textContent);
const started = () => page.evaluate(() => Number(document.body.dataset.started));

before(async () => {
  session = await startBrowser(ROOT);
  ({ page } = await openPage(session, { errors: pageErrors }));
  await settle(1);
});

after(async () => {
  await session?.close();
  fs.rmSync(TMP, { recursive: true, force: true });
});

/** Chooses `name` with `bytes` in the file input; returns the message shown in #errors. */
async function refused(name, bytes, pattern) {
  const source = await text('data-source');
  const total = await text('frames-total');
  const file = path.join(TMP, name);
  fs.writeFileSync(file, bytes);
  const n = await started();
  await page.setInputFiles('#file-input', file);
  await page.waitForFunction((re) => new RegExp(re).test(document.getElementById('errors').textContent),
    pattern.source, { timeout: 60_000, polling: 100 });
  await settle(n);
  assert.equal(await text('data-source'), source, 'the previous source label stays');
  assert.equal(await text('frames-total'), total, 'the previous data stays');
  assert.ok(await page.isVisible('#errors'), 'the error is shown');
  return text('errors');
}

test('a PNG is refused by name and kind; the previous data stays', async () => {
  const png = Buffer.from('89504e470d0a1a0a0000000d49484452000000010000000108060000001f15c489', 'hex');
  const e = await refused('picture.png', png, /picture\.png is a PNG image, not a midline file/);
  assert.doesNotMatch(e, /no frame column/);
});

test('an empty file is refused as empty', async () => {
  await refused('empty.csv', Buffer.alloc(0), /empty\.csv is empty, not a midline file/);
});

test('binary data is refused as binary', async () => {
  await refused('data.csv', Buffer.from([0x66, 0x72, 0, 1, 2, 3, 0xff, 0]), /data\.csv is binary data, not a midline file/);
});

test('a truncated JSON file names the line', async () => {
  const n = await started();
  fs.writeFileSync(path.join(TMP, 'cut.json'), '{"format": "geophase-midlines/1",\n "trials": [');
  await page.setInputFiles('#file-input', path.join(TMP, 'cut.json'));
  await settle(n + 1);
  assert.match(await text('errors'), /cut\.json:2: invalid JSON/);
});

test('a file over 4 MiB is read in chunks by the worker: it loads, and a bad cell deep in it names its line', async () => {
  // 15 000 frames of 12 points with CRLF line ends, about 5 MB: over panels/data.js
  // WHOLE_BYTES, so the page hands the worker the File and the worker streams it.
  const rows = ['frame,point,x,y'];
  for (let f = 0; f < 15000; f++) {
    for (let j = 0; j < 12; j++) rows.push(`${f},${j},${(j / 11).toFixed(6)},${(0.1 * Math.sin(2 * Math.PI * j / 11 - 0.4 * f)).toFixed(9)}`);
  }
  const good = `${rows.join('\r\n')}\r\n`;
  assert.ok(good.length > 4 << 20, `${good.length} bytes`);
  fs.writeFileSync(path.join(TMP, 'big.csv'), good);
  const n = await started();
  await page.setInputFiles('#file-input', path.join(TMP, 'big.csv'));
  await settle(n + 1);
  assert.equal(await text('data-source'), 'big.csv');
  assert.equal(Number(await text('frames-total')), 15000);
  // rows[i] is on line i + 1 (the header is line 1).
  rows[100001] = rows[100001].replace(/,[^,]*$/, ',zebra');
  await refused('bigbad.csv', `${rows.join('\r\n')}\r\n`, /bigbad\.csv:100002: field `y`: `zebra` is not a number/);
});

test('a browser without WebAssembly SIMD is told so instead of a compile error', async () => {
  // The build uses simd128; here the page sees an engine that refuses it (validate false,
  // compilation failing as an old engine's would).
  const old = await session.browser.newPage();
  await old.addInitScript(() => {
    const refuse = () => Promise.reject(new WebAssembly.CompileError('invalid opcode 0xfd'));
    WebAssembly.validate = () => false;
    WebAssembly.instantiateStreaming = refuse;
    WebAssembly.instantiate = refuse;
  });
  await old.goto(page.url().split('#')[0]);
  await old.waitForFunction(() => /no WebAssembly SIMD/.test(document.getElementById('errors').textContent),
    null, { timeout: 60_000, polling: 100 });
  assert.match(await old.$eval('#errors', (el) => el.textContent), /Chrome or Edge 91\+, Firefox 89\+, Safari 16\.4\+/);
  await old.close();
});

test('no page errors (no wasm trap)', () => {
  assert.deepEqual(pageErrors, []);
});
