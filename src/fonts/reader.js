// A bounds-checked big-endian reader over one font table. Every read past the table's end throws
// `truncated font: <tag> table ends early`, so a damaged file fails with a message, never with a
// garbage value or an endless loop.

export class FontError extends Error {
  constructor(message) { super(message); this.name = 'FontError'; }
}

export const fail = (message) => { throw new FontError(message); };

/** A view of `length` bytes of `bytes` (a Uint8Array) from `offset`, named `tag` in messages. */
export function table(bytes, offset, length, tag) {
  if (offset < 0 || length < 0 || offset + length > bytes.byteLength) fail(`truncated font: ${tag} table ends early`);
  const dv = new DataView(bytes.buffer, bytes.byteOffset + offset, length);
  return new Table(dv, tag);
}

export class Table {
  constructor(dv, tag) { this.dv = dv; this.tag = tag; this.length = dv.byteLength; }
  /** Throws unless bytes [o, o + n) lie in the table. */
  need(o, n) { if (!(o >= 0 && o + n <= this.length)) this.short(); }
  short() { fail(`truncated font: ${this.tag} table ends early`); }
  u8(o) { if (o < 0 || o >= this.length) this.short(); return this.dv.getUint8(o); }
  i8(o) { if (o < 0 || o >= this.length) this.short(); return this.dv.getInt8(o); }
  u16(o) { if (o < 0 || o + 2 > this.length) this.short(); return this.dv.getUint16(o); }
  i16(o) { if (o < 0 || o + 2 > this.length) this.short(); return this.dv.getInt16(o); }
  u32(o) { if (o < 0 || o + 4 > this.length) this.short(); return this.dv.getUint32(o); }
  i32(o) { if (o < 0 || o + 4 > this.length) this.short(); return this.dv.getInt32(o); }
  /** A 2.14 fixed-point number. */
  f2dot14(o) { return this.i16(o) / 16384; }
  tagAt(o) { this.need(o, 4); let s = ''; for (let i = 0; i < 4; i++) s += String.fromCharCode(this.dv.getUint8(o + i)); return s; }
  /** A sub-view [o, o + n) of this table, with the same name (or `tag`). */
  slice(o, n, tag = this.tag) {
    this.need(o, n);
    return new Table(new DataView(this.dv.buffer, this.dv.byteOffset + o, n), tag);
  }
}
