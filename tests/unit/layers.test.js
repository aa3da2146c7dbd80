// The layering of src/ is what docs/architecture.md's table says (issue 19, section 1): every
// import between layers is one the table allows, every import resolves to a file, no two files
// import each other round a cycle. The parser and the cycle finder are checked on small cases
// first, so a parser that found nothing could not pass.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { importGraph, importsOf, cyclesOf, allowedLayers, layerEdges, layerOf } from '../../scripts/imports.js';

const root = fileURLToPath(new URL('../..', import.meta.url));
const graph = importGraph(root);
const allowed = allowedLayers(readFileSync(`${root}/docs/architecture.md`, 'utf8'));

test('importsOf reads static, re-export and dynamic imports, and skips comments', () => {
  const text = [
    "// import { no } from './comment.js';",
    '/* export * from "./block.js"; */',
    "import { a,\n  b } from './a.js';",
    "import c from \"../c.js\"; import * as d from './d.js';",
    "import './side-effect.js';",
    "export { e } from './e.js';",
    "export * from './f.js';",
    "const url = 'http://x/y'; const g = await import('./g.js');",
    "const s = 'import { fake } from \\'./in-string.js\\'';",
  ].join('\n');
  assert.deepEqual(importsOf(text).sort(), ['../c.js', './a.js', './d.js', './e.js', './f.js', './g.js', './side-effect.js'].sort());
});

test('cyclesOf finds a cycle of three files and nothing in a chain', () => {
  const g = (pairs) => new Map(Object.entries(pairs).map(([f, ts]) => [f, ts.map((target) => ({ target }))]));
  assert.deepEqual(cyclesOf(g({ a: ['b'], b: ['c'], c: ['a'], d: ['a'] })), [['a', 'b', 'c']]);
  assert.deepEqual(cyclesOf(g({ a: ['b'], b: ['c'], c: [] })), []);
});

test('the table names every layer of src/, and each may import only layers that exist', () => {
  const layers = new Set([...graph.keys()].map(layerOf));
  assert.deepEqual([...layers].sort(), [...allowed.keys()].sort());
  for (const [layer, targets] of allowed) for (const t of targets) assert.ok(allowed.has(t), `${layer} may import ${t}, which is not a layer`);
  assert.equal(allowed.get('splines').size, 0, 'the spline core imports nothing');
  assert.ok(!allowed.get('anim').has('editor'), 'the runtime never imports the studio');
});

test('every import in src/ resolves to a file of src/', () => {
  const missing = [];
  for (const [file, edges] of graph) for (const { spec, target } of edges) {
    if (!target.startsWith('src/') || !existsSync(`${root}/${target}`)) missing.push(`${file}: ${spec}`);
  }
  assert.deepEqual(missing, []);
  assert.ok([...graph.values()].flat().length > 400, 'the parser found the imports');
});

test('every import between layers is allowed by docs/architecture.md', () => {
  const edges = layerEdges(graph, allowed);
  assert.ok(edges.some((e) => e.from === 'editor' && e.to === 'anim'), 'cross-layer edges are seen');
  assert.deepEqual(edges.filter((e) => !e.allowed).map((e) => `${e.file} -> ${e.target}`), []);
});

test('no import cycle between files of src/', () => {
  assert.deepEqual(cyclesOf(graph), []);
});
