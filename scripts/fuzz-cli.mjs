#!/usr/bin/env node
// Fuzzer of the CLI's flags (no panic on any input: every bad line exits 2): generated command lines for
// every command, run in-process through the CLI's own parser (cli/main.mjs `prepare`) and
// each command's `check` (the bindings' `work`: every check the command makes before its
// first solve, without solving), so an execution costs well under a millisecond.
//
//   node scripts/fuzz-cli.mjs [RUNS] [--seed S] [--sample N]     default 1000000 runs, seed 1
//
// Command lines: hostile values for every flag (empty, NaN, Inf, -0, 1e308, 1e-320, huge
// integers, negative counts, unicode, NUL, '=' forms), repeated, unknown and foreign flags
// (another command's, another substrate's), missing required flags, positional junk, and
// mutations of the valid command lines of README.md and tests/node/*.test.mjs.
//
// Oracle: each line is either accepted, or refused with an Error the CLI maps to exit 2 whose
// message is one non-empty line, names what is wrong (a flag, a parameter key or a file) and
// echoes no value the user did not give (NaN, inf) nor "internal error", "unreachable",
// "RuntimeError", "undefined" or "[object". Anything else (TypeError, RangeError, a wasm trap,
// exit 1) is a crash. Every N-th line (--sample, default RUNS / 2000) also goes through the
// CLI's real path in-process (`run`, exit code and stdout/stderr): refusals must exit 2 with
// the same line, accepted lines run with the grid and the other work factors forced small
// and must exit 0 with one JSON document (or 2 with one line).
//
// Failures are printed as JSON lines {argv, reason, message}; add each to
// fuzz/cli-regressions.json once fixed (tests/node/fuzz-cli.test.mjs replays them).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { COMMANDS, prepare, run, failure } from '../cli/main.mjs';
import { FLAGS, SUBSTRATES, SUBSTRATE_FLAGS } from '../cli/flags.mjs';
import { load } from '../cli/bindings.mjs';
import { UsageError, InputError, shown } from '../cli/types.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const g = load();

/** mulberry32: a small seeded PRNG, so that a run is reproducible from its seed. */
export function prng(seed) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const int = (n) => Math.floor(next() * n);
  return { next, int, pick: (xs) => xs[int(xs.length)], chance: (p) => next() < p };
}

// ---------- files the command lines may name ----------
const DIR = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-fuzz-cli-'));
const file = (name, text) => {
  const p = path.join(DIR, name);
  fs.writeFileSync(p, text);
  return p;
};
/** A midline file small enough for `pca` on every execution (12 frames of 12 points). */
const TINY_CSV = file('tiny.csv', g.example_csv({ trials: 1, frames: 12, points: 12 }));
const FILES = [
  TINY_CSV,
  file('gait.txt', '3 0\n0 3\n-3 0\n0 -3\n'),
  file('empty.csv', ''),
  file('binary.bin', Buffer.from([0, 1, 2, 255, 137, 80, 78, 71])),
  file('nan.txt', 'NaN NaN\n1 2\n3 4\n'),
  path.join(DIR, 'missing.csv'),
  DIR,
];

// ---------- values ----------
const NUMBERS = ['', ' ', 'NaN', 'nan', 'Infinity', '-Infinity', 'inf', '-0', '0', '1', '-1', '2', '3', '4', '5', '8',
  '0.5', '1.5', '1e308', '-1e308', '1e309', '1e-320', '5e-324', '1e-9', '1e21', '1e6', '1e7', '-5', '21', '401',
  '402', '2000', '2001', '100000', '100001', '9007199254740993', '18446744073709551616', '1e100', '0x10', '1_000',
  '٣', '5\n', ' 5 ', '5abc', '+5', '.5', '5.', '1/2', '١e3'];
const JUNK = ['', '-', '--', '=', '==', 'é', 'ünï©ødé', '\u0000', 'a\u0000b', '\n', '🐍', '\u202e', 'x'.repeat(300),
  '[object Object]', 'undefined', 'null', 'true', '__proto__', 'constructor', 'toString', '../', '/dev/null'];
const GAITS = ['circle:', 'circle:6', 'circle:1e308', 'circle:-1', 'circle:0', 'circle:NaN', 'offset:3,3',
  'offset:3,1', 'offset:4,-1e308', 'ellipse:0,0,0', 'ellipse:3,1.5,0.7', 'ellipse:1e308,1e308,0', 'ellipse:3,1',
  'square:3', 'circle:3,4', 'circle:1e-320'];
const RANGES = ['1:2:0', '0:1e6:1e-6', '1:2:0.5', '2:8:2', '8:2:2', '1:1:1', '1e308:1e308:1', '-1:5:1', '0:0:1',
  '1:1e4:1', 'a:b:c', '1:2', '1:2:3:4', '2:6:2', '0.5:12:0.5'];
const LISTS = ['1.5,2,3', '1', '0', '-1', '1,,2', ',', 'NaN', '1e308,1e-320', '2'];

/** Values for the flag `name` (its own kind, its catalogue range and its edges, or anything). */
function values(r, name) {
  const f = FLAGS[name];
  if (r.chance(0.15)) return r.pick([...NUMBERS, ...JUNK]);
  if (name === 'gait') return r.pick([...GAITS, ...FILES]);
  if (name === 'amplitudes') return r.pick(RANGES);
  if (name === 'drag-ratios') return r.pick(LISTS);
  if (name === 'vary') return `${r.pick([...Object.keys(FLAGS), 'drag_ratio', 'amplitude', 'grid', 'waves', 'mu_t', 'bogus'])}=${r.pick(RANGES.concat(['0.5:1.5', '1:2:1e6', '1:1:1', '1:2:126']))}`;
  if (name === 'substrate' || name === 'base-substrate') return r.pick([...Object.keys(SUBSTRATES), 'Viscous', 'sand']);
  if (name === 'preset') return r.pick([...g.presets().map((p) => p.name), 'C-elegans', 'worm']);
  if (name === 'out') return r.pick([path.join(DIR, 'out'), ...JUNK]);
  const range = CATALOGUE_RANGES.get(name);
  if (range && r.chance(0.6)) {
    const { min, max } = range;
    return String(r.pick([min, max, min - 1e-9 * Math.max(1, Math.abs(min)), max * (1 + 1e-9), (min + max) / 2,
      min + (max - min) * r.next(), -max, max * 10, Math.round(min + (max - min) * r.next())]));
  }
  if (f?.arg?.includes('|')) return r.chance(0.8) ? r.pick(f.arg.split('|')) : r.pick(JUNK);
  if (f?.type === undefined || f.arg === 'NAME' || f.arg === 'FILE' || f.arg === 'DIR') return r.pick([...JUNK, ...FILES]);
  return r.pick(NUMBERS);
}
const CATALOGUE_RANGES = new Map(g.substrates().substrates.flatMap((s) => s.params)
  .concat(g.substrates().body, [g.substrates().mu]).map((p) => [p.key.replace(/_/g, '-'), p]));

// ---------- command lines ----------
/** Valid command lines of README.md ("$ node cli/geophase.mjs ...") and of the CLI tests
 *  (string-literal calls of json/fails/cli), plus one per command they miss. */
export function seeds() {
  const out = [];
  const readme = fs.readFileSync(path.join(ROOT, 'README.md'), 'utf8');
  for (const m of readme.matchAll(/^\$ node www\/geophase\.mjs ([^;\n]+)/gm)) out.push(m[1].trim().split(/\s+/));
  const dir = path.join(ROOT, 'tests', 'node');
  for (const f of fs.readdirSync(dir).filter((x) => x.endsWith('.test.mjs'))) {
    const text = fs.readFileSync(path.join(dir, f), 'utf8');
    for (const m of text.matchAll(/\b(?:json|fails|cli)\(\s*(?:\d+,\s*)?((?:'[^'\n]*'\s*,?\s*)+)\)/g)) {
      out.push([...m[1].matchAll(/'([^']*)'/g)].map((x) => x[1]));
    }
  }
  out.push(
    ['connection', '--substrate', 'coulomb', '--w1', '1', '--w2', '-2', '--directions', '8'],
    ['optimize', '--preset', 'sandfish', '--objective', 'x', '--order', '2', '--grid', '21', '--iterations', '20'],
    ['curve', '--substrate', 'viscous', '--kind', 'offset', '--amplitude', '6', '--from', '-4', '--to', '4', '--drag-ratios', '1.5,2'],
    ['curve', '--preset', 'sidewinder', '--kind', 'sidewinding', '--vary', 'waves=0.8:1.2:3'],
    ['predict', '--preset', 'sidewinder', '--decompose', '--vary', 'contact-b=0.5:7:3', '--units'],
    ['sweep', '--preset', 'c-elegans', '--amplitudes', '2:8:2', '--decompose', '--threads', '2'],
    ['gait-integral', '--substrate', 'granular-surface', '--gait', FILES[1], '--rft', '--frame', 'mpc'],
    ['pca', TINY_CSV, '--points', '20', '--modes', '2', '--cycles', '--template', '--density', '--covariance'],
  );
  return out.filter((a) => a.length > 0);
}

const NAMES = Object.keys(COMMANDS);
const ALL_FLAGS = Object.keys(FLAGS);
const BOGUS_FLAGS = ['--', '---', '--x', '--Grid', '--grid_', '--drag_ratio', '--help=1', '--threads', '--threads=0',
  '--threads=3', '--threads=1e6', '-g', '--=5', '--__proto__', '--constructor', '--toString'];

/** One flag with a value, in one of the forms the parser reads. */
function flag(r, name) {
  const f = FLAGS[name];
  if (f?.type?.boolean && !r.chance(0.1)) return [`--${name}`];
  const v = values(r, name);
  return r.chance(0.3) ? [`--${name}=${v}`] : [`--${name}`, v];
}

/** A command line from nothing: a command and flags of it, of others, or none. */
function fresh(r) {
  const name = r.chance(0.03) ? r.pick(JUNK) : r.pick(NAMES);
  const own = COMMANDS[name]?.flags ?? [];
  const argv = [name];
  for (let k = r.int(8); k > 0; k--) {
    const roll = r.next();
    if (roll < 0.7 && own.length) argv.push(...flag(r, r.pick(own)));
    else if (roll < 0.85) argv.push(...flag(r, r.pick(ALL_FLAGS)));
    else if (roll < 0.93) argv.push(r.pick(BOGUS_FLAGS));
    else argv.push(r.pick([...JUNK, ...FILES]));
  }
  return argv;
}

/** Plausible values of the flags that are neither catalogue entries nor choices. */
const PLAUSIBLE = {
  w1: () => ['-8', '0', '3', '7.5'], w2: () => ['-2', '0', '4'], range: () => ['4', '8', '12'],
  grid: () => ['5', '11', '21'], amplitude: () => ['1', '4', '6', '8'], offset: () => ['0', '0.5', '-1'],
  amplitudes: () => ['2:6:2', '1:8:1', '4:4.5:0.5'], gait: () => ['circle:4', 'offset:4,1', 'ellipse:3,1.5,0.7', FILES[1]],
  steps: () => ['8', '60', '200'], order: () => ['1', '2', '4'], bound: () => ['4', '10'], iterations: () => ['0', '5', '20'],
  from: () => ['-3', '1', '2'], to: () => ['3', '6', '10'], samples: () => ['2', '5'], 'drag-ratios': () => ['1.5,2', '2'],
  vary: () => ['waves=0.8:1.2:3', 'drag-ratio=1.5:2.5', 'amplitude=3:5:2', 'mu=0.1:0.3:2'],
  points: () => ['12', '50'], modes: () => ['1', '2', '3'], 'density-grid': () => ['5', '20'], fps: () => ['30'],
  'fill-gaps': () => ['0', '2'], smooth: () => ['0', '0.02'], 'lambda-s': () => ['0.5', '1'], 'min-likelihood': () => ['0.6'],
};

/** A value of `name` that the CLI should accept. */
function plausible(r, name) {
  const f = FLAGS[name];
  const range = CATALOGUE_RANGES.get(name);
  if (range) return String(Number((range.min + (range.max - range.min) * (range.min_exclusive ? 0.05 + 0.9 * r.next() : r.next())).toPrecision(4)));
  if (PLAUSIBLE[name]) return r.pick(PLAUSIBLE[name]());
  if (f?.arg?.includes('|')) return r.pick(f.arg.split('|'));
  return values(r, name);
}

/** A command line of mostly accepted flags (its required ones included), one value at most
 *  made hostile, so that the bindings' checks behind the parser are reached. */
function likely(r) {
  const name = r.pick(NAMES.filter((n) => n !== 'reproduce'));
  const cmd = COMMANDS[name];
  const argv = [name];
  if (name === 'pca') argv.push(r.chance(0.9) ? TINY_CSV : r.pick(FILES));
  const takes = (f) => cmd.flags.includes(f);
  let substrate = null;
  if (takes('substrate')) {
    if (r.chance(0.3)) argv.push('--preset', r.pick(g.presets().map((p) => p.name)));
    else argv.push('--substrate', (substrate = r.pick(Object.keys(SUBSTRATES))));
  }
  for (const req of cmd.required) {
    const f = req.split('|')[0];
    if (f !== 'substrate') argv.push(`--${f}`, plausible(r, f));
  }
  const own = substrate ? SUBSTRATES[substrate].flags : [];
  const optional = cmd.flags.filter((f) => !['substrate', 'preset', ...cmd.required].includes(f) && (!SUBSTRATE_FLAGS.includes(f) || own.includes(f)));
  for (let k = r.int(4); k > 0 && optional.length; k--) {
    const f = r.pick(optional);
    if (argv.includes(`--${f}`) && !FLAGS[f].repeatable) continue;
    argv.push(...(FLAGS[f].type.boolean ? [`--${f}`] : [`--${f}`, plausible(r, f)]));
  }
  if (r.chance(0.5)) {
    const i = argv.findIndex((a, j) => j > 0 && a.startsWith('--') && argv[j + 1] !== undefined && !argv[j + 1].startsWith('--'));
    if (i > 0) argv[i + 1] = values(r, argv[i].slice(2));
  }
  return argv;
}

/** 1 to 4 edits of a seed line. */
function mutate(r, seed) {
  const argv = [...seed];
  for (let k = 1 + r.int(4); k > 0; k--) {
    const i = 1 + r.int(Math.max(1, argv.length - 1));
    const own = COMMANDS[argv[0]]?.flags ?? ALL_FLAGS;
    switch (r.int(9)) {
      case 0: if (argv[i] !== undefined && !argv[i].startsWith('--')) argv[i] = values(r, argv[i - 1]?.slice(2)); break;
      case 1: argv.splice(i, 1); break;
      case 2: argv.splice(i, 0, ...flag(r, r.pick(own))); break;
      case 3: if (argv[i]?.startsWith('--')) argv.push(argv[i], ...(argv[i + 1] && !argv[i + 1].startsWith('--') ? [argv[i + 1]] : [])); break;
      case 4: argv[0] = r.pick(NAMES); break;
      case 5: argv.splice(i, 0, ...flag(r, r.pick(ALL_FLAGS))); break;
      case 6: if (argv[i]?.startsWith('--') && argv[i + 1] !== undefined) argv.splice(i, 2, `${argv[i]}=${argv[i + 1]}`); break;
      case 7: argv.splice(i, 0, r.pick([...BOGUS_FLAGS, ...JUNK])); break;
      default: argv.length = Math.max(1, i);
    }
  }
  return argv;
}

// ---------- oracle ----------
/** Names a refusal may point at: every flag, its binding key, and the flags' kin in Rust. */
const KNOWN = new Set([...ALL_FLAGS, ...Object.values(FLAGS).map((f) => f.key), 'threads', 'range', 'grid',
  'amplitude', 'offset', 'steps', 'gait', 'gait_file', 'vary', 'fourier', 'a', 'b', 'center', 'angle']);

/** Why the refusal `e` of `argv` breaks the contract, or null when it keeps it. */
export function judge(argv, e) {
  const { code, line } = failure(e);
  if (code !== 2) return `exit ${code}: ${line}`;
  const known = e instanceof UsageError || e instanceof InputError || e?.constructor === Error;
  if (!known) return `thrown ${e?.constructor?.name}`;
  return judgeMessage(argv, String(e.message), line, e instanceof UsageError || e instanceof InputError);
}

/** Why a refusal's message `msg` (printed as `line`) breaks the contract, or null. `own`: a
 *  message of the CLI itself, which quotes what the user typed; the stderr line escapes what
 *  the bindings echo (a preset name with a NUL, say). */
function judgeMessage(argv, msg, line, own) {
  if (msg.trim() === '') return 'empty message';
  // eslint-disable-next-line no-control-regex
  const control = /[\u0000-\u001f\u007f]/;
  if (own && control.test(msg)) return 'message carries a control character';
  if (control.test(line) || line.includes('\n')) return 'stderr line carries a control character';
  const given = argv.join(' ');
  if (/internal error|unreachable|RuntimeError/.test(msg)) return 'message reads as a bug';
  if (/undefined|\[object /.test(msg) && !/undefined|\[object /.test(given)) return 'message reads as a bug';
  for (const word of ['NaN', 'inf']) {
    if (new RegExp(`\\b${word}\\b`).test(msg) && !new RegExp(word, 'i').test(given)) return `message echoes ${word}, which was not given`;
  }
  // What the user typed that the message may point at: a flag as given, or a file.
  const typed = new Set(argv.filter((a) => a.startsWith('--')).map((a) => a.slice(2).split('=')[0]));
  const named = [...msg.matchAll(/--([A-Za-z0-9_-]*)|`([a-z0-9_]+)`/g)].map((m) => m[1] ?? m[2]);
  const fileish = argv.slice(1).some((a) => a.length >= 3 && !a.startsWith('--') && msg.includes(a))
    || /\b(FILE|COMMAND|command|argument|preset)\b|cannot read file/.test(msg);
  const quoted = [...typed].some((t) => msg.includes(`--${shown(t)}`));
  if (!fileish && !quoted && !named.some((n) => KNOWN.has(n) || typed.has(n))) return 'message names no flag, parameter or file';
  return null;
}

/** One command line through parse + check: `{accepted: true, work}` (the check's result), or
 *  `{accepted: false, error, message, reason}` (`reason` null when the refusal keeps the contract). */
export function execute(argv) {
  try {
    const p = prepare(argv);
    if (p.help) return { accepted: true };
    const work = p.cmd.check ? p.cmd.check(g, p.opts, p.positional) : p.cmd.run(g, p.opts, p.positional);
    return { accepted: true, work };
  } catch (e) {
    return { accepted: false, error: e, reason: judge(argv, e), message: String(e?.message ?? e) };
  }
}

// ---------- the real path ----------
const SMALL = { grid: '5', segments: '24', directions: '4', steps: '8', iterations: '2', samples: '3', points: '12', 'density-grid': '5' };

/** `argv` with every work factor forced small (a value flag replaced, or added when taken). */
function shrink(argv) {
  const out = [...argv];
  const flags = COMMANDS[argv[0]]?.flags ?? [];
  for (const [name, v] of Object.entries(SMALL)) {
    if (!flags.includes(name)) continue;
    const i = out.indexOf(`--${name}`);
    const eq = out.findIndex((a) => a.startsWith(`--${name}=`));
    if (i > 0 && i + 1 < out.length) out[i + 1] = v;
    else if (eq > 0) out[eq] = `--${name}=${v}`;
    else if (name === 'grid' || name === 'directions' || name === 'segments') out.push(`--${name}`, v);
  }
  return out;
}

class Sink {
  constructor() { this.text = ''; }
  write(s) { this.text += s; }
}

/** Runs `argv` as the CLI would (in-process): null when exit code and output keep the contract. */
export async function throughCli(argv, refused) {
  const io = { stdout: new Sink(), stderr: new Sink() };
  const code = await run(argv, io);
  const lines = io.stderr.text.split('\n').filter((l) => l !== '');
  if (code === 1) return `exit 1: ${io.stderr.text.trim()}`;
  if (refused) {
    if (code !== 2 || lines.length !== 1) return `refused in check, exit ${code} with ${lines.length} stderr lines`;
    return null;
  }
  if (code === 2) {
    if (lines.length !== 1 || io.stdout.text !== '') return 'exit 2 without one stderr line';
    return judgeMessage(argv, lines[0].replace(/^geophase: /, ''), lines[0], false);
  }
  if (code !== 0) return `exit ${code}, stderr ${JSON.stringify(io.stderr.text)}`;
  if (argv.includes('--per-file')) return judgePerFile(io.stdout.text, lines);
  if (io.stderr.text !== '') return `exit 0, stderr ${JSON.stringify(io.stderr.text)}`;
  try {
    JSON.parse(io.stdout.text);
  } catch {
    return 'stdout is not one JSON document';
  }
  return null;
}

/** `observe --per-file` (README, "A lab's archive"): one JSON line per file (none for an empty
 *  shard), a `{file, refused}` line for each file it cannot read, and then one stderr line that
 *  counts them, "geophase: R of N files refused (their lines say why)", only when R > 0. */
function judgePerFile(stdout, stderrLines) {
  let docs;
  try {
    docs = stdout.split('\n').filter((l) => l !== '').map((l) => JSON.parse(l));
  } catch {
    return 'stdout is not JSON lines';
  }
  const refused = docs.filter((d) => d && typeof d === 'object' && 'refused' in d).length;
  if (refused === 0) return stderrLines.length === 0 ? null : `exit 0, stderr ${JSON.stringify(stderrLines)}`;
  const want = `geophase: ${refused} of ${docs.length} files refused (their lines say why)`;
  if (stderrLines.length !== 1 || stderrLines[0] !== want) {
    return `${refused} of ${docs.length} lines refused, stderr ${JSON.stringify(stderrLines)}`;
  }
  return null;
}

/** Estimated work of an accepted check result (work objects, or the largest of a list). */
const estimateOf = (w) => (w && typeof w.estimate === 'number' ? w.estimate : 0);

/** Whether an accepted line is cheap enough for the real path once shrunk. */
function runnable(argv, outcome) {
  const name = argv[0];
  if (name === 'reproduce' || argv.some((a) => a.startsWith('--threads')) || argv.includes('--help') || argv.includes('-h')) return false;
  if (argv.some((a) => a.startsWith('--vary')) || argv.includes('--decompose')) return false;
  return outcome.accepted && estimateOf(outcome.work) <= 2e5;
}

/** `runs` generated lines from `seed`; failures are reported as {argv, reason, message}. */
export async function fuzz({ runs, seed = 1, sample = Math.max(1, Math.floor(runs / 2000)), onFailure = () => {} }) {
  const r = prng(seed);
  const pool = seeds();
  const stats = { runs: 0, accepted: 0, refused: 0, failures: 0, sampled: 0, seconds: 0 };
  const t0 = performance.now();
  for (let n = 0; n < runs; n++) {
    const roll = r.next();
    const argv = roll < 0.4 ? likely(r) : roll < 0.7 ? mutate(r, r.pick(pool)) : fresh(r);
    const outcome = execute(argv);
    stats.runs++;
    stats[outcome.accepted ? 'accepted' : 'refused']++;
    let reason = outcome.accepted ? null : outcome.reason;
    if (!reason && n % sample === 0) {
      const line = outcome.accepted ? shrink(argv) : argv;
      const again = outcome.accepted ? execute(line) : outcome;
      if (!outcome.accepted || runnable(line, again)) {
        stats.sampled++;
        const why = await throughCli(line, !again.accepted);
        if (why) {
          stats.failures++;
          onFailure({ argv: line, reason: `real path: ${why}`, message: again.message });
        }
      }
    }
    if (reason) {
      stats.failures++;
      onFailure({ argv, reason, message: outcome.message });
    }
  }
  stats.seconds = (performance.now() - t0) / 1000;
  return stats;
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const args = process.argv.slice(2);
  const opt = (name, d) => {
    const i = args.indexOf(name);
    return i >= 0 ? Number(args.splice(i, 2)[1]) : d;
  };
  const seed = opt('--seed', 1);
  const runs = Number(args[0] ?? 1_000_000);
  const sample = opt('--sample', Math.max(1, Math.floor(runs / 2000)));
  const seen = new Set();
  const stats = await fuzz({
    runs, seed, sample,
    onFailure(f) {
      const key = `${f.reason}|${f.message}`.replace(/-?\d[\d.e+-]*/g, 'N');
      if (seen.has(key)) return;
      seen.add(key);
      process.stdout.write(JSON.stringify(f) + '\n');
    },
  });
  fs.rmSync(DIR, { recursive: true, force: true });
  const rate = Math.round(stats.runs / stats.seconds);
  process.stderr.write(`fuzz-cli: ${stats.runs} runs (seed ${seed}) in ${stats.seconds.toFixed(1)} s, ${rate} exec/s: `
    + `${stats.accepted} accepted, ${stats.refused} refused, ${stats.sampled} through the CLI's real path, `
    + `${stats.failures} failures (${seen.size} distinct)\n`);
  process.exitCode = stats.failures > 0 ? 1 : 0;
}

export { DIR as FUZZ_DIR };
