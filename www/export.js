// Exports of every plot and result: PNG at device resolution (the canvas's own
// pixels), SVG (the same Rust plot drawn by plotters' SVG backend at the canvas's CSS size),
// CSV (one table per result, `# key: value` header lines for scalars) and JSON (the result's
// keys as the bindings and the CLI return them, plus `params`, the model and call parameters
// that made it, and `version`). Float64Arrays become plain arrays in JSON.

/** Save `blob` as `name` through a temporary link. */
function save(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

const plain = (_, v) => (ArrayBuffer.isView(v) ? Array.from(v) : v);

export function toJson(result, params, version) {
  return JSON.stringify({ ...result, params, version }, plain, 2);
}

/** CSV text of `rows` (arrays) under `header`, after `# key: value` lines for `meta`. */
export function toCsv(header, rows, meta = {}) {
  const cell = (v) => {
    const s = typeof v === 'number' ? String(v) : String(v ?? '');
    return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
  };
  const lines = Object.entries(meta).map(([k, v]) => `# ${k}: ${typeof v === 'object' ? JSON.stringify(v, plain) : v}`);
  lines.push(header.join(','));
  for (const r of rows) lines.push(r.map(cell).join(','));
  return `${lines.join('\n')}\n`;
}

/** A button with `data-testid="export-<panel>-<kind>"`. */
function button(panel, kind, onClick) {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = kind.toUpperCase();
  b.title = `download ${kind.toUpperCase()}`;
  b.id = `export-${panel}-${kind}`;
  b.dataset.testid = `export-${panel}-${kind}`;
  b.addEventListener('click', onClick);
  return b;
}

/**
 * Adds export buttons for `panel` to `container`. `plot` = {canvas, svg(width, height) -> text}
 * (PNG, SVG); `result` = () => {csv: {header, rows, meta}, json: {result, params}} or null
 * while there is none (CSV, JSON). `onError(e)` reports failures.
 */
export function addExports(container, panel, { plot, result, version, onError }) {
  const box = document.createElement('span');
  box.className = 'exports';
  box.append('export ');
  const guard = (fn) => () => {
    try {
      fn();
    } catch (e) {
      onError(e);
    }
  };
  const need = () => {
    const r = result?.();
    if (!r) throw new Error(`${panel}: nothing to export yet`);
    return r;
  };
  if (plot) {
    box.append(button(panel, 'png', guard(() => {
      plot.canvas.toBlob((blob) => (blob ? save(blob, `geophase-${panel}.png`) : onError(new Error(`${panel}: empty canvas`))), 'image/png');
    })));
    box.append(button(panel, 'svg', guard(() => {
      const r = plot.canvas.getBoundingClientRect();
      const text = plot.svg(Math.max(16, Math.round(r.width)), Math.max(16, Math.round(r.height)));
      save(new Blob([text], { type: 'image/svg+xml' }), `geophase-${panel}.svg`);
    })));
  }
  if (result) {
    box.append(button(panel, 'csv', guard(() => {
      const { csv } = need();
      save(new Blob([toCsv(csv.header, csv.rows, csv.meta)], { type: 'text/csv' }), `geophase-${panel}.csv`);
    })));
    box.append(button(panel, 'json', guard(() => {
      const { json } = need();
      save(new Blob([toJson(json.result, json.params, version())], { type: 'application/json' }), `geophase-${panel}.json`);
    })));
  }
  container.append(box);
}
