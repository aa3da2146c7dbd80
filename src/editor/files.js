// Files: export JSON / SVG (with the document embedded, so the SVG reopens losslessly) / PNG, and
// import from the file picker, drag-and-drop, Ctrl+O or paste. A Spline Studio document (JSON, or
// an SVG made by this app) replaces the current document, undoably; a foreign SVG (svgimport.js:
// read in slices with a progress notice and Cancel, groups kept as nodes or flattened as the
// person chooses) or bare path data adds what it draws. Bad input gets a message and changes nothing.
import { restore, LIMITS } from '../doc/restore.js';
import { appendCurves, moveCurve, removeCurve, placeInView } from '../doc/commands.js';
import { nodesByCurve } from '../doc/nodes.js';
import { parsePathData, bounds } from '../splines/index.js';
import { drawCurveShape } from './render.js';
import { importSvg } from './svgimport.js';
import { writeSvg } from './svg/write.js';
import { fitBox } from './camera.js';

export const MIME = 'application/vnd.spline-studio+json';

export const AREAS = Object.freeze(['page', 'selection', 'content']);
/** The largest PNG side this app makes (browsers refuse or run out of memory beyond it). */
export const MAX_PNG_SIDE = 16384;

/** The page (artboard): the scene rectangle (format.md "Scene"; 1280 x 720 by default). */
export function sceneBox(doc) {
  const sc = doc.scene ?? {};
  return { x: 0, y: 0, w: sc.width || 1280, h: sc.height || 720 };
}

const union = (a, b) => (a ? { min: [Math.min(a.min[0], b.min[0]), Math.min(a.min[1], b.min[1])], max: [Math.max(a.max[0], b.max[0]), Math.max(a.max[1], b.max[1])] } : b);

/**
 * The box of `curves`, each grown by half its stroke width, plus `pad`; null when none draws.
 * `boundsOf(curve)` gives a curve's box in world coordinates (the editor's applies node matrices).
 */
export function curvesBox(curves, { pad = 10, boundsOf = (c) => bounds(c) } = {}) {
  let box = null;
  for (const c of curves) {
    if (c.hidden || !c.keys.length) continue;
    const b = boundsOf(c);
    if (!b) continue;
    const w = c.style.stroke !== 'none' ? c.style.width / 2 : 0;
    box = union(box, { min: [b.min[0] - w, b.min[1] - w], max: [b.max[0] + w, b.max[1] + w] });
  }
  return box && { x: box.min[0] - pad, y: box.min[1] - pad, w: box.max[0] - box.min[0] + 2 * pad, h: box.max[1] - box.min[1] + 2 * pad };
}

/**
 * What an export draws: { box, doc, whole }. `area` is 'page' (the scene rectangle), 'content'
 * (the visible curves' box) or 'selection' (the box of the curves whose ids are in `only`; every
 * other curve is left out). Throws an Error that says why when there is nothing to export.
 */
export function exportPlan(doc, { area = 'page', only = [], boundsOf } = {}) {
  if (!AREAS.includes(area)) throw new Error(`unknown export area "${area}"`);
  if (area === 'page') return { box: sceneBox(doc), doc, whole: true };
  if (area === 'content') {
    const box = curvesBox(doc.curves, { boundsOf });
    if (!box) throw new Error('the drawing has no visible curves');
    return { box, doc, whole: true };
  }
  const keep = new Set(only);
  const picked = doc.curves.filter((c) => keep.has(c.id) && !c.hidden);
  const box = curvesBox(picked, { boundsOf });
  if (!box) throw new Error('nothing visible is selected; select a curve first');
  return { box, doc: { ...doc, curves: doc.curves.map((c) => (keep.has(c.id) ? c : { ...c, hidden: true })) }, whole: false };
}

/** The pixel size of a PNG of `box` at `scale` pixels per unit. */
export const pngSize = (box, scale) => [Math.max(1, Math.ceil(box.w * scale - 1e-9)), Math.max(1, Math.ceil(box.h * scale - 1e-9))];

/**
 * The SVG text of a document (svg/write.js): free curves as paths, nodes as nested groups with
 * their matrices, a node with a fill rule as one compound path, the paint fields as attributes,
 * the document itself in <metadata> (not for a selection: that file is only what it shows). With
 * a pose (the animator's, at the playhead) each node's matrix and opacity are the ones at that
 * time. options: { area, only, transparent, boundsOf } (see exportPlan); transparent leaves out
 * the background rectangle.
 */
export function documentToSvg(doc, pose = null, { transparent = false, ...area } = {}) {
  const plan = exportPlan(doc, area);
  return writeSvg(plan.doc, plan.box, pose, { background: transparent ? null : doc.scene?.background ?? '#ffffff', metadata: plan.whole });
}

/**
 * Draw the document on a new canvas at `scale` pixels per unit, for PNG export. `render(canvas,
 * view, doc)` (the animator's renderer, injected by the app) draws the scene at the playhead (with
 * the scene's background, none when it is "none"); without it, the curves are drawn as they are.
 * options as documentToSvg's; transparent: no background fill. Throws past MAX_PNG_SIDE.
 */
export function documentToCanvas(doc, scale = 2, render = null, { transparent = false, ...area } = {}) {
  const plan = exportPlan(doc, area);
  const { x, y, w, h } = plan.box;
  if (!(scale > 0) || !Number.isFinite(scale)) throw new Error(`the scale must be a positive number, not ${scale}`);
  const [pw, ph] = pngSize(plan.box, scale);
  if (pw > MAX_PNG_SIDE || ph > MAX_PNG_SIDE) throw new Error(`${pw} x ${ph} pixels is too large; at most ${MAX_PNG_SIDE} pixels a side. Choose a smaller scale`);
  const canvas = document.createElement('canvas');
  canvas.width = pw; canvas.height = ph;
  const s = scale, bg = transparent ? 'none' : doc.scene?.background ?? '#ffffff';
  const drawn = { ...plan.doc, scene: { ...plan.doc.scene, background: bg } };
  if (render) { render(canvas, [s, 0, 0, s, -x * s, -y * s], drawn); return canvas; }
  const ctx = canvas.getContext('2d');
  if (bg !== 'none') { ctx.fillStyle = bg; ctx.fillRect(0, 0, canvas.width, canvas.height); }
  ctx.setTransform(s, 0, 0, s, -x * s, -y * s);
  for (const c of drawn.curves) if (!c.hidden) drawCurveShape(ctx, c);
  return canvas;
}

/** A file's name without folders and its extension (.spline.json, .json, .svg): what exports are named after. */
export function baseName(fileName) {
  const b = String(fileName ?? '').replace(/^.*[\\/]/, '').replace(/(\.spline)?\.(json|svg)$/i, '').replace(/[\u0000-\u001f<>:"|?*]/g, '').trim();
  return b || 'drawing';
}

/** The file name of an export: "cat.svg", "cat-selection.png", "cat-content.svg". */
export const exportName = (base, ext, area = 'page') => `${base}${area === 'page' ? '' : `-${area}`}.${ext}`;

/**
 * Interpret imported text: { kind: 'document', doc } | { kind: 'curves', curves } | { kind: 'svg',
 * text } (for importSvg); throws an Error whose message says what is wrong.
 */
export function parseImport(text, name = 'the file') {
  if (text.length > LIMITS.maxInputBytes) throw new Error(`${name} is larger than ${LIMITS.maxInputBytes / 1048576} MiB.`);
  const t = text.replace(/^\uFEFF/, '').trim();
  if (!t) throw new Error(`${name} is empty.`);
  // SVG is read asynchronously, in slices (importSvg); the caller takes it from here.
  if (t.startsWith('<')) return { kind: 'svg', text: t };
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

/** The export choices a person starts with (the options dialog remembers theirs). */
export const EXPORT_DEFAULTS = Object.freeze({ format: 'png', area: 'page', scale: 2, transparent: false });

export function installFiles(ed, { fileInput, dropTarget, ask, render = null, storage = null }) {
  let running = null; // the SVG import in progress: one at a time
  // What exports are named after: the file last opened or imported (JSON or SVG), or the example;
  // the document itself has no name field.
  let name = 'drawing';
  const setName = (fileName) => { name = baseName(fileName); };

  // The last export choices, kept in this browser; the SVG and PNG buttons export with them.
  const CHOICES_KEY = 'spline-studio:export';
  const readChoices = () => {
    let v = null;
    try { v = JSON.parse(storage?.getItem(CHOICES_KEY) ?? 'null'); } catch { /* unreadable: the defaults */ }
    const ok = v && typeof v === 'object';
    return {
      format: ok && (v.format === 'svg' || v.format === 'png') ? v.format : EXPORT_DEFAULTS.format,
      area: ok && AREAS.includes(v.area) ? v.area : EXPORT_DEFAULTS.area,
      scale: ok && typeof v.scale === 'number' && v.scale > 0 && Number.isFinite(v.scale) ? v.scale : EXPORT_DEFAULTS.scale,
      transparent: ok && typeof v.transparent === 'boolean' ? v.transparent : EXPORT_DEFAULTS.transparent,
    };
  };
  const saveChoices = (c) => { try { storage?.setItem(CHOICES_KEY, JSON.stringify(c)); } catch { /* full storage: kept this session only */ } };

  /** Export as SVG or PNG with { area, scale, transparent }: true when the download started. */
  function exportAs(format, { area = 'page', scale = 2, transparent = false } = {}) {
    const opts = { area, transparent, only: ed.selectedCurves().map((c) => c.id), boundsOf: (c) => ed.boundsOf([c]) };
    const file = exportName(name, format, area);
    try {
      if (format === 'svg') {
        download(new Blob([documentToSvg(ed.doc, ed.pose, opts)], { type: 'image/svg+xml' }), file);
        return true;
      }
      const canvas = documentToCanvas(ed.doc, scale, render, opts);
      canvas.toBlob((b) => (b ? download(b, file) : ed.notify('The PNG could not be made (the browser refused a canvas this large).', 'error')), 'image/png');
      return true;
    } catch (err) {
      ed.notify(`Could not export ${file}: ${String(err.message).replace(/\.$/, '')}.`, 'error');
      return false;
    }
  }

  // Keep the file's groups as nodes, or flatten them: the person chooses (Enter keeps them).
  const chooseMode = (groups) => ask({
    title: 'Import groups as nodes?',
    text: `The file has ${groups.toLocaleString('en-US')} group${groups === 1 ? '' : 's'} (<g>, <use>, nested <svg>). Keep them as nodes, a hierarchy you can move, turn and animate, or flatten everything into plain curves with the transforms baked in?`,
    buttons: [{ label: 'Cancel', value: null }, { label: 'Flatten', value: 'flat' }, { label: 'Keep groups', value: 'groups' }],
  });

  async function importSvgText(text, name, label = `Import ${name}`) {
    if (running) { ed.notify(`Another SVG import is running; wait for it or cancel it first.`, 'warn'); return false; }
    const ctrl = new AbortController();
    running = ctrl;
    const base = ed.doc;
    const started = performance.now();
    const toast = { key: 'svg-import' };
    // A progress notice with Cancel once the import takes longer than a glance. Its text is
    // updated in place, so the Cancel button stays put under the pointer; it is shown again (at
    // most once a second) if another message took its place.
    let shownAt = -Infinity;
    const progress = (msg) => {
      const t = performance.now();
      if (t - started < 250) return;
      const el = document.querySelector(`.toast[data-key="${toast.key}"] .msg`);
      if (el) { el.textContent = msg; return; }
      if (t - shownAt < 1000) return;
      shownAt = t;
      ed.notify(msg, 'info', { ...toast, sticky: true, actions: [['Cancel', () => ctrl.abort()]] });
    };
    try {
      const r = await importSvg(text, base, { name, signal: ctrl.signal, progress, chooseMode });
      if (r.kind === 'document') return openDocument(restore(r.text), name, baseName(name));
      if (ed.doc !== base) throw new Error('the drawing changed while the file was being read; import it again');
      if (!ed.apply(r.doc, label)) return false;
      ed.select(r.ids[r.ids.length - 1], []);
      fitImported(r.ids);
      ed.notify(r.message, r.level, { ...toast, timeout: r.level === 'warn' ? 15000 : 6000 });
      return true;
    } catch (err) {
      if (err.cancelled) ed.notify(`Import of ${name} cancelled. The current document is unchanged.`, 'info', toast);
      else ed.notify(`Could not import ${name}: ${String(err.message).replace(/\.$/, '')}.\nThe current document is unchanged.`, 'error', toast);
      return false;
    } finally {
      running = null;
    }
  }

  // The view on what came in (a 24-unit icon fills the canvas), once the animator has posed the
  // new nodes (their matrices are known from the next frame on).
  function fitImported(ids) {
    ed.fitAll();
    const frame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));
    frame().then(frame).then(() => {
      const wanted = new Set(ids);
      const box = ed.boundsOf(ed.doc.curves.filter((c) => wanted.has(c.id)));
      if (!box) return;
      const pad = Math.max(box.max[0] - box.min[0], box.max[1] - box.min[1]) * 0.08 || 10;
      ed.setCamera(fitBox({ min: [box.min[0] - pad, box.min[1] - pad], max: [box.max[0] + pad, box.max[1] + pad] }, ed.viewport.width, ed.viewport.height));
    });
  }

  // Opening a file starts a fresh history (issue 10: the old document's edits do not stay in
  // memory under the new one). The document it replaces is not lost: the notice offers it back
  // (Reopen previous), and autosave kept it until this moment.
  function openDocument(doc, label, previousName = name) {
    const previous = ed.doc, before = name;
    ed.load(doc, `Open ${label}`, { resetHistory: true });
    name = previousName;
    ed.fitAll();
    ed.notify(`Opened ${label}. Its history starts here; the drawing you had is one click away.`, 'info', {
      key: 'opened', timeout: 15000,
      actions: [['Reopen previous', () => { openDocument(previous, 'the previous drawing', before); }]],
    });
    return true;
  }

  /** Import text (a file's or pasted): resolves to true when the document changed. */
  async function importText(text, name) {
    let result, appended = null;
    try {
      result = parseImport(text, name);
      if (result.kind === 'curves') appended = appendCurves(ed.doc, result.curves);
    } catch (err) {
      ed.notify(`Could not import ${name}: ${err.message}\nThe current document is unchanged.`, 'error');
      return false;
    }
    if (result.kind === 'svg') return importSvgText(result.text, name);
    if (result.kind === 'document') return openDocument(result.doc, name, baseName(name));
    const { doc, ids } = appended;
    if (!ed.apply(doc, `Import ${name}`)) return false;
    ed.select(ids[ids.length - 1], []);
    ed.fitAll();
    ed.notify(`Imported ${ids.length} curve${ids.length === 1 ? '' : 's'} from ${name}.${result.warning ? ` ${result.warning}` : ''}`, result.warning ? 'warn' : 'info');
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
    const done = await importText(text, file.name);
    // An SVG or JSON file that added curves names the exports too (an opened one did already).
    if (done && /\.(json|svg)$/i.test(file.name)) setName(file.name);
    return done;
  }

  ed.defineAction('file.import', () => { fileInput.value = ''; fileInput.click(); });
  fileInput.addEventListener('change', () => { const f = fileInput.files?.[0]; if (f) importFile(f); });
  ed.defineAction('file.exportJson', () => download(new Blob([JSON.stringify(ed.doc, null, 2) + '\n'], { type: MIME }), `${name}.spline.json`));
  // The SVG and PNG buttons export at once with the last choices of the options dialog.
  ed.defineAction('file.exportSvg', () => exportAs('svg', readChoices()));
  ed.defineAction('file.exportPng', () => exportAs('png', readChoices()));
  ed.defineAction('file.new', async () => {
    const hasWork = ed.doc.curves.length > 0;
    if (hasWork) {
      const choice = await ask({ title: 'Start a new document?', text: 'The current drawing will be cleared. Undo (Ctrl+Z) can still bring it back in this tab; export it first to keep a file.', buttons: [{ label: 'Cancel', value: false }, { label: 'Discard and start new', value: true, kind: 'danger' }] });
      if (!choice) return;
    }
    ed.load({ format: 'spline-studio', version: 1, curves: [] }, 'New document');
    name = 'drawing';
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

  // Clipboard: copy the selected curves (or the document) as JSON text; cut copies the selected
  // curves and deletes them (one undo step); paste reads text/plain and lands in view.
  const typing = (e) => e.target instanceof HTMLElement && (e.target.isContentEditable || ['INPUT', 'TEXTAREA', 'SELECT'].includes(e.target.tagName));
  const copySelected = (e, all) => {
    const curves = ed.selectedCurves();
    if (!curves.length && !all) return null;
    e.clipboardData.setData('text/plain', JSON.stringify(curves.length ? { ...ed.doc, curves } : ed.doc));
    e.preventDefault();
    return curves;
  };
  document.addEventListener('copy', (e) => { if (!typing(e)) copySelected(e, true); });
  document.addEventListener('cut', (e) => {
    if (typing(e)) return;
    const curves = copySelected(e, false);
    if (!curves) return;
    ed.interrupt(); // a drag in progress is cancelled first (the cut is its own undo step)
    let doc = ed.doc;
    for (const c of curves) doc = removeCurve(doc, c.id);
    if (ed.apply(doc, curves.length === 1 ? 'Cut curve' : `Cut ${curves.length} curves`)) ed.select(null);
  });
  document.addEventListener('paste', (e) => {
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
      const box = pasted.map(bounds).reduce((a, b) => ({ min: [Math.min(a.min[0], b.min[0]), Math.min(a.min[1], b.min[1])], max: [Math.max(a.max[0], b.max[0]), Math.max(a.max[1], b.max[1])] }));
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

  return {
    importText, importFile, exportAs, readChoices, saveChoices, setName,
    /** The name exports are given now, e.g. "cat". */
    get name() { return name; },
  };
}
