// Gait template of the analysed data (pca with include_template): the mean circle fitted to
// the (w1, w2) cycles, and the button that turns it into the gait of the model, so the page
// goes from midlines to a predicted displacement in two clicks.
//
// The template circle has radius r and centre (x_c, y_c); the model's gait is the circle
// w1 = (A − |x_c|) sin t + x_c, w2 = (A − |x_c|) cos t, so A = r + |x_c|, offset = x_c
// (y_c has no counterpart in the model's gait and is only shown). The waves n of the model
// are the sine fit's of mode 1 (the pca report's fit[0].waves), as the paper's v1 = sin(2πns/L).
import { fmt } from '../format.js';
import { $ } from '../dom.js';

const round = (v, step = 0.01) => Math.round(v / step) * step;

/** The gait {amplitude, offset} of a template, rounded to 0.01. */
export function gaitOf(template) {
  const offset = Number(round(template.x_c.mean).toFixed(2));
  const amplitude = Number(round(template.radius.mean + Math.abs(offset)).toFixed(2));
  return { amplitude, offset };
}

const pm = (m) => `${fmt(m.mean, 3)} ± ${fmt(m.sd, 2)}`;

/** Show the template of `pca` (or why there is none); enable the button when usable. */
export function showTemplate(pca) {
  const box = $('template-info');
  const button = $('use-template');
  const t = pca?.template;
  button.disabled = !t;
  box.dataset.state = t ? 'ok' : 'none';
  if (t === undefined) {
    box.textContent = 'template: –';
    return null;
  }
  if (!t) {
    box.textContent = 'template: no full gait cycle found in the data (nothing to fit a circle to)';
    return null;
  }
  const gait = gaitOf(t);
  const period = t.period_unit ? `, period ${pm(t.period)} ${t.period_unit}` : '';
  box.textContent = `template: ${t.cycles} cycle${t.cycles === 1 ? '' : 's'} `
    + `(${t.clockwise} clockwise, ${t.counter_clockwise} counter-clockwise), `
    + `κmλs = r = ${pm(t.radius)}, x_c = ${pm(t.x_c)}, y_c = ${pm(t.y_c)}${period} `
    + `→ gait amplitude ${fmt(gait.amplitude, 4)}, offset ${fmt(gait.offset, 3)}`;
  const waves = pca.fit?.[0]?.waves;
  button.dataset.amplitude = String(gait.amplitude);
  button.dataset.offset = String(gait.offset);
  button.dataset.waves = Number.isFinite(waves) ? String(Number(waves.toFixed(2))) : '';
  button.title = `set waves n to ${button.dataset.waves || '(no fit)'} (mode 1's sine fit), the gait to amplitude ${gait.amplitude} (= r + |x_c|), offset ${gait.offset} (= x_c)`;
  setNote('');
  if (t.counter_clockwise > t.clockwise) {
    box.textContent += '; note: most cycles run counter-clockwise (tail-to-head wave), the model\'s gait runs clockwise';
  }
  return gait;
}

/** The line under the template saying what "use this template" set (empty hides it). */
export function setNote(text) {
  let note = $('template-set');
  if (!note) {
    note = document.createElement('span');
    note.id = 'template-set';
    note.dataset.testid = 'template-set';
    note.className = 'caption';
    $('use-template').after(note);
  }
  note.textContent = text;
  note.hidden = !text;
}

/** onUse({amplitude, offset, waves}) when the button is clicked (waves NaN: no fit). */
export function initTemplate({ onUse }) {
  const button = $('use-template');
  button.addEventListener('click', () => {
    const b = button.dataset;
    onUse({ amplitude: Number(b.amplitude), offset: Number(b.offset), waves: b.waves === '' ? NaN : Number(b.waves) });
  });
}
