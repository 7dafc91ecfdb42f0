// The page's module layout (www/), read from its source: no import cycle among its modules,
// the DOM helper `$` defined in one module only, and nothing of node's inside the web root
// (the CLI is cli/, its wasm build pkg-node/), so that www/ is exactly the hostable site.
// Needs no build: it reads the source files only (www/pkg/, generated, is skipped).
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT } from './helpers.mjs';

const WWW = path.join(ROOT, 'www');

/** Every file under `dir`, relative to www/ with '/', without the generated bindings. */
function files(dir = WWW) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const abs = path.join(dir, e.name);
    const rel = path.relative(WWW, abs).split(path.sep).join('/');
    if (e.isDirectory()) return rel === 'pkg' ? [] : files(abs);
    return [rel];
  });
}

/** The relative modules a source imports (static `import ... from`, `export ... from`, and
 *  `import('...')` with a literal), resolved to paths relative to www/. */
export function importsOf(rel, text) {
  const specs = [
    ...text.matchAll(/^\s*(?:import|export)\s[^'"]*?\bfrom\s*['"]([^'"]+)['"]/gm),
    ...text.matchAll(/^\s*import\s*['"]([^'"]+)['"]/gm),
    ...text.matchAll(/\bimport\(\s*['"]([^'"]+)['"]\s*\)/g),
  ].map((m) => m[1]);
  return specs.filter((s) => s.startsWith('.')).map((s) => path.posix.normalize(path.posix.join(path.posix.dirname(rel), s)));
}

/** The first import cycle of a graph (module -> modules it imports), as a path, or null. */
export function findCycle(graph) {
  const state = new Map(); // module -> 'open' | 'done'
  const stack = [];
  const visit = (m) => {
    if (state.get(m) === 'done') return null;
    if (state.get(m) === 'open') return [...stack.slice(stack.indexOf(m)), m];
    state.set(m, 'open');
    stack.push(m);
    for (const next of graph.get(m) ?? []) {
      const cycle = visit(next);
      if (cycle) return cycle;
    }
    stack.pop();
    state.set(m, 'done');
    return null;
  };
  for (const m of graph.keys()) {
    const cycle = visit(m);
    if (cycle) return cycle;
  }
  return null;
}

const sources = files().filter((f) => f.endsWith('.js'));
const text = new Map(sources.map((f) => [f, fs.readFileSync(path.join(WWW, f), 'utf8')]));

test('the cycle finder finds a cycle and passes a tree (so that the check below can fail)', () => {
  assert.deepEqual(findCycle(new Map([['a', ['b']], ['b', ['c']], ['c', ['a']]])), ['a', 'b', 'c', 'a']);
  assert.equal(findCycle(new Map([['a', ['b', 'c']], ['b', ['c']], ['c', []]])), null);
  assert.deepEqual(importsOf('panels/x.js', "import { a } from '../dom.js';\nexport { b } from './y.js';"), ['dom.js', 'panels/y.js']);
});

test('no import cycle among the modules of www/', () => {
  const graph = new Map(sources.map((f) => [f, importsOf(f, text.get(f)).filter((m) => !m.startsWith('pkg/'))]));
  for (const [f, deps] of graph) for (const d of deps) assert.ok(text.has(d), `${f} imports ${d}, which does not exist`);
  const cycle = findCycle(graph);
  assert.equal(cycle, null, `import cycle: ${cycle?.join(' -> ')}`);
});

test('the DOM helper $ is defined once, in www/dom.js', () => {
  const definitions = sources.filter((f) => /(?:const|let|var)\s+\$\s*=|function\s+\$\s*\(/.test(text.get(f)));
  assert.deepEqual(definitions, ['dom.js']);
});

test('www/ holds nothing of node: no CLI, no node build, no package.json', () => {
  const all = files();
  const node = all.filter((f) => /^cli\/|^pkg-node\/|\.mjs$|(^|\/)package\.json$/.test(f));
  assert.deepEqual(node, [], 'www/ is the site: the CLI is cli/, its wasm build pkg-node/ (a stale www/pkg-node of an older build can go)');
  assert.ok(fs.existsSync(path.join(ROOT, 'cli', 'geophase.mjs')), 'the CLI is cli/geophase.mjs');
});

/** Module-level mutable state of a source: top-level `let`/`var`, top-level `new Map()` (Set,
 *  WeakMap, WeakSet, Array), and top-level `const` tables that the file mutates (`.set(`,
 *  `.push(`, `x[k] =`, `x.k =`, ...). Top level is column 0 (the page's style: every
 *  declaration inside a function is indented). A declaration preceded by a comment line
 *  `// module-state: <why>` is allowed (a pure memo of an immutable input); state belongs in a
 *  `createX(deps)` factory that main.js calls once. Returns [{line, name, why}]. */
export function moduleState(text) {
  const lines = text.split('\n');
  const allowed = (i) => i > 0 && /^\/\/ module-state: \S/.test(lines[i - 1]);
  const found = [];
  lines.forEach((line, i) => {
    const decl = line.match(/^(?:export\s+)?(let|var|const)\s+([A-Za-z_$][\w$]*)\s*=?\s*(.*)$/);
    if (!decl || allowed(i)) return;
    const [, kind, name, init] = decl;
    if (kind !== 'const') return found.push({ line: i + 1, name, why: `top-level ${kind}` });
    if (/^new\s+(Map|Set|WeakMap|WeakSet|Array)\b/.test(init)) return found.push({ line: i + 1, name, why: 'top-level collection' });
    if (!/^[[{]/.test(init)) return undefined;
    const esc = name.replace(/\$/g, '\\$');
    const mutation = new RegExp(`(?<![\\w$.])${esc}\\s*(?:\\.\\s*(?:set|add|push|pop|shift|unshift|splice|delete|clear|sort|reverse|fill)\\s*\\(|(?:\\[[^\\]]*\\]|\\.[\\w$]+)\\s*(?:[-+*/%&|^]|\\?\\?|\\|\\||&&)?=(?!=))`);
    if (lines.some((l, j) => j !== i && mutation.test(l))) found.push({ line: i + 1, name, why: 'top-level table that the module mutates' });
    return undefined;
  });
  return found;
}

test('the state finder finds module-level state and passes factories and tables (so that the check below can fail)', () => {
  const names = (t) => moduleState(t).map((f) => f.name);
  assert.deepEqual(names('let count = 0;\nexport let x;\nvar y = 1;'), ['count', 'x', 'y']);
  assert.deepEqual(names("const cache = new Map();\nconst seen = new Set();"), ['cache', 'seen']);
  assert.deepEqual(names("const TABLE = { a: 1 };\nfunction f(k) {\n  TABLE[k] = 2;\n}"), ['TABLE']);
  assert.deepEqual(names("const LIST = [];\nexport const add = (v) => LIST.push(v);"), ['LIST']);
  assert.deepEqual(names("const TABLE = { a: 1 };\nconst ok = TABLE.a === 1;\nconst LIST = [1, 2];\nconst y = LIST.map((v) => v);"), []);
  assert.deepEqual(names('export function createX() {\n  let n = 0;\n  const m = new Map();\n  return { m, n };\n}'), []);
  assert.deepEqual(names('// module-state: a memo of a constant\nlet tolerance;\nlet other;'), ['other']);
});

test('no module-level mutable state in www/ (controllers are createX(deps) factories; memos carry a module-state comment)', () => {
  const found = sources.flatMap((f) => moduleState(text.get(f)).map((s) => `${f}:${s.line} ${s.name} (${s.why})`));
  assert.deepEqual(found, [], 'move the state into the module\'s createX(deps) factory, or justify a pure memo with a `// module-state: <why>` comment line above it');
});
