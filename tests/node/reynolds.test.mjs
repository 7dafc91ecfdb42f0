// The observed swimmer's Reynolds number in water in `observe` (crate/src/kinematics/reynolds.rs):
// from the file's length unit and times only, with the note that RFT does not apply above 1.
// Needs `make build` and ../shared/data (skipped without it).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, json } from './helpers.mjs';

const DATA = path.join(ROOT, '..', 'shared', 'data');
const LAMPREY = path.join(DATA, 'lamprey_midline_tytell', 'lampreydata.csv');
const LAMPREY_WCON = path.join(DATA, 'lamprey_midline_tytell', 'lamprey_midline.wcon');
const WORMPOSE = path.join(DATA, 'wormpose_sample_skeletons', 'skeletons_long.csv');
const skip = [LAMPREY, LAMPREY_WCON, WORMPOSE].every((f) => fs.existsSync(f)) ? false : `shared data not found at ${DATA}`;
/** Water at 20 °C, m²/s (the value the crate documents, from the CRC Handbook). */
const NU = 1.004e-6;

test('the lamprey (mm, 50 Hz) has Re ≈ 4 × 10⁴ in water, and observe says RFT does not apply', { skip }, () => {
  for (const file of [LAMPREY, LAMPREY_WCON]) {
    const o = json('observe', file);
    assert.equal(o.length_unit, 'mm');
    assert.equal(o.time_unit, 's');
    // Re = U L / ν with U = speed (BL/s) × L and L in metres: the report's own numbers.
    const l = o.body_length * 1e-3;
    const want = (o.speed.mean * l * l) / NU;
    assert.ok(Math.abs(o.reynolds.value / want - 1) < 1e-12, `${o.reynolds.value} vs ${want}`);
    assert.equal(o.reynolds.viscosity, NU);
    // Tytell's lamprey swims at ~1.75 BL/s with a 155 mm body (README): Re = 1.75 · 0.155² / ν
    // ≈ 4.2e4, the inertial regime of anguilliform swimmers (10³–10⁵).
    assert.ok(o.reynolds.value > 1e4 && o.reynolds.value < 1e5, String(o.reynolds.value));
    assert.match(o.reynolds.note, /resistive force theory assumes Re ≪ 1/);
    assert.ok(o.warnings.includes(o.reynolds.note), 'the note is among the warnings');
  }
});

test('pixels and frames (the WormPose skeletons) give no Reynolds number and no note', { skip }, () => {
  const o = json('observe', WORMPOSE);
  assert.equal(o.length_unit, 'px');
  assert.equal(o.reynolds, null);
  assert.deepEqual(o.warnings, []);
});
