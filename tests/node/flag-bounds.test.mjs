// Every numeric flag of every command at the bounds of its range, in-process through the CLI's
// parser and each command's `check` (the bindings' `work`: every check before the first solve,
// solving nothing). A value just inside each bound is accepted; a value just outside is refused
// with exit 2 and one line that names the flag the user wrote (not a binding key such as
// `points` or `from`) and states the range. The ranges come from the bindings only: the
// substrate catalogue (`substrates()`), `analysis_options()` with its `ranges` (each the
// constant its Rust check reads); flags without a range of their own are bounded by their
// parser's sign (> 0, >= 0), and at an absurd size must be accepted or refused naming the flag.
// The same refusals through the CLI's real path (`run`) with every solving binding replaced by
// one that fails the test: a refused value never starts work.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { COMMANDS, prepare, failure, run, inWordsOf } from '../../cli/main.mjs';
import { FLAGS, SUBSTRATES } from '../../cli/flags.mjs';
import { T } from '../../cli/types.mjs';
import { load, CATALOGUE, OPTIONS } from '../../cli/bindings.mjs';

const g = load();
const DIR = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-flag-bounds-'));
const TINY = path.join(DIR, 'tiny.csv');
fs.writeFileSync(TINY, g.example_csv({ trials: 1, frames: 12, points: 12 }));

/** A valid, cheap command line per command that takes numeric flags (the flag walked is
 *  added to it, or replaces its own value). */
const BASE = {
  connection: ['--substrate', 'viscous', '--w1', '1', '--w2', '1'],
  height: ['--substrate', 'viscous', '--range', '4', '--grid', '5'],
  predict: ['--substrate', 'viscous', '--amplitude', '4'],
  sweep: ['--substrate', 'viscous', '--amplitudes', '2:4:2'],
  'gait-integral': ['--substrate', 'viscous', '--gait', 'circle:4'],
  curve: ['--substrate', 'viscous', '--kind', 'amplitude'],
  optimize: ['--substrate', 'viscous', '--objective', 'x'],
  simulate: ['--substrate', 'viscous', '--amplitude', '4', '--export-midlines', path.join(DIR, 'out.json')],
  calibrate: ['--substrate', 'viscous', '--fit', 'drag_ratio', '--waves', '1', '--amplitude', '4', '--observed', '0.05'],
  pca: [TINY],
  observe: [TINY],
};

// ---------- the ranges, from the bindings ----------
const R = OPTIONS.ranges;
const counts = ([lo, hi]) => ({ lo, hi, integer: true });
const entry = (p) => ({ lo: p.min, hi: p.max, loOpen: p.min_exclusive, integer: p.key === 'segments' || p.key === 'directions' });
const byKey = (s, key) => CATALOGUE.substrates.find((x) => x.name === s).params.find((p) => p.key === key);

/** Bounded flags outside the catalogue: where the bindings keep each one's range. */
const SOURCES = {
  grid: () => counts(OPTIONS.grid_nodes),
  steps: () => counts(R.steps),
  samples: () => counts(R.curve_points),
  order: () => counts(R.optimize.order),
  iterations: () => counts(R.optimize.iterations),
  points: () => counts(R.pca.points),
  modes: () => counts(R.pca.modes),
  'density-grid': () => counts(R.pca.density_grid),
  'fill-gaps': () => counts(R.pca.fill_gaps),
  'num-cycles': () => counts(R.world.cycles),
  'frames-per-cycle': () => counts(R.world.frames_per_cycle),
  substeps: () => counts(R.world.substeps),
  smooth: () => ({ lo: R.pca.smooth[0], hi: R.pca.smooth[1] }),
  'min-likelihood': () => entry(CATALOGUE.min_likelihood),
  'drag-ratios': () => entry(byKey('viscous', 'drag_ratio')),
};

/** The range of `--mu` on `substrate`: the shorthand's own, within every coefficient it fills. */
function muRange(substrate) {
  const r = entry(CATALOGUE.mu);
  for (const p of CATALOGUE.substrates.find((x) => x.name === substrate).params.filter((q) => q.key.startsWith('mu_'))) {
    if (p.min > r.lo || (p.min === r.lo && p.min_exclusive)) Object.assign(r, { lo: p.min, loOpen: p.min_exclusive });
    r.hi = Math.min(r.hi, p.max);
  }
  return r;
}

/** Flags with no range of their own: bounded by their parser's sign, or not at all. */
function signOf(flag) {
  const type = FLAGS[flag].type;
  if (type === T.positive) return { lo: 0, loOpen: true, hi: Infinity };
  if (type === T.nonneg) return { lo: 0, hi: Infinity };
  if (type === T.whole) return { lo: 0, hi: Infinity, integer: true };
  if (type === T.real) return { lo: -Infinity, hi: Infinity };
  return null;
}

/** Whether `flag` reads numbers: its parser refuses a word as no number, or turns a number (or a
 *  list or range of them) into numbers. */
function numeric(flag) {
  const f = FLAGS[flag];
  if (f.type.boolean) return false;
  try {
    f.type('word', flag);
  } catch (e) {
    if (/needs a number/.test(e.message)) return true;
  }
  for (const raw of ['1', '5', '0.5', '1:2:1', '0.1:0.2']) {
    try {
      const v = f.type(raw, flag);
      return typeof v === 'number' || (Array.isArray(v) && v.every((x) => typeof x === 'number'));
    } catch {
      // Not this spelling; try the next.
    }
  }
  return false;
}

/** The substrate a catalogue flag is walked on (the first law that has it), or null. */
const lawOf = (flag) => Object.entries(SUBSTRATES).find(([, s]) => s.params.some((p) => FLAGS[flag].key === p.key))?.[0] ?? null;

/** Every case: {name, flag, substrate, range} for each numeric flag of each command. */
function cases() {
  const out = [];
  for (const [name, cmd] of Object.entries(COMMANDS)) {
    for (const flag of cmd.flags.filter(numeric)) {
      assert.ok(BASE[name], `${name} takes the numeric flag --${flag} but has no base line here`);
      const key = FLAGS[flag].key;
      const body = CATALOGUE.body.find((p) => p.key === key);
      if (flag === 'mu') {
        for (const s of Object.keys(SUBSTRATES).filter((x) => x !== 'sidewinding' && SUBSTRATES[x].flags.includes('mu'))) {
          out.push({ name, flag, substrate: s, range: muRange(s) });
        }
      } else if (body) out.push({ name, flag, substrate: null, range: entry(body) });
      else if (lawOf(flag)) {
        // A key several laws share (depth, weight, mu_forward) is walked on each law's own range.
        for (const [s, sub] of Object.entries(SUBSTRATES)) {
          const p = sub.params.find((q) => q.key === key);
          if (p) out.push({ name, flag, substrate: s, range: entry(p) });
        }
      } else if (SOURCES[flag]) out.push({ name, flag, substrate: null, range: SOURCES[flag]() });
      else if (flag === 'amplitudes') out.push({ name, flag, substrate: null, range: { lo: 0, loOpen: true, hi: Infinity, values: R.sweep_amplitudes } });
      else if (flag === 'fit-range') out.push({ name, flag, substrate: null, range: { ...entry(byKey('viscous', 'drag_ratio')), pair: true } });
      else {
        const sign = signOf(flag);
        assert.ok(sign, `--${flag} of ${name} reads numbers, but the bindings give no range for it`);
        out.push({ name, flag, substrate: null, range: sign });
      }
    }
  }
  return out;
}

// ---------- values at the bounds ----------
const nudge = (x) => 1e-6 * Math.max(1, Math.abs(x));

/** The values just inside and just outside each finite bound of `r`: `{v, end}` each. */
function edges(r) {
  const inside = [];
  const outside = [];
  const step = (x) => (r.integer ? 1 : nudge(x));
  if (Number.isFinite(r.lo)) {
    inside.push({ v: r.loOpen ? r.lo + step(r.lo) : r.lo, end: 'lo' });
    outside.push({ v: r.loOpen ? r.lo : r.lo - step(r.lo), end: 'lo' });
  }
  if (Number.isFinite(r.hi)) {
    inside.push({ v: r.hi, end: 'hi' });
    outside.push({ v: r.hi + step(r.hi), end: 'hi' });
  }
  return { inside, outside };
}

/** The text of the value `{v, end}` for `c.flag`: alone, or in the list or pair the flag reads
 *  (the pair's other end just inside its own bound). */
function spell(c, { v, end }) {
  if (c.flag === 'drag-ratios') return `1.5,${v}`;
  if (c.range.pair) return end === 'lo' ? `${v}:${c.range.hi}` : `${c.range.lo + nudge(c.range.lo)}:${v}`;
  return String(v);
}

/** The command line of case `c` with `--flag=text`. */
function line(c, text) {
  const base = [...BASE[c.name]];
  if (c.substrate) base[base.indexOf('--substrate') + 1] = c.substrate;
  // calibrate fits a parameter of the substrate walked, not the one walked.
  if (c.substrate && c.name === 'calibrate') {
    const params = SUBSTRATES[c.substrate].params;
    base[base.indexOf('--fit') + 1] = (params.find((p) => p.key !== FLAGS[c.flag].key) ?? params[0]).key;
  }
  const i = base.indexOf(`--${c.flag}`);
  if (i >= 0) base.splice(i, 2);
  return [c.name, ...base, `--${c.flag}=${text}`];
}

/** Parse + check in-process, in the words the CLI prints: null when accepted, else the error. */
function checked(argv) {
  let cmd = null;
  try {
    const p = prepare(argv);
    cmd = p.cmd;
    if (p.cmd.check) p.cmd.check(g, p.opts, p.positional);
    else p.cmd.run(g, p.opts, p.positional);
    return null;
  } catch (e) {
    return cmd ? inWordsOf(cmd, e) : e;
  }
}

const fmt = (x) => String(x);
/** The ways a message may state the range [lo, hi] of `r`. */
function statesRange(msg, r) {
  const [lo, hi] = [fmt(r.lo), fmt(r.hi)];
  if (!Number.isFinite(r.hi)) return new RegExp(`(>|>=|≥) ${lo}\\b|in \\(${lo}, |in ${lo}\\.\\.`).test(msg);
  return [`${lo}..${hi}`, `${lo}..=${hi}`, `[${lo}, ${hi}]`, `(${lo}, ${hi}]`].some((s) => msg.includes(s));
}

/** Why the refusal `e` of `argv` (a value of `c.flag` out of range) falls short, or null. */
function judge(c, argv, e) {
  if (e === null) return 'accepted';
  const { code, line: shown } = failure(e);
  const msg = String(e.message);
  if (code !== 2) return `exit ${code}: ${shown}`;
  if (/\n/.test(shown)) return 'more than one line';
  if (!msg.includes(`--${c.flag}`)) return `does not name --${c.flag}`;
  const internal = msg.match(/`[a-z][a-z0-9_]*`|\busize\b|\bu64\b|\bf64\b|expected a? ?(usize|integer|number)\b/);
  if (internal) return `names the internal ${internal[0]}`;
  if (c.range.values) return null;
  if (!statesRange(msg, c.range)) return 'does not state the range';
  return null;
}

const CASES = cases();

test('every numeric flag of every command has a range from the bindings, and the walk covers each', () => {
  const perCommand = {};
  for (const c of CASES) perCommand[c.name] = new Set([...(perCommand[c.name] ?? []), c.flag]);
  const counts = Object.fromEntries(Object.entries(perCommand).map(([k, v]) => [k, v.size]));
  // Every command with a flag that reads numbers is walked; commands without are listed too.
  for (const [name, cmd] of Object.entries(COMMANDS)) {
    if (cmd.flags.some(numeric)) assert.ok(counts[name] > 0, `${name} has numeric flags but none is walked`);
  }
  test.diagnostic?.(JSON.stringify(counts));
  console.log(`flags walked per command: ${JSON.stringify(counts)} (${CASES.length} cases)`);
});

/** Limits that join a flag to others, so that a value inside the flag's own range can still be
 *  refused on the base line: each refusal must name the flag and the joint limit. */
const JOINT = {
  'c-f': /--c-f \+ --c-l must be >= 0/, // the tangential drag of the granular fit must oppose motion
  'c-l': /--c-f \+ --c-l must be >= 0/,
  'contact-b': /--contact-b: contact fraction drops to/, // b lifts the whole body off the ground
  range: /reaches beyond the grid .*; enlarge --range/, // the base line's gait is larger than 1e-6
  'lambda-s': /--lambda-s: .* body lengths of .*; expected/, // λ_s relative to the file's body length
};

test('a value just inside each bound is accepted by the parser and every check before the first solve', () => {
  const failures = [];
  for (const c of CASES) {
    if (c.range.values) continue;
    for (const at of edges(c.range).inside) {
      const argv = line(c, spell(c, at));
      const e = checked(argv);
      if (e && !(JOINT[c.flag]?.test(e.message) && failure(e).code === 2)) failures.push(`${argv.join(' ')}: ${e.message}`);
    }
  }
  assert.deepEqual(failures, []);
});

test('a value just outside each bound is refused: exit 2, one line, the flag the user wrote and its range', () => {
  const failures = [];
  for (const c of CASES) {
    if (c.range.values) continue;
    for (const at of edges(c.range).outside) {
      const argv = line(c, spell(c, at));
      const why = judge(c, argv, checked(argv));
      if (why) failures.push(`${argv.join(' ')}: ${why}`);
    }
  }
  assert.deepEqual(failures, []);
});

/** The `pca` reading options: their checks are the reader's (`PcaReader`), whichever command. */
const READING = new Set(COMMANDS.pca.flags);

test('the bounds hold in the bindings too: each outside value is refused there, not only by the parser', () => {
  // The Rust checks read the same constants, so a value the parser would let through cannot
  // pass. The world options of simulate are left out: accepted, they would start a run.
  const failures = [];
  for (const c of CASES.filter((x) => SOURCES[x.flag] && !['num-cycles', 'frames-per-cycle', 'substeps', 'drag-ratios'].includes(x.flag))) {
    const { cmd, opts, positional } = prepare(line(c, spell(c, edges(c.range).inside[0])));
    for (const at of edges(c.range).outside) {
      const params = { ...opts, [FLAGS[c.flag].key]: at.v };
      let refused = false;
      try {
        if (READING.has(c.flag)) new g.PcaReader({ [FLAGS[c.flag].key]: at.v }).free();
        else cmd.check(g, params, positional);
      } catch {
        refused = true;
      }
      if (!refused) failures.push(`${c.name} --${c.flag} ${at.v}: accepted by the bindings`);
    }
  }
  assert.deepEqual(failures, []);
});

test('absurd sizes of flags without an upper bound are accepted or refused naming the flag', () => {
  const failures = [];
  for (const c of CASES.filter((x) => !Number.isFinite(x.range.hi) && !x.range.values)) {
    for (const v of ['1e308', ...(Number.isFinite(c.range.lo) ? [] : ['-1e308'])]) {
      const argv = line(c, v);
      const e = checked(argv);
      if (e === null) continue;
      const { code } = failure(e);
      if (code !== 2 || !String(e.message).includes(`--${c.flag}`) || /`[a-z][a-z0-9_]*`|\busize\b/.test(e.message)) {
        failures.push(`${argv.join(' ')}: exit ${code}: ${e.message}`);
      }
    }
  }
  assert.deepEqual(failures, []);
});

test('--amplitudes: its count of values and its sign, named as the user wrote them', () => {
  const [least, most] = R.sweep_amplitudes;
  const step = 0.01;
  const of = (n) => `2:${Number((2 + (n - 1) * step).toFixed(2))}:${step}`;
  assert.equal(checked(line({ name: 'sweep', flag: 'amplitudes' }, of(most))), null);
  assert.equal(checked(line({ name: 'sweep', flag: 'amplitudes' }, of(least))), null);
  for (const [text, range] of [[of(most + 1), `${most} values`], [of(least - 1), `two`], ['0:1:0.5', '> 0']]) {
    const e = checked(line({ name: 'sweep', flag: 'amplitudes' }, text));
    assert.ok(e, `--amplitudes=${text} accepted`);
    assert.equal(failure(e).code, 2);
    assert.ok(e.message.includes('--amplitudes') && e.message.includes(range), e.message);
    assert.doesNotMatch(e.message, /`[a-z][a-z0-9_]*`/);
  }
});

/** The bindings that solve (or sample a grid): a refused line must reach none of them. */
const SOLVERS = ['Analysis', 'Assembly', 'HeightField', 'calibrate', 'cold_probes', 'connection', 'connection_rows', 'curve',
  'curve_band', 'decompose', 'gait_integral', 'height', 'optimize', 'predict', 'predict_band', 'rft_net', 'sampled_rows',
  'sweep', 'world_midlines', 'animation', 'plan'];

test('through the real path, a refused value exits 2 with the same line and never starts a solve', async () => {
  const saved = Object.fromEntries(SOLVERS.map((k) => [k, g[k]]));
  const started = [];
  for (const k of SOLVERS) {
    g[k] = () => {
      started.push(k);
      throw new TypeError(`${k} started`);
    };
  }
  const failures = [];
  try {
    for (const c of CASES.filter((x) => !x.range.values)) {
      for (const at of edges(c.range).outside) {
        const argv = line(c, spell(c, at));
        const want = failure(checked(argv) ?? new Error('accepted')).line;
        const io = { stdout: { text: '', write(s) { this.text += s; } }, stderr: { text: '', write(s) { this.text += s; } } };
        started.length = 0;
        const code = await run(argv, io);
        if (code !== 2 || io.stderr.text !== `${want}\n` || io.stdout.text !== '' || started.length > 0) {
          failures.push(`${argv.join(' ')}: exit ${code}, started ${started.join(',') || 'nothing'}: ${io.stderr.text.trim()}`);
        }
      }
    }
  } finally {
    Object.assign(g, saved);
  }
  assert.deepEqual(failures, []);
});
