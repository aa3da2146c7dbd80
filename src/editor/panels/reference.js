// The Reference image panel and the picture itself. The picture is an <img> in the stage, between
// the grid layer (#scene, opaque) and the curves (#render-host): under the curves, over the grid,
// placed by the camera on every change, so it is never part of an export (those draw the document
// through the renderer, which knows nothing of it). It is kept in the document (doc.reference, a
// data URL bounded by LIMITS.maxReferenceChars), so it survives autosave, reload and Export JSON.
// Controls: choose (PNG, JPEG, GIF, WebP; one too large is offered a downscale that fits), opacity,
// lock, hide, X / Y / width (the height follows the aspect), Move / scale on the canvas (the
// Reference tool), replace, remove. Every change is one undo entry.
import { setReference, updateReference, removeReference, placeReference } from '../../doc/reference.js';
import { LIMITS } from '../../doc/restore.js';
import { screenToWorld, worldToScreen } from '../camera.js';
import { referenceTool, drawReferenceFrame } from '../tools/reference.js';
import { lifetime, actionsSince } from '../lifetime.js';
import { h } from '../dom.js';

const TYPES = ['image/png', 'image/jpeg', 'image/gif', 'image/webp'];
const MIB = 1024 * 1024;


/** The picture under the curves, kept where the document and the camera say. */
function mountLayer(stage, ed) {
  const img = h('img', { className: 'reference-image', alt: '', draggable: false });
  img.setAttribute('aria-hidden', 'true');
  img.hidden = true;
  stage.querySelector('#scene').after(img);
  let src = null;
  const place = () => {
    const r = ed.doc.reference;
    if (!r || r.hidden) { img.hidden = true; return; }
    if (r.src !== src) { src = r.src; img.src = r.src; }
    const a = worldToScreen(ed.camera, [r.x, r.y]), b = worldToScreen(ed.camera, [r.x + r.width, r.y + r.height]);
    img.style.transform = `translate(${Math.min(a[0], b[0])}px, ${Math.min(a[1], b[1])}px)`;
    img.style.width = `${Math.abs(b[0] - a[0])}px`;
    img.style.height = `${Math.abs(b[1] - a[1])}px`;
    img.style.opacity = String(r.opacity);
    img.hidden = false;
  };
  const off = ed.on((what) => { if (what.doc || what.camera || what.loaded || what.cancelled || what.committed) place(); });
  place();
  return { img, dispose() { off(); img.remove(); } };
}

/** A data URL and the image's natural size, or a message saying why the file is not usable. */
function readImage(file) {
  return new Promise((resolve, reject) => {
    if (!TYPES.includes(file.type)) { reject(new Error(`"${file.name}" is not a PNG, JPEG, GIF or WebP image`)); return; }
    const reader = new FileReader();
    reader.onerror = () => reject(new Error(`"${file.name}" could not be read`));
    reader.onload = () => {
      const url = String(reader.result), img = new Image();
      img.onload = () => resolve({ url, img, width: img.naturalWidth, height: img.naturalHeight });
      img.onerror = () => reject(new Error(`"${file.name}" could not be read as an image (damaged or not really ${file.type.slice(6).toUpperCase()})`));
      img.src = url;
    };
    reader.readAsDataURL(file);
  });
}

/** The image drawn smaller on a canvas until its data URL fits the limit: { url, width, height }. */
function downscale(img, type) {
  // WebP keeps transparency and is small; a JPEG stays a JPEG. (A browser that cannot write WebP gives PNG.)
  const out = type === 'image/jpeg' ? 'image/jpeg' : 'image/webp';
  let k = 1, url = '', w = img.naturalWidth, hgt = img.naturalHeight;
  for (let i = 0; i < 12; i++) {
    w = Math.max(1, Math.round(img.naturalWidth * k)); hgt = Math.max(1, Math.round(img.naturalHeight * k));
    const c = h('canvas', { width: w, height: hgt });
    c.getContext('2d').drawImage(img, 0, 0, w, hgt);
    url = c.toDataURL(out, 0.9);
    if (url.length <= LIMITS.maxReferenceChars) return { url, width: w, height: hgt };
    k *= Math.min(0.9, Math.sqrt(LIMITS.maxReferenceChars / url.length) * 0.95);
  }
  return null;
}

export function mountReferencePanel(root, ed, { stage }) {
  const life = lifetime(), before = new Map(ed.actions);
  ed.addTool(referenceTool);
  ed.overlays.push(drawReferenceFrame);
  const { img: layer, dispose: unplace } = mountLayer(stage, ed);
  life.add(() => {
    unplace();
    const i = ed.overlays.indexOf(drawReferenceFrame);
    if (i >= 0) ed.overlays.splice(i, 1);
    ed.removeTool(referenceTool.id);
    section.remove();
  });
  const picker = h('input', { type: 'file', accept: TYPES.join(','), hidden: true });
  picker.setAttribute('aria-label', 'Choose a reference image');

  const choose = h('button', { type: 'button', className: 'small', textContent: 'Reference image…', title: 'Choose a picture to trace over (PNG, JPEG, GIF or WebP). It is drawn under the curves and never exported.' });
  const hint = h('p', { className: 'hint', textContent: 'A picture under the curves to trace over, say a photo of an animal. Kept in the document, never exported.' });
  const opacity = h('input', { type: 'range', min: '0', max: '1', step: '0.05' });
  opacity.setAttribute('aria-label', 'Reference image opacity');
  const opacityText = h('span', { className: 'value' });
  const locked = h('input', { type: 'checkbox' }); locked.setAttribute('aria-label', 'Lock the reference image');
  const hidden = h('input', { type: 'checkbox' }); hidden.setAttribute('aria-label', 'Hide the reference image');
  const num = (label) => { const i = h('input', { type: 'number', step: '1' }); i.setAttribute('aria-label', `Reference image ${label}`); return i; };
  const fx = num('x'), fy = num('y'), fw = num('width');
  const heightText = h('span', { className: 'value' });
  const adjust = h('button', { type: 'button', className: 'small', textContent: 'Move / scale', title: 'Drag the picture on the canvas to move it, a corner to scale it (Shift: free aspect). Esc ends.' });
  adjust.setAttribute('aria-pressed', 'false');
  const replace = h('button', { type: 'button', className: 'small', textContent: 'Replace…', title: 'Choose another picture' });
  const remove = h('button', { type: 'button', className: 'small', textContent: 'Remove', title: 'Remove the reference image (Undo brings it back)' });
  const row = (label, ...rest) => h('div', { className: 'ref-row' }, h('span', { className: 'label', textContent: label }), ...rest);
  const controls = h('div', { className: 'ref-controls' },
    row('Opacity', opacity, opacityText),
    h('div', { className: 'ref-row checks' }, h('label', { className: 'check' }, locked, 'Lock'), h('label', { className: 'check' }, hidden, 'Hide')),
    row('X', fx), row('Y', fy), row('Width', fw, heightText),
    h('div', { className: 'ref-row buttons' }, adjust, replace, remove));
  const section = h('section', { className: 'reference-panel' }, h('h2', { textContent: 'Reference image' }), hint, choose, controls, picker);
  section.setAttribute('aria-label', 'Reference image');
  root.append(section);

  const edit = (props, label) => {
    try { return ed.apply(updateReference(ed.doc, props), label); } catch (err) {
      ed.notify(`The reference image was not changed: ${err.message}.`, 'error', { key: 'reference' });
      sync();
      return false;
    }
  };

  function place(url, width, height, note = '') {
    const { width: vw, height: vh } = ed.viewport, zoom = ed.camera.zoom;
    const at = placeReference(width, height, { centre: screenToWorld(ed.camera, [vw / 2, vh / 2]), viewWidth: vw / zoom, viewHeight: vh / zoom });
    const had = ed.doc.reference;
    try {
      const doc = setReference(ed.doc, { src: url, ...at, opacity: had?.opacity ?? 0.5 });
      if (ed.apply(doc, had ? 'Replace reference image' : 'Add reference image')) ed.notify(`Reference image placed under the curves${note}. It is never exported.`, 'info', { key: 'reference' });
    } catch (err) {
      ed.notify(`The reference image was not added: ${err.message}.`, 'error', { key: 'reference' });
    }
  }

  picker.addEventListener('change', async () => {
    const file = picker.files?.[0];
    picker.value = '';
    if (!file) return;
    let read;
    try { read = await readImage(file); } catch (err) { ed.notify(`${err.message}; nothing was changed.`, 'error', { key: 'reference' }); return; }
    const { url, img, width, height } = read;
    if (url.length <= LIMITS.maxReferenceChars) { place(url, width, height); return; }
    const size = (url.length / MIB).toFixed(1), limit = LIMITS.maxReferenceChars / MIB;
    ed.notify(`"${file.name}" is too large for a reference image: ${size} MiB as a data URL, more than the limit of ${limit} MiB kept in the document. It can be downscaled to fit (fewer pixels; tracing rarely needs more).`, 'warn', {
      key: 'reference', sticky: true,
      actions: [['Downscale to fit', () => {
        const small = downscale(img, file.type);
        if (!small) { ed.notify(`"${file.name}" could not be downscaled below ${limit} MiB; nothing was changed.`, 'error', { key: 'reference' }); return; }
        place(small.url, width, height, ` (downscaled from ${width} × ${height} to ${small.width} × ${small.height} pixels, ${(small.url.length / MIB).toFixed(1)} MiB, to fit the ${limit} MiB limit)`);
      }], ['Cancel', () => {}]],
    });
  });

  ed.defineAction('reference.choose', () => picker.click());
  choose.addEventListener('click', () => ed.run('reference.choose'));
  replace.addEventListener('click', () => ed.run('reference.choose'));
  remove.addEventListener('click', () => {
    if (ed.tool === 'reference') ed.setTool('select');
    ed.apply(removeReference(ed.doc), 'Remove reference image');
  });
  adjust.addEventListener('click', () => ed.setTool(ed.tool === 'reference' ? 'select' : 'reference'));
  locked.addEventListener('change', () => edit({ locked: locked.checked }, locked.checked ? 'Lock reference image' : 'Unlock reference image'));
  hidden.addEventListener('change', () => edit({ hidden: hidden.checked }, hidden.checked ? 'Hide reference image' : 'Show reference image'));
  // The slider is one transaction from the first move to the release: one undo entry.
  opacity.addEventListener('input', () => {
    if (!ed.inTransaction) ed.begin('Reference image opacity');
    ed.apply(updateReference(ed.doc, { opacity: Number(opacity.value) }));
    opacityText.textContent = `${Math.round(Number(opacity.value) * 100)}%`;
  });
  opacity.addEventListener('change', () => { if (ed.inTransaction) ed.commit(); });
  // Arrows, Home, End and Page keys belong to the slider here, not to the canvas shortcuts.
  opacity.addEventListener('keydown', (e) => { if (/^(Arrow|Home$|End$|Page)/.test(e.key)) e.stopPropagation(); });
  const field = (input, key) => input.addEventListener('change', () => {
    const v = Number(input.value), r = ed.doc.reference;
    if (!r || input.value === '' || !Number.isFinite(v)) { sync(); return; }
    if (key === 'width') edit({ width: v, height: (v * r.height) / r.width }, 'Scale reference image');
    else edit({ [key]: v }, 'Move reference image');
  });
  field(fx, 'x'); field(fy, 'y'); field(fw, 'width');

  const fmt = (v) => String(Math.round(v * 100) / 100);
  function sync() {
    const r = ed.doc.reference;
    choose.hidden = !!r;
    hint.hidden = !!r;
    controls.hidden = !r;
    adjust.setAttribute('aria-pressed', String(ed.tool === 'reference'));
    if (!r) return;
    if (document.activeElement !== opacity) opacity.value = String(r.opacity);
    opacityText.textContent = `${Math.round(r.opacity * 100)}%`;
    locked.checked = r.locked;
    hidden.checked = r.hidden;
    for (const [input, v] of [[fx, r.x], [fy, r.y], [fw, r.width]]) {
      if (document.activeElement !== input) input.value = fmt(v);
      input.disabled = r.locked;
    }
    heightText.textContent = `× ${fmt(r.height)}`;
    adjust.disabled = r.locked || r.hidden;
    adjust.title = r.locked ? 'Locked: unlock to move or scale it' : 'Drag the picture on the canvas to move it, a corner to scale it (Shift: free aspect). Esc ends.';
  }
  life.add(ed.on((what) => {
    if (what.doc || what.tool || what.loaded || what.cancelled || what.committed) sync();
    // Locking or hiding while moving it ends the Reference tool.
    if (ed.tool === 'reference' && (!ed.doc.reference || ed.doc.reference.locked || ed.doc.reference.hidden) && !ed.inTransaction) ed.setTool('select');
  }));
  life.add(actionsSince(ed, before));
  sync();
  return { layer, picker, dispose: life.dispose };
}
