// Files: export JSON / SVG (with the document embedded, so the SVG reopens losslessly) / PNG, and
// import from the file picker, drag-and-drop, Ctrl+O or paste. A Spline Studio document (JSON, or
// an SVG made by this app) replaces the current document, undoably; a foreign SVG or bare path
// data adds its paths as new curves. Bad input gets a message and changes nothing.
import { restore, LIMITS } from '../doc/restore.js';
import { appendCurves, moveCurve } from '../doc/commands.js';
import { nodesByCurve } from '../doc/nodes.js';
import { parsePathData, curveToPathData, bounds } from '../splines/index.js';
import { drawCurveShape } from './render.js';
import { svgToPathData, transformCurve } from './svgimport.js';

export const MIME = 'application/vnd.spline-studio+json';

const offsetCurve = (c, delta) => moveCurve({ curves: [c] }, c.id, delta).curves[0];
const xml = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/**
 * The page of an export: the scene's rectangle for an animation (what plays is what is exported),
 * else the bounds of all visible curves, padded; a default box for an empty document.
 */
function pageBox(doc, pad = 10) {
  const sc = doc.scene;
  if (sc?.nodes?.length && sc.width && sc.height) return { x: 0, y: 0, w: sc.width, h: sc.height };
  let box = null;
  for (const c of doc.curves) {
    if (c.hidden || !c.keys.length) continue;
    const b = bounds(c), w = c.style.width / 2;
    const bb = { min: [b.min[0] - w, b.min[1] - w], max: [b.max[0] + w, b.max[1] + w] };
    box = box ? { min: [Math.min(box.min[0], bb.min[0]), Math.min(box.min[1], bb.min[1])], max: [Math.max(box.max[0], bb.max[0]), Math.max(box.max[1], bb.max[1])] } : bb;
  }
  box ??= { min: [0, 0], max: [100, 100] };
  return { x: box.min[0] - pad, y: box.min[1] - pad, w: box.max[0] - box.min[0] + 2 * pad, h: box.max[1] - box.min[1] + 2 * pad };
}

/**
 * The SVG text of a document: one path per visible curve, the document itself in <metadata>.
 * With a pose (the animator's, at the playhead), a node's curves go in a group with its world
 * matrix and alpha, and a node with a fill rule fills its curves as one compound path.
 */
export function documentToSvg(doc, pose = null) {
  const { x, y, w, h } = pageBox(doc);
  const n = (v) => String(+v.toFixed(6));
  const path = (c, fill = c.closed ? c.style.fill : 'none') =>
    `<path id="${xml(c.id)}" d="${curveToPathData(c)}" fill="${xml(fill)}" stroke="${xml(c.style.stroke)}" stroke-width="${n(c.style.width)}" stroke-linejoin="round" stroke-linecap="round"><title>${xml(c.name)}</title></path>`;
  const nodeOf = nodesByCurve(doc);
  const drawn = (c) => !c.hidden && c.keys.length > 1;
  const out = [], placed = new Set();
  for (const c of doc.curves) {
    const node = nodeOf.get(c.id);
    if (!node) { if (drawn(c)) out.push(`  ${path(c)}`); continue; }
    if (placed.has(node.id)) continue;
    placed.add(node.id);
    const p = pose?.[node.id];
    if (p && (!p.visible || p.alpha <= 0)) continue;
    const curves = doc.curves.filter((k) => nodeOf.get(k.id) === node && drawn(k));
    if (!curves.length) continue;
    const m = p?.matrix ?? [1, 0, 0, 1, 0, 0];
    const body = [];
    const filled = curves.filter((k) => k.closed && k.style.fill !== 'none');
    if (node.shape.fillRule && filled.length) {
      body.push(`<path d="${filled.map((k) => curveToPathData(k)).join(' ')}" fill="${xml(filled[0].style.fill)}" fill-rule="${node.shape.fillRule}" stroke="none"/>`);
      for (const k of curves) body.push(path(k, 'none'));
    } else for (const k of curves) body.push(path(k));
    out.push(`  <g data-node="${xml(node.id)}" transform="matrix(${m.map(n).join(' ')})"${p && p.alpha < 1 ? ` opacity="${n(p.alpha)}"` : ''}><title>${xml(node.name)}</title>${body.join('')}</g>`);
  }
  const bg = doc.scene?.nodes?.length && doc.scene.background && doc.scene.background !== 'none'
    ? `  <rect x="0" y="0" width="${n(w)}" height="${n(h)}" fill="${xml(doc.scene.background)}"/>\n` : '';
  return `<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" viewBox="${n(x)} ${n(y)} ${n(w)} ${n(h)}" width="${n(w)}" height="${n(h)}">
  <metadata id="spline-studio" data-format="spline-studio">${xml(JSON.stringify(doc))}</metadata>
${bg}${out.join('\n')}
</svg>
`;
}

/**
 * Draw the document on a new canvas at `scale` pixels per unit, for PNG export. `render(canvas,
 * view, doc)` (the animator's renderer, injected by the app) draws the scene at the playhead;
 * without it, the curves are drawn as they are.
 */
export function documentToCanvas(doc, scale = 2, render = null) {
  const { x, y, w, h } = pageBox(doc);
  const s = Math.min(scale, 8192 / Math.max(w, h));
  const canvas = document.createElement('canvas');
  canvas.width = Math.max(1, Math.ceil(w * s)); canvas.height = Math.max(1, Math.ceil(h * s));
  if (render) { render(canvas, [s, 0, 0, s, -x * s, -y * s], doc); return canvas; }
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = '#ffffff'; ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.setTransform(s, 0, 0, s, -x * s, -y * s);
  for (const c of doc.curves) if (!c.hidden) drawCurveShape(ctx, c);
  return canvas;
}

/**
 * Interpret imported text: { kind: 'document', doc } | { kind: 'curves', curves } ; throws an
 * Error whose message says what is wrong.
 */
export function parseImport(text, name = 'the file') {
  if (text.length > LIMITS.maxInputBytes) throw new Error(`${name} is larger than ${LIMITS.maxInputBytes / 1048576} MiB.`);
  const t = text.replace(/^\uFEFF/, '').trim();
  if (!t) throw new Error(`${name} is empty.`);
  if (t.startsWith('<')) {
    const { embedded, paths } = svgToPathData(t);
    if (embedded != null) return { kind: 'document', doc: restore(embedded) };
    const curves = [];
    const errors = [];
    for (const { d, matrix, name, style } of paths) {
      const r = parsePathData(d);
      r.curves.forEach((c, i) => {
        // An open path is only seen by its stroke here: without one, it is stroked in its fill colour.
        const stroke = style.stroke === 'none' && !c.closed ? (style.fill === 'none' ? '#1f2937' : style.fill) : style.stroke;
        const named = name ? (r.curves.length > 1 ? `${name.slice(0, 190)} ${i + 1}` : name) : 'Path';
        curves.push(transformCurve({ ...c, name: named, style: { ...style, stroke } }, matrix));
      });
      if (r.error) errors.push(r.error);
    }
    if (!curves.length) throw new Error(errors.length ? `${name}: no usable path (${errors[0]}).` : `${name} has no paths or shapes to import.`);
    return { kind: 'curves', curves, warning: errors.length ? `Some path data could not be read (${errors[0]}); the part before the error was kept.` : null };
  }
  if (t.startsWith('{') || t.startsWith('[')) return { kind: 'document', doc: restore(t) };
  if (/^[Mm]/.test(t)) {
    const r = parsePathData(t);
    if (!r.curves.length) throw new Error(`Not valid SVG path data: ${r.error ?? 'no segments'}.`);
    return { kind: 'curves', curves: r.curves, warning: r.error ? `Path data error (${r.error}); the part before it was kept.` : null };
  }
  throw new Error(`${name} is not a Spline Studio document, an SVG file or SVG path data.`);
}

export function download(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = Object.assign(document.createElement('a'), { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

export function installFiles(ed, { fileInput, dropTarget, ask, render = null }) {
  function importText(text, name) {
    let result, appended = null;
    try {
      result = parseImport(text, name);
      if (result.kind === 'curves') appended = appendCurves(ed.doc, result.curves);
    } catch (err) {
      ed.notify(`Could not import ${name}: ${err.message}\nThe current document is unchanged.`, 'error');
      return false;
    }
    if (result.kind === 'document') {
      ed.load(result.doc, `Open ${name}`);
      ed.fitAll();
      ed.notify(`Opened ${name}. Undo (Ctrl+Z) returns to the previous document.`);
    } else {
      const { doc, ids } = appended;
      ed.apply(doc, `Import ${name}`);
      ed.select(ids[ids.length - 1], []);
      ed.fitAll();
      ed.notify(`Imported ${ids.length} curve${ids.length === 1 ? '' : 's'} from ${name}.${result.warning ? ` ${result.warning}` : ''}`, result.warning ? 'warn' : 'info');
    }
    return true;
  }

  async function importFile(file) {
    if (file.size > LIMITS.maxInputBytes) {
      ed.notify(`Could not import ${file.name}: it is larger than ${LIMITS.maxInputBytes / 1048576} MiB.\nThe current document is unchanged.`, 'error');
      return false;
    }
    let text;
    try { text = await file.text(); } catch (err) {
      ed.notify(`Could not read ${file.name}: ${err.message}\nThe current document is unchanged.`, 'error');
      return false;
    }
    return importText(text, file.name);
  }

  ed.defineAction('file.import', () => { fileInput.value = ''; fileInput.click(); });
  fileInput.addEventListener('change', () => { const f = fileInput.files?.[0]; if (f) importFile(f); });
  ed.defineAction('file.exportJson', () => download(new Blob([JSON.stringify(ed.doc, null, 2) + '\n'], { type: MIME }), 'drawing.spline.json'));
  ed.defineAction('file.exportSvg', () => download(new Blob([documentToSvg(ed.doc, ed.pose)], { type: 'image/svg+xml' }), 'drawing.svg'));
  ed.defineAction('file.exportPng', () => documentToCanvas(ed.doc, 2, render).toBlob((b) => (b ? download(b, 'drawing.png') : ed.notify('The PNG could not be made (the drawing may be too large).', 'error')), 'image/png'));
  ed.defineAction('file.new', async () => {
    const hasWork = ed.doc.curves.length > 0;
    if (hasWork) {
      const choice = await ask({ title: 'Start a new document?', text: 'The current drawing will be cleared. Undo (Ctrl+Z) can still bring it back in this tab; export it first to keep a file.', buttons: [{ label: 'Cancel', value: false }, { label: 'Discard and start new', value: true, kind: 'danger' }] });
      if (!choice) return;
    }
    ed.load({ format: 'spline-studio', version: 1, curves: [] }, 'New document');
    ed.fitAll();
  });

  // Drag and drop onto the canvas.
  let depth = 0;
  dropTarget.addEventListener('dragenter', (e) => { if (e.dataTransfer?.types.includes('Files')) { depth++; dropTarget.classList.add('dropping'); e.preventDefault(); } });
  dropTarget.addEventListener('dragover', (e) => { if (e.dataTransfer?.types.includes('Files')) { e.preventDefault(); e.dataTransfer.dropEffect = 'copy'; } });
  dropTarget.addEventListener('dragleave', () => { depth = Math.max(0, depth - 1); if (!depth) dropTarget.classList.remove('dropping'); });
  dropTarget.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0; dropTarget.classList.remove('dropping');
    const f = e.dataTransfer?.files?.[0];
    if (f) importFile(f);
  });

  // Clipboard: copy the selected curve (or the document) as JSON text; paste reads text/plain.
  const typing = (e) => e.target instanceof HTMLElement && (e.target.isContentEditable || ['INPUT', 'TEXTAREA', 'SELECT'].includes(e.target.tagName));
  document.addEventListener('copy', (e) => {
    if (typing(e)) return;
    const c = ed.selectedCurve();
    const doc = c ? { ...ed.doc, curves: [c] } : ed.doc;
    e.clipboardData.setData('text/plain', JSON.stringify(doc));
    e.preventDefault();
  });
  document.addEventListener('paste', (e) => {
    if (typing(e)) return;
    const text = e.clipboardData?.getData('text/plain');
    if (!text) return;
    e.preventDefault();
    // A pasted document adds its curves; it does not replace the drawing.
    try {
      const r = parseImport(text, 'the pasted text');
      let curves = r.kind === 'document' ? r.doc.curves : r.curves;
      if (!curves.length) { ed.notify('The pasted document has no curves.', 'warn'); return; }
      // Pasting curves that are here already: offset the copy (further for each earlier copy) so
      // that it does not hide under them.
      let shift = 0;
      const lands = (k) => curves.some((c) => ed.doc.curves.some((x) => x.keys.length === c.keys.length && x.keys[0].p[0] === c.keys[0].p[0] + k && x.keys[0].p[1] === c.keys[0].p[1] + k));
      while (lands(shift) && shift < 10_000) shift += 10;
      if (shift) curves = curves.map((c) => offsetCurve(c, [shift, shift]));
      const { doc, ids } = appendCurves(ed.doc, curves);
      ed.apply(doc, 'Paste');
      ed.select(ids[ids.length - 1], []);
      const n = `${ids.length} curve${ids.length === 1 ? '' : 's'}`;
      ed.notify(shift ? `Pasted ${n}, offset by ${shift} so the copy does not hide the original.` : `Pasted ${n}.`);
    } catch (err) {
      ed.notify(`Could not paste: ${err.message}\nThe current document is unchanged.`, 'error');
    }
  });

  return { importText, importFile };
}
