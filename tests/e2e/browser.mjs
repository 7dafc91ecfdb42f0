// Shared by the page tests: the static server (scripts/serve.mjs on a free port), headless
// Chromium through playwright-core (the system browser, no download), and canvas read-outs.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';

/** Where a test saves the screenshot `name` that the README shows: docs/ when
 *  GEOPHASE_UPDATE_DOCS=1 (refreshing them is a deliberate step, so that a test run leaves the
 *  checkout clean), else the ignored tests/e2e/artifacts/. */
export function docImage(root, name) {
  const dir = process.env.GEOPHASE_UPDATE_DOCS === '1' ? path.join(root, 'docs') : path.join(root, 'tests', 'e2e', 'artifacts');
  fs.mkdirSync(dir, { recursive: true });
  return path.join(dir, name);
}

/** Serves www/ of the checkout at `root`; resolves to {child, url}. */
export function startServer(root) {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [path.join(root, 'scripts', 'serve.mjs')], {
      env: { ...process.env, PORT: '0', HOST: '127.0.0.1' },
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let out = '';
    const timer = setTimeout(() => reject(new Error(`server did not start: ${out}`)), 15_000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (m) {
        clearTimeout(timer);
        resolve({ child, url: m[0] });
      }
    });
    child.stderr.on('data', (d) => { out += d; });
    child.on('exit', (code) => reject(new Error(`server exited with ${code}: ${out}`)));
  });
}

/** Debian's Chromium, headless, with the flags this machine's closed network needs. */
export function launchChromium() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
}

/** Pixels of a canvas that differ from its background (the plots fill white). */
export function pixels(page, id) {
  return page.evaluate((canvasId) => {
    const c = document.getElementById(canvasId);
    const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let inked = 0;
    let hash = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - 255) + Math.abs(data[i + 1] - 255) + Math.abs(data[i + 2] - 255) > 24) inked++;
      hash = (Math.imul(hash, 31) + (data[i] << 16 | data[i + 1] << 8 | data[i + 2])) | 0;
    }
    const r = c.getBoundingClientRect();
    return { width: c.width, height: c.height, cssWidth: r.width, cssHeight: r.height, inked, hash, total: c.width * c.height };
  }, id);
}

/** Wait until canvas `id` shows something other than the picture with hash `hash`. */
export function changedFrom(page, id, hash, timeout) {
  return page.waitForFunction(({ canvasId, old }) => {
    const c = document.getElementById(canvasId);
    const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let h = 0;
    for (let i = 0; i < data.length; i += 4) h = (Math.imul(h, 31) + (data[i] << 16 | data[i + 1] << 8 | data[i + 2])) | 0;
    return h !== old;
  }, { canvasId: id, old: hash }, { timeout, polling: 50 });
}

/** Wait until at least `minStarted` jobs have started and every job that www/status.js
 *  counts on <body> has ended; resolves to {state, errors} (state `idle` or `error`). */
export async function settled(page, timeout, minStarted = 1) {
  await page.waitForFunction((min) => {
    const b = document.body.dataset;
    return Number(b.started) >= min && b.done === b.started && (b.state === 'idle' || b.state === 'error');
  }, minStarted, { timeout, polling: 100 });
  return page.evaluate(() => ({ state: document.body.dataset.state, errors: document.getElementById('errors').textContent }));
}

/** The server and Chromium for one test file: resolves to {browser, server, url, close()}. */
export async function startBrowser(root) {
  const { child: server, url } = await startServer(root);
  const browser = await launchChromium();
  return { browser, server, url, close: async () => { await browser.close(); server.kill(); } };
}

/**
 * Opens the page in `session` (startBrowser) and loads it: resolves to {page, context,
 * errors}. `context` is a BrowserContext to open it in, or the options of a new one;
 * `errors` the array that collects the page's uncaught errors; `beforeGoto(page)` attaches
 * listeners before the page loads. It does not wait for the page to settle: each test says
 * what it waits for (`settled`).
 */
export async function openPage(session, { context = {}, errors = [], beforeGoto } = {}) {
  const ctx = typeof context.newPage === 'function' ? context : await session.browser.newContext(context);
  const page = await ctx.newPage();
  page.on('pageerror', (e) => errors.push(String(e)));
  await beforeGoto?.(page);
  await page.goto(session.url);
  return { page, context: ctx, errors };
}
