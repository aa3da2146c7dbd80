// Importing an SVG file: read (svg/read.js: safe parsing, the CSS cascade, the element walk),
// plan (svg/build.js: curves and nodes, groups kept or flattened), then the commands. Only
// geometry and paint are taken: the parsed document is never inserted into the page, no href is
// followed, no request is made. An SVG written by Spline Studio carries its document in
// <metadata> and reopens as that document. What cannot come in is named in the message.
import { LIMITS } from '../doc/restore.js';
import { appendCurves } from '../doc/commands.js';
import { readSvg, runSliced, SvgError, Cancelled, MAX_SVG_CHARS } from './svg/read.js';
import { planImport } from './svg/build.js';

export { readSvg, SvgError, Cancelled, MAX_SVG_CHARS };
export { parseColor } from './svg/colors.js';
export { parseTransform, multiply } from './svg/geometry.js';
export { transformCurve } from './svg/build.js';

const plural = (n, one, many = `${one}s`) => `${n.toLocaleString('en-US')} ${n === 1 ? one : many}`;

/** How many groups the tree would make into nodes (the import asks only when there are some). */
export function countGroups(root) {
  let n = 0;
  const stack = [...root.children];
  while (stack.length) { const g = stack.pop(); if (g.type === 'group') { n++; stack.push(...g.children); } }
  return n;
}

/** The phrases of the import message for what could not be brought in (kind -> count). */
export function describeWarnings(warnings, stats = null) {
  const w = (k) => warnings.get(k) ?? 0;
  const out = [];
  const grad = w('gradient-fill') + w('gradient-stroke');
  if (grad) out.push(`gradient ${w('gradient-fill') && w('gradient-stroke') ? 'paint' : w('gradient-fill') ? 'fill' : 'stroke'} of ${plural(grad, 'shape')} replaced by its first colour`);
  const pat = w('pattern-fill') + w('pattern-stroke');
  if (pat) out.push(`pattern paint of ${plural(pat, 'shape')} replaced by its fallback colour or none`);
  const miss = w('missingPaint-fill') + w('missingPaint-stroke');
  if (miss) out.push(`${plural(miss, 'paint')} referring to something missing drawn with the fallback or none`);
  const skipped = [['text', 'text element'], ['image', 'image'], ['foreignObject', 'foreignObject element'], ['media', 'video or audio element'], ['animation', 'animation element']];
  for (const [k, label] of skipped) if (w(k)) out.push(`${plural(w(k), label)} skipped`);
  if (w('clipPath')) out.push(`clip path on ${plural(w('clipPath'), 'element')} ignored`);
  if (w('mask')) out.push(`mask on ${plural(w('mask'), 'element')} ignored`);
  if (w('filter')) out.push(`filter on ${plural(w('filter'), 'element')} ignored`);
  if (w('marker')) out.push(`markers of ${plural(w('marker'), 'shape')} skipped`);
  if (w('hidden')) out.push(`${plural(w('hidden'), 'hidden element')} (display: none or visibility: hidden) left out`);
  if (w('externalUse')) out.push(`${plural(w('externalUse'), '<use> of another file', '<use>s of other files')} not followed`);
  if (w('missingUse')) out.push(`${plural(w('missingUse'), '<use>')} of a missing element skipped`);
  if (w('useCycle')) out.push(`${plural(w('useCycle'), '<use>')} that would repeat forever skipped`);
  if (w('cssRule')) out.push(`${plural(w('cssRule'), 'CSS rule')} with selectors or @-rules this import does not read ignored`);
  if (w('deep')) out.push(`elements nested more than 200 deep skipped`);
  if (w('runaway')) out.push('the file expands (through <use>) to more elements than the import reads; the rest was left out');
  if (stats?.blank) out.push(`${plural(stats.blank, 'shape')} that paint nothing (no fill, no stroke) left out`);
  if (stats?.badShapes) out.push(`${plural(stats.badShapes, 'shape')} with unusable geometry skipped`);
  return out;
}

/**
 * Read SVG text and add what it draws to `doc`: resolves to
 *   { kind: 'document', text }                 an SVG written by this app (its embedded document)
 *   { kind: 'curves', doc, ids, nodeIds, message, level }
 * options: mode ('groups' | 'flat'), or chooseMode(groupCount) -> 'groups' | 'flat' | null (null
 * cancels); signal and progress (see runSliced). Throws SvgError (with a message for the person)
 * or Cancelled.
 */
export async function importSvg(text, doc, { mode = null, chooseMode = null, signal = null, progress = null, name = 'the file' } = {}) {
  const room = { curves: Math.max(0, LIMITS.maxCurves - doc.curves.length), nodes: Math.max(0, LIMITS.maxNodes - (doc.scene?.nodes.length ?? 0)) };
  if (!room.curves) throw new SvgError(`the document already holds the most curves it can (${LIMITS.maxCurves.toLocaleString('en-US')})`);
  const read = await readSvg(text, { signal, maxShapes: room.curves, progress: progress && ((n) => progress(`Reading ${name}: ${plural(n, 'element')}…`)) });
  if (read.embedded != null) return { kind: 'document', text: read.embedded };
  const groups = countGroups(read.root);
  let how = mode ?? 'groups';
  if (!mode && chooseMode && groups) {
    how = await chooseMode(groups);
    if (!how) throw new Cancelled();
  }
  const plan = await runSliced(planImport(read.root, { mode: how, room }), { signal, progress: progress && ((n) => progress(`Converting ${name}: ${plural(n, 'curve')}…`)) });
  const { curves, nodes, stats } = plan;
  stats.dropped += read.warnings.get('overflow') ?? 0;
  if (!curves.length) {
    const why = stats.dropped ? `the document already holds the most curves it can (${LIMITS.maxCurves.toLocaleString('en-US')})`
      : stats.pathErrors.length ? `no usable path (${stats.pathErrors[0]})` : 'it has no paths or shapes that draw anything';
    const notes = describeWarnings(read.warnings, stats);
    throw new SvgError(`${why}${notes.length ? `. ${capital(notes.join('; '))}` : ''}`);
  }
  // The command in chunks too (each runs restore() on its curves), so no single task is long.
  const { doc: withCurves, ids } = await runSliced(appendInChunks(doc, curves), { signal, progress: progress && ((n) => progress(`Adding ${plural(n, 'curve')} from ${name}…`)) });
  const nodeIds = [];
  let next = withCurves;
  if (nodes.length) {
    const used = new Set(withCurves.scene.nodes.map((n) => n.id));
    let k = 1;
    const idOf = new Map();
    const made = nodes.map((n) => {
      while (used.has(`n${k}`)) k++;
      const id = `n${k++}`;
      idOf.set(n.key, id);
      nodeIds.push(id);
      return {
        id, name: n.name ?? `Node ${withCurves.scene.nodes.length + nodeIds.length}`, parent: n.parent === null ? null : idOf.get(n.parent),
        hidden: false, shape: { curves: n.curves.map((i) => ids[i]), fillRule: n.fillRule },
        pivot: n.pivot, translate: n.translate, rotate: n.rotate, scale: n.scale, opacity: Math.min(1, Math.max(0, n.opacity)),
      };
    });
    next = { ...withCurves, scene: { ...withCurves.scene, nodes: [...withCurves.scene.nodes, ...made] } };
  }
  const notes = describeWarnings(read.warnings, stats);
  if (stats.pathErrors.length) notes.push(`some path data could not be read (${stats.pathErrors[0]}); the part before the error was kept`);
  let message = `Imported ${plural(stats.shapes, 'shape')} (${plural(curves.length, 'curve')}${nodeIds.length ? `, ${plural(nodeIds.length, 'node')}` : ''}) from ${name}`;
  if (how === 'flat' && groups) message += ', groups flattened';
  message += '.';
  if (stats.dropped) message += ` ${plural(stats.dropped, 'shape')} did not fit and ${stats.dropped === 1 ? 'was' : 'were'} left out: a document holds at most ${LIMITS.maxCurves.toLocaleString('en-US')} curves and ${LIMITS.maxNodes.toLocaleString('en-US')} nodes.`;
  if (notes.length) message += ` ${capital(notes.join('; '))}.`;
  return { kind: 'curves', doc: next, ids, nodeIds, message, level: stats.dropped || notes.length ? 'warn' : 'info', viewport: read.viewport };
}

function* appendInChunks(doc, curves, size = 250) {
  let next = doc;
  const ids = [];
  for (let i = 0; i < curves.length; i += size) {
    const r = appendCurves(next, curves.slice(i, i + size));
    next = r.doc;
    for (const id of r.ids) ids.push(id);
    yield ids.length;
  }
  return { doc: next, ids };
}

const capital = (s) => s.charAt(0).toUpperCase() + s.slice(1);
