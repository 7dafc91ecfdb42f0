// The geophase CLI as a module: the command table, the flag parser and the exit-code
// contract of cli/geophase.mjs (which only calls `run`), so that the flag fuzzer
// (scripts/fuzz-cli.mjs) drives the very same path in-process.
//
// The parser is table driven: FLAGS describes every flag once, SUBSTRATES lists each
// substrate with its own parameter flags, COMMANDS lists each command with its flags.
// Adding a substrate or a flag is adding a row; existing rows never change.
import { FLAGS, SUBSTRATES, SUBSTRATE_FLAGS, catalogueHelp, checkLawRanges, inUserWords } from './flags.mjs';
import { load } from './bindings.mjs';
import { idOf } from '../www/catalogue.js';
import { GEOMETRY } from './geometry.mjs';
import { plain } from './io.mjs';
import { KINEMATICS } from './kinematics.mjs';
import { LOCOMOTION } from './locomotion.mjs';
import { PHYSICS } from './physics.mjs';
import { REPRODUCE } from './reproduce.mjs';
import { withScience } from './science.mjs';
import { POOLED, runPooled, takeThreads } from './pool.mjs';
import { InputError, UsageError, shown } from './types.mjs';

// ---------- commands: one table per binding module ----------
// Each command has `run(g, opts, positional)` and `check(g, opts, positional)`: the checks of
// run without its solves (the bindings' `work` for each call run makes), for the fuzzer;
// `pca` has no check (it solves nothing: the fuzzer runs it on a tiny file).
export const COMMANDS = withScience({
  ...KINEMATICS,
  ...LOCOMOTION,
  ...PHYSICS,
  ...GEOMETRY,
  ...REPRODUCE,
  version: {
    synopsis: 'version',
    about: 'the crate version: {"version": "..."}',
    flags: [],
    required: [],
    run: (g) => ({ version: g.version() }),
    check: (g) => ({ version: g.version() }),
  },
});

function usage() {
  const lines = ['usage: node cli/geophase.mjs COMMAND [FLAGS]   (prints one JSON document on stdout)', '', 'commands:'];
  for (const c of Object.values(COMMANDS)) lines.push(`  ${c.synopsis}`, `      ${c.about}`);
  lines.push('', 'substrates and their params:');
  for (const [name, s] of Object.entries(SUBSTRATES)) {
    lines.push(`  --substrate ${name}: ${s.about}`);
    for (const p of s.params) lines.push(`      --${idOf(p.key)} ${FLAGS[idOf(p.key)].arg}   ${catalogueHelp(p)}`);
    if (name === 'sidewinding') lines.push('      --base-substrate S and that law\'s flags; --mu sets every friction coefficient not given');
  }
  lines.push('', 'flags:');
  for (const [name, f] of Object.entries(FLAGS)) lines.push(`  --${(name + ' ' + f.arg).padEnd(40)} ${f.help}`);
  lines.push(
    '',
    'conventions: body length L = 1 (displacements in body lengths per cycle); s runs head (0) to tail (1);',
    'modes v1 = sin(2 pi n s), v2 = cos(2 pi n s); gait w1 = (r-|xc|) sin t + xc, w2 = (r-|xc|) cos t.',
    'exit codes: 0 ok, 2 bad usage or bad input, 1 internal error; errors are one line on stderr.',
    `--threads N (${POOLED.join(', ')}): sample each connection grid over N worker threads; the output is byte-identical.`,
  );
  return lines.join('\n');
}

/** argv (after the command) -> { opts (binding keys), positional } */
export function parse(cmd, name, argv) {
  const allowed = new Set(cmd.flags);
  const opts = {};
  const given = new Map(); // flag -> raw value
  const positional = [];
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--') {
      positional.push(...argv.slice(i + 1));
      break;
    }
    if (!arg.startsWith('--')) {
      if (!cmd.positional) throw new UsageError(`${name}: unexpected argument ${JSON.stringify(arg)}`);
      positional.push(arg);
      continue;
    }
    const eq = arg.indexOf('=');
    const flag = eq < 0 ? arg.slice(2) : arg.slice(2, eq);
    if (!allowed.has(flag)) {
      throw new UsageError(Object.hasOwn(FLAGS, flag) ? `${name} does not take --${flag}` : `unknown flag --${shown(flag)} for ${name} (see --help)`);
    }
    let raw;
    if (FLAGS[flag].type.boolean) {
      if (eq >= 0) throw new UsageError(`--${flag} takes no value`);
      raw = '';
    } else if (eq >= 0) raw = arg.slice(eq + 1);
    else {
      raw = argv[i + 1];
      if (raw === undefined || raw.startsWith('--')) throw new UsageError(`--${flag} needs a value (${FLAGS[flag].arg})`);
      i++;
    }
    if (FLAGS[flag].repeatable) {
      given.set(flag, raw);
      opts[FLAGS[flag].key] = [...(opts[FLAGS[flag].key] ?? []), FLAGS[flag].type(raw, flag)];
      continue;
    }
    if (given.has(flag)) throw new UsageError(`--${flag} given twice`);
    given.set(flag, raw);
    opts[FLAGS[flag].key] = FLAGS[flag].type(raw, flag);
  }
  // A required entry `a|b` is satisfied by either flag (e.g. --substrate or --preset).
  for (const req of cmd.required) {
    const alternatives = req.split('|');
    if (!alternatives.some((f) => given.has(f))) {
      throw new UsageError(`${name} needs ${alternatives.map((f) => `--${f} ${FLAGS[f].arg}`).join(' or ')}`);
    }
  }
  // Substrate-specific params must belong to the chosen substrate.
  if (given.has('substrate')) {
    const own = new Set(SUBSTRATES[opts.substrate].flags);
    for (const f of SUBSTRATE_FLAGS) {
      if (given.has(f) && !own.has(f)) throw new UsageError(`--${f} is not a parameter of substrate ${opts.substrate}`);
    }
    checkLawRanges(opts, given);
  }
  return { opts, positional };
}

/** A message on one line (a thrown text may span several), any other control character
 *  (a NUL the user typed, echoed by the bindings) escaped as \uXXXX. */
function oneLine(s) {
  const escape = (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`;
  // eslint-disable-next-line no-control-regex
  return String(s).replace(/\s*\n\s*/g, ' ').trim().replace(/[\u0000-\u001f\u007f]/g, escape);
}

/** A command line (argv after `node cli/geophase.mjs`) parsed: `{help}` (the text to print) or
 *  `{cmd, name, opts, positional, threads}`; a UsageError for bad usage. */
export function prepare(all) {
  const { threads, argv } = takeThreads(all);
  if (argv.length === 0) throw new UsageError('missing COMMAND (see --help)');
  if (argv[0] === '--help' || argv[0] === '-h' || argv[0] === 'help') return { help: usage() + '\n' };
  const name = argv[0] === '--list-presets' ? 'presets' : argv[0];
  const cmd = Object.hasOwn(COMMANDS, name) ? COMMANDS[name] : null;
  if (!cmd) throw new UsageError(`unknown command ${JSON.stringify(name)} (commands: ${Object.keys(COMMANDS).join(', ')})`);
  if (argv.includes('--help') || argv.includes('-h')) return { help: `usage: node cli/geophase.mjs ${cmd.synopsis}\n  ${cmd.about}\n` };
  return { cmd, name, threads, ...parse(cmd, name, argv.slice(1)) };
}

/** Runs one command line: writes its JSON document to `io.stdout` and returns 0, or throws. */
export async function main(all, io) {
  const { help, cmd, opts, positional, threads } = prepare(all);
  if (help) {
    io.stdout.write(help);
    return 0;
  }
  const g = load();
  try {
    return await solveAndPrint(g, cmd, opts, positional, threads, io);
  } catch (e) {
    throw inWordsOf(cmd, e);
  }
}

/** `e` with a refusal of the bindings (a plain Error) in the words of `cmd`'s flags
 *  (inUserWords, with the command's `aliases` of binding keys it spells otherwise); a bug
 *  keeps its message. */
export function inWordsOf(cmd, e) {
  if (e instanceof Error && e.constructor === Error) e.message = inUserWords(e.message, cmd.flags, cmd.aliases);
  return e;
}

async function solveAndPrint(g, cmd, opts, positional, threads, io) {
  // Every input check and work budget of the command (its `check`, which solves nothing) runs
  // before its first solve, so a refusal never follows minutes of work (the command's own
  // grid is refused by the bindings before they solve; its bands here, before the base).
  cmd.check?.(g, opts, positional);
  const out = plain(threads > 1 ? await runPooled(cmd, g, opts, positional, threads) : cmd.run(g, opts, positional));
  if (out && Array.isArray(out.jsonLines)) {
    // One result per input (observe --per-file): JSON lines, refusals said once on stderr.
    for (const line of out.jsonLines) io.stdout.write(JSON.stringify(line) + '\n');
    if (out.refused > 0) io.stderr.write(`geophase: ${out.refused} of ${out.jsonLines.length} files refused (their lines say why)\n`);
    return 0;
  }
  io.stdout.write(JSON.stringify(out) + '\n');
  return 0;
}

/** The exit code of an error and its one stderr line: 2 for bad usage or input (UsageError,
 *  InputError, or a refusal of the bindings), 1 for bugs ("internal error: ...").
 *  Plain Errors from the bindings are input errors unless they say "internal error"; wasm
 *  traps (panics) and JS TypeError, RangeError etc. are bugs, so internal. */
export function failure(e) {
  const msg = oneLine(e instanceof Error ? e.message : e);
  const internal = !(e instanceof UsageError || e instanceof InputError) &&
    (/^internal error/.test(msg) || e instanceof WebAssembly.RuntimeError ||
     (e instanceof Error && e.constructor !== Error));
  if (internal) return { code: 1, line: `geophase: ${/^internal error/.test(msg) ? msg : `internal error: ${msg}`}` };
  return { code: 2, line: `geophase: ${msg}` };
}

/** `main` with the contract: the exit code, errors as one line on `io.stderr`. */
export async function run(argv, io) {
  try {
    return await main(argv, io);
  } catch (e) {
    const { code, line } = failure(e);
    io.stderr.write(`${line}\n`);
    return code;
  }
}
