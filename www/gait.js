// The gait: the handles on the height panel (gait-handles.js), the amplitude/offset controls
// and the gait modes (circle, ellipse, drawn, observed). Every move integrates the ready field
// and shows Δ (update.js `gaitMoved`, a fraction of a millisecond); a release starts the
// gait's direct RFT in the pool, or a new analysis when the gait left the grid
// (`gaitCommitted`).
//
// createGait(deps) is called once by main.js; deps: handles, state (app.js), shown (update.js
// createAnalysisView), views (view.js), controls (controls.js), status (status.js).
import { observedPath } from './observed.js';
import { gaitSpec, circleOf, circleState } from './gait-handles.js';
import { setNote as setTemplateNote } from './panels/template.js';
import { $ } from './dom.js';

export function createGait({ handles, state, shown, views, controls, status }) {
  const { readGait, readNumber, setGait } = controls;
  const { reportError, clearError } = status;
  /** A handle moved (the overlay is already redrawn): numbers from the ready field. The time
   *  from the event to the numbers is kept in <body data-ms-move> (bench-page.mjs). */
  function onHandleMove(gait) {
    const t0 = performance.now();
    const spec = gaitSpec(gait);
    if (gait.mode === 'circle' && spec.kind === 'offset') setGait(circleOf(spec));
    shown.gaitMoved(spec);
    document.body.dataset.msMove = (performance.now() - t0).toFixed(3);
  }

  const onHandleCommit = (gait) => shown.gaitCommitted(gaitSpec(gait));

  /** The amplitude/offset inputs changed: the handles follow, then as a handle commit. */
  async function onGait() {
    let gait;
    try {
      gait = circleState(readGait());
    } catch (e) {
      reportError('gait', e);
      return;
    }
    clearError('gait');
    $('gait-mode').value = 'circle';
    handles.setGait(gait);
    onHandleMove(gait);
    views.onModel();
    return shown.refresh();
  }

  function onGaitMode(mode) {
    if (mode === 'circle') return onGait();
    if (mode === 'draw') {
      handles.setGait({ mode: 'draw', points: [] });
      return;
    }
    const prev = handles.gait;
    let gait;
    if (mode === 'ellipse') {
      const [c, r] = prev.center ? [prev.center, prev.radius ?? Math.max(prev.a, prev.b)] : [[0, 0], 5];
      gait = { mode: 'ellipse', center: c, a: r, b: 0.6 * r, phi: 0 };
    } else {
      const path = observedPath(state.pca);
      if (!path) return reportError('gait', new Error('the data has no complete cycle for an observed path'));
      gait = { mode: 'observed', points: path.points };
    }
    handles.setGait(gait);
    onHandleMove(gait);
    onHandleCommit(gait);
  }

  /** "use this template": the data's waves n (when within the engine's range), amplitude and
   *  offset into the controls, said beside the button, then one model update. */
  function onTemplate({ waves, amplitude, offset }) {
    const set = [];
    const previous = $('waves').value;
    if (Number.isFinite(waves)) {
      $('waves').value = String(waves);
      try {
        readNumber('waves', 'waves n');
        set.push(`waves n = ${waves}`);
      } catch {
        $('waves').value = previous;
        try { readNumber('waves', 'waves n'); } catch { /* an invalid field keeps its own message beside it */ }
        set.push(`waves n kept at ${previous} (the fit's ${waves} is outside the engine's range)`);
      }
    }
    setGait({ amplitude, offset });
    set.push(`κmλs (amplitude) = ${amplitude}`, `offset x_c = ${offset}`);
    setTemplateNote(`set ${set.join(', ')}`);
    onGait();
  }

  $('gait-mode').addEventListener('change', (e) => onGaitMode(e.target.value));
  return { onHandleMove, onHandleCommit, onGait, onTemplate };
}
