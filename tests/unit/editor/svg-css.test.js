// CSS colours, the style sheet and the cascade of the SVG import (src/editor/svg/colors.js,
// css.js, style.js), on plain objects that stand in for DOM elements.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseColor, NAMED_COLORS } from '../../../src/editor/svg/colors.js';
import { parseStyleSheet, parseSelector, specifiedValues, parseDeclarations, EMPTY_SHEET } from '../../../src/editor/svg/css.js';
import { computeStyle, INITIAL, parsePaint } from '../../../src/editor/svg/style.js';

// A stand-in element: tag, attributes, parent.
function el(localName, attrs = {}, parentElement = null) {
  const attributes = Object.entries(attrs).map(([name, value]) => ({ name, value }));
  return { localName, attributes, parentElement, getAttributeNames: () => Object.keys(attrs), getAttribute: (n) => (Object.hasOwn(attrs, n) ? attrs[n] : null) };
}

test('all 148 CSS named colours, with values from CSS Color 4', () => {
  assert.equal(NAMED_COLORS.size, 148);
  for (const [name, hex] of [['navy', '#000080'], ['rebeccapurple', '#663399'], ['lightgoldenrodyellow', '#fafad2'], ['grey', '#808080'], ['darkslategrey', '#2f4f4f'], ['aqua', '#00ffff'], ['yellowgreen', '#9acd32']]) {
    assert.equal(parseColor(name), hex, name);
  }
  assert.equal(parseColor('NaVy'), '#000080', 'case-insensitive');
});

test('hex, rgb() and rgba() in every syntax', () => {
  const cases = [
    ['#abc', '#aabbcc'], ['#ABCD', '#aabbccdd'], ['#a1b2c3', '#a1b2c3'], ['#a1b2c380', '#a1b2c380'], ['#a1b2c3ff', '#a1b2c3'],
    ['rgb(255, 0, 0)', '#ff0000'], ['rgb(100%, 50%, 0%)', '#ff8000'], ['rgba(0, 0, 255, 0.5)', '#0000ff80'],
    ['rgb(0 128 0)', '#008000'], ['rgb(0 128 0 / 50%)', '#00800080'], ['rgba(0 0 0 / 0)', 'none'], ['rgb(300, -5, 12.6)', '#ff000d'],
    ['transparent', 'none'], ['none', 'none'],
  ];
  for (const [text, want] of cases) assert.equal(parseColor(text), want, text);
});

test('hsl() and hsla(): hue units, percentages, alpha (CSS Color 4 section 7)', () => {
  const cases = [
    ['hsl(0, 100%, 50%)', '#ff0000'], ['hsl(120, 100%, 25%)', '#008000'], ['hsl(240 100% 50%)', '#0000ff'],
    ['hsl(0.5turn, 100%, 50%)', '#00ffff'], ['hsl(3.14159265rad, 100%, 50%)', '#00ffff'], ['hsl(200grad, 100%, 50%)', '#00ffff'],
    ['hsl(-120, 100%, 50%)', '#0000ff'], ['hsla(60, 100%, 50%, 0.25)', '#ffff0040'], ['hsl(0 0% 100% / 1)', '#ffffff'],
    ['hsl(28, 90%, 55%)', '#f48525'], ['hsl(200, 70%, 40%)', '#1f7ead'],
  ];
  for (const [text, want] of cases) assert.equal(parseColor(text), want, text);
});

test('currentColor is the colour passed in; unknown words are not colours', () => {
  assert.equal(parseColor('currentColor', '#123456'), '#123456');
  for (const bad of ['constructor', '__proto__', 'toString', 'hasOwnProperty', 'bluish', '#12', '#12345', 'rgb(1,2)', 'rgb(1 2 3 4)', 'hsl(10, 20%)', 'rgb(a, b, c)', '']) {
    assert.equal(parseColor(bad), undefined, JSON.stringify(bad));
  }
});

test('fill="constructor" or "__proto__" is an unreadable paint (the parent\'s stands), never Object.prototype', () => {
  assert.equal(parsePaint('constructor', '#000000'), null);
  assert.equal(parsePaint('__proto__', '#000000'), null);
  const s = computeStyle(specifiedValues(el('path', { fill: 'constructor', stroke: '__proto__' }), EMPTY_SHEET), INITIAL, 100);
  assert.deepEqual(s.fill, INITIAL.fill);
  assert.deepEqual(s.stroke, INITIAL.stroke);
  assert.equal(Object.prototype.constructor, Object);
});

test('declarations: !important, comments, unknown text', () => {
  assert.deepEqual(parseDeclarations('fill: red; /* x */ stroke:blue !important;;bad; width'), [
    { prop: 'fill', value: 'red', important: false }, { prop: 'stroke', value: 'blue', important: true },
  ]);
});

test('specificity: ids 1,0,0 over classes 0,1,0 over types 0,0,1; compounds add up', () => {
  const s = (t) => parseSelector(t).specificity;
  assert.ok(s('#a') > s('.a.b.c'));
  assert.ok(s('.a') > s('g path circle'));
  assert.equal(s('path.a.b'), 201);
  assert.equal(s('g > path#x'), 10002);
  assert.equal(s('*'), 0);
  assert.equal(parseSelector('path[fill]'), null, 'attribute selectors are not read');
  assert.equal(parseSelector('a:hover'), null);
});

test('precedence: presentation attribute < sheet (by specificity, then order) < style="" < !important', () => {
  const sheet = parseStyleSheet(`
    path { fill: red; stroke: red }
    .k { fill: green }
    path { stroke: blue }
    #p { stroke-width: 3 }
    .k { stroke-width: 4 }
    circle, .k { opacity: 0.5 }
    path { fill-opacity: 0.2 !important }
    @media print { path { fill: black } }
  `);
  const p = el('path', { id: 'p', class: 'x k', fill: 'yellow', 'stroke-width': '9', style: 'opacity: 0.7; fill-opacity: 0.9' });
  const v = specifiedValues(p, sheet);
  assert.equal(v.get('fill'), 'green', 'a class rule beats a type rule and the attribute');
  assert.equal(v.get('stroke'), 'blue', 'the later of two equal rules');
  assert.equal(v.get('stroke-width'), '3', 'the id rule beats a later class rule');
  assert.equal(v.get('opacity'), '0.7', 'style="" beats the sheet');
  assert.equal(v.get('fill-opacity'), '0.2', 'a sheet !important beats style=""');
  assert.equal(sheet.skipped, 1, 'the @media block is counted as skipped');
  const q = el('path', { style: 'fill-opacity: 0.4 !important' });
  assert.equal(specifiedValues(q, sheet).get('fill-opacity'), '0.4', 'style="" !important beats the sheet\'s');
});

test('descendant and child combinators match up the tree', () => {
  const sheet = parseStyleSheet('g.layer path { fill: blue } svg > path { stroke: red } g circle { fill: green }');
  const svg = el('svg');
  const g = el('g', { class: 'layer' }, svg);
  const inner = el('g', {}, g);
  const deep = el('path', {}, inner);
  const top = el('path', {}, svg);
  assert.equal(specifiedValues(deep, sheet).get('fill'), 'blue');
  assert.equal(specifiedValues(deep, sheet).get('stroke'), undefined, 'not a child of svg');
  assert.equal(specifiedValues(top, sheet).get('stroke'), 'red');
  assert.equal(specifiedValues(top, sheet).get('fill'), undefined);
});

test('inheritance: inherited properties pass down, opacity and display do not, "inherit" takes the parent\'s', () => {
  const parent = computeStyle(new Map([['fill', 'navy'], ['stroke-width', '3'], ['opacity', '0.5'], ['display', 'none'], ['stroke-linecap', 'round'], ['visibility', 'hidden']]), INITIAL, 100);
  const child = computeStyle(new Map([['stroke', 'inherit'], ['visibility', 'visible']]), parent, 100);
  assert.deepEqual(child.fill, { kind: 'color', color: '#000080' });
  assert.equal(child.strokeWidth, 3);
  assert.equal(child.linecap, 'round');
  assert.equal(child.opacity, 1);
  assert.equal(child.display, 'inline');
  assert.equal(child.visibility, 'visible', 'a child may be visible inside a hidden group');
  assert.equal(computeStyle(new Map(), parent, 100).visibility, 'hidden');
});

test('currentColor stays a keyword and takes the colour of the element that paints', () => {
  const g = computeStyle(new Map([['fill', 'currentColor'], ['color', 'red']]), INITIAL, 100);
  const path = computeStyle(new Map([['color', 'hsl(240, 100%, 50%)']]), g, 100);
  assert.equal(path.fill.kind, 'current');
  assert.equal(path.color, '#0000ff');
});

test('paint values: url() with fallback, lengths with units and percentages, dash lists', () => {
  assert.deepEqual(parsePaint('url(#g) red', '#000000'), { kind: 'url', id: 'g', fallback: { kind: 'color', color: '#ff0000' } });
  assert.deepEqual(parsePaint("url('#g')", '#000000'), { kind: 'url', id: 'g', fallback: null });
  assert.deepEqual(parsePaint('url(http://example.com/x.svg#g)', '#000000'), { kind: 'url', id: null, fallback: null });
  const s = computeStyle(new Map([['stroke-width', '10%'], ['stroke-dasharray', '1mm, 2 3'], ['stroke-dashoffset', '1in']]), INITIAL, 50);
  assert.equal(s.strokeWidth, 5);
  assert.deepEqual(s.dash.map((d) => +d.toFixed(9)), [+(96 / 25.4).toFixed(9), 2, 3]);
  assert.equal(s.dashOffset, 96);
  assert.equal(computeStyle(new Map([['stroke-dasharray', '4 -1']]), INITIAL, 50).dash, null, 'a negative entry draws solid');
  assert.equal(computeStyle(new Map([['stroke-dasharray', '0 0']]), INITIAL, 50).dash, null, 'all zero draws solid');
});

// Issue 20.1: selector matching without recursion or backtracking blow-up. 12,000 descendant
// parts overflowed the call stack; 12 parts over 60 levels that fail at the top took
// C(60, 12) ~ 1.4e12 tries.
test('a selector of 12,000 parts matches a chain of 12,000 elements; a failing long selector ends', async () => {
  const { matches } = await import('../../../src/editor/svg/css.js');
  let at = el('svg');
  for (let i = 0; i < 12_000; i++) at = el('g', {}, at);
  const leaf = el('path', {}, at);
  assert.equal(matches(leaf, parseSelector(`${'g '.repeat(12_000)}path`)), true);
  assert.equal(matches(leaf, parseSelector(`${'g '.repeat(12_001)}path`)), false, 'one part more than there are groups');
  let short = el('svg');
  for (let i = 0; i < 60; i++) short = el('g', {}, short);
  assert.equal(matches(el('path', {}, short), parseSelector(`rect ${'g '.repeat(12)}path`)), false);
  assert.equal(matches(el('path', {}, short), parseSelector(`svg > g ${'g '.repeat(12)}path`)), true);
  assert.equal(matches(el('path', {}, short), parseSelector(`svg > g > path`)), false);
});

test('selector matching agrees with a plain recursive matcher on 3,000 random chains and selectors', async () => {
  const { matches } = await import('../../../src/editor/svg/css.js');
  let seed = 7;
  const rnd = (n) => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed % n; };
  // Reference: every way of placing the compounds (selector parts given subject first).
  const ref = (e, parts, i) => {
    if (i >= parts.length) return true;
    if (parts[i] === '>') return !!e.parentElement && e.parentElement.localName === parts[i + 1].tag && ref(e.parentElement, parts, i + 2);
    for (let up = e.parentElement; up; up = up.parentElement) if (up.localName === parts[i + 1].tag && ref(up, parts, i + 2)) return true;
    return false;
  };
  for (let t = 0; t < 3000; t++) {
    let at = el('svg');
    const depth = 1 + rnd(8);
    for (let i = 0; i < depth; i++) at = el('ab'[rnd(2)], {}, at);
    const words = Array.from({ length: 1 + rnd(4) }, () => ['a', 'b', 'svg'][rnd(3)]);
    const text = words.map((w, i) => (i ? (rnd(2) ? ' > ' : ' ') : '') + w).join('');
    const sel = parseSelector(text);
    const leafTag = words[words.length - 1];
    const leaf = el(leafTag, {}, at);
    assert.equal(matches(leaf, sel), ref(leaf, sel.parts, 1), text);
  }
});
