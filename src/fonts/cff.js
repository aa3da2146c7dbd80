// CFF outlines (the 'CFF ' table of OpenType fonts): INDEX and DICT structures, name-keyed and
// CID-keyed fonts (FDArray + FDSelect, each FD with its own Private DICT and local subrs), and a
// Type 2 charstring interpreter. Charstrings are cubic already; hints are skipped but counted
// (hstem/vstem/hstemhm/vstemhm and the implied vstem before hintmask/cntrmask decide how many
// mask bytes follow). Subroutine calls use the bias of their INDEX and are bounded in depth, the
// operators of one glyph in number. endchar with four arguments (seac) draws a base glyph and an
// accent found through StandardEncoding and the charset. Output contours have the shape glyf.js
// documents: { start, segs }.
import { fail } from './reader.js';

const MAX_SUBR_DEPTH = 10; // the Type 2 limit
const MAX_STACK = 48;
const MAX_OPS = 1 << 20; // operators of one glyph, subroutines included: a guard against loops

/** The INDEX at `o` of table `t`: { count, start(i), end(i), next } (byte offsets in t). */
export function readIndex(t, o) {
  const count = t.u16(o);
  if (count === 0) return { count, start: () => 0, end: () => 0, next: o + 2 };
  const size = t.u8(o + 2);
  if (size < 1 || size > 4) fail(`not a valid font: CFF INDEX offset size ${size}`);
  const base = o + 3 + (count + 1) * size - 1;
  const off = (i) => {
    const p = o + 3 + i * size;
    let v = 0;
    for (let k = 0; k < size; k++) v = v * 256 + t.u8(p + k);
    return base + v;
  };
  const next = off(count);
  if (next > t.length) fail('truncated font: CFF table ends early');
  return { count, start: off, end: (i) => off(i + 1), next };
}

/** A DICT in bytes [o, end) of t: Map(operator -> operands); two-byte operators are 1200 + b. */
export function readDict(t, o, end) {
  const dict = new Map();
  let args = [];
  while (o < end) {
    const b = t.u8(o++);
    if (b <= 21) {
      let op = b;
      if (b === 12) op = 1200 + t.u8(o++);
      dict.set(op, args);
      args = [];
    } else if (b === 28) { args.push(t.i16(o)); o += 2; }
    else if (b === 29) { args.push(t.i32(o)); o += 4; }
    else if (b === 30) { const r = real(t, o); args.push(r.value); o = r.next; }
    else if (b >= 32 && b <= 246) args.push(b - 139);
    else if (b >= 247 && b <= 250) args.push((b - 247) * 256 + t.u8(o++) + 108);
    else if (b >= 251 && b <= 254) args.push(-(b - 251) * 256 - t.u8(o++) - 108);
    else fail(`not a valid font: CFF DICT byte ${b}`);
    if (args.length > MAX_STACK) fail('not a valid font: CFF DICT operand stack overflow');
  }
  return dict;
}

function real(t, o) {
  let s = '';
  for (let k = 0; k < 64; k++) {
    const b = t.u8(o++);
    for (const nib of [b >> 4, b & 15]) {
      if (nib === 15) return { value: Number(s) || 0, next: o };
      s += nib <= 9 ? String(nib) : ['.', 'E', 'E-', '', '-'][nib - 10];
    }
  }
  fail('not a valid font: CFF real number without end');
}

const bias = (n) => (n < 1240 ? 107 : n < 33900 ? 1131 : 32768);

// StandardEncoding as string ids (CFF spec, appendix B): what the accented-character form of
// endchar (seac: adx ady bchar achar) names its base and accent by. Codes 32-126 are SIDs 1-95.
const STANDARD_HIGH = [[161, 96, 15], [177, 111, 4], [182, 115, 8], [191, 123, 1], [193, 124, 8], [202, 132, 2], [205, 134, 4],
  [225, 138, 1], [227, 139, 1], [232, 140, 4], [241, 144, 1], [245, 145, 1], [248, 146, 4]]; // [first code, first SID, count]
export function standardSid(code) {
  if (code >= 32 && code <= 126) return code - 31;
  for (const [c, sid, n] of STANDARD_HIGH) if (code >= c && code < c + n) return sid + code - c;
  return 0;
}

/** The charset of a name-keyed font: (SID) -> glyph index, or -1. */
function charsetOf(t, at, nGlyphs) {
  const bySid = new Map();
  if (at === 0) { for (let g = 0; g < Math.min(nGlyphs, 229); g++) bySid.set(g, g); return (sid) => bySid.get(sid) ?? -1; } // ISOAdobe: glyph i is SID i
  if (at < 3) return () => -1; // the Expert charsets name no standard Latin accents
  const format = t.u8(at);
  let o = at + 1;
  for (let g = 1; g < nGlyphs;) {
    if (format === 0) { bySid.set(t.u16(o), g++); o += 2; continue; }
    if (format !== 1 && format !== 2) fail(`not a valid font: CFF charset format ${format}`);
    const first = t.u16(o), left = format === 1 ? t.u8(o + 2) : t.u16(o + 2);
    o += format === 1 ? 3 : 4;
    for (let k = 0; k <= left && g < nGlyphs; k++) bySid.set(first + k, g++);
  }
  return (sid) => bySid.get(sid) ?? -1;
}

/** Parses the CFF table `t`: { numGlyphs, contours(gid) }. */
export function parseCff(t) {
  if (t.u8(0) !== 1) fail(`unsupported font: CFF version ${t.u8(0)} (only CFF 1 is read)`);
  const names = readIndex(t, t.u8(2));
  const tops = readIndex(t, names.next);
  const strings = readIndex(t, tops.next);
  const gsubrs = readIndex(t, strings.next);
  if (tops.count < 1) fail('not a valid font: CFF without a Top DICT');
  const top = readDict(t, tops.start(0), tops.end(0));
  if ((top.get(1206)?.[0] ?? 2) !== 2) fail('unsupported font: CFF charstrings are not Type 2');
  const csOffset = top.get(17)?.[0];
  if (csOffset === undefined) fail('not a valid font: CFF without CharStrings');
  const charstrings = readIndex(t, csOffset);
  const privateOf = (entry) => {
    if (!entry || entry.length < 2) return { subrs: null, subrBias: 0 };
    const [size, offset] = entry;
    const priv = readDict(t, offset, offset + size);
    t.need(offset, size);
    const subrsAt = priv.get(19)?.[0];
    const subrs = subrsAt ? readIndex(t, offset + subrsAt) : null;
    return { subrs, subrBias: subrs ? bias(subrs.count) : 0 };
  };
  let fdOf = () => 0, fds;
  if (top.has(1230)) { // ROS: CID-keyed
    const fdArray = readIndex(t, top.get(1236)?.[0] ?? fail('not a valid font: CID CFF without FDArray'));
    fds = [];
    for (let i = 0; i < fdArray.count; i++) fds.push(privateOf(readDict(t, fdArray.start(i), fdArray.end(i)).get(18)));
    fdOf = fdSelect(t, top.get(1237)?.[0] ?? fail('not a valid font: CID CFF without FDSelect'), charstrings.count);
  } else fds = [privateOf(top.get(18))];
  const global = { subrs: gsubrs, bias: bias(gsubrs.count) };
  let charset = null; // read on the first seac
  const glyphOfCode = (code) => {
    if (top.has(1230)) return -1; // CID-keyed fonts have no standard names
    charset ??= charsetOf(t, top.get(15)?.[0] ?? 0, charstrings.count);
    const sid = standardSid(code);
    return sid ? charset(sid) : -1;
  };
  const contours = (g, accented = true) => {
    if (g >= charstrings.count) return [];
    const fd = fds[fdOf(g)] ?? fail(`not a valid font: glyph ${g} names a missing CFF font DICT`);
    // seac: the base glyph and the accent moved by (adx, ady), each drawn as a glyph of its own.
    const seac = (adx, ady, bchar, achar) => {
      if (!accented) fail('not a valid font: a CFF accent component is itself accented');
      const base = glyphOfCode(bchar), accent = glyphOfCode(achar);
      if (base < 0 || accent < 0) fail(`not a valid font: CFF accented glyph ${g} names a character the font lacks`);
      const moved = contours(accent, false).map(({ start, segs }) => ({
        start: [start[0] + adx, start[1] + ady],
        segs: segs.map((s) => s.map((v, i) => v + (i % 2 ? ady : adx))),
      }));
      return [...contours(base, false), ...moved];
    };
    return run(t, charstrings.start(g), charstrings.end(g), global, fd, seac);
  };
  return { numGlyphs: charstrings.count, contours: (g) => contours(g) };
}

function fdSelect(t, o, n) {
  const format = t.u8(o);
  if (format === 0) { t.need(o + 1, n); return (g) => t.u8(o + 1 + g); }
  if (format === 3) {
    const ranges = t.u16(o + 1);
    t.need(o + 3, 3 * ranges + 2);
    return (g) => {
      let lo = 0, hi = ranges - 1;
      while (lo < hi) { // last range whose first glyph <= g
        const mid = (lo + hi + 1) >> 1;
        if (t.u16(o + 3 + 3 * mid) <= g) lo = mid; else hi = mid - 1;
      }
      return t.u8(o + 3 + 3 * lo + 2);
    };
  }
  fail(`unsupported font: CFF FDSelect format ${format}`);
}

/** Runs one Type 2 charstring; returns its contours. */
function run(t, start, end, global, local, seac) {
  const contours = [];
  const stack = [];
  let x = 0, y = 0, cur = null, stems = 0, widthDone = false, ops = 0, done = false, accented = null;
  const transient = [];
  const close = () => { if (cur && cur.segs.length) { cur.segs.push([cur.start[0], cur.start[1]]); contours.push(cur); } cur = null; };
  const move = (dx, dy) => { close(); x += dx; y += dy; cur = { start: [x, y], segs: [] }; };
  const line = (dx, dy) => { need(); x += dx; y += dy; cur.segs.push([x, y]); };
  const curve = (a, b, c, d, e, f) => {
    need();
    const x1 = x + a, y1 = y + b, x2 = x1 + c, y2 = y1 + d;
    x = x2 + e; y = y2 + f;
    cur.segs.push([x1, y1, x2, y2, x, y]);
  };
  const curveAt = (i) => curve(stack[i], stack[i + 1], stack[i + 2], stack[i + 3], stack[i + 4], stack[i + 5]);
  const need = () => { if (!cur) fail('not a valid font: a CFF charstring draws before its first moveto'); };
  // The first stack-clearing operator may carry the advance width first: drop it.
  // `odd`: the operator itself takes an odd number of arguments (hmoveto, vmoveto).
  const width = (odd = false) => { if (!widthDone) { widthDone = true; if (stack.length > 0 && stack.length % 2 === (odd ? 0 : 1)) stack.shift(); } };
  const pop = (n) => { if (stack.length < n) fail('not a valid font: CFF charstring stack underflow'); };

  const exec = (s, e, depth) => {
    if (depth > MAX_SUBR_DEPTH) fail(`not a valid font: CFF subroutines nest deeper than ${MAX_SUBR_DEPTH}`);
    let o = s;
    while (o < e && !done) {
      if (++ops > MAX_OPS) fail('not a valid font: a CFF charstring does not end');
      const b = t.u8(o++);
      if (b >= 32 || b === 28) {
        let v;
        if (b === 28) { v = t.i16(o); o += 2; }
        else if (b <= 246) v = b - 139;
        else if (b <= 250) v = (b - 247) * 256 + t.u8(o++) + 108;
        else if (b <= 254) v = -(b - 251) * 256 - t.u8(o++) - 108;
        else { v = t.i32(o) / 65536; o += 4; }
        if (stack.length >= MAX_STACK) fail('not a valid font: CFF charstring stack overflow');
        stack.push(v);
        continue;
      }
      switch (b) {
        case 1: case 3: case 18: case 23: // hstem vstem hstemhm vstemhm
          width(); stems += stack.length >> 1; stack.length = 0; break;
        case 19: case 20: // hintmask cntrmask: implied vstem, then the mask bytes
          width(); stems += stack.length >> 1; stack.length = 0;
          o += (stems + 7) >> 3; break;
        case 21: width(); pop(2); move(stack[0], stack[1]); stack.length = 0; break; // rmoveto
        case 22: width(true); pop(1); move(stack[0], 0); stack.length = 0; break; // hmoveto
        case 4: width(true); pop(1); move(0, stack[0]); stack.length = 0; break; // vmoveto
        case 5: for (let i = 0; i + 1 < stack.length; i += 2) line(stack[i], stack[i + 1]); stack.length = 0; break;
        case 6: case 7: { // hlineto vlineto: alternating
          let horizontal = b === 6;
          for (const v of stack) { if (horizontal) line(v, 0); else line(0, v); horizontal = !horizontal; }
          stack.length = 0; break;
        }
        case 8: for (let i = 0; i + 5 < stack.length; i += 6) curveAt(i); stack.length = 0; break;
        case 24: { // rcurveline
          let i = 0;
          for (; i + 5 < stack.length - 2; i += 6) curveAt(i);
          pop(2); line(stack[i], stack[i + 1]); stack.length = 0; break;
        }
        case 25: { // rlinecurve
          let i = 0;
          for (; i + 1 < stack.length - 6; i += 2) line(stack[i], stack[i + 1]);
          pop(6); curveAt(i); stack.length = 0; break;
        }
        case 26: { // vvcurveto
          let i = 0, dx1 = 0;
          if (stack.length % 2) dx1 = stack[i++];
          for (; i + 3 < stack.length; i += 4) { curve(dx1, stack[i], stack[i + 1], stack[i + 2], 0, stack[i + 3]); dx1 = 0; }
          stack.length = 0; break;
        }
        case 27: { // hhcurveto
          let i = 0, dy1 = 0;
          if (stack.length % 2) dy1 = stack[i++];
          for (; i + 3 < stack.length; i += 4) { curve(stack[i], dy1, stack[i + 1], stack[i + 2], stack[i + 3], 0); dy1 = 0; }
          stack.length = 0; break;
        }
        case 30: case 31: { // vhcurveto hvcurveto: alternating, an odd last argument ends the last curve
          let horizontal = b === 31;
          for (let i = 0; i + 3 < stack.length; i += 4) {
            const last = i + 8 > stack.length && stack.length - i === 5 ? stack[i + 4] : 0;
            if (horizontal) curve(stack[i], 0, stack[i + 1], stack[i + 2], last, stack[i + 3]);
            else curve(0, stack[i], stack[i + 1], stack[i + 2], stack[i + 3], last);
            horizontal = !horizontal;
          }
          stack.length = 0; break;
        }
        case 10: case 29: { // callsubr callgsubr
          pop(1);
          const which = b === 10 ? local : global;
          const subrs = which.subrs;
          const k = stack.pop() + (b === 10 ? which.subrBias : which.bias);
          if (!subrs || k < 0 || k >= subrs.count) fail(`not a valid font: CFF charstring calls a missing ${b === 10 ? 'local' : 'global'} subroutine`);
          exec(subrs.start(k), subrs.end(k), depth + 1);
          break;
        }
        case 11: return; // return
        case 14: // endchar; with 4 arguments the accented-character form (seac)
          width();
          close();
          if (stack.length === 4) accented = seac(stack[0], stack[1], stack[2], stack[3]);
          stack.length = 0; done = true; return;
        case 12: o = escape(t.u8(o++), o); break;
        default: fail(`not a valid font: CFF charstring operator ${b}`);
      }
    }
  };

  // Flex and the arithmetic operators.
  const escape = (op, o) => {
    const s = stack;
    switch (op) {
      case 35: pop(13); curve(s[0], s[1], s[2], s[3], s[4], s[5]); curve(s[6], s[7], s[8], s[9], s[10], s[11]); break; // flex
      case 34: { pop(7); const y0 = y; curve(s[0], 0, s[1], s[2], s[3], 0); curve(s[4], 0, s[5], y0 - y, s[6], 0); break; } // hflex
      case 36: { pop(9); const y0 = y; curve(s[0], s[1], s[2], s[3], s[4], 0); curve(s[5], 0, s[6], s[7], s[8], y0 - y - s[7]); break; } // hflex1
      case 37: { // flex1
        pop(11);
        const x0 = x, y0 = y;
        const dx = s[0] + s[2] + s[4] + s[6] + s[8], dy = s[1] + s[3] + s[5] + s[7] + s[9];
        curve(s[0], s[1], s[2], s[3], s[4], s[5]);
        const last = Math.abs(dx) > Math.abs(dy) ? [s[10], y0 - y - s[7] - s[9]] : [x0 - x - s[6] - s[8], s[10]];
        curve(s[6], s[7], s[8], s[9], last[0], last[1]);
        break;
      }
      case 3: pop(2); s.push(s.pop() && s.pop() ? 1 : 0); return o; // and
      case 4: { pop(2); const a = s.pop(), c = s.pop(); s.push(a || c ? 1 : 0); return o; } // or
      case 5: pop(1); s.push(s.pop() ? 0 : 1); return o; // not
      case 9: pop(1); s.push(Math.abs(s.pop())); return o;
      case 10: pop(2); s.push(s.pop() + s.pop()); return o;
      case 11: { pop(2); const b2 = s.pop(); s.push(s.pop() - b2); return o; }
      case 12: { pop(2); const b2 = s.pop(); s.push(b2 ? s.pop() / b2 : (s.pop(), 0)); return o; }
      case 14: pop(1); s.push(-s.pop()); return o;
      case 15: pop(2); s.push(s.pop() === s.pop() ? 1 : 0); return o;
      case 18: pop(1); s.pop(); return o; // drop
      case 20: { pop(2); const i = s.pop(); transient[i & 31] = s.pop(); return o; } // put
      case 21: { pop(1); s.push(transient[s.pop() & 31] ?? 0); return o; } // get
      case 22: { pop(4); const v2 = s.pop(), v1 = s.pop(), b2 = s.pop(), a = s.pop(); s.push(v1 <= v2 ? a : b2); return o; } // ifelse
      case 23: s.push(0.5); return o; // random: any value in (0, 1]; fixed so outlines are reproducible
      case 24: pop(2); s.push(s.pop() * s.pop()); return o;
      case 26: pop(1); s.push(Math.sqrt(Math.abs(s.pop()))); return o;
      case 27: pop(1); s.push(s[s.length - 1]); return o; // dup
      case 28: { pop(2); const a = s.pop(), c = s.pop(); s.push(a, c); return o; } // exch
      case 29: { pop(1); const i = Math.trunc(s.pop()); const k = s.length - 1 - Math.max(0, i); s.push(k >= 0 ? s[k] : 0); return o; } // index
      case 30: { // roll
        pop(2); const j = Math.trunc(s.pop()), n = Math.trunc(s.pop());
        if (n > 0 && n <= s.length) { const part = s.splice(s.length - n, n); const r = ((j % n) + n) % n; s.push(...part.slice(n - r), ...part.slice(0, n - r)); }
        return o;
      }
      default: fail(`not a valid font: CFF charstring operator 12 ${op}`);
    }
    stack.length = 0;
    return o;
  };

  exec(start, end, 0);
  close();
  return accented ? [...contours, ...accented] : contours;
}
