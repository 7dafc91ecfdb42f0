// The page's shared state, created once by main.js and passed to the controllers that read
// it (update.js: one analysis per model and what it shows; gait.js: the gait; main.js: the
// data), and the drawing of a Rust plot with its failure in the status area (`drawing`, given
// the status controller of status.js).

export function createState() {
  return {
    files: null, // null = built-in example, else [{name, text}]
    exampleText: null,
    pca: null,
    entry: null, // the analysis on screen
    presets: [],
    preset: null,
    performanceFrame: 0, // requestAnimationFrame id of a pending performance redraw
    shownSweep: null, // the sweep on screen, as the performance panel reads it
    gaitMark: null, // the current gait on the performance plot: {amplitude (circles) | null, geometric}
    observed: null, // the loaded files' observed displacement on the performance plot: {amplitude, displacement, displacement_sd}
  };
}

/** The drawing helpers that report to `status` (status.js createStatus). */
export function drawing({ clearError, reportError, warn }) {
  /** Draw with a Rust plot function; a failure is reported under `kind`. With `canvas`, its
   *  `data-drawn` counts the draws (the tests wait on it). */
  function draw(kind, fn, canvas) {
    try {
      const out = fn();
      if (canvas) canvas.dataset.drawn = String(Number(canvas.dataset.drawn ?? 0) + 1);
      clearError(kind);
      return out;
    } catch (e) {
      console.error(`geophase ${kind}:`, e);
      reportError(kind, e);
      return undefined;
    }
  }

  function warnFailures(kind, solver) {
    const n = solver?.failures ?? 0;
    warn(kind, n > 0
      ? `${n} of ${solver.solves} body-velocity solves did not converge (Newton); the numbers may be off`
      : '');
  }

  return { draw, warnFailures };
}
