// A zip archive of stored entries (method 0, no compression: PNG data is compressed already) or
// deflated ones (method 8, the caller compresses: CompressionStream('deflate-raw') in a browser), as
// PKWARE's APPNOTE 6.3 lays it out: per entry a local file header and the data, then the central
// directory (one header per entry) and the end-of-central-directory record. Little-endian.
// Names are UTF-8 (general-purpose flag bit 11). CRC-32 is the zip/PNG polynomial 0xEDB88320
// (reflected 0x04C11DB7), initial value and final xor 0xFFFFFFFF: crc32("123456789") = 0xCBF43926.
// Zip64 past 65,535 entries or 4 GiB (below). Pure: bytes in, byte chunks out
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

// Past 65,535 entries or 4 GiB the archive is zip64 (APPNOTE 4.3.14, 4.5.3): a field that does
// not fit holds 0xFFFF / 0xFFFFFFFF and the real value goes in the entry's zip64 extra field
// (tag 0x0001: size, compressed size, offset, the ones that overflowed, in that order), and the
// end is a zip64 end-of-central-directory record and its locator before the classic end record.
// An archive that fits is written exactly as before (version 2.0, no extra fields).
const U16 = 0xffff, U32 = 0xffffffff;
const UTF8 = 0x0800, VERSION = 20, VERSION64 = 45; // 2.0: stored, deflated; 4.5: zip64

/** The zip64 extra field for the values that overflowed (each 8 bytes), or null. */
function zip64Extra(values) {
  const big = values.filter((x) => x >= U32);
  if (!big.length) return null;
  const out = new Uint8Array(4 + 8 * big.length);
  const v = new DataView(out.buffer);
  v.setUint16(0, 0x0001, true);
  v.setUint16(2, 8 * big.length, true);
  big.forEach((x, i) => v.setBigUint64(4 + 8 * i, BigInt(x), true));
  return out;
}
const fit32 = (x) => (x >= U32 ? U32 : x);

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
      const nameBytes = encoder.encode(name);
      if (!nameBytes.length || nameBytes.length > U16) throw new Error(`bad file name "${name}"`);
      const crc = crc32(bytes);
      const data = deflated ?? bytes, method = deflated ? 8 : 0;
      // The local header holds the sizes (its offset is in the central directory only).
      const extra = zip64Extra([bytes.length, data.length]);
      const header = new Uint8Array(30 + nameBytes.length + (extra?.length ?? 0));
      const v = new DataView(header.buffer);
      v.setUint32(0, 0x04034b50, true); // local file header signature
      v.setUint16(4, extra ? VERSION64 : VERSION, true);
      v.setUint16(6, UTF8, true);
      v.setUint16(8, method, true);
      v.setUint16(10, stamp.time, true);
      v.setUint16(12, stamp.date, true);
      v.setUint32(14, crc, true);
      v.setUint32(18, fit32(data.length), true);
      v.setUint32(22, fit32(bytes.length), true);
      v.setUint16(26, nameBytes.length, true);
      v.setUint16(28, extra?.length ?? 0, true);
      header.set(nameBytes, 30);
      if (extra) header.set(extra, 30 + nameBytes.length);
      central.push({ nameBytes, crc, size: bytes.length, csize: data.length, method, offset });
      offset += header.length + data.length;
      return [header, data];
    },
    /** The central directory and the end records: the last bytes of the archive. */
    finish() {
      if (finished) throw new Error('the archive is finished');
      finished = true;
      const extras = central.map((e) => zip64Extra([e.size, e.csize, e.offset]));
      const dirSize = central.reduce((s, e, i) => s + 46 + e.nameBytes.length + (extras[i]?.length ?? 0), 0);
      const dirAt = offset;
      const wide = central.length >= U16 || dirSize >= U32 || dirAt >= U32 || extras.some(Boolean);
      const out = new Uint8Array(dirSize + (wide ? 56 + 20 : 0) + 22);
      const v = new DataView(out.buffer);
      let p = 0;
      central.forEach((e, i) => {
        const extra = extras[i];
        v.setUint32(p, 0x02014b50, true); // central file header signature
        v.setUint16(p + 4, (3 << 8) | (extra ? VERSION64 : VERSION), true); // made by: Unix
        v.setUint16(p + 6, extra ? VERSION64 : VERSION, true);
        v.setUint16(p + 8, UTF8, true);
        v.setUint16(p + 10, e.method, true);
        v.setUint16(p + 12, stamp.time, true);
        v.setUint16(p + 14, stamp.date, true);
        v.setUint32(p + 16, e.crc, true);
        v.setUint32(p + 20, fit32(e.csize), true);
        v.setUint32(p + 24, fit32(e.size), true);
        v.setUint16(p + 28, e.nameBytes.length, true);
        v.setUint16(p + 30, extra?.length ?? 0, true);
        // comment length, disk number start, internal attributes: 0
        v.setUint32(p + 38, (0o100644 << 16) >>> 0, true); // external attributes: a regular file, rw-r--r--
        v.setUint32(p + 42, fit32(e.offset), true);
        out.set(e.nameBytes, p + 46);
        if (extra) out.set(extra, p + 46 + e.nameBytes.length);
        p += 46 + e.nameBytes.length + (extra?.length ?? 0);
      });
      if (wide) {
        const at = dirAt + p; // where the zip64 end record starts, for the locator
        v.setUint32(p, 0x06064b50, true); // zip64 end of central directory record
        v.setBigUint64(p + 4, 44n, true); // its size after this field
        v.setUint16(p + 12, (3 << 8) | VERSION64, true);
        v.setUint16(p + 14, VERSION64, true);
        // this disk, the directory's disk: 0
        v.setBigUint64(p + 24, BigInt(central.length), true);
        v.setBigUint64(p + 32, BigInt(central.length), true);
        v.setBigUint64(p + 40, BigInt(dirSize), true);
        v.setBigUint64(p + 48, BigInt(dirAt), true);
        p += 56;
        v.setUint32(p, 0x07064b50, true); // zip64 end of central directory locator
        v.setUint32(p + 4, 0, true);
        v.setBigUint64(p + 8, BigInt(at), true);
        v.setUint32(p + 16, 1, true); // disks in all
        p += 20;
      }
      v.setUint32(p, 0x06054b50, true); // end of central directory signature
      v.setUint16(p + 8, Math.min(central.length, U16), true); // entries on this disk
      v.setUint16(p + 10, Math.min(central.length, U16), true); // entries in all
      v.setUint32(p + 12, fit32(dirSize), true);
      v.setUint32(p + 16, fit32(dirAt), true); // where the central directory starts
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
