// The page's DOM helpers, defined once: elements by id, the read-outs' text and numbers.
// A number read-out shows the formatted value (format.js) and keeps the full-precision value
// in data-value, for tests and copy/paste.
import { fmt, isTiny, zeroBelow } from './format.js';

/** The element with this id. */
export const $ = (id) => document.getElementById(id);

/** The elements matching a CSS selector, as an array. */
export const $$ = (selector, root = document) => [...root.querySelectorAll(selector)];

export function setNumber(id, v, digits) {
  const el = $(id);
  el.textContent = fmt(v, digits);
  el.dataset.value = String(v);
  if (isTiny(v)) el.title = `${v} (below the solver tolerance ${zeroBelow()})`;
  else if (el.title.includes('below the solver tolerance')) el.title = '';
}

export function setText(id, text) {
  $(id).textContent = text;
}
