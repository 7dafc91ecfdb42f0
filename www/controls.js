// The model and gait controls: substrate and its parameters (from the bindings' catalogue,
// see catalogue.js), preset, waves, frame, gait amplitude/offset, grid and the bracket
// option. Reads them into the parameter objects of the bindings, and fills them from a preset
// or a measured template.
//
// createControls(deps) is called once by main.js; deps: catalogue (makeCatalogue of the
// bindings' substrates()) and the callbacks of initialise (below). It returns the readers and
// setters of the form that the other controllers get in their deps.
import { idOf, tooltip } from './catalogue.js';
import { helpButton } from './help.js';
import { $ } from './dom.js';
import { readNodes } from './panels/nodes.js';

const BASE_ID = 'base-substrate';
const SIDEWINDING = 'sidewinding';
const rangeText = (l) => `${l.min_exclusive ? '>' : '≥'} ${l.min}${l.max !== undefined ? ` and ≤ ${l.max}` : ''}`;

/** Shows `message` beside input `el` (empty clears it); the field is marked invalid too. */
function fieldError(el, message) {
  el.setCustomValidity(message);
  el.setAttribute('aria-invalid', message ? 'true' : 'false');
  let note = el.parentElement.querySelector(':scope > .field-error');
  if (!message) {
    note?.remove();
    return;
  }
  if (!note) {
    note = document.createElement('span');
    note.className = 'field-error';
    note.id = `${el.id}-error`;
    note.setAttribute('role', 'alert');
    el.after(note);
  }
  note.textContent = message;
}

export function createControls({ catalogue, onModel, onGait, onOptions, onPreset, onComponent }) {
  const cat = catalogue;
  /** The engine's range of each input, by id ({min, max, min_exclusive, integer}): the
   *  catalogue's parameters, the body's waves and the grid's nodes per axis (the same limits
   *  the bindings check), so an input never accepts what the engine refuses. */
  const limits = new Map();

  /** A number from an input within its range, or an Error naming the field (also shown beside it). */
  function num(id, label) {
    const el = $(id);
    if (!el) throw new Error(`internal error: no input #${id}`);
    const v = el.value.trim() === '' ? NaN : Number(el.value);
    const l = limits.get(id);
    let message = '';
    if (!Number.isFinite(v)) message = `enter a number (got "${el.value}")`;
    else if (l?.integer && !Number.isInteger(v)) message = `enter a whole number (got ${v})`;
    else if (l && (v < l.min || (l.min_exclusive && v <= l.min) || (l.max !== undefined && v > l.max))) {
      message = `must be ${rangeText(l)} (got ${v})`;
    }
    fieldError(el, message);
    if (message) throw Object.assign(new Error(`${label}: ${message}`), { field: id });
    return v;
  }

  /** The number in input `id` within its engine range (an Error naming `label` if not). */
  const readNumber = (id, label) => num(id, label);

  /** Takes the limits of input `id` (and sets its min/max/step for the browser's own checks). */
  function limit(id, l) {
    limits.set(id, l);
    const el = $(id);
    if (!el) return;
    el.min = String(l.min);
    if (l.max !== undefined) el.max = String(l.max);
    el.step = l.integer ? '1' : 'any';
  }

  const substrateId = () => $('substrate').value;
  const baseId = () => $(BASE_ID)?.value ?? cat.defaultBase;
  const shownParams = () => cat.paramsOf(substrateId(), baseId());

  function numberInput(param, value) {
    const label = document.createElement('label');
    label.title = tooltip(param);
    label.append(`${param.label} `);
    const input = document.createElement('input');
    Object.assign(input, { id: param.id, type: 'number', value: String(value ?? param.default), step: 'any' });
    input.min = String(param.min);
    input.max = String(param.max);
    limits.set(param.id, param);
    input.dataset.testid = param.id;
    input.dataset.key = param.key;
    label.append(input);
    if (param.unit) {
      const unit = document.createElement('span');
      unit.className = 'unit';
      unit.textContent = param.unit;
      label.append(' ', unit);
    }
    label.append(...helpButton(tooltip(param), `${param.id}-help`));
    return label;
  }

  function baseSelect(value) {
    const label = document.createElement('label');
    label.title = `base_substrate: force law under the sidewinding contact (default ${cat.defaultBase}); its parameters follow`;
    label.append('base law ');
    const select = document.createElement('select');
    select.id = BASE_ID;
    select.dataset.testid = BASE_ID;
    for (const law of cat.laws) select.append(new Option(law.name, law.name));
    select.value = value ?? cat.defaultBase;
    label.append(select);
    return label;
  }

  /** Re-create the parameter inputs of the chosen substrate; `values` (by key) override defaults. */
  function renderSubstrateParams(values = {}) {
    const box = $('substrate-params');
    const base = values.base_substrate ?? baseId();
    box.replaceChildren();
    if (substrateId() === SIDEWINDING) box.append(baseSelect(base));
    for (const p of cat.paramsOf(substrateId(), base)) box.append(numberInput(p, values[p.key]));
  }

  function setGridDefault() {
    $('grid').value = String(cat.byName(substrateId()).interactive_grid);
  }

  /** {substrate, <substrate params>, waves, frame} for the bindings (only set keys). */
  function readModel() {
    const model = { substrate: substrateId() };
    if (model.substrate === SIDEWINDING) model.base_substrate = baseId();
    for (const p of shownParams()) model[p.key] = num(p.id, p.label);
    model.waves = num('waves', 'waves n');
    model.frame = $('frame').value;
    return model;
  }

  function readGait() {
    const amplitude = num('amplitude', 'amplitude');
    const offset = num('offset', 'offset');
    if (Math.abs(offset) >= amplitude) {
      const message = `|offset| must be < amplitude (${amplitude}), got ${offset}`;
      fieldError($('offset'), message);
      throw Object.assign(new Error(`offset: ${message}`), { field: 'offset' });
    }
    return { amplitude, offset };
  }

  function readGrid() {
    return num('grid', 'grid');
  }

  /** The `pca` reading options of the data panel: format, DeepLabCut's min likelihood and
   *  the picked nodes (panels/nodes.js; absent for the file's own points). */
  function readReading() {
    const nodes = readNodes();
    return { format: $('format').value, min_likelihood: num('min-likelihood', 'min likelihood'), ...(nodes ? { nodes } : {}) };
  }

  /** Options of predict and the sweep that do not change the height function. */
  function readOptions() {
    return { bracket: $('bracket').checked };
  }

  function readComponent() {
    return $('component').value;
  }

  function readPresetName() {
    return $('preset').value;
  }

  /** The UI values a preset stands for: its parameters as the bindings resolved them. */
  function presetValues(preset) {
    const substrate = preset.params.substrate;
    const values = { ...preset.values, substrate, waves: preset.waves, amplitude: preset.amplitude, offset: 0 };
    if (substrate === SIDEWINDING) values.base_substrate = preset.params.base_substrate ?? cat.defaultBase;
    return values;
  }

  /** Fill substrate, its params, waves and the gait (centred circle) from a preset. */
  function applyPreset(preset) {
    const v = presetValues(preset);
    if (!cat.byName(v.substrate)) throw new Error(`preset ${preset.name}: unknown substrate ${v.substrate}`);
    $('substrate').value = v.substrate;
    renderSubstrateParams(v);
    setGridDefault();
    $('waves').value = String(v.waves);
    setGait({ amplitude: v.amplitude, offset: 0 });
  }

  /** Labels of the controls that no longer hold the preset's values. */
  function presetChanges(preset) {
    const v = presetValues(preset);
    const changed = [];
    const differs = (id, want) => $(id) && Number($(id).value) !== Number(want);
    if (substrateId() !== v.substrate) return ['substrate'];
    if (v.base_substrate && baseId() !== v.base_substrate) changed.push('base law');
    for (const p of shownParams()) if (differs(p.id, v[p.key])) changed.push(p.label);
    if (differs('waves', v.waves)) changed.push('waves');
    if (differs('amplitude', v.amplitude)) changed.push('amplitude');
    if (differs('offset', 0)) changed.push('offset');
    return changed;
  }

  /** Puts `value` into the input of the shown model parameter `key` and recomputes, as a
   *  typed value would (the fit's "use the fitted value"). */
  function setParam(key, value) {
    const el = $(idOf(key));
    if (!el || !shownParams().some((p) => p.key === key)) throw new Error(`internal error: no input for the model parameter ${key}`);
    el.value = String(value);
    el.dispatchEvent(new Event('change', { bubbles: true }));
  }

  function setGait({ amplitude, offset }) {
    $('amplitude').value = String(amplitude);
    $('offset').value = String(offset);
  }

  /** Fill the preset select: "none" and then every preset of the bindings. */
  function setPresets(presets) {
    const select = $('preset');
    select.replaceChildren(new Option('none', ''));
    for (const p of presets) {
      const o = new Option(p.name, p.name);
      o.title = p.description;
      select.append(o);
    }
    select.value = '';
  }

  /**
   * Wire the controls (once, on creation). Model inputs (substrate and its params, waves,
   * frame, grid) call onModel; gait inputs (amplitude, offset) call onGait; bracket calls
   * onOptions; the preset select calls onPreset(name); the height component calls
   * onComponent. Typing is debounced; 'change' fires at once.
   */
  function initialise() {
    const select = $('substrate');
    for (const s of cat.substrates) {
      const o = new Option(s.label, s.name);
      o.title = `${s.name}: ${s.description} (${s.source}); default grid ${s.interactive_grid}`;
      select.append(o);
    }
    select.value = cat.substrates[0].name;
    const waves = cat.body.find((p) => p.key === 'waves');
    $('waves').value = String(waves.default);
    $('waves').title = tooltip(waves);
    limit('waves', waves);
    limit('grid', { ...cat.raw.grid, integer: true });
    limit('amplitude', { min: 0, min_exclusive: true });
    $('grid').title += `; ${cat.raw.grid.min} to ${cat.raw.grid.max} (the engine's limits)`;
    const likelihood = cat.raw.min_likelihood;
    $('min-likelihood').value = String(likelihood.default);
    $('min-likelihood-label').title = tooltip(likelihood);
    limit('min-likelihood', likelihood);
    renderSubstrateParams();
    setGridDefault();

    const debounced = (fn, ms = 350) => {
      let t = 0;
      return { now: () => { clearTimeout(t); fn(); }, later: () => { clearTimeout(t); t = setTimeout(fn, ms); } };
    };
    const model = debounced(onModel);
    const gait = debounced(onGait);
    const form = $('controls');
    // Enter in an input must not submit (and reload) the page; no inline handler under the CSP.
    form.addEventListener('submit', (e) => e.preventDefault());
    const kind = (el) => (el.id === 'amplitude' || el.id === 'offset' ? gait : model);
    form.addEventListener('input', (e) => {
      if (e.target.tagName === 'INPUT' && e.target.type === 'number') kind(e.target).later();
    });
    form.addEventListener('change', (e) => {
      const id = e.target.id;
      if (id === 'preset') return onPreset(e.target.value);
      if (id === 'bracket') return onOptions();
      if (id === 'substrate') {
        renderSubstrateParams();
        setGridDefault();
      } else if (id === BASE_ID) {
        // contact a, b survive a change of base law; the law's own params start at their defaults
        const keep = {};
        for (const p of cat.byName(SIDEWINDING).params) keep[p.key] = $(idOf(p.key))?.value;
        renderSubstrateParams({ ...keep, base_substrate: e.target.value });
      }
      return kind(e.target).now();
    });
    $('component').addEventListener('change', () => onComponent());
    $('height-quiver').addEventListener('change', () => onComponent());
    $('height-family').addEventListener('change', () => onComponent());
  }

  initialise();
  return {
    readNumber, readModel, readGait, readGrid, readReading, readOptions, readComponent, readPresetName,
    presetValues, applyPreset, presetChanges, setGait, setParam, setPresets,
  };
}
