// A zip archive of stored entries (method 0, no compression: PNG data is compressed already) or
// deflated ones (method 8, the caller compresses: CompressionStream('deflate-raw') in a browser), as
// PKWARE's APPNOTE 6.3 lays it out: per entry a local file header and the data, then the central
// directory (one header per entry) and the end-of-central-directory record. Little-endian.
// Names are UTF-8 (general-purpose flag bit 11). CRC-32 is the zip/PNG polynomial 0xEDB88320
// (reflected 0x04C11DB7), initial value and final xor 0xFFFFFFFF: crc32("123456789") = 0xCBF43926.
// No zip64: an archive is refused past 65,535 entries or 4 GiB. Pure: bytes in, byte chunks out
// (a Blob is made of the chunks, so no copy of the whole archive is ever built).
//   createZipWriter({ date }) -> { add(name, bytes, { deflated }?) -> chunks, finish() -> chunks, count, size }

const TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xEDB88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

/** CRC-32 of bytes; pass an earlier result as `crc` to continue over more bytes. */
export function crc32(bytes, crc = 0) {
  let c = ~crc >>> 0;
  for (let i = 0; i < bytes.length; i++) c = TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return ~c >>> 0;
}

/** MS-DOS time and date of a local Date (2-second resolution, years 1980 to 2107). */
export function dosDateTime(date) {
  const y = Math.min(2107, Math.max(1980, date.getFullYear()));
  return {
    time: (date.getHours() << 11) | (date.getMinutes() << 5) | (date.getSeconds() >> 1),
    date: ((y - 1980) << 9) | ((date.getMonth() + 1) << 5) | date.getDate(),
  };
}

const MAX_ENTRIES = 0xffff, MAX_BYTES = 0xffffffff;
const UTF8 = 0x0800, VERSION = 20; // 2.0: the version needed for stored and deflated entries and folders

export function createZipWriter({ date = new Date(1980, 0, 1) } = {}) {
  const stamp = dosDateTime(date);
  const central = [];
  let offset = 0, finished = false;
  const encoder = new TextEncoder();

  return {
    get count() { return central.length; },
    get size() { return offset; },
    /**
     * Add one entry; returns the bytes to append (local header, then the data). `deflated`: the
     * raw deflate stream of `bytes` (RFC 1951), written instead of them (method 8); the CRC and
     * size are still those of `bytes`.
     */
    add(name, bytes, { deflated = null } = {}) {
      if (finished) throw new Error('the archive is finished');
      if (central.length >= MAX_ENTRIES) throw new Error(`a zip without zip64 holds at most ${MAX_ENTRIES} files`);
      const nameBytes = encoder.encode(name);
      if (!nameBytes.length || nameBytes.length > 0xffff) throw new Error(`bad file name "${name}"`);
      const crc = crc32(bytes);
      const data = deflated ?? bytes, method = deflated ? 8 : 0;
      const header = new Uint8Array(30 + nameBytes.length);
      const v = new DataView(header.buffer);
      v.setUint32(0, 0x04034b50, true); // local file header signature
      v.setUint16(4, VERSION, true);
      v.setUint16(6, UTF8, true);
      v.setUint16(8, method, true);
      v.setUint16(10, stamp.time, true);
      v.setUint16(12, stamp.date, true);
      v.setUint32(14, crc, true);
      v.setUint32(18, data.length, true);
      v.setUint32(22, bytes.length, true);
      v.setUint16(26, nameBytes.length, true);
      v.setUint16(28, 0, true); // no extra field
      header.set(nameBytes, 30);
      if (offset + header.length + data.length > MAX_BYTES || bytes.length > MAX_BYTES) throw new Error('a zip without zip64 holds at most 4 GiB');
      central.push({ nameBytes, crc, size: bytes.length, csize: data.length, method, offset });
      offset += header.length + data.length;
      return [header, data];
    },
    /** The central directory and the end record: the last bytes of the archive. */
    finish() {
      if (finished) throw new Error('the archive is finished');
      finished = true;
      const dirSize = central.reduce((s, e) => s + 46 + e.nameBytes.length, 0);
      const out = new Uint8Array(dirSize + 22);
      const v = new DataView(out.buffer);
      let p = 0;
      for (const e of central) {
        v.setUint32(p, 0x02014b50, true); // central file header signature
        v.setUint16(p + 4, (3 << 8) | VERSION, true); // made by: Unix, 2.0
        v.setUint16(p + 6, VERSION, true);
        v.setUint16(p + 8, UTF8, true);
        v.setUint16(p + 10, e.method, true);
        v.setUint16(p + 12, stamp.time, true);
        v.setUint16(p + 14, stamp.date, true);
        v.setUint32(p + 16, e.crc, true);
        v.setUint32(p + 20, e.csize, true);
        v.setUint32(p + 24, e.size, true);
        v.setUint16(p + 28, e.nameBytes.length, true);
        // extra length, comment length, disk number start, internal attributes: 0
        v.setUint32(p + 38, (0o100644 << 16) >>> 0, true); // external attributes: a regular file, rw-r--r--
        v.setUint32(p + 42, e.offset, true);
        out.set(e.nameBytes, p + 46);
        p += 46 + e.nameBytes.length;
      }
      v.setUint32(p, 0x06054b50, true); // end of central directory signature
      v.setUint16(p + 8, central.length, true); // entries on this disk
      v.setUint16(p + 10, central.length, true); // entries in all
      v.setUint32(p + 12, dirSize, true);
      v.setUint32(p + 16, offset, true); // where the central directory starts
      return [out];
    },
  };
}

/** A whole archive at once: [{ name, bytes }] -> chunks. */
export function zipStored(entries, options) {
  const w = createZipWriter(options);
  const chunks = [];
  for (const { name, bytes } of entries) chunks.push(...w.add(name, bytes));
  chunks.push(...w.finish());
  return chunks;
}
