import { test } from 'node:test';
import assert from 'node:assert/strict';
import { restore, DocumentError, FORMAT, VERSION, STYLE_DEFAULTS, LIMITS } from '../../../src/doc/restore.js';

const doc = (fields = {}) => ({ format: FORMAT, version: VERSION, ...fields });
const styled = (style) => restore(doc({ curves: [{ keys: [{ p: [0, 0] }, { p: [1, 0] }], style }] })).curves[0].style;
const refused = (input, path) => assert.throws(() => restore(input), (e) => e instanceof DocumentError && e.message.startsWith(path));
const PNG = 'data:image/png;base64,iVBORw0KGgo=';

test('optional paint is kept only when it differs from its default', () => {
  assert.deepEqual(styled({ opacity: 1, fillOpacity: 1, strokeOpacity: 1, linecap: 'round', linejoin: 'round', dash: [], dashOffset: 0 }),
    { stroke: '#1f2937', fill: 'none', width: 2 });
  assert.deepEqual(styled({ opacity: 0.25, fillOpacity: 0, strokeOpacity: 0.5, linecap: 'butt', linejoin: 'miter', dash: [4, 2], dashOffset: -3 }),
    { stroke: '#1f2937', fill: 'none', width: 2, opacity: 0.25, fillOpacity: 0, strokeOpacity: 0.5, linecap: 'butt', linejoin: 'miter', dash: [4, 2], dashOffset: -3 });
  assert.equal(STYLE_DEFAULTS.linecap, 'round');
});

test('dash follows SVG: odd lists repeat, all-zero lists are solid, an offset needs a dash', () => {
  assert.deepEqual(styled({ dash: [5] }).dash, [5, 5]);
  assert.deepEqual(styled({ dash: [1, 2, 3] }).dash, [1, 2, 3, 1, 2, 3]);
  assert.equal(styled({ dash: [0, 0] }).dash, undefined);
  assert.equal(styled({ dashOffset: 4 }).dashOffset, undefined);
});

test('bad paint is refused with its path', () => {
  const at = (style) => doc({ curves: [{ keys: [{ p: [0, 0] }], style }] });
  refused(at({ opacity: 1.5 }), 'curves[0].style.opacity');
  refused(at({ fillOpacity: NaN }), 'curves[0].style.fillOpacity');
  refused(at({ linecap: 'flat' }), 'curves[0].style.linecap');
  refused(at({ linejoin: null }), 'curves[0].style.linejoin');
  refused(at({ dash: '4 2' }), 'curves[0].style.dash');
  refused(at({ dash: [1, -1] }), 'curves[0].style.dash[1]');
  refused(at({ dash: new Array(LIMITS.maxDashes + 1).fill(1) }), 'curves[0].style.dash');
});

test('a reference image is kept with its defaults, absent or null means none', () => {
  assert.equal('reference' in restore(doc()), false);
  assert.equal('reference' in restore(doc({ reference: null })), false);
  assert.deepEqual(restore(doc({ reference: { src: PNG, width: 40, height: 30 } })).reference,
    { src: PNG, x: 0, y: 0, width: 40, height: 30, opacity: 0.5, locked: false, hidden: false });
});

test('a reference image must be a bounded data URL of an image with a positive size', () => {
  refused(doc({ reference: { src: 'https://example.com/cat.png', width: 1, height: 1 } }), 'reference.src');
  refused(doc({ reference: { src: 'data:text/html;base64,PHNjcmlwdD4=', width: 1, height: 1 } }), 'reference.src');
  refused(doc({ reference: { src: PNG, width: 0, height: 1 } }), 'reference.width');
  refused(doc({ reference: { src: PNG, width: 1 } }), 'reference.height');
  refused(doc({ reference: { src: PNG, width: 1, height: 1, opacity: 2 } }), 'reference.opacity');
  refused(doc({ reference: { src: 'data:image/png;base64,' + 'A'.repeat(LIMITS.maxReferenceChars), width: 1, height: 1 } }), 'reference.src');
});

test('every failure of restore() is a DocumentError, even a getter that throws', () => {
  const hostile = doc();
  Object.defineProperty(hostile, 'curves', { enumerable: true, get() { throw new Error('boom'); } });
  assert.throws(() => restore(hostile), (e) => e instanceof DocumentError && /boom/.test(e.message));
  const proxy = doc({ curves: new Proxy([], { get() { throw new TypeError('trap'); } }) });
  assert.throws(() => restore(proxy), DocumentError);
});
