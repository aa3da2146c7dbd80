// Opening and importing files: from the file picker, drag-and-drop or paste. A Spline Studio
// document (JSON, or an SVG made by this app) replaces the current document with a fresh history,
// and the notice offers the previous one back; a foreign SVG (svgimport.js: read in slices with a
// progress notice and Cancel, groups kept as nodes or flattened as the person chooses) or bare
// path data adds what it draws, undoably. Bad input gets a message and changes nothing.
import { restore, LIMITS } from '../doc/restore.js';
import { appendCurves } from '../doc/commands.js';
import { parsePathData } from '../splines/index.js';
import { importSvg } from './svgimport.js';
import { fitBox } from './camera.js';
import { baseName } from './files-plan.js';
import { namedIfUnnamed } from '../doc/name.js';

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

/**
 * The editor's opening and importing: { importText, importFile, importSvgText, openDocument }.
 * `ask(question)` resolves to the button chosen (the groups question of an SVG). A document opened
 * from a file, or an unnamed one a file adds curves to, is named after the file ("fish.svg":
 * "fish"), so its exports are; a document keeps a name of its own.
 */
export function createImporter(ed, { ask }) {
  /** `doc` named after `fileName` when it has no name (and a file it came from). */
  const namedAfter = (doc, fileName) => (/\.(json|svg)$/i.test(fileName ?? '') ? namedIfUnnamed(doc, baseName(fileName)) : doc);

  let running = null; // the SVG import in progress: one at a time

  // Keep the file's groups as nodes, or flatten them: the person chooses (Enter keeps them).
  const chooseMode = (groups) => ask({
    title: 'Import groups as nodes?',
    text: `The file has ${groups.toLocaleString('en-US')} group${groups === 1 ? '' : 's'} (<g>, <use>, nested <svg>). Keep them as nodes, a hierarchy you can move, turn and animate, or flatten everything into plain curves with the transforms baked in?`,
    buttons: [{ label: 'Cancel', value: null }, { label: 'Flatten', value: 'flat' }, { label: 'Keep groups', value: 'groups' }],
  });

  /** `fileName`: the file the text came from (null for a paste), which names an unnamed document. */
  async function importSvgText(text, name, label = `Import ${name}`, fileName = null) {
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
      if (r.kind === 'document') return openDocument(restore(r.text), name, fileName);
      if (ed.doc !== base) throw new Error('the drawing changed while the file was being read; import it again');
      if (!ed.apply(namedAfter(r.doc, fileName), label)) return false;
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
  function openDocument(doc, label, fileName = null) {
    const previous = ed.doc;
    ed.load(namedAfter(doc, fileName), `Open ${label}`, { resetHistory: true });
    ed.fitAll();
    ed.notify(`Opened ${label}. Its history starts here; the drawing you had is one click away.`, 'info', {
      key: 'opened', timeout: 15000,
      actions: [['Reopen previous', () => { openDocument(previous, 'the previous drawing'); }]],
    });
    return true;
  }

  /** Import text (a file's or pasted): resolves to true when the document changed. */
  /** Import `text` (`fileName`: the file it came from, else null: a paste). */
  async function importText(text, name, fileName = null) {
    let result, appended = null;
    try {
      result = parseImport(text, name);
      if (result.kind === 'curves') appended = appendCurves(ed.doc, result.curves);
    } catch (err) {
      ed.notify(`Could not import ${name}: ${err.message}\nThe current document is unchanged.`, 'error');
      return false;
    }
    if (result.kind === 'svg') return importSvgText(result.text, name, `Import ${name}`, fileName);
    if (result.kind === 'document') return openDocument(result.doc, name, fileName);
    const { doc, ids } = appended;
    if (!ed.apply(namedAfter(doc, fileName), `Import ${name}`)) return false;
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
    return importText(text, file.name, file.name);
  }

  return { importText, importFile, importSvgText, openDocument };
}
