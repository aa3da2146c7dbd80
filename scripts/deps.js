// `npm run deps`: the import graph of src/ by layer (a folder under src/, or a module at its top),
// with the number of imports on each edge, the edges docs/architecture.md's table does not allow,
// and the import cycles between files. Exits 1 when there is a disallowed edge or a cycle.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { importGraph, cyclesOf, allowedLayers, layerEdges } from './imports.js';

const root = fileURLToPath(new URL('..', import.meta.url));
const graph = importGraph(root);
const allowed = allowedLayers(readFileSync(`${root}/docs/architecture.md`, 'utf8'));
const edges = layerEdges(graph, allowed);
const counts = new Map();
for (const e of edges) { const k = `${e.from} -> ${e.to}`; counts.set(k, (counts.get(k) ?? 0) + 1); }
const files = new Map();
for (const f of graph.keys()) { const l = f.split('/')[1]; files.set(l, (files.get(l) ?? 0) + 1); }
console.log('Layers (files):');
for (const [l, n] of [...files].sort()) console.log(`  ${l.padEnd(10)} ${String(n).padStart(3)}   may import: ${[...(allowed.get(l) ?? [])].join(', ') || '(nothing)'}`);
console.log('\nImports between layers:');
for (const [k, n] of [...counts].sort()) console.log(`  ${k.padEnd(24)} ${String(n).padStart(4)}`);
const bad = edges.filter((e) => !e.allowed);
console.log(bad.length ? `\nNot allowed by docs/architecture.md (${bad.length}):` : '\nEvery edge is allowed by docs/architecture.md.');
for (const e of bad) console.log(`  ${e.file} -> ${e.target}`);
const cycles = cyclesOf(graph);
console.log(cycles.length ? `\nCycles (${cycles.length}):` : 'No import cycles between files.');
for (const c of cycles) console.log(`  ${c.join(' <-> ')}`);
process.exit(bad.length || cycles.length ? 1 : 0);
