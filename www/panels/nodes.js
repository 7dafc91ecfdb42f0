// Node pick list of the data panel: for files that name their points (DeepLabCut, SLEAP, NWB),
// one checkbox per node in the file's order, and the midline runs through the checked ones
// (the pca option `nodes`, as the CLI's --nodes). The list is the one the report's `sources`
// give for a read without a pick; the checkboxes are the whole state, so every PCA of the page
// reads the same pick (readNodes). A new pick applies on "use these nodes", not on each click,
// since a midline needs at least 4 nodes and a pick is built one box at a time.
import { $, $$ } from '../dom.js';

/** The node names every source shares, in order, or null (no names, or files that differ). */
function sharedNodes(sources) {
  const lists = sources.map((s) => s.nodes);
  if (!lists.length || lists.some((l) => !l)) return null;
  const [first] = lists;
  return lists.every((l) => l.length === first.length && l.every((n, i) => n === first[i])) ? first : null;
}

/** `nodes` for the pca options: the checked names in the file's order, or undefined when
 *  every box is checked or there is no list (the file's own points). */
export function readNodes() {
  const boxes = $$('#nodes-list input');
  const picked = boxes.filter((b) => b.checked).map((b) => b.value);
  return boxes.length && picked.length < boxes.length ? picked : undefined;
}

function render(names) {
  const list = $('nodes-list');
  list.replaceChildren(...(names ?? []).map((name) => {
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = true;
    box.value = name;
    label.append(box, ` ${name}`);
    return label;
  }));
  $('nodes-picker').hidden = !names;
}

/** Clears the list: the nodes of new files are known once they are read. */
export function clearNodes() {
  render(null);
}

/** After a PCA: a read without a pick lists the file's nodes; the nodes used are named. */
export function showNodes(pca) {
  const used = sharedNodes(pca?.sources ?? []);
  if (readNodes() === undefined) render(used);
  $('nodes-used').textContent = used ? `midline: ${used.join(' → ')}` : '';
}

/** Wires the buttons: all, none, and "use these nodes" (onApply). */
export function initNodes({ onApply }) {
  const set = (on) => $$('#nodes-list input').forEach((b) => { b.checked = on; });
  $('nodes-all').addEventListener('click', () => set(true));
  $('nodes-none').addEventListener('click', () => set(false));
  $('nodes-apply').addEventListener('click', () => onApply());
}
