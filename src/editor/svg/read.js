// Reading SVG text safely: refused at once when too large or when it declares XML entities
// (an entity "billion laughs" expands 130 KB into gigabytes inside the parser), parsed by
// DOMParser into an inert document that is never put in the page (no script runs, nothing is
// fetched), malformed XML reported by line and column. The element walk runs in slices of about
// 16 ms with the event loop free in between, so a 10,000-path file never freezes the page, and
// can be cancelled.
import { parseStyleSheet, EMPTY_SHEET } from './css.js';
import { walkSvg, SVG_NS } from './walk.js';

/** The largest SVG text the import reads (characters; UTF-16 code units). */
export const MAX_SVG_CHARS = 16 * 1024 * 1024;

export class SvgError extends Error {}
export class Cancelled extends Error { constructor() { super('cancelled'); this.cancelled = true; } }

/**
 * Checks that need no parser: size, and entity declarations in a DOCTYPE. Throws SvgError.
 */
export function precheck(text) {
  if (text.length > MAX_SVG_CHARS) throw new SvgError(`it is larger than the SVG limit of ${MAX_SVG_CHARS / 1048576} MiB`);
  // The prolog ends where the root element starts; a DOCTYPE can only stand before it.
  const doctype = /<!DOCTYPE/i.exec(text);
  if (doctype && /<!ENTITY/i.test(text.slice(doctype.index))) {
    throw new SvgError('it declares XML entities (<!ENTITY> in its DOCTYPE), which can expand to gigabytes; such files are refused. Remove the DOCTYPE and try again');
  }
}

/** A parser error as "line 3, column 14" plus the text there, never the parser's own words. */
export function describeXmlError(message, text) {
  const m = /line\s+(\d+)\D+?column\s+(\d+)/i.exec(message) ?? /(\d+):(\d+)/.exec(message);
  if (!m) return 'it is not well-formed XML';
  const line = +m[1], col = +m[2];
  const src = text.split('\n', line)[line - 1] ?? '';
  const near = src.slice(Math.max(0, col - 25), col + 15).replace(/\s+/g, ' ').trim();
  return `it is not well-formed XML: the error is at line ${line}, column ${col}${near ? ` (near "${near}")` : ''}`;
}

/** DOMParser, with a message instead of an error document. */
export function parseXml(text) {
  precheck(text);
  let dom = parse(text);
  let root = dom.documentElement;
  // Inline SVG copied out of an HTML page has no xmlns (HTML implies it): read it as SVG.
  if (root.localName === 'svg' && root.namespaceURI === null && !root.hasAttribute('xmlns')) {
    dom = parse(text.replace(/<svg\b/, `<svg xmlns="${SVG_NS}"`));
    root = dom.documentElement;
  }
  if (root.localName !== 'svg') throw new SvgError(`it is not an SVG file (its root element is <${root.localName.slice(0, 40)}>)`);
  if (root.namespaceURI !== SVG_NS) throw new SvgError('its <svg> element is not in the SVG namespace (xmlns="http://www.w3.org/2000/svg"), so browsers do not draw it as SVG');
  return dom;
}

function parse(text) {
  const dom = new DOMParser().parseFromString(text, 'image/svg+xml');
  const err = dom.getElementsByTagName('parsererror')[0];
  if (err) throw new SvgError(describeXmlError(err.textContent, text));
  return dom;
}

/** The text of a Spline Studio document embedded in an SVG this app wrote, or null. */
function embeddedDocument(dom) {
  const meta = [...dom.getElementsByTagName('metadata')].find((m) => m.getAttribute('data-format') === 'spline-studio' || m.getAttribute('id') === 'spline-studio');
  return meta ? meta.textContent : null;
}

export function styleSheetOf(dom) {
  const css = [...dom.getElementsByTagNameNS(SVG_NS, 'style')]
    .filter((s) => !s.getAttribute('type') || /^text\/css$/i.test(s.getAttribute('type').trim()))
    .map((s) => s.textContent).join('\n');
  return css.trim() ? parseStyleSheet(css) : EMPTY_SHEET;
}

const yieldToEventLoop = () => new Promise((resolve) => {
  if (typeof MessageChannel === 'function') { const ch = new MessageChannel(); ch.port1.onmessage = () => { ch.port1.close(); resolve(); }; ch.port2.postMessage(0); } else setTimeout(resolve, 0);
});
const now = () => (typeof performance === 'object' ? performance.now() : Date.now());

/**
 * Run a generator to its end in slices of `budget` ms, yielding to the event loop in between;
 * `progress(value)` after each slice; throws Cancelled when `signal` is aborted.
 */
export async function runSliced(gen, { signal = null, progress = null, budget = 16 } = {}) {
  for (;;) {
    const start = now();
    let step;
    do { step = gen.next(); } while (!step.done && now() - start < budget);
    if (step.done) return step.value;
    progress?.(step.value);
    await yieldToEventLoop();
    if (signal?.aborted) { gen.return?.(); throw new Cancelled(); }
  }
}

/**
 * SVG text -> { embedded, root, warnings, viewport }: `embedded` the JSON text of a document this
 * app wrote (then nothing else is read), else the tree of walk.js. Throws SvgError or Cancelled.
 */
export async function readSvg(text, options = {}) {
  const dom = parseXml(text);
  const embedded = embeddedDocument(dom);
  if (embedded != null) return { embedded, root: null, warnings: new Map(), viewport: null };
  const sheet = styleSheetOf(dom);
  const out = await runSliced(walkSvg(dom, sheet, { maxShapes: options.maxShapes }), options);
  if (sheet.skipped) out.warnings.set('cssRule', sheet.skipped);
  return { embedded: null, ...out };
}
