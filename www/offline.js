// Offline after the first visit: registers the service worker (sw.js) and hands it every
// same-origin resource this visit loaded, plus the worker-side modules, which the page's own
// resource timing does not list. Does nothing where service workers are unavailable (file://,
// old browsers); a failure only costs the offline copy, so it is reported as a warning
// (`warn` of status.js, passed in by main.js).

const WORKER_SIDE = ['./worker.js', './protocol.js', './midlines.js', './pkg/geophase.js', './pkg/geophase_bg.wasm', './'];

export async function registerOffline({ warn }) {
  if (!('serviceWorker' in navigator) || !window.isSecureContext) return;
  try {
    await navigator.serviceWorker.register(new URL('./sw.js', import.meta.url), { scope: './' });
    const ready = await navigator.serviceWorker.ready;
    const loaded = performance.getEntriesByType('resource').map((e) => e.name);
    const urls = [...WORKER_SIDE.map((u) => new URL(u, import.meta.url).href), ...loaded]
      .filter((u) => new URL(u).origin === location.origin);
    const done = new Promise((resolve) => {
      navigator.serviceWorker.addEventListener('message', (e) => { if (e.data?.cached) resolve(e.data.cached); }, { once: true });
    });
    ready.active.postMessage({ cache: urls });
    document.body.dataset.offline = String(await done);
  } catch (e) {
    warn('offline', `no offline copy: ${e.message}`);
  }
}
