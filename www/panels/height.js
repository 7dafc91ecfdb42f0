// Height-function panel: the chosen component as a heatmap (the gait handles of
// gait-handles.js draw the gait on it), with the connection row of that component
// (A_c,w1, A_c,w2) as arrows when `#height-quiver` is checked.
// Components: `x|y|theta` (curl height function dA), `total.x|y|theta` (DA = dA + [A₁, A₂],
// the bracket-corrected height function) and `beta.x|y|theta` (the mpc frame offset β,
// frame `mpc` only). plot_height reads `obj.w1` and `obj[c]` for c in x|y|theta (and crosses
// `obj.ambiguous_nodes`), so grouped components are drawn from a small {w1, x, y, theta} view object.
// With `#height-family` checked the map is instead the family height function of the circles
// about the gait's centre (bindings `DirectionalField.family_height`), row c of the component.
import { fitCanvas } from '../canvas.js';
import { fmt, solverText } from '../format.js';
import { $, setNumber, setText } from '../dom.js';

const canvas = () => $('height-canvas');
const options = () => ({ quiver: $('height-quiver').checked });
const SYMBOL = { x: 'x', y: 'y', theta: 'θ' };

/** [group, c]: group '' (dA), 'total' (DA) or 'beta'. */
function split(component) {
  const [a, b] = component.split('.');
  return b === undefined ? ['', a] : [a, b];
}

/** What `component` shows, in words. */
export function describe(component) {
  const [group, c] = split(component);
  const s = SYMBOL[c] ?? c;
  if (group === 'total') return `DA_${s} = dA_${s} + [A₁, A₂]_${s}: bracket-corrected height function`;
  if (group === 'beta') return `β_${s}: offset of the minimum perturbation frame from the mean frame`;
  return `dA_${s}: curl height function (constraint curvature)`;
}

/** The plot title for `component`. */
function shortTitle(component) {
  const [group, c] = split(component);
  const s = SYMBOL[c] ?? c;
  if (group === 'total') return `Height function DA_${s} (with bracket)`;
  if (group === 'beta') return `mpc frame offset β_${s}`;
  return `Height function dA_${s}`;
}

/** The {w1, x, y, theta} object and component name that plot_height draws. */
export function heightView(height, component) {
  const [group, c] = split(component);
  if (!group) return [height, c];
  const src = height[group];
  if (!src) {
    throw new Error(group === 'beta'
      ? 'the β components exist only in frame mpc (choose frame mpc, or another component)'
      : `the height result has no \`${group}\` field`);
  }
  return [{ w1: height.w1, x: src.x, y: src.y, theta: src.theta, connection: height.connection, ambiguous_nodes: height.ambiguous_nodes }, c];
}

/** Enable the β options only when the height result has them; returns whether the current
 *  choice had to fall back to x. */
export function updateComponentChoices(height) {
  const select = $('component');
  const hasBeta = Boolean(height?.beta);
  for (const o of select.options) if (o.value.startsWith('beta.')) o.disabled = !hasBeta;
  if (!hasBeta && select.value.startsWith('beta.')) {
    select.value = 'x';
    return true;
  }
  return false;
}

export function showHeightNumbers(height, range) {
  setText('height-grid', `${height.m}×${height.m}`);
  setText('height-range', fmt(range, 3));
  setText('height-solver', solverText(height.solver));
  $('height-solver').classList.toggle('warn', (height.solver?.failures ?? 0) > 0);
  const mpc = height.mpc;
  setText('height-mpc', mpc
    ? `; mpc: ${mpc.iterations_theta} + ${mpc.iterations_xy} CG iterations, ∫|A_θ|² ${fmt(mpc.norm_before[1], 3)} → ${fmt(mpc.norm_after[1], 3)}`
    : '');
}

/** What the family height function is, in one sentence. */
export function describeFamily(component, centre) {
  const s = SYMBOL[split(component)[1]] ?? '';
  return `family height function (${s}) of the circles about (${fmt(centre[0], 3)}, ${fmt(centre[1], 3)}): `
    + 'its area integral over any circle about this centre equals the directional line integral of that circle; '
    + 'it is not the curl of a connection, and for other gaits it predicts nothing';
}

/** Draw the heatmap alone (the gait handles draw the gait on top); returns its plot area
 *  `{left, top, width, height, w1, w2}` (CSS px of the canvas), as plot_height measures it.
 *  `family` ({centre, maps}) draws the family height function instead. */
export function drawHeight(gp, height, component, family) {
  fitCanvas(canvas());
  if (family) {
    const c = split(component)[1];
    setText('height-label', describeFamily(component, family.centre));
    return gp.plot_height(canvas(), family.maps, c, null, `Family height function (${SYMBOL[c] ?? c})`, { quiver: false });
  }
  const [view, c] = heightView(height, component);
  setText('height-label', describe(component));
  return gp.plot_height(canvas(), view, c, null, shortTitle(component), options());
}

/** The family height function's area integral over the gait (`d` {dx, dy, dtheta} or null)
 *  and the note beside it. */
export function showFamilyNumbers(d, note) {
  const box = $('family-numbers');
  box.hidden = !d && !note;
  for (const k of ['dx', 'dy', 'dtheta']) {
    const id = `family-${k}`;
    if (d) setNumber(id, d[k]);
    else {
      setText(id, '–');
      $(id).dataset.value = '';
    }
  }
  setText('family-note', note ?? '');
}

/** The SVG text of the height plot with the circle `gait` ({amplitude, offset}), for the export. */
export function svgHeight(gp, height, component, gait, width, h) {
  const [view, c] = heightView(height, component);
  return gp.plot_height({ width, height: h }, view, c, gait, undefined, options());
}
