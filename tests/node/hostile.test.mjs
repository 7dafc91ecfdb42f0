// Hostile inputs through the CLI: each is refused with exit 2 and a single
// stderr line that names the file and says why, or loads; none gives exit 1 (a bug).
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fails, json } from './helpers.mjs';

const TMP = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-cli-hostile-'));
after(() => fs.rmSync(TMP, { recursive: true, force: true }));

function file(name, content) {
  const p = path.join(TMP, name);
  fs.writeFileSync(p, content);
  return p;
}

/** A long CSV of `frames` frames of `m` points on a travelling sine (a real undulation). */
function wave(frames, m, header = 'frame,point,x,y', eol = '\n') {
  const rows = [header];
  for (let f = 0; f < frames; f++) {
    for (let j = 0; j < m; j++) {
      const x = j / (m - 1);
      rows.push(`${f},${j},${x},${0.1 * Math.sin(2 * Math.PI * x - 0.4 * f)}`);
    }
  }
  return rows.join(eol) + eol;
}

const cases = [
  ['empty', 'empty.csv', '', /empty\.csv is empty, not a midline file$/],
  ['PNG', 'picture.png', Buffer.from('89504e470d0a1a0a0000000d494844520000', 'hex'), /picture\.png is a PNG image, not a midline file$/],
  ['binary', 'blob.csv', Buffer.from([1, 0, 2, 0, 0xff]), /blob\.csv is binary data, not a midline file$/],
  ['truncated JSON', 'cut.json', '{"format": "geophase-midlines/1",\n"trials": [', /cut\.json:2: invalid JSON/],
  ['one point per frame', 'one.csv', 'frame,point,x,y\n0,0,1,2\n1,0,1,3\n', /one\.csv: frame 0 .*1 points per frame, at least 4 are needed/],
  ['one frame', 'f1.csv', wave(1, 10), /f1\.csv: at least 2 frames are needed \(found 1 usable of 1/],
  ['all NaN', 'nan.csv', 'frame,point,x,y\n' + [0, 1].flatMap((f) => [0, 1, 2, 3].map((j) => `${f},${j},NaN,NaN`)).join('\n') + '\n',
    /nan\.csv: at least 2 frames are needed \(found 0 usable of 2: 2 have a missing point/],
  ['Inf', 'inf.csv', wave(3, 5).replace('0.25,', 'Infinity,'), /inf\.csv:3: field `x`: (infinite value|`Infinity` is not a number)/],
  ['1.5e150', 'big.csv', wave(3, 5).replace('0.25,', '1.5e150,'), /big\.csv:3: field `x`: 1\.5e150 is beyond ±1e100/],
  ['duplicated points', 'dup.csv', 'frame,point,x,y\n' + [0, 1, 2].flatMap((f) => [0, 0, 1, 2, 3].map((x, j) => `${f},${j},${x},${Math.sin(x + f)}`)).join('\n') + '\n',
    /dup\.csv: at least 2 frames .* 3 are degenerate; first degenerate frame: .*point 1 duplicates point 0/],
  ['mixed point counts', 'mixed.csv', wave(2, 5) + '2,0,0,0\n2,1,1,0\n2,2,2,0\n2,3,3,0\n', /mixed\.csv: frame 2 \(line\/record 12\) has 4 points, earlier frames have 5/],
  ['wrong column names', 'cols.csv', 'f,point,x,y\n0,0,1,2\n', /cols\.csv:1: no frame \(`frame`, `t` or `time`\) column in the header$/],
  ['CRLF line numbers', 'crlf.csv', 'frame,point,x,y\r\n0,0,1,2\r\n0,1,oops,2\r\n', /crlf\.csv:3: field `x`: `oops` is not a number/],
  ['NUL early (binary)', 'nul.csv', Buffer.from('frame,point,x,y\n0,0,1\u0000,2\n'), /nul\.csv is binary data, not a midline file$/],
  // Past the 8 KiB probe a NUL is a bad cell, echoed escaped.
  ['NUL in a cell', 'late.csv', wave(400, 4) + '400,0,1\u0000,2\n', /late\.csv:1602: field `x`: `1\\u\{0\}` is not a number/],
];

for (const [what, name, content, message] of cases) {
  test(`pca refuses ${what}: exit 2 and says why`, () => {
    const line = fails(2, 'pca', file(name, content));
    assert.match(line, message);
    assert.doesNotMatch(line, /[\u0000-\u0008\u000b-\u001f]/, 'no raw control characters echoed');
  });
}

test('pca --lambda-s-mode user --lambda-s 1e300 is a parameter error, exit 2', () => {
  const line = fails(2, 'pca', file('w.csv', wave(20, 12)), '--lambda-s-mode', 'user', '--lambda-s', '1e300');
  // Named by the flag the user wrote (the bindings say `lambda_s`).
  assert.match(line, /--lambda-s.*body lengths/);
});

test('a byte order mark and CRLF endings load like the plain file', () => {
  const plain = json('pca', file('p.csv', wave(20, 12)));
  const bom = json('pca', file('b.csv', '\ufeff' + wave(20, 12, 'frame,point,x,y', '\r\n')));
  assert.deepEqual(bom.variance_fraction, plain.variance_fraction);
  assert.deepEqual(plain.warnings, [], 'a clean undulation has no warning');
});

test('10^6 points in one frame load', () => {
  const r = json('pca', file('million.csv', wave(2, 1_000_000)));
  assert.equal(r.frames_used, 2);
});

test('files in mm and px together are warned about inside the JSON', () => {
  const r = json('pca', file('a.csv', wave(20, 12, 'frame,point,x_mm,y_mm')), file('b.csv', wave(20, 12, 'frame,point,x_px,y_px')));
  assert.ok(r.warnings.some((w) => /files disagree in length units/.test(w)), JSON.stringify(r.warnings));
});

test('an amplitude far beyond the body is refused naming it, exit 2', () => {
  // Amplitude 1e300 gave finite body velocities whose cycle overflows f64 (NaN, printed null,
  // with exit 0); the body crosses itself long before (physics/coiling.rs), and that refusal
  // comes first, before any solve.
  const line = fails(2, 'predict', '--substrate', 'viscous', '--amplitude', '1e300');
  assert.match(line, /--amplitude: 1e?0*.*puts the body through itself.*coils above about 13\.\d/);
});
