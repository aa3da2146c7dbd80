// The animated paint example (issue 17): node examples/make-colors.js writes colors.json. Three
// nodes keyed as a person keys them in the node inspector (setKey at the playhead, as the colour
// field's key button does):
//   - "OKLab" and "sRGB": two discs going red -> cyan -> red over 4 s, the first mixed in OKLab
//     (the default), the second with its track set to sRGB: side by side at 1 s and 3 s the sRGB
//     disc passes through grey, the OKLab one through a light warm tint of even lightness;
//   - "Ring": a dashed ring whose stroke colour goes blue -> orange (eased), whose width breathes
//     4 -> 16 -> 4 and whose dashes march (dash offset 0 -> 120, linear);
//   - "Fade": a square whose fill opacity goes 1 -> 0.15 -> 1 and stroke opacity 0 -> 1 -> 0.
import { writeFileSync } from 'node:fs';
import { restore, FORMAT, VERSION } from '../src/doc/restore.js';
import { setKey } from '../src/doc/tracks.js';

const circle = (cx, cy, r) => {
  const k = 0.5522847498 * r;
  return [[cx, cy - r, [-k, 0]], [cx + r, cy, [0, -k]], [cx, cy + r, [k, 0]], [cx - r, cy, [0, k]]]
    .map(([x, y, [dx, dy]]) => ({ p: [x, y], in: [x + dx, y + dy], out: [x - dx, y - dy], continuity: 'C1' }));
};
const square = (x0, y0, s) => [[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]].map((p) => ({ p, continuity: 'C0' }));

let doc = restore({
  format: FORMAT, version: VERSION, name: 'colors',
  curves: [
    { id: 'ok', name: 'OKLab disc', type: 'bezier', closed: true, keys: circle(250, 260, 140), style: { stroke: 'none', fill: '#ff0000', width: 0 } },
    { id: 'rgb', name: 'sRGB disc', type: 'bezier', closed: true, keys: circle(580, 260, 140), style: { stroke: 'none', fill: '#ff0000', width: 0 } },
    { id: 'ring', name: 'Ring', type: 'bezier', closed: true, keys: circle(960, 260, 150), style: { stroke: '#2563eb', fill: 'none', width: 4, dash: [30, 18], linecap: 'butt' } },
    { id: 'sq', name: 'Square', type: 'bezier', closed: true, keys: square(500, 470, 200), style: { stroke: '#111827', fill: '#7c3aed', width: 10, strokeOpacity: 0 } },
  ],
  scene: { width: 1280, height: 720, background: '#fafaf9', nodes: [
    { id: 'n1', name: 'OKLab', shape: { curves: ['ok'] } },
    { id: 'n2', name: 'sRGB', shape: { curves: ['rgb'] } },
    { id: 'n3', name: 'Ring', shape: { curves: ['ring'] } },
    { id: 'n4', name: 'Fade', shape: { curves: ['sq'] } },
  ] },
  animation: { duration: 4, fps: 30, loop: true, tracks: [] },
});
for (const n of ['n1', 'n2']) for (const [t, c] of [[0, '#ff0000'], [2, '#00ffff'], [4, '#ff0000']]) doc = setKey(doc, n, 'fill.color', t, c, { type: 'linear' });
const srgb = doc.animation.tracks.find((t) => t.node === 'n2');
doc = { ...doc, animation: { ...doc.animation, tracks: doc.animation.tracks.map((t) => (t === srgb ? { ...t, interpolation: 'srgb' } : t)) } };
for (const [t, c] of [[0, '#2563eb'], [2, '#f97316'], [4, '#2563eb']]) doc = setKey(doc, 'n3', 'stroke.color', t, c, { type: 'bezier' });
for (const [t, v] of [[0, 4], [2, 16], [4, 4]]) doc = setKey(doc, 'n3', 'stroke.width', t, v);
for (const [t, v] of [[0, 0], [4, 120]]) doc = setKey(doc, 'n3', 'dash.offset', t, v, { type: 'linear' });
for (const [t, v] of [[0, 1], [2, 0.15], [4, 1]]) doc = setKey(doc, 'n4', 'fill.opacity', t, v);
for (const [t, v] of [[0, 0], [2, 1], [4, 0]]) doc = setKey(doc, 'n4', 'stroke.opacity', t, v);
const normal = restore(doc);
writeFileSync(new URL('./colors.json', import.meta.url), `${JSON.stringify(normal, null, 1)}\n`);
console.log(`examples/colors.json: ${normal.curves.length} curves, ${normal.scene.nodes.length} nodes, ${normal.animation.tracks.length} tracks`);
