// The reference image (docs/format.md "Reference image") as commands doc -> doc. Every result
// passes through restore()'s own check of the field, so a bad value (a non-image URL, a size of 0,
// an opacity of 2, an image over LIMITS.maxReferenceChars) throws the DocumentError restore()
// would, naming the path, and the input document is never changed.
import { restore, FORMAT, VERSION } from './restore.js';

const FIELDS = ['src', 'x', 'y', 'width', 'height', 'opacity', 'locked', 'hidden'];

/** The reference `r` in normal form, checked by restore() (throws DocumentError). */
function checked(r) {
  const copy = {};
  for (const f of FIELDS) if (Object.hasOwn(r, f)) copy[f] = r[f];
  return restore({ format: FORMAT, version: VERSION, reference: copy }).reference;
}

/** The document with `reference` as its image (missing fields get their defaults). */
export function setReference(doc, reference) {
  if (reference === null || typeof reference !== 'object') throw new TypeError('setReference: expected an object');
  return { ...doc, reference: checked(reference) };
}

/** The document with some fields of its reference image changed; unchanged when there is none. */
export function updateReference(doc, props) {
  if (!doc.reference) return doc;
  const next = checked({ ...doc.reference, ...Object.fromEntries(FIELDS.filter((f) => f !== 'src' && Object.hasOwn(props, f)).map((f) => [f, props[f]])) });
  if (FIELDS.every((f) => next[f] === doc.reference[f])) return doc;
  return { ...doc, reference: next };
}

/** The document without a reference image (the field absent, as format.md says for none). */
export function removeReference(doc) {
  if (!('reference' in doc)) return doc;
  const { reference, ...rest } = doc;
  return rest;
}

/**
 * Where a new image goes: centred on `centre`, at its natural aspect (naturalWidth x
 * naturalHeight pixels), as large as fits in `fit` (a fraction of the view of `viewWidth` x
 * `viewHeight` document units) but never enlarged past one document unit per pixel.
 */
export function placeReference(naturalWidth, naturalHeight, { centre, viewWidth, viewHeight, fit = 0.8 }) {
  if (!(naturalWidth > 0 && naturalHeight > 0)) throw new RangeError('placeReference: the image has no size');
  const k = Math.min(1, (fit * viewWidth) / naturalWidth, (fit * viewHeight) / naturalHeight);
  const width = naturalWidth * k, height = naturalHeight * k;
  return { x: centre[0] - width / 2, y: centre[1] - height / 2, width, height };
}
