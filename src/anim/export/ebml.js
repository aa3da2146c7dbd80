// EBML (RFC 8794), the binary XML of Matroska and WebM: an element is its ID (1 to 4 bytes, the
// length marker kept), its data size as a variable-length integer (a vint: the count of leading
// zero bits plus one is its length in bytes, 7 bits of value per byte; all value bits set means
// "unknown", so never written), then the data. Unsigned integers are big-endian in as few bytes
// as hold them, floats are IEEE 754 big-endian (8 bytes here), strings UTF-8.
// Elements are plain objects, so that sizes are computed before anything is written and large
// payloads (encoded frames) are never copied: { id, data: Uint8Array } | { id, parts: [Uint8Array] }
// (data in pieces, e.g. a SimpleBlock's header and its frame) | { id, children: [el] }; an element
// may carry sizeWidth to write its size vint in that many bytes.
//   encodeChunks(el) -> [Uint8Array]   sizeOf(el) -> bytes   readElements(bytes, start, end)

const encoder = new TextEncoder();

/** The bytes of an element ID (its marker bits included, as the specifications list them). */
export function idBytes(id) {
  const out = [];
  for (let v = id; v > 0; v = Math.floor(v / 256)) out.unshift(v & 0xff);
  return Uint8Array.from(out);
}

/** A data size as a vint of `width` bytes (the shortest that holds it when width is absent). */
export function vint(value, width = 0) {
  if (!Number.isSafeInteger(value) || value < 0) throw new Error(`bad EBML size ${value}`);
  let len = 1;
  while (value >= 2 ** (7 * len) - 1) len++;
  if (width) {
    if (width < len) throw new Error(`${value} does not fit a ${width}-byte vint`);
    len = width;
  }
  if (len > 8) throw new Error(`EBML size ${value} is too large`);
  const out = new Uint8Array(len);
  let v = value;
  for (let i = len - 1; i >= 0; i--) { out[i] = v % 256; v = Math.floor(v / 256); }
  out[0] |= 0x80 >> (len - 1);
  return out;
}

/** An unsigned integer element; `width` fixes its byte count (used where a later patch must fit). */
export function uint(id, value, width = 0) {
  if (!Number.isSafeInteger(value) || value < 0) throw new Error(`bad EBML unsigned integer ${value}`);
  let len = 1;
  while (len < 8 && value >= 2 ** (8 * len)) len++;
  len = Math.max(len, width);
  const data = new Uint8Array(len);
  let v = value;
  for (let i = len - 1; i >= 0; i--) { data[i] = v % 256; v = Math.floor(v / 256); }
  return { id, data };
}

export function float(id, value) {
  const data = new Uint8Array(8);
  new DataView(data.buffer).setFloat64(0, value);
  return { id, data };
}

export const string = (id, text) => ({ id, data: encoder.encode(text) });
export const binary = (id, data) => ({ id, data });
export const parts = (id, pieces) => ({ id, parts: pieces });
export const master = (id, children) => ({ id, children });

// Sizes are remembered per element object (elements are not changed once built).
const sizes = new WeakMap();
function dataSize(el) {
  let n = sizes.get(el);
  if (n !== undefined) return n;
  if (el.children) n = el.children.reduce((s, c) => s + sizeOf(c), 0);
  else if (el.parts) n = el.parts.reduce((s, d) => s + d.length, 0);
  else n = el.data.length;
  sizes.set(el, n);
  return n;
}

/** The encoded size of an element: ID, size vint and data. */
export function sizeOf(el) {
  const n = dataSize(el);
  return idBytes(el.id).length + vint(n, el.sizeWidth).length + n;
}

/** The encoded bytes of an element, as chunks (payloads by reference). */
export function encodeChunks(el, out = []) {
  out.push(idBytes(el.id), vint(dataSize(el), el.sizeWidth));
  if (el.children) for (const c of el.children) encodeChunks(c, out);
  else if (el.parts) for (const d of el.parts) { if (d.length) out.push(d); }
  else if (el.data.length) out.push(el.data);
  return out;
}

/** Concatenate chunks into one array (for small elements and for tests). */
export function concat(chunks) {
  const out = new Uint8Array(chunks.reduce((s, c) => s + c.length, 0));
  let p = 0;
  for (const c of chunks) { out.set(c, p); p += c.length; }
  return out;
}

// --- reading ------------------------------------------------------------------------------------

/** A vint at `pos`: { value, length }; `keepMarker` reads an element ID (marker bits kept). */
export function readVint(bytes, pos, keepMarker = false) {
  const first = bytes[pos];
  if (first === undefined) throw new Error(`EBML: the data ends at byte ${pos}`);
  let len = 1;
  while (len <= 8 && !(first & (0x80 >> (len - 1)))) len++;
  if (len > 8) throw new Error(`EBML: no vint marker at byte ${pos}`);
  if (pos + len > bytes.length) throw new Error(`EBML: the data ends inside the vint at byte ${pos}`);
  let value = keepMarker ? first : first & (0xff >> len);
  let allOnes = value === (0xff >> len);
  for (let i = 1; i < len; i++) { value = value * 256 + bytes[pos + i]; allOnes &&= bytes[pos + i] === 0xff; }
  return { value, length: len, unknown: !keepMarker && allOnes };
}

/** The elements directly inside bytes[start, end): [{ id, start, dataStart, end }]; throws on a bad size. */
export function readElements(bytes, start = 0, end = bytes.length) {
  const out = [];
  let p = start;
  while (p < end) {
    const id = readVint(bytes, p, true);
    const size = readVint(bytes, p + id.length);
    if (size.unknown) throw new Error(`EBML: element 0x${id.value.toString(16)} at byte ${p} has an unknown size`);
    const dataStart = p + id.length + size.length, stop = dataStart + size.value;
    if (stop > end) throw new Error(`EBML: element 0x${id.value.toString(16)} at byte ${p} runs past its parent (${stop} > ${end})`);
    out.push({ id: id.value, start: p, dataStart, end: stop });
    p = stop;
  }
  return out;
}

