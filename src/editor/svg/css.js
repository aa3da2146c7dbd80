// The CSS cascade of an SVG file, enough for what drawing tools write: <style> sheets with type,
// class, id and universal selectors, compounds of them (path.a#b), descendant and child
// combinators and selector lists; declarations with !important; presentation attributes.
// Precedence (CSS Cascade 4, SVG 2 section 6.8): presentation attributes < sheet rules by
// specificity then order < style="" < sheet !important < style="" !important. Rules with
// selectors we do not understand (attribute selectors, pseudo-classes) and @-rules are skipped and
// counted, so the import message can say so. Every table is a Map (no prototype keys).

/** The SVG properties the import reads, and whether each is inherited. */
const PROPERTIES = new Map([
  ['fill', true], ['fill-opacity', true], ['fill-rule', true], ['stroke', true], ['stroke-width', true],
  ['stroke-opacity', true], ['stroke-linecap', true], ['stroke-linejoin', true], ['stroke-dasharray', true],
  ['stroke-dashoffset', true], ['stroke-miterlimit', true], ['color', true], ['visibility', true],
  ['marker-start', true], ['marker-mid', true], ['marker-end', true], ['marker', true],
  ['display', false], ['opacity', false], ['clip-path', false], ['mask', false], ['filter', false],
  ['stop-color', false], ['stop-opacity', false],
]);

const stripComments = (s) => s.replace(/\/\*[\s\S]*?(?:\*\/|$)/g, ' ');

/** [{ prop, value, important }] of a declaration block ("fill: red; stroke: blue !important"). */
export function parseDeclarations(text) {
  const out = [];
  for (const part of stripComments(String(text)).split(';')) {
    const i = part.indexOf(':');
    if (i < 0) continue;
    const prop = part.slice(0, i).trim().toLowerCase();
    let value = part.slice(i + 1).trim();
    let important = false;
    const imp = /!\s*important\s*$/i.exec(value);
    if (imp) { important = true; value = value.slice(0, imp.index).trim(); }
    if (prop && value) out.push({ prop, value, important });
  }
  return out;
}

// A compound selector: { tag, id, classes } (tag null for any element).
function parseCompound(s) {
  const m = /^(\*|[a-zA-Z][\w-]*)?((?:[#.][\w-]+)*)$/.exec(s);
  if (!m || (!m[1] && !m[2])) return null;
  const c = { tag: m[1] && m[1] !== '*' ? m[1] : null, id: null, classes: [] };
  for (const part of m[2].match(/[#.][\w-]+/g) ?? []) {
    if (part[0] === '#') { if (c.id !== null && c.id !== part.slice(1)) return { never: true }; c.id = part.slice(1); } else c.classes.push(part.slice(1));
  }
  return c;
}

/**
 * A selector as [compound, combinator, compound, ...] from the right (the subject first), with its
 * specificity [ids, classes, types] as one number, or null when unsupported.
 */
export function parseSelector(text) {
  const tokens = text.trim().replace(/\s*>\s*/g, ' > ').split(/\s+/).filter(Boolean);
  if (!tokens.length) return null;
  const parts = [];
  let spec = 0;
  let expectCompound = true;
  for (const t of tokens) {
    if (t === '>') { if (expectCompound || !parts.length) return null; parts.push('>'); expectCompound = true; continue; }
    if (!expectCompound) parts.push(' ');
    const c = parseCompound(t);
    if (!c) return null;
    if (!c.never) spec += (c.id ? 10000 : 0) + c.classes.length * 100 + (c.tag ? 1 : 0);
    parts.push(c);
    expectCompound = false;
  }
  if (expectCompound) return null;
  return { parts: parts.reverse(), specificity: spec };
}

function matchesCompound(el, c) {
  if (c.never) return false;
  if (c.tag && el.localName !== c.tag) return false;
  if (c.id && el.getAttribute('id') !== c.id) return false;
  if (c.classes.length) {
    const have = classesOf(el);
    for (const k of c.classes) if (!have.includes(k)) return false;
  }
  return true;
}

const classesOf = (el) => (el.getAttribute('class') || '').split(/\s+/).filter(Boolean);

export function matches(el, selector) {
  const p = selector.parts;
  if (!matchesCompound(el, p[0])) return false;
  return matchFrom(el, p, 1);
}

// Whether the rest of the selector, from part i on, matches the ancestors of `el`: a state is
// (element, part); a stack of frames replaces recursion (a selector of 12,000 parts overflowed),
// and failed states are remembered. When a state before a descendant combinator fails, its
// element's farther ancestors cannot succeed either (their ancestors are a subset), so the search
// stops there, as browsers' matchers do: a selector of descendant parts costs one walk up, not
// the exponential backtracking (12 parts over 60 levels: C(60, 12) tries).
function matchFrom(el, p, i) {
  const failed = new Map();
  const hasFailed = (e, j) => failed.get(e)?.has(j) ?? false;
  const fail = (e, j) => { let s = failed.get(e); if (!s) failed.set(e, (s = new Set())); s.add(j); };
  if (i >= p.length) return true;
  const frames = [{ el, at: i, up: el.parentElement, done: false }];
  let childFailed = false;
  while (frames.length) {
    const f = frames[frames.length - 1], next = f.at + 2;
    let give = childFailed && p[next] === ' '; // the nearer candidate failed before a descendant part
    childFailed = false;
    while (!give) {
      // The next candidate ancestor: the parent only for '>', else the nearest not yet tried.
      let cand = null;
      if (p[f.at] === '>') { if (!f.done) { f.done = true; cand = f.up && matchesCompound(f.up, p[f.at + 1]) ? f.up : null; } }
      else {
        while (f.up && !matchesCompound(f.up, p[f.at + 1])) f.up = f.up.parentElement;
        cand = f.up;
        if (cand) f.up = cand.parentElement;
      }
      if (!cand) break;
      if (next >= p.length) return true;
      if (hasFailed(cand, next)) { if (p[next] === ' ') give = true; continue; }
      frames.push({ el: cand, at: next, up: cand.parentElement, done: false });
      break;
    }
    if (frames[frames.length - 1] !== f) continue; // a child to try first
    fail(f.el, f.at);
    frames.pop();
    childFailed = true;
  }
  return false;
}

/**
 * A style sheet from the text of <style> elements: { rules, skipped }. Rules are indexed by
 * the subject's id, class and tag so that 10,000 elements do not each try every rule.
 */
export function parseStyleSheet(text) {
  const src = stripComments(String(text));
  const rules = [];
  let skipped = 0, order = 0, i = 0;
  while (i < src.length) {
    const open = src.indexOf('{', i);
    if (open < 0) break;
    const prelude = src.slice(i, open).trim();
    // The matching close brace (an @media block holds nested blocks).
    let depth = 1, j = open + 1;
    while (j < src.length && depth) { if (src[j] === '{') depth++; else if (src[j] === '}') depth--; j++; }
    const body = src.slice(open + 1, depth ? j : j - 1);
    i = j;
    if (prelude.startsWith('@') || prelude.includes('@')) { skipped++; continue; }
    const decls = parseDeclarations(body).filter((d) => PROPERTIES.has(d.prop));
    for (const sel of prelude.split(',')) {
      const s = parseSelector(sel);
      if (!s) { skipped++; continue; }
      rules.push({ ...s, decls, order: order++ });
    }
  }
  return indexRules(rules, skipped);
}

function indexRules(rules, skipped) {
  const byId = new Map(), byClass = new Map(), byTag = new Map(), any = [];
  const put = (map, key, r) => { let list = map.get(key); if (!list) map.set(key, list = []); list.push(r); };
  for (const r of rules) {
    const c = r.parts[0];
    if (c.id) put(byId, c.id, r);
    else if (c.classes.length) put(byClass, c.classes[0], r);
    else if (c.tag) put(byTag, c.tag, r);
    else any.push(r);
  }
  return { rules, skipped, byId, byClass, byTag, any };
}

export const EMPTY_SHEET = indexRules([], 0);

/** The rules of `sheet` that match `el`, in cascade order (specificity, then source order). */
function matchingRules(sheet, el) {
  if (!sheet.rules.length) return [];
  const found = [];
  const tryAll = (list) => { if (list) for (const r of list) if (matches(el, r)) found.push(r); };
  const id = el.getAttribute('id');
  if (id) tryAll(sheet.byId.get(id));
  for (const k of new Set(classesOf(el))) tryAll(sheet.byClass.get(k));
  tryAll(sheet.byTag.get(el.localName));
  tryAll(sheet.any);
  return found.sort((a, b) => a.specificity - b.specificity || a.order - b.order);
}

/**
 * The specified values of `el` (Map prop -> value text) from its presentation attributes, the
 * sheet and its style attribute, in CSS precedence. Only PROPERTIES are kept.
 */
export function specifiedValues(el, sheet) {
  const out = new Map();
  let style = null;
  // Attribute names as strings (no Attr objects: 10,000 elements make that the hot spot).
  for (const name of el.getAttributeNames()) {
    if (name === 'style') style = el.getAttribute(name);
    else if (PROPERTIES.has(name)) { const v = el.getAttribute(name).trim(); if (v) out.set(name, v); }
  }
  const rules = matchingRules(sheet, el);
  if (!style && !rules.length) return out;
  const inline = style ? parseDeclarations(style).filter((d) => PROPERTIES.has(d.prop)) : [];
  for (const r of rules) for (const d of r.decls) if (!d.important) out.set(d.prop, d.value);
  for (const d of inline) if (!d.important) out.set(d.prop, d.value);
  for (const r of rules) for (const d of r.decls) if (d.important) out.set(d.prop, d.value);
  for (const d of inline) if (d.important) out.set(d.prop, d.value);
  if (out.has('marker')) {
    const m = out.get('marker');
    for (const k of ['marker-start', 'marker-mid', 'marker-end']) if (!out.has(k)) out.set(k, m);
  }
  return out;
}
