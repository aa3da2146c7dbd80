// The import graph of src/: every static import / export-from and every import('literal') of each
// module, resolved to files. Comments are skipped (a header may show an import as an example).
// Used by `npm run deps` (scripts/deps.js) and by the layering test (tests/unit/layers.test.js).
//   sourceFiles(root) -> ['src/a.js', ...] (posix paths relative to root, sorted)
//   importsOf(text) -> ['./b.js', ...] (the specifiers as written)
//   importGraph(root) -> Map(file -> [{ spec, target }]) with target a posix path relative to root
//   layerOf(file) -> the layer a file belongs to: its folder under src/ ('splines', 'doc', ...),
//     or the file's own name for a module at src/'s top ('app.js', 'limits.js')
//   cyclesOf(graph) -> [[file, ...]] every strongly connected group of more than one file
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, posix } from 'node:path';

export function sourceFiles(root, dir = 'src') {
  const out = [];
  for (const name of readdirSync(join(root, dir)).sort()) {
    const path = posix.join(dir, name);
    if (statSync(join(root, path)).isDirectory()) out.push(...sourceFiles(root, path));
    else if (name.endsWith('.js')) out.push(path);
  }
  return out;
}

/** The text without comments; strings (and so URLs holding '//') are kept as they are. */
function stripComments(text) {
  let out = '', i = 0;
  while (i < text.length) {
    const c = text[i], d = text[i + 1];
    if (c === '/' && d === '/') { while (i < text.length && text[i] !== '\n') i++; continue; }
    if (c === '/' && d === '*') { const end = text.indexOf('*/', i + 2); i = end < 0 ? text.length : end + 2; continue; }
    if (c === '"' || c === "'" || c === '`') {
      let j = i + 1;
      while (j < text.length && text[j] !== c) { if (text[j] === '\\') j++; if (c !== '`' && text[j] === '\n') break; j++; }
      out += text.slice(i, j + 1); i = j + 1; continue;
    }
    out += c; i++;
  }
  return out;
}

export function importsOf(text) {
  const code = stripComments(text), specs = [];
  const patterns = [
    /(?:^|[;\s])import\s+(?:[\w*{}\s,$]+\s+from\s+)?(['"])([^'"\n]+)\1/g,
    /(?:^|[;\s])export\s+(?:\*(?:\s+as\s+\w+)?|\{[^}]*\})\s*from\s*(['"])([^'"\n]+)\1/g,
    /\bimport\(\s*(['"])([^'"\n]+)\1\s*\)/g,
  ];
  for (const re of patterns) for (const m of code.matchAll(re)) specs.push(m[2]);
  return specs;
}

export function importGraph(root) {
  const graph = new Map();
  for (const file of sourceFiles(root)) {
    const edges = importsOf(readFileSync(join(root, file), 'utf8')).map((spec) => ({
      spec, target: spec.startsWith('.') ? posix.normalize(posix.join(posix.dirname(file), spec)) : spec,
    }));
    graph.set(file, edges);
  }
  return graph;
}

export const layerOf = (file) => file.split('/')[1];

/**
 * The allowed imports between layers, read from the table in docs/architecture.md (between the
 * lines `<!-- layers -->` and `<!-- /layers -->`): Map(layer -> Set(layers it may import)).
 */
export function allowedLayers(markdown) {
  const start = markdown.indexOf('<!-- layers -->'), end = markdown.indexOf('<!-- /layers -->');
  if (start < 0 || end < start) throw new Error('docs/architecture.md has no <!-- layers --> table');
  const rows = new Map();
  for (const line of markdown.slice(start, end).split('\n')) {
    const cells = line.split('|').map((c) => c.trim());
    if (cells.length < 4 || /^-+$/.test(cells[1]) || cells[1] === 'layer') continue;
    const names = (cell) => [...cell.matchAll(/`([^`]+)`/g)].map((m) => m[1]);
    const [layer] = names(cells[1]);
    if (layer) rows.set(layer, new Set(names(cells[2])));
  }
  return rows;
}

/** Every import that crosses layers against the table: [{ file, target, from, to, allowed }]. */
export function layerEdges(graph, allowed) {
  const out = [];
  for (const [file, edges] of graph) for (const { target } of edges) {
    const from = layerOf(file), to = layerOf(target);
    if (from !== to) out.push({ file, target, from, to, allowed: allowed.get(from)?.has(to) ?? false });
  }
  return out;
}

/** Tarjan's strongly connected components, iteratively (no recursion over the graph's depth). */
export function cyclesOf(graph) {
  const index = new Map(), low = new Map(), onStack = new Set(), stack = [], out = [];
  let next = 0;
  for (const start of graph.keys()) {
    if (index.has(start)) continue;
    const work = [[start, 0]];
    index.set(start, next); low.set(start, next); next++; stack.push(start); onStack.add(start);
    while (work.length) {
      const top = work[work.length - 1], [v] = top;
      const edges = (graph.get(v) ?? []).filter((e) => graph.has(e.target));
      if (top[1] < edges.length) {
        const w = edges[top[1]++].target;
        if (!index.has(w)) { index.set(w, next); low.set(w, next); next++; stack.push(w); onStack.add(w); work.push([w, 0]); }
        else if (onStack.has(w)) low.set(v, Math.min(low.get(v), index.get(w)));
        continue;
      }
      work.pop();
      if (work.length) { const u = work[work.length - 1][0]; low.set(u, Math.min(low.get(u), low.get(v))); }
      if (low.get(v) === index.get(v)) {
        const group = [];
        let w;
        do { w = stack.pop(); onStack.delete(w); group.push(w); } while (w !== v);
        if (group.length > 1) out.push(group.sort());
      }
    }
  }
  return out;
}
