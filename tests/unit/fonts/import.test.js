// importText (the pure part of Import font): one node per drawn glyph, named after its
// character, nonzero fill, black, no stroke, centred where asked; missing characters named.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { importText, missingMessage } from '../../../src/editor/panels/fontimport.js';
import { createDocument } from '../../../src/doc/document.js';
import { restore } from '../../../src/doc/restore.js';
import { bounds } from '../../../src/splines/index.js';
import { open } from './oracle.js';

test('one nonzero-filled node per glyph, named after it; the document passes restore()', async () => {
  const { font } = await open('dejavu');
  const doc = createDocument();
  const r = importText(doc, font, 'Go 8!', { size: 100, centre: [50, -20] });
  assert.deepEqual(r.doc.scene.nodes.map((n) => n.name), ['G', 'o', '8', '!']);
  for (const n of r.doc.scene.nodes) {
    assert.equal(n.shape.fillRule, 'nonzero');
    for (const id of n.shape.curves) {
      const c = r.doc.curves.find((x) => x.id === id);
      assert.deepEqual(c.style, { stroke: 'none', fill: '#000000', width: 0 });
      assert.equal(c.closed, true);
    }
  }
  assert.equal(r.doc.scene.nodes[1].shape.curves.length, 2, '"o" has its counter');
  assert.equal(r.doc.scene.nodes[2].shape.curves.length, 3, '"8" has two counters');
  assert.deepEqual(restore(r.doc), r.doc);
  assert.deepEqual(r.missing, []);
});

test('the text box (advance by ascender to descender) is centred on the given point', async () => {
  const { font } = await open('nimbus');
  const r = importText(createDocument(), font, 'HH', { size: 200, centre: [300, 400] });
  const s = 200 / font.unitsPerEm;
  const H = r.doc.curves[0];
  const b = bounds(H);
  // Nimbus "H": its left side bearing and cap height from the font itself.
  const glyph = font.glyphFor('H');
  const width = 2 * glyph.advance * s;
  const minX = Math.min(...glyph.curves[0].keys.map((k) => k.p[0]));
  assert.ok(Math.abs(b.min[0] - (300 - width / 2 + minX * s)) < 1e-9);
  const baseline = 400 + (font.ascender + font.descender) / 2 * s;
  assert.ok(Math.abs(b.max[1] - baseline) < 1e-9, 'H sits on the baseline');
});

test('characters the font lacks are reported; existing curves and nodes are kept', async () => {
  const { font } = await open('fira');
  let doc = createDocument();
  doc = importText(doc, font, 'ab', { size: 50 }).doc;
  const r = importText(doc, font, 'a✓b☃✓', { size: 50 });
  assert.deepEqual(r.missing, ['✓', '☃']);
  assert.equal(missingMessage(r.missing), '2 characters not in the font: ✓ ☃');
  assert.equal(r.doc.scene.nodes.length, 4);
  assert.equal(new Set(r.doc.curves.map((c) => c.id)).size, r.doc.curves.length);
  assert.deepEqual(r.doc.curves.slice(0, doc.curves.length), doc.curves);
  const none = importText(doc, font, '☃', { size: 50 });
  assert.equal(none.doc, doc);
  assert.deepEqual(none.nodes, []);
});
