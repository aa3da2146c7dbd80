// The clipboard as text/plain: copy puts the selected curves (or the whole document) as JSON;
// cut copies the selected curves and deletes them (one undo step); paste reads a document, path
// data or an SVG (importSvgText, files-import.js) and adds its curves, landing them in view.
// Fields and text areas keep their own copy, cut and paste.
import { appendCurves, moveCurve, removeCurve, placeInView } from '../doc/commands.js';
import { bounds } from '../splines/index.js';
import { unionBox } from '../splines/bounds.js';
import { parseImport } from './files-import.js';
import { lifetime } from './lifetime.js';

export function installClipboard(ed, { importSvgText }) {
  const life = lifetime();
  const typing = (e) => e.target instanceof HTMLElement && (e.target.isContentEditable || ['INPUT', 'TEXTAREA', 'SELECT'].includes(e.target.tagName));
  const copySelected = (e, all) => {
    const curves = ed.selectedCurves();
    if (!curves.length && !all) return null;
    e.clipboardData.setData('text/plain', JSON.stringify(curves.length ? { ...ed.doc, curves } : ed.doc));
    e.preventDefault();
    return curves;
  };
  life.listen(document, 'copy', (e) => { if (!typing(e)) copySelected(e, true); });
  life.listen(document, 'cut', (e) => {
    if (typing(e)) return;
    const curves = copySelected(e, false);
    if (!curves) return;
    ed.interrupt(); // a drag in progress is cancelled first (the cut is its own undo step)
    let doc = ed.doc;
    for (const c of curves) doc = removeCurve(doc, c.id);
    if (ed.apply(doc, curves.length === 1 ? 'Cut curve' : `Cut ${curves.length} curves`)) ed.select(null);
  });
  life.listen(document, 'paste', (e) => {
    if (typing(e)) return;
    const text = e.clipboardData?.getData('text/plain');
    if (!text) return;
    e.preventDefault();
    // A pasted document adds its curves; it does not replace the drawing.
    try {
      const r = parseImport(text, 'the pasted text');
      if (r.kind === 'svg') { importSvgText(r.text, 'the pasted SVG', 'Paste'); return; }
      ed.interrupt(); // a drag in progress is cancelled first (the paste is its own undo step)
      const given = r.kind === 'document' ? r.doc.curves : r.curves;
      if (!given.length) { ed.notify('The pasted document has no curves.', 'warn'); return; }
      let { doc, ids } = appendCurves(ed.doc, given);
      // Curves whose place is out of view land centred in the view (as in Figma).
      const pasted = ids.map((id) => doc.curves.find((c) => c.id === id));
      const box = unionBox(pasted.map(bounds));
      const a = ed.localAt(null, [0, 0]), z = ed.localAt(null, [ed.viewport.width, ed.viewport.height]);
      const [dx, dy] = placeInView(box, { min: [Math.min(a[0], z[0]), Math.min(a[1], z[1])], max: [Math.max(a[0], z[0]), Math.max(a[1], z[1])] });
      // Pasting curves that are here already: offset the copy (further for each earlier copy) so
      // that it does not hide under them.
      let shift = 0;
      const lands = (k) => pasted.some((c) => ed.doc.curves.some((x) => x.keys.length === c.keys.length && x.keys[0].p[0] === c.keys[0].p[0] + dx + k && x.keys[0].p[1] === c.keys[0].p[1] + dy + k));
      while (lands(shift) && shift < 10_000) shift += 10;
      if (dx || dy || shift) for (const id of ids) doc = moveCurve(doc, id, [dx + shift, dy + shift]);
      if (!ed.apply(doc, 'Paste')) return;
      if (ids.length > 1) ed.selectCurves(ids); else ed.select(ids[0], []);
      const n = `${ids.length} curve${ids.length === 1 ? '' : 's'}`;
      ed.notify(shift ? `Pasted ${n}, offset by ${shift} so the copy does not hide the original.` : dx || dy ? `Pasted ${n} at the centre of the view.` : `Pasted ${n}.`);
    } catch (err) {
      ed.notify(`Could not paste: ${err.message}\nThe current document is unchanged.`, 'error');
    }
  });
  return { dispose: life.dispose };
}
