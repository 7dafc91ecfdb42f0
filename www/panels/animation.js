// Animation panel: the body through one gait cycle along the direct RFT
// trajectory (`animation` export), with play, pause and a scrub slider; the body-frame
// origin is traced and, for sidewinding, the contact pattern shown (drawn by Rust).
import { fitCanvas } from '../canvas.js';
import { $, setNumber } from '../dom.js';

export const canvas = () => $('body-canvas');

/** The current step (0..steps). */
export const step = () => Number($('anim-step').value);

/** The player of the panel: play, pause and the slider; `draw(n)` draws step n, `onStep()`
 *  after the slider moved. Returns setAnimation(a, at). */
export function createAnimation({ draw, onStep }) {
  let anim = null;
  let playing = false;
  let raf = 0;

  function show(n) {
    $('anim-step').value = String(n);
    $('anim-step').setAttribute('aria-valuetext', `step ${n} of ${anim?.steps ?? 0}`);
    document.body.dataset.animStep = String(n);
    draw(n);
  }

  function tick() {
    if (!playing || !anim) return;
    show((step() + 1) % (anim.steps + 1));
    raf = requestAnimationFrame(tick);
  }

  function setPlaying(on) {
    playing = on && Boolean(anim);
    $('anim-play').textContent = playing ? 'pause' : 'play';
    $('anim-play').setAttribute('aria-pressed', String(playing));
    cancelAnimationFrame(raf);
    if (playing) raf = requestAnimationFrame(tick);
  }

  $('anim-play').addEventListener('click', () => setPlaying(!playing));
  $('anim-step').addEventListener('input', () => { setPlaying(false); show(step()); onStep(); });

  /** Shows a new `animation` result at step `at` (kept within range). */
  function setAnimation(a, at = 0) {
    anim = a;
    $('anim-step').max = String(a.steps);
    const last = a.steps * 3;
    setNumber('anim-dx', a.poses[last]);
    setNumber('anim-dy', a.poses[last + 1]);
    setNumber('anim-dtheta', a.poses[last + 2]);
    $('anim-solver').textContent = `${a.solver.solves} solves, ${a.solver.failures} failures`;
    show(Math.min(Math.max(0, at | 0), a.steps));
  }
  return { setAnimation };
}

export function drawBody(gp, a, n) {
  fitCanvas(canvas());
  gp.plot_body(canvas(), a, n);
}

export function animationCsv(a) {
  const rows = [];
  for (let n = 0; n <= a.steps; n++) {
    for (let k = 0; k < a.nodes; k++) {
      const i = n * a.nodes + k;
      rows.push([n, k, a.positions[2 * i], a.positions[2 * i + 1], a.contact[i], a.poses[3 * n], a.poses[3 * n + 1], a.poses[3 * n + 2]]);
    }
  }
  return { header: ['step', 'node', 'x', 'y', 'contact', 'frame_x', 'frame_y', 'frame_theta'], rows, meta: { net: a.net, solver: a.solver } };
}
