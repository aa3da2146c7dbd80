// Export planning, pure: what an export draws (the page, the visible content or the selection),
// its box in world units, its PNG size, and the names exports get: every export, PNG to Lottie,
// is named by exportFileName() after the document's name (doc/name.js). No DOM.
// Boxes here are rectangles { x, y, w, h } (an export's frame); curve bounds are { min, max }.
import { bounds } from '../splines/index.js';
import { unionBox } from '../splines/bounds.js';
import { documentName, UNNAMED } from '../doc/name.js';

export const AREAS = Object.freeze(['page', 'selection', 'content']);
/** The largest PNG side this app makes (browsers refuse or run out of memory beyond it). */
export const MAX_PNG_SIDE = 16384;

/** The export choices a person starts with (the options dialog remembers theirs). */
export const EXPORT_DEFAULTS = Object.freeze({ format: 'png', area: 'page', scale: 2, transparent: false });

/** The page (artboard): the scene rectangle (format.md "Scene"; 1280 x 720 by default). */
export function sceneBox(doc) {
  const sc = doc.scene ?? {};
  return { x: 0, y: 0, w: sc.width || 1280, h: sc.height || 720 };
}

/**
 * The box of `curves`, each grown by half its stroke width, plus `pad`; null when none draws.
 * `boundsOf(curve)` gives a curve's box in world coordinates (the editor's applies node matrices).
 */
export function curvesBox(curves, { pad = 10, boundsOf = (c) => bounds(c) } = {}) {
  const grown = [];
  for (const c of curves) {
    if (c.hidden || !c.keys.length) continue;
    const b = boundsOf(c);
    if (!b) continue;
    const w = c.style.stroke !== 'none' ? c.style.width / 2 : 0;
    grown.push({ min: [b.min[0] - w, b.min[1] - w], max: [b.max[0] + w, b.max[1] + w] });
  }
  const box = unionBox(grown);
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

/** A file's name without folders and its extension (.spline.json, .json, .svg): the name a document opened from it gets. */
export function baseName(fileName) {
  const b = String(fileName ?? '').replace(/^.*[\\/]/, '').replace(/(\.spline)?\.(json|svg)$/i, '').replace(/[\u0000-\u001f<>:"|?*]/g, '').trim();
  return b || UNNAMED;
}

/** What each export is, by its kind: the file name's ending, and whether an area other than the page is said. */
export const EXPORT_KINDS = Object.freeze({
  png: { ending: '.png', area: true },
  svg: { ending: '.svg', area: true },
  json: { ending: '.spline.json' },
  video: { ending: '.webm' },
  frames: { ending: '.zip' },
  lottie: { ending: '.lottie.json' },
  'animated-svg': { ending: '.animated.svg' },
  webpage: { ending: '.html' },
  mp4: { ending: '.mp4' },
  gif: { ending: '.gif' },
  apng: { ending: '.animated.png' },
  sprites: { ending: '.sprites.zip' },
  dotlottie: { ending: '.lottie' },
});

/** A name as a file name's stem: what file systems refuse becomes a space; at most 100 characters. */
export function fileStem(name) {
  const safe = String(name ?? '').normalize('NFC').replace(/[\\/:*?"<>|\u0000-\u001f\u007f]+/g, ' ').replace(/\s+/g, ' ').trim().replace(/^\.+/, '').trim();
  return safe.slice(0, 100).trim() || UNNAMED;
}

/**
 * The one name of every export: the document's name (doc.name, else "drawing"), then for the PNG
 * and SVG of an area other than the page its name, then the kind's ending. "fish.png",
 * "fish-selection.svg", "fish.spline.json", "fish.webm", "fish.zip", "fish.lottie.json",
 * "fish.animated.svg".
 */
export function exportFileName(doc, kind, { area = 'page' } = {}) {
  const k = EXPORT_KINDS[kind];
  if (!k) throw new Error(`unknown export kind "${kind}"`);
  return `${fileStem(documentName(doc))}${k.area && area !== 'page' ? `-${area}` : ''}${k.ending}`;
}

/**
 * The export choices stored as `text` (JSON, or null), each field checked: a missing or bad one is
 * the default's.
 */
export function choicesFrom(text) {
  let v = null;
  try { v = JSON.parse(text ?? 'null'); } catch { /* unreadable: the defaults */ }
  const ok = v && typeof v === 'object';
  return {
    format: ok && (v.format === 'svg' || v.format === 'png') ? v.format : EXPORT_DEFAULTS.format,
    area: ok && AREAS.includes(v.area) ? v.area : EXPORT_DEFAULTS.area,
    scale: ok && typeof v.scale === 'number' && v.scale > 0 && Number.isFinite(v.scale) ? v.scale : EXPORT_DEFAULTS.scale,
    transparent: ok && typeof v.transparent === 'boolean' ? v.transparent : EXPORT_DEFAULTS.transparent,
  };
}
