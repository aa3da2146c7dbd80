// The zip writer of the frame export (src/anim/export/zip.js): CRC-32 against published values and
// node's own zlib.crc32, the archive parsed back here by an independent reader (end record ->
// central directory -> local headers), and `unzip -t` when the system has it.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import zlib from 'node:zlib';
import { existsSync, mkdtempSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { execFileSync } from 'node:child_process';
import { crc32, createZipWriter, zipStored, dosDateTime } from '../../../src/anim/export/zip.js';
import { rng } from '../helpers.js';

const bytes = (s) => new TextEncoder().encode(s);
const join8 = (chunks) => Buffer.concat(chunks.map((c) => Buffer.from(c.buffer, c.byteOffset, c.length)));

// An independent reader: find the end record, walk the central directory, check each local header.
function readZip(buf) {
  const u16 = (p) => buf.readUInt16LE(p), u32 = (p) => buf.readUInt32LE(p);
  const end = buf.lastIndexOf(Buffer.from([0x50, 0x4b, 0x05, 0x06]));
  assert.ok(end >= 0, 'an end of central directory record');
  assert.equal(end, buf.length - 22, 'the end record is the last 22 bytes (no comment)');
  let count = u16(end + 10), dirSize = u32(end + 12), dirAt = u32(end + 16), dirEnd = end;
  assert.equal(u16(end + 8), count);
  if (end >= 20 && u32(end - 20) === 0x07064b50) {
    // zip64: the locator just before the end record points at the zip64 end record.
    const at = Number(buf.readBigUInt64LE(end - 12));
    assert.equal(u32(at), 0x06064b50, 'zip64 end of central directory record');
    assert.equal(at, end - 20 - 56, 'the zip64 end record comes right before its locator');
    assert.equal(Number(buf.readBigUInt64LE(at + 4)), 44);
    assert.equal(u16(at + 14), 45, 'zip64 needs version 4.5');
    count = Number(buf.readBigUInt64LE(at + 32));
    assert.equal(Number(buf.readBigUInt64LE(at + 24)), count);
    assert.equal(u16(end + 10), Math.min(count, 0xffff), 'the classic record holds 0xFFFF past 65,535');
    dirSize = Number(buf.readBigUInt64LE(at + 40));
    dirAt = Number(buf.readBigUInt64LE(at + 48));
    dirEnd = at;
  }
  assert.equal(dirAt + dirSize, dirEnd, 'the central directory ends where the end records start');
  const entries = [];
  let p = dirAt;
  for (let i = 0; i < count; i++) {
    assert.equal(u32(p), 0x02014b50, `central header ${i} signature`);
    const method = u16(p + 10), crc = u32(p + 16), csize = u32(p + 20), size = u32(p + 24);
    const nameLen = u16(p + 28), extra = u16(p + 30), comment = u16(p + 32), local = u32(p + 42);
    const name = buf.subarray(p + 46, p + 46 + nameLen).toString('utf8');
    assert.equal(u32(local), 0x04034b50, `local header of ${name}`);
    assert.equal(u16(local + 8), method);
    assert.equal(u32(local + 14), crc);
    assert.equal(u32(local + 18), csize);
    assert.equal(u32(local + 22), size);
    const lname = u16(local + 26), lextra = u16(local + 28);
    assert.equal(buf.subarray(local + 30, local + 30 + lname).toString('utf8'), name);
    const data = buf.subarray(local + 30 + lname + lextra, local + 30 + lname + lextra + csize);
    entries.push({ name, method, crc, size, csize, flags: u16(p + 8), data });
    p += 46 + nameLen + extra + comment;
  }
  assert.equal(p, dirAt + dirSize);
  return entries;
}

describe('zip: CRC-32', () => {
  test('published check values', () => {
    const table = [
      ['', 0x00000000],
      ['a', 0xE8B7BE43],
      ['abc', 0x352441C2],
      ['123456789', 0xCBF43926],
      ['The quick brown fox jumps over the lazy dog', 0x414FA339],
    ];
    for (const [s, want] of table) assert.equal(crc32(bytes(s)), want, JSON.stringify(s));
    assert.equal(crc32(new Uint8Array(1)), 0xD202EF8D, 'one zero byte');
    assert.equal(crc32(new Uint8Array(32).fill(0xff)), 0xFF6CAB0B, '32 bytes of 0xff');
  });
  test('equals zlib.crc32 on seeded random data, and continues over split input', () => {
    const rand = rng(11);
    for (const n of [1, 7, 255, 4096, 100_000]) {
      const data = Uint8Array.from({ length: n }, () => Math.floor(rand() * 256));
      assert.equal(crc32(data), zlib.crc32(data), `${n} bytes`);
      const cut = Math.floor(n / 3);
      assert.equal(crc32(data.subarray(cut), crc32(data.subarray(0, cut))), crc32(data), 'continued');
    }
  });
});

describe('zip: structure', () => {
  test('stored entries parse back: names, sizes, CRCs, data, UTF-8 flag', () => {
    const rand = rng(5);
    const files = [
      { name: 'frame-0000.png', bytes: Uint8Array.from({ length: 1000 }, () => Math.floor(rand() * 256)) },
      { name: 'frame-0001.png', bytes: new Uint8Array(0) },
      { name: 'fisch-ä.txt', bytes: bytes('grüß') },
    ];
    const entries = readZip(join8(zipStored(files)));
    assert.equal(entries.length, 3);
    files.forEach((f, i) => {
      const e = entries[i];
      assert.equal(e.name, f.name);
      assert.equal(e.method, 0, 'stored');
      assert.equal(e.size, f.bytes.length);
      assert.equal(e.csize, f.bytes.length);
      assert.equal(e.crc, zlib.crc32(f.bytes));
      assert.equal(e.flags & 0x0800, 0x0800, 'names are UTF-8');
      assert.deepEqual(new Uint8Array(e.data), f.bytes);
    });
  });
  test('an empty archive is just the end record', () => {
    const buf = join8(zipStored([]));
    assert.equal(buf.length, 22);
    assert.deepEqual(readZip(buf), []);
  });
  test('the writer counts entries and bytes, and refuses use after finish', () => {
    const w = createZipWriter();
    const a = w.add('a', bytes('xyz'));
    assert.equal(a.reduce((s, c) => s + c.length, 0), 30 + 1 + 3);
    assert.equal(w.count, 1);
    assert.equal(w.size, 34);
    w.finish();
    assert.throws(() => w.add('b', bytes('')), /finished/);
  });
  test('MS-DOS date and time', () => {
    assert.deepEqual(dosDateTime(new Date(1980, 0, 1, 0, 0, 0)), { time: 0, date: (1 << 5) | 1 });
    assert.deepEqual(dosDateTime(new Date(2024, 11, 31, 23, 59, 58)), { time: (23 << 11) | (59 << 5) | 29, date: (44 << 9) | (12 << 5) | 31 });
  });
  test('70,000 entries: zip64 end records, read back here and by `unzip -t`', { timeout: 120_000 }, () => {
    // Issue 20, defect 5: the frames export offered 65,760 frames and the writer threw at entry
    // 65,536 after ~20 minutes. Past 65,535 entries the archive is zip64.
    const N = 70_000;
    const w = createZipWriter({ date: new Date(2024, 5, 1, 12, 0, 0) });
    const chunks = [];
    for (let i = 0; i < N; i++) chunks.push(...w.add(`f${i}.txt`, bytes(String(i))));
    chunks.push(...w.finish());
    const buf = join8(chunks);
    const entries = readZip(buf);
    assert.equal(entries.length, N);
    for (const i of [0, 65_534, 65_535, 65_536, N - 1]) {
      assert.equal(entries[i].name, `f${i}.txt`);
      assert.equal(entries[i].data.toString('utf8'), String(i));
      assert.equal(entries[i].crc, zlib.crc32(bytes(String(i))));
    }
    if (!existsSync('/usr/bin/unzip')) return; // .ci/run installs it
    const dir = mkdtempSync(join(tmpdir(), 'zip64-test-'));
    try {
      const file = join(dir, 'many.zip');
      writeFileSync(file, buf);
      const out = execFileSync('/usr/bin/unzip', ['-t', file], { encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 });
      assert.match(out, /No errors detected in compressed data of .*many\.zip/);
      assert.equal((out.match(/ OK\n/g) ?? []).length, N);
    } finally { rmSync(dir, { recursive: true, force: true }); }
  });
  test('an archive that fits stays classic: no zip64 records, version 2.0', () => {
    const buf = join8(zipStored([{ name: 'a', bytes: bytes('xyz') }]));
    assert.equal(buf.indexOf(Buffer.from([0x50, 0x4b, 0x06, 0x06])), -1);
    assert.equal(buf.readUInt16LE(4), 20);
  });
  test('`unzip -t` accepts the archive (when the system has unzip)', { skip: !existsSync('/usr/bin/unzip') && 'no /usr/bin/unzip' }, () => {
    const dir = mkdtempSync(join(tmpdir(), 'zip-test-'));
    try {
      const file = join(dir, 'frames.zip');
      const rand = rng(3);
      writeFileSync(file, join8(zipStored(Array.from({ length: 5 }, (_, i) => ({
        name: `frame-${String(i).padStart(4, '0')}.png`, bytes: Uint8Array.from({ length: 300 + i }, () => Math.floor(rand() * 256)),
      })), { date: new Date(2024, 5, 1, 12, 0, 0) })));
      const out = execFileSync('/usr/bin/unzip', ['-t', file], { encoding: 'utf8' });
      assert.match(out, /No errors detected/);
      assert.equal((out.match(/OK/g) ?? []).length, 5);
    } finally { rmSync(dir, { recursive: true, force: true }); }
  });
});
