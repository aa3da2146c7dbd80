// The reference image commands: pure doc -> doc, checked by restore(), never changing their input.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { setReference, updateReference, removeReference, placeReference } from '../../../src/doc/reference.js';
import { restore, DocumentError, LIMITS } from '../../../src/doc/restore.js';
import { createDocument } from '../../../src/doc/document.js';

const PNG = 'data:image/png;base64,iVBORw0KGgo=';
const base = () => createDocument([{ keys: [{ p: [0, 0] }, { p: [10, 0] }] }]);
const frozen = (doc) => JSON.stringify(doc);

test('setReference adds the image with its defaults; the document passes restore() as it is', () => {
  const doc = base(), before = frozen(doc);
  const next = setReference(doc, { src: PNG, x: 5, y: -2, width: 40, height: 30 });
  assert.deepEqual(next.reference, { src: PNG, x: 5, y: -2, width: 40, height: 30, opacity: 0.5, locked: false, hidden: false });
  assert.equal(next.curves, doc.curves, 'curves shared');
  assert.deepEqual(restore(JSON.stringify(next)), next, 'a JSON round trip keeps it');
  assert.equal(frozen(doc), before, 'input unchanged');
});

test('bad references are refused with restore()\'s message and path, the input unchanged', () => {
  const doc = base();
  const refused = (r, path) => assert.throws(() => setReference(doc, r), (e) => e instanceof DocumentError && e.message.startsWith(path), JSON.stringify(r).slice(0, 80));
  refused({ src: 'data:text/html;base64,PGI+', width: 1, height: 1 }, 'reference.src');
  refused({ src: 'https://example.com/cat.png', width: 1, height: 1 }, 'reference.src');
  refused({ src: PNG, width: 0, height: 1 }, 'reference.width');
  refused({ src: PNG, width: 1 }, 'reference.height');
  refused({ src: PNG, width: 1, height: 1, opacity: 2 }, 'reference.opacity');
  const big = `data:image/png;base64,${'A'.repeat(LIMITS.maxReferenceChars)}`;
  assert.throws(() => setReference(doc, { src: big, width: 1, height: 1 }), /MiB/);
  assert.equal(doc.reference, undefined);
});

test('updateReference changes only the fields given (src is not among them) and refuses bad values', () => {
  const doc = setReference(base(), { src: PNG, width: 40, height: 30 });
  const moved = updateReference(doc, { x: 12, y: 7, opacity: 0.25, locked: true, src: 'data:image/png;base64,AAAA', junk: 1 });
  assert.deepEqual(moved.reference, { src: PNG, x: 12, y: 7, width: 40, height: 30, opacity: 0.25, locked: true, hidden: false });
  assert.equal(updateReference(doc, { x: 0 }), doc, 'no change: the same document');
  assert.equal(updateReference(base(), { x: 3 }).reference, undefined, 'no image: nothing to update');
  assert.throws(() => updateReference(doc, { width: -1 }), (e) => e instanceof DocumentError && e.message.startsWith('reference.width'));
  assert.equal(doc.reference.x, 0);
});

test('removeReference leaves the field absent', () => {
  const doc = setReference(base(), { src: PNG, width: 40, height: 30 });
  const gone = removeReference(doc);
  assert.equal('reference' in gone, false);
  assert.deepEqual(restore(JSON.stringify(gone)), gone);
  assert.equal(removeReference(gone), gone);
  assert.ok(doc.reference, 'input unchanged');
});

test('placeReference centres the image at its aspect, fitting 80% of the view, never enlarged', () => {
  const r = placeReference(2000, 1000, { centre: [100, 50], viewWidth: 800, viewHeight: 600 });
  assert.deepEqual(r, { x: 100 - 320, y: 50 - 160, width: 640, height: 320 });
  assert.equal(r.width / r.height, 2);
  assert.deepEqual(placeReference(100, 50, { centre: [0, 0], viewWidth: 800, viewHeight: 600 }), { x: -50, y: -25, width: 100, height: 50 });
  assert.throws(() => placeReference(0, 10, { centre: [0, 0], viewWidth: 1, viewHeight: 1 }), /no size/);
});
