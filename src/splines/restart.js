// Choosing another start key for a morph's end shape (Morph to's numbered markers: the person
// drags marker 1 along the target): the keys of the shape made to start at key i, the same
// outline. Pure.
//   closed outline    its keys rotated (key i first);
//   cut open outline  (a closed outline cut open at its start: the last key doubles the first)
//                     closed again, rotated, and cut open at the new start;
//   open outline      only its ends can start it: i at the far end reverses it.
import { rotate, cutOpen } from './morph.js';
import { reverse } from './edit.js';

/** `curve` (a Bezier curve) started at key i; `cut`: it is a closed outline cut open. */
export function startAt(curve, i, { cut = false } = {}) {
  const n = curve.keys.length;
  if (curve.closed) return rotate(curve, i);
  if (cut && n >= 3) {
    const last = curve.keys[n - 1];
    const ring = { ...curve, closed: true, keys: [{ ...curve.keys[0], in: last.in.slice() }, ...curve.keys.slice(1, n - 1)] };
    return cutOpen(ring, ((i % (n - 1)) + (n - 1)) % (n - 1));
  }
  return i === n - 1 ? reverse(curve) : curve;
}
