// "Import font" (issue 9): a dialog that opens a font file the person has (.ttf, .otf, .woff),
// takes text and a size, previews the outlines live (Canvas2D, the same curves that will be
// imported) and imports one scene node per glyph, named after its character, whose closed Bezier
// curves fill together with the nonzero rule (so counters are holes), black, no stroke, centred
// in the view: one undoable edit. Characters the font lacks are named, never silently dropped.
// importText() is the pure part (doc -> doc), so it runs under node too.
import { parseFont, textToGlyphs } from '../../fonts/index.js';
import { appendCurves } from '../../doc/commands.js';
import { makeNode, setNodeProps } from '../../doc/nodes.js';
import { screenToWorld } from '../camera.js';
import { openModal } from './modal.js';
import { actionsSince } from '../lifetime.js';

const MAX_FILE = 32 * 1024 * 1024;
const MAX_CHARS = 500;
const STYLE = Object.freeze({ stroke: 'none', fill: '#000000', width: 0 });

/**
 * `text` set in `font` at `size`, its box centred on `centre` (world), added to `doc`:
 * { doc, nodes: [ids], missing: [chars], glyphs } — one node per glyph that draws something.
 */
export function importText(doc, font, text, { size = 120, centre = [0, 0] } = {}) {
  const laid = textToGlyphs(font, text, { size, x: 0, y: 0 });
  const scale = size / font.unitsPerEm;
  // The text's box: pen advance wide, ascender to descender high (per line).
  let width = 0, lines = 1;
  for (const g of laid) width = Math.max(width, g.x + g.advance);
  for (const ch of text) if (ch === '\n') lines++;
  const lineStep = (font.ascender - font.descender + font.lineGap) * scale;
  const top = -font.ascender * scale, bottom = -font.descender * scale + (lines - 1) * lineStep;
  const dx = centre[0] - width / 2, dy = centre[1] - (top + bottom) / 2;
  const glyphs = textToGlyphs(font, text, { size, x: dx, y: dy });
  const drawn = glyphs.filter((g) => g.curves.length);
  const missing = [...new Set(glyphs.filter((g) => g.missing).map((g) => g.char))];
  if (!drawn.length) return { doc, nodes: [], missing, glyphs };
  const curves = [];
  for (const g of drawn) {
    g.curves.forEach((c, k) => curves.push({ ...c, name: g.curves.length > 1 ? `${g.char} ${k + 1}` : g.char, hidden: false, style: { ...STYLE } }));
  }
  let { doc: out, ids } = appendCurves(doc, curves);
  const nodes = [];
  let at = 0;
  for (const g of drawn) {
    const mine = ids.slice(at, at + g.curves.length);
    at += g.curves.length;
    const r = makeNode(out, mine, { name: g.char });
    out = setNodeProps(r.doc, r.id, { fillRule: 'nonzero' });
    nodes.push(r.id);
  }
  return { doc: out, nodes, missing, glyphs };
}

/** "2 characters not in the font: ✓ ☃" (or ''). */
export function missingMessage(missing) {
  if (!missing.length) return '';
  const shown = missing.slice(0, 12).map((c) => (c.trim() ? c : `U+${c.codePointAt(0).toString(16).toUpperCase().padStart(4, '0')}`)).join(' ');
  return `${missing.length} character${missing.length === 1 ? '' : 's'} not in the font: ${shown}${missing.length > 12 ? ' …' : ''}`;
}

export function installFontImport(editor, { toasts, host = document.body } = {}) {
  const el = (tag, props = {}, ...children) => {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(props)) {
      if (k === 'class') e.className = v; else if (k in e) e[k] = v; else e.setAttribute(k, v);
    }
    e.append(...children);
    return e;
  };
  const dialog = el('dialog', { class: 'font-import', id: 'font-dialog', 'aria-labelledby': 'font-dialog-title' });
  const file = el('input', { type: 'file', id: 'font-file', class: 'font-file-input', accept: '.ttf,.otf,.woff,font/ttf,font/otf,font/woff', tabIndex: -1 });
  const fileLabel = el('button', { type: 'button', class: 'font-file', id: 'font-choose' }, 'Choose font file…');
  const fontName = el('span', { class: 'font-name', id: 'font-status', role: 'status' }, 'No font yet: a .ttf, .otf or .woff file (or drop one here)');
  const text = el('input', { type: 'text', id: 'font-text', value: 'Spline', maxLength: MAX_CHARS, spellcheck: false, autocomplete: 'off' });
  const size = el('input', { type: 'number', id: 'font-size', value: '120', min: '1', max: '5000', step: '1' });
  const canvas = el('canvas', { class: 'font-preview', id: 'font-preview', width: 560, height: 180 });
  const note = el('p', { class: 'font-note', id: 'font-note', role: 'status' });
  const cancel = el('button', { type: 'button' }, 'Cancel');
  const ok = el('button', { type: 'button', class: 'primary', id: 'font-import', disabled: true }, 'Import');
  dialog.append(
    el('h2', { id: 'font-dialog-title' }, 'Import font'),
    el('div', { class: 'font-row' }, file, fileLabel, fontName),
    el('div', { class: 'font-row' },
      el('label', { htmlFor: 'font-text' }, 'Text'), text,
      el('label', { htmlFor: 'font-size' }, 'Size'), size),
    canvas, note,
    el('div', { class: 'buttons' }, cancel, ok));
  host.append(dialog);

  let font = null, fontLabel = '';
  const sizeValue = () => {
    const v = Number(size.value);
    return Number.isFinite(v) && v >= 1 && v <= 5000 ? v : null;
  };

  function preview() {
    const ctx = canvas.getContext('2d');
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth || 560, h = canvas.clientHeight || 180;
    if (canvas.width !== Math.round(w * dpr)) { canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr); }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ok.disabled = true;
    if (!font) { note.textContent = ''; return; }
    const s = sizeValue();
    if (s === null) { note.textContent = 'Size: a number from 1 to 5000.'; return; }
    let glyphs;
    try { glyphs = textToGlyphs(font, text.value, { size: 100 }); } catch (err) { note.textContent = err.message; return; }
    const missing = [...new Set(glyphs.filter((g) => g.missing).map((g) => g.char))];
    const drawn = glyphs.filter((g) => g.curves.length);
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const g of drawn) for (const c of g.curves) for (const k of c.keys) {
      for (const p of [k.p, k.in, k.out]) { x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]); y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]); }
    }
    const dims = `${Math.round(((x1 - x0) * s) / 100)} × ${Math.round(((y1 - y0) * s) / 100)}`;
    note.textContent = [drawn.length ? `${drawn.length} glyph${drawn.length === 1 ? '' : 's'} become${drawn.length === 1 ? 's' : ''} ${drawn.length === 1 ? 'a node' : 'nodes'} (about ${dims} units), filled black with holes for counters.` : 'Type some text the font has.', missingMessage(missing)].filter(Boolean).join(' ');
    ok.disabled = !drawn.length;
    if (!drawn.length) return;
    const pad = 12 * dpr, cw = canvas.width, ch = canvas.height;
    const z = Math.min((cw - 2 * pad) / (x1 - x0 || 1), (ch - 2 * pad) / (y1 - y0 || 1));
    ctx.setTransform(z, 0, 0, z, (cw - z * (x1 + x0)) / 2, (ch - z * (y1 + y0)) / 2);
    ctx.fillStyle = '#000000';
    for (const g of drawn) { // one compound path per glyph, nonzero: as the node will fill
      ctx.beginPath();
      for (const c of g.curves) {
        const ks = c.keys;
        ctx.moveTo(ks[0].p[0], ks[0].p[1]);
        for (let i = 0; i < ks.length; i++) {
          const a = ks[i], b = ks[(i + 1) % ks.length];
          ctx.bezierCurveTo(a.out[0], a.out[1], b.in[0], b.in[1], b.p[0], b.p[1]);
        }
        ctx.closePath();
      }
      ctx.fill('nonzero');
    }
  }

  async function openFile(f) {
    if (!f) return;
    font = null; fontLabel = '';
    preview();
    if (f.size > MAX_FILE) { fontName.textContent = `${f.name}: larger than 32 MB, not a font this importer reads.`; fontName.classList.add('error'); return; }
    fontName.textContent = `Reading ${f.name}…`;
    fontName.classList.remove('error');
    try {
      const loaded = await parseFont(await f.arrayBuffer());
      font = loaded;
      fontLabel = loaded.familyName || f.name;
      fontName.textContent = `${fontLabel} (${loaded.outlines === 'cff' ? 'OpenType CFF' : 'TrueType'}, ${loaded.numGlyphs} glyphs)`;
    } catch (err) {
      fontName.textContent = `${f.name} could not be read: ${err.message}.`;
      fontName.classList.add('error');
    }
    preview();
  }

  function doImport() {
    const s = sizeValue();
    if (!font || s === null) return;
    const { width, height } = editor.viewport;
    const centre = screenToWorld(editor.camera, [width / 2, height / 2]);
    let r;
    try { r = importText(editor.doc, font, text.value, { size: s, centre }); } catch (err) {
      note.textContent = `Nothing was imported: ${err.reason ?? err.message}`;
      return;
    }
    if (!r.nodes.length) { note.textContent = 'Nothing to import: type some text the font has.'; return; }
    const shown = text.value.length > 40 ? `${text.value.slice(0, 40)}…` : text.value;
    if (!editor.apply(r.doc, `Import text "${shown}"`)) return; // refused: the editor said why
    dialog.close();
    editor.select(null);
    editor.selectNode(r.nodes[r.nodes.length - 1]);
    const msg = `Imported "${shown}" in ${fontLabel}: ${r.nodes.length} glyph node${r.nodes.length === 1 ? '' : 's'}.`;
    const miss = missingMessage(r.missing);
    (toasts?.show ?? ((t, l) => editor.notify(t, l)))(miss ? `${msg} ${miss}.` : msg, miss ? 'warn' : 'info');
  }

  fileLabel.addEventListener('click', () => file.click());
  // A font file dropped anywhere on the dialog opens as if chosen.
  dialog.addEventListener('dragover', (e) => { if (e.dataTransfer?.types?.includes('Files')) { e.preventDefault(); dialog.classList.add('dropping'); } });
  dialog.addEventListener('dragleave', (e) => { if (e.target === dialog) dialog.classList.remove('dropping'); });
  dialog.addEventListener('drop', (e) => {
    dialog.classList.remove('dropping');
    const f = e.dataTransfer?.files?.[0];
    if (!f) return;
    e.preventDefault();
    e.stopPropagation();
    openFile(f);
  });
  file.addEventListener('change', () => openFile(file.files?.[0]));
  text.addEventListener('input', preview);
  size.addEventListener('input', preview);
  text.addEventListener('keydown', (e) => { if (e.key === 'Enter' && !ok.disabled) { e.preventDefault(); doImport(); } });
  ok.addEventListener('click', doImport);
  cancel.addEventListener('click', () => dialog.close());
  // Keys typed here are the dialog's, not the editor's shortcuts.
  dialog.addEventListener('keydown', (e) => e.stopPropagation());

  const before = new Map(editor.actions);
  editor.defineAction('file.importFont', () => {
    if (dialog.open) return;
    openModal(dialog, { focus: font ? text : fileLabel });
    preview();
  });
  const undefine = actionsSince(editor, before);
  return { dialog, open: () => editor.run('file.importFont'), openFile, dispose() { undefine(); if (dialog.open) dialog.close(); dialog.remove(); } };
}
