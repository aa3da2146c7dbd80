// The trim-path example (issue 17): node examples/make-write-on.js writes write-on.json, the word
// "Spline" in DejaVu Sans (the font of the test fixtures, with its licence) written on stroke by
// stroke, made as a person makes it in the studio: Import font (importText: a node per glyph),
// the letters put in one word node, their outlines given an ink stroke and no fill, then Write
// on (doc/trim.js writeOn: each letter's trim end 0 -> 1 over a second, 0.2 s apart) at 0.3 s.
// The word holds, then is wiped off from its start (trim start keyed 0 -> 1 on the word's letters
// as one, 0.1 s apart) before the loop.
import { readFileSync, writeFileSync } from 'node:fs';
import { parseFont } from '../src/fonts/index.js';
import { importText } from '../src/editor/panels/fontimport.js';
import { createDocument } from '../src/doc/document.js';
import { restore, FORMAT, VERSION } from '../src/doc/restore.js';
import { makeNode } from '../src/doc/nodes.js';
import { writeOn } from '../src/doc/trim.js';
import { setKey } from '../src/doc/tracks.js';

const b = readFileSync(new URL('../tests/fixtures/fonts/DejaVuSans.ttf', import.meta.url));
const font = parseFont(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength));
const round = (x) => { const r = Math.round(x * 1e4) / 1e4; return r === 0 ? 0 : r; };
const roundKey = (k) => ({ ...k, p: k.p.map(round), in: k.in.map(round), out: k.out.map(round) });

const W = 1280, H = 720;
let doc = { ...createDocument(), name: 'write-on', scene: { width: W, height: H, background: '#fffdf7', nodes: [] }, animation: { duration: 4, fps: 30, loop: true, tracks: [] } };
const imported = importText(doc, font, 'Spline', { size: 260, centre: [W / 2, H / 2] });
doc = imported.doc;
// Ink outlines: a round-capped stroke, no fill (a write-on draws the letters' strokes).
doc = { ...doc, curves: doc.curves.map((c) => ({ ...c, keys: c.keys.map(roundKey), style: { stroke: '#1e3a8a', fill: 'none', width: 5 } })) };
// The letters in one word node, so that Write on on the word writes them one after another.
const word = makeNode(doc, [], { name: 'Spline' });
doc = word.doc;
doc = { ...doc, scene: { ...doc.scene, nodes: doc.scene.nodes.map((n) => (imported.nodes.includes(n.id) ? { ...n, parent: word.id, shape: { ...n.shape, fillRule: null } } : n)) } };
doc = writeOn(doc, imported.nodes, 0.3);
imported.nodes.forEach((id, i) => {
  doc = setKey(doc, id, 'trim.start', 3 + 0.1 * i, 0, { type: 'linear' });
  doc = setKey(doc, id, 'trim.start', 3.4 + 0.1 * i, 1, { type: 'linear' });
});
const normal = restore({ ...doc, format: FORMAT, version: VERSION });
writeFileSync(new URL('./write-on.json', import.meta.url), `${JSON.stringify(normal, null, 1)}\n`);
console.log(`examples/write-on.json: ${normal.curves.length} curves, ${normal.scene.nodes.length} nodes, ${normal.animation.tracks.length} tracks`);
