// The page and the CLI take every substrate default from the bindings' catalogue
// (crate/src/physics/substrate.rs, through `substrates()`), and Rust builds its laws from the
// same catalogue. This checks the wiring end to end in node against pkg-node (the same
// wasm): a prediction with every catalogue parameter given explicitly at its default equals one
// with none given, for every law alone and under sidewinding contact; a preset's resolved
// `values` (what the page's inputs show) reproduce the preset's own prediction.
// Needs `make build`. Run: node --test tests/e2e/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const gp = createRequire(import.meta.url)(path.join(ROOT, 'pkg-node', 'geophase.js'));
const { makeCatalogue } = await import(path.join(ROOT, 'www', 'catalogue.js'));
const cat = makeCatalogue(gp.substrates());

const GAIT = { amplitude: 5, offset: 0, grid: 9, steps: 60, waves: 1 };
const same = (got, want, what) => {
  for (const k of ['geometric', 'rft']) {
    for (const c of ['dx', 'dy', 'dtheta']) assert.equal(got[k][c], want[k][c], `${what}: ${k}.${c}`);
  }
};

const cases = [...cat.laws.map((l) => [l.name, undefined]), ...cat.laws.map((l) => ['sidewinding', l.name])];
for (const [substrate, base] of cases) {
  test(`catalogue defaults are the binding defaults: ${substrate}${base ? ` on ${base}` : ''}`, () => {
    const bare = { substrate, ...(base ? { base_substrate: base } : {}) };
    const explicit = { ...bare };
    for (const p of cat.paramsOf(substrate, base)) explicit[p.key] = p.default;
    same(gp.predict({ ...explicit, ...GAIT }), gp.predict({ ...bare, ...GAIT }), 'explicit defaults');
  });
}

test('every catalogue entry is documented and in range, and the body defaults are there', () => {
  assert.deepEqual(cat.substrates.map((s) => s.name), ['viscous', 'granular-subsurface', 'granular-surface', 'coulomb', 'sidewinding']);
  for (const s of cat.substrates) {
    assert.ok(Number.isInteger(s.interactive_grid) && s.interactive_grid % 2 === 1, `${s.name} grid`);
    for (const p of s.params) {
      assert.ok(Number.isFinite(p.default) && p.default <= p.max && (p.min_exclusive ? p.default > p.min : p.default >= p.min), `${s.name}.${p.key}`);
      assert.ok(p.description && p.label && p.source, `${s.name}.${p.key} documented`);
    }
  }
  assert.deepEqual(cat.body.map((p) => p.key), ['waves', 'segments', 'directions']);
});

for (const preset of gp.presets()) {
  test(`preset ${preset.name}: its shown values reproduce it`, () => {
    const values = { substrate: preset.params.substrate, waves: preset.waves, ...preset.values };
    if (preset.params.base_substrate) values.base_substrate = preset.params.base_substrate;
    // A 9-node grid is too coarse for sidewinding contact (most of the gait lies on masked
    // nodes and predict refuses it): 21 nodes, the page's own grid for that substrate.
    const grid = preset.params.substrate === 'sidewinding' ? 21 : 9;
    const shown = { ...values, amplitude: preset.amplitude, grid, steps: 40 };
    same(gp.predict(shown), gp.predict({ preset: preset.name, amplitude: preset.amplitude, grid, steps: 40 }), preset.name);
  });
}
