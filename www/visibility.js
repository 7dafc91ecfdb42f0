// Work for panels below the fold: a panel computes and draws only while it is open and near
// the viewport. Work for a hidden panel waits (the newest per key) and runs when the panel
// comes into view, so that the panels below the fold cost nothing while the model changes.
// A panel NAME is the element #NAME-panel inside its <details id="NAME-details">.
import { $ } from './dom.js';

/** `whenVisible(panel, key, fn)`: runs `fn` now if `panel` is live, else once it becomes
 *  live (replacing older work of the same `key`). */
export function createVisibility(panels) {
  const visible = new Set();
  const pending = new Map(panels.map((p) => [p, new Map()]));
  const live = (panel) => visible.has(panel) && $(`${panel}-details`).open;

  function flush(panel) {
    if (!live(panel)) return;
    const work = [...pending.get(panel).values()];
    pending.get(panel).clear();
    for (const fn of work) fn();
  }

  const io = new IntersectionObserver((entries) => {
    for (const e of entries) {
      const panel = e.target.id.replace(/-panel$/, '');
      if (e.isIntersecting) visible.add(panel);
      else visible.delete(panel);
      flush(panel);
    }
  }, { rootMargin: '200px' });
  for (const p of panels) {
    io.observe($(`${p}-panel`));
    $(`${p}-details`).addEventListener('toggle', () => flush(p));
  }

  return {
    whenVisible(panel, key, fn) {
      pending.get(panel).set(key, fn);
      flush(panel);
    },
  };
}
