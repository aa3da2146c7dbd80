// Two example words made from fonts (issue 9, "Gallery"), written the way Import font makes them:
// src/fonts lays the text out, importText (src/editor/panels/fontimport.js) makes one node per
// glyph with its contours filled together, nonzero, so the counters are holes.
//   word-spline.json  "Spline" in DejaVu Sans (TrueType: quadratics made exact cubic keys), still
//   word-curves.json  "Curves" in Nimbus Sans (CFF cubics), the letters rise in one after another
// Run: node examples/make-font-words.js   (the fonts are the test fixtures, with their licences)
import { readFileSync, writeFileSync } from 'node:fs';
import { parseFont } from '../src/fonts/index.js';
import { importText } from '../src/editor/panels/fontimport.js';
import { createDocument } from '../src/doc/document.js';
import { restore, FORMAT, VERSION } from '../src/doc/restore.js';

const fontFile = (name) => {
  const b = readFileSync(new URL(`../tests/fixtures/fonts/${name}`, import.meta.url));
  return parseFont(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength));
};
const round = (x) => { const r = Math.round(x * 1e4) / 1e4; return r === 0 ? 0 : r; };
const roundKey = (k) => ({ ...k, p: k.p.map(round), in: k.in.map(round), out: k.out.map(round) });

/** The word as a document of the scene's size, centred, letters coloured along `palette`. */
function wordDocument(font, text, { size, palette, width = 1280, height = 720 }) {
  const base = { ...createDocument(), scene: { width, height, background: '#fffdf7', nodes: [] } };
  const { doc, nodes } = importText(base, font, text, { size, centre: [width / 2, height / 2] });
  const colour = new Map();
  doc.scene.nodes.forEach((n, i) => { for (const id of n.shape.curves) colour.set(id, palette[i % palette.length]); });
  const curves = doc.curves.map((c) => ({ ...c, keys: c.keys.map(roundKey), style: { ...c.style, fill: colour.get(c.id) } }));
  return { doc: { ...doc, curves }, nodes };
}

const write = (name, doc) => {
  const normal = restore({ ...doc, format: FORMAT, version: VERSION });
  writeFileSync(new URL(`./${name}.json`, import.meta.url), `${JSON.stringify(normal, null, 1)}\n`);
  console.log(`examples/${name}.json: ${normal.curves.length} curves, ${normal.scene.nodes.length} nodes, ${normal.animation.tracks.length} tracks`);
};

// "Spline": still, one colour per letter.
{
  const { doc } = wordDocument(fontFile('DejaVuSans.ttf'), 'Spline', { size: 250, palette: ['#1e3a8a', '#1d4ed8', '#2563eb', '#0891b2', '#0d9488', '#059669'] });
  write('word-spline', { ...doc, animation: { duration: 5, fps: 30, loop: true, tracks: [] } });
}

// "Curves": each letter rises from below with a small overshoot (a Catmull-Rom track through
// the heights), fading in; 0.18 s apart; the word holds, then fades before the loop.
{
  const { doc, nodes } = wordDocument(fontFile('NimbusSans-Regular.otf'), 'Curves', { size: 260, palette: ['#9d174d', '#be185d', '#db2777', '#e11d48', '#ea580c', '#d97706'] });
  const tracks = [];
  const t = (x) => Math.round(x * 1e4) / 1e4;
  nodes.forEach((id, i) => {
    const t0 = 0.2 + 0.18 * i;
    tracks.push({ id: `rise-${i + 1}`, node: id, channel: 'translate.y', type: 'catmull-rom', extrapolate: 'hold', keys: [
      { time: t(t0), value: 140, continuity: 'C1' }, { time: t(t0 + 0.35), value: -14, continuity: 'C1' }, { time: t(t0 + 0.55), value: 0, continuity: 'C1' }] });
    tracks.push({ id: `fade-${i + 1}`, node: id, channel: 'opacity', type: 'linear', extrapolate: 'hold', keys: [
      { time: t(t0), value: 0, continuity: 'C0' }, { time: t(t0 + 0.25), value: 1, continuity: 'C0' },
      { time: 3.5, value: 1, continuity: 'C0' }, { time: 3.9, value: 0, continuity: 'C0' }] });
  });
  write('word-curves', { ...doc, animation: { duration: 4, fps: 30, loop: true, tracks } });
}
