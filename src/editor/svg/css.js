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

function matchFrom(el, p, i) {
  if (i >= p.length) return true;
  const comb = p[i], c = p[i + 1];
  if (comb === '>') {
    const up = el.parentElement;
    return !!up && matchesCompound(up, c) && matchFrom(up, p, i + 2);
  }
  for (let up = el.parentElement; up; up = up.parentElement) {
    if (matchesCompound(up, c) && matchFrom(up, p, i + 2)) return true;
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
