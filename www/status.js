// The visible status area: what is running (with the elapsed time), progress (grid rows
// sampled of rows, also in <progress data-done data-total>), the cancel button, timings,
// warnings (e.g. solver failures) and every error (never silent).
// It also keeps <body data-state="busy|idle|error" data-started=N data-done=N>, which the
// e2e test uses to wait for the page to settle.
//
// createStatus() is called once by main.js, before the wasm loads; every controller that
// reports gets it in its deps.
import { $ } from './dom.js';

export function createStatus() {
  const statusEl = $('status');
  const progressEl = $('progress');
  const errorsEl = $('errors');
  const warningsEl = $('warnings');
  const cancelEl = $('cancel');

  const running = new Map(); // token -> {kind, t0} (several runs of one kind may overlap)
  const errors = new Map();  // kind -> message
  const timings = new Map(); // kind -> ms
  const warnings = new Map(); // kind -> message
  let ticker = 0;
  let cancelledRun = false; // the last action was cancelled: the screen shows older results
  let started = 0;
  let done = 0;

  function render() {
    const body = document.body;
    body.dataset.started = String(started);
    body.dataset.done = String(done);
    const state = running.size ? 'busy' : errors.size ? 'error' : 'idle';
    body.dataset.state = state;
    statusEl.dataset.state = state === 'idle' && cancelledRun ? 'cancelled' : state;
    if (running.size) {
      const t0 = Math.min(...[...running.values()].map((r) => r.t0));
      const elapsed = (performance.now() - t0) / 1000;
      const kinds = [...new Set([...running.values()].map((r) => r.kind))].join(', ');
      statusEl.textContent = `computing: ${kinds}…${elapsed >= 1 ? ` (${elapsed.toFixed(0)} s)` : ''}`;
      ticker ||= setInterval(render, 500);
    } else if (errors.size) {
      statusEl.textContent = `${errors.size} error${errors.size > 1 ? 's' : ''} (see below)`;
    } else if (cancelledRun) {
      statusEl.textContent = 'cancelled: the plots and numbers are the last finished ones, not those of the controls (change a control to compute again)';
    } else {
      const t = [...timings].map(([k, ms]) => `${k} ${ms < 1000 ? `${Math.round(ms)} ms` : `${(ms / 1000).toFixed(1)} s`}`);
      statusEl.textContent = `ready${t.length ? ` (${t.join(', ')})` : ''}`;
    }
    cancelEl.disabled = !running.size;
    if (!running.size && ticker) {
      clearInterval(ticker);
      ticker = 0;
    }
    warningsEl.hidden = warnings.size === 0;
    warningsEl.textContent = [...warnings].map(([k, m]) => `${k}: ${m}`).join('\n');
    errorsEl.hidden = errors.size === 0;
    errorsEl.textContent = [...errors].map(([k, m]) => `${k}: ${m}`).join('\n');
  }

  /** Mark `kind` as running; returns end(error?) to call exactly once. */
  function begin(kind) {
    started++;
    const token = Symbol(kind);
    running.set(token, { kind, t0: performance.now() });
    errors.delete(kind);
    cancelledRun = false;
    render();
    let ended = false;
    return (error) => {
      if (ended) return;
      ended = true;
      done++;
      const { t0 } = running.get(token);
      running.delete(token);
      if (error) errors.set(kind, error.message || String(error));
      else timings.set(kind, performance.now() - t0);
      render();
    };
  }

  /** Record an error outside any run (a plot, a file read, an uncaught exception). */
  function reportError(kind, error) {
    errors.set(kind, error?.message || String(error));
    render();
  }

  function clearError(kind) {
    if (errors.delete(kind)) render();
  }

  /** Show `doneN` of `total`; total 0 = running, amount unknown (an indeterminate bar). */
  function progress(doneN, total) {
    progressEl.dataset.done = String(doneN);
    progressEl.dataset.total = String(total);
    if (total === 0) {
      progressEl.hidden = false;
      progressEl.removeAttribute('value');
      return;
    }
    progressEl.hidden = doneN >= total;
    progressEl.max = total;
    progressEl.value = doneN;
  }

  /** The cancel button calls `fn` (which stops the newest work; results on screen stay). */
  function onCancel(fn) {
    cancelEl.addEventListener('click', () => {
      cancelledRun = running.size > 0;
      fn();
      document.body.dataset.cancelled = String(Number(document.body.dataset.cancelled ?? 0) + 1);
    });
  }

  /** Record how long a compound action took (shown with the job timings). */
  function timing(kind, ms) {
    timings.delete(kind); // re-insert: the newest update is listed last
    timings.set(kind, ms);
    document.body.dataset[`ms${kind[0].toUpperCase()}${kind.slice(1)}`] = String(Math.round(ms));
    render();
  }

  /** A warning (not an error): shown until replaced or cleared; `message` empty clears it. */
  function warn(kind, message) {
    if (message) warnings.set(kind, message);
    else warnings.delete(kind);
    render();
  }

  return { begin, reportError, clearError, progress, onCancel, timing, warn };
}
