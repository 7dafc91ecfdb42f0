// Gait handles on the height-function panel: the gait as something you drag or draw.
//
// Modes (the gait as the bindings' GaitSpec, crate/src/analysis/maps.rs):
//   circle   : centre (x_c, y_c) and radius ρ, w = (ρ sin t + x_c, ρ cos t + y_c) (the paper's
//              offset circle when y_c = 0: `offset` spec with amplitude ρ + |x_c|);
//   ellipse  : centre, semi-axes a, b and rotation φ, w = c + R(φ)(a sin t, b cos t);
//   draw     : a free closed polyline drawn with the pointer;
//   observed : the loaded data's cycle-averaged (w1, w2) path (gait.js), a polyline.
// Handles: centre, rim (circle), axis a, axis b and rotation (ellipse); the selected one moves
// with the arrow keys (a tenth of a grid unit, Shift: one unit). Drags move a handle by the
// pointer's displacement, so a purely horizontal drag keeps y_c exactly.
//
// Pixels ↔ shape: `plot` is the heatmap's plot area as plot_height returns it ({left, top,
// width, height} in CSS px, w1/w2 [min, max]); the heatmap image is kept so that each move
// only repaints the overlay.
const HIT_PX = 12;
/** A finger covers more than a mouse pointer: a 44 px target (the usual minimum for touch). */
const HIT_PX_TOUCH = 22;
const SAMPLES = 160;

const rot = (phi, [x, y]) => [Math.cos(phi) * x - Math.sin(phi) * y, Math.sin(phi) * x + Math.cos(phi) * y];
const add = (a, b) => [a[0] + b[0], a[1] + b[1]];

/** Points of a gait state for drawing: the core's path of its gait spec (bindings
 *  `gait_path`, SAMPLES phases, or a polyline's vertices), so that the drawn gait is the
 *  integrated one; a path being drawn is its points so far. */
function pathOf(gp, g) {
  if (g.mode === 'draw' || g.mode === 'observed') return g.points;
  const flat = gp.gait_path(gaitSpec(g), SAMPLES);
  return Array.from({ length: flat.length / 2 }, (_, k) => [flat[2 * k], flat[2 * k + 1]]);
}

/** The circle of the amplitude/offset controls as a handles state: the offset circle of
 *  outer extent `amplitude` about (offset, 0), radius ρ = amplitude − |offset| (the inverse
 *  of `gaitSpec`, crate/src/shape/gait.rs `Circle`). */
export function circleState({ amplitude, offset }) {
  return { mode: 'circle', center: [offset, 0], radius: amplitude - Math.abs(offset) };
}

/** amplitude/offset of a gait spec for the read-outs ({} when it is not an offset circle). */
export function circleOf(spec) {
  return spec.kind === 'offset' ? { amplitude: spec.amplitude, offset: spec.offset } : {};
}

/** The GaitSpec object of a gait state (for Analysis.integrate, rft_net and the CLI). */
export function gaitSpec(g) {
  if (g.mode === 'draw' || g.mode === 'observed') return { kind: 'polyline', points: g.points };
  const [xc, yc] = g.center;
  if (g.mode === 'circle' && yc === 0) return { kind: 'offset', amplitude: g.radius + Math.abs(xc), offset: xc };
  const [a, b, phi] = g.mode === 'ellipse' ? [g.a, g.b, g.phi] : [g.radius, g.radius, 0];
  return { kind: 'ellipse', a, b, phi, center: [xc, yc] };
}

/** The handles of a gait state: name → shape point. */
function handlesOf(g) {
  if (g.mode === 'circle') return { centre: g.center, rim: add(g.center, [0, g.radius]) };
  if (g.mode === 'ellipse') {
    return {
      centre: g.center,
      a: add(g.center, rot(g.phi, [g.a, 0])),
      b: add(g.center, rot(g.phi, [0, g.b])),
      rotation: add(g.center, rot(g.phi, [1.25 * g.a, 0])),
    };
  }
  return {};
}

export class GaitHandles {
  /** Handles on `canvas`, the path drawn by the bindings `gp`; `onChange(gait)` after every
   *  move (within the same frame as the redraw). */
  constructor(canvas, gp, { onChange, onCommit }) {
    this.canvas = canvas;
    this.gp = gp;
    this.onChange = onChange;
    this.onCommit = onCommit; // a drag or drawing ended (schedule the slow work)
    this.gait = { mode: 'circle', center: [0, 0], radius: 6 };
    this.selected = 'centre';
    this.plot = null;
    this.base = null; // the heatmap as drawn by Rust
    this.drag = null;
    canvas.tabIndex = 0;
    canvas.addEventListener('pointerdown', (e) => this.down(e));
    canvas.addEventListener('pointermove', (e) => this.move(e));
    canvas.addEventListener('pointerup', (e) => this.up(e));
    canvas.addEventListener('pointercancel', (e) => this.up(e));
    canvas.addEventListener('keydown', (e) => this.key(e));
  }

  /** A freshly drawn heatmap and its plot area: keep both, draw the overlay. */
  setPlot(plot) {
    this.plot = plot;
    this.canvas.dataset.plot = JSON.stringify(plot);
    const copy = this.base ?? document.createElement('canvas');
    copy.width = this.canvas.width;
    copy.height = this.canvas.height;
    copy.getContext('2d').drawImage(this.canvas, 0, 0);
    this.base = copy;
    // Measured once per heatmap: reading the layout on every move would force a reflow.
    this.dpr = this.canvas.width / this.canvas.getBoundingClientRect().width || 1;
    this.draw();
  }

  setGait(gait) {
    this.gait = gait;
    const names = Object.keys(handlesOf(gait));
    if (!names.includes(this.selected)) this.selected = names[0] ?? null;
    this.draw();
  }

  spec() {
    return gaitSpec(this.gait);
  }

  toPx([w1, w2]) {
    const p = this.plot;
    return [
      p.left + ((w1 - p.w1[0]) / (p.w1[1] - p.w1[0])) * p.width,
      p.top + ((p.w2[1] - w2) / (p.w2[1] - p.w2[0])) * p.height,
    ];
  }

  /** Shape units per CSS pixel along w1 and w2. */
  scale() {
    const p = this.plot;
    return [(p.w1[1] - p.w1[0]) / p.width, (p.w2[1] - p.w2[0]) / p.height];
  }

  fromPx([x, y]) {
    const [s1, s2] = this.scale();
    return [this.plot.w1[0] + (x - this.plot.left) * s1, this.plot.w2[1] - (y - this.plot.top) * s2];
  }

  draw() {
    if (!this.plot || !this.base) return;
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.base, 0, 0);
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    let path = [];
    try {
      path = pathOf(this.gp, this.gait).map((w) => this.toPx(w));
    } catch (e) {
      console.error('geophase gait path:', e); // the handles still show; the numbers say why
    }
    if (path.length > 1) {
      ctx.beginPath();
      path.forEach(([x, y], k) => (k ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
      if (!this.drag?.drawing) ctx.closePath();
      ctx.lineWidth = 2;
      ctx.strokeStyle = 'black';
      ctx.stroke();
    }
    for (const [name, w] of Object.entries(handlesOf(this.gait))) {
      const [x, y] = this.toPx(w);
      ctx.beginPath();
      ctx.arc(x, y, name === this.selected ? 6 : 4.5, 0, 2 * Math.PI);
      ctx.fillStyle = name === this.selected ? '#ffd400' : 'white';
      ctx.fill();
      ctx.lineWidth = 1.5;
      ctx.stroke();
    }
    this.canvas.dataset.handles = JSON.stringify(
      Object.fromEntries(Object.entries(handlesOf(this.gait)).map(([k, w]) => [k, this.toPx(w)])));
  }

  /** CSS px of an event in the canvas (its box is read at pointerdown, not on every move). */
  at(e) {
    const r = this.rect;
    return [e.clientX - r.left, e.clientY - r.top];
  }

  down(e) {
    if (!this.plot) return;
    this.rect = this.canvas.getBoundingClientRect();
    const px = this.at(e);
    const hit = Object.entries(handlesOf(this.gait))
      .map(([name, w]) => [name, Math.hypot(...this.toPx(w).map((v, i) => v - px[i]))])
      .filter(([, d]) => d <= (e.pointerType === 'touch' ? HIT_PX_TOUCH : HIT_PX))
      .sort((a, b) => a[1] - b[1])[0];
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      // a synthetic event's pointer cannot be captured; the drag still works inside the canvas
    }
    if (hit) {
      this.selected = hit[0];
      this.drag = { handle: hit[0], px, gait: structuredClone(this.gait) };
    } else if (this.gait.mode === 'draw') {
      this.drag = { drawing: true, points: [this.fromPx(px)], last: px };
      this.gait = { mode: 'draw', points: this.drag.points };
    } else return;
    e.preventDefault();
    this.draw();
  }

  move(e) {
    if (!this.drag) return;
    const px = this.at(e);
    if (this.drag.drawing) {
      if (Math.hypot(px[0] - this.drag.last[0], px[1] - this.drag.last[1]) < 3) return;
      this.drag.points.push(this.fromPx(px));
      this.drag.last = px;
      this.draw();
      return;
    }
    const [s1, s2] = this.scale();
    const d = [(px[0] - this.drag.px[0]) * s1, -(px[1] - this.drag.px[1]) * s2];
    this.update(moved(this.drag.gait, this.drag.handle, d, this.fromPx(px)));
  }

  up() {
    if (!this.drag) return;
    const { drawing, points } = this.drag;
    this.drag = null;
    if (drawing) {
      if (points.length >= 3) this.update({ mode: 'draw', points });
      else this.draw();
    }
    this.onCommit?.(this.gait);
  }

  key(e) {
    const step = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[e.key];
    if (!step || !this.selected || !this.plot) return;
    e.preventDefault();
    const unit = e.shiftKey ? 1 : 0.1;
    const d = [step[0] * unit, step[1] * unit];
    const target = add(handlesOf(this.gait)[this.selected], d);
    this.update(moved(this.gait, this.selected, d, target));
    this.onCommit?.(this.gait);
  }

  update(gait) {
    this.gait = gait;
    this.draw();
    this.onChange(gait);
  }
}

/** `gait` with `handle` moved by `d` (shape units) to `target`. */
function moved(gait, handle, d, target) {
  const g = structuredClone(gait);
  const rel = [target[0] - g.center[0], target[1] - g.center[1]];
  if (handle === 'centre') g.center = add(g.center, d);
  else if (handle === 'rim') g.radius = Math.max(0.05, Math.hypot(...rel));
  else if (handle === 'a') g.a = Math.max(0.05, rot(-g.phi, rel)[0]);
  else if (handle === 'b') g.b = Math.max(0.05, rot(-g.phi, rel)[1]);
  else if (handle === 'rotation') g.phi = Math.atan2(rel[1], rel[0]);
  return g;
}
