// Figures fit to publish, checked on the SVG the exports write (the same Rust plot as the
// canvas): tick labels in plain notation or one exponent per axis, never round-off such as
// "3.47e-18", "0.00e0" or "-0.0", and no two tick labels overlapping (their boxes measured by
// the browser). The built-in example's θ map is zero on the w1 axis by symmetry, so its colour
// bar centre is round-off: the case the zero rule exists for. Serves www/ like page.test.mjs.
// Needs `make build`.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { openPage, settled, startBrowser } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const SETTLE_MS = 180_000;
const NUMBER = /^[−-]?\d+(\.\d+)?(e[−-]?\d+)?$/;

let session;
let page;

before(async () => {
  session = await startBrowser(ROOT);
  ({ page } = await openPage(session, { context: { viewport: { width: 1440, height: 1000 }, acceptDownloads: true } }));
  const s = await settled(page, SETTLE_MS);
  assert.equal(s.state, 'idle', s.errors);
});

after(() => session?.close());

async function download(testid) {
  const [d] = await Promise.all([page.waitForEvent('download'), page.click(`[data-testid="${testid}"]`)]);
  return fs.readFileSync(await d.path(), 'utf8');
}

/** The numeric labels of `svg` with their boxes, as the browser lays them out. */
function labels(svg) {
  return page.evaluate((text) => {
    const host = document.createElement('div');
    host.innerHTML = text; // the test's own export, shown only to measure it
    document.body.append(host);
    const out = [...host.querySelectorAll('text')].map((t) => {
      const b = t.getBoundingClientRect();
      return { text: t.textContent.trim(), left: b.left, right: b.right, top: b.top, bottom: b.bottom };
    });
    host.remove();
    return out;
  }, svg);
}

const overlap = (a, b) => a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5;

for (const [component, testid] of [['theta', 'export-height-svg'], ['x', 'export-height-svg'], [null, 'export-performance-svg']]) {
  test(`${testid}${component ? ` (${component})` : ''}: plain tick labels, no round-off, none overlapping`, async () => {
    if (component) {
      await page.selectOption('#component', component);
      await settled(page, SETTLE_MS);
    }
    const all = await labels(await download(testid));
    const numbers = all.filter((l) => NUMBER.test(l.text));
    assert.ok(numbers.length >= 8, `tick labels found: ${numbers.map((l) => l.text).join(' ')}`);
    for (const l of numbers) {
      assert.doesNotMatch(l.text, /^[−-]0(\.0*)?$|e[−-]?1[0-9]$|^0\.0+e0$/, `round-off printed as a tick: ${l.text}`);
    }
    for (let i = 0; i < numbers.length; i++) {
      for (let j = i + 1; j < numbers.length; j++) {
        assert.ok(!overlap(numbers[i], numbers[j]), `"${numbers[i].text}" overlaps "${numbers[j].text}"`);
      }
    }
  });
}
