// Velocity and acceleration of a track in TIME: d value / d time and d² value / d time², exact, by
// differentiating each segment's polynomial (tracks.js compiles every segment into one), never by
// finite differences. Segment i runs over [time_i, time_i+1], dt = time_i+1 - time_i, local
// t = (time - time_i) / dt, value p(t) = a t³ + b t² + c t + d:
//   cubic (hermite, catmull-rom, bspline, either timing)   v = p'(t) / dt,  a = p''(t) / dt²
//   linear   v = (v_i+1 - v_i) / dt, a = 0;   step   v = a = 0 (the value itself jumps at keys)
//   bezier   time = time_i + dt x(s), value = y(s), both cubics in s:
//            v = y' / (dt x'),  a = (y'' x' - y' x'') / (dt² x'³)   (the chain rule through s)
//            where x'(s) = 0 at a key (a handle of zero length in time) the one-sided limit is
//            taken by l'Hôpital: v = y'' / (dt x''), a from the next terms likewise.
// At a key time the two sides differ in general: `side` 'left' is the limit from earlier times
// (the segment ending at the key), 'right' from later times (the segment starting there). Outside
// the keys the track's extrapolation maps time back (tracks.js extrapolateTime): hold is constant
// (0, 0); loop repeats the derivatives; pingpong runs time backwards on every other period, so
// the velocity changes sign there (the acceleration does not) and the sides swap.
import { compiled } from './tracks.js';

const ZERO = Object.freeze([0, 0]);

/** The segment index for a time within [times[0], times[n-1]] on a side: 'left' takes the segment ending at a key. */
function segmentOf(times, time, side) {
  const n = times.length;
  let lo = 0, hi = n - 1; // times[lo] <= time < times[hi] (right) / times[lo] < time <= times[hi] (left)
  if (side === 'left') {
    if (time <= times[0]) return 0;
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (times[mid] < time) lo = mid; else hi = mid; }
    return lo;
  }
  if (time >= times[n - 1]) return n - 2;
  while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (times[mid] <= time) lo = mid; else hi = mid; }
  return lo;
}

// [v, a] of segment i of a compiled track at local t (already in [0, 1]).
function segmentDerivatives(c, i, t) {
  const dt = c.times[i + 1] - c.times[i];
  if (!(dt > 0)) return ZERO;
  switch (c.type) {
    case 'step': return ZERO;
    case 'linear': return [(c.values[i + 1] - c.values[i]) / dt, 0];
    case 'bezier': return bezierDerivatives(c.coef, 7 * i, t, dt);
    default: {
      const k = c.coef, o = 4 * i;
      return [((3 * k[o] * t + 2 * k[o + 1]) * t + k[o + 2]) / dt, (6 * k[o] * t + 2 * k[o + 1]) / (dt * dt)];
    }
  }
}

// Solve x(s) = t for s (the same safeguarded Newton as tracks.js, on the normalised x a b c).
function parameterOf(a, b, c, x) {
  if (!(x > 0)) return 0;
  if (!(x < 1)) return 1;
  let lo = 0, hi = 1, s = x, last = Infinity;
  for (let iter = 0; iter < 200; iter++) {
    const f = ((a * s + b) * s + c) * s - x, r = Math.abs(f);
    if (r <= 2e-16) return s;
    if (f < 0) lo = s; else hi = s;
    const d = (3 * a * s + 2 * b) * s + c;
    let next = d > 0 ? s - f / d : NaN;
    if (!(next > lo && next < hi) || r > 0.5 * last) next = 0.5 * (lo + hi);
    last = r;
    if (Math.abs(next - s) <= 1e-17 || hi - lo <= 2e-16) return next;
    s = next;
  }
  return s;
}

function bezierDerivatives(k, o, t, dt) {
  const xa = k[o], xb = k[o + 1], xc = k[o + 2], ya = k[o + 3], yb = k[o + 4], yc = k[o + 5];
  const s = parameterOf(xa, xb, xc, t);
  const x1 = (3 * xa * s + 2 * xb) * s + xc, x2 = 6 * xa * s + 2 * xb, x3 = 6 * xa;
  const y1 = (3 * ya * s + 2 * yb) * s + yc, y2 = 6 * ya * s + 2 * yb, y3 = 6 * ya;
  // Where x' vanishes (only at an end, s = 0 or 1: x is monotone) time moves as (s - s0)² there:
  // the velocity y'/x' is infinite unless y' vanishes too; then its limit is y''/x'' (l'Hôpital)
  // and, as s - s0 grows like the square root of the time, the acceleration is infinite unless
  // d(y'/x')/ds = (y''' x'' - y'' x''') / (2 x''²) is 0 as well. Its sign is that of d v / ds.
  const tiny = 1e-12;
  if (Math.abs(x1) > tiny) return [y1 / (dt * x1), (y2 * x1 - y1 * x2) / (dt * dt * x1 * x1 * x1)];
  if (Math.abs(y1) > tiny) return [Math.sign(y1) * Infinity, NaN];
  if (Math.abs(x2) > tiny) {
    const dv = y3 * x2 - y2 * x3;
    return [y2 / (dt * x2), Math.abs(dv) <= tiny ? 0 : Math.sign(dv) * Infinity];
  }
  return [Math.abs(y2) > tiny ? Math.sign(y2) * Infinity : Math.abs(x3) > tiny ? y3 / (dt * x3) : 0, NaN];
}

/**
 * [velocity, acceleration] of a compiled track (tracks.js `compiled`) at `time`, on `side` at a
 * key ('left' | 'right'), with extrapolation `mode`. The hot path of the graph's plots.
 */
export function derivativesOf(c, time, side = 'right', mode = 'hold') {
  const times = c.times, n = times.length;
  if (n < 2) return n === 1 ? ZERO : [NaN, NaN];
  const first = times[0], last = times[n - 1], period = last - first;
  let sign = 1;
  if (time < first || time > last || (time === first && side === 'left') || (time === last && side === 'right')) {
    if (mode !== 'loop' && mode !== 'pingpong') return ZERO; // hold: constant outside the keys
    if (!(period > 0)) return ZERO;
    let r = (time - first) % (mode === 'loop' ? period : 2 * period);
    if (r < 0) r += mode === 'loop' ? period : 2 * period;
    if (r === 0 && side === 'left') r = mode === 'loop' ? period : 2 * period;
    if (mode === 'loop') time = first + r;
    else if (r < period || (r === period && side === 'left')) time = first + r;
    else { time = first + 2 * period - r; sign = -1; side = side === 'left' ? 'right' : 'left'; }
  }
  const i = segmentOf(times, time, side), dt = times[i + 1] - times[i];
  let t = dt > 0 ? (time - times[i]) / dt : 1;
  if (!(t > 0)) t = 0; else if (t > 1) t = 1;
  const [v, a] = segmentDerivatives(c, i, t);
  return sign === 1 ? [v, a] : [-v, a];
}

/** [velocity, acceleration] of a track at `time` (seconds) on `side`, extrapolation applied. */
export const derivativesAt = (track, time, side = 'right') =>
  (track.keys.length < 2 ? (track.keys.length ? ZERO : [NaN, NaN]) : derivativesOf(compiled(track), time, side, track.extrapolate));

/** d value / d time at `time`: the one-sided limit on `side` ('left' | 'right') at a key. */
export const velocityAt = (track, time, side = 'right') => derivativesAt(track, time, side)[0];
/** d² value / d time² at `time`: the one-sided limit on `side` at a key. */
export const accelerationAt = (track, time, side = 'right') => derivativesAt(track, time, side)[1];

/**
 * Samples of a track's derivatives for a plot: at n + 1 evenly spaced times over [t0, t1], plus
 * both sides of every key in (t0, t1), in time order, as { times, velocity, acceleration, breaks }
 * (typed arrays; `breaks` holds the sample indices at which a key's right side starts, so a
 * plot moves there instead of drawing through the jump). Walks the segments once.
 */
export function sampleDerivatives(track, t0, t1, n) {
  const keys = track.keys, c = keys.length >= 2 ? compiled(track) : null, mode = track.extrapolate;
  const inside = [];
  for (const k of keys) if (k.time > t0 && k.time < t1) inside.push(k.time);
  const m = n + 1 + 2 * inside.length;
  const times = new Float64Array(m), velocity = new Float64Array(m), acceleration = new Float64Array(m);
  const breaks = [];
  let j = 0, q = 0;
  const put = (time, side) => {
    const [v, a] = c ? derivativesOf(c, time, side, mode) : keys.length ? ZERO : [NaN, NaN];
    times[j] = time; velocity[j] = v; acceleration[j] = a; j++;
  };
  for (let i = 0; i <= n; i++) {
    const time = n > 0 ? t0 + ((t1 - t0) * i) / n : t0;
    while (q < inside.length && inside[q] <= time) {
      put(inside[q], 'left'); breaks.push(j); put(inside[q], 'right'); q++;
    }
    if (j && times[j - 1] === time) continue;
    put(time, 'right');
  }
  return { times: times.subarray(0, j), velocity: velocity.subarray(0, j), acceleration: acceleration.subarray(0, j), breaks };
}

/**
 * What a key is in time, measured from its one-sided derivatives (not what was chosen):
 * { value: [left, right], velocity: [l, r], acceleration: [l, r], measured } with measured
 * 'jump' (the value itself differs), 'C0', 'C1' or 'C2'. Two sides count as equal within
 * `rel` of their scale: the larger of the two magnitudes and the track's own typical size of
 * that derivative (`scale`, e.g. its largest magnitude over the keys), so rounding in a large
 * value is not called a jump and a small real jump is not lost next to a large one elsewhere.
 */
export function keyContinuity(track, index, { rel = 1e-9, scale = null } = {}) {
  const k = track.keys[index], time = k.time;
  const [vl, al] = derivativesAt(track, time, 'left'), [vr, ar] = derivativesAt(track, time, 'right');
  const xl = valueSide(track, index, 'left'), xr = valueSide(track, index, 'right');
  const s = scale ?? derivativeScale(track);
  const same = (a, b, size) => a === b || Math.abs(a - b) <= rel * Math.max(Math.abs(a), Math.abs(b), size);
  const measured = !same(xl, xr, s.value) ? 'jump' : !same(vl, vr, s.velocity) ? 'C0' : !same(al, ar, s.acceleration) ? 'C1' : 'C2';
  return { time, value: [xl, xr], velocity: [vl, vr], acceleration: [al, ar], measured };
}

// The value on one side of a key: only a step track (and extrapolation) makes the two differ.
function valueSide(track, index, side) {
  const keys = track.keys, n = keys.length, k = keys[index];
  if (track.type === 'step') {
    if (side === 'right') return index === n - 1 && track.extrapolate === 'loop' && n > 1 ? keys[0].value : k.value;
    return index > 0 ? keys[index - 1].value : track.extrapolate === 'loop' && n > 1 ? keys[n - 2].value : k.value;
  }
  if (track.extrapolate === 'loop' && n > 1) {
    if (index === 0 && side === 'left') return keys[n - 1].value;
    if (index === n - 1 && side === 'right') return keys[0].value;
  }
  return k.value;
}

/** Typical sizes of a track's value and derivatives: the largest magnitudes over both sides of its keys. */
export function derivativeScale(track) {
  let value = 0, velocity = 0, acceleration = 0;
  for (const k of track.keys) {
    value = Math.max(value, Math.abs(k.value));
    for (const side of ['left', 'right']) {
      const [v, a] = derivativesAt(track, k.time, side);
      if (Number.isFinite(v)) velocity = Math.max(velocity, Math.abs(v));
      if (Number.isFinite(a)) acceleration = Math.max(acceleration, Math.abs(a));
    }
  }
  return { value, velocity, acceleration };
}
