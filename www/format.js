// Number formatting for the text read-outs (dom.js puts them on the page; the exports keep
// the raw numbers).
import { substrates } from './pkg/geophase.js';

/** Below this magnitude a number reads "≈ 0": the force balance's relative tolerance (the
 *  bindings' catalogue `tolerance`), under which round-off (|dy|, |dθ| ~ 1e-17 for symmetric
 *  gaits) is not told apart from zero. Read from the bindings on first use (the read-outs
 *  show results, so the wasm is initialised by then). */
// module-state: a memo of a constant of the Rust catalogue, read once; it never changes.
let tolerance;
export const zeroBelow = () => (tolerance ??= substrates().tolerance);
export const isTiny = (v) => typeof v === 'number' && v !== 0 && Math.abs(v) < zeroBelow();

export function fmt(v, digits = 4) {
  if (typeof v !== 'number') return String(v ?? '–');
  if (!Number.isFinite(v)) return String(v);
  if (v === 0) return '0';
  if (isTiny(v)) return '≈ 0';
  const a = Math.abs(v);
  return a < 1e-3 || a >= 1e5 ? v.toExponential(digits - 1) : String(Number(v.toPrecision(digits)));
}

export const solverText = (s) => (s ? `${s.solves} solves, ${s.failures} failures` : '–');

/** A share as a percentage with one decimal, "< 0.1 %" for the smallest non-zero shares
 *  (the same rule as the refusal message of crate/src/geometry/height.rs). */
export function percent(share) {
  return share > 0 && share < 1e-3 ? '< 0.1 %' : `${(100 * share).toFixed(1)} %`;
}
