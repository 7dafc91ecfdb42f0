// HDF5 pose files through the CLI (`pca`), on the real files in ../shared/data/hdf5_examples
// (see the README there): each loads with its format, units and frame rate named in
// `sources`, twins give the same PCA as their CSV, `--nodes` picks and orders body parts, and
// bad HDF5 is refused with exit 2 and one line naming the file and the reason.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT, json, fails } from './helpers.mjs';

const DATA = path.join(ROOT, '..', 'shared', 'data');
const H5 = (name) => path.join(DATA, 'hdf5_examples', name);
const have = fs.existsSync(path.join(DATA, 'hdf5_examples'));
const skip = have ? false : `shared data not found at ${DATA}`;

test('WormPose .h5 gives the PCA of its CSV twin, with its frame rate', { skip }, () => {
  const h5 = json('pca', H5('wormpose_features.h5'));
  const csv = json('pca', path.join(DATA, 'wormpose_sample_skeletons', 'skeletons_long.csv'));
  // Same skeletons (README): every count and number agrees; the CSV prints the same doubles.
  for (const k of ['frames_total', 'frames_used', 'frames_missing', 'points']) assert.equal(h5[k], csv[k], k);
  assert.ok(Math.abs(h5.body_length - csv.body_length) < 1e-9, `${h5.body_length} vs ${csv.body_length}`);
  h5.variance_fraction.slice(0, 4).forEach((v, i) => assert.ok(Math.abs(v - csv.variance_fraction[i]) < 1e-12, `mode ${i + 1}`));
  assert.deepEqual(h5.sources.map((s) => [s.format, s.units, s.fps]), [['WormPose HDF5', 'px', 15]]);
});

test('DeepLabCut .h5 is read like its CSV twin; --nodes picks and orders body parts', { skip }, () => {
  // The labelled mouse frames have 4 body parts (snout, leftear, rightear, tailbase), the
  // fewest a midline may have; both files hold the same doubles, so the numbers are equal.
  const h5 = json('pca', H5('dlc_CollectedData_Pranav.h5'), '--min-likelihood', '0');
  const csv = json('pca', path.join(DATA, 'dlc_format_examples', 'CollectedData_Pranav.csv'), '--min-likelihood', '0');
  for (const k of ['frames_total', 'frames_used', 'body_length']) assert.equal(h5[k], csv[k], k);
  assert.equal(h5.sources[0].format, 'DeepLabCut HDF5');
  assert.deepEqual(h5.sources[0].nodes, ['snout', 'leftear', 'rightear', 'tailbase']);
  const e = fails(2, 'pca', H5('dlc_CollectedData_Pranav.h5'), '--nodes', 'snout,tail');
  assert.match(e, /dlc_CollectedData_Pranav\.h5 has no node `tail` \(its nodes: snout, leftear, rightear, tailbase\)/);
  const r = json('pca', H5('dlc_CollectedData_Pranav.h5'), '--min-likelihood', '0', '--nodes', 'tailbase,rightear,leftear,snout');
  assert.deepEqual(r.sources[0].nodes, ['tailbase', 'rightear', 'leftear', 'snout']);
});

test('SLEAP files load: analysis (24 nodes, 27 tracks) and the .slp it was exported from', { skip }, () => {
  const a = json('pca', H5('sleap_centered_pair_standard.analysis.h5'), '--points', '24');
  const s = json('pca', H5('sleap_centered_pair_predictions.slp'), '--points', '24');
  assert.equal(a.sources[0].format, 'SLEAP analysis HDF5');
  assert.equal(s.sources[0].format, 'SLEAP .slp');
  assert.equal(a.sources[0].nodes.length, 24);
  assert.deepEqual(s.sources[0].nodes, a.sources[0].nodes);
  assert.equal(a.frames_total, s.frames_total);
  assert.equal(a.frames_used, s.frames_used);
  assert.ok(Math.abs(a.body_length - s.body_length) < 1e-9);
});

test('Tierpsy featuresN is in micrometres: its body length is 4 x that of the skeletons file', { skip }, () => {
  const um = json('pca', H5('tierpsy_featuresN.hdf5'));
  const px = json('pca', H5('tierpsy_skeletons.hdf5'));
  assert.deepEqual(um.sources.map((s) => [s.format, s.units, s.fps]), [['Tierpsy featuresN HDF5', 'µm', 30]]);
  assert.deepEqual(px.sources.map((s) => [s.format, s.units, s.fps]), [['Tierpsy skeletons HDF5', 'px', 30]]);
  // make_tierpsy.py: micrometres = pixels x 4 (microns_per_pixel), written as float32, so the
  // ratio holds to float32's 6e-8 relative rounding of each coordinate.
  assert.ok(Math.abs(um.body_length / px.body_length - 4) < 1e-5, `${um.body_length} / ${px.body_length}`);
  assert.equal(um.frames_used, px.frames_used);
});

test('files with 2 nodes load and are refused by the PCA for their point count', { skip }, () => {
  for (const f of ['0.3.0_poseestimation_one_camera.nwb', 'sleap_simple_matlab.analysis.h5', 'sleap_typical.slp']) {
    const e = fails(2, 'pca', H5(f));
    assert.match(e, new RegExp(`${f.replace(/\./g, '\\.')}: frame .*2 points per frame, at least 4 are needed`));
  }
});

test('bad HDF5 is refused with exit 2, the file and the reason', () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-h5-'));
  try {
    const cut = path.join(dir, 'cut.h5');
    fs.writeFileSync(cut, Buffer.concat([Buffer.from([0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a]), Buffer.alloc(40)]));
    assert.match(fails(2, 'pca', cut), /cut\.h5: not a readable HDF5 file .*truncated/);
    if (have) {
      const half = path.join(dir, 'half.h5');
      const b = fs.readFileSync(H5('wormpose_features.h5'));
      fs.writeFileSync(half, b.subarray(0, b.length >> 1));
      assert.match(fails(2, 'pca', half), /half\.h5: /);
    }
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
});
