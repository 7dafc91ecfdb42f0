// The page's weight on the network: a first visit transfers at most BUDGET bytes (the wasm
// once, compressed, for the page and all its workers), a repeated request is answered 304 from
// the server's validators, and a second visit works with the server gone (service worker).
// The time to the first plot at 10 Mbit/s is printed for bench/PAGE.md, not asserted.
// Serves www/ like page.test.mjs. Needs `make build`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import http from 'node:http';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { openPage, settled, startBrowser } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const SETTLE_MS = 180_000;
// The page's weight target: a first visit within 1.5 MB (the wasm alone is 1.3 MB raw).
const BUDGET = 1.5e6;

let session;

before(async () => {
  session = await startBrowser(ROOT);
});

after(() => session?.close());

/** Opens the page in a fresh context; resolves to {page, context, responses} once settled. */
async function visit(context) {
  const responses = [];
  let t0;
  const { page, errors } = await openPage(session, {
    context,
    beforeGoto: (p) => {
      p.on('requestfinished', async (req) => {
        const sizes = await req.sizes().catch(() => null);
        const res = await req.response().catch(() => null);
        if (sizes && res) responses.push({ url: req.url(), status: res.status(), bytes: sizes.responseBodySize + sizes.responseHeadersSize, encoding: (await res.allHeaders())['content-encoding'] ?? '' });
      });
      t0 = Date.now();
    },
  });
  await page.waitForFunction(() => document.getElementById('height-canvas').dataset.plot, null, { timeout: SETTLE_MS });
  const firstPlotMs = Date.now() - t0;
  const s = await settled(page, SETTLE_MS);
  return { page, responses, errors, state: s, firstPlotMs };
}

test('a first visit transfers the wasm once, compressed, within the budget', async () => {
  const context = await session.browser.newContext({ serviceWorkers: 'block' });
  const v = await visit(context);
  assert.equal(v.state.state, 'idle', v.state.errors);
  const wasm = v.responses.filter((r) => r.url.endsWith('.wasm'));
  assert.equal(wasm.length, 1, `the wasm is fetched once: ${wasm.map((r) => r.url).join(', ')}`);
  assert.match(wasm[0].encoding, /^(br|gzip)$/);
  const total = v.responses.reduce((a, r) => a + r.bytes, 0);
  console.log(`first visit: ${v.responses.length} responses, ${total} bytes transferred (wasm ${wasm[0].bytes}), first plot after ${v.firstPlotMs} ms`);
  assert.ok(total <= BUDGET, `transferred ${total} bytes > ${BUDGET}`);
  assert.deepEqual(v.errors, []);
  await context.close();
});

/** A raw GET of `rel` with `headers`: {status, headers, bytes} (node's http: no decoding). */
function get(rel, headers = {}) {
  return new Promise((resolve, reject) => {
    http.get(new URL(rel, session.url), { headers }, (res) => {
      const parts = [];
      res.on('data', (d) => parts.push(d));
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, bytes: Buffer.concat(parts) }));
    }).on('error', reject);
  });
}

test('the server sends validators and answers them with 304, and compresses as asked', async () => {
  const plain = await get('pkg/geophase_bg.wasm');
  assert.equal(plain.status, 200);
  assert.equal(plain.headers['content-encoding'], undefined, 'identity without Accept-Encoding');
  assert.equal(plain.bytes.subarray(0, 4).toString('latin1'), '\0asm');
  const { etag, 'last-modified': lastModified } = plain.headers;
  assert.ok(etag && lastModified);
  assert.equal((await get('pkg/geophase_bg.wasm', { 'If-None-Match': etag })).status, 304);
  assert.equal((await get('pkg/geophase_bg.wasm', { 'If-Modified-Since': lastModified })).status, 304);
  const br = await get('pkg/geophase_bg.wasm', { 'Accept-Encoding': 'gzip, deflate, br' });
  assert.equal(br.headers['content-encoding'], 'br');
  assert.ok(zlib.brotliDecompressSync(br.bytes).equals(plain.bytes), 'brotli body decodes to the file');
  const gz = await get('main.js', { 'Accept-Encoding': 'gzip' });
  assert.equal(gz.headers['content-encoding'], 'gzip');
  assert.equal(gz.headers.vary, 'Accept-Encoding');
  assert.ok(zlib.gunzipSync(gz.bytes).length > gz.bytes.length);
});

test('the first plot at 10 Mbit/s (throttled) is printed for bench/PAGE.md', async () => {
  let t0;
  const { page, context } = await openPage(session, {
    context: { serviceWorkers: 'block' },
    beforeGoto: async (p) => {
      const cdp = await p.context().newCDPSession(p);
      await cdp.send('Network.enable');
      // 10 Mbit/s down, 5 up, 40 ms round trip; the cache off, as for a first visit.
      await cdp.send('Network.emulateNetworkConditions', { offline: false, latency: 40, downloadThroughput: 10e6 / 8, uploadThroughput: 5e6 / 8 });
      await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
      t0 = Date.now();
    },
  });
  await page.waitForFunction(() => document.getElementById('height-canvas').dataset.plot, null, { timeout: SETTLE_MS });
  console.log(`first plot at 10 Mbit/s: ${Date.now() - t0} ms`);
  await context.close();
});

test('a second visit works offline (service worker)', async () => {
  const context = await session.browser.newContext();
  const first = await visit(context);
  assert.equal(first.state.state, 'idle', first.state.errors);
  await first.page.waitForFunction(() => Number(document.body.dataset.offline) > 0, null, { timeout: SETTLE_MS });
  // The server goes away: every request of the second visit must be answered by the cache.
  session.server.kill();
  await new Promise((r) => session.server.once('exit', r));
  const { page, errors } = await openPage(session, { context });
  const s = await settled(page, SETTLE_MS);
  assert.equal(s.state, 'idle', s.errors);
  assert.ok(await page.$eval('#height-canvas', (el) => Boolean(el.dataset.plot)), 'the height map is drawn');
  assert.match(await page.$eval('#gm-dx', (el) => el.dataset.value), /^\d/);
  assert.deepEqual(errors, []);
  await context.close();
});
