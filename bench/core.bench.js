// `npm run bench`: the spline core (src/splines) against a hand-written baseline (bench/baseline.js,
// Horner on packed coefficients: the practical limit in V8) and against peers installed as dev
// dependencies (three.js CatmullRomCurve3.getPoint; bezier-js compute, length, project, bbox,
// split), on the same seeded inputs, in one run. Every timing is the median of REPS repetitions
// (BENCH_REPS, default 15) after a warm-up, the sides of a comparison interleaved. Prints a speed
// table (ratios: our speed / theirs, higher is better) and an accuracy table. See bench/README.md.
import { CatmullRomCurve3, Vector3 } from 'three';
import { Bezier } from 'bezier-js';
import { sample, pointAt, tangentAt, toBeziers, nearest, bounds, length } from '../src/splines/index.js';
import * as base from './baseline.js';
import { REPS, compare, timeOnce, rng, sink, sinkReport, table, fmtRate, fmtTime, fmtErr, median } from './harness.js';
import { randomSegments, nearCuspSegments, segmentCurve, walkKeys, catmullRomCurve } from './cases.js';
import { timeSegmentOps, segmentAccuracy } from './segment-ops.js';
import { refDistance, refLength } from './reference.js';

const started = performance.now();
// `node bench/core.bench.js [sample] [eval] [segments] [nearest]` runs only those parts (all by default).
const PARTS = process.argv.slice(2), part = (name) => PARTS.length === 0 || PARTS.includes(name);
const rows = [], accuracy = [], checks = [];
// On a machine shared with other work each side's speed moves from one repetition to the next;
// two runs back to back see about the same load, so the speed ratio of each such pair is steadier
// than the ratio of two medians taken apart. `paired` times ours and the baseline alternately (the
// order swapped every repetition) and gives both medians and the median of the pairs' ratios.
function paired(ours, base, reps = 4 * REPS) {
  const to = [], tb = [], rs = [];
  const time = (f) => { const t0 = process.hrtime.bigint(); const ops = f(); return Number(process.hrtime.bigint() - t0) / ops; };
  for (let w = 0; w < 3; w++) { time(ours); time(base); }
  for (let r = 0; r < reps; r++) {
    let a, b;
    if (r % 2) { a = time(ours); b = time(base); } else { b = time(base); a = time(ours); }
    to.push(a); tb.push(b); rs.push(b / a);
  }
  return { ours: median(to), base: median(tb), ratio: median(rs) };
}
const ratio = (r) => `${r >= 10 ? r.toFixed(0) : r.toFixed(2)}x`;
const yes = (ok) => (ok ? 'yes' : '**NO**');
const maxDiff = (a, b) => { let e = 0; for (let k = 0; k < a.length; k++) e = Math.max(e, Math.abs(a[k] - b[k])); return e; };
const log = (s) => process.stderr.write(`${s}\n`);

// ---- Evaluation on a 1,000-segment uniform Catmull-Rom curve --------------------------------
const M = 1000, N = 1_000_000;
const walk = walkKeys(M + 1, 7), curve = catmullRomCurve(walk), coef = base.packBeziers(toBeziers(curve));

const CALLS = 2;
if (part('sample')) {
checks.push(`sample(curve, 1e6) vs baseline sweep: max |difference| ${fmtErr(maxDiff(sample(curve, N), base.sweep(coef, M, N)))}`);
log('sample ...');
const sweepAlloc = compare({
  ours: { run: () => { let s = 0; for (let c = 0; c < CALLS; c++) s += sample(curve, N)[2 * c + 1]; sink(s); return CALLS * N; } },
  base: { run: () => { let s = 0; for (let c = 0; c < CALLS; c++) s += base.sweep(coef, M, N)[2 * c + 1]; sink(s); return CALLS * N; } },
});
const bufA = new Float64Array(2 * N), bufB = new Float64Array(2 * N);
const sweepReuse = compare({
  ours: { run: () => { for (let c = 0; c < CALLS; c++) sample(curve, N, bufA); sink(bufA[7]); return CALLS * N; } },
  base: { run: () => { for (let c = 0; c < CALLS; c++) base.sweep(coef, M, N, bufB); sink(bufB[7]); return CALLS * N; } },
});
const rS = sweepAlloc.base / sweepAlloc.ours;
rows.push([`sample: 1,000,000 points, 1,000 segments (new array each call)`, fmtRate(sweepAlloc.ours), `${fmtRate(sweepAlloc.base)} (baseline sweep)`, ratio(rS), '≥ 0.67x (within 1.5x)', yes(rS >= 1 / 1.5)]);
const rR = sweepReuse.base / sweepReuse.ours;
rows.push([`sample: the same into a reused buffer (sample's 3rd argument)`, fmtRate(sweepReuse.ours), `${fmtRate(sweepReuse.base)} (baseline sweep)`, ratio(rR), '≥ 0.67x (within 1.5x)', yes(rR >= 1 / 1.5)]);
}

if (part('eval')) {
log('pointAt ...');
const US = new Float64Array(1 << 16), rU = rng(3);
for (let k = 0; k < US.length; k++) US[k] = rU();
const three = new CatmullRomCurve3(walk.map(([x, y]) => new Vector3(x, y, 0)), false, 'catmullrom', 0.5);
{ // three.js extrapolates the end keys where the core repeats them: compare inside segments 1..M-2.
  let e = 0;
  for (let k = 0; k < 4096; k++) {
    const u = (1 + (M - 2) * (k / 4095)) / M, p = pointAt(curve, u), q = three.getPoint(u);
    e = Math.max(e, Math.hypot(p[0] - q.x, p[1] - q.y));
  }
  checks.push(`pointAt vs three.js getPoint on segments 1..${M - 2} (same basis): max distance ${fmtErr(e)}`);
}
const LOOP = 1 << 18, MASK = US.length - 1;
const pa = compare({
  ours: { run: () => { let s = 0; for (let k = 0; k < LOOP; k++) { const p = pointAt(curve, US[k & MASK]); s += p[0] + p[1]; } sink(s); return LOOP; } },
  base: { run: () => { let s = 0; for (let k = 0; k < LOOP; k++) { const p = base.pointAt(coef, M, US[k & MASK]); s += p[0] + p[1]; } sink(s); return LOOP; } },
  three: { run: () => { let s = 0; for (let k = 0; k < LOOP >> 2; k++) { const p = three.getPoint(US[k & MASK]); s += p.x + p.y; } sink(s); return LOOP >> 2; } },
});
const rPb = pa.base / pa.ours, rPt = pa.three / pa.ours;
rows.push(['pointAt: random u, 1,000-segment catmull-rom', fmtRate(pa.ours), `${fmtRate(pa.base)} (baseline per-point)`, ratio(rPb), '≥ 0.5x (within 2x)', yes(rPb >= 0.5)]);
rows.push(['pointAt: the same', fmtRate(pa.ours), `${fmtRate(pa.three)} (three.js getPoint)`, ratio(rPt), '≥ 5x', yes(rPt >= 5)]);

// Into a given array: pointAt(curve, u, out) and tangentAt(curve, u, out) against the baseline
// writing into `out` and three.js getPoint(u, target) / getTangent(u, target) with a reused target,
// on the open curve and on a closed one (the same walk, closed: segment M joins the last key to the first).
const closedCurve = { ...curve, id: 'walk-closed', closed: true }, closedCoef = base.packBeziers(toBeziers(closedCurve));
const threeClosed = new CatmullRomCurve3(walk.map(([x, y]) => new Vector3(x, y, 0)), true, 'catmullrom', 0.5);
{
  let e = 0;
  for (let k = 0; k < 4096; k++) {
    const u = k / 4095, p = pointAt(closedCurve, u), q = threeClosed.getPoint(u);
    e = Math.max(e, Math.hypot(p[0] - q.x, p[1] - q.y));
  }
  checks.push(`closed: pointAt vs three.js getPoint (closed, same basis) max distance ${fmtErr(e)}`);
}
for (const [label, c, cf, th, m] of [['1,000-segment catmull-rom', curve, coef, three, M], ['the same closed (1,001 segments)', closedCurve, closedCoef, threeClosed, M + 1]]) {
  const out = [0, 0], outB = [0, 0], target = new Vector3();
  const into = compare({
    ours: { run: () => { let s = 0; for (let k = 0; k < LOOP; k++) { pointAt(c, US[k & MASK], out); s += out[0] + out[1]; } sink(s); return LOOP; } },
    base: { run: () => { let s = 0; for (let k = 0; k < LOOP; k++) { base.pointInto(cf, m, US[k & MASK], outB); s += outB[0] + outB[1]; } sink(s); return LOOP; } },
    three: { run: () => { let s = 0; for (let k = 0; k < LOOP >> 2; k++) { th.getPoint(US[k & MASK], target); s += target.x + target.y; } sink(s); return LOOP >> 2; } },
  });
  const tan = compare({
    ours: { run: () => { let s = 0; for (let k = 0; k < LOOP; k++) { tangentAt(c, US[k & MASK], out); s += out[0] + out[1]; } sink(s); return LOOP; } },
    base: { run: () => { let s = 0; for (let k = 0; k < LOOP; k++) { base.tangentInto(cf, m, US[k & MASK], outB); s += outB[0] + outB[1]; } sink(s); return LOOP; } },
    three: { run: () => { let s = 0; for (let k = 0; k < LOOP >> 2; k++) { th.getTangent(US[k & MASK], target); s += target.x + target.y; } sink(s); return LOOP >> 2; } },
  });
  // Against the baseline: paired ratios (see `paired`), with the same loops.
  const intoP = paired(() => { let s = 0; for (let k = 0; k < LOOP; k++) { pointAt(c, US[k & MASK], out); s += out[0] + out[1]; } sink(s); return LOOP; },
    () => { let s = 0; for (let k = 0; k < LOOP; k++) { base.pointInto(cf, m, US[k & MASK], outB); s += outB[0] + outB[1]; } sink(s); return LOOP; });
  const tanP = paired(() => { let s = 0; for (let k = 0; k < LOOP; k++) { tangentAt(c, US[k & MASK], out); s += out[0] + out[1]; } sink(s); return LOOP; },
    () => { let s = 0; for (let k = 0; k < LOOP; k++) { base.tangentInto(cf, m, US[k & MASK], outB); s += outB[0] + outB[1]; } sink(s); return LOOP; });
  into.base = intoP.base; tan.base = tanP.base;
  const rb = intoP.ratio, rt = into.three / into.ours, tb = tanP.ratio, tt = tan.three / tan.ours;
  rows.push([`pointAt(curve, u, out): random u, ${label}`, fmtRate(into.ours), `${fmtRate(into.base)} (baseline into out, paired)`, ratio(rb), '≥ 0.67x (within 1.5x)', yes(rb >= 1 / 1.5)]);
  rows.push([`  the same`, fmtRate(into.ours), `${fmtRate(into.three)} (three.js getPoint(u, target))`, ratio(rt), '≥ 5x', yes(rt >= 5)]);
  rows.push([`tangentAt(curve, u, out): random u, ${label}`, fmtRate(tan.ours), `${fmtRate(tan.base)} (baseline into out, paired)`, ratio(tb), '≥ 0.67x (within 1.5x)', yes(tb >= 1 / 1.5)]);
  rows.push([`  the same`, fmtRate(tan.ours), `${fmtRate(tan.three)} (three.js getTangent(u, target))`, ratio(tt), 'info', '']);
}

{ // One cubic Bezier segment per curve object, all already compiled; random t.
  const segs = randomSegments(1000, 5), curves = segs.map((b) => segmentCurve(b)), bzs = segs.map(([A, B, C, D]) => new Bezier(A[0], A[1], B[0], B[1], C[0], C[1], D[0], D[1]));
  const L = curves.length, loops = 1 << 16;
  const cp = compare({
    ours: { run: () => { let s = 0; for (let k = 0; k < loops; k++) { const p = pointAt(curves[k % L], US[k & MASK]); s += p[0] + p[1]; } sink(s); return loops; } },
    peer: { run: () => { let s = 0; for (let k = 0; k < loops; k++) { const p = bzs[k % L].compute(US[k & MASK]); s += p.x + p.y; } sink(s); return loops; } },
  });
  rows.push(['pointAt on 1,000 one-segment bezier curves', fmtRate(cp.ours), `${fmtRate(cp.peer)} (bezier-js compute)`, ratio(cp.peer / cp.ours), 'info', '']);
}
}

// ---- Single cubic Bezier segments against bezier-js ----------------------------------------
const SPEC = { length: 1e-10, lengthRough: 1e-3, nearest: 1e-9, bounds: 1e-12, split: 1e-12 };
const PEER = { length: 'length()', lengthRough: 'length()', nearest: 'project(q)', bounds: 'bbox()', split: 'split(t)' };
const NAME = { lengthRough: 'length(c, { tolerance: 1e-3 })' };
const TARGET = { split: 8 };
const opRows = {};
for (const [set, segs, seed] of part('segments') ? [['random', randomSegments(1000, 11), 12], ['near-cusp', nearCuspSegments(1000, 21), 22]] : []) {
  log(`segments (${set}) ...`);
  const tm = timeSegmentOps(segs, seed), acc = segmentAccuracy(segs, seed);
  for (const op of Object.keys(PEER)) {
    // "Equal or better": at most the peer's error, or at most the tolerance asked for when both are
    // at rounding level; for the rough length, at most the peer's error AND the tolerance.
    const [eo, ep] = acc[op], accOk = op === 'lengthRough' ? eo <= Math.min(ep, SPEC[op]) : eo <= Math.max(ep, SPEC[op]);
    const r = tm[op].peer / tm[op].ours, w = tm[`${op}Warm`], goal = TARGET[op] ?? 5, name = NAME[op] ?? op;
    // The lengths' rows carry both sides' largest relative errors next to the ratio.
    const errs = op.startsWith('length') ? ` (errors ${fmtErr(eo)} / ${fmtErr(ep)})` : '';
    (opRows[op] ??= []).push([`${name}: 1,000 ${set} segments, fresh objects${errs}`, `${fmtTime(tm[op].ours)} / call`, `${fmtTime(tm[op].peer)} (bezier-js ${PEER[op]})`, ratio(r), `≥ ${goal}x, accuracy ≥ peer`, yes(r >= goal && accOk)],
      [`  ${name}, ${set}, warm objects (caches built)`, `${fmtTime(w.ours)} / call`, `${fmtTime(w.peer)}`, ratio(w.peer / w.ours), 'info', '']);
    accuracy.push([name, set, fmtErr(eo), fmtErr(ep), fmtErr(SPEC[op]), yes(accOk)]);
  }
}
for (const op of Object.keys(PEER)) rows.push(...(opRows[op] ?? []));
// The rough length segment by segment against bezier-js's 24-point rule: how often it is as good,
// and the median errors (the largest are in the accuracy table). On smooth segments the 24-point
// rule is at rounding level, where no 6-point rule can follow it.
const perSegment = [];
for (const [set, segs] of part('segments') ? [['random', randomSegments(1000, 11)], ['near-cusp', nearCuspSegments(1000, 21)]] : []) {
  const eo = [], ep = [];
  let asGood = 0;
  for (const b of segs) {
    const L = refLength(b), [A, B, C, D] = b;
    const o = Math.abs(length(segmentCurve(b), { tolerance: 1e-3 }) - L) / L;
    const z = Math.abs(new Bezier(A[0], A[1], B[0], B[1], C[0], C[1], D[0], D[1]).length() - L) / L;
    eo.push(o); ep.push(z);
    if (o <= z) asGood++;
  }
  perSegment.push(`${set}: at most bezier-js's error on ${asGood} of ${segs.length} segments; median error ${fmtErr(median(eo))} (bezier-js ${fmtErr(median(ep))})`);
}


// ---- nearest on a 10,000-segment random smooth curve ----------------------------------------
if (part('nearest')) {
log('nearest, 10,000 segments ...');
const big = catmullRomCurve(walkKeys(10_001, 31), 'big');
const bb = bounds(big), diag = Math.hypot(bb.max[0] - bb.min[0], bb.max[1] - bb.min[1]);
const rq = rng(32), Q = 20_000;
const nearQ = Array.from({ length: Q }, () => {
  const p = pointAt(big, rq()), a = 2 * Math.PI * rq(), d = 2 * rq();
  return [p[0] + d * Math.cos(a), p[1] + d * Math.sin(a)];
});
const boxQ = Array.from({ length: Q }, () => [bb.min[0] + rq() * (bb.max[0] - bb.min[0]), bb.min[1] + rq() * (bb.max[1] - bb.min[1])]);
const buildNs = timeOnce(() => ({ ...big }), (c) => sink(nearest(c, nearQ[0]).distance));
const queries = (qs) => ({ run: () => { let s = 0; for (const q of qs) s += nearest(big, q).distance; sink(s); return qs.length; } });
const nq = compare({ near: queries(nearQ), box: queries(boxQ) });
rows.push(['nearest: 10,000-segment curve, queries within 2 key spacings', `${fmtTime(nq.near)} / query`, '—', '—', '< 10 µs', yes(nq.near < 1e4)]);
rows.push(['nearest: the same, queries uniform in its bounding box', `${fmtTime(nq.box)} / query`, '—', '—', '< 10 µs', yes(nq.box < 1e4)]);
rows.push(['  index build: first query on a fresh curve object (compile + tree)', fmtTime(buildNs), '—', '—', 'info', '']);
{ // Brute force for 100 queries of each kind: every segment whose control box is nearer than the best.
  const bzs = toBeziers(big), boxes = bzs.map((b) => [Math.min(...b.map((p) => p[0])), Math.min(...b.map((p) => p[1])), Math.max(...b.map((p) => p[0])), Math.max(...b.map((p) => p[1]))]);
  let e = 0;
  for (const q of [...nearQ.slice(0, 100), ...boxQ.slice(0, 100)]) {
    const dBox = boxes.map(([x0, y0, x1, y1], i) => [Math.hypot(Math.max(x0 - q[0], 0, q[0] - x1), Math.max(y0 - q[1], 0, q[1] - y1)), i]).sort((a, b) => a[0] - b[0]);
    let best = Infinity;
    for (const [d, i] of dBox) { if (d >= best) break; best = Math.min(best, refDistance(bzs[i], q)); }
    e = Math.max(e, (nearest(big, q).distance - best) / diag);
  }
  accuracy.push(['nearest', '10,000-segment curve, 200 queries', fmtErr(e), '—', fmtErr(SPEC.nearest), yes(e <= SPEC.nearest)]);
}
}

// ---- Report ---------------------------------------------------------------------------------
const cpus = (await import('node:os')).cpus();
console.log(`Spline Studio core benchmark: node ${process.version}, ${cpus.length} x ${cpus[0]?.model.trim()}, median of ${REPS} repetitions\n`);
console.log(table(['operation', 'this code', 'baseline / peer', 'ratio (our speed / theirs)', 'target', 'met?'], rows));
console.log('\nAccuracy: largest error over the set (length: relative; nearest distance, bounds, split: over the segment\'s or curve\'s size)\n');
console.log(table(['operation', 'set', 'this code', 'bezier-js', 'issue tolerance', 'equal or better?'], accuracy));
if (perSegment.length) console.log(`\nlength(c, { tolerance: 1e-3 }) per segment against bezier-js length(): ${perSegment.join('; ')}.`);
console.log(`\nChecks: ${checks.join('; ')}; sink ${sinkReport()}.`);
console.log(`Total run time ${((performance.now() - started) / 1000).toFixed(1)} s.`);
