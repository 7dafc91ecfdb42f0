// The whole view as a small JSON object: model, gait, grid, options, preset,
// height component, data source and the panel choices. It lives in the URL hash
// (`#view=<JSON>`), so that a reload keeps it and a copied link reproduces it; the page
// without a hash starts from the defaults. The loaded files' text goes to localStorage where
// it fits (browsers allow ~5 MB per origin), so that a reload keeps the data too;
// `saveFiles` says whether it did. The hash names loaded files only when the user asks
// (`LOADED` stands in for the names otherwise), so a shared link does not carry them.
const FILES_KEY = 'geophase.files';

/** The view's data source for loaded files whose names the link leaves out. */
export const LOADED = 'loaded files';

/** The view in the URL hash, or null. */
export function loadView() {
  const m = location.hash.match(/^#view=(.*)$/);
  try {
    return m ? JSON.parse(decodeURIComponent(m[1])) : null;
  } catch {
    return null;
  }
}

/** Writes `view` to the hash (without a history entry). */
export function saveView(view) {
  history.replaceState(null, '', `#view=${encodeURIComponent(JSON.stringify(view))}`);
}

/** Keeps `files` ([{name, text}]) for a reload; returns a sentence saying whether they fit. */
export function saveFiles(files) {
  // Files from the file input arrive as bytes: keep them as text, unless they are a zip
  // archive (binary, and JSON holds no bytes).
  const zip = (f) => f.bytes && f.bytes[0] === 0x50 && f.bytes[1] === 0x4b;
  if (files.some(zip)) {
    localStorage.removeItem(FILES_KEY);
    return 'a zip archive is not kept in this browser: after a reload, load the file again';
  }
  const hdf5 = (f) => f.bytes && f.bytes[0] === 0x89 && f.bytes[1] === 0x48 && f.bytes[2] === 0x44 && f.bytes[3] === 0x46;
  if (files.some(hdf5)) {
    localStorage.removeItem(FILES_KEY);
    return 'an HDF5 file is not kept in this browser: after a reload, load the file again';
  }
  // Large files are read in chunks (panels/data.js WHOLE_BYTES), never whole: not kept.
  if (files.some((f) => f.file)) {
    localStorage.removeItem(FILES_KEY);
    return 'too large to keep in this browser: after a reload, load the file again';
  }
  const texts = files.map((f) => ({ name: f.name, text: f.text ?? new TextDecoder().decode(f.bytes) }));
  const bytes = texts.reduce((n, f) => n + f.text.length * 2, 0);
  const mb = (bytes / 2 ** 20).toFixed(1);
  try {
    localStorage.setItem(FILES_KEY, JSON.stringify(texts));
    return `kept in this browser for reloads (${mb} MB)`;
  } catch {
    localStorage.removeItem(FILES_KEY);
    return `too large to keep in this browser (${mb} MB): after a reload, load the file again`;
  }
}

/** The kept files if their names match `source` (comma-separated; `LOADED`: whatever is
 *  kept), else null. */
export function loadFiles(source) {
  try {
    const files = JSON.parse(localStorage.getItem(FILES_KEY) ?? 'null');
    return files && (source === LOADED || files.map((f) => f.name).join(', ') === source) ? files : null;
  } catch {
    return null;
  }
}

/** Removes every kept file (their names and text) from this browser. */
export function forgetFiles() {
  try {
    localStorage.removeItem(FILES_KEY);
  } catch {
    // no storage (private mode, storage disabled): nothing was kept
  }
}
