// The document's name (issue 15, defect 16): an optional top-level `name` (docs/format.md), shown
// in the title bar and the toolbar, set from the file or example a document was opened from, and
// what every export is named after (editor/files-plan.js, exportFileName). A document without one
// is "drawing" to every reader of it. Pure.
import { LIMITS } from '../limits.js';
import { fail } from './readers.js';

/** What an unnamed document is called. */
export const UNNAMED = 'drawing';

/** A name as stored: control characters become spaces, the ends are trimmed; '' means none. */
export const normalName = (s) => String(s).replace(/[\u0000-\u001f\u007f]+/g, ' ').trim();

/** restore()'s reader of `name`: undefined (none) or a normal name; throws DocumentError. */
export function readDocumentName(v) {
  if (v === undefined || v === null) return undefined;
  if (typeof v !== 'string') fail('name', 'expected a string');
  const s = normalName(v);
  if (s.length > LIMITS.maxNameLength) fail('name', `longer than ${LIMITS.maxNameLength} characters`);
  return s || undefined;
}

/** The name a document is known by: its own, else "drawing". */
export const documentName = (doc) => doc?.name || UNNAMED;

/** `doc` with `name` if it has no name of its own (an opened file's, an example's). */
export const namedIfUnnamed = (doc, name) => (doc.name || !name ? doc : setDocumentName(doc, name));

/**
 * The document renamed (one undo step for the caller). An empty name (after trimming) removes the
 * name; a name over the limit is a RangeError that says so. The same name gives back `doc`.
 */
export function setDocumentName(doc, name) {
  const s = normalName(name ?? '');
  if (s.length > LIMITS.maxNameLength) throw new RangeError(`a name has at most ${LIMITS.maxNameLength} characters`);
  if ((doc.name ?? '') === s) return doc;
  const { format, version, name: _old, ...rest } = doc;
  return s ? { format, version, name: s, ...rest } : { format, version, ...rest };
}
