// Data panel: choose midline files (file input, several at once, or drag and drop), the
// input format, or go back to the built-in example; shows the plausibility warnings of a PCA.
// Files travel as raw bytes (Uint8Array) or, when large, as the File to be read in chunks, so
// the core tells zip archives, images and binary files apart by their content; a file that is not midline data is refused here, before it
// replaces the current data or its source label.
import { $ } from '../dom.js';

/** Files up to this size travel as bytes (and are kept in the browser for reloads); larger
 *  ones travel as the File itself and the worker reads them in chunks (www/midlines.js), so
 *  that their text is never whole in memory. */
export const WHOLE_BYTES = 4 << 20;

/** Bytes that midline_kind looks at (sniff::PROBE in the crate), plus a byte order mark. */
const HEAD_BYTES = 8192 + 3;

async function bytesOf(f, end) {
  try {
    return new Uint8Array(await (end === undefined ? f : f.slice(0, end)).arrayBuffer());
  } catch (e) {
    throw new Error(`${f.name}: cannot read file (${e.message})`);
  }
}

const blank = (bytes) => bytes.every((b) => b === 32 || (b >= 9 && b <= 13));

/** FileList -> [{name, bytes} or {name, file}] (read in parallel); throws for a file that is
 *  not midline data, told from its head (the whole file when the head is only white space). */
async function readFiles(gp, list) {
  return Promise.all([...list].map(async (f) => {
    if (f.size <= WHOLE_BYTES) {
      const bytes = await bytesOf(f);
      gp.midline_kind(f.name, bytes); // throws "picture.png is a PNG image, not a midline file"
      return { name: f.name, bytes };
    }
    const head = await bytesOf(f, HEAD_BYTES);
    gp.midline_kind(f.name, blank(head) ? await bytesOf(f) : head);
    return { name: f.name, file: f };
  }));
}

/** Shows the report's `warnings` (strings) under the source label; none clears them. */
export function showWarnings(report) {
  let box = $('data-warnings');
  if (!box) {
    box = document.createElement('ul');
    box.id = 'data-warnings';
    box.dataset.testid = 'data-warnings';
    box.className = 'warnings';
    $('data-source').closest('p').after(box);
  }
  const items = (report?.warnings ?? []).map((w) => {
    const li = document.createElement('li');
    li.textContent = `warning: ${w}`;
    return li;
  });
  box.replaceChildren(...items);
  box.hidden = items.length === 0;
}

export function format() {
  return $('format').value;
}

export function setSource(text) {
  $('data-source').textContent = text;
}

/** `gp` the bindings (their `midline_kind` refuses what is not midline data); onFiles(files)
 *  with files = [{name, bytes} or {name, file}]; onExample(); onFormat() (the format or the
 *  min likelihood changed); onError(err). */
export function initDataPanel({ gp, onFiles, onExample, onFormat, onError }) {
  const input = $('file-input');
  const zone = $('drop-zone');
  // Zipped WCON (`.wcon.zip`, as the WCON specification recommends) is read too.
  if (!input.accept.split(',').includes('.zip')) input.accept += ',.zip';
  const take = async (list) => {
    if (!list || list.length === 0) return;
    try {
      onFiles(await readFiles(gp, list));
    } catch (e) {
      onError(e);
    }
  };
  input.addEventListener('change', () => {
    take(input.files).finally(() => { input.value = ''; }); // same file again still fires
  });
  for (const ev of ['dragenter', 'dragover']) {
    zone.addEventListener(ev, (e) => {
      e.preventDefault();
      e.dataTransfer.dropEffect = 'copy';
      zone.classList.add('dragover');
    });
  }
  for (const ev of ['dragleave', 'dragend']) zone.addEventListener(ev, () => zone.classList.remove('dragover'));
  zone.addEventListener('drop', (e) => {
    e.preventDefault();
    zone.classList.remove('dragover');
    take(e.dataTransfer.files);
  });
  // Dropping a file outside the zone must not navigate away from the page.
  window.addEventListener('dragover', (e) => e.preventDefault());
  window.addEventListener('drop', (e) => e.preventDefault());
  $('format').addEventListener('change', () => onFormat());
  $('min-likelihood').addEventListener('change', () => onFormat()); // a reading option, like the format
  $('use-example').addEventListener('click', () => onExample());
}
