// Exports: the document as JSON, as SVG (svg/write.js, the document embedded in <metadata> so the
// file reopens losslessly) or as PNG (drawn on a canvas), downloaded under the name of the file
// last opened; the last choices of the export options dialog are kept in this browser.
// What an export draws and how it is named is planned in files-plan.js (pure).
import { drawCurveShape } from './render.js';
import { writeSvg } from './svg/write.js';
import { exportPlan, pngSize, exportFileName, choicesFrom, MAX_PNG_SIDE } from './files-plan.js';

export const MIME = 'application/vnd.spline-studio+json';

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
  const { x, y } = plan.box;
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

/**
 * Save `blob` as a download named `filename`: the one download of the studio (files, exports of
 * the animation, kept drawings). The blob's URL lives a minute, long enough for a large video.
 */
export function download(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = Object.assign(document.createElement('a'), { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

const CHOICES_KEY = 'spline-studio:export';

/**
 * The editor's exports: { exportAs, exportJson, readChoices, saveChoices }, named after the
 * document (exportFileName); `render` draws PNGs (documentToCanvas); `storage` keeps the choices.
 */
export function createExporter(ed, { render = null, storage = null }) {
  const readChoices = () => {
    let text = null;
    try { text = storage?.getItem(CHOICES_KEY) ?? null; } catch { /* unreadable storage: the defaults */ }
    return choicesFrom(text);
  };
  const saveChoices = (c) => { try { storage?.setItem(CHOICES_KEY, JSON.stringify(c)); } catch { /* full storage: kept this session only */ } };

  /** Export as SVG or PNG with { area, scale, transparent }: true when the download started. */
  function exportAs(format, { area = 'page', scale = 2, transparent = false } = {}) {
    const opts = { area, transparent, only: ed.selectedCurves().map((c) => c.id), boundsOf: (c) => ed.boundsOf([c]) };
    const file = exportFileName(ed.doc, format, { area });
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

  const exportJson = () => download(new Blob([JSON.stringify(ed.doc, null, 2) + '\n'], { type: MIME }), exportFileName(ed.doc, 'json'));

  return { exportAs, exportJson, readChoices, saveChoices };
}
