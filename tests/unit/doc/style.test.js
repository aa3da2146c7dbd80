// Curve paint (src/doc/style.js): resolved values with defaults, edits that store what restore()
// stores, dash text read with clear messages, and the paint order every renderer and export uses.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../src/doc/restore.js';
import {
  fillAlpha, strokeAlpha, capOf, joinOf, dashOf, dashOffsetOf, movesWhole, withPaint, parseDash, formatDash, setPaint, paintsOfCurves,
} from '../../../src/doc/style.js';

const BASE = { stroke: '#000000', fill: 'none', width: 2 };
const curve = (id, style = {}, closed = false, n = 3) => ({ id, name: id, type: 'bezier', closed, hidden: false, style: { ...BASE, ...style },
  keys: Array.from({ length: n }, (_, i) => ({ p: [i * 10, (i % 2) * 10], in: [i * 10, (i % 2) * 10], out: [i * 10, (i % 2) * 10], continuity: 'C0' })) });

test('resolved paint: defaults when absent; opacity multiplies fill and stroke opacity', () => {
  assert.deepEqual([fillAlpha(BASE), strokeAlpha(BASE), capOf(BASE), joinOf(BASE), dashOf(BASE), dashOffsetOf(BASE)], [1, 1, 'round', 'round', null, 0]);
  const s = { ...BASE, opacity: 0.5, fillOpacity: 0.4, strokeOpacity: 0.2, linecap: 'square', linejoin: 'bevel', dash: [3, 1], dashOffset: 2 };
  assert.deepEqual([fillAlpha(s), strokeAlpha(s), capOf(s), joinOf(s), dashOf(s), dashOffsetOf(s)], [0.2, 0.1, 'square', 'bevel', [3, 1], 2]);
  assert.equal(dashOffsetOf({ ...BASE, dashOffset: 5 }), 0, 'an offset without a dash is nothing');
});

test('withPaint stores what restore() stores: defaults dropped, odd dashes doubled, no offset without a dash', () => {
  const cases = [
    [{ opacity: 1, linecap: 'round', linejoin: 'round', dash: [] }, {}],
    [{ opacity: 0.25, linecap: 'butt' }, { opacity: 0.25, linecap: 'butt' }],
    [{ dash: [3] }, { dash: [3, 3] }],
    [{ dash: [0, 0] }, {}],
    [{ dash: [4, 2], dashOffset: 1.5 }, { dash: [4, 2], dashOffset: 1.5 }],
    [{ dashOffset: 3 }, {}],
  ];
  for (const [patch, extra] of cases) {
    const out = withPaint(BASE, patch);
    assert.deepEqual(out, { ...BASE, ...extra }, JSON.stringify(patch));
    const doc = restore({ format: 'spline-studio', version: 2, curves: [{ ...curve('a'), style: { ...BASE, ...patch } }] });
    assert.deepEqual(doc.curves[0].style, out, `restore agrees on ${JSON.stringify(patch)}`);
  }
  // Removing the dash removes its offset.
  assert.deepEqual(withPaint({ ...BASE, dash: [4, 2], dashOffset: 1 }, { dash: [] }), BASE);
});

test('withPaint refuses bad values with a message naming the field', () => {
  assert.throws(() => withPaint(BASE, { opacity: 1.5 }), /Opacity must be a number from 0 to 1/);
  assert.throws(() => withPaint(BASE, { linecap: 'flat' }), /Cap must be butt, round or square/);
  assert.throws(() => withPaint(BASE, { linejoin: 'arcs' }), /Join must be miter, round or bevel/);
  assert.throws(() => withPaint(BASE, { dash: [1, -2] }), /Dash lengths must be numbers from 0 to 1e9/);
  assert.throws(() => withPaint(BASE, { dashOffset: Infinity }), /Dash offset must be a number/);
  assert.throws(() => withPaint(BASE, { colour: 'red' }), /unknown paint field "colour"/);
});

test('parseDash reads "4 2", "4,2", "none" and says what is wrong otherwise; formatDash writes it back', () => {
  assert.deepEqual(parseDash('4 2'), { dash: [4, 2] });
  assert.deepEqual(parseDash(' 4, 2 ,1 '), { dash: [4, 2, 1, 4, 2, 1] });
  assert.deepEqual(parseDash(''), { dash: [] });
  assert.deepEqual(parseDash('none'), { dash: [] });
  assert.deepEqual(parseDash('0 0'), { dash: [] });
  assert.deepEqual(parseDash('.5 1e1'), { dash: [0.5, 10] });
  assert.match(parseDash('4 x').error, /"x" is not a length/);
  assert.match(parseDash('4 -2').error, /"-2" is not a length/);
  assert.match(parseDash(Array(65).fill('1').join(' ')).error, /at most 64 lengths/);
  assert.equal(formatDash([4, 2.5]), '4 2.5');
  assert.equal(formatDash(undefined), '');
});

test('setPaint is a pure command: the input document is unchanged, other curves are shared', () => {
  const doc = restore({ format: 'spline-studio', version: 2, curves: [curve('a'), curve('b')] });
  const before = JSON.stringify(doc);
  const next = setPaint(doc, 'a', { linecap: 'butt', dash: [2, 1] });
  assert.equal(JSON.stringify(doc), before);
  assert.equal(next.curves[1], doc.curves[1]);
  assert.deepEqual(next.curves[0].style, { ...BASE, linecap: 'butt', dash: [2, 1] });
  assert.equal(setPaint(doc, 'missing', { opacity: 0.5 }), doc);
});

test('movesWhole: a fill or a dash makes a drag redraw the whole curve', () => {
  assert.equal(movesWhole(curve('a')), false);
  assert.equal(movesWhole(curve('a', { fill: '#ff0000' })), true);
  assert.equal(movesWhole(curve('a', { dash: [1, 1] })), true);
});

test('paint order: fill then stroke a curve (open ones fill too); a fill rule makes one compound fill of all, then every stroke', () => {
  const a = curve('a', { fill: '#ff0000' }, true), b = curve('b', { fill: '#00ff00' }), c = curve('c'), h = { ...curve('h', { fill: '#0000ff' }), hidden: true };
  const names = (ps) => ps.map((p) => (p.fill ? `fill ${p.fill.curves.map((x) => x.id).join('+')} by ${p.fill.by.id} ${p.fill.rule}` : `stroke ${p.stroke.curve.id}`));
  assert.deepEqual(names(paintsOfCurves([a, b, c, h])), ['fill a by a nonzero', 'stroke a', 'fill b by b nonzero', 'stroke b', 'stroke c']);
  assert.deepEqual(names(paintsOfCurves([c, a, b, h], 'evenodd')), ['fill c+a+b by a evenodd', 'stroke c', 'stroke a', 'stroke b']);
  // No visible paint: a transparent fill, zero fill opacity, zero width, a one-key curve.
  const none = [curve('t', { fill: '#ff000000' }), curve('z', { fill: '#ff0000', fillOpacity: 0, width: 0 }), curve('k', { fill: '#ff0000' }, false, 1)];
  assert.deepEqual(names(paintsOfCurves(none)), ['stroke t']);
});
