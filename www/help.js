// Help where the terms appear: a "?" button beside each (a click or a tap shows a short
// explanation under it, a second one hides it; keyboard and screen readers get a real button),
// a first-visit guide of three steps, and beside each panel's title the figure of the paper it
// corresponds to (Rieser, Chong et al., PNAS 2024).
// The paper is PNAS 121 (24), article e2320517121, published 11 June 2024 (library catalogue
// record); PNAS DOIs are the article number under 10.1073/pnas. The LaTeX source has no DOI.
const PAPER = 'https://doi.org/10.1073/pnas.2320517121';

/** [selector of the element the "?" follows, the explanation]. */
const TERMS = [
  ['#gait-mode', 'w1, w2: the weights of the two curvature modes, κ(s)·λs = w1 sin(2πns/L) + w2 cos(2πns/L). '
    + 'A body shape is a point (w1, w2); a gait is a closed loop of shapes, here drawn on the height function.'],
  ['#component', 'dA (height function, "constraint curvature"): the curl of one row of the local connection A. '
    + 'Its integral over the area a gait encloses is the displacement per cycle (Stokes). '
    + 'DA = dA + [A₁, A₂] adds the Lie bracket, the correction for motions that do not commute; β is the offset of the mpc frame.'],
  ['#frame', 'The body frame the motion is measured in. mean: the centroid with the mean tangent angle (the default). '
    + 'head: the frame at s = 0, which swings with the head. mpc: minimum perturbation coordinates (Hatton & Choset 2015), '
    + 'the frame that makes the connection as small as possible, so the height function predicts best.'],
  ['#amplitude', 'κm λs: the gait amplitude, peak curvature times the wave length along the body; the radius of the circle gait in (w1, w2).'],
  ['#predict-table caption', 'geometric: the displacement per cycle predicted from the height function; direct RFT: the same gait '
    + 'integrated over time with resistive force theory. dx forward, dy lateral (body lengths), dθ rotation (rad), BL = √(dx² + dy²). '
    + 'directional: the line integral of the body velocity along the gait, read from the directional connection (the body velocity '
    + 'for every direction of shape change, not only its linear fit A; sampled once per model, no solves while you drag). '
    + 'For a viscous medium it is the geometric value; in granular media and on the ground it keeps what the linear fit loses. '
    + 'direction: the angle of (dx, dy) from the body axis; vs RFT: |Δ − Δ_RFT| / |Δ_RFT|, the error as a vector, '
    + 'which a length alone hides (sidewinding: lengths agree while directions differ by tens of degrees).'],
  ['#decomposition-run', 'Where the error comes from: the linearity ansatz (the assumption that the body velocity is linear in the shape '
    + 'velocity, ξ = −A(α) α̇, tested by the regression residual) and non-commutativity (adding up small motions that do not '
    + 'commute, which DA corrects to second order). The bars compare each step with direct RFT (averaged over the start phase), '
    + 'by length, direction and vector error; the directional bar drops the linearity ansatz and keeps the geometry.'],
];

/** [panel id, figures of the paper it corresponds to]. */
const FIGURES = [
  ['data-panel', 'Fig. 2, Fig. S7'], ['height-panel', 'Fig. 4'], ['performance-panel', 'Fig. 5'],
  ['species-panel', 'Fig. 5'], ['shape-panel', 'Figs. S5–S7'], ['curves-panel', 'Figs. 6, 9, 10'],
  ['optimum-panel', 'Fig. 4'], ['animation-panel', 'Fig. 1'],
];

/** A "?" button that shows `text` under it, the text element's id `id` (unique in the page,
 *  for aria-controls); returns [button, text element]. */
export function helpButton(text, id) {
  const button = document.createElement('button');
  Object.assign(button, { type: 'button', className: 'help', textContent: '?' });
  button.setAttribute('aria-label', 'explain');
  button.setAttribute('aria-expanded', 'false');
  button.setAttribute('aria-controls', id);
  const note = document.createElement('span');
  Object.assign(note, { id, className: 'help-text', textContent: text, hidden: true });
  button.addEventListener('click', (e) => {
    e.preventDefault();
    note.hidden = !note.hidden;
    button.setAttribute('aria-expanded', String(!note.hidden));
  });
  return [button, note];
}

function guide() {
  const KEY = 'geophase-guide-seen';
  let seen = false;
  try {
    seen = localStorage.getItem(KEY) === '1';
  } catch {
    seen = false; // no storage (private mode): the guide shows each visit
  }
  if (seen) return;
  const box = document.createElement('aside');
  box.id = 'guide';
  box.dataset.testid = 'guide';
  const list = document.createElement('ol');
  for (const step of [
    'Load your midlines (choose files or drop them) — or keep the built-in example, or pick an animal\'s example.',
    'Pick a substrate (or a preset animal): the height function and the predicted displacement follow.',
    'Drag the gait on the height function (its centre or rim): the prediction updates as you move, direct RFT checks it when you let go.',
  ]) {
    const li = document.createElement('li');
    li.textContent = step;
    list.append(li);
  }
  const close = document.createElement('button');
  Object.assign(close, { type: 'button', textContent: 'got it' });
  close.dataset.testid = 'guide-close';
  close.addEventListener('click', () => {
    box.remove();
    try {
      localStorage.setItem(KEY, '1');
    } catch {
      // without storage the guide simply shows again next time
    }
  });
  box.append(Object.assign(document.createElement('strong'), { textContent: 'Three steps: ' }), list, close);
  document.querySelector('header').after(box);
}

export function initHelp() {
  for (const [i, [selector, text]] of TERMS.entries()) {
    const el = document.querySelector(selector);
    if (!el) continue;
    const [button, note] = helpButton(text, `help-term-${i}`);
    const host = el.tagName === 'CAPTION' ? el : el.closest('label') ?? el;
    if (host === el && el.tagName !== 'CAPTION') el.after(button, note);
    else host.append(button, note);
  }
  for (const [id, figures] of FIGURES) {
    const title = document.querySelector(`#${id} h2`);
    if (!title) continue;
    const a = Object.assign(document.createElement('a'), { href: PAPER, textContent: `paper: ${figures}`, className: 'figure-link', target: '_blank', rel: 'noopener' });
    a.dataset.testid = `${id}-figure`;
    title.after(a);
  }
  guide();
}
