// Value types and error classes of the geophase CLI.
//
// A UsageError or InputError exits with code 2; anything else is internal (exit 1).

export class UsageError extends Error {}
export class InputError extends Error {}

/** A value the user typed, for a message: as typed, or JSON-quoted when it holds anything
 *  other than visible characters and single spaces (a newline or a NUL would break the one
 *  stderr line). */
export const shown = (raw) => (/^[^\p{C}\s]+( [^\p{C}\s]+)*$/u.test(raw) ? raw : JSON.stringify(raw));

/** A whole number the bindings read as an exact usize (JS numbers are exact to 2^53). */
const whole = (v, min) => Number.isSafeInteger(v) && v >= min;

const number = (check, what) => (raw, flag) => {
  const v = raw.trim() === '' ? NaN : Number(raw);
  if (!Number.isFinite(v)) throw new UsageError(`--${flag} needs a number, got ${JSON.stringify(raw)}`);
  if (check && !check(v)) throw new UsageError(`invalid value for --${flag}: ${shown(raw)} (must be ${what})`);
  return v;
};

/** Parsers from the raw flag text to the binding's value. `boolean` flags take no value. */
export const T = {
  real: number(null),
  positive: number((v) => v > 0, '> 0'),
  nonneg: number((v) => v >= 0, '>= 0'),
  count: number((v) => whole(v, 1), `an integer in 1..${Number.MAX_SAFE_INTEGER}`),
  whole: number((v) => whole(v, 0), `an integer in 0..${Number.MAX_SAFE_INTEGER}`),
  /** An integer in lo..=hi (a range the bindings give). */
  between: (lo, hi) => number((v) => Number.isSafeInteger(v) && v >= lo && v <= hi, `an integer in ${lo}..${hi}`),
  /** A number in [lo, hi] (a range the bindings give). */
  within: (lo, hi) => number((v) => v >= lo && v <= hi, `in [${lo}, ${hi}]`),
  boolean: Object.assign(() => true, { boolean: true }),
  string: (raw, flag) => {
    if (raw === '') throw new UsageError(`--${flag} needs a non-empty value`);
    return raw;
  },
  oneOf: (...choices) => (raw, flag) => {
    if (!choices.includes(raw)) throw new UsageError(`invalid value for --${flag}: ${JSON.stringify(raw)} (one of ${choices.join('|')})`);
    return raw;
  },
  list: (raw, flag) => raw.split(',').map((p) => T.positive(p, flag)),
  names: (raw, flag) => {
    const names = raw.split(',').map((p) => p.trim());
    if (names.some((n) => n === '')) throw new UsageError(`--${flag} needs a comma-separated list of names, got ${JSON.stringify(raw)}`);
    return names;
  },
  range: (raw, flag) => T.rangeOf(10000)(raw, flag),
  /** start:stop:step, at most `most` values. */
  rangeOf: (most) => (raw, flag) => {
    const parts = raw.split(':');
    if (parts.length !== 3) throw new UsageError(`--${flag} needs start:stop:step, got ${JSON.stringify(raw)}`);
    const [a, b, step] = parts.map((p) => number(null)(p, flag));
    if (!(step > 0)) throw new UsageError(`invalid value for --${flag}: ${shown(raw)} (step must be > 0)`);
    if (b < a) throw new UsageError(`invalid value for --${flag}: ${shown(raw)} (stop must be >= start)`);
    const n = Math.floor((b - a) / step + 1e-9) + 1;
    if (n > most) throw new UsageError(`invalid value for --${flag}: ${shown(raw)} (more than ${most} values)`);
    return Array.from({ length: n }, (_, i) => Number((a + i * step).toPrecision(12)));
  },
};
